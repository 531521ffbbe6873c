"""ncap-import's bad input: each case is one located error (file, line or key, what was expected and what was
found), exit 2 from the command line, no traceback, and no output file."""

import json

import pytest
import yaml

from ncap_graph.import_cli import import_main
from ncap_graph.plumbing import run_cli

HEADER = "pre,post,kind,count\n"
GOOD_ROWS = "VB1,DB1,chemical,2\nDB1,MDL01,chemical,3\nDB1,MVL01,chemical,3\n"
FINITE = "(a count is a number of synapses; the largest in the cect datasets is 401)"


def _run(tmp_path, capsys, argv: list[str]) -> tuple[int, str]:
    """Exit status and stderr of ncap-import writing tmp_path/out.yaml."""
    code = run_cli(import_main, [*argv, "-o", str(tmp_path / "out.yaml")])
    return code, capsys.readouterr().err


def _fails(tmp_path, capsys, argv: list[str], message: str) -> None:
    code, err = _run(tmp_path, capsys, argv)
    assert code == 2 and "Traceback" not in err
    assert err == f"error: {message}\n"
    assert not (tmp_path / "out.yaml").exists()


def _cect(nodes: object = ("a", "b"), connections: object = None, **extra) -> dict:
    return {"nodes": list(nodes) if isinstance(nodes, tuple) else nodes,
            "connections": {"GABA": [[0, 1], [0, 0]]} if connections is None else connections, **extra}


JSON_CASES = {
    "top-level list": ([1, 2], 'top level: expected an object {"nodes": [...], "connections": {...}}, got a list of 2'),
    "numbers as names": (_cect(nodes=[1, 2]), "nodes[0]: expected a cell name, got 1"),
    "repeated name": (_cect(nodes=["a", "a"]), "nodes[1]: 'a' is listed twice (also nodes[0])"),
    "matrix a number": (_cect(connections={"GABA": 5}),
                        "connections.GABA: expected a 2 x 2 matrix (a list of 2 rows, one per node), got a number"),
    "too few rows": (_cect(connections={"GABA": [[0, 1]]}),
                     "connections.GABA: expected a 2 x 2 matrix (a list of 2 rows, one per node), got a list of 1"),
    "row too long": (_cect(connections={"GABA": [[0, 1, 2], [0, 0]]}),
                     "connections.GABA[0]: expected a row of 2 counts (one per node), got a list of 3"),
    "negative": (_cect(connections={"GABA": [[0, 0], [-1, 0]]}),
                 "connections.GABA[1][0]: expected a non-negative synapse count, got -1"),
    "not a number": (_cect(connections={"GABA": [[0, "x"], [0, 0]]}),
                     'connections.GABA[0][1]: expected a non-negative synapse count, got "x"'),
    "NaN": (_cect(connections={"GABA": [[0, float("nan")], [0, 0]]}),
            f"connections.GABA[0][1]: expected a finite synapse count below 1,000,000,000, got NaN {FINITE}"),
    "infinite": (_cect(connections={"Generic_GJ": [[0, float("inf")], [0, 0]]}),
                 f"connections.Generic_GJ[0][1]: expected a finite synapse count below 1,000,000,000, got Infinity {FINITE}"),
    "huge": (_cect(connections={"GABA": [[0, 1e300], [0, 0]]}),
             f"connections.GABA[0][1]: expected a finite synapse count below 1,000,000,000, got 1e+300 {FINITE}"),
}


@pytest.mark.parametrize("case", sorted(JSON_CASES))
def test_bad_cect_json_is_one_located_error(tmp_path, capsys, case):
    data, message = JSON_CASES[case]
    path = tmp_path / "wiring.json"
    path.write_text(json.dumps(data))
    _fails(tmp_path, capsys, [str(path)], f"{path}: {message}")


def test_json_that_does_not_parse_names_its_line(tmp_path, capsys):
    path = tmp_path / "wiring.json"
    path.write_text('{"nodes": ["a",\n  "b",,\n]}')
    _fails(tmp_path, capsys, [str(path)], f"{path}:2: not JSON: Expecting value (column 7)")


def test_1e400_in_json_is_read_as_inf_and_rejected(tmp_path, capsys):
    path = tmp_path / "wiring.json"
    path.write_text('{"nodes": ["a", "b"], "connections": {"GABA": [[0, 1e400], [0, 0]]}}')
    message = f"connections.GABA[0][1]: expected a finite synapse count below 1,000,000,000, got Infinity {FINITE}"
    _fails(tmp_path, capsys, [str(path)], f"{path}: {message}")


