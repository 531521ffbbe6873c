"""What a value from a file is: its kind as an error message names it, and whether it fits a type or a range.

The predicates and words every reader of input data shares (`reader.Reader`, the run settings' type checks): a
YAML `true` is no number, an integral float is an int, a kind is worded `a list [1]` or `text 'x'`.
"""

from __future__ import annotations

import operator
import types
import typing
from collections import abc
from collections.abc import Mapping
from typing import Any

__all__ = ["describe", "got", "is_bool", "is_count", "is_int", "is_number", "kind", "matches", "out_of_range"]

_BOUNDS = (("at_least", ">=", operator.ge), ("above", ">", operator.gt), ("at_most", "<=", operator.le))


def kind(value: Any) -> str:
    """What sort of YAML value this is, as a message says it.

    Args:
        value: A value as YAML reads it.

    Returns:
        'a mapping', 'a list', 'a boolean', 'a number', 'text', 'nothing', or the type's name.

    Examples:
        >>> from ncap_graph.values import kind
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
        >>> from ncap_graph.values import got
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
        >>> from ncap_graph.values import is_bool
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
        >>> from ncap_graph.values import is_int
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
        >>> from ncap_graph.values import is_count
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
        >>> from ncap_graph.values import is_number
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
        >>> from ncap_graph.values import out_of_range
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
        >>> from ncap_graph.values import describe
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
        >>> from ncap_graph.values import matches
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
