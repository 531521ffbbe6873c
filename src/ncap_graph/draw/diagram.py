"""Circuit diagrams drawn from the instanced graph, laid out like the seed notebook's figure.

A `Diagram` is what to draw (nodes pinned in inches, signed edges, a legend), whichever backend
draws it: graphviz (`graphviz_backend.to_graphviz`) or matplotlib (`matplotlib_backend.figure`);
`render.render` picks one and writes the bytes. Columns are layers (inputs left, torques right),
each joint has a row band with its dorsal unit above its ventral one, head at the top, single
neurons (oscillators, brake, turn units) above the head. Excitatory synapses are blue arrows,
inhibitory ones vermilion tees (Okabe-Ito colours, safe for colour-blind readers), unsigned ones
grey dots; fixed weights are dashed. Gap junctions are undirected green lines; a delayed synapse's
label ends in z^-k (k control steps); a leaky neuron shows its time constant under its name. The
drawing reads only the graph, so a YAML edit shows up in the next drawing.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import networkx as nx

from ..compiler.depths import layer_depths
from ..compiler.instance import is_stateful

__all__ = ["ARROWHEAD", "COLOUR", "Diagram", "DiagramEdge", "DiagramNode", "LegendKey", "Shape", "Sign", "circuit_diagram",
           "label_runs", "node_label", "positions"]

Sign = Literal["excitatory", "inhibitory", "unsigned", "electrical"]
Shape = Literal["box", "circle", "doublecircle"]
LegendKey = Literal["excitatory", "inhibitory", "unsigned", "electrical", "fixed", "mlp", "note"]

COLOUR = {"excitatory": "#0072B2", "inhibitory": "#D55E00", "unsigned": "#555555", "electrical": "#009E73"}
MLP_COLOUR = "#999999"
FAINT = "40"  # alpha suffix of a faint edge's colour (#RRGGBBAA, read by both backends)
ARROWHEAD = {"excitatory": "normal", "inhibitory": "tee", "unsigned": "dot", "electrical": "none"}
NODE_INCHES = 0.55
ROLE_SHAPE: dict[str, Shape] = {"input": "box", "output": "doublecircle"}  # any other role: a circle
SIGN_LEGEND: list[tuple[LegendKey, str]] = [(sign, sign) for sign in ("excitatory", "inhibitory", "unsigned")]
_SIDE_OFFSET = {"dorsal": 0.45, "ventral": -0.45, None: 0.0}


@dataclass(frozen=True)
class DiagramNode:
    r"""A unit pinned where both backends place it.

    Attributes:
        id: The node's id: the neuron instance's (`b_d[3]`), or the backend's own (an MLP unit's `L1/0`).
        label: Its text; `^` raises what follows (`b^d`), lines break at `\n` (see `label_runs`).
        x: Its centre, in inches from the left.
        y: Its centre, in inches up.
        shape: 'box' (an input), 'circle' or 'doublecircle' (an output).
        tooltip: The SVG's hover text.

    Examples:
        >>> from ncap_graph.draw.diagram import DiagramNode
        >>> DiagramNode("b_d[0]", "b^d\n0", x=1.8, y=0.45, shape="circle", tooltip="b_d[0]").label.splitlines()
        ['b^d', '0']
    """

    id: str
    label: str
    x: float  # inches
    y: float
    shape: Shape
    tooltip: str


@dataclass(frozen=True)
class DiagramEdge:
    """A connection, styled by what it is (sign, fixed or not, trained value), not by a backend's terms.

    Attributes:
        u: The source node's id.
        v: The target node's id.
        sign: 'excitatory', 'inhibitory' or 'unsigned' (a synapse), 'electrical' (a gap junction: green, no head), or
            None (a plain MLP weight: grey, no head).
        dashed: A fixed weight.
        label: Its text (none where empty).
        label_xy: The label's centre in inches (None: the edge's midpoint).
        width: The line's width, in points.
        faint: A weight at zero (clamped there, or outside the circuit): drawn translucent.

    Examples:
        >>> from ncap_graph.draw.diagram import DiagramEdge
        >>> DiagramEdge("b_d[0]", "m_v[0]", "inhibitory", label="muscle_contra").colour
        '#D55E00'
        >>> DiagramEdge("L0/0", "L1/0", None, faint=True).colour
        '#99999940'
    """

    u: str
    v: str
    sign: Sign | None  # None: a plain MLP weight (grey, no head); 'electrical': a gap junction (green, no head)
    dashed: bool = False  # a fixed weight
    label: str = ""
    label_xy: tuple[float, float] | None = None  # the label's centre in inches (None: the edge's midpoint)
    width: float = 1.2  # points
    faint: bool = False  # a weight at zero: clamped there, or outside the circuit

    @property
    def colour(self) -> str:
        """The edge's colour: by sign (grey for an MLP's), faint where asked."""
        base = MLP_COLOUR if self.sign is None else COLOUR[self.sign]
        return base + FAINT if self.faint else base


@dataclass
class Diagram:
    """What to draw, whichever backend draws it: one description, so both backends show the same picture.

    Attributes:
        name: The drawing's name (graphviz's graph name).
        nodes: The units, pinned.
        edges: The connections, drawn in order: later edges on top.
        legend: (symbol, text) rows of the key: a sign, 'fixed', 'mlp' or 'note' (text only).
        title: A title above the drawing (none where empty).
        curved: Graphviz may bend edges around nodes; False: straight lines.
        font_size: The nodes' labels' size, in points.

    Examples:
        >>> from ncap_graph.draw.diagram import Diagram, DiagramEdge, DiagramNode
        >>> nodes = [DiagramNode("a", "a", 0.0, 0.0, "box", "a"), DiagramNode("b", "b", 1.8, 0.0, "circle", "b")]
        >>> diagram = Diagram("tiny", nodes, [DiagramEdge("a", "b", "excitatory", label="w")], [("excitatory", "excitatory")])
        >>> diagram.curved, diagram.font_size
        (True, 11.0)
    """

    name: str
    nodes: list[DiagramNode]
    edges: list[DiagramEdge]  # drawn in order: later edges on top
    legend: list[tuple[LegendKey, str]]
    title: str = ""
    curved: bool = True  # graphviz may bend edges around nodes; False: straight lines
    font_size: float = 11.0


_RAISED = re.compile(r"\^([-+]?\w+)")  # b^v, o^d, z^-1: what follows the caret is a superscript


def label_runs(text: str) -> list[list[tuple[str, bool]]]:
    r"""A label's lines, each a list of (text, raised) runs, for the backends to typeset: `b^v` is b with a raised v.

    Args:
        text: The label: `^` raises the word that follows (with a sign: `z^-1`), `\n` breaks the line.

    Returns:
        Each line's runs, in order; empty runs left out.

    Examples:
        >>> from ncap_graph.draw.diagram import label_runs
        >>> label_runs("b^v\nz^-1 x")
        [[('b', False), ('v', True)], [('z', False), ('-1', True), (' x', False)]]
    """
    lines = []
    for line in text.split("\n"):
        runs, end = [], 0
        for match in _RAISED.finditer(line):
            runs += [(line[end:match.start()], False), (match.group(1), True)]
            end = match.end()
        lines.append([r for r in [*runs, (line[end:], False)] if r[0]])
    return lines


def node_label(graph: nx.DiGraph, node: str, weights: Mapping[str, float] | None = None) -> str:
    r"""A neuron instance's label.

    Its class label, with its joint below, and a leaky neuron's time constant (τ* if learnable, unless trained `weights` give its
    value).

    Args:
        graph: The instanced graph (`compiled.graph`).
        node: The neuron instance's id.
        weights: Trained values by parameter name, for a learnable time constant's value (None: shown as τ*).

    Returns:
        The label, its lines separated by `\n`.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import node_label
        >>> graph = ng.compile_circuit("swimmer_cpg", joints=1).graph
        >>> node_label(graph, "b_d[0]"), node_label(graph, "hco_d"), node_label(graph, "hco_d", {"tau_hco": 0.12})
        ('b^d\n0', 'h^d\nτ*', 'h^d\nτ 0.12s')
    """
    data = graph.nodes[node]
    label = data["label"] or data["cls"]
    if data["joint"] is not None:
        label += f"\n{data['joint']}"
    tau = data.get("tau")
    if isinstance(tau, str):
        tau = weights[data["tau_parameter"]] if weights is not None else None
        label += "\nτ*" if tau is None else f"\nτ {tau:.2g}s"
    elif tau is not None:
        label += f"\nτ {tau:g}s"
    return label


def _node_shape(graph: nx.DiGraph, node: str) -> Shape:
    return ROLE_SHAPE.get(graph.nodes[node]["role"], "circle")


def positions(graph: nx.DiGraph) -> dict[str, tuple[float, float]]:
    """(x, y) in inches: x by layer, y by joint band (head on top) and side within the band.

    Args:
        graph: The instanced graph (`compiled.graph`).

    Returns:
        Each node's centre, in inches.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import positions
        >>> xy = positions(ng.compile_circuit("swimmer", joints=2).graph)
        >>> xy["q[0]"], xy["q_d[0]"], xy["b_d[0]"], xy["torque[1]"]
        ((0.0, 0.0), (1.8, 0.45), (3.6, 0.45), (7.2, -1.6))
    """
    depth = layer_depths(_feed_forward(graph))
    singles = [n for n, d in graph.nodes(data=True) if d["joint"] is None]
    out: dict[str, tuple[float, float]] = {}
    for node, data in graph.nodes(data=True):
        x = 1.8 * depth[node]
        if data["joint"] is None:
            column = [n for n in singles if depth[n] == depth[node]]
            y = 1.6 + 0.9 * (len(column) - column.index(node))
        else:
            y = -1.6 * data["joint"] + _SIDE_OFFSET[data["side"]]
        out[node] = (x, y)
    return out


def _feed_forward(graph: nx.DiGraph) -> nx.DiGraph:
    """The graph without the synapses that close its cycles, to lay it out by layers.

    Every cycle runs through a delayed synapse or out of a stateful neuron (the validator requires it), and one whose two ends
    share a strongly connected component lies on a cycle, so dropping those leaves no cycle and keeps every feed-forward path.
    """
    if not is_stateful(graph):
        return graph
    component = {n: k for k, nodes in enumerate(nx.strongly_connected_components(graph)) for n in nodes}
    closing = [(u, v) for u, v, d in graph.edges(data=True)
               if (d["delay"] or graph.nodes[u]["tau"] is not None) and component[u] == component[v]]
    return nx.restricted_view(graph, [], closing)


def circuit_diagram(graph: nx.DiGraph, weights: Mapping[str, float] | None = None) -> Diagram:
    """The circuit; with `weights` (parameter name -> trained value) edges are labelled and sized by them.

    Each label sits where it overlaps no other (`labels.place_labels`). `ncap-draw` draws it.

    Args:
        graph: The instanced graph (`compiled.graph`).
        weights: Trained values by parameter name (as `compiled.module.named_weights()`); None labels edges by group.

    Returns:
        What to draw: a node per neuron instance, an edge per synapse and gap junction, the legend.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import circuit_diagram
        >>> compiled = ng.compile_circuit("swimmer", joints=1)
        >>> diagram = circuit_diagram(compiled.graph)
        >>> diagram.name, len(diagram.nodes), [(e.u, e.v, e.label) for e in diagram.edges[4:6]]
        ('swimmer', 10, [('b_d[0]', 'm_d[0]', 'muscle_ipsi'), ('b_d[0]', 'm_v[0]', 'muscle_contra')])
        >>> trained = circuit_diagram(compiled.graph, {p.name: 1.5 for p in compiled.plan.parameters})
        >>> trained.edges[4].label, trained.edges[4].width
        ('muscle_ipsi +1.5', 2.4)
    """
    from .labels import place_labels  # labels reads this module's names

    nodes = [DiagramNode(n, node_label(graph, n, weights), x, y, _node_shape(graph, n), n)
             for n, (x, y) in positions(graph).items()]
    edges = [_circuit_edge(u, v, data, weights) for u, v, data in graph.edges(data=True)]
    gaps = graph.graph.get("gap_junctions", [])
    edges += [_circuit_edge(g["a"], g["b"], {**g, "sign": "electrical", "delay": 0}, weights) for g in gaps]
    label_note = "labels: parameter group" + (" and trained value" if weights is not None else "")
    legend: list[tuple[LegendKey, str]] = [*SIGN_LEGEND, ("fixed", "fixed weight")]
    if gaps:
        legend.append(("electrical", "gap junction (conductance)"))
    if any(d["delay"] for _, _, d in graph.edges(data=True)):
        legend.append(("note", "z^-k: delayed k control steps"))
    if any(d.get("tau") is not None for _, d in graph.nodes(data=True)):
        legend.append(("note", "τ: a leaky neuron's time constant (τ*: learnable)"))
    legend.append(("note", label_note))
    return Diagram(graph.graph.get("circuit", "circuit"), nodes, place_labels(nodes, edges), legend)


def _circuit_edge(u: str, v: str, data: Mapping, weights: Mapping[str, float] | None) -> DiagramEdge:
    delay = f" z^-{data['delay']}" if data["delay"] else ""
    if data["group"] is None:
        return DiagramEdge(u, v, data["sign"], dashed=True, label=f"{data['weight']:+g}{delay}")
    if weights is None:
        return DiagramEdge(u, v, data["sign"], label=f"{data['group']}{delay}")
    value = math.prod(weights[name] for name in data["parameter"].split("*"))  # a product: factorised sharing
    return DiagramEdge(u, v, data["sign"], label=f"{data['group']} {value:+.3g}{delay}",
                       width=0.6 + 2.4 * min(abs(value), 2.0) / 2.0, faint=value == 0)
