"""Issue 29, circuit files: numbers that would make the states NaN, YAML 1.2 floats, fractional delays, errors in an
`extends` base, and joints asked of a circuit that reads none: each a located error (or read right)."""

import pytest

from ncap_graph import CircuitError, load_circuit
from ncap_graph.cli import compile_main
from ncap_graph.language.source import load_located, load_plain
from ncap_graph.plumbing import run_cli

# A small circuit with every float field of the language: a rate neuron, stateful neurons, a gap junction, groups.
CIRCUIT = """\
integration: {timestep: 0.01, substeps: 2}
neurons:
  q: {role: input, source: joint_angle, per: joint}
  h: {role: hidden, per: joint, bias: 0.5}
  a: {role: hidden, per: joint, tau: 0.05, rest: 0.1}
  b: {role: output, per: joint, tau: g_tau, cells: {B1: 0.2, B2: 0.8}}
groups:
  g_tau: {sign: positive, init: 0.1}
  w: {sign: unsigned, init_range: [-1, 1]}
synapses:
  - {from: q, to: h, weight: 1, scale: 2}
  - {from: h, to: a, group: w}
  - {from: a, to: b, weight: 1, delay: 1}
  - {from: a, to: b, kind: electrical, weight: 0.5}
"""


def _write(tmp_path, text, name="c.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _edited(old, new):
    assert CIRCUIT.count(old) == 1, old
    text = CIRCUIT.replace(old, new)
    return text, next(k for k, line in enumerate(text.splitlines(), 1) if new in line)


def test_the_circuit_loads(tmp_path):
    """Each case below breaks one field of a circuit that is valid as it stands."""
    circuit = load_circuit(_write(tmp_path, CIRCUIT))
    assert circuit.neuron("a").tau == 0.05 and circuit.synapses[3].kind == "electrical"


def _load_error(tmp_path, old: str, new: str) -> tuple[str, int, str]:
    """The circuit with `old` edited to `new`: its path, the edited line and the message loading it raises."""
    text, line = _edited(old, new)
    path = _write(tmp_path, text)
    with pytest.raises(CircuitError) as error:
        load_circuit(path)
    return str(path), line, str(error.value)


@pytest.mark.parametrize(("old", "new", "key"), [
    ("bias: 0.5", "bias: .nan", "neurons.h.bias"),
    ("rest: 0.1", "rest: .inf", "neurons.a.rest"),
    ("tau: 0.05", "tau: .inf", "neurons.a.tau"),
    ("B2: 0.8", "B2: .nan", "neurons.b.cells.B2"),
    ("init: 0.1", "init: .inf", "groups.g_tau.init"),
    ("weight: 1, scale", "weight: -.inf, scale", "synapses[0].weight"),
    ("scale: 2", "scale: .inf", "synapses[0].scale"),
    ("weight: 1, delay", "weight: .nan, delay", "synapses[2].weight"),
    ("electrical, weight: 0.5", "electrical, weight: .inf", "synapses[3].weight"),
    ("timestep: 0.01", "timestep: .inf", "integration.timestep"),
])
def test_nan_or_infinity_in_a_float_field_is_a_located_error(tmp_path, old, new, key):
    path, line, message = _load_error(tmp_path, old, new)
    value = new.split(": ")[-1].split(",")[0].replace(".", "")
    assert message == f"{path}:{line}: {key}: expected a finite number, got a number {value}"


def test_an_infinite_end_of_an_init_range_is_a_located_error(tmp_path):
    path, line, message = _load_error(tmp_path, "init_range: [-1, 1]", "init_range: [-1, .inf]")
    assert message == f"{path}:{line}: groups.w.init_range: expected finite [low, high] with low <= high, got a list [-1, inf]"


def test_nan_in_a_circuit_exits_2_with_the_located_message(tmp_path, capsys):
    text, line = _edited("electrical, weight: 0.5", "electrical, weight: .nan")
    path = _write(tmp_path, text)
    assert run_cli(compile_main, [str(path), "--links", "4"]) == 2
    expected = f"error: {path}:{line}: synapses[3].weight: expected a finite number, got a number nan\n"
    assert capsys.readouterr().err == expected


def test_yaml_12_floats_are_numbers_and_quoted_ones_stay_text():
    data = load_located("a: 5e-2\nb: '5e-2'\nc: 1e3\nd: -2E+1\ne: 1.5e3\nf: 5e\ng: \"1e3\"\n", "f.yaml")
    assert data == {"a": 0.05, "b": "5e-2", "c": 1000.0, "d": -20.0, "e": 1500.0, "f": "5e", "g": "1e3"}
    assert isinstance(data["c"], float)
    assert load_plain("lr: 3e-4\nname: '3e-4'\n") == {"lr": 3e-4, "name": "3e-4"}  # run configs, sweep reports


def test_a_tau_and_a_weight_in_yaml_12_form_are_read_as_numbers(tmp_path):
    text = CIRCUIT.replace("tau: 0.05", "tau: 5e-2").replace("weight: 1, delay", "weight: 5e-1, delay")
    circuit = load_circuit(_write(tmp_path, text))
    assert circuit.neuron("a").tau == 0.05
    assert circuit.synapses[2].weight == 0.5


def test_a_fractional_delay_asks_for_a_whole_number_of_steps(tmp_path):
    path, line, message = _load_error(tmp_path, "delay: 1}", "delay: 1.5}")
    assert message == f"{path}:{line}: synapses[2].delay: expected a whole number of control steps >= 0, got a number 1.5"


BASE = """\
neurons:
  q: {role: input, source: joint_angle, per: joint}
  h: {role: hidden, per: joint}
  k: {role: hidden, per: joint}
  m: {role: output, per: joint}
synapses:
  - {from: q, to: h, weight: 1}
  - {from: h, to: k, weight: 1}
  - {from: k, to: m, weight: 1}
"""


def _child(tmp_path, text):
    base = _write(tmp_path, BASE, "base.yaml")
    return base.resolve(), _write(tmp_path, "extends: base.yaml\n" + text, "child.yaml")


def test_a_cycle_through_a_base_synapse_names_the_base_file_and_line(tmp_path, capsys):
    base, child = _child(tmp_path, "neurons:\n  x: {role: hidden, per: joint}\nsynapses:\n"
                                   "  - {from: k, to: x, weight: 1}\n  - {from: x, to: h, weight: 1}\n")
    assert run_cli(compile_main, [str(child), "--links", "3"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {child}:6: synapses[1]: the synapses form a cycle of memoryless neurons: "), err
    assert err.endswith(f"the cycle also runs through {base}:8: synapses[1], synapses[0] (line 5))\n"), err
    assert "None" not in err


def test_an_error_about_a_base_entry_is_located_in_the_base(tmp_path, capsys):
    base, child = _child(tmp_path, "neurons:\n  q: {role: hidden, per: joint}\n  o: {role: input, source: control}\n"
                                   "synapses:\n  - {from: o, to: q, map: head, weight: 1}\n")
    assert run_cli(compile_main, [str(child), "--links", "3"]) == 2
    assert capsys.readouterr().err == (f"error: {base}:5: neurons.m: output m[1] is reached by no input "
                                       "(add a synapse path from an input to it)\n")


def test_a_repeated_base_synapse_names_the_base_synapse(tmp_path):
    base, child = _child(tmp_path, "synapses:\n  - {from: h, to: k, weight: 2}\n")
    with pytest.raises(CircuitError) as error:
        load_circuit(child)
    assert str(error.value) == f"{child}:3: synapses[0]: duplicate synapse h -> k (same as {base}:8: synapses[1])"


OSCILLATOR = """\
neurons:
  osc: {role: input, source: oscillator, period: 10, phase: dorsal}
  m: {role: output, per: joint}
synapses:
  - {from: osc, to: m, weight: 1}
"""


@pytest.mark.parametrize(("text", "message"), [
    (OSCILLATOR, "--links 4: the circuit has no joint-angle input, so its joints come from nowhere "
                 "(add an input with source: joint_angle, per: joint)"),
    (OSCILLATOR.replace("m: {role: output, per: joint}", "m: {role: output}"),
     "--links 4: the circuit has no per-joint neuron class, so it has no joints "
     "(leave out --links, or declare classes with per: joint and a joint-angle input)"),
    (OSCILLATOR.replace("neurons:\n", "modules:\n  body: {}\nneurons:\n  q: {role: input, source: joint_angle, per: joint, "
                        "module: body}\n") + "  - {from: q, to: m, weight: 1}\n",
     "--links 4: every joint-angle input of the circuit is switched off with these modules "
     "(switch on the module of an input with source: joint_angle)"),
], ids=["per-joint classes, no joint input", "no per-joint class", "joint input switched off"])
def test_joints_asked_of_a_circuit_that_reads_none_are_an_error(tmp_path, capsys, text, message):
    path = _write(tmp_path, text)
    assert run_cli(compile_main, [str(path), "--links", "4"]) == 2
    assert capsys.readouterr().err == f"error: {path}: {message}\n"


def test_a_circuit_that_reads_joints_compiles_for_them_and_one_without_compiles_with_the_default(tmp_path, capsys):
    assert run_cli(compile_main, [str(_write(tmp_path, CIRCUIT)), "--links", "4"]) == 0
    assert "joints 3" in capsys.readouterr().out
    assert run_cli(compile_main, [str(_write(tmp_path, OSCILLATOR, "osc.yaml"))]) == 0  # no --links: nothing asked
    assert "joints 5" in capsys.readouterr().out
