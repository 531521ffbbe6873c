"""ncap-sweep: expansion and validation of sweep files, the local and Ray backends, skip / resume / failure / Ctrl-C."""

import csv
import json
from io import StringIO

import pytest

from conftest import ROOT, SWEEP_BASE
from ncap_graph.plumbing import run_cli
from rl import sweep as sweep_module
from rl.algos.evolution import CMAES
from rl.errors import ConfigError
from rl.run import Run
from rl.sweep import (
    TIMING,
    LocalBackend,
    StatusLine,
    config_hash,
    load_sweep,
    read_summary,
    run_directory,
    run_sweep,
    sweep_main,
    write_summary,
)
from rl.trainer import RunConfig, train

BASE = SWEEP_BASE
TINY = BASE + """\
grid:
  compile.sign_constraints: [true, false]
cases:
  - {name: cmaes, algo: cmaes, algo_config: {population: 4, episodes: 1}}
  - {name: es, algo: es, algo_config: {population: 4}}
"""


def _write(tmp_path, text, name="tiny.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _without_timing(rows):
    return [{k: v for k, v in row.items() if k not in TIMING} for row in rows]


def _log(run):
    return [{k: v for k, v in row.items() if k not in ("train/seconds", "train/steps_per_second")} for row in run.read_log()]


@pytest.fixture(scope="module")
def local_study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("local")
    path = _write(folder, TINY)
    assert run_cli(sweep_main, [str(path), "--out", str(folder / "study"), "--max-parallel", "2"]) == 0
    return path, folder / "study"


def test_cases_cross_the_grid_and_seeds_come_first(tmp_path):
    sweep = load_sweep(_write(tmp_path, TINY + "seeds: 2\n"))
    assert [(r.case, r.values["compile.sign_constraints"], r.config.seed) for r in sweep.runs] == [
        ("cmaes", "True", 0), ("cmaes", "False", 0), ("es", "True", 0), ("es", "False", 0),
        ("cmaes", "True", 1), ("cmaes", "False", 1), ("es", "True", 1), ("es", "False", 1)]
    assert [r.label for r in sweep.runs[:2]] == ["cmaes, sign constraints", "cmaes, no sign constraints"]
    first = sweep.runs[0].config
    assert first.algo_config["workers"] == 0  # a sweep's parallelism is across runs
    assert first.algo_settings.population == 4 and first.env_spec.links == 4
    assert [r.config.compile["seed"] for r in sweep.runs] == [r.config.seed for r in sweep.runs]  # each seed its own init
    assert sweep.columns == ("case", "compile.sign_constraints", "algo", "algo_config.population", "algo_config.episodes")
    keys = [r.key for r in sweep.runs]
    assert len(set(keys)) == 8
    assert keys[0] == config_hash(RunConfig.from_dict(first.to_dict()))  # a run's config.yaml gives back its name
    assert keys == [r.key for r in load_sweep(_write(tmp_path, TINY + "seeds: 2\n", "again.yaml")).runs]


def test_a_case_that_sets_an_axis_fixes_it_and_skip_invalid_drops_what_cannot_run(tmp_path):
    text = BASE + """\
grid:
  algo: [ppo, cmaes]
cases:
  - {name: circuit}
  - {name: mlp, model: mlp, algo: ppo}
seeds: [3]
"""
    sweep = load_sweep(_write(tmp_path, text))
    assert [(r.case, r.config.algo, r.config.model, r.config.seed) for r in sweep.runs] == [
        ("circuit", "ppo", "circuit", 3), ("circuit", "cmaes", "circuit", 3), ("mlp", "ppo", "mlp", 3)]
    assert "seed" not in sweep.runs[2].config.compile  # an MLP has no circuit to seed
    loose = text.replace("model: mlp, algo: ppo}", "model: mlp}") + "skip_invalid: true\n"
    skipping = load_sweep(_write(tmp_path, loose, "loose.yaml"))
    assert [(r.case, r.config.algo) for r in skipping.runs] == [("circuit", "ppo"), ("circuit", "cmaes"), ("mlp", "ppo")]
    assert len(skipping.skipped) == 1 and "cmaes searches a circuit's weights" in skipping.skipped[0]


@pytest.mark.parametrize(("text", "message"), [
    (TINY.replace("compile.sign_constraints:", "compile.sign_constraint:"),
     r"x.yaml:8: grid.compile.sign_constraint: unknown compile option 'sign_constraint' \(did you mean 'sign_constraints'\?\)"),
    (BASE + "grid:\n  algo: [cmaes, sac]\n", r"x.yaml:8: grid.algo\[1\]: unknown algorithm 'sac'"),
    (BASE + "grid:\n  env.links: [4, 2]\n", r"x.yaml:8: grid.env.links\[1\]: links must be an integer >= 3"),
    (BASE.replace("steps: 80", "step: 80"), r"x.yaml:4: base.step: unknown run setting 'step' \(did you mean 'steps'\?\)"),
    (BASE + "grid:\n  algo: [cmaes]\ncases:\n  - {name: mlp, model: mlp}\n",
     r"x.yaml:10: cases\[0\].model: cmaes searches a circuit's weights \(in the run case 'mlp', algo=cmaes\)"),
    (BASE + "algo_config: {population: 4}\n",
     r"x.yaml:7: algo_config: unknown sweep field 'algo_config' \(run settings go under base: \(base.algo_config\)\)"),
    (BASE + "grid:\n  algo_config.populaton: [4]\n", r"x.yaml:8: grid.algo_config.populaton\[0\]: unknown cmaes setting"),
    (BASE + "grid:\n  compile.init: [constant, gaussian]\n",
     r"x.yaml:8: grid.compile.init\[1\]: init must be 'constant' or 'uniform', got 'gaussian'"),
    (BASE + "grid:\n  compile.weight_sharing: [no, 0]\n",
     r"x.yaml:8: grid.compile.weight_sharing\[1\]: weight_sharing must be true or false, got 0"),
    (BASE + "grid:\n  algo: [cmaes, cmaes]\n", r"gives the same run"),
    (BASE + "grid:\n  seed: [1, 2]\n", r"x.yaml:8: grid.seed: seeds are set by 'seeds:'"),
    (BASE + "grid:\n  algo: cmaes\n", r"x.yaml:8: grid.algo: an axis takes a non-empty list"),
    (BASE + "seeds: 0\n", r"x.yaml:7: seeds: seeds takes a count"),
])
def test_bad_sweep_files_are_located_errors_and_run_nothing(tmp_path, capsys, text, message):
    path = _write(tmp_path, text, "x.yaml")
    with pytest.raises(ConfigError, match=message):
        load_sweep(path)
    assert run_cli(sweep_main, [str(path), "--out", str(tmp_path / "study")]) == 2
    assert "error: " in capsys.readouterr().err
    assert not (tmp_path / "study").exists()


def test_the_local_backend_writes_one_summary_row_per_run(local_study):
    path, study = local_study
    rows = read_summary(study)
    assert [(r["case"], r["compile.sign_constraints"], r["status"]) for r in rows] == [
        ("cmaes", "True", "done"), ("cmaes", "False", "done"), ("es", "True", "done"), ("es", "False", "done")]
    sweep = load_sweep(path)
    for row, planned in zip(rows, sweep.runs, strict=True):
        run = Run(run_directory(study, planned))
        assert row["run"] == planned.key and run.checkpoint_steps() == [40, 80]
        assert float(row["final_score"]) == pytest.approx(float(run.read_log()[-1]["test/episode_score/mean"]), abs=0.01)
        assert row["steps"] == "80" and row["parameters"] == "4" and float(row["steps_per_second"]) > 0
        assert float(row["best_score"]) >= float(row["final_score"])
        assert row["score_at_0"] != "" and row["auc"] != ""
    signed, unsigned = rows[0], rows[1]
    assert float(signed["score_at_0"]) > float(unsigned["score_at_0"])  # the unsigned ±1 init does not swim at birth
    assert (study / "sweep.yaml").read_text() == path.read_text()


def test_running_a_finished_sweep_again_trains_nothing(local_study, monkeypatch):
    path, study = local_study
    before = (study / "summary.csv").read_text()
    logs = {p: p.stat().st_mtime_ns for p in study.glob("runs/*/log.csv")}

    def no_training(self, key, config, run_dir):  # noqa: ARG001 (LocalBackend.start's signature)
        raise AssertionError(f"a finished run was started again: {key}")

    monkeypatch.setattr(LocalBackend, "start", no_training)
    assert run_cli(sweep_main, [str(path), "--out", str(study)]) == 0
    assert (study / "summary.csv").read_text() == before
    assert {p: p.stat().st_mtime_ns for p in study.glob("runs/*/log.csv")} == logs


def test_a_failing_run_is_recorded_and_the_others_finish(tmp_path, capsys):
    text = BASE + """\
cases:
  - {name: good, algo: cmaes, algo_config: {population: 4, episodes: 1}}
  - {name: odd, algo: ppo, circuit: CPG, algo_config: {bptt: 7}}
""".replace("CPG", str(ROOT / "connectomes" / "swimmer_cpg.yaml"))
    study = tmp_path / "study"
    assert run_cli(sweep_main, [str(_write(tmp_path, text)), "--out", str(study)]) == 1
    good, odd = read_summary(study)
    assert good["status"] == "done" and good["final_score"] != ""
    expected = "ValueError: bptt (7) must divide the steps per environment in a segment (256 = segment / n_envs)"
    assert odd["status"] == "failed" and odd["error"] == expected
    assert "Traceback" in (study / "runs" / odd["run"] / "error.txt").read_text()
    assert "failed: odd" in capsys.readouterr().err


def test_an_interrupted_run_resumes_from_its_checkpoint(tmp_path, monkeypatch):
    text = BASE.replace("steps: 80", "steps: 160") + "cases:\n  - {algo: cmaes, algo_config: {population: 4, episodes: 1}}\n"
    sweep = load_sweep(_write(tmp_path, text))
    (planned,) = sweep.runs
    study, calls, epoch = tmp_path / "study", {"n": 0}, CMAES.train

    def interrupted(self, steps):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return epoch(self, steps)

    monkeypatch.setattr(CMAES, "train", interrupted)
    with pytest.raises(KeyboardInterrupt):
        train(planned.config, run_directory(study, planned), progress=False)
    monkeypatch.undo()
    assert Run(run_directory(study, planned)).checkpoint_steps() == [40, 80]
    write_summary(sweep, study)
    assert [r["status"] for r in read_summary(study)] == ["partial"]
    outcome = run_sweep(sweep, study, LocalBackend(1), StatusLine("t", StringIO()))
    assert (outcome.done, outcome.failed, outcome.trained) == (1, 0, 1)
    whole = train(planned.config, tmp_path / "whole", progress=False)
    assert _log(Run(run_directory(study, planned))) == _log(whole)  # CMA-ES resumes exactly


class _InterruptedAfterFirstRun(LocalBackend):
    """Ctrl-C arrives while the second run trains."""

    def wait(self, timeout):
        if getattr(self, "ended", False):
            self.running_at_interrupt = [p for p in self.processes.values() if p.is_alive()]
            raise KeyboardInterrupt
        ended = super().wait(timeout)
        self.ended = bool(ended)
        return ended


def test_ctrl_c_stops_the_runs_and_keeps_every_finished_result(tmp_path):
    text = BASE.replace("test_episodes: 2", "test_episodes: 2\n  algo_config: {population: 4}") + "grid:\n  algo: [cmaes, es]\n"
    sweep = load_sweep(_write(tmp_path, text))
    study, backend, log = tmp_path / "study", _InterruptedAfterFirstRun(1), StringIO()
    with pytest.raises(KeyboardInterrupt):
        run_sweep(sweep, study, backend, StatusLine("t", log))
    assert len(backend.running_at_interrupt) == 1 and not backend.processes
    assert all(p.exitcode is not None for p in backend.running_at_interrupt)  # stopped, not left behind
    first, second = read_summary(study)
    assert first["status"] == "done" and second["status"] in ("partial", "pending")
    assert "stopped: 1 done, 0 failed, 1 left" in log.getvalue()
    outcome = run_sweep(sweep, study, LocalBackend(2), StatusLine("t", StringIO()))
    assert (outcome.done, outcome.trained) == (2, 1)  # only the interrupted run ran again


def test_the_status_line_counts_runs_and_gives_an_eta():
    assert StatusLine.text("s", 3, 2, 1, 4, 125.0) == "s: 3 done · 2 running · 1 failed · 4 left · ETA 2m05s"
    assert StatusLine.text("s", 0, 2, 0, 9, None).endswith("ETA ?")
    log = StringIO()
    line = StatusLine("s", log)
    for eta in (30.0, 29.0):
        line.show(StatusLine.text("s", 1, 1, 0, 1, eta))
    line.show(StatusLine.text("s", 2, 0, 0, 0, 0.0), final=True)
    assert log.getvalue().splitlines() == ["s: 1 done · 1 running · 0 failed · 1 left · ETA 0m30s",
                                           "s: 2 done · 0 running · 0 failed · 0 left · ETA 0m00s"]  # a log: one line per change


def test_the_ray_backend_gives_the_same_rows_as_the_local_one(local_study, tmp_path):
    ray = pytest.importorskip("ray")
    path, study = local_study
    started = not ray.is_initialized()
    if started:
        ray.init(num_cpus=2, include_dashboard=False, configure_logging=False)
    try:
        assert run_cli(sweep_main, [str(path), "--out", str(tmp_path / "ray"), "--backend", "ray"]) == 0
    finally:
        if started:
            ray.shutdown()
    assert _without_timing(read_summary(tmp_path / "ray")) == _without_timing(read_summary(study))


def test_the_transfer_evaluation_scores_every_finished_run(tmp_path):
    pytest.importorskip("rl.transfer")
    text = BASE + """cases:
  - {name: shared, algo: cmaes, algo_config: {population: 4, episodes: 1}}
evaluate: {links: [4, 5], viscosity: [0.0, 0.1], episodes: 1}
"""
    study = tmp_path / "study"
    assert run_cli(sweep_main, [str(_write(tmp_path, text)), "--out", str(study), "--max-parallel", "1"]) == 0
    with (study / "transfer.csv").open() as f:
        cells = list(csv.DictReader(f))
    (row,) = read_summary(study)
    assert [(c["links"], c["viscosity"], c["transferable"]) for c in cells] == [
        ("4", "0.0", "True"), ("4", "0.1", "True"), ("5", "0.0", "True"), ("5", "0.1", "True")]
    assert {c["label"] for c in cells} == {"shared, seed 0"} and cells[0]["run"].endswith(row["run"])
    assert (study / "transfer.png").read_bytes()[:4] == b"\x89PNG"


def test_ray_is_optional_with_a_clear_message(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def without_ray(name, *args, **kwargs):
        if name == "ray":
            raise ImportError("no ray here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", without_ray)
    with pytest.raises(ValueError, match=r"the ray backend needs Ray: pip install '\.\[ray\]'"):
        sweep_module.RayBackend(None, 1, 1)


def test_a_run_result_is_plain_json(local_study):
    _, study = local_study
    result = json.loads(next(study.glob("runs/*/result.json")).read_text())
    assert result["status"] == "done" and result["parameters"] == 4
    assert result["wall_seconds"] >= result["cpu_seconds"] > 0  # one thread: never more CPU than wall time