CSV_CASES = {
    "inf": ("a,b,chemical,inf\n", f"3: count: expected a finite synapse count below 1,000,000,000, got 'inf' {FINITE}"),
    "1e400": ("a,b,chemical,1e400\n",
              f"3: count: expected a finite synapse count below 1,000,000,000, got '1e400' {FINITE}"),
    "1e300": ("a,b,electrical,1e300\n",
              f"3: count: expected a finite synapse count below 1,000,000,000, got '1e300' {FINITE}"),
    "nan": ("a,b,chemical,nan\n", f"3: count: expected a finite synapse count below 1,000,000,000, got 'nan' {FINITE}"),
    "zero": ("a,b,chemical,0\n", "3: count: expected a positive synapse count, got '0'"),
    "empty": ("a,b,chemical,\n", "3: count: expected a positive synapse count, got nothing"),
    "after blank lines": ("\n\na,b,chemcial,1\n",
                          "5: kind: expected chemical or electrical, got 'chemcial' (did you mean 'chemical'?)"),
    "after a quoted line break": ('"a\nb",c,chemical,1\nc,d,chemical,x\n',
                                  "3: pre: expected a cell name, got 'a\\nb', which holds the control character '\\n'"),
    "NUL in a name": ("a\0x,b,chemical,1\n", "3: pre: expected a cell name, got 'a\\x00x', which holds the control "
                      "character '\\x00'"),
    "too many fields": ("a,b,chemical,1,x\n", "3: row: expected 4 fields, got 5"),
}


@pytest.mark.parametrize("case", sorted(CSV_CASES))
def test_bad_csv_rows_are_one_error_at_the_files_own_line(tmp_path, capsys, case):
    row, message = CSV_CASES[case]
    path = tmp_path / "edges.csv"
    path.write_text(HEADER + "a,b,chemical,1\n" + row)
    _fails(tmp_path, capsys, [str(path)], f"{path}:{message}")


def test_a_later_row_after_a_multiline_field_keeps_its_line(tmp_path, capsys):
    path = tmp_path / "edges.csv"
    path.write_text(HEADER + '"a",b,chemical,"1\n"\n\nc,d,chemical,x\n')
    _fails(tmp_path, capsys, [str(path)], f"{path}:5: count: expected a positive synapse count, got 'x'")


def test_a_header_naming_a_column_twice_is_an_error(tmp_path, capsys):
    path = tmp_path / "edges.csv"
    path.write_text("\npre,post,kind,count,count\na,b,chemical,1,2\n")
    _fails(tmp_path, capsys, [str(path)], f"{path}:2: header: column 'count' is named twice")


def test_a_byte_order_mark_imports(tmp_path, capsys):
    path = tmp_path / "edges.csv"
    path.write_bytes(b"\xef\xbb\xbf" + (HEADER + GOOD_ROWS).encode())
    code, err = _run(tmp_path, capsys, [str(path), "--cells", "VB,DB", "--drive", "", "--proprioception", "DB:dorsal"])
    assert code == 0, err
    data = yaml.safe_load((tmp_path / "out.yaml").read_text())
    assert set(data["neurons"]) >= {"VB", "DB", "MD", "MV"} and data["neurons"]["DB"]["cells"] == {"DB1": 0.0}


