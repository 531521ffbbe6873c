"""The layered plan: the instanced graph cut into layers of units and index maps.

Each unit sits at its longest-path depth from the inputs; a synapse that skips layers reads from a
chain of identity *relay* units. Each layer's weight matrix is described by index maps into one
value vector `[0, learnable parameters..., fixed weights...]`, so building every weight matrix is a
single gather, and slot 0 (a constant zero) is the mask.

A stateful circuit (leaky neurons, delayed synapses) is planned as the same layers over its
*within-step* graph, which one substep evaluates: a stateful neuron X appears twice, as a layer-0
source holding its output f(v) from the previous substep (node X) and as a sink summing its resting
level and chemical input (node `X:drive`, whose bias is the rest); a synapse delayed by k control
steps reads a layer-0 source `u:delay{k}`, fed from a history of `u`'s values. `Dynamics` holds the
rest: which rows are drives, time constants, gap junctions and the history, all as slots into the
same value vector.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import networkx as nx
import torch

from ..language.errors import CircuitError
from ..language.spec import ACTIVATIONS, Circuit, Integration
from ..plumbing import Location
from .depths import layer_depths, within_step_graph
from .instance import is_stateful
from .ir import Instance, Parameter

__all__ = ["Dynamics", "Init", "InputSpec", "LayerPlan", "Plan", "make_plan"]

Init = Literal["constant", "uniform"]


@dataclass(frozen=True)
class InputSpec:
    """One unit of the input layer: a joint angle, an oscillator, a control signal, or (inside) a state or delay tap.

    Attributes:
        node: The unit's node in the (within-step) graph: `q[0]`, `osc_d`, a leaky neuron's name or `u:delay2`.
        kind: 'joint_angle', 'oscillator' or 'control'; inside a stateful circuit's substep also 'state' (a leaky neuron's
            output f(v)) or 'delay' (a value from an earlier control step).
        joint: The joint a joint angle is read from; None for the other kinds.
        signal: The control signal's name (`speed`, `left`, ...); None for the other kinds.
        period: An oscillator's period in control steps; None for the other kinds.
        phase: An oscillator's phase, 'dorsal' (on in the first half of its period) or 'ventral'; None for the other kinds.

    Examples:
        >>> import ncap_graph as ng
        >>> plan = ng.compile_circuit("swimmer", joints=2).plan
        >>> plan.inputs[0]
        InputSpec(node='q[0]', kind='joint_angle', joint=0, signal=None, period=None, phase=None)
        >>> [(i.node, i.kind) for i in plan.inputs[2:]]
        [('osc_d', 'oscillator'), ('osc_v', 'oscillator')]
    """

    node: str
    kind: str  # joint_angle | oscillator | control; inside the circuit: state | delay
    joint: int | None = None
    signal: str | None = None
    period: int | None = None
    phase: str | None = None


@dataclass(frozen=True)
class LayerPlan:
    """One layer: its units, their activation and bias, and its nonzero weights as (row, col, slot) triples.

    Attributes:
        units: The layer's units: node ids, then its relays as `node@depth`.
        carries: The node whose value each unit holds: itself, or for a relay the node it carries forward.
        activation: Each unit's activation (a relay's is 'identity'); units are grouped by activation.
        bias: Each unit's bias (a relay's is 0).
        rows: The row (unit) of each nonzero weight.
        cols: The column (unit of the previous layer) of each nonzero weight.
        slots: Where each nonzero weight reads its value in `[0, parameters..., fixed..., scaled...]`.
        relays: How many of `units` are relays (the last ones).
        fan_in: The previous layer's width: the weight matrix's columns.

    Examples:
        >>> import ncap_graph as ng
        >>> layer = ng.compile_circuit("swimmer", joints=2).plan.layers[0]
        >>> layer.units, layer.relays
        (('q_d[0]', 'q_d[1]', 'q_v[0]', 'q_v[1]', 'osc_d@1', 'osc_v@1'), 2)
        >>> layer.shape, layer.density
        ((6, 4), 0.25)
    """

    units: tuple[str, ...]  # node ids, or relay ids 'node@depth'
    carries: tuple[str, ...]  # the node whose value each unit holds: itself, or the node a relay carries
    activation: tuple[str, ...]
    bias: tuple[float, ...]
    rows: tuple[int, ...]  # one entry per nonzero weight
    cols: tuple[int, ...]
    slots: tuple[int, ...]  # index into [0, params..., fixed..., scaled...]
    relays: int
    fan_in: int

    @property
    def shape(self) -> tuple[int, int]:
        """(units, fan-in): the weight matrix's shape."""
        return (len(self.units), self.fan_in)

    @property
    def density(self) -> float:
        """The share of the weight matrix that is nonzero."""
        rows, cols = self.shape
        return len(self.slots) / (rows * cols) if rows * cols else 0.0


