"""The synapse table: a circuit's data-derived synapses as one text table, a row per cell contact.

Written as YAML lists, a connectome of tens of thousands of cell pairs is a million YAML nodes, and PyYAML takes
seconds to read or write them. As a literal block (`synapse_table: |`) it is one scalar: the first line names the
columns, each later line is one contact (pre cell, post cell, count) of the synapse its other columns describe.
Rows with the same `from`, `to` and `kind` are one synapse and give the same values in its other columns; `-`
leaves a column unset. The table reads into the entries a `synapses:` list holds, located at their rows, and is
validated as they are, so the two forms are one language.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import yaml

from ..plumbing import Location, did_you_mean
from ..values import got
from .errors import CircuitError
from .source import LocatedDict, LocatedList, line_of

__all__ = ["COLUMNS", "REQUIRED", "UNSET", "circuit_text", "is_table_token", "table_entries", "table_text", "tabulated"]

# A synapse's fields, then its contact's; `normalize` is the contacts map's
COLUMNS = ("from", "to", "kind", "group", "weight", "scale", "sign", "delay", "normalize", "pre", "post", "count")
REQUIRED = ("from", "to", "pre", "post", "count")
UNSET = "-"
_SYNAPSE = COLUMNS[:9]
_NUMBERS = {"weight", "scale", "delay", "count"}
_BOOLEANS = {"true": True, "false": False}
_TOKEN = re.compile(r"^[^\s#][^\s]*$")
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's emitter, where installed: the same text, ~4x faster


def is_table_token(value: str) -> bool:
    """Whether a name can be written as one cell of the table (no blanks, not a comment, not `-`).

    Args:
        value: A cell, class or group name.

    Returns:
        True where the table can hold it.

    Examples:
        >>> is_table_token("AVBL"), is_table_token("cell 1"), is_table_token("#x"), is_table_token("-")
        (True, False, False, False)
    """
    return value != UNSET and bool(_TOKEN.match(value))


def table_entries(top: Mapping[str, Any], file: str | None) -> LocatedList:
    r"""The synapse entries `top["synapse_table"]` holds, each located at its rows.

    Each is a `synapses:` list entry whose keys are located at its first row and whose contacts at their own rows. In a file
    the table must be a literal block, whose rows are the lines after its `|` (plain data has no lines).

    Args:
        top: The circuit file's top-level mapping (located, as the loader reads it, or plain data).
        file: The file to name in errors.

    Returns:
        The synapse entries, one per (from, to, kind), in the order of their first rows.

    Raises:
        CircuitError: The table is not a literal block, is empty, names an unknown, repeated or missing column, has a row of
            the wrong length, or gives one synapse's rows different values outside pre, post and count.

    Examples:
        >>> from ncap_graph.language.table import table_entries
        >>> table = "from to group pre post count\nAVB VB w AVBL VB1 3\nAVB VB w AVBR VB1 2\n"
        >>> table_entries({"synapse_table": table}, None)
        [{'from': 'AVB', 'to': 'VB', 'group': 'w', 'map': {'contacts': [['AVBL', 'VB1', 3], ['AVBR', 'VB1', 2]]}}]
        >>> table_entries({"synapse_table": "from to pre post cuont\n"}, "c.yaml")
        Traceback (most recent call last):
        ...
        ncap_graph.language.errors.CircuitError: c.yaml: synapse_table: unknown column 'cuont' (did you mean 'count'?)
    """
    raw, line = top["synapse_table"], line_of(top, "synapse_table")
    where = Location(file, line, "synapse_table")
    if not isinstance(raw, str):
        raise CircuitError(where, f"expected the table as a literal block of text (synapse_table: |), got {got(raw)}")
    block = getattr(top, "block_lines", {}).get("synapse_table")
    if line is not None and block is None:
        raise CircuitError(where, "the synapse table must be a literal block, so that each row is one line",
                           "write 'synapse_table: |' and the rows below it, indented")
    first = None if block is None else block + 1
    rows = [(None if first is None else first + k, text.split()) for k, text in enumerate(raw.split("\n"))]
    rows = [(at, cells) for at, cells in rows if cells and not cells[0].startswith("#")]
    if not rows:
        raise CircuitError(where, "the synapse table is empty", f"its first line names the columns: {' '.join(COLUMNS)}")
    header_line, columns = rows[0]
    _check_columns(columns, Location(file, header_line, "synapse_table"))
    entries, synapses = LocatedList(), {}  # (from, to, kind) -> (first row's line, its synapse columns, entry)
    entries.line, entries.item_lines = line, []
    for at, cells in rows[1:]:
        here = Location(file, at, "synapse_table")
        if len(cells) != len(columns):
            raise CircuitError(here, f"the row has {len(cells)} values for {len(columns)} columns", " ".join(columns))
        row = dict(zip(columns, cells, strict=True))
        key = (row["from"], row["to"], row.get("kind", UNSET))
        fields = {c: row[c] for c in _SYNAPSE if c in row and row[c] != UNSET}
        if key not in synapses:
            synapses[key] = (at, fields, _entry(fields, at))
            entries.append(synapses[key][2])
            entries.item_lines.append(at)
        first_at, first_fields, entry = synapses[key]
        if fields != first_fields:
            column = next(c for c in _SYNAPSE if fields.get(c) != first_fields.get(c))
            raise CircuitError(here, f"{column} {fields.get(column, UNSET)} differs from {first_fields.get(column, UNSET)} "
                               f"on the first row of {key[0]} -> {key[1]}" + (f" (line {first_at})" if first_at else ""),
                               "a synapse's rows differ only in pre, post and count")
        contacts = entry["map"]["contacts"]
        contacts.append(_located_list([row["pre"], row["post"], _value("count", row["count"])], at))
        contacts.item_lines.append(at)
    return entries


def _check_columns(columns: Sequence[str], where: Location) -> None:
    for name in columns:
        if name not in COLUMNS:
            raise CircuitError(where, f"unknown column '{name}'", did_you_mean(name, COLUMNS))
    repeated = sorted({c for c in columns if columns.count(c) > 1})
    if repeated:
        raise CircuitError(where, f"column '{repeated[0]}' is named twice")
    missing = [c for c in REQUIRED if c not in columns]
    if missing:
        raise CircuitError(where, f"the table has no '{missing[0]}' column", f"it needs {', '.join(REQUIRED)}")


def _entry(fields: Mapping[str, str], at: int | None) -> LocatedDict:
    """A synapse entry from a row's synapse columns, every key on the row's line."""
    entry = LocatedDict()
    for column, value in fields.items():
        if column == "normalize":
            continue
        entry[column] = _group(value, at) if column == "group" else _value(column, value)
    index_map = LocatedDict(contacts=_located_list([], at))
    if "normalize" in fields:
        index_map["normalize"] = _BOOLEANS.get(fields["normalize"].lower(), fields["normalize"])
    entry["map"] = index_map
    for located in (entry, index_map):
        located.line, located.key_lines = at, dict.fromkeys(located, at)
    return entry


def _located_list(items: list, at: int | None) -> LocatedList:
    out = LocatedList(items)
    out.line, out.item_lines = at, [at] * len(items)
    return out


def _group(value: str, at: int | None) -> str | LocatedList:
    """`NAME`, or `A*B`: the product of groups, as `group: [A, B]` writes it."""
    return value if "*" not in value else _located_list(value.split("*"), at)


def _value(column: str, text: str) -> Any:
    """A cell as YAML would read it: numbers in number columns (anything else stays text, for the validator to name)."""
    if column not in _NUMBERS:
        return text
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def table_text(synapses: Iterable[Mapping[str, Any]]) -> str:
    """The rows of `synapses` (entries with contacts maps, as a `synapses:` list writes them) as a table whose columns line up.

    A column no synapse sets is left out.

    Args:
        synapses: Synapse entries whose maps are contacts maps.

    Returns:
        The header line and a line per contact, each ending in a newline.

    Examples:
        >>> synapse = {"from": "AVB", "to": "VB", "group": ["out_AVB", "in_VB"], "scale": 0.5,
        ...            "map": {"contacts": [["AVBL", "VB1", 3], ["AVBR", "VB1", 2]]}}
        >>> print(table_text([synapse]), end="")
        from to group         scale pre  post count
        AVB  VB out_AVB*in_VB 0.5   AVBL VB1  3
        AVB  VB out_AVB*in_VB 0.5   AVBR VB1  2
    """
    rows = []
    for synapse in synapses:
        index_map = synapse["map"]
        group = synapse.get("group")
        fields = {**synapse, "group": "*".join(group) if isinstance(group, list) else group,
                  "normalize": "true" if index_map.get("normalize") else None}
        head = [_cell(fields.get(c)) for c in _SYNAPSE]
        rows.extend([*head, a, b, _cell(n)] for a, b, n in index_map["contacts"])
    used = [k for k, c in enumerate(COLUMNS) if c in REQUIRED or any(row[k] != UNSET for row in rows)]
    table = [[COLUMNS[k] for k in used], *([row[k] for k in used] for row in rows)]
    widths = [max(len(row[k]) for row in table) for k in range(len(used))]
    return "".join(" ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip() + "\n" for row in table)


def _cell(value: Any) -> str:
    return UNSET if value is None else str(value)


def tabulated(data: Mapping[str, Any]) -> dict[str, Any]:
    """Circuit data with its synapses from data (contacts maps) moved into a `synapse_table`, written last.

    A synapse the table cannot hold (a name with a blank, a module, a note) stays.

    Args:
        data: Circuit data, as `Circuit.to_dict` or the importer gives it.

    Returns:
        A copy whose `synapses` keeps only what the table cannot hold (none: no such key).

    Examples:
        >>> data = {"name": "c", "synapses": [{"from": "q", "to": "A", "weight": 1},
        ...                                   {"from": "A", "to": "B", "weight": 1, "map": {"contacts": [["A1", "B1", 2]]}}]}
        >>> table = tabulated(data)
        >>> table["synapses"], list(table)
        ([{'from': 'q', 'to': 'A', 'weight': 1}], ['name', 'synapses', 'synapse_table'])
    """
    rows, kept = [], []
    for synapse in data.get("synapses", []):
        (rows if _tabular(synapse) else kept).append(synapse)
    out = {k: v for k, v in data.items() if k != "synapses" or kept} | ({"synapses": kept} if kept else {})
    return out | ({"synapse_table": table_text(rows)} if rows else {})


def _tabular(synapse: Mapping[str, Any]) -> bool:
    index_map, group = synapse.get("map"), synapse.get("group")
    if not (isinstance(index_map, Mapping) and "contacts" in index_map) or set(synapse) - {*_SYNAPSE, "map"}:
        return False
    groups = group if isinstance(group, list) else [group] if group is not None else []
    names = [synapse["from"], synapse["to"], *groups]
    names += [cell for a, b, _ in index_map["contacts"] for cell in (a, b)]
    return all(isinstance(name, str) and is_table_token(name) for name in names)


def circuit_text(data: Mapping[str, Any]) -> str:
    r"""Circuit data as YAML (libyaml's emitter where installed), its synapse table as a literal block at the end.

    Args:
        data: Circuit data, with or without a `synapse_table` (see `tabulated`).

    Returns:
        The circuit file's text.

    Examples:
        >>> from ncap_graph.language.table import circuit_text
        >>> data = {"name": "c", "neurons": {"A": {"role": "hidden"}}, "synapse_table": "from to pre post count\nA B A1 B1 2\n"}
        >>> print(circuit_text(data), end="")
        name: c
        neurons:
          A: {role: hidden}
        synapse_table: |
          from to pre post count
          A B A1 B1 2
    """
    rest = {k: v for k, v in data.items() if k != "synapse_table"}
    text = yaml.dump(rest, Dumper=_DUMPER, sort_keys=False, default_flow_style=None, width=110, allow_unicode=True)
    table = data.get("synapse_table")
    return text + ("synapse_table: |\n" + "".join(f"  {row}\n" for row in table.splitlines()) if table else "")
