"""The matplotlib backend.

A `Diagram` drawn with networkx on a matplotlib Figure, for notebooks and for machines without graphviz's binaries.

The axes are in inches (the figure is sized to the diagram), so nodes sit where graphviz pins
them. Signs stay readable without colour: excitatory edges end in an arrow, inhibitory ones in a
bar (a tee), unsigned ones in a dot; fixed weights are dashed.
"""

from __future__ import annotations

import io

import networkx as nx
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .diagram import COLOUR, MLP_COLOUR, NODE_INCHES, Diagram, DiagramEdge, label_runs
from .labels import LABEL_POINTS, label_centre

__all__ = ["DPI", "figure", "figure_bytes"]

DPI = 100
ARROWSTYLE = {"excitatory": "-|>", "inhibitory": "-", "unsigned": "-", "electrical": "-"}  # tees and dots: `_draw_heads`
_NODE_AREA = (NODE_INCHES * 72) ** 2  # a scatter marker's area in points^2
_MARGIN = 0.6
_LEGEND_ROW = 0.24
_TITLE_BAND = 0.6
_TEE_HALF = 0.08  # inches
_LABEL_BOX = {"boxstyle": "square,pad=0.05", "facecolor": "white", "edgecolor": "none"}
_MARKER = {"box": "s", "circle": "o", "doublecircle": "o"}
_LEGEND_HANDLE = {
    "excitatory": {"color": COLOUR["excitatory"], "marker": ">"},
    "inhibitory": {"color": COLOUR["inhibitory"], "marker": "|", "markersize": 9, "markeredgewidth": 2},
    "unsigned": {"color": COLOUR["unsigned"], "marker": "o", "markersize": 4},
    "electrical": {"color": COLOUR["electrical"]},
    "fixed": {"color": "black", "linestyle": "--"},
    "mlp": {"color": MLP_COLOUR},
    "note": {"linestyle": "none"},
}


def mathtext(text: str) -> str:
    """A label for matplotlib: raised runs as mathtext superscripts ($^{v}$), any other $ escaped."""
    return "\n".join("".join(f"$^{{{t}}}$" if raised else t.replace("$", r"\$") for t, raised in runs)
                     for runs in label_runs(text))


def figure(diagram: Diagram) -> Figure:
    """The diagram on a new Figure, kept out of pyplot's figure list: show it in a notebook or `savefig` it.

    One inch per data unit, so nodes sit where graphviz pins them; each signed edge's arrow has the gid 'u -> v'.

    Args:
        diagram: What to draw (`circuit_diagram`, `mlp_diagram`, `embedded_diagram`).

    Returns:
        The figure, sized to the diagram with room for its title and legend.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import circuit_diagram
        >>> from ncap_graph.draw.matplotlib_backend import figure
        >>> fig = figure(circuit_diagram(ng.compile_circuit("swimmer", joints=1).graph))
        >>> fig.get_size_inches().round(2).tolist(), [arrow.get_gid() for arrow in fig.axes[0].patches][:2]
        ([6.6, 6.49], ['q[0] -> q_d[0]', 'q[0] -> q_v[0]'])
    """
    graph = nx.DiGraph()
    graph.add_nodes_from(node.id for node in diagram.nodes)
    graph.add_edges_from((edge.u, edge.v) for edge in diagram.edges)
    pos = {node.id: (node.x, node.y) for node in diagram.nodes}
    fig, ax = _canvas(diagram)
    _draw_edges(ax, graph, pos, diagram.edges)
    for shape, marker in _MARKER.items():
        nodelist = [node.id for node in diagram.nodes if node.shape == shape]
        rims = [(_NODE_AREA, "white"), (0.7 * _NODE_AREA, "none")] if shape == "doublecircle" else [(_NODE_AREA, "white")]
        for area, fill in rims:
            nx.draw_networkx_nodes(graph, pos, nodelist, area, fill, marker, ax=ax, edgecolors="black", linewidths=1.0)
    nx.draw_networkx_labels(graph, pos, {node.id: mathtext(node.label) for node in diagram.nodes}, diagram.font_size, ax=ax)
    handles = [Line2D([], [], label=text, **_LEGEND_HANDLE[key]) for key, text in diagram.legend]
    ax.legend(handles=handles, loc="lower left", fontsize=9, handlelength=2.5, edgecolor="black", fancybox=False)
    return fig


