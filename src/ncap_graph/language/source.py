"""YAML reading that remembers line numbers, so validation errors can point at the source."""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any

import yaml

from ..plumbing import Location
from .errors import CircuitError

# YAML 1.2's float: PyYAML implements YAML 1.1, whose float needs a dot, so it reads `5e-2` and `1e3` as text.
_FLOAT_12 = re.compile(r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)[eE][-+]?[0-9]+$")


def _with_yaml12_floats(base: type) -> type:
    """A subclass of the loader `base` that also reads YAML 1.2 floats with an exponent and no dot as numbers.

    A quoted '5e-2' stays text: only plain scalars are resolved.
    """
    loader = type(f"{base.__name__}12", (base,), {})
    loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))
    return loader


_SAFE_LOADER = _with_yaml12_floats(yaml.SafeLoader)
_FAST_LOADER = _with_yaml12_floats(getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml, where installed


def load_plain(text: str) -> Any:
    """Plain YAML values (no line numbers), numbers read as YAML 1.2 writes them.

    For files and command-line values that are not validated by a located reader.
    """
    return yaml.load(text, Loader=_FAST_LOADER)  # SafeLoader, with YAML 1.2 floats


class LocatedDict(dict):
    """A mapping from YAML that knows the line of itself and of each key."""

    line: int | None = None
    key_lines: dict[str, int]
    block_lines: Mapping[str, int] = MappingProxyType({})  # key -> the line of its value's `|`, for literal blocks


class LocatedList(list):
    """A sequence from YAML that knows the line of itself and of each item."""

    line: int | None = None
    item_lines: list[int]


def read_source(path: str | Path, what: str, at: Location | None = None) -> str:
    """A source file's text.

    An unreadable file is a located error naming `what` it should have been (reported `at` the key that names the file, where one
    does), and a byte that is not UTF-8 is one at its own line.
    """
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise CircuitError(at or Location(str(path)), f"cannot read the {what}: {exc.strerror}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        message = f"the {what} is not UTF-8 text: byte {data[exc.start]:#04x} cannot start or continue a character"
        raise CircuitError(Location(str(path), line), message, "save it as UTF-8") from None


def line_of(container: Any, key: str | int | None = None) -> int | None:
    """Line of `container[key]` (or of the container itself); None for plain Python data."""
    if key is None:
        return getattr(container, "line", None)
    if isinstance(container, LocatedDict):
        return container.key_lines.get(str(key), container.line)
    if isinstance(container, LocatedList) and isinstance(key, int) and 0 <= key < len(container):
        return container.item_lines[key]
    return getattr(container, "line", None)


def load_located(text: str, file: str | None = None) -> Any:
    """Parse YAML text into plain values whose dicts and lists carry line numbers.

    Raises CircuitError for characters YAML refuses, syntax errors, values their tag cannot read, duplicate keys
    and empty documents.
    """
    bad = yaml.reader.Reader.NON_PRINTABLE.search(text)
    if bad:  # the YAML reader refuses it too, but with an offset into the text, not a line
        column = bad.start() - text.rfind("\n", 0, bad.start())
        message = f"YAML syntax error: unprintable character U+{ord(bad.group()):04X} at column {column}"
        hint = "delete it; a file full of NUL bytes is binary or UTF-16"
        raise CircuitError(Location(file, text.count("\n", 0, bad.start()) + 1), message, hint)
    try:
        loader, node = _compose(text)
        if node is None:
            raise CircuitError(Location(file, 1), "the file is empty", "a circuit needs at least 'neurons' and 'synapses'")
        return _Builder(loader, file).build(node, "")
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        raise CircuitError(Location(file, line), f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        raise CircuitError(Location(file), f"YAML syntax error: {exc}") from None


_STR = "tag:yaml.org,2002:str"


def _compose(text: str) -> tuple[Any, yaml.Node | None]:
    """The document's node and the loader that composed it.

    libyaml parses ~8x faster, to the same nodes; a text it refuses is parsed again by PyYAML, whose messages name the offending
    character and put an unclosed bracket on its own line rather than past the end of the file.
    """
    loader = _FAST_LOADER(text)
    try:
        return loader, loader.get_single_node()
    except yaml.YAMLError:
        if _FAST_LOADER.__bases__[0] is yaml.SafeLoader:
            raise
    loader = _SAFE_LOADER(text)
    return loader, loader.get_single_node()


class _Builder:
    """Located values from composed YAML nodes.

    A node that aliases repeat is built once and shared, as PyYAML does (so nested aliases cannot blow up); one that holds an
    alias of itself is an error, not endless recursion.
    """

    def __init__(self, loader: Any, file: str | None):
        self.loader = loader
        self.file = file
        self.built: dict[int, Any] = {}  # id(node) -> value; None while the node is being built

    def build(self, node: yaml.Node, path: str) -> Any:
        line = node.start_mark.line + 1
        if id(node) in self.built:
            if self.built[id(node)] is None:
                raise CircuitError(Location(self.file, line, path), "a YAML alias refers to the value that holds it")
            return self.built[id(node)]
        if isinstance(node, yaml.MappingNode):
            self.built[id(node)] = None
            out = LocatedDict()
            out.line, out.key_lines = line, {}
            for key_node, value_node in node.value:
                key = self.scalar(key_node, path)
                if not isinstance(key, str | int | float | bool) or key is None:
                    raise CircuitError(Location(self.file, key_node.start_mark.line + 1, path), "keys must be plain names")
                key = str(key) if not isinstance(key, bool) else ("on" if key else "off")
                child = f"{path}.{key}" if path else key
                if key in out:
                    raise CircuitError(
                        Location(self.file, key_node.start_mark.line + 1, child),
                        f"duplicate name '{key}'",
                        f"first defined on line {out.key_lines[key]}",
                    )
                out.key_lines[key] = key_node.start_mark.line + 1
                out[key] = self.build(value_node, child)
                if isinstance(value_node, yaml.ScalarNode) and value_node.style == "|":  # its text's lines are the file's
                    out.block_lines = {**out.block_lines, key: value_node.start_mark.line + 1}
            self.built[id(node)] = out
            return out
        if isinstance(node, yaml.SequenceNode):
            self.built[id(node)] = None
            items = LocatedList()
            items.line, items.item_lines = line, []
            for index, item in enumerate(node.value):
                items.item_lines.append(item.start_mark.line + 1)
                items.append(self.build(item, f"{path}[{index}]"))
            self.built[id(node)] = items
            return items
        return self.scalar(node, path)

    def scalar(self, node: yaml.Node, path: str) -> Any:
        """A plain value.

        A merge key's constructor runs only inside PyYAML's own mapping constructor, and a tag that the text does not fit (`!!int
        abc`, an unquoted 2001-13-01 read as a date) makes the constructor raise what its Python conversion raises: both are
        located errors here.
        """
        if node.tag == _STR:  # the common case, as PyYAML's constructor would read it, without its dispatch
            return node.value
        where = Location(self.file, node.start_mark.line + 1, path)
        if node.tag == "tag:yaml.org,2002:merge":
            raise CircuitError(where, "YAML merge keys (<<) are not supported", "write the fields out")
        try:
            return self.loader.construct_object(node)
        except yaml.YAMLError:
            raise
        except Exception:  # ValueError, KeyError, AttributeError: each tag's conversion fails its own way
            message = f"YAML syntax error: cannot read {node.value!r} as {node.tag.rsplit(':', 1)[-1]}"
            raise CircuitError(where, message, "quote it to keep it as text") from None
