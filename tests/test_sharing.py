"""Sharing at scale: products of groups in the language (factorised gains), and the importer's sharing rules,
folds and prior, with located errors for rules that name no class or folds that leave a side unmatched."""

import warnings

import pytest
import torch
import yaml

from conftest import ROOT
from ncap_graph import CircuitError, compile_circuit, load_circuit_text
from ncap_graph.cli import compile_main
from ncap_graph.compiler.pipeline import set_weights
from ncap_graph.data.datasets import load_dataset
from ncap_graph.data.importer import imported
from ncap_graph.data.options import ImportOptions
from ncap_graph.data.sharing import dv_folds
from ncap_graph.import_cli import import_main
from ncap_graph.language.errors import CircuitWarning
from ncap_graph.plumbing import run_cli

PRODUCT = """
name: product
neurons:
  a: {role: input, source: control, signal: a}
  h: {role: hidden, activation: identity}
  out: {role: output, activation: identity}
groups:
  pre: {sign: inhibitory, init: -0.5}
  post: {sign: positive, init: 3.0}
  gain: {sign: excitatory, init: 1.0}
synapses:
  - {from: a, to: h, group: [pre, post], scale: 2.0}
  - {from: h, to: out, group: [gain, post]}
"""


def test_a_product_of_groups_is_one_weight_that_trains_both_factors():
    compiled = compile_circuit(load_circuit_text(PRODUCT), joints=1)
    names = compiled.module.parameter_names
    assert sorted(names) == ["gain", "post", "pre"]
    def out():
        return compiled.module(torch.zeros(1, 0), controls={"a": torch.ones(1, 1)})

    assert out().item() == pytest.approx(2.0 * -0.5 * 3.0 * 1.0 * 3.0)  # scale x pre x post, then gain x post
    set_weights(compiled.module, {"pre": -1.0, "post": 2.0, "gain": 0.5})
    assert out().item() == pytest.approx(2.0 * -1.0 * 2.0 * 0.5 * 2.0)
    by_name = {p.name: p for p in compiled.plan.parameters}
    assert by_name["pre"].synapses == (0,) and by_name["post"].synapses == (0, 1)  # what each drives
    edge = compiled.graph.edges["a", "h"]
    assert edge["group"] == "pre*post" and edge["parameter"] == "pre*post" and edge["sign"] == "inhibitory"
    spec = load_circuit_text(PRODUCT).to_dict()
    assert spec["synapses"][0]["group"] == ["pre", "post"]
    # gradients reach both factors of the product
    out().sum().backward()
    assert torch.all(compiled.module.theta.grad != 0)


@pytest.mark.parametrize(("groups", "message"), [
    ("[post, pre]", "synapses[0].group[1]: group 'pre' multiplies 'post' but is inhibitory"),
    ("[]", "expected a group's name or a list of them, got []"),
    ("[pre, nosuch]", "synapses[0].group[1]: unknown group 'nosuch'"),
    ("[pre, post, post]", "a group appears twice"),
])
def test_bad_products_are_located_errors(groups, message):
    text = PRODUCT.replace("group: [pre, post]", f"group: {groups}")
    with pytest.raises(CircuitError) as info:
        load_circuit_text(text, "bad.yaml")
    assert message in str(info.value) and "bad.yaml:" in str(info.value)


