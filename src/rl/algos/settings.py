"""An algorithm's settings checked where they are made: each field's type from its annotation, and its range.

Settings come from `--set KEY=VALUE` and run YAMLs as YAML scalars, so a misspelt number arrives as a string and
a nonsensical one (a population of 0, a negative step size) as a number: both must stop the run at once with the
setting's name, not deep inside a learner with a traceback. The checks are `ncap_graph.reader`'s, as every file's.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ncap_graph.plumbing import Location
from ncap_graph.reader import Reader


class SettingError(ValueError):
    """A setting of the wrong type or outside its range; `name` is the setting's."""

    def __init__(self, name: str, message: str):
        super().__init__(f"{name}: {message}")
        self.name, self.message = name, message

    @classmethod
    def at(cls, location: Location, message: str, hint: str | None = None) -> SettingError:  # noqa: ARG003
        """The error a reader raises: a dataclass's settings come from no file, so the location is the name."""
        return cls(location.key or "", message)


_READER = Reader(None, SettingError.at, "must be {expected}, got {value!r}")  # the run names the algorithm


def check_settings(settings: Any, at_least: Mapping[str, float] | None = None, above: Mapping[str, float] | None = None,
                   at_most: Mapping[str, float] | None = None) -> None:
    """Check every field of the dataclass `settings` against its annotated type and bounds.

    Every field of the dataclass `settings` of its annotated type and, unless null, >= its `at_least`, > its `above` and <= its
    `at_most` bound (each element of a list); SettingError for the first that is not (NaN never is in range: it compares false).
    """
    _READER.settings(settings, at_least=at_least, above=above, at_most=at_most)
