"""Drawings that stay legible for whole connectomes (300-500 cells), where a node per neuron instance is a hairball.

- `class_circuit` / `render_classes`: one node per neuron class, one edge per (pre class, post class, kind, sign) whose
  width grows with the synapse count it sums (the instanced edges' `scale`, the count from data); laid out by
  graphviz, `dot` left to right for small circuits, `sfdp` with overlap removal for large ones.
- `adjacency` / `adjacency_bytes`: the unit-by-unit matrix, units sorted by class and joint, chemical and electrical
  synapses side by side, coloured by sign and shaded by count (matplotlib).
Colours, heads and the legend's symbols are the per-cell drawing's (`draw.py`), so the pictures read alike.
"""

from __future__ import annotations

import io
import math
import shutil
from collections import defaultdict
from dataclasses import dataclass
from typing import Literal

import graphviz
import networkx as nx
import numpy as np
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from .diagram import ARROWHEAD, COLOUR, ROLE_SHAPE, LegendKey, Sign
from .graphviz_backend import legend_table, palette_png

__all__ = ["LARGE", "SIGNS", "Adjacency", "ClassCircuit", "ClassEdge", "ClassNode", "Kind", "adjacency", "adjacency_bytes",
           "adjacency_figure", "class_circuit", "class_graphviz", "render_classes"]

Kind = Literal["chemical", "electrical"]
LARGE = 40  # classes: above this, a force-directed layout (sfdp); a layered one (dot) would be kilometres wide
MIN_WIDTH, MAX_WIDTH = 0.4, 6.0  # points: an edge of one synapse, and the circuit's largest
SIGNS: tuple[Sign, ...] = ("excitatory", "inhibitory", "unsigned")  # the adjacency's sign codes index this


@dataclass(frozen=True)
class ClassNode:
    """A neuron class: how many units (instances) it has and how many data cells they merge.

    Attributes:
        name: The class's name.
        role: Its role ('input', 'hidden', 'output'): its node's shape.
        units: Its neuron instances.
        cells: The data cells its instances merge (0 for a body signal or a model neuron).

    Examples:
        >>> from ncap_graph.draw.connectome import ClassNode
        >>> ClassNode("DA", "hidden", units=2, cells=9).label.splitlines()
        ['DA', '2 units, 9 cells']
    """

    name: str
    role: str
    units: int
    cells: int

    @property
    def label(self) -> str:
        """The node's label: its name and how many units (and cells from data) it stands for."""
        if self.cells == 0:  # a body signal or a model neuron, not a cell from data
            return f"{self.name}\n{self.units} unit{'s' * (self.units != 1)}"
        if self.cells == self.units:
            return f"{self.name}\n{self.cells} cell{'s' * (self.cells != 1)}"
        return f"{self.name}\n{self.units} units, {self.cells} cells"


@dataclass(frozen=True)
class ClassEdge:
    """The synapses of one kind and sign from a class to another.

    `count` sums their scales (synapses from data, or 1 for a synapse without a count), `contacts` counts the instanced edges
    (unit pairs).

    Attributes:
        pre: The presynaptic class (a gap junction's first class in circuit order).
        post: The postsynaptic class (a gap junction's second).
        kind: 'chemical' or 'electrical'.
        sign: 'excitatory', 'inhibitory' or 'unsigned'; 'electrical' for a gap junction.
        count: The synapses summed (their scales).
        contacts: The instanced edges summed (unit pairs).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import class_circuit
        >>> edges = class_circuit(ng.compile_circuit("celegans_motor", joints=2).graph).edges
        >>> vb = next(e for e in edges if (e.pre, e.post) == ("VB", "MV"))
        >>> vb.kind, vb.sign, round(vb.count, 2), vb.contacts
        ('chemical', 'excitatory', 8.8, 2)
    """

    pre: str
    post: str
    kind: Kind
    sign: Sign  # 'electrical' for a gap junction (pre, post: the two classes in circuit order)
    count: float
    contacts: int


@dataclass
class ClassCircuit:
    """A circuit drawn per class: a node per neuron class, an edge per class pair and kind.

    Attributes:
        name: The circuit's name.
        nodes: The classes, in circuit order.
        edges: The class pairs' synapses, a `ClassEdge` per (pre, post, kind, sign).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import class_circuit
        >>> circuit = class_circuit(ng.compile_circuit("celegans_motor", joints=2).graph)
        >>> circuit.name, len(circuit.nodes), len(circuit.edges)
        ('celegans_motor', 17, 100)
    """

    name: str
    nodes: list[ClassNode]  # in circuit order
    edges: list[ClassEdge]


