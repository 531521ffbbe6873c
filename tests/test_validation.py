"""Every class of bad circuit gets an error naming file, line and key, with a hint where one helps."""

import re
import warnings

import pytest

from conftest import SWIMMER
from ncap_graph import CircuitError, CircuitWarning, compile_circuit, load_circuit

TEXT = SWIMMER.read_text()


def _write(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


def _line_of(text, needle):
    return next(k for k, line in enumerate(text.splitlines(), 1) if needle in line)


def _synapse(text, needle):
    """`synapses[k]`, k the position of the one synapse whose line holds `needle` (the swimmer's synapses are one
    line each), so the expected keys follow the file as synapses are added to it."""
    lines = text.splitlines()
    items = [line for line in lines[lines.index("synapses:") + 1 :] if line.startswith("  - ")]
    (index,) = [k for k, line in enumerate(items) if needle in line]
    return f"synapses[{index}]"


def _edit(old, new, count=1):
    assert old in TEXT, old
    return TEXT.replace(old, new, count)


def _error(tmp_path, text):
    path = _write(tmp_path, text)
    with pytest.raises(CircuitError) as info:
        load_circuit(path)
    return path, str(info.value)


def _assert_located(message, path, line, key, *fragments):
    assert message.startswith(f"{path}:{line}: {key}: "), message
    for fragment in fragments:
        assert fragment in message, message


def test_yaml_syntax_error(tmp_path):
    text = _edit("  q_d:    {role: hidden", "  q_d:    {role: [hidden")
    path, message = _error(tmp_path, text)
    assert re.match(rf"{re.escape(str(path))}:{_line_of(text, 'q_d:    {role: [hidden')}: YAML syntax error", message), message


def test_empty_file(tmp_path):
    path, message = _error(tmp_path, "# nothing here\n")
    assert message.startswith(f"{path}:1: the file is empty"), message


def test_missing_field(tmp_path):
    text = _edit("  - {from: b_d, to: m_d, group: muscle_ipsi}", "  - {from: b_d, group: muscle_ipsi}")
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "{from: b_d, group: muscle_ipsi}"),
        _synapse(text, "{from: b_d, group: muscle_ipsi}"), "missing required field 'to'"
    )


def test_mistyped_field_name(tmp_path):
    text = _edit("  - {from: m_d, to: torque, weight: 1}", "  - {from: m_d, to: torque, wieght: 1}")
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "wieght"), _synapse(text, "wieght") + ".wieght", "unknown field 'wieght'",
        "did you mean 'weight'?",
    )


def test_mistyped_value(tmp_path):
    text = _edit(
        "  b_d:    {role: hidden, per: joint, activation: graded", "  b_d:    {role: hidden, per: joint, activation: gradd"
    )
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "gradd"), "neurons.b_d.activation", "'gradd' is not valid", "did you mean 'graded'?"
    )


def test_wrong_type(tmp_path):
    text = _edit("bias: 1, module: speed_control", "bias: high, module: speed_control")
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, "bias: high"), "neurons.brake.bias", "expected a number")


def test_unknown_neuron_reference(tmp_path):
    text = _edit("  - {from: b_d, to: m_d, group: muscle_ipsi}", "  - {from: b_d, to: m_dd, group: muscle_ipsi}")
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "m_dd"), _synapse(text, "m_dd") + ".to", "unknown neuron class 'm_dd'",
        "did you mean 'm_d'?",
    )


def test_unknown_group_reference(tmp_path):
    text = _edit("map: head, group: bneuron_osc, note", "map: head, group: bneuron_oscc, note")
    path, message = _error(tmp_path, text)
    _assert_located(
        message,
        path,
        _line_of(text, "bneuron_oscc"),
        _synapse(text, "bneuron_oscc") + ".group",
        "unknown group 'bneuron_oscc'",
        "did you mean 'bneuron_osc'?",
    )


def test_unknown_module_reference(tmp_path):
    text = _edit("module: speed_control, label: 1-s", "module: sped_control, label: 1-s")
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, "sped_control"), "neurons.brake.module", "did you mean 'speed_control'?")


def test_duplicate_neuron_name(tmp_path):
    text = _edit("  torque: {role: output", "  m_v:    {role: hidden, per: joint}\n  torque: {role: output")
    path, message = _error(tmp_path, text)
    first = _line_of(TEXT, "  m_v:    {role")
    _assert_located(message, path, first + 1, "neurons.m_v", "duplicate name 'm_v'", f"first defined on line {first}")


