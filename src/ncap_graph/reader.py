"""One way to read input data, for the circuit language and the training package alike.

Typed getters over located YAML (or plain dicts), each mistake a located error that names file, line and key, what was expected
and what was written instead.

A `Reader` is made with its package's error type (CircuitError, ConfigError) and its wording of a wrong value, so
each package keeps the messages its documentation and users know: the circuit language says `expected a number, got
text 'x'`, a run setting `steps must be >= 1, got 0`.
"""

from __future__ import annotations

import dataclasses
import math
import operator
import re
import types
import typing
from collections import abc
from collections.abc import Callable, Iterable, Mapping
from typing import Any, Generic, TypeVar

from .language.source import line_of
from .plumbing import Location, did_you_mean

__all__ = [
    "EXPECTED",
    "MUST_BE",
    "TAKES",
    "Reader",
    "describe",
    "got",
    "is_bool",
    "is_count",
    "is_int",
    "is_number",
    "kind",
    "matches",
    "out_of_range",
]

E = TypeVar("E", bound=Exception)

# How a wrong value is worded: {name} is the key (a list item's path), {expected} what the value must be,
# {got} its kind and value ('a list [1]'), {value} the value itself.
EXPECTED = "expected {expected}, got {got}"  # the circuit language's
MUST_BE = "{name} must be {expected}, got {value!r}"  # run settings' and environment specs'
TAKES = "{name} takes {expected}, got {value!r}"  # sweep files'

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_REQUIRED = object()  # a getter's default: the field must be there
_BOUNDS = (("at_least", ">=", operator.ge), ("above", ">", operator.gt), ("at_most", "<=", operator.le))


def kind(value: Any) -> str:
    """What sort of YAML value this is, as a message says it.

    Args:
        value: A value as YAML reads it.

    Returns:
        'a mapping', 'a list', 'a boolean', 'a number', 'text', 'nothing', or the type's name.

    Examples:
        >>> from ncap_graph.reader import kind
        >>> kind({}), kind([1]), kind(True), kind(2.0), kind("x"), kind(None)
        ('a mapping', 'a list', 'a boolean', 'a number', 'text', 'nothing')
    """
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "text"
    return "nothing" if value is None else type(value).__name__


def got(value: Any) -> str:
    """What was written instead: its kind and value ('a list ['q', 'x']'), or 'nothing'.

    Args:
        value: The value written.

    Returns:
        Its kind (see `kind`) and its repr.

    Examples:
        >>> from ncap_graph.reader import got
        >>> got(["q", "x"]), got("x"), got(None)
        ("a list ['q', 'x']", "text 'x'", 'nothing')
    """
    return "nothing" if value is None else f"{kind(value)} {value!r}"


def is_bool(v: Any) -> bool:
    """Whether `v` is true or false (YAML's booleans).

    Args:
        v: A value as YAML reads it.

    Returns:
        True or False.

    Examples:
        >>> from ncap_graph.reader import is_bool
        >>> is_bool(True), is_bool(1)
        (True, False)
    """
    return isinstance(v, bool)


def is_int(v: Any) -> bool:
    """Whether `v` is an integer (not a boolean).

    Args:
        v: A value as YAML reads it.

    Returns:
        True or False.

    Examples:
        >>> from ncap_graph.reader import is_int
        >>> is_int(3), is_int(3.0), is_int(True)
        (True, False, False)
    """
    return isinstance(v, int) and not isinstance(v, bool)


def is_count(v: Any) -> bool:
    """Whether `v` is an integer >= 0.

    Args:
        v: A value as YAML reads it.

    Returns:
        True or False.

    Examples:
        >>> from ncap_graph.reader import is_count
        >>> is_count(0), is_count(-1), is_count(2.0)
        (True, False, False)
    """
    return is_int(v) and v >= 0


def is_number(v: Any) -> bool:
    """Whether `v` is an integer or a float (not a boolean).

    Args:
        v: A value as YAML reads it.

    Returns:
        True or False.

    Examples:
        >>> from ncap_graph.reader import is_number
        >>> is_number(2), is_number(2.5), is_number(False)
        (True, True, False)
    """
    return isinstance(v, int | float) and not isinstance(v, bool)


