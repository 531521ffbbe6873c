"""The synapse table (`synapse_table: |`): the same circuit as a `synapses:` list of contacts maps, read ~10x
faster, with each mistake located at its row."""

import warnings

import pytest
import torch

from ncap_graph import compile_circuit, load_circuit, load_circuit_text
from ncap_graph.cli import compile_main
from ncap_graph.data import writer
from ncap_graph.import_cli import import_main
from ncap_graph.language.errors import CircuitError
from ncap_graph.language.table import table_entries, table_text, tabulated
from ncap_graph.plumbing import run_cli

HEAD = """\
name: tabled
neurons:
  q: {role: input, per: joint, source: joint_angle}
  A: {role: hidden, tau: 0.1, cells: [A1, A2]}
  B: {role: hidden, tau: 0.1, cells: [B1, B2, B3]}
  torque: {role: output, per: joint}
groups:
  ab: {sign: excitatory}
  gain: {sign: positive}
  gap: {sign: positive}
synapses:
- {from: q, to: A, weight: 1}
- {from: B, to: torque, weight: 1}
"""
TABLE = """\
synapse_table: |
  from to kind       group   scale normalize pre post count
  A    B  -          ab*gain 0.5   true      A1  B1   3
  A    B  -          ab*gain 0.5   true      A2  B3   1
  # a comment, then a blank line

  A    B  electrical gap     0.01  -         A1  B2   2
"""


def _import(tmp_path, form: str, *argv: str):
    out = tmp_path / f"{form}.yaml"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert run_cli(import_main, ["cook2019", "--synapses", form, *argv, "-o", str(out)]) == 0
    return out


def _outputs(path, steps: int = 30) -> torch.Tensor:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        module = compile_circuit(path, joints=5).module.double()
    torch.manual_seed(0)
    x = torch.rand(steps, 4, len(module.input_names), dtype=torch.float64) * 2 - 1
    state, out = module.initial_state(4), []
    for x0 in x:
        y, state = module.step(x0, state)
        out.append(y)
    return torch.stack(out)


def test_a_table_reads_into_the_synapses_its_list_form_gives():
    circuit = load_circuit_text(HEAD + TABLE, "t.yaml")
    chemical, electrical = circuit.synapses[2:]
    assert (chemical.pre, chemical.post, chemical.group, chemical.gains, chemical.scale) == ("A", "B", "ab", ("gain",), 0.5)
    assert chemical.map.contacts == (("A1", "B1", 3.0), ("A2", "B3", 1.0)) and chemical.map.normalize
    assert electrical.kind == "electrical" and electrical.map.contacts == (("A1", "B2", 2.0),)
    assert (chemical.at.line, electrical.at.line) == (16, 20)  # each synapse at its first row
    listed = load_circuit_text(HEAD + """\
- {from: A, to: B, map: {contacts: [[A1, B1, 3], [A2, B3, 1]], normalize: true}, group: [ab, gain], scale: 0.5}
- {from: A, to: B, kind: electrical, map: {contacts: [[A1, B2, 2]]}, group: gap, scale: 0.01}
""")
    assert listed.synapses == circuit.synapses


def test_table_text_and_tabulated_round_trip_the_list_form():
    data = load_circuit_text(HEAD + TABLE).to_dict()
    table = tabulated(data)
    assert [s["from"] for s in table["synapses"]] == ["q", "B"]  # fixed body synapses stay in the list
    assert list(table)[-1] == "synapse_table"
    assert [dict(e) for e in table_entries(table, None)] == [
        {**s, "map": {**s["map"]}} for s in data["synapses"][2:]]
    assert table_text(data["synapses"][2:]) == table["synapse_table"]
    circuit = load_circuit_text(HEAD + TABLE)
    assert load_circuit_text(circuit.to_yaml()) == circuit  # the spec writes its list form


def test_the_importer_writes_the_same_circuit_as_a_table(tmp_path):
    listed, tabled = _import(tmp_path, "list"), _import(tmp_path, "table")
    text = tabled.read_text()
    assert "synapse_table: |" in text and "map:\n    contacts" not in text
    a, b = load_circuit(listed), load_circuit(tabled)
    def key(synapse):
        return synapse.pre, synapse.post, synapse.kind

    assert sorted(a.synapses, key=key) == sorted(b.synapses, key=key) and a.groups == b.groups
    torch.testing.assert_close(_outputs(listed), _outputs(tabled), rtol=1e-12, atol=1e-12)