def test_duplicate_synapse(tmp_path):
    text = _edit(
        "  - {from: b_d, to: m_d, group: muscle_ipsi}",
        "  - {from: b_d, to: m_d, group: muscle_ipsi}\n  - {from: b_d, to: m_d, weight: 2}",
    )
    path, message = _error(tmp_path, text)
    _assert_located(
        message,
        path,
        _line_of(text, "{from: b_d, to: m_d, weight: 2}"),
        _synapse(text, "{from: b_d, to: m_d, weight: 2}"),
        "duplicate synapse b_d -> m_d",
        _synapse(text, "{from: b_d, to: m_d, group: muscle_ipsi}"),
    )


def test_fixed_weight_contradicting_its_sign(tmp_path):
    text = _edit("  - {from: m_v, to: torque, weight: -1}", "  - {from: m_v, to: torque, weight: 1, sign: inhibitory}")
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "sign: inhibitory}"), _synapse(text, "sign: inhibitory}") + ".weight",
        "contradicts the declared sign 'inhibitory'",
    )


def test_group_init_contradicting_its_sign(tmp_path):
    text = _edit("muscle_contra: {sign: inhibitory,", "muscle_contra: {sign: inhibitory, init: 0.5,")
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, "init: 0.5"), "groups.muscle_contra.init", "contradicts sign 'inhibitory'")


def test_index_map_that_makes_no_sense(tmp_path):
    text = _edit("  - {from: brake, to: b_d, map: all,", "  - {from: brake, to: b_d, map: previous,")
    path, message = _error(tmp_path, text)
    _assert_located(
        message,
        path,
        _line_of(text, "brake, to: b_d, map: previous"),
        _synapse(text, "brake, to: b_d, map: previous") + ".map",
        "map 'previous' pairs joint indices",
        "'brake' is single",
    )


def test_cycle(tmp_path):
    text = _edit("  # torque from", "  - {from: m_d, to: b_d, weight: 1}\n  # torque from")
    path, message = _error(tmp_path, text)
    # located at the last-declared synapse of the cycle (the new one), naming the others
    added = "{from: m_d, to: b_d, weight: 1}"
    _assert_located(message, path, _line_of(text, added), _synapse(text, added), "the synapses form a cycle")
    assert re.search(r"b_d\[\d\] -> m_d\[\d\] -> b_d\[\d\]|m_d\[\d\] -> b_d\[\d\] -> m_d\[\d\]", message), message
    first = "{from: b_d, to: m_d, group: muscle_ipsi}"
    assert f"{_synapse(text, first)} (line {_line_of(text, first)})" in message


def test_output_that_nothing_reaches(tmp_path):
    text = _edit("  torque: {role: output", "  tail:   {role: output, per: joint}\n  torque: {role: output")
    path, message = _error(tmp_path, text)
    _assert_located(
        message, path, _line_of(text, "tail:   {role: output"), "neurons.tail", "output tail[0] is reached by no input"
    )


def test_top_level_typo(tmp_path):
    _, message = _error(tmp_path, TEXT.replace("synapses:\n", "synapse:\n"))
    assert "unknown field 'synapse'" in message and "did you mean 'synapses'?" in message


def test_unused_input_and_group_are_warnings(tmp_path):
    text = _edit("groups:\n", "groups:\n  spare:  {sign: unsigned}\n").replace(
        "  # controller units", "  idle:   {role: input, source: control}\n  # controller units"
    )
    path = _write(tmp_path, text)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        load_circuit(path)
    messages = [str(w.message) for w in caught if issubclass(w.category, CircuitWarning)]
    assert any(m.startswith(f"{path}:{_line_of(text, 'idle:')}: neurons.idle") and "feeds nothing" in m for m in messages), (
        messages
    )
    assert any(
        m.startswith(f"{path}:{_line_of(text, 'spare:')}: groups.spare") and "used by no synapse" in m for m in messages
    ), messages


def test_unknown_module_at_compile_time():
    with pytest.raises(CircuitError, match=r"unknown module 'sped'.*did you mean 'speed_control'"):
        compile_circuit(SWIMMER, joints=3, modules=["sped"])


def test_a_module_switched_off_leaves_an_unreached_output_as_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        compiled = compile_circuit(SWIMMER, joints=3, modules=["-head_oscillators", "-proprioception"])
    assert any("torque[0] is reached by no input" in w for w in compiled.warnings)


def test_a_nul_byte_is_a_located_syntax_error(tmp_path):
    text = _edit("name: swimmer", "name: swim\x00mer")
    path, message = _error(tmp_path, text)
    line = _line_of(text, "name: swim")
    assert message.startswith(f"{path}:{line}: YAML syntax error: unprintable character U+0000 at column 11"), message


