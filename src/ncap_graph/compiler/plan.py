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
from dataclasses import dataclass, field
from typing import Literal

import networkx as nx
import torch

from ..language.errors import CircuitError
from ..language.spec import ACTIVATIONS, Circuit, Integration
from ..plumbing import Location
from .instance import is_stateful

Init = Literal["constant", "uniform"]


@dataclass(frozen=True)
class ParameterSpec:
    name: str
    group: str
    sign: str  # effective sign: 'unsigned' when sign constraints are off
    init: float
    synapses: int  # how many synapse instances read it


@dataclass(frozen=True)
class InputSpec:
    node: str
    kind: str  # joint_angle | oscillator | control; inside the circuit: state | delay
    joint: int | None = None
    signal: str | None = None
    period: int | None = None
    phase: str | None = None


@dataclass
class LayerPlan:
    units: list[str]  # node ids, or relay ids 'node@depth'
    activation: list[str]
    bias: list[float]
    rows: list[int] = field(default_factory=list)  # one entry per nonzero weight
    cols: list[int] = field(default_factory=list)
    slots: list[int] = field(default_factory=list)  # index into [0, params..., fixed...]
    relays: int = 0
    fan_in: int = 0

    @property
    def shape(self) -> tuple[int, int]:
        return (len(self.units), self.fan_in)

    @property
    def density(self) -> float:
        rows, cols = self.shape
        return len(self.slots) / (rows * cols) if rows * cols else 0.0


@dataclass
class Dynamics:
    """The stateful part of a plan. Per substep: layer 0 = [inputs, f(v), delayed values]; the layers give
    the last layer y; v += alpha * (y[drive_rows] + gap current - v), the rest being the drive rows' bias.
    After the last substep the outputs are y[output_rows] and the history takes y[tap_rows]."""

    units: list[str]  # stateful neurons, in state order (= their layer-0 sources' order)
    activation: list[str]
    rest: list[float]
    tau_slots: list[int]  # into [0, params..., fixed...]
    drive_rows: list[int]  # last-layer rows: each unit's chemical input
    gap_rows: list[int]  # gap junctions, each in both directions: current into row from col
    gap_cols: list[int]
    gap_slots: list[int]
    taps: list[str]  # neurons whose values delayed synapses read later
    tap_rows: list[int]
    delay_sources: list[int]  # per layer-0 delay source: (k - 1) * len(taps) + its tap
    depth: int  # the longest delay, in control steps
    integration: Integration
    held_drive: bool  # no drive reads a leaky neuron's output: every drive is the same over a control step


@dataclass
class Plan:
    inputs: list[InputSpec]
    layers: list[LayerPlan]
    parameters: list[ParameterSpec]
    fixed: list[float]  # fixed weight values; slot 1 + len(parameters) + k
    outputs: list[str]
    output_rows: list[int]
    edge_parameter: dict[tuple[str, str], str]  # graph edge -> parameter name (learnable edges)
    dynamics: Dynamics | None = None  # None: a memoryless circuit
    node_parameter: dict[str, str] = field(default_factory=dict)  # stateful neuron -> its learnable tau
    gap_parameter: dict[int, str] = field(default_factory=dict)  # index into graph.graph["gap_junctions"] -> parameter
    scaled: list[tuple[int, float]] = field(default_factory=list)  # (parameter index, factor): slots after `fixed`


def make_plan(
    circuit: Circuit,
    graph: nx.DiGraph,
    weight_sharing: bool = True,
    sign_constraints: bool = True,
    init: Init = "constant",
    seed: int = 0,
) -> Plan:
    if init not in ("constant", "uniform"):
        raise CircuitError(Location(circuit.file, None, "init"), f"unknown init '{init}'", "expected 'constant' or 'uniform'")
    order = {n.name: k for k, n in enumerate(circuit.neurons)}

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
    values = _parameters(circuit, full, graph, weight_sharing, sign_constraints, init, seed)
    parameters, edge_parameter, edge_slot, fixed = values.parameters, values.edge_parameter, values.edge_slot, values.fixed

    # Units per layer; relays carry a value forward one layer at a time.
    # Within a layer, units are grouped by activation so each activation runs on one row range.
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

    layers: list[LayerPlan] = []
    position: list[dict[str, int]] = [{u: k for k, u in enumerate(layer_units[0])}]
    relay_fixed_slot = 1 + len(parameters) + len(fixed)
    fixed.append(1.0)
    for d in range(1, n_layers + 1):
        units = layer_units[d]
        activation = [graph.nodes[u]["activation"] for u in units]
        bias = [float(graph.nodes[u]["bias"]) for u in units]
        layer = LayerPlan(units=list(units), activation=activation, bias=bias)
        for row, node in enumerate(units):
            for pre in sorted(graph.predecessors(node), key=lambda p: graph.edges[p, node]["synapse"]):
                source = pre if depth[pre] == d - 1 else f"{pre}@{d - 1}"
                layer.rows.append(row)
                layer.cols.append(position[d - 1][source])
                layer.slots.append(edge_slot[pre, node])
        for node in needs_relay[d]:
            source = node if depth[node] == d - 1 else f"{node}@{d - 1}"
            layer.rows.append(len(layer.units))
            layer.cols.append(position[d - 1][source])
            layer.slots.append(relay_fixed_slot)
            layer.units.append(f"{node}@{d}")
            layer.activation.append("identity")
            layer.bias.append(0.0)
            layer.relays += 1
        layer.fan_in = len(position[d - 1])
        position.append({u: k for k, u in enumerate(layer.units)})
        layers.append(layer)

    last = position[-1]

    def rows(nodes: list[str]) -> list[int]:
        return [last[o] if o in last else last[f"{o}@{n_layers}"] for o in nodes]

    plan = Plan(inputs, layers, parameters, fixed, outputs, rows(outputs), edge_parameter,
                node_parameter=values.node_parameter, gap_parameter=values.gap_parameter, scaled=values.scaled)
    if stateful:
        plan.dynamics = _dynamics(circuit, full, graph, inputs, values, rows, sort_key)
    _place_scaled(plan)
    return plan


