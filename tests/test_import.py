"""ncap-import and the language of cells from data: counts as the datasets give them, signs, classes, body
positions, contacts, round trips, and located errors for bad input."""

import json
import warnings

import networkx as nx
import numpy as np
import pytest
import torch
import yaml

from conftest import ROOT
from ncap_graph import compile_circuit, load_circuit, load_circuit_text
from ncap_graph.cli import compile_main
from ncap_graph.compiler.instance import instantiate, joint_of
from ncap_graph.data.body import LUMPED_MUSCLES, MOTOR_CIRCUIT, default_cells, split_lumped_muscles
from ncap_graph.data.classes import DEFAULT_RULES, classify
from ncap_graph.data.datasets import DATASETS, cect_dir, load_dataset, read_csv
from ncap_graph.data.importer import import_circuit
from ncap_graph.data.options import ImportOptions
from ncap_graph.import_cli import import_main
from ncap_graph.language.errors import CircuitError, CircuitWarning
from ncap_graph.plumbing import run_cli

MOTOR = ROOT / "connectomes" / "celegans_motor.yaml"
COOK = ROOT / "connectomes" / "celegans_cook2019.yaml"


def _raw(name: str) -> dict:
    return json.loads((cect_dir() / DATASETS[name].file).read_text())


@pytest.mark.parametrize("name", sorted(DATASETS))
def test_each_dataset_imports_with_the_datasets_own_counts(name):
    raw, connectome = _raw(name), load_dataset(name)
    assert connectome.cells == raw["nodes"]
    chemical = sum(np.asarray(m) for k, m in raw["connections"].items() if k != "Generic_GJ")
    gap = np.asarray(raw["connections"]["Generic_GJ"])
    assert len(connectome.chemical) == np.count_nonzero(chemical)
    assert sum(connectome.chemical.values()) == chemical.sum()
    # each gap junction once; the symmetric matrix holds it twice, and a cell's junction with itself is no coupling
    off_diagonal = gap - np.diag(np.diag(gap))
    assert np.array_equal(off_diagonal, off_diagonal.T)
    assert 2 * len(connectome.electrical) == np.count_nonzero(off_diagonal)
    assert 2 * sum(connectome.electrical.values()) == off_diagonal.sum()


def test_cook2019_has_the_published_sizes_and_transmitters():
    connectome = load_dataset("cook2019")
    assert len(connectome.cells) == 473 and len(connectome.chemical) == 4879
    assert connectome.transmitters["DD1"] == ("GABA",) and connectome.transmitters["VB1"] == ("Acetylcholine",)
    assert "eLife" in connectome.transmitter_source and "Nature 571" in connectome.citation


def test_class_rules():
    classes = classify(["VB01", "VB11", "DD3", "AVBL", "AVBR", "AVL", "MDL05", "MVR24", "RMDDL", "RMDDR", "I1L"],
                       DEFAULT_RULES)
    assert classes["VB01"] == ("VB", 1) and classes["VB11"] == ("VB", 11) and classes["DD3"] == ("DD", 3)
    assert classes["AVBL"] == classes["AVBR"] == ("AVB", None)
    assert classes["AVL"] == ("AVL", None)  # no mirror cell: its own class
    assert classes["MDL05"] == ("MD", 5) and classes["MVR24"] == ("MV", 24)
    assert classes["RMDDL"] == ("RMDD", None) and classes["I1L"] == ("I1L", None)  # I1R is not in the list
    custom = classify(["AVBL", "AVBR"], [r"^(?P<class>AV)B[LR]$"])
    assert custom["AVBL"] == ("AV", None)
    with pytest.raises(CircuitError, match="no \\(\\?P<class>"):
        classify(["AVBL"], [r"^AV"])
    with pytest.raises(CircuitError, match="gives AVBL the index 'B'"):
        classify(["AVBL"], [r"^(?P<class>AV)(?P<index>B)L$"])


def _motor(**options) -> tuple[dict, str]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        text = import_circuit(load_dataset("cook2019"), ImportOptions(name="motor", **options))
    return yaml.safe_load(text), text


