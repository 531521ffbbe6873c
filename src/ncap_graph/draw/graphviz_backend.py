"""The graphviz backend: a `Diagram` as a `neato` graph with every node pinned, and its legend as an HTML table."""

from __future__ import annotations

import html
import io

import graphviz
from PIL import Image  # pillow: a matplotlib dependency

from .diagram import ARROWHEAD, COLOUR, MLP_COLOUR, NODE_INCHES, Diagram, DiagramEdge, DiagramNode, LegendKey, label_runs
from .labels import LABEL_POINTS, label_centre

__all__ = ["ENGINE", "to_graphviz"]

ENGINE = "neato"  # pinned positions; the graphviz binary `render` needs


def palette_png(data: bytes) -> bytes:
    """A line drawing needs few colours: a 256-colour palette makes its PNG about 4x smaller, no visible change."""
    image = Image.open(io.BytesIO(data)).convert("RGB").quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


def to_graphviz(diagram: Diagram) -> graphviz.Digraph:
    """The diagram for graphviz's `neato`, every node pinned at its position.

    Each edge's label is a node of its own, pinned where `labels.place_labels` put it; the legend an HTML table under
    the lowest node. `render.render` pipes it through the binary; in a notebook the object shows itself.

    Args:
        diagram: What to draw (`circuit_diagram`, `mlp_diagram`, `embedded_diagram`).

    Returns:
        The graph (`.source` its DOT text, `.pipe(format=...)` the drawing's bytes).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import circuit_diagram
        >>> from ncap_graph.draw.graphviz_backend import to_graphviz
        >>> dot = to_graphviz(circuit_diagram(ng.compile_circuit("swimmer", joints=1).graph))
        >>> dot.engine, dot.source.splitlines()[4].strip()
        ('neato', '"q[0]" [label=<q<BR/>0> pos="0.00,0.00!" shape=box tooltip="q[0]"]')
        >>> dot.pipe(format="svg", quiet=True)[:5]  # quiet: neato's notes on the label nodes
        b'<?xml'
    """
    dot = graphviz.Digraph(diagram.name, engine=ENGINE)
    # esep 0: the routes keep no margin round the label nodes (points), which would bend them
    dot.attr(splines="true" if diagram.curved else "line", outputorder="edgesfirst", fontname="Helvetica", esep="0")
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
    dot.attr("edge", fontname="Helvetica")
    for node in diagram.nodes:
        dot.node(node.id, label=html_label(node.label), shape=node.shape, pos=f"{node.x:.2f},{node.y:.2f}!", tooltip=node.tooltip)
    nodes = {node.id: node for node in diagram.nodes}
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
            style["tooltip"] = edge.label  # the SVG's hover text; the label itself is a node of its own
        dot.edge(edge.u, edge.v, **style)
    for edge in (e for e in diagram.edges if e.label):
        _label_node(dot, edge, nodes[edge.u], nodes[edge.v])
    _graphviz_legend(dot, diagram)
    return dot


def label_node_id(u: str, v: str) -> str:
    """The id of the node that carries the label of edge u -> v."""
    return f"label:{u}:{v}"


def _label_node(dot: graphviz.Digraph, edge: DiagramEdge, source: DiagramNode, target: DiagramNode) -> None:
    """The edge's label, on a white ground, pinned at its `label_xy`.

    A node of no size (no obstacle to the routed edges) whose label overflows it, drawn after the edges.
    Graphviz places an edge's own labels (label, tail and head labels) from the route it chose, which bends round
    nodes and splits opposite edges: not where `labels.place_labels` measured the room.
    """
    x, y = label_centre(edge, (source.x, source.y), (target.x, target.y))
    table = '<table border="0" cellborder="0" cellspacing="0" cellpadding="1" bgcolor="white"><tr><td>{}</td></tr></table>'
    dot.node(label_node_id(edge.u, edge.v), label="<" + table.format(html_label(edge.label)[1:-1]) + ">",
             shape="plaintext", width="0.01", height="0.01", margin="0", fontsize=f"{LABEL_POINTS:g}",
             pos=f"{x:.3f},{y:.3f}!", tooltip=f"{edge.u} -> {edge.v}")


def html_label(text: str) -> str:
    """A label as a graphviz HTML-like label: raised runs as <SUP>, lines as <BR/>, the rest escaped."""
    lines = ("".join(f"<SUP>{html.escape(t)}</SUP>" if raised else html.escape(t) for t, raised in runs)
             for runs in label_runs(text))
    return "<" + "<BR/>".join(lines) + ">"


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
