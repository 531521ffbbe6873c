"""From published wiring to a circuit file: select, classify and sign cells, lay them along the body, write YAML with provenance.

The rules, each configurable:
- Classes: `classes`' rules, from cell names (VB01..VB11 repeat along the body; AVBL, AVBR -> AVB).
- Body positions (per-joint classes, head 0 to tail 1): a muscle's from its index (of 24); a motor neuron's the
  count-weighted mean index of the body-wall muscles it synapses onto, else its rank in its class. The selected
  neurons' span of the body is stretched over the swimmer's joints, so the body models what the circuit drives.
- Sharing: learnable gains times the synapse count from data (`contacts`); a unit that merges cells gets their mean
  input. The rules (one gain per class pair as flyvis shares per cell-type pair, factorised pre x post gains, per
  transmitter, per cell-type pair, fixed), folds of dorsal/ventral classes and the prior (which classes start
  active) are `sharing`'s.
  Per-unit parameters are the compile-time ablation (`--no-weight-sharing`).
- Signs: from the presynaptic cell's transmitters through a table (GABA inhibitory; acetylcholine and glutamate
  excitatory), with per-class-pair overrides; a cell whose transmitters are unknown or disagree gives unsigned
  synapses, counted in a warning. Receptor-level polarity is not in the data: this is an approximation.
- The swimmer body: body-wall muscles MDL/MDR (dorsal) and MVL/MVR (ventral) become classes `MD` and `MV` per
  joint, torque = MD - MV. A motor neuron drives the muscles of its own joint, as in NCAP and in the repeating
  units of Olivares, Izquierdo & Beer (2021): binned by muscle instead, a neuron's synapses onto the muscles
  of the joint in front of it would feed that joint's own stretch back onto it and latch the body (option
  `muscles: cell` keeps that anatomy, e.g. to show it). NCAP's proprioception (each joint's stretch onto the
  next joint's B-type motor neurons) and head oscillators; tonically driven command cells (rest 1).
"""

from __future__ import annotations

import dataclasses
import difflib
import fnmatch
import re
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from ..language.errors import CircuitError, CircuitWarning
from ..language.spec import plain_number
from ..language.table import circuit_text, tabulated
from ..plumbing import Location, did_you_mean, without_cycle_collection
from .body import (
    FORWARD_CIRCUIT,
    LUMPED_MUSCLES,
    MUSCLE_CLASSES,
    MUSCLES_PER_ROW,
    NCAP_PROPRIOCEPTION,
    default_cells,
    split_lumped_muscles,
    with_muscles,
)
from .classes import classify
from .datasets import Connectome
from .options import TABLE_ABOVE, ImportOptions
from .sharing import (
    AUTO_MAX_PARAMETERS,
    Sharing,
    check_active,
    class_types,
    dv_folds,
    explicit_folds,
    read_cell_types,
)

__all__ = ["import_circuit", "imported"]


@dataclass
class _Cell:
    name: str
    cls: str
    index: int | None  # along the body, from a rule's `index` group
    muscle: bool


def import_circuit(connectome: Connectome, options: ImportOptions) -> str:
    """The circuit file's text: YAML in the circuit language, with its provenance (example: `Connectome`).

    Args:
        connectome: The wiring (`load_connectome`, or made in code).
        options: Which cells, classes, signs, sharing and body binding.

    Returns:
        The file's text; `imported` gives its data too.

    Raises:
        CircuitError: An option names nothing in the data or contradicts it, or the body's muscles are missing.

    Examples:
        >>> from ncap_graph.data.datasets import Connectome
        >>> from ncap_graph.data.importer import import_circuit
        >>> from ncap_graph.data.options import ImportOptions
        >>> wiring = Connectome(["VB01", "VB02", "DB01", "MDL01", "MDL02", "MVL01", "MVL02"], source="a demo")
        >>> wiring.chemical.update({("VB01", "MVL01"): 5.0, ("VB02", "MVL02"): 4.0, ("DB01", "MDL01"): 2.0})
        >>> wiring.transmitters.update({cell: ("Acetylcholine",) for cell in ("VB01", "VB02", "DB01")})
        >>> text = import_circuit(wiring, ImportOptions(name="demo"))
        >>> for line in text.splitlines()[:3]:
        ...     print(line)
        # Imported by ncap-import from a demo. Edit freely; re-import to refresh from data.
        # selection: DB, VB
        # 3 neurons and 4 muscles in 4 classes; 2 chemical and 0 electrical class pairs from data
    """
    return imported(connectome, options)[1]


