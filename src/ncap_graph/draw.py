"""Circuit diagrams drawn from the instanced graph, laid out like the seed notebook's figure.

A `Diagram` is what to draw (nodes pinned in inches, signed edges, a legend), whichever backend
draws it: graphviz (`to_graphviz`, here) or matplotlib (`draw_matplotlib.figure`); `render` picks
one and writes the bytes. Columns are layers (inputs left, torques right), each joint has a row band with its dorsal
unit above its ventral one, head at the top, single neurons (oscillators, brake, turn units) above
the head. Excitatory synapses are blue arrows, inhibitory ones vermilion tees (Okabe-Ito colours,
safe for colour-blind readers), unsigned ones grey dots; fixed weights are dashed. Gap junctions are
undirected green lines; a delayed synapse's label ends in z^-k (k control steps); a leaky neuron shows
its time constant under its name. The drawing reads only the graph, so a YAML edit shows up in the
next drawing.
"""

from __future__ import annotations

import dataclasses
import io
import shutil
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import graphviz
import networkx as nx
from PIL import Image  # pillow: a matplotlib dependency

from .instance import is_stateful
from .plan import layer_depths

Sign = Literal["excitatory", "inhibitory", "unsigned", "electrical"]
Shape = Literal["box", "circle", "doublecircle"]
LegendKey = Literal["excitatory", "inhibitory", "unsigned", "electrical", "fixed", "mlp", "note"]

COLOUR = {"excitatory": "#0072B2", "inhibitory": "#D55E00", "unsigned": "#555555", "electrical": "#009E73"}
MLP_COLOUR = "#999999"
FAINT = "40"  # alpha suffix of a faint edge's colour (#RRGGBBAA, read by both backends)
ARROWHEAD = {"excitatory": "normal", "inhibitory": "tee", "unsigned": "dot", "electrical": "none"}
ENGINE = "neato"  # pinned positions; the graphviz binary `render` needs
FORMATS = {"graphviz": ("svg", "png", "pdf", "dot"), "matplotlib": ("svg", "png", "pdf")}
NODE_INCHES = 0.55
ROLE_SHAPE: dict[str, Shape] = {"input": "box", "output": "doublecircle"}  # any other role: a circle
SIGN_LEGEND: list[tuple[LegendKey, str]] = [(sign, sign) for sign in ("excitatory", "inhibitory", "unsigned")]
_SIDE_OFFSET = {"dorsal": 0.45, "ventral": -0.45, None: 0.0}


@dataclass(frozen=True)
class DiagramNode:
    """A unit pinned where both backends place it."""

    id: str
    label: str
    x: float  # inches
    y: float
    shape: Shape
    tooltip: str


@dataclass(frozen=True)
class DiagramEdge:
    """A connection, styled by what it is (sign, fixed or not, trained value), not by a backend's terms."""

    u: str
    v: str
    sign: Sign | None  # None: a plain MLP weight (grey, no head); 'electrical': a gap junction (green, no head)
    dashed: bool = False  # a fixed weight
    label: str = ""
    width: float = 1.2  # points
    faint: bool = False  # a weight at zero: clamped there, or outside the circuit

    @property
    def colour(self) -> str:
        base = MLP_COLOUR if self.sign is None else COLOUR[self.sign]
        return base + FAINT if self.faint else base


@dataclass
class Diagram:
    """What to draw, whichever backend draws it: one description, so both backends show the same picture."""

    name: str
    nodes: list[DiagramNode]
    edges: list[DiagramEdge]  # drawn in order: later edges on top
    legend: list[tuple[LegendKey, str]]
    title: str = ""
    curved: bool = True  # graphviz may bend edges around nodes; False: straight lines
    font_size: float = 11.0


def node_label(graph: nx.DiGraph, node: str, weights: Mapping[str, float] | None = None) -> str:
    """A neuron instance's label: its class label, with its joint below, and a leaky neuron's time constant
    (τ* if learnable, unless trained `weights` give its value)."""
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
    """(x, y) in inches: x by layer, y by joint band (head on top) and side within the band."""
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
    """The graph without the synapses that close its cycles, to lay it out by layers: every cycle runs through a
    delayed synapse or out of a stateful neuron (the validator requires it), and one whose two ends share a strongly
    connected component lies on a cycle, so dropping those leaves no cycle and keeps every feed-forward path."""
    if not is_stateful(graph):
        return graph
    component = {n: k for k, nodes in enumerate(nx.strongly_connected_components(graph)) for n in nodes}
    closing = [(u, v) for u, v, d in graph.edges(data=True)
               if (d["delay"] or graph.nodes[u]["tau"] is not None) and component[u] == component[v]]
    return nx.restricted_view(graph, [], closing)


def circuit_diagram(graph: nx.DiGraph, weights: Mapping[str, float] | None = None) -> Diagram:
    """The circuit; with `weights` (parameter name -> trained value) edges are labelled and sized by them."""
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
    return Diagram(graph.graph.get("circuit", "circuit"), nodes, edges, legend)


def _circuit_edge(u: str, v: str, data: Mapping, weights: Mapping[str, float] | None) -> DiagramEdge:
    delay = f" z^-{data['delay']}" if data["delay"] else ""
    if data["group"] is None:
        return DiagramEdge(u, v, data["sign"], dashed=True, label=f"{data['weight']:+g}{delay}")
    if weights is None:
        return DiagramEdge(u, v, data["sign"], label=f"{data['group']}{delay}")
    value = weights[data["parameter"]]
    return DiagramEdge(u, v, data["sign"], label=f"{data['group']} {value:+.3g}{delay}",
                       width=0.6 + 2.4 * min(abs(value), 2.0) / 2.0, faint=value == 0)


