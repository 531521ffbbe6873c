"""Circuit diagrams drawn from the instanced graph, laid out like the seed notebook's figure.

Columns are layers (inputs left, torques right), each joint has a row band with its dorsal unit
above its ventral one, head at the top, single neurons (oscillators, brake, turn units) above the
head. Excitatory synapses are blue arrows, inhibitory ones vermilion tees (Okabe-Ito colours, safe
for colour-blind readers), unsigned ones grey dots; fixed weights are dashed. The drawing reads only
the graph, so a YAML edit shows up in the next drawing.
"""

from __future__ import annotations

from collections.abc import Mapping

import graphviz
import networkx as nx

from .plan import layer_depths

COLOUR = {"excitatory": "#0072B2", "inhibitory": "#D55E00", "unsigned": "#555555"}
ARROWHEAD = {"excitatory": "normal", "inhibitory": "tee", "unsigned": "dot"}
_SIDE_OFFSET = {"dorsal": 0.45, "ventral": -0.45, None: 0.0}


def positions(graph: nx.DiGraph) -> dict[str, tuple[float, float]]:
    """(x, y) in inches: x by layer, y by joint band (head on top) and side within the band."""
    depth = layer_depths(graph)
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


def draw(graph: nx.DiGraph, weights: Mapping[str, float] | None = None) -> graphviz.Digraph:
    """The diagram; with `weights` (parameter name -> trained value) edges are labelled and sized by them."""
    dot = graphviz.Digraph(graph.graph.get("circuit", "circuit"), engine="neato")
    dot.attr(splines="true", outputorder="edgesfirst", fontname="Helvetica")
    dot.attr("node", fontname="Helvetica", fontsize="11", width="0.55", fixedsize="true", style="filled", fillcolor="white")
    dot.attr("edge", fontname="Helvetica", fontsize="8")
    placed = positions(graph)
    for node, (x, y) in placed.items():
        data = graph.nodes[node]
        shape = {"input": "box", "output": "doublecircle"}.get(data["role"], "circle")
        label = data["label"] or data["cls"]
        if data["joint"] is not None:
            label = f"{label}\n{data['joint']}"
        dot.node(node, label=label, shape=shape, pos=f"{x:.2f},{y:.2f}!", tooltip=node)
    for u, v, data in graph.edges(data=True):
        dot.edge(u, v, **_edge_style(data, weights))
    _legend(dot, min(y for _, y in placed.values()) - 1.6, weights is not None)
    return dot


def _edge_style(data: Mapping, weights: Mapping[str, float] | None) -> dict[str, str]:
    sign = data["sign"]
    style = {"color": COLOUR[sign], "arrowhead": ARROWHEAD[sign], "penwidth": "1.2"}
    if data["group"] is None:
        style.update(style="dashed", label=f"{data['weight']:+g}")
        return style
    style["label"] = data["group"]
    if weights is not None:
        value = weights[data["parameter"]]
        style["label"] = f"{data['group']} {value:+.3g}"
        style["penwidth"] = f"{0.6 + 2.4 * min(abs(value), 2.0) / 2.0:.2f}"
        if value == 0:
            style["color"] = COLOUR[sign] + "40"  # a weight clamped to zero: drawn faint
    return style


def _legend(dot: graphviz.Digraph, bottom: float, trained: bool) -> None:
    """The key to colours, heads and line styles, placed under the lowest joint band."""
    rows = [
        f'<tr><td><font color="{COLOUR["excitatory"]}">&#8594;</font></td><td align="left">excitatory</td></tr>',
        f'<tr><td><font color="{COLOUR["inhibitory"]}">&#8867;</font></td><td align="left">inhibitory</td></tr>',
        f'<tr><td><font color="{COLOUR["unsigned"]}">&#8226;</font></td><td align="left">unsigned</td></tr>',
        '<tr><td>- -</td><td align="left">fixed weight</td></tr>',
        '<tr><td></td><td align="left">labels: parameter group' + (" and trained value" if trained else "") + "</td></tr>",
    ]
    dot.node("legend", label=f'<<table border="1" cellborder="0" cellspacing="2">{"".join(rows)}</table>>',
             shape="plaintext", fixedsize="false", pos=f"0,{bottom:.2f}!")
