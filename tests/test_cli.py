"""ncap-compile: the summary, graph exports, the artifact, and exit 2 with one message on bad input."""

import json
import subprocess
import sys

from conftest import SWIMMER
from ncap_graph import load_artifact
from ncap_graph.cli import compile_main
from ncap_graph.plumbing import run_cli


def _run(capsys, *argv):
    code = run_cli(compile_main, [str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_summary_table(capsys):
    code, out, _ = _run(capsys, SWIMMER, "--links", 6, "--modules", "speed,turn")
    assert code == 0
    assert "learnable parameters  6" in out
    assert "b_d           hidden  joint   graded            5" in out
    assert "MLP embedding  10 -> 15 -> 10 -> 10 -> 5" in out
    assert "modules proprioception, head_oscillators, speed_control, turn_control" in out


def test_ablation_flags_and_artifact(capsys, tmp_path):
    target = tmp_path / "out" / "swimmer5.ncap"
    code, out, err = _run(capsys, SWIMMER, "--links", 6, "--no-weight-sharing", "--unsigned", "--init", "uniform", "-o", target)
    assert code == 0 and f"wrote {target}" in err
    assert "learnable parameters  30" in out
    loaded = load_artifact(target)
    assert not loaded.options.weight_sharing and not loaded.options.sign_constraints and loaded.options.init == "uniform"


def test_graph_exports(capsys):
    code, out, _ = _run(capsys, SWIMMER, "--links", 4, "--format", "json")
    data = json.loads(out)
    assert code == 0 and len(data["nodes"]) == 3 * 8 + 2 and len(data["edges"]) == 6 + 4 + 2 + 12 + 6
    code, out, _ = _run(capsys, SWIMMER, "--links", 4, "--format", "dot")
    assert out.startswith('digraph "swimmer" {') and '"b_d[0]" -> "m_v[0]"' in out and "arrowhead=tee" in out


def test_bad_circuit_exits_2_with_a_located_message_and_writes_nothing(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SWIMMER.read_text().replace("group: bneuron_osc", "group: bneuron_os", 1))
    target = tmp_path / "never.ncap"
    code, out, err = _run(capsys, bad, "-o", target)
    assert code == 2 and out == ""
    assert err.startswith(f"error: {bad}:") and "did you mean 'bneuron_osc'?" in err
    assert not target.exists()


def test_bad_options_exit_2(capsys, tmp_path):
    assert _run(capsys, SWIMMER, "--modules", "warp")[0] == 2
    assert _run(capsys, SWIMMER, "--links", 1)[0] == 2
    assert _run(capsys, SWIMMER, "--constant", "oscillator_period=abc")[0] == 2
    assert _run(capsys, tmp_path / "missing.yaml")[0] == 2


def test_a_constant_that_makes_an_oscillator_period_too_short_is_located(capsys):
    line = next(k for k, text in enumerate(SWIMMER.read_text().splitlines(), 1) if text.startswith("  osc_d:"))
    for period in (0, 1):
        code, out, err = _run(capsys, SWIMMER, "--constant", f"oscillator_period={period}")
        assert code == 2 and out == ""
        assert err == (f"error: {SWIMMER}:{line}: neurons.osc_d.period: an oscillator period must be at least 2 steps; "
                       f"the constant oscillator_period is {period} (set oscillator_period to 2 or more)\n")
    assert _run(capsys, SWIMMER, "--constant", "oscillator_period=2")[0] == 0


def test_console_script_prints_no_traceback(tmp_path):
    bad = tmp_path / "empty.yaml"
    bad.write_text("")
    result = subprocess.run([sys.executable, "-m", "ncap_graph", str(bad)], capture_output=True, text=True)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr and "the file is empty" in result.stderr


def test_an_output_that_cannot_be_written_exits_2_with_one_message(capsys, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    code, _, err = _run(capsys, SWIMMER, "--format", "json", "-o", blocker / "swimmer.ncap")
    assert code == 2 and err.startswith("error: ") and str(blocker) in err and "Traceback" not in err


def test_the_old_spellings_still_work_and_say_which_to_use(capsys):
    """--joints and --set were ncap-compile's; --links and --constant are every command's now."""
    code, out, err = _run(capsys, SWIMMER, "--joints", 3, "--set", "oscillator_period=40")
    assert code == 0 and "joints 3 · oscillator_period 40" in out
    assert "warning: --joints is deprecated: use --links, as ncap-train does (a body of N links has N - 1 joints: " \
           "--joints 3 is --links 4)" in err
    assert "warning: --set is deprecated here: use --constant NAME=INT" in err
    assert _run(capsys, SWIMMER, "--links", 4, "--constant", "oscillator_period=40")[1] == out  # the same circuit
    code, _, err = _run(capsys, SWIMMER, "--links", 4, "--joints", 3)
    assert code == 2 and "error: give the body once: --links" in err
