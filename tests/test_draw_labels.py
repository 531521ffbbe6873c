"""ncap-draw's edge labels: no two overlap, measured where graphviz and matplotlib actually put them.

Every joint of the swimmer has two `muscle_contra` synapses crossing at their midpoints; a label at each
midpoint lies on the other. The boxes here are the drawn text's (graphviz's `-Tjson` text operations, one line
1.2 font sizes high; matplotlib's rendered label boxes), for the swimmer at several body lengths, with and
without trained values (longer labels), and for the swimmer with its speed and turn modules (long edges that
graphviz bends round nodes) and the CPG swimmer (pairs of opposite edges).
"""

import dataclasses
import itertools
import json
import math
import shutil

import graphviz
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg

from conftest import SWIMMER
from ncap_graph import compile_circuit
from ncap_graph.draw.diagram import circuit_diagram
from ncap_graph.draw.graphviz_backend import to_graphviz
from ncap_graph.draw.labels import label_size
from ncap_graph.draw.matplotlib_backend import figure

CASES = [(joints, trained) for joints in (3, 5, 9) for trained in (False, True)]
OTHERS = [(SWIMMER, ["speed", "turn"]), (SWIMMER.parent / "swimmer_cpg.yaml", None)]  # long bent edges; opposite edges
_LINE = 1.2  # graphviz's line height, in font sizes
_TEXT_OPS = ("_ldraw_", "_tldraw_", "_hldraw_", "_xldraw_")  # an edge's label, tail, head and external labels


def _diagram(joints, trained, modules=None, circuit=SWIMMER):
    compiled = compile_circuit(circuit, joints=joints, modules=modules)
    # trained values, 3 significant figures like a run's: the longest labels a trained swimmer has
    weights = {name: -1.2345 for name in compiled.module.named_weights()} if trained else None
    return circuit_diagram(compiled.graph, weights)


def _graphviz_label_boxes(diagram):
    """(what, left, bottom, right, top) in points of every edge label neato draws (an edge's own label, tail, head
    or external label, or a label node), from its text operations."""
    try:
        layout = json.loads(to_graphviz(diagram).pipe(format="json", quiet=True))
    except graphviz.CalledProcessError:  # neato's spline router crashes on some layouts: `render` draws them straight
        layout = json.loads(to_graphviz(dataclasses.replace(diagram, curved=False)).pipe(format="json", quiet=True))
    names = {node["_gvid"]: node["name"] for node in layout["objects"]}
    drawn = [((names[e["tail"]], names[e["head"]]), e) for e in layout["edges"]]
    drawn += [(node["name"], node) for node in layout["objects"] if node["name"].startswith("label:")]
    boxes = []
    for what, element in drawn:
        for key in (k for k in _TEXT_OPS if k in element):
            size, lines = 14.0, []
            for op in element[key]:
                if op["op"] == "F":
                    size = op["size"]
                elif op["op"] == "T":
                    (x, y), width = op["pt"], op["width"]
                    left = {"l": x, "c": x - width / 2, "r": x - width}[op["align"]]
                    lines.append((left, y - 0.3 * size, left + width, y + (_LINE - 0.3) * size))
            if lines:
                boxes.append((what, *_union(lines)))
    return boxes


def _union(boxes):
    return min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes)


def _overlapping(boxes):
    return [(a[0], b[0]) for a, b in itertools.combinations(boxes, 2)
            if a[1] < b[3] and b[1] < a[3] and a[2] < b[4] and b[2] < a[4]]


@pytest.mark.skipif(shutil.which("neato") is None, reason="graphviz's neato is not installed")
@pytest.mark.parametrize(("joints", "trained"), CASES)
def test_no_two_graphviz_edge_labels_overlap(joints, trained):
    diagram = _diagram(joints, trained)
    boxes = _graphviz_label_boxes(diagram)
    assert len(boxes) == sum(bool(edge.label) for edge in diagram.edges)  # every label drawn, once
    assert _overlapping(boxes) == []


@pytest.mark.skipif(shutil.which("neato") is None, reason="graphviz's neato is not installed")
@pytest.mark.parametrize(("circuit", "modules"), OTHERS, ids=["speed-turn", "cpg"])
@pytest.mark.parametrize("trained", [False, True])
def test_no_two_graphviz_edge_labels_overlap_with_modules_and_in_the_cpg(circuit, modules, trained):
    diagram = _diagram(5, trained, modules, circuit)
    assert _overlapping(_graphviz_label_boxes(diagram)) == []


@pytest.mark.parametrize(("joints", "trained"), CASES)
def test_no_two_matplotlib_edge_labels_overlap(joints, trained):
    diagram = _diagram(joints, trained)
    fig = figure(diagram)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()  # lays out the text boxes
    renderer = canvas.get_renderer()
    labels = [text for text in fig.axes[0].texts if text.get_bbox_patch() is not None]  # edge labels sit on a box
    assert len(labels) == sum(bool(edge.label) for edge in diagram.edges)
    boxes = []
    for text in labels:
        box = text.get_bbox_patch().get_window_extent(renderer)
        boxes.append((text.get_text(), box.x0, box.y0, box.x1, box.y1))
    assert _overlapping(boxes) == []


def test_the_contralateral_labels_leave_their_crossing_and_sit_by_their_own_edges():
    """The labels of a joint's crossing pair are apart (at the midpoint both would sit on the crossing); every
    label is centred on its own edge's line or beside it (its box touching the line), the same in both backends."""
    diagram = _diagram(5, trained=True)
    nodes = {node.id: node for node in diagram.nodes}
    centres = {(e.u, e.v): e.label_xy for e in diagram.edges if e.label}
    for joint in range(5):
        (_, y1), (_, y2) = centres[f"b_d[{joint}]", f"m_v[{joint}]"], centres[f"b_v[{joint}]", f"m_d[{joint}]"]
        assert abs(y1 - y2) > label_size("muscle_contra -1.23")[1]
    for edge in (e for e in diagram.edges if e.label):
        (x, y), u, v = edge.label_xy, nodes[edge.u], nodes[edge.v]
        length = math.hypot(v.x - u.x, v.y - u.y)
        share = ((x - u.x) * (v.x - u.x) + (y - u.y) * (v.y - u.y)) / length**2
        off = abs((x - u.x) * (v.y - u.y) - (y - u.y) * (v.x - u.x)) / length  # the centre's distance from the line
        width, height = label_size(edge.label)
        assert 0.2 <= share <= 0.8 and off <= math.hypot(width, height) / 2 + 0.05
    texts = {tuple(round(c, 6) for c in t.get_position()) for t in figure(diagram).axes[0].texts if t.get_bbox_patch()}
    assert texts == {(round(x, 6), round(y, 6)) for x, y in centres.values()}
