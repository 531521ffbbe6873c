"""NeuroML 2 / LEMS interchange: the export's contents, its parity with the module in jNeuroML, import, bad input."""

import warnings
from pathlib import Path

import pytest
import torch
import yaml

from conftest import SWIMMER
from ncap_graph import load_circuit_text
from ncap_graph.cli import compile_main
from ncap_graph.compiler.ir import Parameter
from ncap_graph.compiler.pipeline import compile_circuit
from ncap_graph.data.datasets import load_dataset
from ncap_graph.data.importer import imported
from ncap_graph.data.options import ImportOptions
from ncap_graph.interchange import lems_types, parity
from ncap_graph.interchange.neuroml import effective_values, export_neuroml, network_id
from ncap_graph.language.errors import CircuitWarning
from ncap_graph.plumbing import run_cli

CPG = SWIMMER.parent / "swimmer_cpg.yaml"
TIMED = """
name: timed
integration: {timestep: 0.05, substeps: 3, method: euler}
neurons:
  x: {role: input, source: control, signal: x}
  a: {role: hidden, activation: relu, tau: 0.1}
  b: {role: hidden, activation: graded, tau: 0.2, rest: 0.2}
  m: {role: hidden, activation: tanh, bias: 0.1}
  out: {role: output, activation: sigmoid}
synapses:
  - {from: x, to: a, weight: 1.5}
  - {from: a, to: b, kind: electrical, weight: 0.5}
  - {from: a, to: m, weight: 0.8}
  - {from: m, to: b, weight: -0.7}
  - {from: b, to: out, weight: 1, delay: 1}
  - {from: out, to: a, weight: -1, delay: 2}
"""
needs_jnml = pytest.mark.skipif(not parity.jnml_available(), reason="needs pyNeuroML and a Java runtime")


def _parity(compiled, tmp_path: Path, steps: int) -> parity.Parity:
    recording, x0 = parity.episode(compiled, steps)
    export_neuroml(compiled, recording, tmp_path / "out")
    parity.validate(tmp_path / "out", compiled)
    seconds = parity.run_jnml(tmp_path / "out" / f"LEMS_{network_id(compiled)}.xml")
    return parity.compare(compiled, tmp_path / "out", x0, seconds)


@needs_jnml
@pytest.mark.parametrize("circuit", [CPG, SWIMMER], ids=["swimmer_cpg", "swimmer (memoryless)"])
def test_the_swimmers_run_in_jneuroml_as_the_module_does(tmp_path, circuit):
    result = _parity(compile_circuit(circuit, joints=5), tmp_path, 40)
    assert result.max_abs_difference < 1e-4, result


@needs_jnml
def test_leaky_units_gap_junctions_delays_and_substeps_keep_parity(tmp_path):
    compiled = compile_circuit(load_circuit_text(TIMED), joints=1)
    assert compiled.plan.dynamics.depth == 2 and compiled.instance.gap_junctions
    result = _parity(compiled, tmp_path, 40)
    assert result.max_abs_difference < 1e-4, result
    assert result.lems_dt == pytest.approx(0.05 / ((2 + 3 * (len(compiled.plan.layers) + 2)) * 4))


def test_the_export_writes_the_network_its_types_cells_and_simulation(tmp_path):
    compiled = compile_circuit(load_circuit_text(TIMED), joints=1)
    recording, _ = parity.episode(compiled, 5)
    files = export_neuroml(compiled, recording, tmp_path / "out")
    assert sorted(f.name for f in files) == ["LEMS_timed.xml", "ncap_types.xml", "timed.cells.xml", "timed.net.nml"]
    network = (tmp_path / "out" / "timed.net.nml").read_text()
    assert network.count("<continuousProjection") == 5 and network.count("<electricalProjection") == 1
    assert 'postComponent="ncap_synapse_delay2" weight="-1.0"' in network
    types = (tmp_path / "out" / "ncap_types.xml").read_text()
    assert {"ncapLeakyRelu", "ncapLeakyGraded", "ncapMemorylessTanh", "ncapMemorylessSigmoid", "ncapDelayedSynapse2"} <= {
        t.split('"')[1] for t in types.split("<ComponentType name=")[1:]}
    assert 'value="rate"' in types  # explicit Euler's alpha
    export_neuroml(compiled, recording, tmp_path / "out")  # again: the directory replaced whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