def _groups_of(data: dict, pre: str, post: str, kind: str = "chemical") -> list[dict]:
    return [data["groups"][s["group"]] for s in data["synapses"]
            if s["from"] == pre and s["to"] == post and s.get("kind", "chemical") == kind]


def test_signs_come_from_the_presynaptic_transmitter_with_overrides():
    data, _ = _motor()
    assert _groups_of(data, "DD", "MD")[0]["sign"] == "inhibitory"  # GABA
    assert _groups_of(data, "VB", "MV")[0]["sign"] == "excitatory"  # acetylcholine
    assert _groups_of(data, "VB", "VB", "electrical")[0]["sign"] == "positive"  # a conductance
    overridden, _ = _motor(pair_signs={("DD", "MD"): "unsigned"}, signs={"GABA": "excitatory", "Acetylcholine": "excitatory",
                                                                         "Glutamate": "excitatory"})
    assert _groups_of(overridden, "DD", "MD")[0]["sign"] == "unsigned"
    assert _groups_of(overridden, "DD", "VD")[0]["sign"] == "excitatory"
    learnt, _ = _motor(learn_signs=True)
    assert {g["sign"] for g in learnt["groups"].values() if not g["doc"].startswith(("the ", "tau"))} <= {"unsigned", "positive"}


def test_unknown_transmitters_give_unsigned_synapses_and_a_counted_warning():
    with pytest.warns(CircuitWarning, match=r"^2 presynaptic cells have no transmitter sign \(ASIL, ASIR\)"):
        text = import_circuit(load_dataset("cook2019"), ImportOptions(cells=["ASI", "AIY", "VB", "DB"]))
    data = yaml.safe_load(text)
    assert {g["sign"] for g in _groups_of(data, "ASI", "AIY")} == {"unsigned"}  # ASI's transmitter: betaine


def test_the_import_keeps_every_selected_synapse_count():
    connectome = load_dataset("cook2019")
    data, _ = _motor()
    cells = {c for body in data["neurons"].values() for c in body.get("cells", ())}
    neurons = {c for name, body in data["neurons"].items() if name not in ("MD", "MV") for c in body.get("cells", ())}
    contacts = [s for s in data["synapses"] if isinstance(s.get("map"), dict)]
    chemical = sum(n for s in contacts if s.get("kind") != "electrical" for _, _, n in s["map"]["contacts"])
    electrical = sum(n for s in contacts if s.get("kind") == "electrical" for _, _, n in s["map"]["contacts"])
    assert chemical == sum(n for (a, b), n in connectome.chemical.items() if a in neurons and b in cells)
    assert electrical == sum(n for (a, b), n in connectome.electrical.items() if a in neurons and b in neurons)
    assert len(neurons) == 11 + 9 + 7 + 6 + 12 + 11 + 13 + 2 + 2 and len(cells - neurons) == 95


def test_body_positions_run_head_to_tail_and_bin_to_joints():
    data, _ = _motor()
    for cls in ("DA", "DB", "DD", "VA", "VB", "VD", "AS"):
        positions = list(data["neurons"][cls]["cells"].values())  # in index order
        assert positions == sorted(positions) and positions[0] >= 0 and positions[-1] <= 1
    assert [joint_of(p, 5) for p in (0.0, 0.199, 0.2, 0.99, 1.0)] == [0, 0, 1, 4, 4]
    circuit = load_circuit(MOTOR)
    for joints in (3, 5, 11):
        instance = instantiate(circuit, joints)
        binned = [c for j in range(joints) for c in instance.neuron(f"VB[{j}]").cells]
        assert sorted(binned) == sorted(data["neurons"]["VB"]["cells"])  # every cell in one unit
        assert instance.neuron("AVB[AVBL]").cells == ("AVBL",)  # single classes: a unit per cell


def test_yaml_graph_yaml_round_trip():
    circuit = load_circuit(MOTOR)
    again = load_circuit_text(circuit.to_yaml(), "again.yaml")
    assert again == circuit
    a, b = instantiate(circuit, 5), instantiate(again, 5)
    assert a == b and a.gap_junctions
    assert nx.utils.graphs_equal(a.to_networkx(), b.to_networkx())


