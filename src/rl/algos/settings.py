"""An algorithm's settings checked where they are made: each field's type from its annotation, and its range.

Settings come from `--set KEY=VALUE` and run YAMLs as YAML scalars, so a misspelt number arrives as a string and
a nonsensical one (a population of 0, a negative step size) as a number: both must stop the run at once with the
setting's name, not deep inside a learner with a traceback.
"""

from __future__ import annotations

import dataclasses
import operator
import types
import typing
from collections import abc
from collections.abc import Mapping
from typing import Any


class SettingError(ValueError):
    """A setting of the wrong type or outside its range; `name` is the setting's."""

    def __init__(self, name: str, message: str):
        super().__init__(f"{name}: {message}")
        self.name, self.message = name, message


def _describe(hint: Any) -> str:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is type(None):
        return "null"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(arg) for arg in args)
    if origin is typing.Literal:
        return " or ".join(repr(arg) for arg in args)
    if origin in (list, abc.Iterable):
        return f"a list of {_describe(args[0]).removeprefix('an ').removeprefix('a ')}s"
    if origin in (dict, abc.Mapping):
        return f"a mapping ({_describe(args[0]).removeprefix('a ')}: {_describe(args[1]).removeprefix('an ').removeprefix('a ')})"
    return {bool: "true or false", int: "an integer", float: "a number", str: "a string"}.get(hint, str(hint))


def _matches(value: Any, hint: Any) -> bool:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is Any:
        return True
    if hint is type(None):
        return value is None
    if origin in (typing.Union, types.UnionType):
        return any(_matches(value, arg) for arg in args)
    if origin is typing.Literal:
        return value in args
    if origin in (list, abc.Iterable):
        return isinstance(value, list) and all(_matches(v, args[0]) for v in value)
    if origin in (dict, abc.Mapping):
        return isinstance(value, dict) and all(_matches(k, args[0]) and _matches(v, args[1]) for k, v in value.items())
    if hint is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, hint)


def check_value(name: str, value: Any, hint: Any) -> None:
    """`value` of the type `hint` (as a YAML scalar or list or mapping would give it), else SettingError."""
    if not _matches(value, hint):
        raise SettingError(name, f"must be {_describe(hint)}, got {value!r}")


_COMPARISONS = (("at_least", ">=", operator.ge), ("above", ">", operator.gt), ("at_most", "<=", operator.le))


def check_settings(settings: Any, at_least: Mapping[str, float] | None = None, above: Mapping[str, float] | None = None,
                   at_most: Mapping[str, float] | None = None) -> None:
    """Every field of the dataclass `settings` of its annotated type and, unless null, >= its `at_least`, > its
    `above` and <= its `at_most` bound (each element of a list); SettingError for the first that is not (NaN never
    is in range: it compares false)."""
    bounds = {"at_least": at_least or {}, "above": above or {}, "at_most": at_most or {}}
    hints = typing.get_type_hints(type(settings))
    for field in dataclasses.fields(settings):
        value = getattr(settings, field.name)
        check_value(field.name, value, hints[field.name])
        if value is None or isinstance(value, bool):
            continue
        for kind, text, compare in _COMPARISONS:
            bound = bounds[kind].get(field.name)
            if bound is not None and not all(compare(item, bound) for item in (value if isinstance(value, list) else [value])):
                raise SettingError(field.name, f"must be {text} {bound}, got {value!r}")
