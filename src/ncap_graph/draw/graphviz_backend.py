"""The graphviz backend: a `Diagram` as a `neato` graph with every node pinned, and its legend as an HTML table."""

from __future__ import annotations

import html
import io
import math

import graphviz
from PIL import Image  # pillow: a matplotlib dependency

from .diagram import ARROWHEAD, COLOUR, MLP_COLOUR, NODE_INCHES, Diagram, DiagramEdge, DiagramNode, LegendKey, label_runs
from .labels import BOX_HEIGHT, LABEL_POINTS, label_centre

ENGINE = "neato"  # pinned positions; the graphviz binary `render` needs
_PORT_LABEL_POINTS = 10  # graphviz's unit of `labeldistance`, in points


def palette_png(data: bytes) -> bytes:
    """A line drawing needs few colours: a 256-colour palette makes its PNG about 4x smaller, no visible change."""
    image = Image.open(io.BytesIO(data)).convert("RGB").quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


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
    dot.attr("edge", fontname="Helvetica", fontsize=f"{LABEL_POINTS:g}")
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
            style |= _label_style(edge, nodes[edge.u], nodes[edge.v])
        dot.edge(edge.u, edge.v, **style)
    _graphviz_legend(dot, diagram)
    return dot


def _label_style(edge: DiagramEdge, source: DiagramNode, target: DiagramNode) -> dict[str, str]:
    """The label centred at its `label_xy`, on a white ground: a tail label, which graphviz centres `labeldistance`
    x 10 points from where the edge leaves its source's outline, `labelangle` degrees anticlockwise off the edge
    (graphviz places a plain edge label beside the midpoint, whatever lies there)."""
    start, end = (source.x, source.y), (target.x, target.y)
    x, y = label_centre(edge, start, end)
    heading = math.atan2(end[1] - start[1], end[0] - start[0])
    rim = _rim(source, end)
    leaves = (start[0] + rim * math.cos(heading), start[1] + rim * math.sin(heading))
    distance = math.hypot(x - leaves[0], y - leaves[1])
    angle = math.degrees(math.atan2(y - leaves[1], x - leaves[0]) - heading) if distance else 0.0
    table = '<table border="0" cellborder="0" cellspacing="0" cellpadding="1" bgcolor="white"><tr><td>{}</td></tr></table>'
    return {"taillabel": "<" + table.format(html_label(edge.label)[1:-1]) + ">",
            "labelangle": f"{(angle + 180) % 360 - 180:.2f}", "labeldistance": f"{distance * 72 / _PORT_LABEL_POINTS:.3f}"}


def _rim(node: DiagramNode, towards: tuple[float, float]) -> float:
    """Inches from a node's centre to its outline, in the direction of `towards`."""
    dx, dy = abs(towards[0] - node.x), abs(towards[1] - node.y)
    if node.shape != "box":
        return NODE_INCHES / 2
    length = math.hypot(dx, dy)
    return length * min(NODE_INCHES / 2 / dx if dx else math.inf, BOX_HEIGHT / 2 / dy if dy else math.inf)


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