@dataclass(frozen=True)
class Dynamics:
    """The stateful part of a plan.

    Per substep: layer 0 = [inputs, f(v), delayed values]; the layers give the last layer y; v += alpha * (y[drive_rows] + gap
    current - v), the rest being the drive rows' bias. After the last substep the outputs are y[output_rows] and the history takes
    y[tap_rows].

    Attributes:
        units: The leaky neurons, in state order (= their layer-0 sources' order).
        activation: Each leaky neuron's activation f.
        rest: Each leaky neuron's resting level (its drive row's bias).
        tau_slots: Each leaky neuron's time constant as a slot into `[0, parameters..., fixed...]`.
        drive_rows: The last layer's row holding each leaky neuron's chemical input (its drive).
        gap_rows: Per gap junction, in both directions: the neuron (index into `units`) the current flows into.
        gap_cols: The same entries' neuron the current flows from.
        gap_slots: The same entries' conductance slots.
        taps: The neurons whose values delayed synapses read later.
        tap_rows: The last layer's row of each tap.
        delay_sources: Per layer-0 delay source: its place in the history, (k - 1) * len(taps) + its tap.
        depth: The longest delay, in control steps (the history's length).
        integration: The circuit's timestep, substeps and method.
        held_drive: True where no drive reads a leaky neuron's output, so every substep's drive is the first one's.

    Examples:
        >>> import ncap_graph as ng
        >>> dynamics = ng.compile_circuit("swimmer_fast", joints=2).plan.dynamics  # leaky B-neurons
        >>> dynamics.units
        ('b_d[0]', 'b_d[1]', 'b_v[0]', 'b_v[1]')
        >>> dynamics.integration.substeps, dynamics.depth, dynamics.held_drive
        (10, 0, True)
    """

    units: tuple[str, ...]  # stateful neurons, in state order (= their layer-0 sources' order)
    activation: tuple[str, ...]
    rest: tuple[float, ...]
    tau_slots: tuple[int, ...]  # into [0, params..., fixed...]
    drive_rows: tuple[int, ...]  # last-layer rows: each unit's chemical input
    gap_rows: tuple[int, ...]  # gap junctions, each in both directions: current into row from col
    gap_cols: tuple[int, ...]
    gap_slots: tuple[int, ...]
    taps: tuple[str, ...]  # neurons whose values delayed synapses read later
    tap_rows: tuple[int, ...]
    delay_sources: tuple[int, ...]  # per layer-0 delay source: (k - 1) * len(taps) + its tap
    depth: int  # the longest delay, in control steps
    integration: Integration
    held_drive: bool  # no drive reads a leaky neuron's output: every drive is the same over a control step