def class_circuit(graph: nx.DiGraph) -> ClassCircuit:
    """The instanced graph summed per class: what a class-level drawing shows (`ncap-draw --level class`).

    Args:
        graph: The instanced graph (`compiled.graph`).

    Returns:
        A node per class with its units and cells, an edge per class pair, kind and sign with its summed count.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import class_circuit
        >>> circuit = class_circuit(ng.compile_circuit("celegans_motor", joints=2).graph)
        >>> [node.label.splitlines() for node in circuit.nodes if node.cells][:3]
        [['AVB', '2 cells'], ['AVA', '2 cells'], ['DA', '2 units, 9 cells']]
        >>> [(e.pre, e.post, e.contacts) for e in circuit.edges if e.kind == "electrical"][:2]
        [('AVB', 'AVB', 1), ('AVB', 'AVA', 1)]
    """
    units: dict[str, list[str]] = defaultdict(list)
    for node, data in graph.nodes(data=True):
        units[data["cls"]].append(node)
    nodes = [ClassNode(cls, graph.nodes[members[0]]["role"], len(members),
                       sum(len(graph.nodes[n]["cells"]) for n in members)) for cls, members in units.items()]
    order = {cls: k for k, cls in enumerate(units)}
    sums: dict[tuple[str, str, Kind, Sign], list[float]] = defaultdict(lambda: [0.0, 0])
    for u, v, data in graph.edges(data=True):
        total = sums[graph.nodes[u]["cls"], graph.nodes[v]["cls"], "chemical", data["sign"]]
        total[0] += data["scale"]
        total[1] += 1
    for gap in graph.graph.get("gap_junctions", []):  # undirected: one edge per class pair, in circuit order
        a, b = sorted((graph.nodes[gap["a"]]["cls"], graph.nodes[gap["b"]]["cls"]), key=order.__getitem__)
        total = sums[a, b, "electrical", "electrical"]
        total[0] += gap["scale"]
        total[1] += 1
    edges = [ClassEdge(pre, post, kind, sign, count, int(contacts))
             for (pre, post, kind, sign), (count, contacts) in sums.items()]
    return ClassCircuit(graph.graph.get("circuit", "circuit"), nodes, edges)


def edge_width(count: float, largest: float) -> float:
    """Pen width in points: area-like (square root) growth, so a 100-synapse edge stands out without hiding the rest."""
    return MIN_WIDTH + (MAX_WIDTH - MIN_WIDTH) * math.sqrt(max(count - 1, 0) / max(largest - 1, 1))


def engine(circuit: ClassCircuit) -> str:
    """The graphviz layout for `circuit`: `dot` by layers, `sfdp` (force-directed) for a large one."""
    return "sfdp" if len(circuit.nodes) > LARGE else "dot"


