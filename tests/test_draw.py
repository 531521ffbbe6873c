"""ncap-draw: every drawing is the compiled graph or its embedding, edge for edge, with signs, on either backend."""

import io
import re
import xml.etree.ElementTree as ET

import pytest
import torch
from matplotlib.colors import to_hex
from PIL import Image

from conftest import SWIMMER
from ncap_graph import compile_circuit, embed_mlp, save_artifact
from ncap_graph.cli import draw_main
from ncap_graph.draw.diagram import ARROWHEAD, COLOUR, FAINT, circuit_diagram
from ncap_graph.draw.graphviz_backend import to_graphviz
from ncap_graph.draw.matplotlib_backend import DPI, figure
from ncap_graph.draw.mlp import embedded_diagram, mlp_diagram, unit_id
from ncap_graph.plumbing import run_cli

EDGE = re.compile(r'^\s*"?(?P<u>[^"\s]+)"? -> "?(?P<v>[^"\s]+)"? \[(?P<attrs>.*)\]$')


def _edges(source):
    """(pre, post) -> attribute text for every edge in DOT source."""
    return {(m["u"], m["v"]): m["attrs"] for line in source.splitlines() if (m := EDGE.match(line))}


def _arrows(fig):
    """'u -> v' -> the matplotlib patch drawing that edge."""
    return {patch.get_gid(): patch for patch in fig.axes[0].patches if patch.get_gid()}


def _collection(fig, gid):
    return next(c for c in fig.axes[0].collections if c.get_gid() == gid)


def _mlp_weights(mlp):
    """Every (layer, input unit, output unit) of the embedding's MLP with its mask entry and weight."""
    linears = [layer for layer in mlp if isinstance(layer, torch.nn.Linear)]
    with torch.no_grad():
        return {
            (unit_id(k, i), unit_id(k + 1, j)): (float(linear.parametrizations.weight[0].mask[j, i]), float(linear.weight[j, i]))
            for k, linear in enumerate(linears)
            for j in range(linear.out_features)
            for i in range(linear.in_features)
        }


def _png_size(data):
    return Image.open(io.BytesIO(data)).size


def test_the_drawing_has_exactly_the_graphs_edges_with_their_signs():
    graph = compile_circuit(SWIMMER, joints=4, modules=["speed", "turn"]).graph
    edges = _edges(to_graphviz(circuit_diagram(graph)).source)
    assert set(edges) == set(graph.edges)
    for (u, v), attrs in edges.items():
        sign = graph.edges[u, v]["sign"]
        assert f'color="{COLOUR[sign]}"' in attrs and f"arrowhead={ARROWHEAD[sign]}" in attrs
        assert ("style=dashed" in attrs) == (graph.edges[u, v]["group"] is None)


def test_trained_values_label_and_size_the_edges():
    compiled = compile_circuit(SWIMMER, joints=3)
    with torch.no_grad():
        compiled.module.theta.copy_(torch.tensor([1.5, 0.5, 1.25, 0.4]))  # contra wrong-signed: clamped to 0
    diagram = circuit_diagram(compiled.graph, compiled.module.named_weights())
    edges = _edges(to_graphviz(diagram).source)
    assert "bneuron_prop +1.5" in edges["q_d[0]", "b_d[1]"]
    assert "muscle_contra +0" in edges["b_v[1]", "m_d[1]"] and COLOUR["inhibitory"] + FAINT in edges["b_v[1]", "m_d[1]"]
    fig = figure(diagram)
    assert {"bneuron_prop +1.5", "muscle_contra +0"} <= {text.get_text() for text in fig.axes[0].texts}
    contra = _arrows(fig)["b_v[1] -> m_d[1]"]
    assert to_hex(contra.get_edgecolor(), keep_alpha=True) == (COLOUR["inhibitory"] + FAINT).lower()
    assert contra.get_linewidth() < _arrows(fig)["q_d[0] -> b_d[1]"].get_linewidth()


@pytest.mark.parametrize("sign_constraints", [True, False])
def test_the_matplotlib_drawing_has_exactly_the_graphs_edges_with_their_signs(sign_constraints):
    graph = compile_circuit(SWIMMER, joints=3, modules=["speed", "turn"], sign_constraints=sign_constraints).graph
    fig = figure(circuit_diagram(graph))
    arrows = _arrows(fig)
    assert set(arrows) == {f"{u} -> {v}" for u, v in graph.edges}
    signs = [data["sign"] for _, _, data in graph.edges(data=True)]
    for u, v, data in graph.edges(data=True):
        arrow = arrows[f"{u} -> {v}"]
        assert to_hex(arrow.get_edgecolor()) == COLOUR[data["sign"]].lower()
        assert (arrow.get_linestyle() == "--") == (data["group"] is None)
        assert (type(arrow.get_arrowstyle()).__name__ == "CurveFilledB") == (data["sign"] == "excitatory")
    # without colour, inhibitory edges end in a bar and unsigned ones in a dot
    assert len(_collection(fig, "tees").get_segments()) == signs.count("inhibitory")
    if "unsigned" in signs:
        assert len(_collection(fig, "dots").get_offsets()) == signs.count("unsigned")