@dataclass(frozen=True)
class Plan:
    """Slots index the value vector [0, parameters..., fixed..., scaled...].

    A scaled slot k holds the product of the parameters `scaled[k][0]` times `scaled[k][1]` (a learnable strength, or a factorised
    pre x post gain, times a synapse count).

    Attributes:
        inputs: The input layer (layer 0), in the module's concatenation order: joint angles, oscillators, controls (then a
            stateful circuit's state and delay sources).
        layers: Layers 1 to L.
        parameters: The learnable parameters, each naming the synapses, gap junctions and time constants it drives.
        fixed: Fixed weight values: slot 1 + len(parameters) + k (the relays' 1.0 last).
        outputs: The output neurons, in output order.
        output_rows: Each output's row in the last layer.
        dynamics: The stateful part (leaky neurons, gap junctions, delays); None for a memoryless circuit.
        scaled: Per scaled slot (after `fixed`): the parameter indices whose product it is, and the fixed factor.

    Examples:
        >>> import ncap_graph as ng
        >>> plan = ng.compile_circuit("swimmer", joints=2).plan
        >>> [p.name for p in plan.parameters]
        ['bneuron_prop', 'bneuron_osc', 'muscle_ipsi', 'muscle_contra']
        >>> len(plan.inputs), [layer.shape for layer in plan.layers]
        (4, [(6, 4), (4, 6), (4, 4), (2, 4)])
        >>> plan.outputs, plan.output_rows, plan.dynamics is None
        (('torque[0]', 'torque[1]'), (0, 1), True)
    """

    inputs: tuple[InputSpec, ...]
    layers: tuple[LayerPlan, ...]
    parameters: tuple[Parameter, ...]  # by name, each with the synapses, gap junctions and time constants it drives
    fixed: tuple[float, ...]  # fixed weight values; slot 1 + len(parameters) + k
    outputs: tuple[str, ...]
    output_rows: tuple[int, ...]
    dynamics: Dynamics | None = None  # None: a memoryless circuit
    scaled: tuple[tuple[tuple[int, ...], float], ...] = ()  # (parameter indices, factor): slots after `fixed`


def make_plan(
    circuit: Circuit,
    instance: Instance,
    weight_sharing: bool = True,
    sign_constraints: bool = True,
    init: Init = "constant",
    seed: int = 0,
) -> Plan:
    """Lay an instance out as layers, index maps and parameters: what the torch module is built from.

    Args:
        circuit: The spec the instance came from (groups, integration).
        instance: The instanced circuit.
        weight_sharing: One parameter per group, else one per synapse instance, neuron or gap junction.
        sign_constraints: Bound each parameter by its group's sign, else leave them all unsigned.
        init: 'constant' or 'uniform' initial values.
        seed: The seed of a uniform init.

    Returns:
        The plan.

    Raises:
        CircuitError: `init` is unknown, or no layer lies between the inputs and the outputs.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.plan import make_plan
        >>> compiled = ng.compile_circuit("swimmer", joints=2)
        >>> plan = make_plan(compiled.circuit, compiled.instance, weight_sharing=False)
        >>> len(plan.parameters), plan.parameters[0].name
        (12, 'bneuron_prop/q_d[0]->b_d[1]')
    """
    if init not in ("constant", "uniform"):
        raise CircuitError(Location(circuit.file, None, "init"), f"unknown init '{init}'", "expected 'constant' or 'uniform'")
    order = {n.name: k for k, n in enumerate(circuit.neurons)}
    graph = instance.graph

    def sort_key(node: str) -> tuple[int, int]:
        data = graph.nodes[node]
        return (order[data["cls"]], -1 if data["joint"] is None else data["joint"])

    outputs = sorted((n for n, d in graph.nodes(data=True) if d["role"] == "output"), key=sort_key)
    stateful = is_stateful(graph)
    full = graph
    graph, sinks = within_step_graph(graph) if stateful else (graph, set(outputs))
    depth = layer_depths(graph, sinks)
    n_layers = max(depth.values())
    if n_layers == 0:
        raise CircuitError(Location(circuit.file, None, "synapses"), "the circuit has no layer between inputs and outputs")

    inputs = _input_specs(graph, sorted((n for n in graph if depth[n] == 0), key=_input_key(graph, sort_key)))
    values = _parameters(circuit, instance, graph, weight_sharing, sign_constraints, init, seed)

    layer_units, needs_relay = _units_and_relays(graph, inputs, depth, sinks, sort_key)
    layers: list[LayerPlan] = []
    position: list[dict[str, int]] = [{u: k for k, u in enumerate(layer_units[0])}]
    for d in range(1, n_layers + 1):
        layers.append(_layer(graph, layer_units[d], needs_relay[d], depth, d, position[d - 1], values.edge_slot,
                             values.relay_slot))
        position.append({u: k for k, u in enumerate(layers[-1].units)})
    last = position[-1]

    def rows(nodes: list[str]) -> tuple[int, ...]:
        return tuple(last[o] if o in last else last[f"{o}@{n_layers}"] for o in nodes)

    dynamics = _dynamics(circuit, full, graph, inputs, values, rows, sort_key) if stateful else None
    return Plan(tuple(inputs), tuple(layers), values.parameters, values.fixed, tuple(outputs), rows(outputs), dynamics,
                values.scaled)