def out_of_range(value: Any, at_least: float | None = None, above: float | None = None,
                 at_most: float | None = None) -> str | None:
    """The bound `value` (or an item of a list value) breaks, as '>= 2'.

    None when it keeps them all (NaN never does: it compares false).

    Args:
        value: A number, or a list of numbers (each must keep the bounds).
        at_least: The least value allowed; None: no such bound.
        above: A bound the value must exceed; None: no such bound.
        at_most: The greatest value allowed; None: no such bound.

    Returns:
        The first bound broken, as '>= 2', '> 0' or '<= 1'; None when none is.

    Examples:
        >>> from ncap_graph.reader import out_of_range
        >>> out_of_range(1, at_least=2), out_of_range([1, 3], at_most=2), out_of_range(float("nan"), above=0)
        ('>= 2', '<= 2', '> 0')
        >>> out_of_range(3, above=0) is None
        True
    """
    bounds = {"at_least": at_least, "above": above, "at_most": at_most}
    items = value if isinstance(value, list) else [value]
    for name, text, compare in _BOUNDS:
        bound = bounds[name]
        if bound is not None and not all(compare(item, bound) for item in items):
            return f"{text} {bound}"
    return None


def describe(hint: Any) -> str:
    """A type annotation as a message says what it takes: `float | None` is 'a number or null'.

    Args:
        hint: A type annotation: a builtin, a union, a Literal, a list or a mapping of them.

    Returns:
        What a value of that type is, in words.

    Examples:
        >>> from typing import Literal
        >>> from ncap_graph.reader import describe
        >>> describe(float | None), describe(list[int]), describe(Literal["dense", "sparse"])
        ('a number or null', 'a list of integers', "'dense' or 'sparse'")
    """
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is type(None):
        return "null"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(describe(arg) for arg in args)
    if origin is typing.Literal:
        return " or ".join(repr(arg) for arg in args)
    if origin in (list, abc.Iterable):
        return f"a list of {describe(args[0]).removeprefix('an ').removeprefix('a ')}s"
    if origin in (dict, abc.Mapping):
        return f"a mapping ({describe(args[0]).removeprefix('a ')}: {describe(args[1]).removeprefix('an ').removeprefix('a ')})"
    return {bool: "true or false", int: "an integer", float: "a number", str: "a string"}.get(hint, str(hint))


def matches(value: Any, hint: Any) -> bool:
    """Whether `value`, as YAML gives it (an int for a float, a list for a sequence), is of the annotated type.

    Args:
        value: A value as YAML reads it.
        hint: A type annotation (see `describe`).

    Returns:
        True where it is of that type (an integer is a float; a boolean is no integer).

    Examples:
        >>> from ncap_graph.reader import matches
        >>> matches(3, float), matches([1, 2], list[int]), matches(True, int), matches(None, float | None)
        (True, True, False, True)
    """
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is Any:
        return True
    if hint is type(None):
        return value is None
    if origin in (typing.Union, types.UnionType):
        return any(matches(value, arg) for arg in args)
    if origin is typing.Literal:
        return value in args
    if origin in (list, abc.Iterable):
        return isinstance(value, list) and all(matches(v, args[0]) for v in value)
    if origin in (dict, abc.Mapping):
        return isinstance(value, dict) and all(matches(k, args[0]) and matches(v, args[1]) for k, v in value.items())
    if hint is float:
        return is_number(value)
    if hint is int:
        return is_int(value)
    return isinstance(value, hint)