def _place_scaled(plan: Plan) -> None:
    """Point the scaled parameters' placeholder slots past the fixed values, where the module puts them."""
    if not plan.scaled:
        return
    first = 1 + len(plan.parameters) + len(plan.fixed)

    def place(slots: list[int]) -> list[int]:
        return [first - 1 - s if s < 0 else s for s in slots]

    for layer in plan.layers:
        layer.slots = place(layer.slots)
    if plan.dynamics is not None:
        plan.dynamics.gap_slots = place(plan.dynamics.gap_slots)


def within_step_graph(graph: nx.DiGraph) -> tuple[nx.DiGraph, set[str]]:
    """The graph one substep evaluates, and its sinks (outputs, drives, taps); see the module docstring.

    Edges keep their attributes and name the instanced graph's edge they stand for in `origin`.
    """
    step = nx.DiGraph(**graph.graph)
    sinks = {n for n, d in graph.nodes(data=True) if d["role"] == "output"}
    for node, data in graph.nodes(data=True):
        if data["tau"] is None:
            step.add_node(node, **data)
        else:  # the source keeps the neuron's name: layer 0 shows its output
            step.add_node(node, **{**data, "role": "input", "source": "state"})
            drive = {**data, "role": "hidden", "activation": "identity", "bias": data["rest"], "tau": None}
            step.add_node(f"{node}:drive", **drive)
            sinks.add(f"{node}:drive")
    for u, v, data in graph.edges(data=True):
        source = u
        if data["delay"]:
            source = f"{u}:delay{data['delay']}"
            step.add_node(source, **{**graph.nodes[u], "role": "input", "source": "delay", "tau": None, "tap": u,
                                     "delay": data["delay"]})
            sinks.add(u)
        step.add_edge(source, f"{v}:drive" if graph.nodes[v]["tau"] is not None else v, **data, origin=(u, v))
    return step, sinks


def layer_depths(graph: nx.DiGraph, sinks: set[str] | None = None) -> dict[str, int]:
    """Layer of each node: as late as possible (so a class shares a layer: b_d[0] sits with b_d[1:]),
    inputs at 0, and units that reach no sink (by default: no output) right after their latest input."""
    if sinks is None:
        sinks = {n for n, d in graph.nodes(data=True) if d["role"] == "output"}
    order = list(nx.topological_sort(graph))
    asap: dict[str, int] = {}
    for node in order:
        is_input = graph.nodes[node]["role"] == "input"
        asap[node] = 0 if is_input else 1 + max((asap[p] for p in graph.predecessors(node)), default=0)
    n_layers = max(asap.values())
    height: dict[str, int | None] = {}  # longest path to an output; None if none is reached
    for node in reversed(order):
        below = [h for s in graph.successors(node) if (h := height[s]) is not None]
        if below:
            height[node] = 1 + max(below)
        else:
            height[node] = 0 if node in sinks else None
    depth: dict[str, int] = {}
    for node in order:
        if graph.nodes[node]["role"] == "input":
            depth[node] = 0
        elif height[node] is not None:
            depth[node] = n_layers - height[node]
        else:
            depth[node] = 1 + max((depth[p] for p in graph.predecessors(node)), default=0)
    return depth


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