@without_cycle_collection()
def imported(connectome: Connectome, options: ImportOptions) -> tuple[dict[str, Any], str]:
    """The circuit file's data and its text: the data validates as the text would, without parsing it again.

    Args:
        connectome: The wiring (`load_connectome`, or made in code).
        options: Which cells, classes, signs, sharing and body binding.

    Returns:
        The circuit file's data (for `load_circuit_data`) and its text (for a file), the same circuit.

    Raises:
        CircuitError: An option names nothing in the data or contradicts it, or the body's muscles are missing.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.datasets import Connectome
        >>> from ncap_graph.data.importer import imported
        >>> from ncap_graph.data.options import ImportOptions
        >>> wiring = Connectome(["VB01", "VB02", "DB01", "MDL01", "MDL02", "MVL01", "MVL02"])
        >>> wiring.chemical.update({("VB01", "MVL01"): 5.0, ("VB02", "MVL02"): 4.0, ("DB01", "MDL01"): 2.0})
        >>> wiring.transmitters.update({cell: ("Acetylcholine",) for cell in ("VB01", "VB02", "DB01")})
        >>> data, text = imported(wiring, ImportOptions(name="demo", tau=0.05))
        >>> list(data["groups"])
        ['VB_MV', 'DB_MD', 'prop_DB', 'osc_DB', 'prop_VB', 'osc_VB']
        >>> data["neurons"]["VB"]["tau"], data["neurons"]["VB"]["cells"]
        (0.05, {'VB01': 0.0, 'VB02': 1.0})
        >>> ng.load_circuit_data(data) == ng.load_circuit_text(text)
        True
    """
    classes = with_muscles(classify(connectome.cells, options.rules), connectome.cells, options)
    if LUMPED_MUSCLES in connectome.cells and not any(cls in MUSCLE_CLASSES for cls, _ in classes.values()):
        connectome = split_lumped_muscles(connectome, classes)
        classes = classify(connectome.cells, options.rules)
    if options.cells is None:
        options = dataclasses.replace(options, cells=default_cells(connectome, classes))
    selected = _select(connectome, classes, options)
    cells = {c: _Cell(c, *classes[c], muscle=classes[c][0] in MUSCLE_CLASSES) for c in selected}
    cells.update({c: _Cell(c, *classes[c], muscle=True) for c in connectome.cells if classes[c][0] in MUSCLE_CLASSES})
    missing = [m for m in MUSCLE_CLASSES if not any(c.cls == m for c in cells.values())]
    if missing:
        raise CircuitError(Location(None, None, "dataset"), f"the dataset has no body-wall muscles of class '{missing[0]}'",
                           "the swimmer body needs dorsal and ventral muscles: C. elegans names (MDL/MDR, MVL/MVR 01-24), or "
                           "cells named with --dorsal-muscles and --ventral-muscles")
    by_class: dict[str, list[_Cell]] = {}
    for cell in cells.values():
        by_class.setdefault(cell.cls, []).append(cell)
    for name in by_class:
        if not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", name) or name in _BODY_NAMES:
            raise CircuitError(Location(None, None, "class rule"), f"class '{name}' is not a usable class name",
                               "rename it with a class rule; body names " + ", ".join(sorted(_BODY_NAMES)) + " are taken")
    _check_pair_signs(options, by_class)
    positions = _positions(connectome, cells, by_class)
    neurons = [k for k, v in by_class.items() if not v[0].muscle]
    if options.drive is None:
        options = dataclasses.replace(options, drive=[name for name in ("AVB",) if name in neurons])
    if options.proprioception is None:  # NCAP's B-neurons where the selection has them along the body
        options = dataclasses.replace(options, proprioception={
            name: side for name, side in NCAP_PROPRIOCEPTION.items()
            if name in neurons and all(c.index is not None for c in by_class[name])})
    for option, names in (("drive", options.drive), ("proprioception", list(options.proprioception))):
        for name in names:
            if name not in neurons:
                raise CircuitError(Location(None, None, option), f"'{name}' is not a selected neuron class",
                                   did_you_mean(name, neurons))
            if option == "proprioception" and any(c.index is None for c in by_class[name]):
                raise CircuitError(Location(None, None, option), f"'{name}' does not repeat along the body",
                                   "proprioception reaches a per-joint class (one whose class rule captures an index)")
    writer = _Writer(connectome, options, cells, by_class, positions)
    data = writer.data()
    return data, writer.text(data)


