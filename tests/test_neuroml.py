"""NeuroML 2 / LEMS interchange: the export's contents, its parity with the module in jNeuroML, import, bad input."""

import dataclasses
from pathlib import Path

import pytest

from conftest import SWIMMER
from ncap_graph import load_circuit_text
from ncap_graph.cli import compile_main
from ncap_graph.compiler.ir import Parameter
from ncap_graph.compiler.pipeline import compile_circuit
from ncap_graph.interchange import lems_types, parity
from ncap_graph.interchange.neuroml import effective_values, export_neuroml, network_id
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
def test_the_swimmer_cpg_runs_in_jneuroml_as_the_module_does(tmp_path):
    result = _parity(compile_circuit(CPG, joints=5), tmp_path, 40)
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
    module = compiled.module
    module.theta.data[0] = float("nan")
    recording, _ = parity.episode(dataclasses.replace(compiled), 2)
    with pytest.raises(ValueError, match="NeuroML needs finite values"):
        export_neuroml(compiled, recording, "/nonexistent/never-written")