def test_bytes_that_are_not_utf8_are_located(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_bytes(TEXT.encode().replace(b"doc: dorsal B-neuron}", b"doc: dorsal B-neur\xf3n}"))  # a Latin-1 ó
    with pytest.raises(CircuitError) as info:
        load_circuit(path)
    line = _line_of(TEXT, "doc: dorsal B-neuron}")
    assert str(info.value).startswith(f"{path}:{line}: the circuit file is not UTF-8 text: byte 0xf3"), info.value


@pytest.mark.parametrize("section, name", [("neurons", "b_d"), ("groups", "bneuron_own")])
def test_an_entry_with_no_fields_is_located_at_its_key(tmp_path, section, name):
    (entry,) = [line for line in TEXT.splitlines() if line.startswith(f"  {name}:")]
    text = _edit(entry, f"  {name}:")
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, f"  {name}:"), f"{section}.{name}", "expected a mapping of fields, got nothing")


@pytest.mark.parametrize(
    "old, new, field, fragment",
    [
        ("{from: b_d, to: m_d,", "{from: [q, x], to: m_d,", "from", "expected the name of a neuron class, got a list ['q', 'x']"),
        ("{from: b_d, to: m_d,", "{from: b_d, to: {m_d: 1},", "to", "expected the name of a neuron class, got a mapping"),
        ("{from: b_d, to: m_d,", "{from: yes, to: m_d,", "from", "expected the name of a neuron class, got a boolean True"),
        ("to: m_d, group: muscle_ipsi}", "to: m_d, group: [muscle_ipsi, 3]}", "group[1]", "expected the name of a group, got a"),
        ("to: m_d, group: muscle_ipsi}", "to: m_d, group: muscle_ipsi, sign: 1}", "sign", "expected one of excitatory"),
    ],
    ids=["list", "mapping", "boolean", "group list", "number for a choice"],
)
def test_a_value_where_a_name_is_expected_is_located(tmp_path, old, new, field, fragment):
    text = _edit(old, new)
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, new), f"{_synapse(text, new)}.{field}", fragment)


@pytest.mark.parametrize(
    "old, new, key, fragment",
    [
        ("oscillator_period: 60", "oscillator_period: [60]", "constants.oscillator_period", "expected a non-negative integer"),
        ("name: swimmer", "name: [swimmer]", "name", "expected text, got a list"),
        ("doc: dorsal B-neuron}", "doc: 2001-13-01}", "neurons.b_d.doc", "cannot read '2001-13-01' as timestamp"),
        ("bias: 1, module", "bias: !!int one, module", "neurons.brake.bias", "cannot read 'one' as int"),
        ("  brake:  {role: hidden,", "  brake:  {<<: {role: hidden},", "neurons.brake", "YAML merge keys (<<) are not supported"),
        ("name: swimmer", "name: &loop [*loop]", "name[0]", "a YAML alias refers to the value that holds it"),
    ],
    ids=["constant", "top-level field", "impossible date", "tag", "merge key", "alias loop"],
)
def test_a_bad_value_is_located_at_its_key(tmp_path, old, new, key, fragment):
    text = _edit(old, new)
    path, message = _error(tmp_path, text)
    _assert_located(message, path, _line_of(text, new), key, fragment)


def test_a_syntax_error_names_the_character_and_its_line(tmp_path):
    text = _edit("  q_d:    {role: hidden", "\tq_d:    {role: hidden")
    path, message = _error(tmp_path, text)
    assert message.startswith(f"{path}:{_line_of(text, 'q_d:    {role')}: YAML syntax error: found character '\\t'"), message


def test_a_shipped_circuit_loads_by_name_from_any_directory_and_a_local_file_comes_first(tmp_path, monkeypatch):
    from ncap_graph.language.loader import SHIPPED, shipped_circuits

    assert SHIPPED.resolve() == SWIMMER.parent.resolve()  # in a checkout, the link to connectomes/
    assert {"swimmer", "swimmer_fast", "swimmer_cpg", "celegans_motor"} <= set(shipped_circuits())
    monkeypatch.chdir(tmp_path)
    for name in ("swimmer_fast", "swimmer_fast.yaml", "connectomes/swimmer_fast.yaml"):  # the last: a run's default
        assert load_circuit(name).name == "swimmer_fast"
    assert compile_circuit("swimmer", joints=3).module.n_joints == 3
    (tmp_path / "swimmer.yaml").write_text(SWIMMER.read_text().replace("name: swimmer", "name: mine", 1))
    assert load_circuit("swimmer.yaml").name == "mine" and load_circuit("swimmer").name == "swimmer"
    with pytest.raises(CircuitError, match=r"^swimmer_fastest: cannot read the circuit file: .*by name: .*swimmer_fast"):
        load_circuit("swimmer_fastest")
    with pytest.raises(CircuitError, match="cannot read the circuit file"):
        load_circuit("elsewhere/swimmer.yaml")  # a path into another folder is never a shipped circuit
