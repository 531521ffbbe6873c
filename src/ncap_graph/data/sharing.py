"""Sharing rules: which learnable gains an imported synapse's weight (its count from data times a scale) is made of.

- `class`: one gain per (pre class, post class, kind), as flyvis shares per cell-type pair. Exact, but a whole
  connectome has thousands of class pairs (Cook 2019: 2,075 chemical, 658 electrical).
- `factorised`: a chemical weight is count x out[pre class] x in[post class]: the presynaptic gain carries the
  transmitter's sign, the postsynaptic one is positive (the language's `group: [out_X, in_Y]`); gap junctions share
  one conductance gain. A whole connectome in a few hundred parameters.
- `transmitter`: one gain per (presynaptic transmitter, post class), gap junctions one per class pair.
- `type`: one gain per (pre cell type, post cell type, sign), gap junctions one per type pair: the coarsest rule,
  a few dozen gains for a whole connectome. Types (sensory, interneuron, motor, pharyngeal, unknown; muscles are
  `muscle`) come from `cell_types.csv`, Cook 2019's grouping as cect records it (`scripts/cell_types.py`), or a
  user's table (`--cell-types`). A type's gain is shared by classes the prior keeps active and classes it rests,
  so the prior is in the synapses' fixed scale instead: a resting class's chemical synapses carry `inactive_gain`.
- `fixed`: no learnable synapse (count x sign x strength); `auto`: `class` while it gives at most
  `AUTO_MAX_PARAMETERS` parameters, else `factorised` with dorsal/ventral folds.

Folds name classes alike for sharing only (each keeps its units and wiring): `dv` folds every pair of classes that
differ by a dorsal/ventral letter (SMDD + SMDV -> SMD, DA + VA -> A, MD + MV -> M) and agree in sign; `NAME=A,B`
folds the named classes. L/R cells are already one class (the class rules).

The prior: gains of synapses from classes outside `active` (by default the ventral-cord motor circuit, where
selected) start at `inactive_gain` x their sign. At gain 1 the nerve ring, whose synapses the transmitter rule makes
mostly excitatory, excites itself into a tonic state that drives both sides' muscles alike and the body does not
undulate (whole Cook 2019: 23.7); at 0.25 the ring rests, the motor circuit swims (772) and training may raise them.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..language.errors import CircuitError
from ..plumbing import Location, did_you_mean
from .datasets import csv_rows

__all__ = ["AUTO_MAX_PARAMETERS", "CELL_TYPES", "RULES", "Sharing", "class_types", "dv_folds", "explicit_folds",
           "read_cell_types"]

RULES = ("auto", "class", "factorised", "transmitter", "type", "fixed")
CELL_TYPES = Path(__file__).resolve().parent / "cell_types.csv"
UNTYPED = "other"
AUTO_MAX_PARAMETERS = 300


@dataclass
class Sharing:
    """The groups of one import: created as synapses ask for them, with their docs and the rule that made them.

    Attributes:
        rule: The sharing rule in force, resolved (not `auto`): class, factorised, transmitter, type or fixed.
        folds: The folds asked for (`dv`, `NAME=A,B`), as the file's header records them.
        fold: Class -> the name it shares its gains under (folded classes only).
        active: The classes whose synapses' gains start at +-1 (the prior).
        inactive_gain: The other classes' starting gain magnitude.
        labels: Class -> its transmitter (transmitter rule) or cell type (type rule).
        groups: The groups made so far, by name: sign, init, doc and the rule that made each.

    Examples:
        Factorised sharing with the dorsal and ventral B-neurons folded, AVA outside the active motor circuit:

        >>> from ncap_graph.data.sharing import Sharing
        >>> sharing = Sharing("factorised", ("dv",), {"DB": "B", "VB": "B"}, frozenset({"DB", "VB"}), 0.25)
        >>> sharing.chemical("DB", "MD", "excitatory", "DB -> MD"), sharing.chemical("AVA", "VB", "excitatory", "AVA -> VB")
        (['out_B', 'in_MD'], ['out_AVA', 'in_B'])
        >>> {name: group["init"] for name, group in sharing.groups.items()}
        {'out_B': 1.0, 'in_MD': 1.0, 'out_AVA': 0.25, 'in_B': 1.0}
    """

    rule: str  # resolved: not auto
    folds: tuple[str, ...]  # the folds asked for ("dv", NAME=A,B), as the file's header records them
    fold: Mapping[str, str]  # class -> the name it shares under (folded classes only)
    active: frozenset[str]
    inactive_gain: float
    labels: Mapping[str, str] = field(default_factory=dict)  # class -> its transmitter (transmitter) or cell type (type)
    groups: dict[str, dict[str, Any]] = field(default_factory=dict)

    def shared(self, cls: str) -> str:
        """The class whose gains `cls` shares: itself, or the one a fold merges it into.

        Args:
            cls: A class name.

        Returns:
            The name its gains are shared under.
        """
        return self.fold.get(cls, cls)

    def start(self, sign: str, pre: str | None) -> float:
        """A gain's initial value: +-1 by sign, times `inactive_gain` when it is a synapse from an inactive class.

        Args:
            sign: The gain's sign (inhibitory starts negative).
            pre: The presynaptic class, or None for a gain the prior does not scale.

        Returns:
            The initial value.
        """
        value = -1.0 if sign == "inhibitory" else 1.0
        return value * self.inactive_gain if pre is not None and pre not in self.active else value

    def add(self, name: str, sign: str, init: float, doc: str, rule: str) -> str:
        """Register the group `name` (the first registration wins) and return its name.

        Args:
            name: The group's name.
            sign: Its sign.
            init: Its initial value.
            doc: Its documentation, for the circuit file.
            rule: The sharing rule that made it, for the circuit file.

        Returns:
            `name`.
        """
        self.groups.setdefault(name, {"sign": sign, "init": init, "doc": doc, "rule": rule})
        return name

    def chemical(self, pre: str, post: str, sign: str, doc: str) -> str | list[str]:
        """The group (or the product of groups) of the chemical synapse pre -> post.

        Args:
            pre: The presynaptic class.
            post: The postsynaptic class (or muscle class).
            sign: The synapse's sign.
            doc: The group's documentation where the rule makes one per class pair.

        Returns:
            The group's name, or for factorised sharing the presynaptic and postsynaptic gains' names.
        """
        a, b = self.shared(pre), self.shared(post)
        if self.rule == "factorised":
            return [self.add(f"out_{a}", sign, self.start(sign, pre), f"{a}'s presynaptic gain", "presynaptic class"),
                    self.add(f"in_{b}", "positive", 1.0, f"{b}'s postsynaptic gain", "postsynaptic class")]
        if self.rule == "transmitter":
            label = self.labels.get(pre, "unknown")
            return self.add(f"{label}_{b}" + ("" if sign != "unsigned" else "_unsigned"), sign, self.start(sign, None),
                            f"{label} synapses onto {b}", "transmitter x class")
        if self.rule == "type":
            x, y = self.labels[pre], self.labels[post]
            return self.add(f"{x}_{y}_{sign}", sign, self.start(sign, None), f"{sign} synapses from {x} onto {y} cells",
                            "cell type pair")
        return self.add(f"{a}_{b}", sign, self.start(sign, pre), doc, "class pair")

    def electrical(self, a: str, b: str, doc: str) -> str:
        """The conductance group of a gap junction between classes `a` and `b`.

        Args:
            a: One class.
            b: The other class.
            doc: The group's documentation where the rule makes one per class pair.

        Returns:
            The group's name.
        """
        if self.rule == "factorised":
            return self.add("gap", "positive", 1.0, "every gap junction's conductance gain", "gap junctions")
        if self.rule == "type":
            x, y = sorted((self.labels[a], self.labels[b]))
            return self.add(f"{x}_{y}_gap", "positive", 1.0, f"gap junctions between {x} and {y} cells", "cell type pair")
        x, y = sorted((self.shared(a), self.shared(b)))
        return self.add(f"{x}_{y}_gap", "positive", 1.0, doc, "class pair")

    def body(self, kind: str, cls: str, doc: str) -> str:
        """NCAP's proprioception or head oscillator onto a class (`kind` prop or osc), folded as the classes are.

        Args:
            kind: 'prop' (proprioception) or 'osc' (the head oscillator).
            cls: The class it drives.
            doc: The group's documentation.

        Returns:
            The group's name.
        """
        rule = {"prop": "proprioception", "osc": "head oscillator"}[kind]
        return self.add(f"{kind}_{self.shared(cls)}", "excitatory", 1.0, doc, rule)


def dv_folds(classes: Sequence[str], signs: Mapping[str, str]) -> dict[str, str]:
    """Pairs of classes that differ by one dorsal/ventral letter, first (DA/VA) or last (SMDD/SMDV), same sign.

    Args:
        classes: The selected class names.
        signs: Each class's sign (a pair folds only where the signs agree; a class not given has none).

    Returns:
        Class -> the name it shares under: the stem, or `STEM_dv` where the stem is itself a class.

    Examples:
        >>> dv_folds(["DA", "VA", "SMDD", "SMDV", "DD", "VD", "AVB"], {"DD": "inhibitory", "VD": "inhibitory"})
        {'DA': 'A', 'VA': 'A', 'SMDD': 'SMD', 'SMDV': 'SMD', 'DD': 'D', 'VD': 'D'}
    """
    names, out = set(classes), {}
    for cls in classes:
        for stem, ventral in ((cls[1:], "V" + cls[1:]) if cls.startswith("D") else (None, None),
                              (cls[:-1], cls[:-1] + "V") if cls.endswith("D") else (None, None)):
            if stem and cls not in out and ventral in names and signs.get(cls) == signs.get(ventral):
                name = stem if stem not in names else f"{stem}_dv"  # RMED + RMEV beside the lateral RME
                out[cls] = out[ventral] = name
    return out


def explicit_folds(specs: Sequence[str], classes: Sequence[str], signs: Mapping[str, str]) -> dict[str, str]:
    """`NAME=A,B,...` folds: each member a selected class, at least two, of one sign.

    Args:
        specs: The folds, `NAME=CLASS,CLASS,...` each.
        classes: The selected class names.
        signs: Each class's sign.

    Returns:
        Class -> the name it shares under.

    Raises:
        CircuitError: A fold is malformed, names a class not selected or folded already, has one member, or mixes signs.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.sharing import explicit_folds
        >>> explicit_folds(["SMD=SMDD,SMDV"], ["SMDD", "SMDV", "AVB"], {})
        {'SMDD': 'SMD', 'SMDV': 'SMD'}
        >>> try:
        ...     explicit_folds(["SMD=SMDD"], ["SMDD", "SMDV"], {})
        ... except ng.CircuitError as error:
        ...     print(error)
        --fold: SMD=SMDD: a fold of one class leaves its other side unmatched (name both sides, e.g. SMD=SMDD,SMDV)
    """
    out: dict[str, str] = {}
    for spec in specs:
        where = Location(None, None, "--fold")
        name, _, members = spec.partition("=")
        listed = [m.strip() for m in members.split(",") if m.strip()]
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name.strip()) or not listed:
            raise CircuitError(where, f"'{spec}' is not a fold", "write NAME=CLASS,CLASS (e.g. SMD=SMDD,SMDV), or dv")
        for member in listed:
            if member not in classes:
                raise CircuitError(where, f"{spec}: '{member}' names no selected class", did_you_mean(member, classes))
            if member in out:
                raise CircuitError(where, f"{spec}: '{member}' is already folded into '{out[member]}'")
        if len(listed) < 2:
            raise CircuitError(where, f"{spec}: a fold of one class leaves its other side unmatched",
                               "name both sides, e.g. SMD=SMDD,SMDV")
        if len({signs.get(m) for m in listed}) > 1:
            mixed = ", ".join(f"{m} {signs.get(m)}" for m in listed)
            raise CircuitError(where, f"{spec}: folds classes of different signs ({mixed})",
                               "a shared gain has one sign: fold classes of one transmitter sign")
        out.update(dict.fromkeys(listed, name.strip()))
    return out


def check_active(active: Sequence[str], classes: Sequence[str]) -> None:
    """Fail on an `--active` class that is not selected."""
    for name in active:
        if name not in classes:
            raise CircuitError(Location(None, None, "--active"), f"'{name}' names no selected class",
                               did_you_mean(name, classes))


def read_cell_types(path: str | Path) -> dict[str, str]:
    """A cell-type table: CSV with columns `cell` and `type`, one row per cell; each mistake is located.

    Args:
        path: The CSV file (`CELL_TYPES`: the shipped one).

    Returns:
        Cell -> its type.

    Raises:
        CircuitError: The file is unreadable, its header lacks `cell` or `type`, a row has no cell or a type that is not a
            word, or a cell is typed twice.

    Examples:
        >>> types = read_cell_types(CELL_TYPES)  # Cook 2019's neuron types, shipped with the package
        >>> types["AVBL"], types["DB1"], types["ASEL"]
        ('interneuron', 'motor', 'sensory')
    """
    types: dict[str, str] = {}
    for line, row in csv_rows(path, "cell-type table", ("cell", "type"), "the header must name cell and type"):
        cell, cell_type = row["cell"], row["type"]
        if not cell or not re.fullmatch(r"[A-Za-z][A-Za-z0-9]*", cell_type):
            raise CircuitError(Location(str(path), line, "type" if cell else "cell"),
                               f"expected a cell and a type (a word of letters and digits), got {cell!r}, {cell_type!r}")
        if cell in types:
            raise CircuitError(Location(str(path), line, "cell"), f"cell '{cell}' is typed twice")
        types[cell] = cell_type
    return types


def class_types(by_class: Mapping[str, Sequence[str]], muscles: Sequence[str], table: Mapping[str, str],
                source: str) -> dict[str, str]:
    """Each class's cell type: its cells' (muscles `muscle`), or `other` where they disagree or are not in the table.

    A table that types none of the selected neurons is an error: the rule would have nothing to share by.

    Args:
        by_class: Each class's cells.
        muscles: The muscle classes (typed `muscle`).
        table: Cell -> type (`read_cell_types`).
        source: The table's file, for the error.

    Returns:
        Class -> its cell type.

    Raises:
        CircuitError: No selected neuron has a type in the table.

    Examples:
        >>> from ncap_graph.data.sharing import CELL_TYPES, class_types, read_cell_types
        >>> cells = {"AVB": ["AVBL", "AVBR"], "DB": ["DB1", "DB2"], "MD": ["MDL01"], "X": ["AVBL", "DB1"]}
        >>> class_types(cells, ["MD"], read_cell_types(CELL_TYPES), "cell_types.csv")
        {'AVB': 'interneuron', 'DB': 'motor', 'MD': 'muscle', 'X': 'other'}
    """
    out = {}
    for cls, cells in by_class.items():
        found = {table.get(cell, UNTYPED) for cell in cells}
        out[cls] = "muscle" if cls in muscles else found.pop() if len(found) == 1 else UNTYPED
    if all(t in (UNTYPED, "muscle") for t in out.values()):
        raise CircuitError(Location(None, None, "--sharing type"), f"no selected cell has a type in {source}",
                           "give a table of cell,type rows with --cell-types FILE.csv")
    return out
