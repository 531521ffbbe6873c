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
from collections.abc import Mapping
from typing import Any

from ..language.errors import CircuitError
from ..plumbing import Location, did_you_mean, without_cycle_collection
from .body import (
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
from .options import ImportOptions
from .writer import Cell, Writer

__all__ = ["import_circuit", "imported"]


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
    cells = {c: Cell(c, *classes[c], muscle=classes[c][0] in MUSCLE_CLASSES) for c in selected}
    cells.update({c: Cell(c, *classes[c], muscle=True) for c in connectome.cells if classes[c][0] in MUSCLE_CLASSES})
    missing = [m for m in MUSCLE_CLASSES if not any(c.cls == m for c in cells.values())]
    if missing:
        raise CircuitError(Location(None, None, "dataset"), f"the dataset has no body-wall muscles of class '{missing[0]}'",
                           "the swimmer body needs dorsal and ventral muscles: C. elegans names (MDL/MDR, MVL/MVR 01-24), or "
                           "cells named with --dorsal-muscles and --ventral-muscles")
    by_class: dict[str, list[Cell]] = {}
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
    writer = Writer(connectome, options, cells, by_class, positions)
    data = writer.data()
    return data, writer.text(data)


_BODY_NAMES = {"q", "q_d", "q_v", "osc_d", "osc_v", "torque"}


def _check_pair_signs(options: ImportOptions, by_class: Mapping[str, list[Cell]]) -> None:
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


def _positions(connectome: Connectome, cells: Mapping[str, Cell], by_class: Mapping[str, list[Cell]]) -> dict[str, float]:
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
