"""The layered plan: the instanced graph cut into layers of units and index maps.

Each unit sits at its longest-path depth from the inputs; a synapse that skips layers reads from a
chain of identity *relay* units. Each layer's weight matrix is described by index maps into one
value vector `[0, learnable parameters..., fixed weights...]`, so building every weight matrix is a
single gather, and slot 0 (a constant zero) is the mask.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import networkx as nx
import torch

from .errors import CircuitError, Location
from .spec import ACTIVATIONS, Circuit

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
    kind: str  # joint_angle | oscillator | control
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
class Plan:
    inputs: list[InputSpec]
    layers: list[LayerPlan]
    parameters: list[ParameterSpec]
    fixed: list[float]  # fixed weight values; slot 1 + len(parameters) + k
    outputs: list[str]
    output_rows: list[int]
    edge_parameter: dict[tuple[str, str], str]  # graph edge -> parameter name (learnable edges)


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
    depth = layer_depths(graph)
    n_layers = max(depth.values())
    if n_layers == 0:
        raise CircuitError(Location(circuit.file, None, "synapses"), "the circuit has no layer between inputs and outputs")

    inputs = _input_specs(graph, sorted((n for n in graph if depth[n] == 0), key=_input_key(graph, sort_key)))
    parameters, edge_parameter, edge_slot, fixed = _parameters(circuit, graph, weight_sharing, sign_constraints, init, seed)

    # Units per layer; relays carry a value forward one layer at a time.
    # Within a layer, units are grouped by activation so each activation runs on one row range.
    rank = {a: k for k, a in enumerate(ACTIVATIONS)}
    layer_units: list[list[str]] = [[i.node for i in inputs]] + [
        sorted((n for n in graph if depth[n] == d), key=lambda n: (rank[graph.nodes[n]["activation"]], *sort_key(n)))
        for d in range(1, n_layers + 1)
    ]
    needs_relay: dict[int, list[str]] = {d: [] for d in range(1, n_layers + 1)}
    reach = {n: max((depth[s] for s in graph.successors(n)), default=depth[n]) for n in graph}
    output_set = set(outputs)
    for node in outputs:
        reach[node] = n_layers
    for node in (u for units in layer_units for u in units):
        for d in range(depth[node] + 1, reach[node]):
            needs_relay[d].append(node)
        if node in output_set and depth[node] < n_layers:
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
    output_rows = [last[o] if o in last else last[f"{o}@{n_layers}"] for o in outputs]
    return Plan(inputs, layers, parameters, fixed, outputs, output_rows, edge_parameter)


def layer_depths(graph: nx.DiGraph) -> dict[str, int]:
    """Layer of each node: as late as possible (so a class shares a layer: b_d[0] sits with b_d[1:]),
    inputs at 0, and units that reach no output right after their latest input."""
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
            height[node] = 0 if graph.nodes[node]["role"] == "output" else None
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
    kinds = {"joint_angle": 0, "oscillator": 1, "control": 2}

    def key(node: str) -> tuple[int, int, int]:
        return (kinds[graph.nodes[node]["source"]], *sort_key(node))

    return key


def _input_specs(graph: nx.DiGraph, nodes: list[str]) -> list[InputSpec]:
    return [
        InputSpec(n, d["source"], d["joint"], d["signal"], d["period"], d["phase"])
        for n, d in ((n, graph.nodes[n]) for n in nodes)
    ]


def _parameters(
    circuit: Circuit, graph: nx.DiGraph, weight_sharing: bool, sign_constraints: bool, init: Init, seed: int
) -> tuple[list[ParameterSpec], dict[tuple[str, str], str], dict[tuple[str, str], int], list[float]]:
    """Learnable parameters (one per group, or one per synapse instance) and every edge's value slot."""
    edges = sorted(graph.edges(data=True), key=lambda e: (e[2]["synapse"], _joint_order(graph, e[0], e[1])))
    names: list[str] = []
    groups: dict[str, str] = {}
    readers: dict[str, int] = {}
    edge_parameter: dict[tuple[str, str], str] = {}
    if weight_sharing:
        # One parameter per group in force, even where this body has no instance of it (a 1-joint
        # body has no proprioceptive synapse), so shared parameters transfer across body lengths.
        in_force = {circuit.synapses[k].group for k in graph.graph["synapses"]} - {None}
        names = [g.name for g in circuit.groups if g.name in in_force]
        groups = {name: name for name in names}
        readers = dict.fromkeys(names, 0)
    for u, v, data in edges:
        if data["group"] is None:
            continue
        name = data["group"] if weight_sharing else f"{data['group']}/{u}->{v}"
        if name not in groups:
            names.append(name)
            groups[name] = data["group"]
        readers[name] = readers.get(name, 0) + 1
        edge_parameter[u, v] = name
    generator = torch.Generator().manual_seed(seed)
    parameters = []
    for name in names:
        group = circuit.group(groups[name])
        sign = group.sign if sign_constraints else "unsigned"
        parameters.append(
            ParameterSpec(name, group.name, sign, _init_value(group, sign_constraints, init, generator), readers[name])
        )
    slot_of = {p.name: 1 + k for k, p in enumerate(parameters)}
    fixed: list[float] = []
    edge_slot: dict[tuple[str, str], int] = {}
    for u, v, data in edges:
        if data["group"] is not None:
            edge_slot[u, v] = slot_of[edge_parameter[u, v]]
        else:
            edge_slot[u, v] = 1 + len(parameters) + len(fixed)
            fixed.append(float(data["weight"]))
    return parameters, edge_parameter, edge_slot, fixed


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
