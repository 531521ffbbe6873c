"""`extends: BASE.yaml`: a circuit built on another, entries replaced by name, synapses appended, mistakes located."""

import pytest

from conftest import ROOT
from ncap_graph import CircuitError, compile_circuit, load_circuit, load_circuit_data

SWIMMER = ROOT / "connectomes" / "swimmer.yaml"

CONTROLLER = """
name: steered
extends: {base}
modules:
  turn_control: {{default: on}}
neurons:
  target_x: {{role: input, source: control, signal: target_x}}
  right: {{role: hidden, bias: -0.5, module: turn_control}}
  left: {{role: hidden, bias: -0.5, module: turn_control}}
synapses:
  - {{from: target_x, to: right, weight: 10}}
  - {{from: target_x, to: left, weight: -10}}
"""


def _write(tmp_path, text, name="child.yaml", base=SWIMMER):
    path = tmp_path / name
    path.write_text(text.format(base=base))
    return path


def test_an_extending_file_replaces_entries_by_name_and_appends_synapses(tmp_path):
    base, child = load_circuit(SWIMMER), load_circuit(_write(tmp_path, CONTROLLER))
    assert child.name == "steered" and child.file == str(tmp_path / "child.yaml")
    assert child.neuron("right").role == "hidden" and child.neuron("q") == base.neuron("q")
    assert [m.name for m in child.modules] == [m.name for m in base.modules]
    assert {m.name: m.default for m in child.modules}["turn_control"] is True
    assert child.synapses[: len(base.synapses)] == base.synapses
    assert [(s.pre, s.post) for s in child.synapses[len(base.synapses):]] == [("target_x", "right"), ("target_x", "left")]
    # Compiled with the base's defaults plus the switched-on module: the right unit drives the head's turn neuron.
    module = compile_circuit(child, joints=4).module
    assert module.signals == ["target_x"]
    assert load_circuit_data(child.to_dict()) == child  # the merged circuit round-trips as one flat file


def test_the_navigate_circuits_are_the_swimmer_plus_a_controller():
    swimmer = load_circuit(SWIMMER)
    for name in ("swimmer_navigate.yaml", "swimmer_navigate_linear.yaml"):
        circuit = load_circuit(ROOT / "connectomes" / name)
        assert circuit.synapses[: len(swimmer.synapses)] == swimmer.synapses
        assert {n.name for n in swimmer.neurons} <= {n.name for n in circuit.neurons}
        assert all(circuit.neuron(n).role == "hidden" for n in ("right", "left", "speed"))


BAD = [
    ("extends: missing.yaml\n", "extends", "cannot read the base circuit 'missing.yaml'"),
    ("extends: 3\n", "extends", "expected a file path"),
    ("extends: {base}\nneurons:\n  turn_d: {{role: input, source: control}}\n", "neurons.turn_d", "cannot end at an input"),
    ("extends: {base}\nneurons:\n  q_d: {{role: hidden}}\n", "neurons.q_d", "no longer fits: map 'same'"),
    ("extends: {base}\nsynapses:\n  - {{from: q, to: q_d, weight: 1}}\n", "synapses[0]", "duplicate synapse q -> q_d"),
    ("extends: {base}\nsynapses:\n  - {{from: q, to: nothing, weight: 1}}\n", "synapses[0].to", "unknown neuron class 'nothing'"),
    ("extends: {base}\nneurons:\n  torque: {{role: hidden}}\n", "neurons", "no output neuron"),
]


@pytest.mark.parametrize(("text", "key", "match"), BAD)
def test_mistakes_in_an_extending_file_are_located_in_it(tmp_path, text, key, match):
    path = _write(tmp_path, text)
    with pytest.raises(CircuitError, match=match) as error:
        load_circuit(path)
    assert error.value.location.file == str(path) and error.value.location.key == key


def test_a_broken_base_is_reported_in_the_base_and_a_loop_of_bases_is_refused(tmp_path):
    base = tmp_path / "base.yaml"
    base.write_text("neurons:\n  q: {role: input, source: joint_angle, per: joint}\nsynapses: []\n")
    with pytest.raises(CircuitError) as error:
        load_circuit(_write(tmp_path, "extends: base.yaml\n"))
    assert error.value.location.file == str(base.resolve())
    _write(tmp_path, "extends: b.yaml\n", name="a.yaml")
    _write(tmp_path, "extends: a.yaml\n", name="b.yaml")
    with pytest.raises(CircuitError, match="extends this file again"):
        load_circuit(tmp_path / "a.yaml")