def class_graphviz(circuit: ClassCircuit) -> graphviz.Digraph:
    """The class-level drawing for graphviz: large circuits get straight, translucent edges (the thin ones faint).

    Laid out by `dot` left to right, or by `sfdp` with overlap removal above `LARGE` classes; an edge's width grows
    with the square root of its count, and a small circuit's edges are labelled with it.

    Args:
        circuit: The circuit per class (`class_circuit`).

    Returns:
        The graph, its engine chosen for the circuit's size, the legend as its label.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import class_circuit, class_graphviz
        >>> dot = class_graphviz(class_circuit(ng.compile_circuit("celegans_motor", joints=2).graph))
        >>> dot.engine
        'dot'
        >>> print(next(line.strip() for line in dot.source.splitlines() if line.strip().startswith("VB -> MV")))
        VB -> MV [label=8.8 arrowhead=normal color="#0072B2" penwidth=5.81 tooltip="VB → MV: 8.803 synapses, 2 unit pairs"]
    """
    large = len(circuit.nodes) > LARGE
    dot = graphviz.Digraph(circuit.name, engine=engine(circuit))
    dot.attr(outputorder="edgesfirst", fontname="Helvetica", labelloc="b")
    if large:
        dot.attr(overlap="prism", overlap_scaling="-4", sep="+6", splines="false", K="1.2")
    else:
        dot.attr(rankdir="LR", splines="true", nodesep="0.3", ranksep="0.9")
    dot.attr("node", fontname="Helvetica", fontsize="10" if large else "11", style="filled", fillcolor="white",
             margin="0.04" if large else "0.08")
    dot.attr("edge", fontname="Helvetica", fontsize="8", arrowsize="0.5" if large else "0.8")
    for node in circuit.nodes:
        dot.node(node.name, label=node.label, shape=ROLE_SHAPE.get(node.role, "ellipse"))
    largest = max((edge.count for edge in circuit.edges), default=1.0)
    for edge in sorted(circuit.edges, key=lambda e: e.count):  # the strongest on top
        fraction = math.sqrt(edge.count / largest)
        alpha = f"{round(64 + 191 * fraction):02X}" if large else ""
        style = {"color": COLOUR[edge.sign] + alpha, "penwidth": f"{edge_width(edge.count, largest):.2f}",
                 "arrowhead": ARROWHEAD[edge.sign],
                 "tooltip": f"{edge.pre} → {edge.post}: {edge.count:.4g} synapses, {edge.contacts} unit pairs"}
        if edge.kind == "electrical":
            style["dir"] = "none"
        if not large:
            style["label"] = f"{edge.count:.3g}"
        dot.edge(edge.pre, edge.post, **style)
    dot.attr(label=legend_table(_class_legend(circuit, largest)))
    return dot


def _class_legend(circuit: ClassCircuit, largest: float) -> list[tuple[LegendKey, str]]:
    contacts = sum(edge.contacts for edge in circuit.edges if edge.kind == "chemical")
    gaps = sum(edge.contacts for edge in circuit.edges if edge.kind == "electrical")
    legend: list[tuple[LegendKey, str]] = [(sign, sign) for sign in SIGNS if any(e.sign == sign for e in circuit.edges)]
    if gaps:
        legend.append(("electrical", "gap junction"))
    units = sum(node.units for node in circuit.nodes)
    legend += [
        ("note", f"<b>{circuit.name}</b>: {len(circuit.nodes)} classes, {units} units, "
                 f"{contacts} chemical and {gaps} electrical unit pairs"),
        ("note", f"width: synapses summed per class pair (1 to {largest:.4g})"
                 + ("" if len(circuit.nodes) > LARGE else ", the label")),
    ]
    return legend


def render_classes(circuit: ClassCircuit, fmt: str) -> bytes:
    """The class-level drawing as .svg, .png, .pdf or .dot bytes; it needs graphviz's binary (but for .dot).

    Args:
        circuit: The circuit per class (`class_circuit`).
        fmt: 'svg', 'png', 'pdf' or 'dot'.

    Returns:
        The file's bytes (a PNG with a 256-colour palette).

    Raises:
        ValueError: `fmt` is none of those, or the layout's graphviz program is not installed.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import class_circuit, render_classes
        >>> circuit = class_circuit(ng.compile_circuit("celegans_motor", joints=2).graph)
        >>> render_classes(circuit, "dot")[:22], render_classes(circuit, "svg")[:5]
        (b'digraph celegans_motor', b'<?xml')
        >>> render_classes(circuit, "jpg")
        Traceback (most recent call last):
        ...
        ValueError: the class-level drawing writes .svg, .png, .pdf or .dot, not '.jpg'
    """
    if fmt not in ("svg", "png", "pdf", "dot"):
        raise ValueError(f"the class-level drawing writes .svg, .png, .pdf or .dot, not '.{fmt}'")
    dot = class_graphviz(circuit)
    if fmt == "dot":
        return dot.source.encode()
    if shutil.which(dot.engine) is None:
        raise ValueError(f"graphviz's '{dot.engine}' program is not installed (apt-get install graphviz): "
                         "the class-level drawing needs it (or write .dot)")
    data = dot.pipe(format=fmt, quiet=True)  # quiet: layout notes (edges routed straight) read as errors
    return palette_png(data) if fmt == "png" else data