def test_contacts_scale_weights_by_synapse_count_and_merged_cells():
    text = """
name: cells
neurons:
  q: {role: input, per: joint, source: joint_angle}
  AVB: {role: hidden, tau: 0.1, rest: 1, cells: [AVBL, AVBR]}
  VB: {role: hidden, per: joint, tau: 0.1, cells: {VB1: 0.1, VB2: 0.3, VB3: 0.9}}
  M: {role: hidden, per: joint, cells: {M1: 0.1, M2: 0.2, M3: 0.9}}
  torque: {role: output, per: joint}
groups:
  avb_vb: {sign: excitatory, init: 0.5}
  vb_m: {sign: excitatory, init: 0.25}
  gap: {sign: positive, init: 0.1}
synapses:
  - {from: q, to: VB, map: previous, weight: 1}
  - {from: AVB, to: VB, group: avb_vb, map: {contacts: [[AVBL, VB1, 3], [AVBR, VB1, 2], [AVBL, VB2, 1], [AVBR, VB3, 4]]}}
  - {from: VB, to: M, group: vb_m, map: {contacts: [[VB1, M, 4], [VB2, M, 2], [VB3, M1, 6]], normalize: true}}
  - {from: VB, to: VB, kind: electrical, group: gap, map: {contacts: [[VB1, VB2, 2], [VB2, VB3, 5]]}}
  - {from: M, to: torque, weight: 1}
"""
    compiled = compile_circuit(load_circuit_text(text, "cells.yaml"), joints=2)
    graph = compiled.graph
    assert graph.nodes["VB[0]"]["cells"] == ("VB1", "VB2") and graph.nodes["M[0]"]["cells"] == ("M1", "M2")
    scales = {(u, v): d["scale"] for u, v, d in graph.edges(data=True) if d["group"] in ("avb_vb", "vb_m")}
    assert scales == {("AVB[AVBL]", "VB[0]"): 4, ("AVB[AVBR]", "VB[0]"): 2, ("AVB[AVBR]", "VB[1]"): 4,
                      ("VB[0]", "M[0]"): 3,  # VB1 and VB2 onto their own joint's muscles (4 + 2), over M[0]'s 2 cells
                      ("VB[1]", "M[0]"): 3}  # VB3 onto the muscle M1, at joint 0: 6 over M[0]'s 2 cells
    (gap,) = graph.graph["gap_junctions"]  # VB1 -- VB2 share a unit: no current between them
    assert (gap["a"], gap["b"], gap["scale"]) == ("VB[0]", "VB[1]", 5)
    # the compiled weights are count x strength
    module = compiled.module
    weights = {tuple(name.split(" -> ")): w for name, w in _dense_weights(compiled).items()}
    assert weights[("AVB[AVBL]", "VB[0]")] == pytest.approx(4 * 0.5)
    assert weights[("VB[1]", "M[0]")] == pytest.approx(3 * 0.25)
    with torch.no_grad():
        module.theta[module.parameter_names.index("vb_m")] = 1.0
    assert {tuple(k.split(" -> ")): w for k, w in _dense_weights(compiled).items()}[("VB[1]", "M[0]")] == pytest.approx(3)


def _dense_weights(compiled) -> dict[str, float]:
    """Every synapse's weight as the module computes it, read from the layers' matrices."""
    module, plan = compiled.module, compiled.plan
    out = {}
    with torch.no_grad():
        for layer, matrix, prev in zip(plan.layers, module.layer_weights(), [plan.inputs, *plan.layers[:-1]], strict=True):
            dense = matrix.to_dense() if matrix.is_sparse_csr else matrix
            sources = [i.node for i in prev] if prev is plan.inputs else prev.units
            for row, col in zip(layer.rows, layer.cols, strict=True):
                pre, post = sources[col].split(":")[0].split("@")[0], layer.units[row].split(":")[0]
                out[f"{pre} -> {post}"] = float(dense[row, col])
    return out


