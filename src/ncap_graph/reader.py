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
import re
import typing
from collections.abc import Callable, Iterable, Mapping
from typing import Any, Generic, TypeVar

from .language.source import line_of
from .plumbing import Location, did_you_mean
from .values import describe, got, is_bool, is_int, is_number, kind, matches, out_of_range

__all__ = [
    "EXPECTED",
    "MUST_BE",
    "TAKES",
    "Reader",
]

E = TypeVar("E", bound=Exception)

# How a wrong value is worded: {name} is the key (a list item's path), {expected} what the value must be,
# {got} its kind and value ('a list [1]'), {value} the value itself.
EXPECTED = "expected {expected}, got {got}"  # the circuit language's
MUST_BE = "{name} must be {expected}, got {value!r}"  # run settings' and environment specs'
TAKES = "{name} takes {expected}, got {value!r}"  # sweep files'

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_REQUIRED = object()  # a getter's default: the field must be there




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
