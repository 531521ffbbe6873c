"""Binding wiring to the swimmer body.

Which cells are its dorsal and ventral muscles, which cells drive them, and which cells an import takes by default. C. elegans
names bind by themselves; other wiring names its muscles.
"""

from __future__ import annotations

import dataclasses
import fnmatch
import re
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from ..language.errors import CircuitError
from ..plumbing import Location, did_you_mean
from .datasets import Connectome

if TYPE_CHECKING:
    from .options import ImportOptions

__all__ = ["CORD_MOTOR_NEURONS", "CORD_SIDES", "FORWARD_CIRCUIT", "LUMPED_MUSCLES", "MOTOR_CIRCUIT", "MUSCLES_PER_ROW",
           "MUSCLE_CLASSES", "NCAP_PROPRIOCEPTION", "default_cells", "split_lumped_muscles", "with_muscles"]

MUSCLES_PER_ROW = 24
MUSCLE_CLASSES = {"MD": "dorsal", "MV": "ventral"}
NCAP_PROPRIOCEPTION = {"DB": "dorsal", "VB": "ventral"}  # the classes that sense stretch by default, where selected
CORD_MOTOR_NEURONS = ("AS", "DA", "DB", "DD", "VA", "VB", "VD")  # the ventral cord's body-wall motor neuron classes
MOTOR_CIRCUIT = (*CORD_MOTOR_NEURONS, "AVA", "AVB")  # classes: the ventral-cord motor circuit
# the import's prior: the forward-locomotion circuit (B-type motor neurons, their command interneuron) starts at full
# gain, the rest, the backward A-type/AVA and the D-type cross-inhibition among them, resting (docs/whole-worm.md)
FORWARD_CIRCUIT = ("AVB", "DB", "VB")
CORD_SIDES = {"AS": "D", "DA": "D", "DB": "D", "DD": "D", "VA": "V", "VB": "V", "VD": "V"}  # each class: its muscles
LUMPED_MUSCLES = "BWM"  # White 1986's and Varshney 2011's one node for every body-wall muscle


def with_muscles(classes: dict[str, tuple[str, int | None]], cells: Sequence[str],
                  options: ImportOptions) -> dict[str, tuple[str, int | None]]:
    """`classes` with the body's muscles (MD / MV): the cells that `dorsal_muscles` / `ventral_muscles` name.

    Each at the number its name ends in (else its rank in the data, head first): their place along the body.

    Args:
        classes: Each cell's (class, index), as `classify` gives them; updated in place.
        cells: The data's cell names, in its order.
        options: The import's options: their `dorsal_muscles` and `ventral_muscles` patterns.

    Returns:
        `classes`, the named muscles now of class MD or MV.

    Raises:
        CircuitError: A muscle pattern matches no cell.

    Examples:
        >>> from ncap_graph.data.body import with_muscles
        >>> from ncap_graph.data.classes import DEFAULT_RULES, classify
        >>> from ncap_graph.data.options import ImportOptions
        >>> cells = ["n1", "n2", "dm1", "dm2", "vm_head", "vm_tail"]
        >>> options = ImportOptions(dorsal_muscles=["dm*"], ventral_muscles=["vm*"])
        >>> with_muscles(classify(cells, DEFAULT_RULES), cells, options)
        {'n1': ('n1', None), 'n2': ('n2', None), 'dm1': ('MD', 1), 'dm2': ('MD', 2), 'vm_head': ('MV', 1), 'vm_tail': ('MV', 2)}
    """
    for side, patterns, flag in (("MD", options.dorsal_muscles, "--dorsal-muscles"),
                                 ("MV", options.ventral_muscles, "--ventral-muscles")):
        for pattern in patterns:
            if not any(fnmatch.fnmatchcase(c, pattern) for c in cells):
                raise CircuitError(Location(None, None, flag), f"'{pattern}' matches no cell",
                                   did_you_mean(pattern, cells) or "patterns match cell names")
        matched = [c for c in cells if any(fnmatch.fnmatchcase(c, p) for p in patterns)]
        for rank, cell in enumerate(matched, 1):
            digits = re.search(r"(\d+)$", cell)
            classes[cell] = (side, int(digits.group(1)) if digits else rank)
    return classes