BAD_CONTACTS = {
    "[[AVBL, VB9, 1]]": "'VB9' is not a cell of 'VB'",
    "[[AVBL, VB1, 1], [AVBL, VB1, 2]]": "contact AVBL -> VB1 is listed twice",
    "[[AVBL, VB1, 0]]": "expected [pre cell, post cell, count > 0]",
    "[[AVBL, VB1]]": "expected [pre cell, post cell, count > 0]",
    "[]": "expected a non-empty list",
}


@pytest.mark.parametrize("contacts", sorted(BAD_CONTACTS))
def test_bad_contacts_are_located_errors(contacts):
    text = f"""name: bad
neurons:
  AVB: {{role: input, source: control, signal: avb}}
  A2: {{role: hidden, tau: 0.1, cells: [AVBL, AVBR]}}
  VB: {{role: output, per: joint, tau: 0.1, cells: {{VB1: 0.2}}}}
synapses:
  - {{from: AVB, to: A2, weight: 1}}
  - {{from: A2, to: VB, weight: 1, map: {{contacts: {contacts}}}}}
"""
    with pytest.raises(CircuitError) as error:
        load_circuit_text(text, "bad.yaml")
    assert str(error.value).startswith("bad.yaml:8: synapses[1].map.contacts") and BAD_CONTACTS[contacts] in str(error.value)


@pytest.mark.parametrize(("edit", "message"), [
    ("map: {contacts: [[VB1, VB2, 1], [VB2, VB1, 1]]}", "gap junction VB1 -- VB2 is listed both ways"),
    ("map: {contacts: [[VB1, VB1, 1]]}", "couples cell 'VB1' to itself"),
    ("map: {contacts: [[VB1, VB2, 1]], normalize: true}", "normalize applies to chemical synapses"),
])
def test_bad_gap_contacts_are_located_errors(edit, message):
    text = f"""name: bad
neurons:
  q: {{role: input, per: joint, source: joint_angle}}
  VB: {{role: output, per: joint, tau: 0.1, cells: {{VB1: 0.2, VB2: 0.6}}}}
synapses:
  - {{from: q, to: VB, weight: 1}}
  - {{from: VB, to: VB, kind: electrical, weight: 1, {edit}}}
"""
    with pytest.raises(CircuitError, match=message) as error:
        load_circuit_text(text, "bad.yaml")
    assert str(error.value).startswith("bad.yaml:7: synapses[1].map")


def test_a_cell_in_two_classes_and_bad_positions_are_located_errors():
    base = """name: bad
neurons:
  q: {role: input, per: joint, source: joint_angle}
  A: {role: hidden, per: joint, tau: 0.1, cells: CELLS_A}
  B: {role: output, per: joint, tau: 0.1, cells: {X2: 0.5}}
synapses:
  - {from: q, to: A, weight: 1}
  - {from: A, to: B, weight: 1}
"""
    with pytest.raises(CircuitError, match="cell 'X2' is in class 'A' and 'B'") as error:
        load_circuit_text(base.replace("CELLS_A", "{X1: 0.1, X2: 0.4}"), "bad.yaml")
    assert str(error.value).startswith("bad.yaml:5: neurons.B.cells")
    with pytest.raises(CircuitError, match=r"bad.yaml:4: neurons.A.cells.X1: expected a body position in \[0, 1\], got a"):
        load_circuit_text(base.replace("CELLS_A", "{X1: 1.5}"), "bad.yaml")
    with pytest.raises(CircuitError, match=r"bad.yaml:4: neurons.A.cells: expected a mapping of cell name: body position"):
        load_circuit_text(base.replace("CELLS_A", "[X1]"), "bad.yaml")


EDGES = """pre,post,kind,count,transmitter
a,b,chemical,3,acetylcholine
b,a,chemical,1,gaba
a,b,electrical,2,
b,a,electrical,2,
"""


