"""A second, independent reference for compiled circuits: a plain per-neuron interpreter of the instanced graph.

It reads only the instanced graph (nodes, edges, gap junctions) and parameter values by name, never the plan
or the module's index maps, and evaluates one neuron at a time in numpy float64: slow and readable. Semantics,
as the language reference states them: per substep, every memoryless neuron is evaluated in order from the
held inputs, the stateful neurons' outputs f(v) at the start of the substep and the delayed values; then every
stateful neuron integrates tau dv/dt = -v + rest + chemical input + gap current over dt, its own leak and
conductance exactly (exponential Euler) or explicitly (Euler), its inputs and its neighbours' states held. The
outputs of a control step are the last substep's values; a synapse delayed by k steps reads its pre neuron's value from k control
steps before (0 before the first).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import networkx as nx
import numpy as np

ACTIVATIONS = {
    "identity": lambda x: x,
    "relu": lambda x: max(x, 0.0),
    "graded": lambda x: min(max(x, 0.0), 1.0),
    "tanh": math.tanh,
    "sigmoid": lambda x: 1.0 / (1.0 + math.exp(-x)) if x >= 0 else math.exp(x) / (1.0 + math.exp(x)),
}


class Interpreter:
    """One sample of a compiled circuit, stepped neuron by neuron."""

    def __init__(self, graph: nx.DiGraph, values: Mapping[str, float], timestep: float, substeps: int, method: str,
                 outputs: list[str]):
        self.graph, self.values, self.outputs = graph, dict(values), outputs
        self.dt, self.substeps, self.method = timestep / substeps, substeps, method
        self.stateful = [n for n, d in graph.nodes(data=True) if d["tau"] is not None]
        within = [(u, v) for u, v, d in graph.edges(data=True) if not d["delay"] and graph.nodes[u]["tau"] is None]
        order = nx.DiGraph()
        order.add_nodes_from(graph)
        order.add_edges_from(within)
        self.order = [n for n in nx.topological_sort(order)
                      if graph.nodes[n]["tau"] is None and graph.nodes[n]["role"] != "input"]
        self.v = {n: float(graph.nodes[n]["rest"]) for n in self.stateful}
        self.past: list[dict[str, float]] = []  # the values of earlier control steps, newest first

    def weight(self, data: Mapping) -> float:
        value = self.values[data["parameter"]] if data["group"] is not None else float(data["weight"])
        return data["scale"] * value

    def tau(self, node: str) -> float:
        data = self.graph.nodes[node]
        return self.values[data["tau_parameter"]] if isinstance(data["tau"], str) else float(data["tau"])

    def chemical_input(self, node: str, value: Mapping[str, float]) -> float:
        total = 0.0
        for pre in self.graph.predecessors(node):
            data = self.graph.edges[pre, node]
            k = data["delay"]
            source = value[pre] if k == 0 else (self.past[k - 1][pre] if len(self.past) >= k else 0.0)
            total += self.weight(data) * source
        return total

    def step(self, inputs: Mapping[str, float]) -> list[float]:
        for _ in range(self.substeps):
            value = dict(inputs)
            for node in self.stateful:
                value[node] = ACTIVATIONS[self.graph.nodes[node]["activation"]](self.v[node])
            for node in self.order:
                data = self.graph.nodes[node]
                value[node] = ACTIVATIONS[data["activation"]](data["bias"] + self.chemical_input(node, value))
            drive = {n: self.graph.nodes[n]["rest"] + self.chemical_input(n, value) for n in self.stateful}
            conductance = dict.fromkeys(self.stateful, 0.0)
            for junction in self.graph.graph["gap_junctions"]:
                g = self.weight(junction)
                a, b = junction["a"], junction["b"]
                drive[a] += g * self.v[b]
                drive[b] += g * self.v[a]
                conductance[a] += g
                conductance[b] += g
            for node in self.stateful:
                # tau dv/dt = drive - (1 + g) v: a leak of rate (1 + g) / tau towards drive / (1 + g)
                rate = self.dt / max(self.tau(node), 1e-6) * (1 + conductance[node])
                alpha = rate if self.method == "euler" else 1.0 - math.exp(-rate)
                self.v[node] += alpha * (drive[node] / (1 + conductance[node]) - self.v[node])
        self.past.insert(0, value)
        return [value[o] for o in self.outputs]


def interpret(compiled, x0: np.ndarray, theta: np.ndarray | None = None) -> np.ndarray:
    """Outputs (steps, batch, n_outputs) for input layers x0 (steps, batch, n_inputs), one interpreter per sample;
    `theta` (batch, n_parameters) gives each sample its own raw parameters (clamped to their signs, as the module)."""
    module, integration = compiled.module, compiled.circuit.integration
    lower, upper = module.lower.double().numpy(), module.upper.double().numpy()
    rows = np.broadcast_to(module.theta.detach().double().numpy(), (x0.shape[1], len(module.parameter_names)))
    rows = np.clip(rows if theta is None else theta, lower, upper)
    samples = [Interpreter(compiled.graph, dict(zip(module.parameter_names, row.tolist(), strict=True)), integration.timestep,
                           integration.substeps, integration.method, module.output_names) for row in rows]
    return np.array([[s.step(dict(zip(module.input_names, x[b].tolist(), strict=True))) for b, s in enumerate(samples)]
                     for x in x0])
