"""Writing an imported circuit: its neurons, signed synapses from data, sharing groups, body synapses and provenance.

`imported` (`importer.py`) selects and classifies the cells and places them along the body; `Writer` turns that
selection into the circuit file's data and text.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from ..language.dump import plain_number
from ..language.errors import CircuitError, CircuitWarning
from ..language.table import circuit_text, tabulated
from ..plumbing import Location
from .body import FORWARD_CIRCUIT, MUSCLE_CLASSES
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

__all__ = ["Cell", "Writer"]


@dataclass
class Cell:
    """A selected cell, as `imported` classified it.

    Attributes:
        name: The cell's name in the data (VB01).
        cls: Its class (VB).
        index: Its index along the body, from a class rule's `index` group; None for a class that does not repeat.
        muscle: Whether it is a body-wall muscle.

    Examples:
        >>> from ncap_graph.data.writer import Cell
        >>> Cell("VB01", "VB", 1, muscle=False)
        Cell(name='VB01', cls='VB', index=1, muscle=False)
    """

    name: str
    cls: str
    index: int | None  # along the body, from a rule's `index` group
    muscle: bool


class Writer:
    """Builds the circuit's YAML data and text from the selected cells, their classes and body positions.

    Args:
        connectome: The wiring.
        options: The import's options, resolved (`imported` fills in the selection, drive and proprioception).
        cells: The selected cells and every body-wall muscle, by name.
        by_class: The same cells, by class.
        positions: Each per-joint class's cells' body positions, head 0 to tail 1.

    Examples:
        >>> from ncap_graph.data.datasets import Connectome
        >>> from ncap_graph.data.options import ImportOptions
        >>> from ncap_graph.data.writer import Cell, Writer
        >>> wiring = Connectome(["DB01", "MDL01", "MVL01"], source="a demo")
        >>> wiring.chemical[("DB01", "MDL01")] = 3.0
        >>> cells = {"DB01": Cell("DB01", "DB", 1, False), "MDL01": Cell("MDL01", "MD", 1, True),
        ...          "MVL01": Cell("MVL01", "MV", 1, True)}
        >>> by_class = {"DB": [cells["DB01"]], "MD": [cells["MDL01"]], "MV": [cells["MVL01"]]}
        >>> options = ImportOptions(name="demo", cells=["DB*"], drive=[], proprioception={})
        >>> writer = Writer(wiring, options, cells, by_class, {"DB01": 0.0, "MDL01": 0.0, "MVL01": 0.0})
        >>> [(s["from"], s["to"]) for s in writer.data()["synapses"]]
        [('DB', 'MD'), ('q', 'q_d'), ('q', 'q_v'), ('MD', 'torque'), ('MV', 'torque')]
    """

    def __init__(self, connectome: Connectome, options: ImportOptions, cells: Mapping[str, Cell],
                 by_class: Mapping[str, list[Cell]], positions: Mapping[str, float]):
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
        """The circuit file's data, in the language's YAML structure.

        Returns:
            The mappings and lists of a circuit file (for `load_circuit_data`).

        Raises:
            CircuitError: A sign override names a class pair without chemical synapses.
        """
        kinds = (("chemical", self.connectome.chemical), ("electrical", self.connectome.electrical))
        self.mean_count = {kind: _mean(n for (a, b), n in pairs.items() if a in self.cells and b in self.cells)
                           for kind, pairs in kinds}
        chemical, electrical = self._chemical_pairs(), self._electrical_pairs()
        self.sharing = self._make_sharing(len(chemical) + len(electrical))
        self.groups = self.sharing.groups
        neurons = self._neurons()
        for (pre, post), contacts in chemical.items():
            self._add(pre, post, "chemical", self._sign(pre, post), [[a, b, plain_number(n)] for (a, b), n in contacts.items()])
        for (pre, post), contacts in electrical.items():
            self._add(pre, post, "electrical", "positive", contacts)
        unused = sorted(set(self.options.pair_signs) - {(s["from"], s["to"]) for s in self.synapses if "kind" not in s})
        if unused:
            raise CircuitError(Location(None, None, "--pair-sign"), f"{':'.join(unused[0])}: the selection has no chemical "
                               f"synapse from {unused[0][0]} to {unused[0][1]}", "a sign override needs synapses to sign")
        self._body_synapses()
        if self.unknown:
            warnings.warn(CircuitWarning(
                f"{len(self.unknown)} presynaptic cells have no transmitter sign ({', '.join(sorted(self.unknown)[:8])}"
                f"{', ...' if len(self.unknown) > 8 else ''}): their synapses are unsigned"), stacklevel=3)
        return {
            "name": self.options.name or "imported",
            "description": self._description(),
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
        """`data` as the file's text, its provenance in a comment header first, its synapses from data a table if asked.

        Args:
            data: What `data()` returned.

        Returns:
            The file's text.
        """
        contacts = sum(len(s["map"]["contacts"]) for s in self.synapses if isinstance(s.get("map"), dict))
        table = self.options.synapses == "table" or (self.options.synapses == "auto" and contacts > TABLE_ABOVE)
        header = "\n".join(f"# {line}".rstrip() for line in self._header())
        return header + "\n" + circuit_text(tabulated(data) if table else data)

    def _header(self) -> list[str]:
        """The provenance comment's lines: source, command, selection, counts, rules, sharing and signs."""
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
                + (f", folds {', '.join(self.sharing.folds)}" if self.sharing.folds else "") + f"; {self._prior()}",
                f"signs: {'learnt' if o.learn_signs else _table(o.signs)}"]

    def _prior(self) -> str:
        """How the gains start: which classes begin inactive, and at what gain."""
        inactive = sorted({c.cls for c in self.cells.values() if not c.muscle} - self.sharing.active)
        if not inactive or self.sharing.rule == "fixed":
            return "every class's gains start at +-1"
        outside = f"from {len(inactive)} classes outside {', '.join(sorted(self.sharing.active))}"
        if self.sharing.rule == "type":
            return f"chemical synapses {outside} carry a fixed factor {self.options.inactive_gain:g}"
        return f"gains {outside} start at +-{self.options.inactive_gain:g}"

    def _description(self) -> str:
        """The circuit's description: what was selected, how it is weighted, signed and bound to the body."""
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

    def _neurons(self) -> dict[str, Any]:
        """The neuron classes: the body's inputs and stretch units, each selected class, and the torque outputs."""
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

    def _make_sharing(self, class_pairs: int) -> Sharing:
        """The sharing rule in force (`auto` resolved by the class-pair count), its folds and its active classes."""
        o = self.options
        neurons = [name for name, members in self.by_class.items() if not members[0].muscle]
        rule = o.sharing
        if rule == "auto":
            body = 2 * len(o.proprioception)
            rule = "class" if class_pairs + body <= AUTO_MAX_PARAMETERS else "factorised"
        signs = {name: self._class_sign(name) for name in neurons}
        folds = o.folds if o.folds is not None else ["dv"] if rule == "factorised" else []
        fold = dv_folds(list(self.by_class), signs) if "dv" in folds else {}
        fold.update(explicit_folds([f for f in folds if f != "dv"], list(self.by_class), signs))
        forward = [name for name in FORWARD_CIRCUIT if name in neurons]
        active = o.active if o.active is not None else forward or neurons
        check_active(active, list(self.by_class))
        labels: dict[str, str] = {}  # a class's transmitter or cell type, for the rules that share by them
        if rule == "transmitter":
            labels = {name: self._transmitter(name) for name in neurons}
        elif rule == "type":
            cells = {name: [c.name for c in members] for name, members in self.by_class.items()}
            labels = class_types(cells, MUSCLE_CLASSES, read_cell_types(o.cell_types), str(o.cell_types))
        return Sharing(rule, tuple(folds), fold, frozenset(active), o.inactive_gain, labels)

    def _chemical_pairs(self) -> dict[tuple[str, str], dict[tuple[str, str], float]]:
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

    def _electrical_pairs(self) -> dict[tuple[str, str], list[list[Any]]]:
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

    def _sign(self, pre: str, post: str) -> str:
        """A chemical class pair's sign: learnt (unsigned), an override, else the presynaptic class's."""
        if self.options.learn_signs:
            return "unsigned"
        if (pre, post) in self.options.pair_signs:
            return self.options.pair_signs[pre, post]
        return self._class_sign(pre)

    def _class_sign(self, pre: str) -> str:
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

    def _transmitter(self, cls: str) -> str:
        """A class's transmitters as a name part (e.g. Acetylcholine), `unknown` where the data has none."""
        found = sorted({t for c in self.by_class[cls] for t in self.connectome.transmitters.get(c.name, ())})
        return re.sub(r"\W", "_", "_".join(found)) if found else "unknown"

    def _add(self, pre: str, post: str, kind: str, sign: str, contacts: list[list[Any]]) -> None:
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

    def _body_synapses(self) -> None:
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

