"""The circuit spec: small, typed, immutable dataclasses that round-trip to YAML.

A spec describes neuron *classes* (one per joint, or single), learnable parameter *groups*, and
*synapses* between classes with an index map saying which instances connect. It knows nothing of
torch; `instantiate` turns it into a graph of neuron instances for a body of a given length.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal

import yaml

from ..plumbing import Location
from .dump import circuit_dict

__all__ = [
    "ACTIVATIONS",
    "CLAMP_ACTIVATIONS",
    "MAPS",
    "METHODS",
    "ROLES",
    "SIDES",
    "SIGNS",
    "SOURCES",
    "SYNAPSE_KINDS",
    "SYNAPSE_SIGNS",
    "Circuit",
    "Count",
    "Declared",
    "Group",
    "IndexMap",
    "Integration",
    "MapKind",
    "Module",
    "NeuronClass",
    "Role",
    "Sign",
    "Source",
    "SourceKind",
    "Synapse",
]

Role = Literal["input", "hidden", "output"]
Sign = Literal["excitatory", "inhibitory", "unsigned", "positive"]
SourceKind = Literal["joint_angle", "oscillator", "control"]
MapKind = Literal["same", "previous", "next", "head", "first", "all", "pairs", "contacts"]

ROLES: tuple[str, ...] = ("input", "hidden", "output")
SIGNS: tuple[str, ...] = ("excitatory", "inhibitory", "unsigned", "positive")
# Chemical synapses carry a sign; time constants and gap-junction conductances are 'positive' groups.
SYNAPSE_SIGNS: tuple[str, ...] = ("excitatory", "inhibitory", "unsigned")
SYNAPSE_KINDS: tuple[str, ...] = ("chemical", "electrical")
METHODS: tuple[str, ...] = ("exponential", "euler")
SOURCES: tuple[str, ...] = ("joint_angle", "oscillator", "control")
MAPS: tuple[str, ...] = ("same", "previous", "next", "head", "first", "all", "pairs", "contacts")
SIDES: tuple[str, ...] = ("dorsal", "ventral")
# Activations that are clamps run as one fused clamp per layer; the others are applied by mask.
CLAMP_ACTIVATIONS: dict[str, tuple[float, float]] = {
    "graded": (0.0, 1.0),
    "relu": (0.0, float("inf")),
    "identity": (float("-inf"), float("inf")),
}
ACTIVATIONS: tuple[str, ...] = (*CLAMP_ACTIVATIONS, "tanh", "sigmoid")

Number = int | float
Count = int | str  # an integer, or the name of a circuit constant


class Declared:
    """An entry of a circuit file that remembers where it was written.

    So a complaint about it, found at any stage, names that place: its own file, line and key, also where it came from an
    `extends` base. Neuron classes, groups and synapses are declared entries.

    Attributes:
        at: Where it was written, or None for an entry made in code.

    Examples:
        >>> import ncap_graph as ng
        >>> b_d = ng.load_circuit("swimmer").neuron("b_d")
        >>> where = b_d.located(None, "neurons.b_d", "bias")
        >>> where.file.endswith("swimmer.yaml"), where.line == b_d.line, where.key
        (True, True, 'neurons.b_d.bias')
    """

    at: Location | None

    def located(self, file: str | None, key: str, field_name: str = "") -> Location:
        """Where this entry (or its field `field_name`) was written; for an entry made in code, `key` in `file`.

        Args:
            file: The file to name for an entry made in code (one read from a file names its own).
            key: The entry's key for an entry made in code (`neurons.b_d`, `synapses[3]`).
            field_name: One of its fields, appended to the key; '' for the entry itself.

        Returns:
            The file, line and key to name in a complaint about it.

        Examples:
            >>> from ncap_graph.language.spec import NeuronClass
            >>> str(NeuronClass("m", "output").located("tiny.yaml", "neurons.m", "activation"))
            'tiny.yaml: neurons.m.activation'
        """
        at = self.at or Location(file, None, key)
        return Location(at.file, at.line, f"{at.key}.{field_name}" if field_name else at.key)

    @property
    def line(self) -> int | None:
        """The line it was written on, where known."""
        return None if self.at is None else self.at.line


@dataclass(frozen=True)
class Source:
    """Where an input neuron's value comes from.

    Attributes:
        kind: 'joint_angle', 'oscillator' or 'control'.
        signal: A control input's signal name ('speed', 'right', ...); None for the others.
        period: An oscillator's control steps per cycle, or the name of the circuit constant that holds them.
        phase: An oscillator's half: 'dorsal' is on in the first half of each cycle, 'ventral' in the second.

    Examples:
        >>> import ncap_graph as ng
        >>> ng.load_circuit("swimmer").neuron("osc_d").source
        Source(kind='oscillator', signal=None, period='oscillator_period', phase='dorsal')
    """

    kind: SourceKind
    signal: str | None = None  # control: the signal's name ("speed", "right", ...)
    period: Count | None = None  # oscillator: control steps per cycle
    phase: Literal["dorsal", "ventral"] | None = None  # oscillator: on in first / second half


@dataclass(frozen=True)
class NeuronClass(Declared):
    """A class of neurons: one neuron per joint (`per_joint`), one per cell from data, or a single one.

    Attributes:
        name: The class's name (`q`, `b_d`, `AVB`).
        role: 'input', 'hidden' or 'output'.
        per_joint: One instance per body joint, else a single neuron (or one per cell).
        activation: 'graded' (clamp to [0, 1]), 'relu', 'identity', 'tanh' or 'sigmoid'.
        bias: Added to its summed input.
        source: An input's source (joint angle, oscillator, control signal); None for other roles.
        module: The module it belongs to; None: always on.
        side: 'dorsal' or 'ventral', for drawing and the body's muscles.
        label: The name drawings show; None: `name`.
        doc: Free text.
        tau: A leaky neuron's time constant in seconds, or the positive group that learns it; None: memoryless.
        rest: A leaky neuron's resting level v_rest.
        cells: Cells from data as (name, body position in [0, 1] for a per-joint class, else None).
        at: Where it was written.

    Examples:
        >>> import ncap_graph as ng
        >>> b_d = ng.load_circuit("swimmer").neuron("b_d")
        >>> b_d.role, b_d.per_joint, b_d.activation, b_d.side, b_d.stateful
        ('hidden', True, 'graded', 'dorsal', False)
    """

    name: str
    role: Role
    per_joint: bool = False
    activation: str = "identity"
    bias: float = 0.0
    source: Source | None = None
    module: str | None = None
    side: Literal["dorsal", "ventral"] | None = None
    label: str | None = None
    doc: str = ""
    tau: float | str | None = None  # stateful: a time constant in seconds, or a positive group's name
    rest: float = 0.0  # stateful: the resting level v_rest
    # Cells from data: (name, body position in [0, 1] head to tail, for a per-joint class; else None).
    # A per-joint class bins its cells to joints by position; a single class has one unit per cell.
    cells: tuple[tuple[str, float | None], ...] = ()
    at: Location | None = field(default=None, compare=False)  # where it was written, in its own file (a base's)

    @property
    def stateful(self) -> bool:
        """A leaky neuron with a state v (tau dv/dt = -v + rest + inputs); the others are memoryless."""
        return self.tau is not None


@dataclass(frozen=True)
class Integration:
    """How stateful neurons integrate over one control step: `substeps` steps of dt = timestep / substeps.

    'exponential' (exponential Euler) is exact for the leak with held inputs and stable for any dt / tau,
    so a learnable tau cannot make it diverge; 'euler' (explicit Euler, flyvis's) needs dt / tau < 2.

    Attributes:
        timestep: Seconds per control step (0.03: the dm_control swimmer's).
        substeps: Integration steps per control step.
        method: 'exponential' or 'euler'.

    Examples:
        >>> import ncap_graph as ng
        >>> ng.load_circuit("swimmer").integration
        Integration(timestep=0.03, substeps=1, method='exponential')
    """

    timestep: float = 0.03  # seconds per control step: the dm_control swimmer's
    substeps: int = 1
    method: Literal["exponential", "euler"] = "exponential"


@dataclass(frozen=True)
class Group(Declared):
    """A learnable weight shared by every synapse that names it (when sharing is on).

    Attributes:
        name: The group's name.
        sign: 'excitatory', 'inhibitory', 'unsigned', or 'positive' (time constants, conductances, gains).
        init: A constant initial value; None: +1, -1 or +-1 by sign (see `constant`).
        init_range: The range of a uniform initial value; None: by sign (see `uniform`).
        doc: Free text.
        rule: The sharing rule that made it, in an imported circuit ('class pair', 'presynaptic class', ...); '' otherwise.
        at: Where it was written.

    Examples:
        >>> import ncap_graph as ng
        >>> group = ng.load_circuit("swimmer").group("muscle_contra")
        >>> group.sign, group.constant, group.uniform
        ('inhibitory', -1.0, (-1.0, 0.0))
    """

    name: str
    sign: Sign
    init: float | None = None  # constant init; default +1 / -1 / +-1 by sign
    init_range: tuple[float, float] | None = None  # uniform init; default [0,1] / [-1,0] / [-1,1]
    doc: str = ""
    rule: str = ""  # the sharing rule that made it (an importer's: 'class pair', 'presynaptic class', ...)
    at: Location | None = field(default=None, compare=False)  # where it was written, in its own file (a base's)

    @property
    def constant(self) -> float:
        """Its constant initial value: `init`, else +1 (-1 for an inhibitory group)."""
        if self.init is not None:
            return self.init
        return -1.0 if self.sign == "inhibitory" else 1.0

    @property
    def uniform(self) -> tuple[float, float]:
        """Its uniform init's range: `init_range`, else [0, 1], [-1, 0] or [-1, 1] by sign."""
        if self.init_range is not None:
            return self.init_range
        return {"excitatory": (0.0, 1.0), "inhibitory": (-1.0, 0.0), "unsigned": (-1.0, 1.0), "positive": (0.0, 1.0)}[self.sign]


@dataclass(frozen=True)
class IndexMap:
    """Which instances of the pre class connect to which of the post class.

    Attributes:
        kind: 'same', 'previous', 'next', 'head', 'first', 'all', 'pairs' or 'contacts' (see the language reference).
        count: For 'first': how many joints, or the name of the circuit constant that holds it.
        pairs: For 'pairs': explicit (pre index, post index) pairs.
        contacts: For 'contacts', from data: (pre cell, post cell or the post class's name for the pre cell's own joint,
            synapse count).
        normalize: For 'contacts': each count divided by the post unit's number of cells (their mean input).

    Examples:
        >>> import ncap_graph as ng
        >>> ng.load_circuit("swimmer").synapses[2].map
        IndexMap(kind='previous', count=None, pairs=(), contacts=(), normalize=False)
    """

    kind: MapKind
    count: Count | None = None  # "first": how many joints
    pairs: tuple[tuple[int, int], ...] = ()  # "pairs": explicit (pre index, post index)
    # "contacts": (pre cell, post cell or the post class's name = the pre cell's own joint, synapse count) from data
    contacts: tuple[tuple[str, str, float], ...] = ()
    normalize: bool = False  # "contacts": counts divided by the post unit's number of cells (their mean input)


@dataclass(frozen=True)
class Synapse(Declared):
    """A synapse declaration from one class to another; its index map says which instances connect.

    Attributes:
        pre: The presynaptic class.
        post: The postsynaptic class.
        map: Which instances of `pre` connect to which of `post`.
        group: The learnable group of its weight; None for a fixed `weight`.
        gains: Positive groups that multiply `group`'s value (factorised sharing: pre x post gains).
        weight: A fixed weight, when no group is named.
        sign: The declared sign of a fixed weight (checked against the weight).
        module: The module it belongs to; None: always on.
        note: Free text.
        kind: 'chemical', or 'electrical' for a gap junction (weight = conductance).
        delay: Control steps between the pre neuron's value and the post neuron reading it.
        scale: A fixed factor on the weight, such as a synapse count from data.
        at: Where it was written.

    Examples:
        >>> import ncap_graph as ng
        >>> synapse = ng.load_circuit("swimmer").synapses[2]
        >>> synapse.pre, synapse.post, synapse.map.kind, synapse.groups
        ('q_d', 'b_d', 'previous', ('bneuron_prop',))
    """

    pre: str
    post: str
    map: IndexMap
    group: str | None = None
    gains: tuple[str, ...] = ()  # positive groups that multiply `group`'s value (factorised sharing: pre x post gain)
    weight: float | None = None  # a fixed weight, when no group is named
    sign: Sign | None = None  # declared sign of a fixed weight (checked against the weight)
    module: str | None = None
    note: str = ""
    kind: Literal["chemical", "electrical"] = "chemical"  # electrical: a gap junction, weight = conductance
    delay: int = 0  # control steps: the post neuron reads the pre neuron's value from `delay` steps before
    scale: float = 1.0  # a fixed factor on the weight: e.g. a unit per synapse for counts from data
    at: Location | None = field(default=None, compare=False)  # where it was written, in its own file (a base's)

    @property
    def groups(self) -> tuple[str, ...]:
        """The groups whose values' product the weight is (the signed one first); () for a fixed weight."""
        return () if self.group is None else (self.group, *self.gains)

    @property
    def resolved_sign(self) -> Sign:
        """The declared sign, else that of the fixed weight ('unsigned' for a group: ask the group)."""
        if self.sign is not None:
            return self.sign
        if self.weight is None:
            return "unsigned"
        return "excitatory" if self.weight >= 0 else "inhibitory"


@dataclass(frozen=True)
class Module:
    """An optional part of the circuit, switched on or off at compile time.

    Attributes:
        name: The module's name, as `compile_circuit(modules=...)` and `--modules` name it.
        default: Whether it is on unless switched off.
        doc: Free text.

    Examples:
        >>> import ncap_graph as ng
        >>> [(m.name, m.default) for m in ng.load_circuit("swimmer").modules][:3]
        [('proprioception', True), ('head_oscillators', True), ('speed_control', False)]
    """

    name: str
    default: bool = False
    doc: str = ""


@dataclass(frozen=True)
class Circuit:
    """A validated circuit: neuron classes, learnable groups and synapses between classes, for a body of any length.

    Load one with `load_circuit`; it is immutable and round-trips through `to_dict` / `load_circuit_data`.

    Attributes:
        name: The circuit's name.
        neurons: The neuron classes, in declaration order (the order layers and drawings keep).
        synapses: The synapse declarations between classes.
        groups: The learnable parameter groups.
        modules: The optional parts, each switched on by default or not.
        constants: (name, value) counts that index maps and periods may name.
        integration: How leaky neurons integrate over one control step.
        description: Free text from the file.
        reference: Where the circuit comes from (a paper, a dataset).
        file: The file it was read from, for errors; None for data from elsewhere.

    Examples:
        >>> import ncap_graph as ng
        >>> circuit = ng.load_circuit("swimmer")
        >>> circuit.neuron("q").role, circuit.group("muscle_ipsi").sign
        ('input', 'excitatory')
        >>> ng.load_circuit_text(circuit.to_yaml()) == circuit
        True
    """

    name: str
    neurons: tuple[NeuronClass, ...]
    synapses: tuple[Synapse, ...]
    groups: tuple[Group, ...] = ()
    modules: tuple[Module, ...] = ()
    constants: tuple[tuple[str, int], ...] = ()
    integration: Integration = Integration()
    description: str = ""
    reference: str = ""
    file: str | None = field(default=None, compare=False)

    def neuron(self, name: str) -> NeuronClass:
        """The neuron class called `name`.

        Args:
            name: The class's name.

        Returns:
            The neuron class.

        Raises:
            KeyError: There is no class of that name.
        """
        return self._by_name[0][name]

    def group(self, name: str) -> Group:
        """The group called `name`.

        Args:
            name: The group's name.

        Returns:
            The group.

        Raises:
            KeyError: There is no group of that name.
        """
        return self._by_name[1][name]

    @cached_property
    def _by_name(self) -> tuple[dict[str, NeuronClass], dict[str, Group]]:
        """Lookups by name: a connectome has thousands of groups, and every synapse instance asks for its own."""
        return {n.name: n for n in self.neurons}, {g.name: g for g in self.groups}

    def to_dict(self) -> dict[str, Any]:
        """Plain data in the YAML format; `load_circuit_data(to_dict())` gives back an equal circuit.

        Returns:
            The circuit as the mappings and lists a circuit file holds.
        """
        return circuit_dict(self)

    def to_yaml(self) -> str:
        """The circuit as a YAML file: `load_circuit_text(to_yaml())` gives back an equal circuit.

        Returns:
            The YAML text.
        """
        return yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None, width=100)
