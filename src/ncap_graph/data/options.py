"""The options of an import: what `ncap-import`'s flags set, with their defaults."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .classes import DEFAULT_RULES
from .sharing import CELL_TYPES

__all__ = ["DEFAULT_SIGNS", "TABLE_ABOVE", "ImportOptions"]

TABLE_ABOVE = 10_000  # contacts: a larger connectome's synapses are written as a table, which YAML reads ~10x faster
DEFAULT_SIGNS: dict[str, str] = {"GABA": "inhibitory", "Acetylcholine": "excitatory", "Glutamate": "excitatory"}


@dataclass
class ImportOptions:
    """How `import_circuit` turns wiring into a circuit; each field is the `ncap-import` option of its name.

    Attributes:
        cells: Glob patterns on cell or class names to import; None: the ventral-cord motor circuit where the data
            has it (see `body.default_cells`), else every cell. Body-wall muscles are added for the body.
        exclude: Glob patterns of cells or classes to leave out.
        rules: Class rules, tried in order (see `classes`).
        dorsal_muscles: Cells that are the body's dorsal muscles, for wiring without C. elegans muscle names.
        ventral_muscles: The same for the ventral muscles.
        sharing: A rule of `sharing.RULES`: auto, class, factorised, transmitter, type or fixed.
        folds: `dv` and/or `NAME=A,B` folds; None: `dv` with factorised sharing.
        active: Classes whose gains start at +-1; None: the forward-locomotion circuit (AVB, DB, VB) where selected,
            else every class.
        inactive_gain: The other classes' starting gain magnitude (with the type rule: their synapses' factor).
        cell_types: The type rule's table, a CSV of `cell,type` rows.
        signs: Transmitter -> sign (excitatory, inhibitory or unsigned).
        pair_signs: (pre class, post class) -> sign, overriding the transmitter's.
        learn_signs: Every chemical group unsigned: the signs are learnt, not taken from the data.
        gap_junctions: Keep the electrical synapses.
        drive: Classes at rest 1 (tonically active); None: AVB where selected.
        proprioception: Class -> the side whose stretch it senses; None: NCAP's B-neurons where selected.
        oscillators: NCAP's head oscillators onto the first joint's proprioceptive classes, on by default.
        tau: Every neuron class's time constant, s (0.003: a tenth of a control step).
        substeps: Integration substeps per control step (10: a neuron follows its input within the step).
        learn_tau: A learnable time constant per class (a positive group) instead of a fixed one.
        strength: A typical chemical contact's initial weight between neurons, over the mean count.
        gap_strength: A typical gap junction's initial conductance, over the mean count.
        nmj_strength: A typical neuromuscular synapse's initial weight, over the mean count.
        muscles: `joint`: a motor neuron drives its own joint's muscles; `cell`: each synapse its muscle's joint.
        synapses: `list`, `table` (a `synapse_table` row per contact) or `auto`: the table above `TABLE_ABOVE`.
        name: The circuit's name.
        command: The command line that wrote the file, for its header.

    Examples:
        >>> from ncap_graph.data.options import ImportOptions
        >>> options = ImportOptions(cells=["VB*", "DB*"], sharing="factorised", name="cord")
        >>> options.sharing, options.tau, options.signs["GABA"], options.cell_types.name
        ('factorised', 0.003, 'inhibitory', 'cell_types.csv')
    """

    cells: Sequence[str] | None = None  # glob patterns on cell or class names; None: see `default_cells`
    exclude: Sequence[str] = ()
    rules: Sequence[str] = DEFAULT_RULES
    # cells (glob patterns) that are the body's dorsal / ventral muscles, for wiring without C. elegans muscle names
    dorsal_muscles: Sequence[str] = ()
    ventral_muscles: Sequence[str] = ()
    sharing: str = "auto"  # a rule of `sharing.RULES`
    folds: Sequence[str] | None = None  # "dv" and/or NAME=A,B folds; None: dv when the rule is factorised
    active: Sequence[str] | None = None  # classes whose gains start at +-1; None: FORWARD_CIRCUIT's (else every class)
    inactive_gain: float = 0.25  # the other classes' gains start at +-inactive_gain (see `sharing`)
    cell_types: str | Path = CELL_TYPES  # the type rule's table, CSV cell,type
    signs: Mapping[str, str] = field(default_factory=lambda: dict(DEFAULT_SIGNS))  # transmitter -> sign
    pair_signs: Mapping[tuple[str, str], str] = field(default_factory=dict)  # (pre class, post class) -> sign
    learn_signs: bool = False  # every chemical group unsigned: the signs are learnt, not taken from data
    gap_junctions: bool = True
    drive: Sequence[str] | None = None  # classes at rest 1; None: AVB where selected
    proprioception: Mapping[str, str] | None = None  # class -> side sensing stretch; None: NCAP_PROPRIOCEPTION's selected
    oscillators: bool = True  # NCAP's head oscillators onto the first joint's proprioceptive classes
    # Fast neurons on substeps: each follows its input within the control step, as NCAP's memoryless ones do; at one
    # substep a leaky neuron answers a step late, which costs the trained circuit ~45 points (docs/whole-worm.md)
    tau: float = 0.003  # time constant of every neuron class, s
    substeps: int = 10  # integration substeps per 0.03 s control step
    learn_tau: bool = False  # a learnable time constant per class (a positive group) instead of a fixed one
    strength: float = 0.1  # a typical chemical contact's initial weight between neurons (over the mean count)
    gap_strength: float = 0.01  # a typical gap junction's initial conductance (over the mean count)
    nmj_strength: float = 3.0  # a typical neuromuscular synapse's initial weight (over the mean count)
    muscles: str = "joint"  # "joint": a motor neuron drives its own joint's muscles; "cell": each muscle's joint
    synapses: str = "auto"  # "list", "table" (a synapse_table row per contact) or "auto": the table above TABLE_ABOVE
    name: str = ""
    command: str = ""  # the command line that wrote the file, for its header