@dataclass
class Adjacency:
    """Unit-by-unit synapse counts, rows presynaptic, columns postsynaptic, units sorted by class then joint.

    Attributes:
        name: The circuit's name.
        units: The neuron instances, the matrices' row and column order.
        classes: (class, first row, row after its last) per class, in circuit order.
        chemical: The summed scale per (pre, post) unit pair; 0 where none.
        sign: Each pair's sign as an index into `SIGNS`; -1 where no chemical synapse.
        electrical: Symmetric: the summed scale of the gap junctions between two units.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import SIGNS, adjacency
        >>> matrix = adjacency(ng.compile_circuit("celegans_motor", joints=2).graph)
        >>> pre, post = matrix.units.index("VB[0]"), matrix.units.index("MV[0]")
        >>> round(float(matrix.chemical[pre, post]), 3), SIGNS[matrix.sign[pre, post]], matrix.classes[-1]
        (2.972, 'excitatory', ('torque', 30, 32))
    """

    name: str
    units: list[str]
    classes: list[tuple[str, int, int]]  # class, first row, row after its last
    chemical: np.ndarray  # summed scale per (pre, post); 0 where none
    sign: np.ndarray  # index into SIGNS, -1 where no chemical synapse
    electrical: np.ndarray  # symmetric: summed scale of the gap junctions between two units


def adjacency(graph: nx.DiGraph) -> Adjacency:
    """The instanced graph as matrices, in the circuit's class order (how the YAML lists its neurons).

    Args:
        graph: The instanced graph (`compiled.graph`).

    Returns:
        Its chemical counts, signs and gap junctions, unit by unit.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import adjacency
        >>> matrix = adjacency(ng.compile_circuit("celegans_motor", joints=2).graph)
        >>> len(matrix.units), matrix.units[:4], matrix.chemical.shape, bool((matrix.electrical == matrix.electrical.T).all())
        (32, ['q[0]', 'q[1]', 'osc_d', 'osc_v'], (32, 32), True)
    """
    by_class: dict[str, list[str]] = defaultdict(list)
    for node, data in graph.nodes(data=True):
        by_class[data["cls"]].append(node)
    units: list[str] = []
    classes = []
    for cls, members in by_class.items():
        members.sort(key=lambda n: (graph.nodes[n]["joint"] is None, graph.nodes[n]["joint"] or 0))  # stable: names
        classes.append((cls, len(units), len(units) + len(members)))
        units += members
    index = {unit: k for k, unit in enumerate(units)}
    n = len(units)
    chemical, electrical = np.zeros((n, n)), np.zeros((n, n))
    sign = np.full((n, n), -1, dtype=np.int8)
    for u, v, data in graph.edges(data=True):
        chemical[index[u], index[v]] = data["scale"]
        sign[index[u], index[v]] = SIGNS.index(data["sign"])
    for gap in graph.graph.get("gap_junctions", []):
        a, b = index[gap["a"]], index[gap["b"]]
        electrical[a, b] += gap["scale"]
        if a != b:
            electrical[b, a] += gap["scale"]
    return Adjacency(graph.graph.get("circuit", "circuit"), units, classes, chemical, sign, electrical)