def _whole(**options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        return imported(load_dataset("cook2019"), ImportOptions(cells=["[A-Z]*"], exclude=["CEPsh*", "GLR*"], **options))


@pytest.fixture(scope="module")
def whole():
    return _whole()


def test_the_whole_connectome_shares_factorised_gains_under_300_parameters(whole):
    data, text = whole
    compiled = compile_circuit(load_circuit_text(text), joints=5)
    assert len(compiled.plan.parameters) <= 300
    rules = {g["rule"] for g in data["groups"].values()}
    assert rules == {"presynaptic class", "postsynaptic class", "gap junctions", "proprioception", "head oscillator"}
    # every chemical synapse between neurons is a presynaptic gain times a postsynaptic one
    chemical = {(s["from"], s["to"]): s["group"] for s in data["synapses"]
                if isinstance(s.get("map"), dict) and s.get("kind") != "electrical"}
    assert all(len(g) == 2 and g[0].startswith("out_") and g[1].startswith("in_") for g in chemical.values())
    assert chemical["AVB", "AVA"] == ["out_AVB", "in_AVA"]
    assert chemical["DB", "MD"] == chemical["VB", "MV"] == ["out_B", "in_M"]  # dorsal and ventral folded, as NCAP shares
    assert chemical["SMDD", "RIA"] == chemical["SMDV", "RIA"] == ["out_SMD", "in_RIA"]
    assert data["groups"]["out_D"]["sign"] == "inhibitory" and data["groups"]["in_M"]["sign"] == "positive"
    assert {s["group"] for s in data["synapses"] if s.get("kind") == "electrical"} == {"gap"}
    assert "# sharing: factorised (auto), folds dv; gains from 133 classes outside AVB, DB, VB start at +-0.25" in text


def test_the_prior_starts_classes_outside_the_forward_circuit_weak(whole):
    """AVB and the B-type motor neurons at full gain; the backward circuit, the D-type neurons and the ring resting."""
    data, _ = whole
    groups = data["groups"]
    assert groups["out_B"]["init"] == 1.0 and groups["out_AVB"]["init"] == 1.0
    assert groups["out_D"]["init"] == -0.25 and groups["out_A"]["init"] == 0.25 and groups["out_AVA"]["init"] == 0.25
    assert groups["out_AIY"]["init"] == 0.25 and groups["in_AIY"]["init"] == 1.0
    everyone, _ = _whole(inactive_gain=1.0)
    assert everyone["groups"]["out_AIY"]["init"] == 1.0
    chosen, _ = _whole(active=["AIY"], sharing="class")
    assert chosen["groups"]["AIY_ASE"]["init"] == 1.0 and chosen["groups"]["DB_MD"]["init"] == 0.25


def test_small_selections_keep_one_gain_per_class_pair():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        data, _ = imported(load_dataset("cook2019"), ImportOptions())
    assert {g["rule"] for g in data["groups"].values()} == {"class pair", "proprioception", "head oscillator"}
    assert len(data["groups"]) == 97 and "DB_MD" in data["groups"]


def test_folds_share_gains_across_dorsal_and_ventral_classes():
    folds = dv_folds(["DA", "VA", "SMDD", "SMDV", "RMED", "RMEV", "RME", "DVA", "AVD", "MD", "MV"],
                     {"RMED": "inhibitory", "RMEV": "inhibitory"})
    assert folds == {"DA": "A", "VA": "A", "SMDD": "SMD", "SMDV": "SMD", "RMED": "RME_dv", "RMEV": "RME_dv",
                     "MD": "M", "MV": "M"}
    assert dv_folds(["SIBD", "SIBV"], {"SIBD": "excitatory", "SIBV": "unsigned"}) == {}  # signs differ: apart
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        data, _ = imported(load_dataset("cook2019"), ImportOptions(folds=["B=DB,VB"]))
    assert "DB_MD" not in data["groups"] and data["groups"]["B_MD"]["rule"] == "class pair"
    assert "prop_B" in data["groups"] and "prop_DB" not in data["groups"]


@pytest.mark.parametrize(("argv", "message"), [
    (["--fold", "B=DB,VX"], "error: --fold: B=DB,VX: 'VX' names no selected class (did you mean"),
    (["--fold", "B=DB"], "error: --fold: B=DB: a fold of one class leaves its other side unmatched"),
    (["--fold", "X=DB,DD"], "error: --fold: X=DB,DD: folds classes of different signs (DB excitatory, DD inhibitory)"),
    (["--fold", "DB"], "error: --fold: 'DB' is not a fold"),
    (["--active", "AVB,AVX"], "error: --active: 'AVX' names no selected class"),
    (["--inactive-gain", "0"], "error: --inactive-gain: expected a finite positive number, got 0.0"),
])
def test_bad_sharing_rules_exit_2_and_write_nothing(tmp_path, capsys, argv, message):
    out = tmp_path / "out.yaml"
    assert run_cli(import_main, ["cook2019", *argv, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and not out.exists()


def test_the_compile_summary_counts_each_rules_parameters(capsys):
    assert run_cli(compile_main, [str(ROOT / "connectomes" / "celegans_cook2019.yaml")]) == 0
    line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("learnable parameters"))
    total = int(line.split()[2])
    counts = dict(part.rsplit(" ", 1) for part in line.split("(", 1)[1].rstrip(")").split(", "))
    assert total <= 300 and sum(map(int, counts.values())) == total
    assert set(counts) >= {"presynaptic class", "postsynaptic class", "gap junctions"}


def test_a_shipped_imported_file_records_its_rules():
    head = (ROOT / "connectomes" / "celegans_cook2019.yaml").read_text().split("\nname:", 1)[0]
    assert "sharing: factorised" in head and "start at +-0.25" in head
    groups = yaml.safe_load((ROOT / "connectomes" / "celegans_motor.yaml").read_text())["groups"]
    assert {g["rule"] for g in groups.values()} == {"class pair", "proprioception", "head oscillator"}


def test_the_type_rule_shares_one_gain_per_cell_type_pair_and_sign(whole):
    data, text = _whole(sharing="type")
    groups = data["groups"]
    assert {g["rule"] for g in groups.values()} == {"cell type pair", "proprioception", "head oscillator"}
    assert len(groups) <= 60  # a whole connectome in a few dozen gains
    chemical = {(s["from"], s["to"]): s["group"] for s in data["synapses"]
                if isinstance(s.get("map"), dict) and s.get("kind") != "electrical"}
    assert chemical["DB", "MD"] == chemical["VA", "MV"] == "motor_muscle_excitatory"
    assert chemical["DD", "MD"] == "motor_muscle_inhibitory" and groups["motor_muscle_inhibitory"]["sign"] == "inhibitory"
    assert chemical["AVB", "VB"] == chemical["AVA", "DA"] == "interneuron_motor_excitatory"
    assert chemical["AWC", "AIY"] == chemical["ASE", "AIB"] == "sensory_interneuron_excitatory"
    # the prior is in the scale: a resting class's synapses carry inactive_gain, so every chemical weight starts
    # where the factorised rule's does (out x in = +-1 active, +-0.25 resting), while classes of a type share its gain
    assert {abs(g["init"]) for g in groups.values()} == {1.0}
    factorised = {(s["from"], s["to"]): s for s in whole[0]["synapses"]
                  if isinstance(s.get("map"), dict) and s.get("kind") != "electrical"}
    factorised_groups = whole[0]["groups"]
    for synapse in data["synapses"]:
        if isinstance(synapse.get("map"), dict) and synapse.get("kind") != "electrical":
            other = factorised[synapse["from"], synapse["to"]]
            start = factorised_groups[other["group"][0]]["init"] * factorised_groups[other["group"][1]]["init"]
            assert synapse["scale"] * groups[synapse["group"]]["init"] == pytest.approx(other["scale"] * start, rel=1e-3)
    assert "# sharing: type; chemical synapses from 133 classes outside AVB, DB, VB" in text and "fixed factor 0.25" in text
    assert compile_circuit(load_circuit_text(text), joints=5).n_parameters == len(groups)


def test_the_shipped_cell_types_cover_every_hermaphrodite_neuron():
    from ncap_graph.data.sharing import CELL_TYPES, read_cell_types

    types = read_cell_types(CELL_TYPES)
    neurons = [c for c in load_dataset("cook2019").cells if c[0].isupper() and not c.startswith(("MDL", "MDR", "MVL", "MVR",
                                                                                                 "CEPsh", "GLR"))]
    assert len(neurons) == 302 and all(c in types for c in neurons)
    assert (types["AVBL"], types["DB01" if "DB01" in types else "DB1"], types["ASEL"], types["M1"]) == (
        "interneuron", "motor", "sensory", "pharyngeal")


def test_a_users_cell_type_table_types_another_species(tmp_path):
    edges = tmp_path / "e.csv"
    edges.write_text("pre,post,kind,count,sign\ns1,i1,chemical,2,excitatory\ni1,m1,chemical,3,excitatory\n"
                     "m1,MDL01,chemical,4,excitatory\nm1,MVL01,chemical,4,excitatory\n")
    table = tmp_path / "types.csv"
    table.write_text("cell,type\ns1,sensory\ni1,inter\nm1,motor\n")
    out = tmp_path / "c.yaml"
    argv = [str(edges), "--sharing", "type", "--cell-types", str(table), "-o", str(out)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert run_cli(import_main, argv) == 0
    groups = yaml.safe_load(out.read_text())["groups"]
    assert {"sensory_inter_excitatory", "inter_motor_excitatory", "motor_muscle_excitatory"} <= set(groups)


@pytest.mark.parametrize(("table", "message"), [
    ("cell,kind\nAVBL,inter\n", "types.csv:1: header: missing column 'type' (the header must name cell and type)"),
    ("cell,type\nAVBL,inter\nAVBL,motor\n", "types.csv:3: cell: cell 'AVBL' is typed twice"),
    ("cell,type\n\nAVBL,two words\n", "types.csv:3: type: expected a cell and a type (a word of letters and digits), "
     "got 'AVBL', 'two words'"),
    ("cell,type\nAVBL\n", "types.csv:2: type: expected a cell and a type"),
    ("cell,type\n,inter\n", "types.csv:2: cell: expected a cell and a type"),
    ("cell,type\nAVBL,inter,extra\n", "types.csv:2: row: expected 2 fields, got 3"),
    ("cell,type\nNOSUCH,inter\n", "--sharing type: no selected cell has a type in"),
    (None, "types.csv: cannot read the cell-type table: No such file or directory"),
])
def test_a_bad_cell_type_table_exits_2_and_writes_nothing(tmp_path, capsys, table, message):
    path, out = tmp_path / "types.csv", tmp_path / "out.yaml"
    if table is not None:
        path.write_text(table)
    assert run_cli(import_main, ["cook2019", "--sharing", "type", "--cell-types", str(path), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and not out.exists()
