"""ncap-draw: the diagram is the compiled graph, edge for edge, with signs, and reads trained values."""

import re
import xml.etree.ElementTree as ET

import torch

from conftest import SWIMMER
from ncap_graph import compile_circuit, save_artifact
from ncap_graph.cli import draw_main, run_cli
from ncap_graph.draw import ARROWHEAD, COLOUR, draw

EDGE = re.compile(r'^\s*"?(?P<u>[^"\s]+)"? -> "?(?P<v>[^"\s]+)"? \[(?P<attrs>.*)\]$')


def _edges(source):
    """(pre, post) -> attribute text for every edge in DOT source."""
    return {(m["u"], m["v"]): m["attrs"] for line in source.splitlines() if (m := EDGE.match(line))}


def test_the_drawing_has_exactly_the_graphs_edges_with_their_signs():
    graph = compile_circuit(SWIMMER, joints=4, modules=["speed", "turn"]).graph
    edges = _edges(draw(graph).source)
    assert set(edges) == set(graph.edges)
    for (u, v), attrs in edges.items():
        sign = graph.edges[u, v]["sign"]
        assert f"color=\"{COLOUR[sign]}\"" in attrs and f"arrowhead={ARROWHEAD[sign]}" in attrs
        assert ("style=dashed" in attrs) == (graph.edges[u, v]["group"] is None)


def test_trained_values_label_and_size_the_edges():
    compiled = compile_circuit(SWIMMER, joints=3)
    with torch.no_grad():
        compiled.module.theta.copy_(torch.tensor([1.5, 0.5, 1.25, 0.4]))  # contra wrong-signed: clamped to 0
    edges = _edges(draw(compiled.graph, compiled.module.named_weights()).source)
    assert "bneuron_prop +1.5" in edges["q_d[0]", "b_d[1]"]
    assert "muscle_contra +0" in edges["b_v[1]", "m_d[1]"] and COLOUR["inhibitory"] + "40" in edges["b_v[1]", "m_d[1]"]


def test_cli_writes_svg_from_yaml_and_from_an_artifact(tmp_path):
    svg = tmp_path / "swimmer.svg"
    assert run_cli(draw_main, [str(SWIMMER), "--joints", "5", "--modules", "speed", "-o", str(svg)]) == 0
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg") and "excitatory" in svg.read_text()
    artifact = save_artifact(compile_circuit(SWIMMER, joints=6), tmp_path / "six.ncap")
    png = tmp_path / "six.png"
    assert run_cli(draw_main, [str(artifact), "-o", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run_cli(draw_main, [str(SWIMMER), "--joints", "6", "--weights", str(artifact), "-o", str(tmp_path / "w.svg")]) == 0


def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys):
    artifact = save_artifact(compile_circuit(SWIMMER, joints=3), tmp_path / "three.ncap")
    out = tmp_path / "never.svg"
    assert run_cli(draw_main, [str(SWIMMER), "--no-weight-sharing", "--weights", str(artifact), "-o", str(out)]) == 2
    assert "has no value for" in capsys.readouterr().err
    assert run_cli(draw_main, [str(SWIMMER), "-o", str(tmp_path / "x.jpeg")]) == 2
    assert "expected .svg, .png, .pdf or .dot" in capsys.readouterr().err
    assert not out.exists()
