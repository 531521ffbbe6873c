"""Class rules: from cell names to classes, and to positions along the body for cells that repeat.

An ordered list of regular expressions whose named group `class` names a cell's class; a rule with an `index`
group marks cells that repeat along the body (VB01..VB11, MDL01..MDL24), which become `per: joint` classes. A cell
that no rule matches loses a final L or R when its mirror cell exists (AVBL, AVBR -> AVB), else is a class of its
own.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from ..language.errors import CircuitError
from ..plumbing import Location

__all__ = ["DEFAULT_RULES", "classify"]

DEFAULT_RULES: tuple[str, ...] = (
    r"^(?P<class>AS|DA|DB|DD|VA|VB|VC|VD)(?P<index>\d+)$",  # ventral-cord motor neurons, numbered head to tail
    r"^(?P<class>M[DV])[LR](?P<index>\d+)$",  # body-wall muscles: dorsal / ventral, left and right, 24 along the body
)


def classify(cells: Sequence[str], rules: Sequence[str]) -> dict[str, tuple[str, int | None]]:
    """Each cell's (class, index along the body or None).

    Args:
        cells: The cell names.
        rules: Regular expressions, tried in order, with a `class` group and for repeating cells an `index` group.

    Returns:
        Cell -> (class, index); a cell no rule matches loses a final L or R where its mirror cell exists.

    Raises:
        CircuitError: A rule is not a regular expression, has no `class` group, or its `index` is not digits.

    Examples:
        >>> classify(["VB01", "VB11", "AVBL", "AVBR", "AVL"], DEFAULT_RULES)
        {'VB01': ('VB', 1), 'VB11': ('VB', 11), 'AVBL': ('AVB', None), 'AVBR': ('AVB', None), 'AVL': ('AVL', None)}
    """
    compiled = []
    for rule in rules:
        try:
            pattern = re.compile(rule)
        except re.error as error:
            raise CircuitError(Location(None, None, "class rule"), f"'{rule}' is not a regular expression: {error}") from None
        if "class" not in pattern.groupindex:
            raise CircuitError(Location(None, None, "class rule"), f"'{rule}' has no (?P<class>...) group")
        compiled.append(pattern)
    names = set(cells)
    out: dict[str, tuple[str, int | None]] = {}
    for cell in cells:
        match = next((m for m in (p.match(cell) for p in compiled) if m), None)
        if match is not None:
            index = match.groupdict().get("index")
            if index and not index.isdigit():
                raise CircuitError(Location(None, None, "class rule"), f"rule '{match.re.pattern}' gives {cell} the index "
                                   f"'{index}'", "the (?P<index>...) group must match digits, the position along the body")
            out[cell] = (match.group("class"), int(index) if index else None)
        elif cell[-1:] in ("L", "R") and cell[:-1] + {"L": "R", "R": "L"}[cell[-1]] in names:
            out[cell] = (cell[:-1], None)
        else:
            out[cell] = (cell, None)
    return out