@needs_jnml
def test_a_factorised_connectome_keeps_parity(tmp_path):
    """Imported with factorised sharing (group: [out_X, in_Y]): each weight is a product of two trained factors."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        # one substep: the substeps' parity is the timed circuit's test; ten would run jNeuroML 7x longer
        _, text = imported(load_dataset("cook2019"), ImportOptions(sharing="factorised", substeps=1))
    compiled = compile_circuit(load_circuit_text(text), joints=5)
    assert any(s.gains for s in compiled.instance.synapses)
    theta = compiled.module.theta
    with torch.no_grad():  # trained-looking factors, none at its initial +-1
        theta.copy_(theta * torch.linspace(0.5, 1.5, len(theta)))
    result = _parity(compiled, tmp_path, 20)
    assert result.max_abs_difference < 1e-4, result


def test_an_effective_weight_is_the_product_of_every_parameter_driving_it():
    compiled = compile_circuit(CPG, joints=5)
    instance, parameters = compiled.instance, list(compiled.plan.parameters)
    k = next(k for k, s in enumerate(instance.synapses) if s.group is not None)
    value = {p.name: 2.0 for p in parameters}
    driving = [p for p in parameters if k in p.synapses]
    assert len(driving) == 1
    parameters.append(Parameter("post_gain", driving[0].group, "unsigned", 0.0, synapses=(k,)))
    value["post_gain"] = -3.0
    tau = next(i for i, n in enumerate(instance.neurons) if isinstance(n.tau, str))
    parameters.append(Parameter("tau_gain", "t", "positive", 0.0, neurons=(tau,)))
    value["tau_gain"] = 0.5
    values = effective_values(instance, parameters, value)
    assert values.weights[k] == pytest.approx(instance.synapses[k].scale * 2.0 * -3.0)
    assert values.taus[tau] == pytest.approx(2.0 * 0.5)


def _compile(capsys, *argv):
    code = run_cli(compile_main, [str(a) for a in argv])
    return code, capsys.readouterr().err


def test_the_cli_lists_the_format_and_writes_a_directory(capsys, tmp_path):
    with pytest.raises(SystemExit):
        compile_main(["--help"])
    assert "neuroml" in capsys.readouterr().out
    code, err = _compile(capsys, CPG, "--format", "neuroml", "-o", tmp_path / "cpg", "--steps", 3)
    assert code == 0 and "LEMS_swimmer_cpg.xml" in err
    inputs = sum(n.role == "input" for n in compile_circuit(CPG, joints=5).instance.neurons)
    assert (tmp_path / "cpg" / "swimmer_cpg.net.nml").read_text().count("<inputList ") == inputs  # one tape each


def test_what_the_export_cannot_carry_is_one_located_error_and_nothing_written(capsys, tmp_path, monkeypatch):
    code, err = _compile(capsys, CPG, "--format", "neuroml")
    assert code == 2 and err.count("error:") == 1 and "-o DIR" in err
    monkeypatch.delitem(lems_types.ACTIVATION_CASES, "relu")
    code, err = _compile(capsys, CPG, "--format", "neuroml", "-o", tmp_path / "cpg")
    assert code == 2 and err.count("error:") == 1
    assert "swimmer_cpg.yaml:" in err and "neurons.hco_d.activation" in err and "activation 'relu'" in err
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "file").write_text("")
    code, err = _compile(capsys, SWIMMER, "--format", "neuroml", "-o", tmp_path / "file")
    assert code == 2 and "is a file" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_a_non_finite_value_is_refused():
    compiled = compile_circuit(CPG, joints=5)
    recording, _ = parity.episode(compiled, 2)
    compiled.module.theta.data[0] = float("nan")
    with pytest.raises(ValueError, match="NeuroML needs finite values"):
        export_neuroml(compiled, recording, "/nonexistent/never-written")


W2D_CELLS = """<Lems>
<ComponentType name="cellW2D" extends="baseCellMembPotCap"/>
<ComponentType name="outputSynapse" extends="baseGradedSynapse"/>
<cellW2D id="GenericNeuronCell" tau="100ms" bias="1" gain="1" state0="0"/>
<cellW2D id="GenericMuscleCell" tau="100ms" bias="1" gain="1" state0="0"/>
<outputSynapse id="neuron_to_neuron_exc_w2d" sign="1"/>
<outputSynapse id="neuron_to_neuron_inh_w2d" sign="-1"/>
</Lems>
"""
WIRING = [("VB1", "VB2", "electrical", 2), ("DB1", "DB2", "electrical", 2), ("AVBL", "VB1", "excitatory", 1),
          ("AVBL", "DB1", "excitatory", 1)]
for _k in (1, 2):
    WIRING += [(f"VB{_k}", f"MVL0{_k}", "excitatory", 3), (f"DB{_k}", f"MDL0{_k}", "excitatory", 3),
               (f"VB{_k}", f"DD{_k}", "excitatory", 2), (f"DD{_k}", f"MDL0{_k}", "inhibitory", 2)]


def _c302(tmp_path: Path, extra: str = "") -> Path:
    """A c302-like W2D network (populations of one cell, outputSynapse connections, junctions both ways)."""
    cells = list(dict.fromkeys(c for pre, post, _, _ in WIRING for c in (pre, post)))  # as the edge list meets them
    lines = ['<neuroml xmlns="http://www.neuroml.org/schema/neuroml2" id="c302_W2D_motor">',
             '  <include href="cell_W2D.xml"/>', '  <gapJunction id="gj" conductance="1 nS"/>', '  <silentSynapse id="silent"/>',
             '  <network id="c302_W2D_motor">']
    for cell in cells:
        component = "GenericMuscleCell" if cell.startswith("M") else "GenericNeuronCell"
        transmitter = "GABA" if cell.startswith("DD") else "Acetylcholine"
        lines.append(f'    <population id="{cell}" component="{component}" size="1" type="populationList">'
                     f'<property tag="neurotransmitter" value="{transmitter}"/><instance id="0"/></population>')
    for pre, post, kind, count in WIRING:
        ends = [(pre, post)] if kind != "electrical" else [(pre, post), (post, pre)]
        for a, b in ends:
            tag = "electricalProjection" if kind == "electrical" else "continuousProjection"
            syn = ('synapse="gj"' if kind == "electrical" else
                   f'preComponent="silent" postComponent="neuron_to_neuron_{kind[:3]}_w2d"')
            connection = "electricalConnectionInstanceW" if kind == "electrical" else "continuousConnectionInstanceW"
            lines.append(f'    <{tag} id="NC_{a}_{b}" presynapticPopulation="{a}" postsynapticPopulation="{b}">'
                         f'<{connection} id="0" preCell="../{a}/0/x" postCell="../{b}/0/x" {syn} weight="{count}"/></{tag}>')
    lines += [extra, "  </network>", "</neuroml>", ""]
    (tmp_path / "cell_W2D.xml").write_text(W2D_CELLS)
    (tmp_path / "worm.nml").write_text("\n".join(lines))
    return tmp_path / "worm.nml"


def test_a_c302_network_of_graded_cells_reads_as_its_wiring(tmp_path):
    from ncap_graph.interchange.neuroml_read import read_neuroml

    connectome = read_neuroml(_c302(tmp_path))
    assert connectome.electrical == {("DB1", "DB2"): 2, ("VB1", "VB2"): 2}  # written both ways, counted once
    assert connectome.chemical[("DD1", "MDL01")] == 2 and connectome.signs[("DD1", "MDL01")] == "inhibitory"
    assert connectome.signs[("VB1", "DD1")] == "excitatory" and connectome.transmitters["DD2"] == ("GABA",)
    assert sum(connectome.chemical.values()) == sum(c for *_, kind, c in WIRING if kind != "electrical")


def test_ncap_import_of_a_neuroml_network_is_the_import_of_its_edge_list(tmp_path):
    from ncap_graph.import_cli import import_main

    rows = ["pre,post,kind,count,sign"] + [f"{a},{b},{'electrical' if k == 'electrical' else 'chemical'},{c},"
                                           f"{'' if k == 'electrical' else k}" for a, b, k, c in WIRING]
    (tmp_path / "worm.csv").write_text("\n".join(rows) + "\n")
    texts = []
    for source in (_c302(tmp_path), tmp_path / "worm.csv"):
        out = tmp_path / f"{source.suffix[1:]}.yaml"
        assert run_cli(import_main, [str(source), "-o", str(out), "--cells", "VB,DB,DD,AVB*", "--name", "worm"]) == 0
        compile_circuit(out, joints=5)
        data = yaml.safe_load(out.read_text())
        texts.append({key: data[key] for key in data if key not in ("description", "reference")})
    assert texts[0] == texts[1]


@pytest.mark.parametrize(("extra", "message"), [
    ('<projection id="spikes" presynapticPopulation="VB1" postsynapticPopulation="VB2" synapse="ampa"/>',
     "worm.nml:{line}: projection spikes: a spiking projection (synapse 'ampa', by spike events)"),
    ('<population id="X" component="iaf" size="1"/>',
     "worm.nml:{line}: population X.component: 'iaf' is a spiking cell (iafCell)"),
    ('<population id="Y" component="nowhere" size="1"/>', "population Y.component: component 'nowhere' is defined neither"),
    ('<continuousProjection id="e" presynapticPopulation="VB1" postsynapticPopulation="VB2"><continuousConnectionInstanceW '
     'id="0" preCell="../VB1/0/x" postCell="../VB2/0/x" preComponent="silent" postComponent="exp2" weight="1"/>'
     '</continuousProjection>', "'exp2' is a expTwoSynapse, a synapse ncap-import does not read"),
])
def test_what_an_import_cannot_carry_is_one_located_error(tmp_path, capsys, extra, message):
    from ncap_graph.import_cli import import_main

    path = _c302(tmp_path, extra)
    text = path.read_text().replace("<network", '<iafCell id="iaf"/>\n  <expTwoSynapse id="exp2"/>\n  <network')
    path.write_text(text)
    line = next(k for k, row in enumerate(text.splitlines(), 1) if extra[:30] in row)
    assert run_cli(import_main, [str(path), "-o", str(tmp_path / "out.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and message.format(line=line) in err, err
    assert not (tmp_path / "out.yaml").exists()


@pytest.mark.parametrize(("text", "message"), [
    ("<neuroml><network>\n<population id='a'\n", "bad.nml:2: not XML: unclosed token"),
    ("<Lems/>", "bad.nml:1: Lems: expected a NeuroML 2 document (<neuroml>), found <Lems>"),
    ("<neuroml/>", "bad.nml:1: neuroml: the file has no <network>"),
])
def test_an_unreadable_or_invalid_neuroml_file_is_one_located_error(tmp_path, capsys, text, message):
    from ncap_graph.import_cli import import_main

    (tmp_path / "bad.nml").write_text(text)
    assert run_cli(import_main, [str(tmp_path / "bad.nml"), "-o", str(tmp_path / "out.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and message in err, err
    assert run_cli(import_main, [str(tmp_path / "missing.nml"), "-o", str(tmp_path / "out.yaml")]) == 2
    assert "cannot read the NeuroML file" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.nml"]


def test_a_malformed_number_is_located(tmp_path):
    from ncap_graph.interchange.neuroml_read import read_neuroml
    from ncap_graph.language.errors import CircuitError

    path = _c302(tmp_path)
    path.write_text(path.read_text().replace('weight="3"', 'weight="three"', 1))
    with pytest.raises(CircuitError, match=r"worm.nml:\d+: continuousConnectionInstanceW 0.weight: expected a number"):
        read_neuroml(path)


def test_a_trained_run_exports_its_learnt_weights(capsys, tmp_path):
    from ncap_graph.compiler.artifact import save_artifact
    from ncap_graph.compiler.pipeline import set_weights

    compiled = compile_circuit(CPG, joints=5)
    set_weights(compiled.module, {"hco_inhibition": -1.25})
    (tmp_path / "run").mkdir()
    save_artifact(compiled, tmp_path / "run" / "model.ncap")
    code, _ = _compile(capsys, tmp_path / "run", "--format", "neuroml", "-o", tmp_path / "out", "--steps", 2)
    network = (tmp_path / "out" / "swimmer_cpg.net.nml").read_text()
    assert code == 0 and network.count('postComponent="ncap_synapse" weight="-1.25"') == 2  # hco_d <-> hco_v
