"""Located errors and warnings: every complaint about a circuit names file, line and key."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """Where in a circuit file something was written (line is 1-based; None when unknown)."""

    file: str | None = None
    line: int | None = None
    key: str | None = None

    def __str__(self) -> str:
        if self.file is None:  # plain data or command-line options: the key is the location
            return self.key or "<input>"
        place = self.file if self.line is None else f"{self.file}:{self.line}"
        return f"{place}: {self.key}" if self.key else place


class CircuitError(ValueError):
    """A circuit that cannot be loaded or compiled, with where and why."""

    def __init__(self, location: Location, message: str, hint: str | None = None):
        self.location = location
        self.message = message
        self.hint = hint
        text = f"{location}: {message}"
        if hint:
            text += f" ({hint})"
        super().__init__(text)

    def __reduce__(self):
        """Pickle by fields (the default passes only the text back to __init__), so errors cross process pools."""
        return type(self), (self.location, self.message, self.hint)


class CircuitWarning(UserWarning):
    """Something legal but probably unintended, such as an input that feeds nothing."""


def did_you_mean(name: object, choices: Iterable[str]) -> str | None:
    """A short hint naming the closest valid choice, or listing the valid ones."""
    options = sorted(set(choices))
    if not options:
        return None
    close = difflib.get_close_matches(str(name), options, n=1, cutoff=0.5)
    if not close:  # a shortened name: 'sped' for 'speed_control'
        close = difflib.get_close_matches(str(name), [o[: len(str(name)) + 1] for o in options], n=1, cutoff=0.6)
        close = [next(o for o in options if o.startswith(close[0]))] if close else []
    if close:
        return f"did you mean '{close[0]}'?"
    return "expected one of: " + ", ".join(options)