def figure_bytes(diagram: Diagram, fmt: str) -> bytes:
    r"""The figure as .png (at DPI), .svg or .pdf bytes, at the figure's own size.

    Args:
        diagram: What to draw.
        fmt: 'png', 'svg' or 'pdf'.

    Returns:
        The file's bytes.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import circuit_diagram
        >>> from ncap_graph.draw.matplotlib_backend import figure_bytes
        >>> diagram = circuit_diagram(ng.compile_circuit("swimmer", joints=1).graph)
        >>> figure_bytes(diagram, "png")[:8]
        b'\x89PNG\r\n\x1a\n'
    """
    buffer = io.BytesIO()
    figure(diagram).savefig(buffer, format=fmt, dpi=DPI)
    return buffer.getvalue()


def _canvas(diagram: Diagram) -> tuple[Figure, Axes]:
    """A figure one inch per data unit, with room for the title above and the legend below."""
    xs = [node.x for node in diagram.nodes]
    ys = [node.y for node in diagram.nodes]
    left, right = min(xs) - _MARGIN, max(xs) + _MARGIN
    bottom = min(ys) - _MARGIN - _LEGEND_ROW * (len(diagram.legend) + 1)
    top = max(ys) + _MARGIN + (_TITLE_BAND if diagram.title else 0.0)
    fig = Figure(figsize=(right - left, top - bottom), dpi=DPI)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_xlim(left, right)
    ax.set_ylim(bottom, top)
    ax.set_axis_off()
    if diagram.title:
        ax.text((left + right) / 2, top - _TITLE_BAND / 2, diagram.title, ha="center", va="center", fontsize=14)
    return fig, ax


def _draw_edges(ax: Axes, graph: nx.DiGraph, pos: dict[str, tuple[float, float]], edges: list[DiagramEdge]) -> None:
    """Plain MLP weights as one line collection (gid 'weights') underneath; signed edges as arrows, each with gid 'u -> v'."""
    plain = [edge for edge in edges if edge.sign is None]
    if plain:
        lines = nx.draw_networkx_edges(
            graph, pos, [(e.u, e.v) for e in plain], [e.width for e in plain], [e.colour for e in plain], arrows=False, ax=ax
        )
        lines.set_zorder(0)
        lines.set_gid("weights")
    signed = [edge for edge in edges if edge.sign is not None]
    if not signed:
        return
    arrows = nx.draw_networkx_edges(
        graph,
        pos,
        [(e.u, e.v) for e in signed],
        [e.width for e in signed],
        [e.colour for e in signed],
        ["--" if e.dashed else "-" for e in signed],
        arrowstyle=[ARROWSTYLE[e.sign] for e in signed],
        arrowsize=12,
        arrows=True,
        node_size=_NODE_AREA,
        ax=ax,
    )
    for edge, arrow in zip(signed, arrows, strict=True):
        arrow.set_gid(f"{edge.u} -> {edge.v}")
    _draw_heads(ax, pos, signed)
    for edge in (e for e in signed if e.label):  # centred where graphviz centres it
        ax.text(
            *label_centre(edge, pos[edge.u], pos[edge.v]),
            mathtext(edge.label),
            fontsize=LABEL_POINTS,
            ha="center",
            va="center",
            bbox=_LABEL_BOX,
            zorder=4,
        )


def _draw_heads(ax: Axes, pos: dict[str, tuple[float, float]], edges: list[DiagramEdge]) -> None:
    """Tees (inhibitory) and dots (unsigned) at the target's rim, solid even on a dashed edge."""
    tees = [e for e in edges if e.sign == "inhibitory"]
    if tees:
        bars = [_tee(pos[e.u], pos[e.v]) for e in tees]
        ax.add_collection(LineCollection(bars, colors=[e.colour for e in tees], linewidths=2.0, zorder=3, gid="tees"))
    dots = [e for e in edges if e.sign == "unsigned"]
    if dots:
        points = [_rim(pos[e.u], pos[e.v])[0] for e in dots]
        ax.scatter(*zip(*points, strict=True), s=14, c=[e.colour for e in dots], zorder=3, gid="dots")


def _rim(source: tuple[float, float], target: tuple[float, float]) -> tuple[tuple[float, float], tuple[float, float]]:
    """Where an edge meets its target node's rim, and the edge's unit direction."""
    (x1, y1), (x2, y2) = source, target
    length = ((x2 - x1) ** 2 + (y2 - y1) ** 2) ** 0.5
    dx, dy = (x2 - x1) / length, (y2 - y1) / length
    back = NODE_INCHES / 2 + 0.02
    return (x2 - dx * back, y2 - dy * back), (dx, dy)


def _tee(source: tuple[float, float], target: tuple[float, float]) -> list[tuple[float, float]]:
    """The bar across an edge's end."""
    (x, y), (dx, dy) = _rim(source, target)
    return [(x - dy * _TEE_HALF, y + dx * _TEE_HALF), (x + dy * _TEE_HALF, y - dx * _TEE_HALF)]
