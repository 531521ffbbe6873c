"""Connectome-scale drawings: the class-level diagram and the adjacency matrix are the compiled graph, summed or sorted."""

import io
import re
from collections import Counter, defaultdict

import numpy as np
import pytest
from PIL import Image

from conftest import ROOT
from ncap_graph import compile_circuit
from ncap_graph.cli import draw_main
from ncap_graph.draw.connectome import SIGNS, adjacency, adjacency_bytes, class_circuit, class_graphviz, edge_width
from ncap_graph.draw.diagram import ARROWHEAD, COLOUR
from ncap_graph.plumbing import run_cli

MOTOR = ROOT / "connectomes" / "celegans_motor.yaml"
COOK = ROOT / "connectomes" / "celegans_cook2019.yaml"
EDGE = re.compile(r'^\s*"?(?P<u>[^"\s]+)"? -> "?(?P<v>[^"\s]+)"? \[(?P<attrs>.*)\]$')


@pytest.fixture(scope="module")
def motor():
    return compile_circuit(MOTOR, joints=5).graph


@pytest.fixture(scope="module")
def cook():
    return compile_circuit(COOK, joints=5).graph


def _attr(attrs, name):
    return re.search(rf'\b{name}="?([^"\s]+)"?', attrs).group(1)


def test_the_class_diagram_has_a_node_per_class_and_edges_summing_the_scales(motor):
    classes = Counter(data["cls"] for _, data in motor.nodes(data=True))
    chemical, electrical = defaultdict(float), defaultdict(float)
    for u, v, data in motor.edges(data=True):
        chemical[motor.nodes[u]["cls"], motor.nodes[v]["cls"], data["sign"]] += data["scale"]
    for gap in motor.graph["gap_junctions"]:
        electrical[frozenset((motor.nodes[gap["a"]]["cls"], motor.nodes[gap["b"]]["cls"]))] += gap["scale"]
    circuit = class_circuit(motor)
    assert {node.name: node.units for node in circuit.nodes} == classes and len(classes) == 17
    assert next(n for n in circuit.nodes if n.name == "VB").label == "VB\n5 units, 11 cells"
    largest = max(e.count for e in circuit.edges)
    source = class_graphviz(circuit).source
    drawn = [(m["u"], m["v"], m["attrs"]) for line in source.splitlines() if (m := EDGE.match(line))]
    assert len(drawn) == len(chemical) + len(electrical) == len(circuit.edges)
    assert sum(e.contacts for e in circuit.edges) == motor.number_of_edges() + len(motor.graph["gap_junctions"])
    for u, v, attrs in drawn:
        gap = "dir=none" in attrs
        sign = "electrical" if gap else next(s for s in SIGNS if f"arrowhead={ARROWHEAD[s]}" in attrs)
        count = electrical[frozenset((u, v))] if gap else chemical[u, v, sign]
        assert _attr(attrs, "color") == COLOUR[sign]
        assert float(_attr(attrs, "penwidth")) == pytest.approx(edge_width(count, largest), abs=0.006)
        assert float(_attr(attrs, "label")) == pytest.approx(count, rel=1e-2)
    assert edge_width(1, largest) < edge_width(largest / 4, largest) < edge_width(largest, largest)
    assert class_graphviz(circuit).engine == "dot" and "rankdir=LR" in source


def test_a_whole_connectome_is_laid_out_force_directed(cook):
    circuit = class_circuit(cook)
    assert len(circuit.nodes) == len({d["cls"] for _, d in cook.nodes(data=True)}) > 100
    dot = class_graphviz(circuit)
    assert dot.engine == "sfdp" and "label=" not in "".join(line for line in dot.source.splitlines() if "->" in line)


def test_the_adjacency_matrix_is_the_graph_sorted_by_class_and_joint(cook):
    matrix = adjacency(cook)
    assert sorted(matrix.units) == sorted(cook.nodes) and len(matrix.units) == 299
    index = {unit: k for k, unit in enumerate(matrix.units)}
    for cls, start, stop in matrix.classes:
        members = matrix.units[start:stop]
        assert {cook.nodes[u]["cls"] for u in members} == {cls}
        joints = [cook.nodes[u]["joint"] for u in members]
        assert joints == sorted(joints, key=lambda j: (j is None, j or 0))
    assert [c for c, _, _ in matrix.classes] == list(dict.fromkeys(d["cls"] for _, d in cook.nodes(data=True)))
    assert np.count_nonzero(matrix.chemical) == (matrix.sign >= 0).sum() == cook.number_of_edges()
    for u, v, data in cook.edges(data=True):
        assert matrix.chemical[index[u], index[v]] == data["scale"]
        assert SIGNS[matrix.sign[index[u], index[v]]] == data["sign"]
    expected = np.zeros_like(matrix.electrical)
    for gap in cook.graph["gap_junctions"]:
        a, b = index[gap["a"]], index[gap["b"]]
        expected[a, b] += gap["scale"]
        expected[b, a] += gap["scale"] if a != b else 0
    assert np.array_equal(matrix.electrical, expected) and np.array_equal(expected, expected.T)


def test_the_adjacency_figure_renders_a_whole_connectome(cook):
    png = adjacency_bytes(cook, "png")
    width, height = Image.open(io.BytesIO(png)).size
    assert width > 2000 and height > 1000 and len(png) > 50_000
    assert adjacency_bytes(cook, "svg").lstrip().startswith(b"<?xml")


def test_graphviz_layout_notes_stay_out_of_the_terminal(tmp_path, capfd):
    """neato notes on its stderr that it routes some of this circuit's edges straight: not an error of the user's."""
    assert run_cli(draw_main, [str(MOTOR), "-o", str(tmp_path / "motor.svg")]) == 0
    err = capfd.readouterr().err
    assert "<svg" in (tmp_path / "motor.svg").read_text() and "Warning" not in err and "falling back" not in err


def test_cli_draws_classes_and_the_adjacency_and_refuses_bad_combinations(tmp_path, capsys):
    svg, png, dot = tmp_path / "classes.svg", tmp_path / "adjacency.png", tmp_path / "classes.dot"
    assert run_cli(draw_main, [str(MOTOR), "--level", "class", "-o", str(svg)]) == 0
    assert "<svg" in svg.read_text() and "AVB" in svg.read_text()
    assert run_cli(draw_main, [str(MOTOR), "--level", "class", "-o", str(dot)]) == 0
    assert dot.read_text().startswith("digraph celegans_motor {")
    assert run_cli(draw_main, [str(MOTOR), "--adjacency", "-o", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    capsys.readouterr()
    never = str(tmp_path / "never.svg")
    for argv, message in (
        (["--level", "class", "--mlp"], "--level class draws the circuit"),
        (["--level", "class", "--adjacency"], "--level class draws the circuit"),
        (["--level", "class", "--backend", "matplotlib"], "--level class is laid out by graphviz"),
        (["--adjacency", "--weights", str(MOTOR)], "--weights labels the circuit drawing"),
        (["--level", "class", "--weights", str(MOTOR)], "--weights labels the circuit drawing"),
    ):
        assert run_cli(draw_main, [str(MOTOR), *argv, "-o", never]) == 2
        assert message in capsys.readouterr().err
    assert run_cli(draw_main, [str(MOTOR), "--adjacency", "-o", str(tmp_path / "never.dot")]) == 2
    assert "cannot write" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        run_cli(draw_main, [str(MOTOR), "--adjacency", "--embedded", "-o", never])
    assert exit_.value.code == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adjacency.png", "classes.dot", "classes.svg"]
