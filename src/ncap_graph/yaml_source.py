"""YAML reading that remembers line numbers, so validation errors can point at the source."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import CircuitError, Location


class LocatedDict(dict):
    """A mapping from YAML that knows the line of itself and of each key."""

    line: int | None = None
    key_lines: dict[str, int]


class LocatedList(list):
    """A sequence from YAML that knows the line of itself and of each item."""

    line: int | None = None
    item_lines: list[int]


def read_source(path: str | Path, what: str) -> str:
    """A source file's text; an unreadable file is a located error naming `what` it should have been."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise CircuitError(Location(str(path)), f"cannot read the {what}: {exc.strerror}") from None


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

    Raises CircuitError for syntax errors, duplicate keys and empty documents.
    """
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        raise CircuitError(Location(file, line), f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        raise CircuitError(Location(file), f"YAML syntax error: {exc}") from None
    finally:
        loader.dispose()
    if node is None:
        raise CircuitError(Location(file, 1), "the file is empty", "a circuit needs at least 'neurons' and 'synapses'")
    return _construct(loader, node, file, path="")


def _construct(loader: yaml.SafeLoader, node: yaml.Node, file: str | None, path: str) -> Any:
    line = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out = LocatedDict()
        out.line, out.key_lines = line, {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node)
            if not isinstance(key, str | int | float | bool) or key is None:
                raise CircuitError(Location(file, key_node.start_mark.line + 1, path), "keys must be plain names")
            key = str(key) if not isinstance(key, bool) else ("on" if key else "off")
            child = f"{path}.{key}" if path else key
            if key in out:
                raise CircuitError(
                    Location(file, key_node.start_mark.line + 1, child),
                    f"duplicate name '{key}'",
                    f"first defined on line {out.key_lines[key]}",
                )
            out.key_lines[key] = key_node.start_mark.line + 1
            out[key] = _construct(loader, value_node, file, child)
        return out
    if isinstance(node, yaml.SequenceNode):
        items = LocatedList()
        items.line, items.item_lines = line, []
        for index, item in enumerate(node.value):
            items.item_lines.append(item.start_mark.line + 1)
            items.append(_construct(loader, item, file, f"{path}[{index}]"))
        return items
    return loader.construct_object(node)