def test_an_edge_list_reads_with_gap_junctions_once(tmp_path):
    path = tmp_path / "edges.csv"
    path.write_text(EDGES)
    connectome = read_csv(path)
    assert connectome.cells == ["a", "b"] and connectome.chemical == {("a", "b"): 3, ("b", "a"): 1}
    assert connectome.electrical == {("a", "b"): 2} and connectome.transmitters == {"a": ("acetylcholine",), "b": ("gaba",)}


@pytest.mark.parametrize(("row", "message"), [
    ("a,b,chemcial,3,", "edges.csv:3: kind: expected chemical or electrical, got 'chemcial' (did you mean 'chemical'?)"),
    ("a,b,chemical,three,", "edges.csv:3: count: expected a positive synapse count, got 'three'"),
    ("a,b,chemical,-1,", "edges.csv:3: count: expected a positive synapse count, got '-1'"),
    (",b,chemical,1,", "edges.csv:3: pre: expected a cell name, got nothing"),
    ("a,a,electrical,1,", "edges.csv:3: post: the gap junction couples a to itself"),
    ("a,b,chemical,1,x,y", "edges.csv:3: row: expected 5 fields, got 6"),
])
def test_malformed_csv_rows_are_located_errors(tmp_path, row, message):
    path = tmp_path / "edges.csv"
    path.write_text("pre,post,kind,count,transmitter\na,b,chemical,1,\n" + row + "\n")
    with pytest.raises(CircuitError) as error:
        read_csv(path)
    assert str(error.value).endswith(message)


def test_a_missing_column_is_a_located_error(tmp_path):
    path = tmp_path / "edges.csv"
    path.write_text("pre,post,count\na,b,1\n")
    with pytest.raises(CircuitError, match=r"edges.csv:1: header: missing column 'kind'"):
        read_csv(path)


def test_a_csv_connectome_imports_compiles_and_swims_the_body(tmp_path, capsys):
    rows = ["pre,post,kind,count,sign", "VB1,VB2,electrical,2,", "DB1,DB2,electrical,2,"]
    for k in (1, 2):
        rows += [f"VB{k},MVL0{k},chemical,3,excitatory", f"DB{k},MDL0{k},chemical,3,excitatory",
                 f"VB{k},DD{k},chemical,2,excitatory", f"DD{k},MDL0{k},chemical,2,inhibitory"]
    rows += ["AVBL,VB1,chemical,1,excitatory", "AVBL,DB1,chemical,1,excitatory"]
    (tmp_path / "worm.csv").write_text("\n".join(rows) + "\n")
    out = tmp_path / "worm.yaml"
    assert run_cli(import_main, [str(tmp_path / "worm.csv"), "-o", str(out), "--cells", "VB,DB,DD,AVB*"]) == 0
    data = yaml.safe_load(out.read_text())
    assert _groups_of(data, "DD", "MD")[0]["sign"] == "inhibitory" and data["name"] == "worm"
    assert data["neurons"]["MD"]["cells"] == {"MDL01": 0.0, "MDL02": 1.0}
    assert run_cli(compile_main, [str(out), "--links", "6"]) == 0
    assert "gap junctions  2" in capsys.readouterr().out  # DB1 -- DB2 and VB1 -- VB2: head and tail, apart at 5 joints