def adjacency_figure(matrix: Adjacency) -> Figure:
    """Two panels, chemical and electrical.

    A cell's colour is its sign, its shade the log of its synapse count; class labels alternate between the two sides of each axis
    so that 150 of them stay readable.

    Args:
        matrix: The adjacency (`adjacency`).

    Returns:
        The figure (kept out of pyplot's figure list), 5 to 12 inches a panel.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import adjacency, adjacency_figure
        >>> fig = adjacency_figure(adjacency(ng.compile_circuit("celegans_motor", joints=2).graph))
        >>> [ax.get_title() for ax in fig.axes if ax.get_title()]
        ['chemical synapses (row → column)', 'gap junctions (symmetric)']
        >>> fig.get_suptitle()
        'celegans_motor: 32 units in 17 classes, 145 chemical unit pairs (74 synapses), 56 gap-junction pairs'
    """
    n = len(matrix.units)
    panel = min(max(0.04 * n, 5.0), 12.0)  # inches
    fig = Figure(figsize=(2 * panel + 3.2, panel + 3.0), dpi=120)
    inches_x, inches_y = fig.get_size_inches()
    left, bottom, width, height, gap = 1.0 / inches_x, 1.5 / inches_y, panel / inches_x, panel / inches_y, 1.2 / inches_x
    chemical = matrix.chemical
    planes = [
        ("chemical synapses (row → column)", _shaded(chemical, [to_rgb(COLOUR[s]) for s in SIGNS], matrix.sign)),
        ("gap junctions (symmetric)", _shaded(matrix.electrical, [to_rgb(COLOUR["electrical"])],
                                              np.where(matrix.electrical > 0, 0, -1))),
    ]
    centres = [(start + stop - 1) / 2 for _, start, stop in matrix.classes]
    names = [cls for cls, _, _ in matrix.classes]
    font = _label_size(centres, panel * 72 / n)
    for k, (title, image) in enumerate(planes):
        ax = fig.add_axes((left + k * (width + gap), bottom, width, height))
        ax.imshow(image, interpolation="nearest", extent=(-0.5, n - 0.5, n - 0.5, -0.5))
        for _, start, _ in matrix.classes[1:]:
            ax.axhline(start - 0.5, color="#BBBBBB", linewidth=0.3)
            ax.axvline(start - 0.5, color="#BBBBBB", linewidth=0.3)
        ax.set_title(title, fontsize=12, pad=8 + 0.7 * font * max(map(len, names)))  # above the top labels
        ax.set_xlabel("postsynaptic" if k == 0 else "unit", fontsize=10)
        ax.set_ylabel("presynaptic" if k == 0 else "unit", fontsize=10)
        ax.set_yticks(centres[::2], names[::2], fontsize=font)  # even classes left and below, odd ones right and above
        ax.set_xticks(centres[::2], names[::2], fontsize=font, rotation=90)
        right, top = ax.secondary_yaxis("right"), ax.secondary_xaxis("top")
        right.set_yticks(centres[1::2], names[1::2], fontsize=font)
        top.set_xticks(centres[1::2], names[1::2], fontsize=font, rotation=90)
        for twin in (right, top):
            twin.tick_params(length=2, pad=1)
        ax.tick_params(length=2, pad=1)
    contacts = int((matrix.sign >= 0).sum())
    gaps = int(np.triu(matrix.electrical > 0).sum())
    fig.suptitle(f"{matrix.name}: {n} units in {len(matrix.classes)} classes, {contacts} chemical unit pairs "
                 f"({chemical.sum():.0f} synapses), {gaps} gap-junction pairs", fontsize=13, y=1 - 0.25 / inches_y)
    handles = [Patch(color=COLOUR[s], label=s) for s in SIGNS] + [Patch(color=COLOUR["electrical"], label="gap junction")]
    fig.legend(handles=handles, loc="lower center", ncols=4, fontsize=10, frameon=False,
               title="shade: synapse count (log scale); lines: class boundaries", title_fontsize=10)
    return fig


def _shaded(counts: np.ndarray, colours: list[tuple[float, float, float]], code: np.ndarray) -> np.ndarray:
    """An RGB image: white where `code` is -1, else colours[code] blended towards white for small counts."""
    image = np.ones((*counts.shape, 3))
    present = code >= 0
    if not present.any():
        return image
    strength = np.log1p(counts) / np.log1p(counts[present].max())
    shade = (0.3 + 0.7 * strength)[..., None]
    palette = np.asarray(colours)[np.where(present, code, 0)]
    image[present] = (1 - shade[present]) + shade[present] * palette[present]
    return image


def _label_size(centres: list[float], points_per_unit: float) -> float:
    """The largest font (5-9 pt) whose labels, alternating sides, do not overlap on the same side."""
    spacing = min((b - a for a, b in zip(centres, centres[2:], strict=False)), default=float(len(centres)) or 1.0)
    return min(max(0.85 * spacing * points_per_unit, 5.0), 9.0)


def adjacency_bytes(graph: nx.DiGraph, fmt: str) -> bytes:
    """The adjacency figure as .png, .svg or .pdf bytes (`ncap-draw --adjacency`).

    Args:
        graph: The instanced graph (`compiled.graph`).
        fmt: 'png', 'svg' or 'pdf'.

    Returns:
        The file's bytes (a PNG with a 256-colour palette).

    Raises:
        ValueError: `fmt` is none of those.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.connectome import adjacency_bytes
        >>> adjacency_bytes(ng.compile_circuit("swimmer", joints=1).graph, "svg")[:5]
        b'<?xml'
    """
    if fmt not in ("svg", "png", "pdf"):
        raise ValueError(f"the adjacency figure writes .svg, .png or .pdf, not '.{fmt}'")
    buffer = io.BytesIO()
    adjacency_figure(adjacency(graph)).savefig(buffer, format=fmt)
    return palette_png(buffer.getvalue()) if fmt == "png" else buffer.getvalue()