OPTION_CASES = {
    "--strength nan": (["--strength", "nan"], "--strength: expected a finite positive number, got nan"),
    "--strength inf": (["--strength", "inf"], "--strength: expected a finite positive number, got inf"),
    "--tau inf": (["--tau", "inf"], "--tau: expected a finite positive number, got inf"),
    "--tau 0": (["--tau", "0"], "--tau: expected a finite positive number, got 0.0"),
    "--substeps 0": (["--substeps", "0"], "--substeps: expected a whole number of at least 1, got 0"),
    "--gap-strength": (["--gap-strength=-inf"], "--gap-strength: expected a finite positive number, got -inf"),
    "--nmj-strength": (["--nmj-strength", "1e400"], "--nmj-strength: expected a finite positive number, got inf"),
    "unknown pre": (["--pair-sign", "VBX:DD=inhibitory"],
                    "--pair-sign: VBX:DD: 'VBX' is not a selected neuron class (did you mean 'VB'?)"),
    "unknown post": (["--pair-sign", "VB:DDD=inhibitory"],
                     "--pair-sign: VB:DDD: 'DDD' is not a selected class (did you mean 'DD'?)"),
    "muscle pre": (["--pair-sign", "MD:DD=inhibitory"],
                   "--pair-sign: MD:DD: 'MD' is not a selected neuron class (did you mean 'VD'?)"),
    "twice": (["--pair-sign", "VB:DD=inhibitory", "--pair-sign", "VB:DD=excitatory"],
              "--pair-sign: VB:DD is given twice ('inhibitory', then 'excitatory')"),
    "twice, spaced": (["--pair-sign", "VB:DD=inhibitory", "--pair-sign", "VB : DD=excitatory"],
                      "--pair-sign: VB:DD is given twice ('inhibitory', then 'excitatory')"),
    "no synapse": (["--pair-sign", "VB:AVA=inhibitory"], "--pair-sign: VB:AVA: the selection has no chemical synapse "
                   "from VB to AVA (a sign override needs synapses to sign)"),
    "learnt signs": (["--pair-sign", "VB:DD=inhibitory", "--learn-signs"],
                     "--pair-sign: signs are learnt (--learn-signs): no pair is signed"),
    "no class": (["--pair-sign", "VB=inhibitory"], "--pair-sign expects PRE:POST=SIGN, got 'VB'"),
    "--sign twice": (["--sign", "GABA=excitatory", "--sign", "GABA=inhibitory"],
                     "--sign: GABA is given twice ('excitatory', then 'inhibitory')"),
}


@pytest.mark.parametrize("case", sorted(OPTION_CASES))
def test_bad_options_are_one_error_naming_the_flag(tmp_path, capsys, case):
    argv, message = OPTION_CASES[case]
    _fails(tmp_path, capsys, ["cook2019", *argv], message)


def test_output_naming_a_directory_says_so(tmp_path, capsys):
    code = run_cli(import_main, ["cook2019", "-o", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == 2 and err == f"error: -o: {tmp_path} is a directory (name the circuit YAML to write, e.g. " \
                                f"{tmp_path / 'circuit.yaml'})\n"
    assert list(tmp_path.iterdir()) == []


def test_output_inside_a_file_says_so(tmp_path, capsys):
    (tmp_path / "f").write_text("old\n")
    code = run_cli(import_main, ["cook2019", "-o", str(tmp_path / "f" / "out.yaml")])
    err = capsys.readouterr().err
    assert code == 2 and err == f"error: -o: cannot write {tmp_path / 'f' / 'out.yaml'}: {tmp_path / 'f'} is a file, " \
                                "not a directory\n"
    assert list(tmp_path.iterdir()) == [tmp_path / "f"] and (tmp_path / "f").read_text() == "old\n"


def test_a_bad_import_leaves_an_existing_output_unchanged(tmp_path, capsys):
    (tmp_path / "out.yaml").write_text("old\n")
    code, err = _run(tmp_path, capsys, ["cook2019", "--strength", "nan"])
    assert code == 2 and err == "error: --strength: expected a finite positive number, got nan\n"
    assert (tmp_path / "out.yaml").read_text() == "old\n" and list(tmp_path.iterdir()) == [tmp_path / "out.yaml"]


def test_a_good_pair_sign_still_signs_its_pair(tmp_path, capsys):
    code, err = _run(tmp_path, capsys, ["cook2019", "--pair-sign", "VB : DD=inhibitory"])
    assert code == 0, err
    data = yaml.safe_load((tmp_path / "out.yaml").read_text())
    signs = {data["groups"][s["group"]]["sign"] for s in data["synapses"]
             if s["from"] == "VB" and s["to"] == "DD" and "kind" not in s}
    assert signs == {"inhibitory"}


def test_a_failed_write_names_the_output_not_its_temporary_file(tmp_path, capsys, monkeypatch):
    def refuse(path, _data):
        raise PermissionError(13, "Permission denied", str(path.parent / f".{path.name}.x1y2.tmp"))

    monkeypatch.setattr("ncap_graph.import_cli.atomic_write_bytes", refuse)
    code, err = _run(tmp_path, capsys, ["cook2019"])
    assert code == 2 and err.splitlines()[-1] == f"error: -o: cannot write {tmp_path / 'out.yaml'}: Permission denied"
    assert ".tmp" not in err and not (tmp_path / "out.yaml").exists()
