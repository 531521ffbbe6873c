"""The circuit language's errors and warnings: every complaint about a circuit names file, line and key."""

from __future__ import annotations

from ..plumbing import LocatedError


class CircuitError(LocatedError):
    r"""A circuit that cannot be loaded or compiled, with where and why.

    Attributes:
        location: The file, line and key it is about.
        message: What is wrong.
        hint: How to fix it, or None.

    Examples:
        >>> import ncap_graph as ng
        >>> try:
        ...     ng.load_circuit_text("name: tiny\nneurons: {q: {role: input}}\n", file="tiny.yaml")
        ... except ng.CircuitError as error:
        ...     print(error.location.file, error.location.line)
        tiny.yaml 2
    """


class CircuitWarning(UserWarning):
    """Something legal but probably unintended, such as an input that feeds nothing."""