def test_the_embedded_drawing_colours_exactly_the_masked_in_weights_with_their_signs():
    compiled = compile_circuit(SWIMMER, joints=4, modules=["speed", "turn"])  # relays, fixed and learnable, both signs
    weights = _mlp_weights(embed_mlp(compiled))
    diagram = embedded_diagram(compiled)
    coloured = {(e.u, e.v): e.sign for e in diagram.edges if e.sign is not None}
    grey = {(e.u, e.v) for e in diagram.edges if e.sign is None}
    expected = {edge: "excitatory" if w > 0 else "inhibitory" for edge, (mask, w) in weights.items() if mask}
    assert coloured == expected and "inhibitory" in coloured.values()
    assert grey == {edge for edge, (mask, _) in weights.items() if not mask}
    assert len(diagram.edges) == len(weights)
    dot = _edges(to_graphviz(diagram).source)
    for edge, sign in coloured.items():
        assert f'color="{COLOUR[sign]}"' in dot[edge] and f"arrowhead={ARROWHEAD[sign]}" in dot[edge]
    labels = {node.tooltip: node.label for node in diagram.nodes}
    assert labels["b_v[2]"] == "b^v\n2" and labels["osc_d@1"] == "o^d\nrelay"


def test_the_mlp_drawing_has_every_weight_of_the_dense_mlp():
    compiled = compile_circuit(SWIMMER, joints=5)
    diagram = mlp_diagram(compiled)
    sizes = [7, 12, 10, 10, 5]  # the summary's "MLP embedding  7 -> 12 -> 10 -> 10 -> 5"
    expected = {(unit_id(k, i), unit_id(k + 1, j)) for k in range(4) for i in range(sizes[k]) for j in range(sizes[k + 1])}
    assert set(_edges(to_graphviz(diagram).source)) == expected == set(_mlp_weights(embed_mlp(compiled)))
    assert all(e.sign is None for e in diagram.edges) and "354 weights" in diagram.title
    assert len(_collection(figure(diagram), "weights").get_segments()) == 354