@dataclass
class _Values:
    """Learnable parameters and where every synapse, time constant and gap junction reads its value."""

    parameters: list[ParameterSpec]
    fixed: list[float]
    edge_parameter: dict[tuple[str, str], str]  # instanced-graph edge -> parameter
    edge_slot: dict[tuple[str, str], int]  # within-step edge -> slot
    node_parameter: dict[str, str] = field(default_factory=dict)
    node_slot: dict[str, int] = field(default_factory=dict)  # stateful neuron -> its tau's slot
    gap_parameter: dict[int, str] = field(default_factory=dict)
    gap_slot: list[int] = field(default_factory=list)  # per gap junction
    scaled: list[tuple[int, float]] = field(default_factory=list)  # (parameter index, factor), slots -1, -2, ... until placed


def _parameters(
    circuit: Circuit, full: nx.DiGraph, graph: nx.DiGraph, weight_sharing: bool, sign_constraints: bool, init: Init, seed: int
) -> _Values:
    """Learnable parameters (one per group, or one per synapse instance, neuron or gap junction) and every value's slot.

    `full` is the instanced graph, `graph` the within-step graph whose edges the layers hold (the same graph
    for a memoryless circuit).
    """
    edges = sorted(graph.edges(data=True), key=lambda e: (e[2]["synapse"], _joint_order(graph, e[0], e[1])))
    taus = [(n, d["tau"]) for n, d in full.nodes(data=True) if d["tau"] is not None]
    gaps = full.graph.get("gap_junctions", [])
    names: list[str] = []
    groups: dict[str, str] = {}
    readers: dict[str, int] = {}

    def read(group: str | None, unshared: str) -> str | None:
        if group is None:
            return None
        name = group if weight_sharing else f"{group}/{unshared}"
        if name not in groups:
            names.append(name)
            groups[name] = group
        readers[name] = readers.get(name, 0) + 1
        return name

    if weight_sharing:
        # One parameter per group in force, even where this body has no instance of it (a 1-joint
        # body has no proprioceptive synapse), so shared parameters transfer across body lengths.
        in_force = {circuit.synapses[k].group for k in full.graph["synapses"]} | {t for _, t in taus if isinstance(t, str)}
        names = [g.name for g in circuit.groups if g.name in in_force]
        groups = {name: name for name in names}
        readers = dict.fromkeys(names, 0)
    edge_parameter: dict[tuple[str, str], str] = {}
    for u, v, data in edges:
        origin = data.get("origin", (u, v))
        name = read(data["group"], f"{origin[0]}->{origin[1]}")
        if name is not None:
            edge_parameter[origin] = name
    node_parameter = {n: read(t, n) for n, t in taus if isinstance(t, str)}
    gap_parameter = {k: read(g["group"], f"{g['a']}--{g['b']}") for k, g in enumerate(gaps) if g["group"] is not None}
    generator = torch.Generator().manual_seed(seed)
    parameters = []
    for name in names:
        group = circuit.group(groups[name])
        constrained = sign_constraints or group.sign == "positive"  # a time constant or conductance stays >= 0
        sign = group.sign if constrained else "unsigned"
        parameters.append(ParameterSpec(name, group.name, sign, _init_value(group, constrained, init, generator), readers[name]))
    slot_of = {p.name: 1 + k for k, p in enumerate(parameters)}
    fixed: list[float] = []
    scaled: dict[tuple[int, float], int] = {}

    def slot(parameter: str | None, value: float | None, scale: float = 1.0) -> int:
        """A value's slot; a scaled parameter's is a placeholder (-1, -2, ...) until the fixed values are all known."""
        if parameter is None:
            fixed.append(float(value) * scale if scale != 1.0 else float(value))
            return len(parameters) + len(fixed)
        if scale == 1.0:
            return slot_of[parameter]
        return scaled.setdefault((slot_of[parameter] - 1, scale), -1 - len(scaled))

    edge_slot = {(u, v): slot(edge_parameter.get(data.get("origin", (u, v))), data["weight"], data["scale"])
                 for u, v, data in edges}
    node_slot = {n: slot(node_parameter.get(n), t) for n, t in taus}
    gap_slot = [slot(gap_parameter.get(k), g["weight"], g["scale"]) for k, g in enumerate(gaps)]
    return _Values(parameters, fixed, edge_parameter, edge_slot, node_parameter, node_slot, gap_parameter, gap_slot,
                   list(scaled))


def _dynamics(circuit: Circuit, full: nx.DiGraph, graph: nx.DiGraph, inputs: list[InputSpec], values: _Values,
              rows: Callable[[list[str]], list[int]], sort_key: Callable[[str], tuple[int, int]]) -> Dynamics:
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
        units=units,
        activation=[full.nodes[u]["activation"] for u in units],
        rest=[float(full.nodes[u]["rest"]) for u in units],
        tau_slots=[values.node_slot[u] for u in units],
        drive_rows=rows([f"{u}:drive" for u in units]),
        gap_rows=gap_rows,
        gap_cols=gap_cols,
        gap_slots=gap_slots,
        taps=taps,
        tap_rows=rows(taps),
        delay_sources=[(d["delay"] - 1) * len(taps) + tap_index[d["tap"]] for d in delayed],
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
