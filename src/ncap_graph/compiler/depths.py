"""The graph one substep evaluates (leaky neurons as inputs and drives, delays as inputs) and each node's layer.

The plan lays its layers out by these depths (`plan.make_plan`); lesions (`lesions`) and the circuit drawing
(`draw.diagram`) read the same depths, so all three agree on where a unit sits.
"""

from __future__ import annotations

import networkx as nx

__all__ = ["layer_depths", "within_step_graph"]


def within_step_graph(graph: nx.DiGraph) -> tuple[nx.DiGraph, set[str]]:
    """The graph one substep evaluates, and its sinks (outputs, drives, taps); see `plan`'s module docstring.

    Edges keep their attributes and name the instanced graph's edge they stand for in `origin`.

    Args:
        graph: The instanced graph (`Compiled.graph`).

    Returns:
        The within-step graph (a leaky neuron `n` as the input `n`, its state, and the unit `n:drive`; a delayed
        synapse's source as an input) and its sinks.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.depths import within_step_graph
        >>> step, sinks = within_step_graph(ng.compile_circuit("swimmer_fast", joints=2).graph)  # leaky B-neurons
        >>> sorted(n for n in step if n.startswith("b_d")), sorted(s for s in sinks if "b_d" in s)
        (['b_d[0]', 'b_d[0]:drive', 'b_d[1]', 'b_d[1]:drive'], ['b_d[0]:drive', 'b_d[1]:drive'])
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
    """Layer of each node.

    As late as possible (so a class shares a layer: b_d[0] sits with b_d[1:]), inputs at 0, and units that reach no sink (by
    default: no output) right after their latest input.

    Args:
        graph: An acyclic graph whose nodes have a `role` (a within-step graph, or a memoryless circuit's graph).
        sinks: The nodes that must be reached; None: the outputs.

    Returns:
        Node -> its layer (0 for inputs).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.depths import layer_depths
        >>> depth = layer_depths(ng.compile_circuit("swimmer", joints=2).graph)
        >>> depth["q[0]"], depth["b_d[0]"], depth["m_d[0]"], depth["torque[0]"]
        (0, 2, 3, 4)
    """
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