@pytest.mark.parametrize(("argv", "message"), [
    (["nosuch"], "error: dataset: unknown dataset 'nosuch'"),
    (["cook2019", "--cells", "VB,VBX"], "error: cells: 'VBX' matches no cell or class of cect Cook2019HermReader.json"),
    (["cook2019", "--cells", "MDL*"], "error: cells: the selection holds no neuron"),
    (["cook2019", "--drive", "AVA,AVX"], "error: drive: 'AVX' is not a selected neuron class (did you mean 'AVB'?)"),
    (["cook2019", "--proprioception", "AVB:dorsal"], "error: proprioception: 'AVB' does not repeat along the body"),
    (["cook2019", "--sign", "GABA=negative"], "error: --sign: expected excitatory, inhibitory or unsigned, got 'negative'"),
    (["missing.csv"], "cannot read the edge list"),
])
def test_bad_imports_exit_2_with_one_message_and_write_nothing(tmp_path, capsys, argv, message):
    out = tmp_path / "out.yaml"
    assert run_cli(import_main, [*argv, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and not out.exists()


def test_the_shipped_connectomes_are_what_ncap_import_writes(tmp_path):
    """The files in connectomes/ are regenerated by the commands their headers name, not edited by hand."""
    for path, argv in ((MOTOR, []), (COOK, ["--cells", "[A-Z]*", "--exclude", "CEPsh*,GLR*"])):
        out = tmp_path / path.name
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            assert run_cli(import_main, ["cook2019", *argv, "-o", str(out)]) == 0
        assert out.read_text() == path.read_text()


def test_graphml_holds_chemical_and_electrical_edges(capsys):
    assert run_cli(compile_main, [str(MOTOR), "--format", "graphml"]) == 0
    graph = nx.read_graphml(__import__("io").BytesIO(capsys.readouterr().out.encode()))
    kinds = [d["kind"] for _, _, d in graph.edges(data=True)]
    compiled = compile_circuit(MOTOR, joints=5)
    assert kinds.count("chemical") == compiled.graph.number_of_edges()
    assert kinds.count("electrical") == len(compiled.graph.graph["gap_junctions"])
    assert graph.nodes["AVB[AVBL]"]["cells"] == "AVBL"


def test_time_constants_are_fixed_or_learnt_per_class():
    fixed, _ = _motor(tau=0.2)
    assert fixed["neurons"]["VB"]["tau"] == 0.2 and not any(name.startswith("tau_") for name in fixed["groups"])
    learnt, _ = _motor(learn_tau=True)
    assert learnt["neurons"]["VB"]["tau"] == "tau_VB" and learnt["groups"]["tau_VB"] == {
        "sign": "positive", "init": 0.003, "doc": "VB's time constant, s", "rule": "time constant"}
    assert learnt["integration"]["substeps"] == 10 and _motor(substeps=3)[0]["integration"]["substeps"] == 3


def test_gains_start_at_one_and_scales_carry_the_units():
    data, _ = _motor()
    gains = {name: g["init"] for name, g in data["groups"].items()}
    assert set(gains.values()) <= {1.0, -1.0, 0.25, -0.25}
    assert gains["DB_MD"] == gains["AVB_VB"] == 1.0 and gains["VD_MV"] == -0.25 and gains["VA_MV"] == 0.25  # the prior
    scales = {(s["from"], s["to"], s.get("kind", "chemical")): s["scale"] for s in data["synapses"] if "scale" in s}
    assert scales["DB", "MD", "chemical"] == pytest.approx(30 * scales["DB", "VD", "chemical"], rel=1e-3)  # 3 / 0.1
    assert scales["VB", "VB", "electrical"] < scales["DB", "VD", "chemical"]


@pytest.mark.parametrize("name", sorted(DATASETS))
def test_every_dataset_imports_with_its_defaults_compiles_and_writes_the_datas_counts(name):
    """Every listed dataset binds to the swimmer body: each chemical synapse between the selected cells, or from a
    selected neuron onto the body's muscles, is written with its count (a lumped-muscle dataset's, once split)."""
    connectome = load_dataset(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        circuit = load_circuit_text(import_circuit(connectome, ImportOptions(name=name)), f"{name}.yaml")
        compile_circuit(circuit, joints=5)
    classes = classify(connectome.cells, DEFAULT_RULES)
    if LUMPED_MUSCLES in connectome.cells:
        connectome = split_lumped_muscles(connectome, classes)
        classes = classify(connectome.cells, DEFAULT_RULES)
    cells = {n.name: {c for c, _ in n.cells} for n in circuit.neurons}
    muscles, neurons = cells.pop("MD") | cells.pop("MV"), set().union(*cells.values())
    assert muscles and neurons and all(classes[m][0] in ("MD", "MV") for m in muscles)
    written = sum(n for s in circuit.synapses if s.kind == "chemical" and s.map.kind == "contacts" for *_, n in s.map.contacts)
    expected = sum(n for (a, b), n in connectome.chemical.items() if a in neurons and (b in neurons or b in muscles))
    assert written == expected > 0


def test_lumped_muscles_split_by_the_motor_neurons_side_and_place():
    connectome = load_dataset("white1986")
    split = split_lumped_muscles(connectome, classify(connectome.cells, DEFAULT_RULES))
    assert "BWM" not in split.cells and {"MDL02", "MVL23"} <= set(split.cells)
    onto_bwm = {(a, n) for (a, b), n in connectome.chemical.items() if b == "BWM"}
    moved = {a: n for (a, b), n in split.chemical.items() if b.startswith(("MDL", "MVL"))}
    assert moved["DB1"] == dict(onto_bwm)["DB1"] and split.chemical["DB1", "MDL02"] == moved["DB1"]  # DB1 of 7: place 2
    assert split.chemical["VB11", "MVL23"] == dict(onto_bwm)["VB11"]  # VB11 of 11 at the tail
    kept = sum(moved.values())
    assert kept + sum(n for a, n in onto_bwm if a not in moved) == sum(n for _, n in onto_bwm)
    assert split.left_out["synapses onto the lumped muscles (BWM) from cells of no cord motor class"] == len(
        [a for a, _ in onto_bwm if a not in moved])


def test_a_nerve_ring_imports_whole_and_the_male_has_its_own_transmitters():
    stage5 = load_dataset("witvliet2021_5")  # DB, VB and others along the cord's start, with no synapse onto muscles
    assert default_cells(stage5, classify(stage5.cells, DEFAULT_RULES)) == ["*"]
    ring = load_dataset("witvliet2021")  # the adult nerve ring: no B-type neuron to sense stretch
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        text = import_circuit(ring, ImportOptions(name="ring"))
    data = yaml.safe_load(text)
    assert "osc_d" not in data["neurons"] and "head_oscillators" not in data.get("modules", {})  # nothing to drive
    assert "NCAP proprioception onto none" in data["description"]
    cook = load_dataset("cook2019")
    assert default_cells(cook, classify(cook.cells, DEFAULT_RULES)) == list(MOTOR_CIRCUIT)
    male = load_dataset("cook2019_male")
    assert "Wang2024MaleReader" in male.transmitter_source
    presynaptic = {a for a, _ in male.chemical}
    assert len(presynaptic - set(male.transmitters)) < 30  # the hermaphrodite's table leaves 111 without one


def test_any_species_binds_to_the_body_through_named_muscles(tmp_path, capsys):
    edges = tmp_path / "edges.csv"
    edges.write_text("pre,post,kind,count,sign\nm1,d1,chemical,2,excitatory\nm2,d2,chemical,3,excitatory\n"
                     "m1,v1,chemical,1,excitatory\nm2,v2,chemical,4,excitatory\nm1,m2,chemical,1,inhibitory\n")
    out = tmp_path / "any.yaml"
    argv = [str(edges), "-o", str(out), "--class-rule", r"^(?P<class>m)(?P<index>\d+)$"]
    assert run_cli(import_main, argv) == 2 and not out.exists()
    assert "the swimmer body needs dorsal and ventral muscles: C. elegans names" in capsys.readouterr().err
    assert run_cli(import_main, [*argv, "--dorsal-muscles", "d*", "--ventral-muscles", "x*"]) == 2
    assert "error: --ventral-muscles: 'x*' matches no cell" in capsys.readouterr().err and not out.exists()
    assert run_cli(import_main, [*argv, "--dorsal-muscles", "d*", "--ventral-muscles", "v*"]) == 0
    circuit = load_circuit(out)
    md, mv = circuit.neuron("MD"), circuit.neuron("MV")
    assert [c for c, _ in md.cells] == ["d1", "d2"] and [c for c, _ in mv.cells] == ["v1", "v2"]
    assert md.cells[0][1] < md.cells[1][1]  # d1 before d2, head first
    assert compile_circuit(circuit, joints=2).module.n_joints == 2
