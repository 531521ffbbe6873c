"""The circuit language's errors and warnings: every complaint about a circuit names file, line and key."""

from __future__ import annotations

from ..plumbing import LocatedError


class CircuitError(LocatedError):
    """A circuit that cannot be loaded or compiled, with where and why."""


class CircuitWarning(UserWarning):
    """Something legal but probably unintended, such as an input that feeds nothing."""