def _units_and_relays(graph: nx.DiGraph, inputs: list[InputSpec], depth: dict[str, int], sinks: set[str],
                      sort_key: Callable[[str], tuple[int, int]]) -> tuple[list[list[str]], dict[int, list[str]]]:
    """Units per layer, and the units each layer relays: a relay carries a value forward one layer at a time.

    Within a layer, units are grouped by activation so each activation runs on one row range.
    """
    n_layers = max(depth.values())
    rank = {a: k for k, a in enumerate(ACTIVATIONS)}
    layer_units: list[list[str]] = [[i.node for i in inputs]] + [
        sorted((n for n in graph if depth[n] == d), key=lambda n: (rank[graph.nodes[n]["activation"]], *sort_key(n)))
        for d in range(1, n_layers + 1)
    ]
    needs_relay: dict[int, list[str]] = {d: [] for d in range(1, n_layers + 1)}
    reach = {n: max((depth[s] for s in graph.successors(n)), default=depth[n]) for n in graph}
    for node in sinks:
        reach[node] = n_layers
    for node in (u for units in layer_units for u in units):
        for d in range(depth[node] + 1, reach[node]):
            needs_relay[d].append(node)
        if node in sinks and depth[node] < n_layers:
            needs_relay[n_layers].append(node)
    return layer_units, needs_relay


def _layer(graph: nx.DiGraph, units: list[str], relayed: list[str], depth: dict[str, int], d: int,
           previous: dict[str, int], edge_slot: dict[tuple[str, str], int], relay_slot: int) -> LayerPlan:
    """Layer d: its units' synapses from layer d - 1 (or a relay there), then an identity relay per unit in `relayed`."""
    rows, cols, slots = [], [], []
    for row, node in enumerate(units):
        for pre in sorted(graph.predecessors(node), key=lambda p: graph.edges[p, node]["synapse"]):
            rows.append(row)
            cols.append(previous[pre if depth[pre] == d - 1 else f"{pre}@{d - 1}"])
            slots.append(edge_slot[pre, node])
    for k, node in enumerate(relayed):
        rows.append(len(units) + k)
        cols.append(previous[node if depth[node] == d - 1 else f"{node}@{d - 1}"])
        slots.append(relay_slot)
    return LayerPlan(
        units=(*units, *(f"{node}@{d}" for node in relayed)),
        carries=(*units, *relayed),
        activation=(*(graph.nodes[u]["activation"] for u in units), *("identity" for _ in relayed)),
        bias=(*(float(graph.nodes[u]["bias"]) for u in units), *(0.0 for _ in relayed)),
        rows=tuple(rows), cols=tuple(cols), slots=tuple(slots), relays=len(relayed), fan_in=len(previous),
    )


def _input_key(graph: nx.DiGraph, sort_key):
    """Inputs are ordered joint angles first, then oscillators, then controls: the module's concat order."""
    kinds = {"joint_angle": 0, "oscillator": 1, "control": 2, "state": 3, "delay": 4}

    def key(node: str) -> tuple[int, int, int, int]:
        data = graph.nodes[node]
        return (kinds[data["source"]], data.get("delay", 0), *sort_key(node))

    return key


def _input_specs(graph: nx.DiGraph, nodes: list[str]) -> list[InputSpec]:
    return [
        InputSpec(n, d["source"], d["joint"], d["signal"], d["period"], d["phase"])
        for n, d in ((n, graph.nodes[n]) for n in nodes)
    ]