def test_cli_writes_svg_from_yaml_and_from_an_artifact(tmp_path):
    svg = tmp_path / "swimmer.svg"
    assert run_cli(draw_main, [str(SWIMMER), "--links", "6", "--modules", "speed", "-o", str(svg)]) == 0
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg") and "excitatory" in svg.read_text()
    artifact = save_artifact(compile_circuit(SWIMMER, joints=6), tmp_path / "six.ncap")
    png = tmp_path / "six.png"
    assert run_cli(draw_main, [str(artifact), "-o", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run_cli(draw_main, [str(SWIMMER), "--links", "7", "--weights", str(artifact), "-o", str(tmp_path / "w.svg")]) == 0


def test_cli_draws_the_mlp_and_the_embedding(tmp_path):
    for flag, title in (("--mlp", "354 weights"), ("--embedded", "52 of its 354 weights")):
        svg = tmp_path / f"{flag[2:]}.svg"
        assert run_cli(draw_main, [str(SWIMMER), "--links", "6", flag, "-o", str(svg)]) == 0
        assert ET.parse(svg).getroot().tag.endswith("svg") and title in svg.read_text()


def test_matplotlib_backend_writes_svg_png_and_pdf_with_trained_weights(tmp_path):
    compiled = compile_circuit(SWIMMER, joints=3)
    artifact = save_artifact(compiled, tmp_path / "three.ncap")
    common = [str(SWIMMER), "--links", "4", "--backend", "matplotlib", "--weights", str(artifact)]
    for suffix in ("svg", "png", "pdf"):
        assert run_cli(draw_main, [*common, "-o", str(tmp_path / f"c.{suffix}")]) == 0
    ids = {element.get("id") for element in ET.parse(tmp_path / "c.svg").getroot().iter()}
    assert {f"{u} -> {v}" for u, v in compiled.graph.edges} <= ids
    width, height = figure(circuit_diagram(compiled.graph, compiled.module.named_weights())).get_size_inches() * DPI
    assert _png_size((tmp_path / "c.png").read_bytes()) == (round(width), round(height))
    assert (tmp_path / "c.pdf").read_bytes()[:5] == b"%PDF-"


def test_graphviz_falls_back_to_matplotlib_when_its_binary_is_missing(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("PATH", str(tmp_path))  # no neato, no dot
    png = tmp_path / "fallback.png"
    assert run_cli(draw_main, [str(SWIMMER), "--links", "4", "--embedded", "-o", str(png)]) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 2 and "warning: graphviz's 'neato' program is not installed" in err and "matplotlib" in err
    width, height = figure(embedded_diagram(compile_circuit(SWIMMER, joints=3))).get_size_inches() * DPI
    assert _png_size(png.read_bytes()) == (round(width), round(height))
    dot = tmp_path / "circuit.dot"
    assert run_cli(draw_main, [str(SWIMMER), "--links", "4", "-o", str(dot)]) == 0  # DOT source needs no binary
    assert "warning" not in capsys.readouterr().err and dot.read_text().startswith("digraph swimmer {")


def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys):
    artifact = save_artifact(compile_circuit(SWIMMER, joints=3), tmp_path / "three.ncap")
    out = tmp_path / "never.svg"
    assert run_cli(draw_main, [str(SWIMMER), "--no-weight-sharing", "--weights", str(artifact), "-o", str(out)]) == 2
    assert "has no value for" in capsys.readouterr().err
    assert run_cli(draw_main, [str(SWIMMER), "--mlp", "--weights", str(artifact), "-o", str(out)]) == 2
    assert "--weights labels the circuit drawing" in capsys.readouterr().err
    assert run_cli(draw_main, [str(SWIMMER), "-o", str(tmp_path / "x.jpeg")]) == 2
    assert "cannot write" in capsys.readouterr().err
    assert run_cli(draw_main, [str(SWIMMER), "--backend", "matplotlib", "-o", str(tmp_path / "x.dot")]) == 2
    assert "matplotlib writes .svg, .png or .pdf, not '.dot'" in capsys.readouterr().err
    for argv in (["--backend", "tikz"], ["--mlp", "--embedded"]):
        with pytest.raises(SystemExit) as exit_:
            run_cli(draw_main, [str(SWIMMER), *argv, "-o", str(out)])
        assert exit_.value.code == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["three.ncap"]


CPG = SWIMMER.parent / "swimmer_cpg.yaml"
TIMED = """
name: timed
neurons:
  x: {role: input, source: control, signal: x}
  a: {role: hidden, activation: relu, tau: 0.1}
  b: {role: hidden, activation: relu, tau: 0.2}
  out: {role: output}
synapses:
  - {from: x, to: a, weight: 1}
  - {from: a, to: b, kind: electrical, weight: 0.5}
  - {from: b, to: out, weight: 1, delay: 1}
  - {from: out, to: a, weight: -1, delay: 2}
"""


def test_stateful_neurons_delays_and_gap_junctions_are_drawn():
    from ncap_graph import load_circuit_text

    graph = compile_circuit(load_circuit_text(TIMED), joints=1).graph
    source = to_graphviz(circuit_diagram(graph)).source
    edges = _edges(source)
    assert set(edges) == {*graph.edges, ("a", "b")}  # the gap junction, once, undirected
    assert f'color="{COLOUR["electrical"]}"' in edges["a", "b"] and "dir=none" in edges["a", "b"]
    labels = {m[1]: m[2] for m in re.finditer(r'^\s*"label:([^"]+)" \[(.*)\]$', source, re.M)}  # a label is a node
    assert "z<SUP>-1</SUP>" in labels["b:out"] and "z<SUP>-2</SUP>" in labels["out:a"] and "z<SUP>" not in labels["x:a"]
    assert "τ 0.1s" in source and "τ 0.2s" in source and "gap junction" in source
    cpg = compile_circuit(CPG, joints=5)
    learnable = to_graphviz(circuit_diagram(cpg.graph)).source
    assert learnable.count("τ*") == 4 + 1  # and the legend
    trained = to_graphviz(circuit_diagram(cpg.graph, cpg.module.named_weights())).source
    assert "τ 0.12s" in trained and "τ 0.72s" in trained


def test_cli_draws_a_cyclic_circuit_with_both_backends(tmp_path):
    for backend in ("graphviz", "matplotlib"):
        out = tmp_path / f"cpg-{backend}.png"
        assert run_cli(draw_main, [str(CPG), "-o", str(out), "--backend", backend]) == 0
        assert Image.open(out).size[0] > 400


def test_the_dot_and_json_exports_hold_the_gap_junctions():
    import json

    from ncap_graph import load_circuit_text
    from ncap_graph.data.export import graph_to_dot, graph_to_json

    graph = compile_circuit(load_circuit_text(TIMED), joints=1).graph
    dot = graph_to_dot(graph)
    assert '"a" -> "b" [dir=none, color="#009E73", label="0.5"];' in dot
    data = json.loads(graph_to_json(graph))
    assert data["graph"]["gap_junctions"] == [{"a": "a", "b": "b", "synapse": 1, "group": None, "weight": 0.5, "scale": 1.0,
                                               "note": "", "module": None}]
    assert {(e["source"], e["target"]): e["delay"] for e in data["edges"]}[("b", "out")] == 1


def test_labels_raise_what_follows_a_caret_in_both_backends():
    """b^v is typeset b with a raised v (an HTML <SUP> for graphviz, a mathtext superscript for matplotlib), not
    printed with its caret; the diagram itself keeps the plain text."""
    from ncap_graph.draw.matplotlib_backend import figure

    diagram = circuit_diagram(compile_circuit(SWIMMER, joints=3).graph)
    source = to_graphviz(diagram).source
    assert "label=<b<SUP>v</SUP><BR/>2>" in source and "label=<o<SUP>d</SUP>>" in source
    assert not re.search(r"label=[^\n]*\^", source)
    texts = {t.get_text() for t in figure(diagram).axes[0].texts}
    assert "b$^{v}$\n2" in texts and not any("^" in t and "$" not in t for t in texts)