def test_auto_writes_a_table_above_the_threshold_only(tmp_path, monkeypatch):
    assert "synapse_table" not in _import(tmp_path, "auto").read_text()  # the motor circuit: 300 contacts
    monkeypatch.setattr(writer, "TABLE_ABOVE", 100)
    assert "synapse_table: |" in _import(tmp_path, "auto").read_text()


@pytest.mark.parametrize("table, line, message", [
    ("synapse_table: |\n  from to pre post cuont\n", 15, "unknown column 'cuont' (did you mean 'count'?)"),
    ("synapse_table: |\n  from to pre post\n  A B A1 B1\n", 15, "the table has no 'count' column"),
    ("synapse_table: |\n  from to pre pre post count\n", 15, "column 'pre' is named twice"),
    ("synapse_table: |\n  # nothing\n", 14, "the synapse table is empty"),
    ("synapse_table: |\n  from to group pre post count\n  A B ab A1 B1 1\n  A B ab A1\n", 17,
     "the row has 4 values for 6 columns"),
    ("synapse_table: |\n  from to group scale pre post count\n  A B ab 1 A1 B1 1\n\n  A B ab 2 A2 B1 1\n", 18,
     "scale 2 differs from 1 on the first row of A -> B (line 16)"),
    ("synapse_table: |\n  from to group pre post count\n  A B ab A1 B1 1\n  A B ab A1 B9 2\n", 17,
     "'B9' is not a cell of 'B'"),
    ("synapse_table: |\n  from to group pre post count\n  A B ab A1 B1 1\n  A B ab A2 B1 x\n", 17,
     "expected [pre cell, post cell, count > 0], got a list ['A2', 'B1', 'x']"),
    ("synapse_table: |\n  from to group pre post count\n  A C ab A1 B1 1\n", 16, "unknown neuron class 'C'"),
    ("synapse_table: |\n  from to group scale pre post count\n  A B ab nan A1 B1 1\n", 16, "expected a finite number, got"),
    ("synapse_table: |\n  from to group pre post count\n  A B ab*ab A1 B1 1\n", 16, "group 'ab' multiplies 'ab' but is"),
    ("synapse_table: >\n  from to group pre post count\n  A B ab A1 B1 1\n", 14, "must be a literal block"),
    ("synapse_table: 3\n", 14, "expected the table as a literal block of text (synapse_table: |), got a number 3"),
])
def test_a_bad_table_is_a_located_error(table, line, message):
    with pytest.raises(CircuitError) as error:
        load_circuit_text(HEAD + table, "t.yaml")
    assert error.value.location.line == line and message in str(error.value), str(error.value)


def test_a_synapse_in_both_the_list_and_the_table_is_a_duplicate():
    text = HEAD + "- {from: A, to: B, map: {contacts: [[A1, B1, 3]]}, group: ab}\n" + \
        "synapse_table: |\n  from to group pre post count\n  A B ab A1 B1 3\n"
    with pytest.raises(CircuitError, match=r"t.yaml:17: synapse_table: duplicate synapse A -> B \(same as synapses\[2\]\)"):
        load_circuit_text(text, "t.yaml")


def test_a_file_needs_a_synapse_list_or_table():
    with pytest.raises(CircuitError, match=r"synapses: expected a non-empty list of synapses \(or a synapse_table\)"):
        load_circuit_text(HEAD.split("synapses:")[0])
    table_only = HEAD.split("synapses:")[0].replace("role: hidden, tau: 0.1, cells: [B1", "role: output, tau: 0.1, cells: [B1")
    table_only = table_only.replace("  torque: {role: output, per: joint}\n", "")
    circuit = load_circuit_text(table_only + TABLE)
    assert [(s.pre, s.post, s.kind) for s in circuit.synapses] == [("A", "B", "chemical"), ("A", "B", "electrical")]


def test_ncap_compile_reports_a_bad_row_with_exit_2(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(HEAD + "synapse_table: |\n  from to group pre post count\n  A B ab A1 B1 -1\n")
    assert run_cli(compile_main, [str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:16:" in err and "count > 0" in err and "Traceback" not in err