def split_lumped_muscles(connectome: Connectome, classes: Mapping[str, tuple[str, int | None]]) -> Connectome:
    """White 1986 and Varshney 2011 give every body-wall muscle as one node, BWM.

    Bind the cord's motor neurons to the body from what the data has: a motor neuron of a dorsal class (AS, DA, DB, DD) synapses
    onto the dorsal muscle at its place along the cord, one of a ventral class (VA, VB, VD) onto the ventral one; its place is its
    rank in its class (numbered head to tail) over the 24 muscle positions, and the muscle is named as that left muscle (MDL05).
    Other cells' synapses onto BWM, and every gap junction with it, are left out and counted.

    Args:
        connectome: Wiring with the one muscle node `LUMPED_MUSCLES`.
        classes: Each cell's (class, index), as `classify` gives them.

    Returns:
        A copy with BWM replaced by the muscles its motor neurons reach, what was left out counted in `left_out`.

    Examples:
        >>> from ncap_graph.data.body import split_lumped_muscles
        >>> from ncap_graph.data.classes import DEFAULT_RULES, classify
        >>> from ncap_graph.data.datasets import Connectome
        >>> wiring = Connectome(["DB01", "DB02", "VB01", "AVBL", "AVBR", "BWM"])
        >>> wiring.chemical.update({("DB01", "BWM"): 3.0, ("DB02", "BWM"): 2.0, ("VB01", "BWM"): 1.0, ("AVBL", "BWM"): 1.0})
        >>> wiring.electrical[("BWM", "DB01")] = 1.0
        >>> split = split_lumped_muscles(wiring, classify(wiring.cells, DEFAULT_RULES))
        >>> split.cells
        ['DB01', 'DB02', 'VB01', 'AVBL', 'AVBR', 'MDL07', 'MDL19', 'MVL13']
        >>> split.chemical  # DB01 and DB02 ranked along the cord's 24 muscle positions
        {('DB01', 'MDL07'): 3.0, ('DB02', 'MDL19'): 2.0, ('VB01', 'MVL13'): 1.0}
        >>> list(split.left_out.values())
        [1, 1]
    """
    members: dict[str, list[str]] = {}
    for cell in connectome.cells:
        cls, index = classes[cell]
        if cls in CORD_SIDES and index is not None:
            members.setdefault(cls, []).append(cell)
    chemical: dict[tuple[str, str], float] = {}
    left = 0
    for (pre, post), count in connectome.chemical.items():
        if post != LUMPED_MUSCLES:
            chemical[pre, post] = count
        elif pre in members.get(classes[pre][0], ()):
            ranked = sorted(members[classes[pre][0]], key=lambda c: classes[c][1])
            place = min(int((ranked.index(pre) + 0.5) / len(ranked) * MUSCLES_PER_ROW), MUSCLES_PER_ROW - 1) + 1
            muscle = f"M{CORD_SIDES[classes[pre][0]]}L{place:02d}"
            chemical[pre, muscle] = chemical.get((pre, muscle), 0.0) + count
        else:
            left += 1
    muscles = sorted({post for _, post in chemical} - set(connectome.cells))
    electrical = {pair: n for pair, n in connectome.electrical.items() if LUMPED_MUSCLES not in pair}
    left_out = {"synapses onto the lumped muscles (BWM) from cells of no cord motor class": left,
                "gap junctions with the lumped muscles": len(connectome.electrical) - len(electrical)}
    return dataclasses.replace(connectome, cells=[c for c in connectome.cells if c != LUMPED_MUSCLES] + muscles,
                               chemical=chemical, electrical=electrical, left_out={**connectome.left_out, **left_out})


def default_cells(connectome: Connectome, classes: Mapping[str, tuple[str, int | None]]) -> list[str]:
    """The cells a circuit is imported from by default.

    The ventral-cord motor circuit (what of it the dataset has) where its motor neurons drive both the dorsal and the ventral
    body-wall muscles; else every cell (a nerve ring, whose head muscles other neurons drive).

    Args:
        connectome: The wiring.
        classes: Each cell's (class, index), as `classify` gives them (muscles included).

    Returns:
        The motor circuit's classes that the data has, or `["*"]` (every cell).

    Examples:
        >>> from ncap_graph.data.body import default_cells
        >>> from ncap_graph.data.classes import DEFAULT_RULES, classify
        >>> from ncap_graph.data.datasets import Connectome
        >>> wiring = Connectome(["DB01", "VB01", "AVBL", "AVBR", "RIAL", "MDL07", "MVL07"])
        >>> wiring.chemical.update({("DB01", "MDL07"): 3.0, ("VB01", "MVL07"): 2.0, ("AVBL", "VB01"): 4.0})
        >>> classes = classify(wiring.cells, DEFAULT_RULES)
        >>> default_cells(wiring, classes)
        ['DB', 'VB', 'AVB']
        >>> del wiring.chemical["VB01", "MVL07"]  # no cord motor neuron drives the ventral muscles: every cell
        >>> default_cells(wiring, classes)
        ['*']
    """
    driven = {classes[post][0] for (pre, post) in connectome.chemical if classes[pre][0] in CORD_MOTOR_NEURONS}
    if not set(MUSCLE_CLASSES) <= driven:
        return ["*"]
    return [p for p in MOTOR_CIRCUIT if any(classes[c][0] == p for c in connectome.cells)]