_BODY_NAMES = {"q", "q_d", "q_v", "osc_d", "osc_v", "torque"}


def _check_pair_signs(options: ImportOptions, by_class: Mapping[str, list[_Cell]]) -> None:
    """Each sign override names selected classes with chemical synapses to sign: a typo would be ignored silently."""
    if options.pair_signs and options.learn_signs:
        raise CircuitError(Location(None, None, "--pair-sign"), "signs are learnt (--learn-signs): no pair is signed")
    neurons = [name for name, members in by_class.items() if not members[0].muscle]
    for pre, post in options.pair_signs:
        for name, choices in ((pre, neurons), (post, list(by_class))):
            if name not in choices:
                raise CircuitError(Location(None, None, "--pair-sign"), f"{pre}:{post}: '{name}' is not a selected "
                                   f"{'neuron ' if choices is neurons else ''}class", did_you_mean(name, choices))


def _select(connectome: Connectome, classes: Mapping[str, tuple[str, int | None]], options: ImportOptions) -> list[str]:
    """The cells matching a pattern of `cells` (by name or class) and none of `exclude`; an unmatched pattern is an error."""
    def matches(pattern: str, cell: str) -> bool:
        return fnmatch.fnmatchcase(cell, pattern) or fnmatch.fnmatchcase(classes[cell][0], pattern)

    for option, patterns in (("cells", options.cells), ("exclude", options.exclude)):
        for pattern in patterns:
            if not any(matches(pattern, c) for c in connectome.cells):
                close = difflib.get_close_matches(pattern, {*connectome.cells, *(c for c, _ in classes.values())}, n=3)
                raise CircuitError(Location(None, None, option), f"'{pattern}' matches no cell or class of {connectome.source}",
                                   f"did you mean {' or '.join(close)}?" if close else "patterns match cell or class names")
    chosen = [c for c in connectome.cells if any(matches(p, c) for p in options.cells)
              and not any(matches(p, c) for p in options.exclude) and classes[c][0] not in MUSCLE_CLASSES]
    if not chosen:
        raise CircuitError(Location(None, None, "cells"), "the selection holds no neuron",
                           "name cells or classes, e.g. 'VB*,DB*' (muscles are added for the body)")
    return chosen


def _positions(connectome: Connectome, cells: Mapping[str, _Cell], by_class: Mapping[str, list[_Cell]]) -> dict[str, float]:
    """Body positions of the cells of per-joint classes, head 0 to tail 1 (see the module docstring)."""
    raw: dict[str, float] = {}
    muscle_at = {c.name: c.index - 0.5 for c in cells.values() if c.muscle and c.index is not None}
    onto_muscles: dict[str, list[tuple[float, float]]] = {}  # cell -> (muscle position, count) of its synapses
    for (pre, muscle), n in connectome.chemical.items():
        if muscle in muscle_at:
            onto_muscles.setdefault(pre, []).append((muscle_at[muscle], n))
    for members in by_class.values():
        indexed = sorted((c for c in members if c.index is not None), key=lambda c: c.index)
        for rank, cell in enumerate(indexed):
            if cell.muscle:
                raw[cell.name] = muscle_at[cell.name]
                continue
            innervated = onto_muscles.get(cell.name, [])
            total = sum(n for _, n in innervated)
            raw[cell.name] = (sum(p * n for p, n in innervated) / total if total
                              else (rank + 0.5) / len(indexed) * MUSCLES_PER_ROW)
    neurons = [raw[c] for c in raw if not cells[c].muscle] or list(raw.values())
    low, high = min(neurons), max(neurons)
    span = high - low or float(MUSCLES_PER_ROW)
    return {c: round(min(max((p - low) / span, 0.0), 1.0), 3) for c, p in raw.items()}


