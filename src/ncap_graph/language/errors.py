"""The circuit language's errors and warnings: every complaint about a circuit names file, line and key."""

from __future__ import annotations

from ..plumbing import LocatedError

__all__ = ["CircuitError", "CircuitWarning"]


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
    r"""Something legal but probably unintended, such as an input that feeds nothing.

    Its message names file, line and key as a `CircuitError`'s does; `warnings.simplefilter("error", CircuitWarning)` makes
    every one an error.

    Examples:
        >>> import warnings
        >>> import ncap_graph as ng
        >>> text = ("name: tiny\n"
        ...         "neurons: {q: {role: input, source: control, signal: q}, x: {role: input, source: control, signal: x},\n"
        ...         "          m: {role: output}}\n"
        ...         "synapses: [{from: q, to: m, weight: 1}]\n")
        >>> with warnings.catch_warnings(record=True) as caught:
        ...     warnings.simplefilter("always", ng.CircuitWarning)
        ...     circuit = ng.load_circuit_text(text, file="tiny.yaml")
        >>> [str(w.message) for w in caught]
        ["tiny.yaml:2: neurons.x: input 'x' feeds nothing"]
    """