def render(diagram: Diagram, fmt: str, backend: str = "graphviz") -> bytes:
    """The diagram as a file's bytes. Where graphviz's binary is missing, graphviz falls back to
    matplotlib with a warning (a .dot file needs no binary)."""
    check_format(fmt, backend)
    if backend == "graphviz" and fmt != "dot" and shutil.which(ENGINE) is None:
        warnings.warn(
            f"graphviz's '{ENGINE}' program is not installed (apt-get install graphviz): drawing with matplotlib instead",
            stacklevel=2,
        )
        backend = "matplotlib"
    if backend == "graphviz":
        dot = to_graphviz(diagram)
        try:
            data = dot.source.encode() if fmt == "dot" else dot.pipe(format=fmt, quiet=True)  # quiet: layout notes read as errors
        except graphviz.CalledProcessError as exc:
            if diagram.curved:  # neato's spline router crashes on some layouts (cycles between stacked nodes)
                return render(dataclasses.replace(diagram, curved=False), fmt, backend)
            warnings.warn(f"graphviz's '{ENGINE}' failed ({exc.returncode}): drawing with matplotlib instead", stacklevel=2)
            return render(diagram, fmt, "matplotlib")
    else:
        from .draw_matplotlib import figure_bytes  # matplotlib loads only when it draws

        data = figure_bytes(diagram, fmt)
    return palette_png(data) if fmt == "png" else data


def palette_png(data: bytes) -> bytes:
    """A line drawing needs few colours: a 256-colour palette makes its PNG about 4x smaller, no visible change."""
    image = Image.open(io.BytesIO(data)).convert("RGB").quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


def check_format(fmt: str, backend: str) -> None:
    """Raise ValueError unless `backend` exists and writes `fmt` (a suffix without its dot)."""
    if backend not in FORMATS:
        raise ValueError(f"unknown backend '{backend}': expected {' or '.join(FORMATS)}")
    if fmt not in FORMATS[backend]:
        dotted = [f".{f}" for f in FORMATS[backend]]
        raise ValueError(f"{backend} writes {', '.join(dotted[:-1])} or {dotted[-1]}, not '.{fmt}'")


def to_graphviz(diagram: Diagram) -> graphviz.Digraph:
    """The diagram for graphviz's `neato`, every node pinned at its position."""
    dot = graphviz.Digraph(diagram.name, engine=ENGINE)
    dot.attr(splines="true" if diagram.curved else "line", outputorder="edgesfirst", fontname="Helvetica")
    if diagram.title:
        dot.attr(label=diagram.title, labelloc="t", fontsize="16")
    dot.attr(
        "node",
        fontname="Helvetica",
        fontsize=f"{diagram.font_size:g}",
        width=f"{NODE_INCHES}",
        fixedsize="true",
        style="filled",
        fillcolor="white",
    )
    dot.attr("edge", fontname="Helvetica", fontsize="8")
    for node in diagram.nodes:
        dot.node(node.id, label=node.label, shape=node.shape, pos=f"{node.x:.2f},{node.y:.2f}!", tooltip=node.tooltip)
    for edge in diagram.edges:
        style = {
            "color": edge.colour,
            "arrowhead": "none" if edge.sign is None else ARROWHEAD[edge.sign],
            **({"dir": "none"} if edge.sign == "electrical" else {}),
            "penwidth": f"{edge.width:.2f}",
        }
        if edge.dashed:
            style["style"] = "dashed"
        if edge.label:
            style["label"] = edge.label
        dot.edge(edge.u, edge.v, **style)
    _graphviz_legend(dot, diagram)
    return dot


_LEGEND_SYMBOL = {
    "excitatory": f'<font color="{COLOUR["excitatory"]}">&#8594;</font>',
    "inhibitory": f'<font color="{COLOUR["inhibitory"]}">&#8867;</font>',
    "unsigned": f'<font color="{COLOUR["unsigned"]}">&#8226;</font>',
    "electrical": f'<font color="{COLOUR["electrical"]}">&#8212;</font>',
    "fixed": "- -",
    "mlp": f'<font color="{MLP_COLOUR}">&#8212;</font>',
    "note": "",
}


def legend_table(legend: list[tuple[LegendKey, str]]) -> str:
    """The key to colours, heads and line styles as a graphviz HTML label, one row per entry."""
    rows = "".join(f'<tr><td>{_LEGEND_SYMBOL[key]}</td><td align="left">{text}</td></tr>' for key, text in legend)
    return f'<<table border="1" cellborder="0" cellspacing="2">{rows}</table>>'


def _graphviz_legend(dot: graphviz.Digraph, diagram: Diagram) -> None:
    """The key to colours, heads and line styles, placed under the lowest node."""
    left = min(n.x for n in diagram.nodes)
    bottom = min(n.y for n in diagram.nodes) - 1.6
    dot.node(
        "legend",
        label=legend_table(diagram.legend),
        shape="plaintext",
        fixedsize="false",
        pos=f"{left:.2f},{bottom:.2f}!",
    )