class _Writer:
    """Builds the circuit's YAML data and text."""

    def __init__(self, connectome: Connectome, options: ImportOptions, cells: Mapping[str, _Cell],
                 by_class: Mapping[str, list[_Cell]], positions: Mapping[str, float]):
        self.connectome, self.options, self.cells, self.by_class, self.positions = connectome, options, cells, by_class, positions
        self.per_joint = {name: all(c.index is not None for c in members) for name, members in by_class.items()}
        self.synapses: list[dict[str, Any]] = []
        self.unknown: set[str] = set()  # presynaptic cells without a usable transmitter sign
        self.class_signs: dict[str, str] = {}  # a presynaptic class's sign, from its cells' transmitters
        self.given_signs: dict[str, set[str]] = {}  # signs a CSV gives, per presynaptic cell
        for (cell, _), sign in connectome.signs.items():
            self.given_signs.setdefault(cell, set()).add(sign)
        self.dropped: dict[str, int] = {"gap junctions onto muscles": 0, **connectome.left_out}

    def data(self) -> dict[str, Any]:
        """The circuit file's data, in the language's YAML structure."""
        kinds = (("chemical", self.connectome.chemical), ("electrical", self.connectome.electrical))
        self.mean_count = {kind: _mean(n for (a, b), n in pairs.items() if a in self.cells and b in self.cells)
                           for kind, pairs in kinds}
        chemical, electrical = self.chemical_pairs(), self.electrical_pairs()
        self.sharing = self.make_sharing(len(chemical) + len(electrical))
        self.groups = self.sharing.groups
        neurons = self.neurons()
        for (pre, post), contacts in chemical.items():
            self.add(pre, post, "chemical", self.sign(pre, post), [[a, b, plain_number(n)] for (a, b), n in contacts.items()])
        for (pre, post), contacts in electrical.items():
            self.add(pre, post, "electrical", "positive", contacts)
        unused = sorted(set(self.options.pair_signs) - {(s["from"], s["to"]) for s in self.synapses if "kind" not in s})
        if unused:
            raise CircuitError(Location(None, None, "--pair-sign"), f"{':'.join(unused[0])}: the selection has no chemical "
                               f"synapse from {unused[0][0]} to {unused[0][1]}", "a sign override needs synapses to sign")
        self.body_synapses()
        if self.unknown:
            warnings.warn(CircuitWarning(
                f"{len(self.unknown)} presynaptic cells have no transmitter sign ({', '.join(sorted(self.unknown)[:8])}"
                f"{', ...' if len(self.unknown) > 8 else ''}): their synapses are unsigned"), stacklevel=3)
        return {
            "name": self.options.name or "imported",
            "description": self.description(),
            "reference": "; ".join(x for x in (self.connectome.citation, self.connectome.transmitter_source) if x),
            **({"constants": {"oscillator_period": 60},
                "modules": {"head_oscillators": {"default": self.options.oscillators,
                                                 "doc": "a square wave drives the first joint's proprioceptive classes"}}}
               if self.options.proprioception else {}),  # the oscillators drive the proprioceptive classes: none, none
            "integration": {"timestep": 0.03, "substeps": self.options.substeps, "method": "exponential"},
            "neurons": neurons,
            "groups": self.groups,
            "synapses": self.synapses,
        }

    def text(self, data: Mapping[str, Any]) -> str:
        """`data` as the file's text, its provenance in a comment header first, its synapses from data a table if asked."""
        contacts = sum(len(s["map"]["contacts"]) for s in self.synapses if isinstance(s.get("map"), dict))
        table = self.options.synapses == "table" or (self.options.synapses == "auto" and contacts > TABLE_ABOVE)
        header = "\n".join(f"# {line}".rstrip() for line in self.header())
        return header + "\n" + circuit_text(tabulated(data) if table else data)

    def header(self) -> list[str]:
        o, c, rule = self.options, self.connectome, self.sharing.rule
        from_data = [s for s in self.synapses if isinstance(s.get("map"), dict)]
        electrical = sum(1 for s in from_data if s.get("kind") == "electrical")
        return [f"Imported by ncap-import from {c.source}. Edit freely; re-import to refresh from data.",
                *([f"command: {o.command}"] if o.command else []),
                f"selection: {', '.join(o.cells)}" + (f" minus {', '.join(o.exclude)}" if o.exclude else ""),
                f"{sum(not x.muscle for x in self.cells.values())} neurons and {sum(x.muscle for x in self.cells.values())} "
                f"muscles in {len(self.by_class)} classes; {len(from_data) - electrical} chemical and {electrical} "
                "electrical class pairs from data",
                f"class rules: {'; '.join(o.rules)}; then L/R pairs",
                f"sharing: {rule}" + (f" ({o.sharing})" if o.sharing != rule else "")
                + (f", folds {', '.join(self.sharing.folds)}" if self.sharing.folds else "") + f"; {self.prior()}",
                f"signs: {'learnt' if o.learn_signs else _table(o.signs)}"]

    def prior(self) -> str:
        inactive = sorted({c.cls for c in self.cells.values() if not c.muscle} - self.sharing.active)
        if not inactive or self.sharing.rule == "fixed":
            return "every class's gains start at +-1"
        outside = f"from {len(inactive)} classes outside {', '.join(sorted(self.sharing.active))}"
        if self.sharing.rule == "type":
            return f"chemical synapses {outside} carry a fixed factor {self.options.inactive_gain:g}"
        return f"gains {outside} start at +-{self.options.inactive_gain:g}"

    def description(self) -> str:
        o = self.options
        dropped = ", ".join(f"{n} {what}" for what, n in self.dropped.items() if n) or "nothing"
        return (f"Wiring from {self.connectome.source}: the cells matching {', '.join(o.cells)}, grouped into classes, "
                f"their chemical synapses weighted by synapse count x {_RULE_TEXT[self.sharing.rule]} "
                f"({self.sharing.rule} sharing) and signed by the presynaptic transmitter "
                f"({'signs learnt' if o.learn_signs else _table(o.signs)}), gap junctions as conductances "
                f"({'on' if o.gap_junctions else 'off'}). Leaky neurons (tau {'learnable per class' if o.learn_tau else o.tau}"
                f" s, {o.substeps} substeps a control step), graded; body-wall "
                f"muscles per joint, torque = MD - MV; NCAP proprioception onto "
                f"{', '.join(f'{k} ({v})' for k, v in o.proprioception.items()) or 'none'}; "
                f"tonic drive: {', '.join(o.drive) or 'none'}. Left out: {dropped}.")

    def neurons(self) -> dict[str, Any]:
        o = self.options
        oscillators = {
            "osc_d": {"role": "input", "source": "oscillator", "period": "oscillator_period", "phase": "dorsal",
                      "side": "dorsal", "module": "head_oscillators", "label": "o^d"},
            "osc_v": {"role": "input", "source": "oscillator", "period": "oscillator_period", "phase": "ventral",
                      "side": "ventral", "module": "head_oscillators", "label": "o^v"},
        }
        out: dict[str, Any] = {
            "q": {"role": "input", "per": "joint", "source": "joint_angle", "label": "q", "doc": "joint angle / limit"},
            **(oscillators if o.proprioception else {}),
            "q_d": {"role": "hidden", "per": "joint", "activation": "graded", "side": "dorsal", "label": "q^d",
                    "doc": "dorsal stretch"},
            "q_v": {"role": "hidden", "per": "joint", "activation": "graded", "side": "ventral", "label": "q^v",
                    "doc": "ventral stretch"},
        }
        for name, members in self.by_class.items():
            muscle = members[0].muscle
            body: dict[str, Any] = {"role": "hidden"}
            if self.per_joint[name]:
                body["per"] = "joint"
            body["activation"] = "graded"
            if not muscle:
                body["tau"] = f"tau_{name}" if o.learn_tau else o.tau
                if o.learn_tau:
                    self.groups[body["tau"]] = {"sign": "positive", "init": o.tau, "doc": f"{name}'s time constant, s",
                                                "rule": "time constant"}
                if name in o.drive:
                    body["rest"] = 1.0
            side = MUSCLE_CLASSES.get(name) or o.proprioception.get(name)
            if side:
                body["side"] = side
            cells = f"{len(members)} cell{'s' if len(members) > 1 else ''}" + (", tonic drive" if name in o.drive else "")
            body["doc"] = f"body-wall muscles {'dorsal' if name == 'MD' else 'ventral'}, per joint" if muscle else cells
            ordered = sorted(members, key=lambda c: (c.index or 0, c.name))
            body["cells"] = ({c.name: self.positions[c.name] for c in ordered} if self.per_joint[name]
                             else [c.name for c in ordered])
            out[name] = body
        out["torque"] = {"role": "output", "per": "joint", "activation": "identity", "label": "τ",
                         "doc": "joint torque = dorsal - ventral muscle"}
        return out

    def make_sharing(self, class_pairs: int) -> Sharing:
        """The sharing rule in force (`auto` resolved by the class-pair count), its folds and its active classes."""
        o = self.options
        neurons = [name for name, members in self.by_class.items() if not members[0].muscle]
        rule = o.sharing
        if rule == "auto":
            body = 2 * len(o.proprioception)
            rule = "class" if class_pairs + body <= AUTO_MAX_PARAMETERS else "factorised"
        signs = {name: self.class_sign(name) for name in neurons}
        folds = o.folds if o.folds is not None else ["dv"] if rule == "factorised" else []
        fold = dv_folds(list(self.by_class), signs) if "dv" in folds else {}
        fold.update(explicit_folds([f for f in folds if f != "dv"], list(self.by_class), signs))
        forward = [name for name in FORWARD_CIRCUIT if name in neurons]
        active = o.active if o.active is not None else forward or neurons
        check_active(active, list(self.by_class))
        labels: dict[str, str] = {}  # a class's transmitter or cell type, for the rules that share by them
        if rule == "transmitter":
            labels = {name: self.transmitter(name) for name in neurons}
        elif rule == "type":
            cells = {name: [c.name for c in members] for name, members in self.by_class.items()}
            labels = class_types(cells, MUSCLE_CLASSES, read_cell_types(o.cell_types), str(o.cell_types))
        return Sharing(rule, tuple(folds), fold, frozenset(active), o.inactive_gain, labels)

    def chemical_pairs(self) -> dict[tuple[str, str], dict[tuple[str, str], float]]:
        """Chemical contacts per (pre class, post class): (pre cell, post cell or muscle class) -> count."""
        chemical: dict[tuple[str, str], dict[tuple[str, str], float]] = {}
        for (pre, post), count in self.connectome.chemical.items():
            if pre in self.cells and post in self.cells and not self.cells[pre].muscle:
                pair = (self.cells[pre].cls, self.cells[post].cls)
                if self.options.muscles == "joint" and self.cells[post].muscle and self.per_joint[pair[0]]:
                    post = pair[1]  # onto the muscles of the motor neuron's own joint
                contacts = chemical.setdefault(pair, {})
                contacts[pre, post] = contacts.get((pre, post), 0.0) + count
        return chemical

    def electrical_pairs(self) -> dict[tuple[str, str], list[list[Any]]]:
        """Gap-junction contacts per class pair (sorted), muscles left out (counted in `dropped`)."""
        electrical: dict[tuple[str, str], list[list[Any]]] = {}
        if not self.options.gap_junctions:
            return electrical
        for (a, b), count in self.connectome.electrical.items():
            if a not in self.cells or b not in self.cells:
                continue
            if self.cells[a].muscle or self.cells[b].muscle:  # muscles are memoryless here: no state to couple
                self.dropped["gap junctions onto muscles"] += 1
                continue
            pair = tuple(sorted((self.cells[a].cls, self.cells[b].cls)))
            first, second = (a, b) if self.cells[a].cls == pair[0] else (b, a)
            electrical.setdefault(pair, []).append([first, second, plain_number(count)])
        return electrical

    def sign(self, pre: str, post: str) -> str:
        if self.options.learn_signs:
            return "unsigned"
        if (pre, post) in self.options.pair_signs:
            return self.options.pair_signs[pre, post]
        return self.class_sign(pre)

    def class_sign(self, pre: str) -> str:
        """A presynaptic class's sign from its cells' transmitters (unsigned where unknown or mixed)."""
        if self.options.learn_signs:
            return "unsigned"
        if pre not in self.class_signs:
            signs = set()
            for cell in self.by_class[pre]:
                found = self.given_signs.get(cell.name) or {
                    self.options.signs.get(t, "unsigned") for t in self.connectome.transmitters.get(cell.name, ())}
                if len(found) != 1 or "unsigned" in found:
                    self.unknown.add(cell.name)
                    found = {"unsigned"}
                signs |= found
            self.class_signs[pre] = signs.pop() if len(signs) == 1 else "unsigned"
        return self.class_signs[pre]

    def transmitter(self, cls: str) -> str:
        """A class's transmitters as a name part (e.g. Acetylcholine), `unknown` where the data has none."""
        found = sorted({t for c in self.by_class[cls] for t in self.connectome.transmitters.get(c.name, ())})
        return re.sub(r"\W", "_", "_".join(found)) if found else "unknown"

    def add(self, pre: str, post: str, kind: str, sign: str, contacts: list[list[Any]]) -> None:
        """Add a class pair's synapse: weight = count (chemical onto a merged unit: per cell) x `scale` x a gain per class pair.

        `scale` (`strength` over the mean count) starts weights in the data's proportions; gains start at +-1, as NCAP's weights.
        """
        mean = sum(c[2] for c in contacts) / len(contacts)
        electrical = kind == "electrical"
        strength = (self.options.gap_strength if electrical else
                    self.options.nmj_strength if post in MUSCLE_CLASSES else self.options.strength)
        resting = self.sharing.rule == "type" and not electrical and pre not in self.sharing.active  # see `sharing`
        magnitude = float(f"{strength / self.mean_count[kind] * (self.options.inactive_gain if resting else 1):.4g}")
        value = -1.0 if sign == "inhibitory" else 1.0
        entry: dict[str, Any] = {"from": pre, "to": post}
        if electrical:
            entry["kind"] = "electrical"
        entry["map"] = {"contacts": contacts} if electrical else {"contacts": contacts, "normalize": True}
        doc = f"{pre} -> {post} {kind} gain; {len(contacts)} cell pairs, mean count {mean:.3g}"
        if self.sharing.rule == "fixed":
            entry["weight"] = value
        else:
            share = self.sharing
            entry["group"] = share.electrical(pre, post, doc) if electrical else share.chemical(pre, post, sign, doc)
        entry["scale"] = magnitude
        self.synapses.append(entry)

    def body_synapses(self) -> None:
        """Stretch receptors, NCAP's proprioception and head oscillators, and torque from the muscles."""
        body = [{"from": "q", "to": "q_d", "weight": 1, "note": "dorsal stretch = clamp(q, 0, 1)"},
                {"from": "q", "to": "q_v", "weight": -1, "note": "ventral stretch = clamp(-q, 0, 1)"}]
        for cls, side in self.options.proprioception.items():
            stretch = "q_d" if side == "dorsal" else "q_v"
            prop = self.sharing.body("prop", cls, f"the previous joint's stretch onto {self.sharing.shared(cls)}")
            body.append({"from": stretch, "to": cls, "map": "previous", "group": prop,
                         "note": "NCAP proprioception: a bend travels down the body"})
            oscillator = "osc_d" if side == "dorsal" else "osc_v"
            osc = self.sharing.body("osc", cls, f"the head oscillator onto {self.sharing.shared(cls)}")
            body.append({"from": oscillator, "to": cls, "map": "head", "group": osc, "module": "head_oscillators",
                         "note": "starts the wave at the head"})
        body += [{"from": "MD", "to": "torque", "weight": 1}, {"from": "MV", "to": "torque", "weight": -1}]
        self.synapses += body


_RULE_TEXT = {"class": "a learnable gain per class pair", "factorised": "a presynaptic times a postsynaptic class's gain",
              "transmitter": "a learnable gain per transmitter and postsynaptic class", "fixed": "a fixed strength",
              "type": "a learnable gain per pair of cell types"}


def _mean(values: Iterable[float]) -> float:
    values = list(values)
    return sum(values) / len(values) if values else 1.0


def _table(signs: Mapping[str, str]) -> str:
    return ", ".join(f"{t} {s}" for t, s in signs.items())