@dataclass(frozen=True)
class _Values:
    """Learnable parameters and the slot every synapse, time constant and gap junction reads its value from."""

    parameters: tuple[Parameter, ...]
    fixed: tuple[float, ...]  # the relays' 1.0 last
    scaled: tuple[tuple[tuple[int, ...], float], ...]  # (parameter indices, factor), slots after the fixed values
    edge_slot: dict[tuple[str, str], int]  # within-step edge -> slot
    node_slot: dict[str, int]  # stateful neuron -> its tau's slot
    gap_slot: tuple[int, ...]  # per gap junction
    relay_slot: int


def _parameters(
    circuit: Circuit, instance: Instance, graph: nx.DiGraph, weight_sharing: bool, sign_constraints: bool, init: Init,
    seed: int,
) -> _Values:
    """Learnable parameters naming what each drives, and every value's slot, for the within-step `graph` the layers hold."""
    ids = [n.id for n in instance.neurons]
    synapse_of = {(ids[s.pre], ids[s.post]): k for k, s in enumerate(instance.synapses)}
    edges = sorted(graph.edges(data=True), key=lambda e: (e[2]["synapse"], _joint_order(graph, e[0], e[1])))
    taus = [(k, n) for k, n in enumerate(instance.neurons) if n.tau is not None]
    groups: dict[str, str] = {}  # parameter name -> its group, in creation order
    drives: dict[str, dict[str, list[int]]] = {}

    def new(name: str, group: str) -> None:
        if name not in groups:
            groups[name] = group
            drives[name] = {"synapses": [], "gap_junctions": [], "neurons": []}

    def read(groups_of_value: tuple[str, ...], unshared: str, kind: str, index: int) -> tuple[str, ...] | None:
        """The parameters whose product a value is (one, or a factorised weight's several); None: it is fixed."""
        if not groups_of_value:
            return None
        names = []
        for group in groups_of_value:
            name = group if weight_sharing else f"{group}/{unshared}"
            new(name, group)
            drives[name][kind].append(index)
            names.append(name)
        return tuple(names)

    if weight_sharing:
        # One parameter per group in force, even with no instance in this body (1 joint: no proprioception): it transfers.
        in_force = {g for k in instance.declarations for g in circuit.synapses[k].groups}
        in_force |= {n.tau for _, n in taus if isinstance(n.tau, str)}
        for g in circuit.groups:
            if g.name in in_force:
                new(g.name, g.name)
    origins = [(d.get("origin", (u, v)), d) for u, v, d in edges]
    entries = [(read(instance.synapses[synapse_of[o]].groups, "->".join(o), "synapses", synapse_of[o]), d["weight"],
                d["scale"]) for o, d in origins]
    entries += [(read((n.tau,), n.id, "neurons", k) if isinstance(n.tau, str) else None, n.tau, 1.0) for k, n in taus]
    entries += [(read(g.groups, f"{ids[g.a]}--{ids[g.b]}", "gap_junctions", k), g.weight, g.scale)
                for k, g in enumerate(instance.gap_junctions)]
    generator = torch.Generator().manual_seed(seed)
    parameters = []
    for name, group_name in groups.items():
        group = circuit.group(group_name)
        constrained = sign_constraints or group.sign == "positive"  # a time constant or conductance stays >= 0
        parameters.append(Parameter(name, group.name, group.sign if constrained else "unsigned",
                                    _init_value(group, constrained, init, generator),
                                    **{kind: tuple(indices) for kind, indices in drives[name].items()}))
    fixed, scaled, slots = _slots(parameters, entries)
    n_edges, n_taus = len(edges), len(taus)
    return _Values(
        parameters=tuple(parameters), fixed=fixed, scaled=scaled,
        edge_slot={(u, v): slot for (u, v, _), slot in zip(edges, slots, strict=False)},
        node_slot={n.id: slot for (_, n), slot in zip(taus, slots[n_edges:], strict=False)},
        gap_slot=tuple(slots[n_edges + n_taus:]), relay_slot=len(parameters) + len(fixed),
    )