class Reader(Generic[E]):
    r"""Typed getters over the fields of located data; each raises `error(Location, message, hint)`.

    `path` is the dotted key of the entry a field belongs to ('' at the top level): the field `key` of it is
    reported at `path.key`, on the line the field was written on (data without lines, such as plain dicts, is reported
    without one).

    Args:
        file: The file to name in errors; None for input from no file.
        error: The error type to raise, called as `error(Location, message, hint)` (`CircuitError`, `ConfigError`).
        wording: How a wrong value is worded: `EXPECTED` (the circuit language's), `MUST_BE` or `TAKES`, or another format
            with the fields {name}, {expected}, {got} and {value}.

    Examples:
        >>> from ncap_graph.language.errors import CircuitError
        >>> from ncap_graph.language.source import load_located
        >>> from ncap_graph.plumbing import LocatedError
        >>> from ncap_graph.reader import MUST_BE, Reader
        >>> data = load_located("integration:\n  timestep: 0.03\n  substeps: 0\n", "c.yaml")
        >>> reader = Reader("c.yaml", CircuitError)
        >>> reader.number(data["integration"], "timestep", "integration", above=0)
        0.03
        >>> reader.integer(data["integration"], "substeps", "integration", at_least=1)
        Traceback (most recent call last):
        ...
        ncap_graph.language.errors.CircuitError: c.yaml:3: integration.substeps: expected >= 1, got a number 0
        >>> Reader(None, LocatedError, MUST_BE).integer({"steps": 0}, "steps", "", at_least=1)
        Traceback (most recent call last):
        ...
        ncap_graph.plumbing.LocatedError: steps: steps must be >= 1, got 0
    """

    def __init__(self, file: str | None, error: Callable[[Location, str, str | None], E], wording: str = EXPECTED):
        self.file = file
        self.make_error = error
        self.wording = wording

    def error(self, container: Any, key: str | int | None, path: str, message: str, hint: str | None = None) -> E:
        """An error at `path`, on the line of `container[key]` (of `container` itself for no key).

        Args:
            container: The mapping or list whose line (or whose key's line) locates the error.
            key: The key or index whose line it is; None: the container's own.
            path: The dotted key the error names.
            message: What is wrong.
            hint: How to fix it, or None.

        Returns:
            The error, to raise.
        """
        return self.make_error(Location(self.file, line_of(container, key), path), message, hint)

    def field_error(self, data: Any, key: str | int, path: str, message: str, hint: str | None = None) -> E:
        """An error about `data[key]`, the field `key` of the entry at `path` (a top-level field's path is its key).

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            message: What is wrong.
            hint: How to fix it, or None.

        Returns:
            The error, to raise, at `path.key` (`path[key]` for a list).
        """
        where = f"{path}[{key}]" if isinstance(data, list) else f"{path}.{key}" if path else str(key)
        return self.error(data, key, where, message, hint)

    def wrong(self, data: Any, key: str | int, path: str, expected: str, hint: str | None = None) -> E:
        """`data[key]` is not what it must be, worded as this reader words it.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            expected: What it must be ('a number', '>= 1').
            hint: How to fix it, or None.

        Returns:
            The error, to raise.
        """
        value = data[key]
        name = key if isinstance(key, str) else f"{path}[{key}]"
        message = self.wording.format(name=name, expected=expected, got=got(value), value=value)
        return self.field_error(data, key, path, message, hint)

    def unknown(self, data: Mapping[str, Any], path: str, allowed: Iterable[str],
                message: str = "unknown field '{key}'") -> None:
        """Every key of `data` one of `allowed`, else `message` about the first that is not, naming the closest.

        Args:
            data: The entry whose keys are checked.
            path: The entry's dotted key.
            allowed: The keys it may have.
            message: The complaint about a key that is not allowed, {key} the key.

        Raises:
            Exception: The reader's error type: a key is not allowed; the hint names the closest allowed one.

        Examples:
            >>> from ncap_graph.language.errors import CircuitError
            >>> from ncap_graph.reader import Reader
            >>> Reader("c.yaml", CircuitError).unknown({"tua": 0.1}, "neurons.q", ("tau", "rest"))
            Traceback (most recent call last):
            ...
            ncap_graph.language.errors.CircuitError: c.yaml: neurons.q.tua: unknown field 'tua' (did you mean 'tau'?)
        """
        allowed = tuple(allowed)
        for key in data:
            if key not in allowed:
                raise self.field_error(data, str(key), path, message.format(key=key), did_you_mean(key, allowed))

    def fields(
        self, data: Any, path: str, allowed: tuple[str, ...], required: tuple[str, ...] = (), at: tuple[Any, str] | None = None
    ) -> Mapping[str, Any]:
        """`data` checked as a mapping of these fields.

        `at` is the (container, key) it was read from, whose line locates a value that has none of its own (nothing, a number).

        Args:
            data: The value to check.
            path: Its dotted key.
            allowed: The fields it may have.
            required: The fields it must have.
            at: The (container, key) it was read from, or None.

        Returns:
            `data` itself.

        Raises:
            Exception: The reader's error type: it is not a mapping, has a field not allowed, or lacks a required one.
        """
        if not isinstance(data, Mapping):
            container, key = at or (data, None)
            raise self.error(container, key, path, f"expected a mapping of fields, got {kind(data)}")
        self.unknown(data, path, allowed)
        for key in required:
            if key not in data:
                raise self.error(data, None, path, f"missing required field '{key}'")
        return data

    def mapping(self, data: Mapping[str, Any] | list, key: str | int, path: str) -> Mapping[str, Any]:
        """The mapping at `data[key]`; nothing there reads as an empty one.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).

        Returns:
            The mapping, or an empty one for a missing field or null.

        Raises:
            Exception: The reader's error type: the value is not a mapping.
        """
        value = data[key] if isinstance(data, list) else data.get(key)
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            raise self.wrong(data, key, path, "a mapping")
        return value

    def value(self, data: Any, key: str | int, path: str, check: Callable[[Any], bool], expected: str,
              hint: str | None = None, default: Any = _REQUIRED) -> Any:
        """`data[key]`, if `check` passes it; `default` where there is no such field.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            check: Whether a value is valid.
            expected: What a valid value is, for the error.
            hint: How to fix it, or None.
            default: The value for a missing field; left out, the field is required.

        Returns:
            The value.

        Raises:
            Exception: The reader's error type: the value fails `check` (or a required field is missing: KeyError).
        """
        if default is not _REQUIRED and key not in data:
            return default
        if not check(data[key]):
            raise self.wrong(data, key, path, expected, hint)
        return data[key]

    def integer(self, data: Any, key: str | int, path: str, *, at_least: int | None = None, expected: str | None = None,
                hint: str | None = None, default: Any = _REQUIRED) -> int:
        """An integer (not a boolean) >= `at_least`; `expected` words both checks, else each says its own.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            at_least: The least value allowed, or None.
            expected: What a valid value is, for either error; None: 'an integer', or the bound broken.
            hint: How to fix it, or None.
            default: The value for a missing field; left out, the field is required.

        Returns:
            The integer.

        Raises:
            Exception: The reader's error type: the value is no integer, or is below `at_least`.
        """
        if default is not _REQUIRED and key not in data:
            return default
        return self._ranged(data, key, path, is_int, expected or "an integer", expected, hint, at_least=at_least)

    def number(self, data: Any, key: str | int, path: str, *, above: float | None = None, at_least: float | None = None,
               at_most: float | None = None, finite: bool = False, expected: str | None = None, hint: str | None = None,
               default: Any = _REQUIRED) -> float:
        """A number (an integer reads as one) in the bounds, and `finite` if asked; as a float.

        A NaN or infinity where a finite number is asked says so, whatever `expected` words the other checks.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            above: A bound the value must exceed, or None.
            at_least: The least value allowed, or None.
            at_most: The greatest value allowed, or None.
            finite: Whether NaN and infinities are refused.
            expected: What a valid value is, for the errors; None: 'a number', or the bound broken.
            hint: How to fix it, or None.
            default: The value for a missing field (returned as it is); left out, the field is required.

        Returns:
            The number, as a float.

        Raises:
            Exception: The reader's error type: the value is no number, not finite where asked, or out of the bounds.
        """
        if default is not _REQUIRED and key not in data:
            return default
        sort = expected or "a number"
        value = self.value(data, key, path, is_number, sort, hint)
        if finite and not math.isfinite(value):
            raise self.wrong(data, key, path, "a finite number", hint)
        value = self._ranged(data, key, path, is_number, sort, expected, hint, at_least=at_least, above=above, at_most=at_most)
        return float(value)

    def _ranged(self, data: Any, key: str | int, path: str, check: Callable[[Any], bool], sort: str, expected: str | None,
                hint: str | None, **bounds: float | None) -> Any:
        """`data[key]` of the `sort` that `check` passes, then in the bounds."""
        value = self.value(data, key, path, check, sort, hint)
        broken = out_of_range(value, **bounds)
        if broken:
            raise self.wrong(data, key, path, expected or broken, hint)
        return value

    def boolean(self, data: Any, key: str, path: str, expected: str = "true or false", default: Any = _REQUIRED) -> bool:
        """The boolean at `key` of `data`.

        Args:
            data: The entry the field belongs to (a mapping, or a list and an index).
            key: The field's key (or index).
            path: The entry's dotted key ('' at the top level).
            expected: What a valid value is, for the error ('on or off').
            default: The value for a missing field; left out, the field is required.

        Returns:
            The boolean.

        Raises:
            Exception: The reader's error type: the value is no boolean.
        """
        return self.value(data, key, path, is_bool, expected, default=default)

    def text(self, data: Mapping[str, Any], key: str, path: str) -> str:
        """Free text (a number reads as its digits); '' where there is none.

        Args:
            data: The entry the field belongs to.
            key: The field's key.
            path: The entry's dotted key.

        Returns:
            The text; '' for a missing field or null.

        Raises:
            Exception: The reader's error type: the value is a mapping or a list.
        """
        if key not in data or data[key] is None:
            return ""
        return str(self.value(data, key, path, lambda v: isinstance(v, str | int | float), "text"))

    def choice(self, data: Any, key: str, path: str, options: Iterable[str], what: str | None = None,
               default: Any = _REQUIRED) -> str:
        """One of `options`.

        A string that is none of them is an unknown `what` (or 'not valid here'), with the closest option as a hint.

        Args:
            data: The entry the field belongs to.
            key: The field's key.
            path: The entry's dotted key.
            options: The valid values.
            what: What the value names, for the error ('role'); None: it is 'not valid here'.
            default: The value for a missing field; left out, the field is required.

        Returns:
            The value.

        Raises:
            Exception: The reader's error type: the value is no string, or none of `options`.

        Examples:
            >>> from ncap_graph.language.errors import CircuitError
            >>> from ncap_graph.reader import Reader
            >>> Reader("c.yaml", CircuitError).choice({"role": "inptu"}, "role", "neurons.q", ("input", "output"), what="role")
            Traceback (most recent call last):
            ...
            ncap_graph.language.errors.CircuitError: c.yaml: neurons.q.role: unknown role 'inptu' (did you mean 'input'?)
        """
        if default is not _REQUIRED and key not in data:
            return default
        options, value = tuple(options), data[key]
        if not isinstance(value, str):
            raise self.wrong(data, key, path, f"one of {', '.join(options)}")
        if value not in options:
            message = f"unknown {what} {value!r}" if what else f"'{value}' is not valid here"
            raise self.field_error(data, key, path, message, did_you_mean(value, options))
        return value

    def name(self, container: Any, key: Any, path: str) -> str:
        """A key that names something (a neuron class, a constant): letters, digits and _.

        Args:
            container: The mapping the key is of (its line locates the error).
            key: The key.
            path: The key's dotted path, for the error.

        Returns:
            The key.

        Raises:
            Exception: The reader's error type: the key is not a valid name.
        """
        if not isinstance(key, str) or not _NAME.match(key):
            raise self.error(container, key, path, f"'{key}' is not a valid name", "use letters, digits and _")
        return key

    def ref(self, data: Mapping[str, Any], key: str, path: str, names: Iterable[str], what: str) -> str:
        """The name at `data[key]`, checked to be text before it is looked up (a list cannot be, a number never is).

        Args:
            data: The entry the field belongs to.
            key: The field's key.
            path: The entry's dotted key.
            names: The names it may be.
            what: What it names, for the error ('group', 'neuron class').

        Returns:
            The name.

        Raises:
            Exception: The reader's error type: the value is no string, or none of `names` (the hint names the closest).
        """
        value = data[key]
        if not isinstance(value, str):
            raise self.field_error(data, key, path, f"expected the name of a {what}, got {got(value)}")
        if value not in names:
            raise self.field_error(data, key, path, f"unknown {what} '{value}'", did_you_mean(value, names))
        return value

    def typed(self, data: Mapping[str, Any], key: str, path: str, hint: Any, **bounds: float | None) -> Any:
        """`data[key]` of the annotated type and, unless null or a boolean, in the bounds (see `out_of_range`).

        Args:
            data: The entry the field belongs to.
            key: The field's key.
            path: The entry's dotted key.
            hint: The type annotation the value must match (see `matches`).
            **bounds: `at_least`, `above` and `at_most`, as `out_of_range` takes them.

        Returns:
            The value.

        Raises:
            Exception: The reader's error type: the value is not of the type, or out of the bounds.
        """
        value = data[key]
        if not matches(value, hint):
            raise self.wrong(data, key, path, describe(hint))
        broken = None if value is None or isinstance(value, bool) else out_of_range(value, **bounds)
        if broken:
            raise self.wrong(data, key, path, broken)
        return value

    def settings(self, settings: Any, at_least: Mapping[str, float] | None = None,
                 above: Mapping[str, float] | None = None, at_most: Mapping[str, float] | None = None) -> None:
        """Every field of the dataclass `settings` of its annotated type, and in its bounds where it has them.

        Args:
            settings: A dataclass instance.
            at_least: The least value allowed, by field name.
            above: A bound each named field must exceed.
            at_most: The greatest value allowed, by field name.

        Raises:
            Exception: The reader's error type: a field is not of its type or out of its bounds.

        Examples:
            >>> from dataclasses import dataclass
            >>> from ncap_graph.plumbing import LocatedError
            >>> from ncap_graph.reader import MUST_BE, Reader
            >>> @dataclass
            ... class Settings:
            ...     steps: int = 10
            ...     lr: float = 0.1
            >>> Reader(None, LocatedError, MUST_BE).settings(Settings(steps=0), at_least={"steps": 1})
            Traceback (most recent call last):
            ...
            ncap_graph.plumbing.LocatedError: steps: steps must be >= 1, got 0
        """
        hints = typing.get_type_hints(type(settings))
        data = {f.name: getattr(settings, f.name) for f in dataclasses.fields(settings)}
        for key in data:
            self.typed(data, key, "", hints[key], at_least=(at_least or {}).get(key), above=(above or {}).get(key),
                       at_most=(at_most or {}).get(key))