def _slots(parameters: list[Parameter], entries: list[tuple[tuple[str, ...] | None, float | str | None, float]],
           ) -> tuple[tuple[float, ...], tuple[tuple[tuple[int, ...], float], ...], list[int]]:
    """Lay the entries out in the value vector [0, parameters..., fixed..., scaled...].

    The fixed values (the relays' 1.0 last), the scaled products and each entry's slot in the value vector [0, parameters...,
    fixed..., scaled...]; an entry is (its parameters or None, its fixed value, its scale).
    """
    index_of = {p.name: k for k, p in enumerate(parameters)}
    fixed: list[float] = []
    scaled: dict[tuple[tuple[int, ...], float], int] = {}
    places: list[tuple[str, int]] = []
    for names, value, scale in entries:
        if names is None:
            fixed.append(float(value) * scale if scale != 1.0 else float(value))
            places.append(("fixed", len(fixed) - 1))
        elif scale == 1.0 and len(names) == 1:
            places.append(("parameter", 1 + index_of[names[0]]))
        else:
            places.append(("scaled", scaled.setdefault((tuple(index_of[n] for n in names), scale), len(scaled))))
    fixed.append(1.0)  # the relays' weight
    first = {"parameter": 0, "fixed": 1 + len(parameters), "scaled": 1 + len(parameters) + len(fixed)}
    return tuple(fixed), tuple(scaled), [first[kind] + k for kind, k in places]


def _dynamics(circuit: Circuit, full: nx.DiGraph, graph: nx.DiGraph, inputs: list[InputSpec], values: _Values,
              rows: Callable[[list[str]], tuple[int, ...]], sort_key: Callable[[str], tuple[int, int]]) -> Dynamics:
    units = sorted((n for n, d in full.nodes(data=True) if d["tau"] is not None), key=sort_key)
    index = {u: k for k, u in enumerate(units)}
    taps = sorted({d["tap"] for _, d in graph.nodes(data=True) if d.get("source") == "delay"}, key=sort_key)
    tap_index = {u: k for k, u in enumerate(taps)}
    delayed = [graph.nodes[i.node] for i in inputs if i.kind == "delay"]
    # what a leaky neuron's output reaches within a substep: where no drive is among it, every substep's drives are equal
    states = [n for n, d in graph.nodes(data=True) if d.get("source") == "state"]
    reads_state = {n for layer in nx.bfs_layers(graph, states) for n in layer} if states else set()
    gap_rows, gap_cols, gap_slots = [], [], []
    for junction, slot in zip(full.graph["gap_junctions"], values.gap_slot, strict=True):
        a, b = index[junction["a"]], index[junction["b"]]
        gap_rows += [a, b]
        gap_cols += [b, a]
        gap_slots += [slot, slot]
    return Dynamics(
        units=tuple(units),
        activation=tuple(full.nodes[u]["activation"] for u in units),
        rest=tuple(float(full.nodes[u]["rest"]) for u in units),
        tau_slots=tuple(values.node_slot[u] for u in units),
        drive_rows=rows([f"{u}:drive" for u in units]),
        gap_rows=tuple(gap_rows),
        gap_cols=tuple(gap_cols),
        gap_slots=tuple(gap_slots),
        taps=tuple(taps),
        tap_rows=rows(taps),
        delay_sources=tuple((d["delay"] - 1) * len(taps) + tap_index[d["tap"]] for d in delayed),
        depth=max((d["delay"] for d in delayed), default=0),
        integration=circuit.integration,
        held_drive=not any(f"{u}:drive" in reads_state for u in units),
    )


def _joint_order(graph: nx.DiGraph, u: str, v: str) -> tuple[int, int]:
    return (graph.nodes[v]["joint"] or 0, graph.nodes[u]["joint"] or 0)


def _init_value(group, sign_constraints: bool, init: Init, generator: torch.Generator) -> float:
    """The seed's initialisations: constants +-1 (a random sign when unsigned), or uniform draws."""
    if init == "constant":
        if sign_constraints:
            return group.constant
        magnitude = abs(group.constant)
        return magnitude if torch.rand((), generator=generator).item() < 0.5 else -magnitude
    low, high = group.uniform
    if not sign_constraints:
        high = max(abs(low), abs(high))
        low = -high
    return low + (high - low) * torch.rand((), generator=generator).item()
