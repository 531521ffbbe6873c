"""Training runs: run directory, log, checkpoints, resume, reproducibility, bad input."""

import csv
import dataclasses
import math
import re

import numpy as np
import pytest
import torch
import yaml

from conftest import ROOT, SWIMMER
from ncap_graph import compile_circuit, load_artifact, save_artifact
from ncap_graph.plumbing import run_cli
from rl import trainer
from rl.cli import train_main
from rl.episodes import TrainingError
from rl.errors import ConfigError
from rl.policies import CircuitActor
from rl.run import CheckpointWarning, Run
from rl.trainer import RunConfig, build, planned_steps, train

TINY = {"links": 4, "time_limit": 0.3}  # 10-step episodes
TIMING = ("train/seconds", "train/steps_per_second")
CPG = ROOT / "connectomes" / "swimmer_cpg.yaml"  # stateful: a half-centre oscillator


SETTINGS = {
    "cmaes": {"population": 4, "episodes": 1, "workers": 0},
    "es": {"population": 4, "workers": 0},
    "ppo": {"n_envs": 2, "workers": 2, "segment": 20, "actor_epochs": 2, "critic_epochs": 2},  # workers: their state too
    "d4pg": {"workers": 0, "warmup_steps": 20, "batch_size": 16, "replay_size": 1000, "steps_between_updates": 10,
             "updates_per_step_block": 10, "critic_hidden": [32, 32]},
}


def _config(algo="cmaes", env=TINY, **kw):
    return RunConfig(algo=algo, circuit=str(SWIMMER), env=env, algo_config=SETTINGS[algo], steps=160, epoch_steps=40,
                     test_episodes=2, **kw)


def _log(run):
    return [{k: v for k, v in row.items() if k not in TIMING} for row in run.read_log()]


def _interrupted(config, out, monkeypatch, epochs):
    """`config` trained into `out` and interrupted (Ctrl-C) after `epochs` epochs, as they were checkpointed."""
    calls = {"n": 0}
    run_episodes = trainer.run_episodes

    def interrupted(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] > epochs:
            raise KeyboardInterrupt
        return run_episodes(*args, **kwargs)

    with monkeypatch.context() as patch, pytest.raises(KeyboardInterrupt):
        patch.setattr(trainer, "run_episodes", interrupted)
        train(config, out, progress=False)
    return Run(out)


GOOD = {"algo": {"env_steps": 40}, "policy": {"theta": torch.zeros(3)}, "log_rows": 1}  # a checkpoint's keys, in small


def _damage(path, how):
    """A checkpoint file spoiled the ways a disk, a killed save or a wrong copy spoil one."""
    if how == "truncated":
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "garbage":
        path.write_bytes(bytes(range(256)) * 4)
    else:  # a torch file, but not a checkpoint
        torch.save({"policy": GOOD["policy"]}, path)


@pytest.mark.parametrize("algo", ["cmaes", "es"])
def test_a_short_run_writes_config_log_checkpoints_and_artifact(tmp_path, algo):
    run = train(_config(algo), tmp_path / "run", progress=False)
    rows = run.read_log()
    assert [int(r["train/steps"]) for r in rows] == [40, 80, 120, 160]
    for column in ("train/steps_per_second", "test/episode_score/mean", "test/episode_score/std",
                   "test/episode_score/min", "test/episode_score/max", "train/episode_score/mean"):
        assert np.isfinite(float(rows[-1][column]))
    assert run.checkpoint_steps() == [40, 80, 120, 160]
    saved = yaml.safe_load(run.config_path.read_text())
    assert RunConfig.from_dict(saved).to_dict() == saved  # complete and declarative
    assert saved["algo_config"]["sigma"] > 0  # defaults written out
    model = load_artifact(run.path / "model.ncap")
    algo_, actor = build(RunConfig.from_dict(saved))
    state = torch.load(run.checkpoint(160), weights_only=True)
    algo_.load_state_dict(state["algo"])
    torch.testing.assert_close(actor.parameter_vector, model.module.theta)
    observations = np.random.default_rng(0).uniform(-1, 1, (3, 4 - 1 + 12 + 1)).astype(np.float32)
    reloaded = CircuitActor(model, RunConfig.from_dict(saved).env_spec)
    np.testing.assert_array_equal(algo_.act(observations), reloaded(torch.from_numpy(observations)).detach().numpy())
    algo_.close()


@pytest.mark.parametrize("model", ["circuit", "mlp"])
def test_ppo_runs_log_its_losses_and_reload_to_identical_actions(tmp_path, model):
    settings = {"n_envs": 4, "workers": 0, "segment": 64, "actor_epochs": 3, "critic_epochs": 3}
    config = RunConfig(algo="ppo", model=model, circuit=str(SWIMMER), env=TINY, steps=128, epoch_steps=64, test_episodes=1,
                       hidden=[16, 16], algo_config=settings)
    run = train(config, tmp_path / model, progress=False)
    last = run.read_log()[-1]
    assert int(last["train/steps"]) == 128
    for column in ("ppo/policy_loss", "ppo/value_loss", "ppo/kl", "test/episode_score/mean"):
        assert np.isfinite(float(last[column]))
    assert (run.path / ("model.ncap" if model == "circuit" else "model.pt")).exists()
    algo, _ = build(RunConfig.from_dict(yaml.safe_load(run.config_path.read_text())))
    observations = np.random.default_rng(1).uniform(-1, 1, (5, 16)).astype(np.float32)
    before = algo.act(observations)
    algo.load_state_dict(torch.load(run.checkpoint(128), weights_only=True)["algo"])
    after = algo.act(observations)
    again, _ = build(RunConfig.from_dict(yaml.safe_load(run.config_path.read_text())))
    again.load_state_dict(torch.load(run.checkpoint(128), weights_only=True)["algo"])
    np.testing.assert_array_equal(after, again.act(observations))
    assert not np.array_equal(before, after)  # training changed the policy
    algo.close()
    again.close()


@pytest.mark.parametrize(("algo", "model"), [("d4pg", "circuit"), ("ddpg", "mlp")])
def test_off_policy_runs_train_through_the_trainer(tmp_path, algo, model):
    settings = {"workers": 0, "warmup_steps": 20, "batch_size": 16, "replay_size": 1000, "steps_between_updates": 10,
                "updates_per_step_block": 10, "critic_hidden": [32, 32]}
    config = RunConfig(algo=algo, model=model, circuit=str(SWIMMER), env=TINY, steps=80, epoch_steps=40, test_episodes=1,
                       hidden=[16, 16], algo_config=settings)
    rows = train(config, tmp_path / algo, progress=False).read_log()
    assert [int(r["train/steps"]) for r in rows] == [40, 80]
    assert np.isfinite(float(rows[-1]["ddpg/critic_loss"])) and np.isfinite(float(rows[-1]["ddpg/q"]))
    assert config.activation == "relu"


def test_the_same_seed_gives_the_same_log_and_another_seed_does_not(tmp_path):
    first = train(_config(), tmp_path / "a", progress=False)
    second = train(_config(), tmp_path / "b", progress=False)
    other = train(_config(seed=1), tmp_path / "c", progress=False)
    assert _log(first) == _log(second)
    assert _log(first) != _log(other)


@pytest.mark.parametrize(("algo", "circuit"), [("cmaes", SWIMMER), ("es", SWIMMER), ("ppo", SWIMMER), ("d4pg", SWIMMER),
                                               ("cmaes", CPG), ("ppo", CPG)])
def test_resume_after_an_interruption_continues_the_same_run(tmp_path, monkeypatch, algo, circuit):
    """Cut between epochs of 40 steps, mid-episode (15-step episodes): the resumed log is the uninterrupted one, for a
    stateful circuit too (PPO's recurrent state in the episodes in flight comes back from the checkpoint)."""
    env = {"links": 4, "time_limit": 0.45}
    settings = {**SETTINGS[algo], "bptt": 5} if circuit == CPG and algo == "ppo" else SETTINGS[algo]
    config = dataclasses.replace(_config(algo, env), circuit=str(circuit), algo_config=settings)
    whole = train(config, tmp_path / "whole", progress=False)
    assert _interrupted(config, tmp_path / "cut", monkeypatch, 2).checkpoint_steps() == whole.checkpoint_steps()[:2]
    resumed = train(RunConfig(), tmp_path / "cut", resume=True, progress=False)
    assert _log(resumed) == _log(whole)


def test_resume_passes_over_a_truncated_newest_checkpoint_and_continues_the_same_run(tmp_path, monkeypatch):
    """Cut after three epochs whose last save was cut short: resumed from step 80, the run ends as the uninterrupted one."""
    whole = train(_config(), tmp_path / "whole", progress=False)
    cut = _interrupted(_config(), tmp_path / "cut", monkeypatch, 3)
    assert cut.checkpoint_steps() == [40, 80, 120] and len(cut.read_log()) == 3
    _damage(cut.checkpoint(120), "truncated")
    with pytest.warns(CheckpointWarning) as warned:
        resumed = train(RunConfig(), cut.path, resume=True, progress=False)
    assert len(warned) == 1
    assert re.fullmatch(rf"{cut.checkpoint(120)}: cannot read the checkpoint \(\w+\); resuming from step 80, the newest "
                        r"readable one \(the file is kept as step_120.pt.damaged\)", str(warned[0].message))
    assert _log(resumed) == _log(whole)
    assert load_artifact(resumed.path / "model.ncap").module.named_weights() == load_artifact(
        whole.path / "model.ncap").module.named_weights()
    assert resumed.checkpoint_steps() == [40, 80, 120, 160]
    for step in (120, 160):  # the damaged step written afresh, as the uninterrupted run wrote it
        torch.testing.assert_close(resumed.load_checkpoint(step)["policy"], whole.load_checkpoint(step)["policy"], rtol=0, atol=0)
    assert (cut.checkpoints / "step_120.pt.damaged").stat().st_size == whole.checkpoint(120).stat().st_size // 2


@pytest.mark.parametrize(("how", "why"), [("truncated", r"cannot read the checkpoint \((RuntimeError|OSError)\)"),
                                          ("empty", r"cannot read the checkpoint \(EOFError\)"),
                                          ("garbage", r"cannot read the checkpoint \(UnpicklingError\)"),
                                          ("foreign", r"not a checkpoint \(no 'algo', 'log_rows'\)")])
def test_a_damaged_checkpoint_is_a_located_error(tmp_path, how, why):
    run = Run(tmp_path)
    run.checkpoints.mkdir()
    torch.save(GOOD, run.checkpoint(40))
    _damage(run.checkpoint(40), how)
    with pytest.raises(ConfigError, match=f"^{run.checkpoint(40)}: {why}$"):
        run.load_checkpoint(40)


def test_the_newest_readable_checkpoint_passes_over_newer_damaged_ones_only(tmp_path):
    run = Run(tmp_path)
    run.checkpoints.mkdir()
    for step, how in [(40, "garbage"), (80, None), (120, "empty"), (160, "foreign")]:
        torch.save({**GOOD, "log_rows": step // 40}, run.checkpoint(step))
        if how:
            _damage(run.checkpoint(step), how)
    step, state, damaged = run.newest_readable_checkpoint()
    assert step == 80 and state["log_rows"] == 2
    assert [error.location.file for error in damaged] == [str(run.checkpoint(160)), str(run.checkpoint(120))]
    _damage(run.checkpoint(80), "truncated")
    with pytest.raises(ConfigError, match=r"checkpoints: no checkpoint of the run can be read \(step_40.pt: cannot read "
                                           r"the checkpoint \(UnpicklingError\); step_80.pt: .*; step_160.pt: not a checkpoint"):
        run.newest_readable_checkpoint()
    assert run.checkpoint_steps() == [40, 80, 120, 160]  # reading moves nothing


def test_cli_resume_says_which_checkpoint_it_passed_over_and_fails_cleanly_when_none_can_be_read(tmp_path, capsys):
    out = tmp_path / "cli"
    args = ["--circuit", str(SWIMMER), "--algo", "cmaes", "--links", "4", "--time-limit", "0.3", "--steps", "80",
            "--epoch-steps", "40", "--test-episodes", "1", "--set", "population=4", "--set", "episodes=1", "--set", "workers=0",
            "--no-progress"]
    assert run_cli(train_main, [*args, "--out", str(out)]) == 0
    _damage(out / "checkpoints" / "step_80.pt", "garbage")
    capsys.readouterr()
    assert run_cli(train_main, ["--resume", str(out), "--no-progress"]) == 0
    err = capsys.readouterr().err
    assert err.startswith(f"warning: {out}/checkpoints/step_80.pt: cannot read the checkpoint (UnpicklingError); "
                          "resuming from step 40, the newest readable one (the file is kept as step_80.pt.damaged)\n")
    assert f"{out}: 80 steps" in err
    for step in (40, 80):
        _damage(out / "checkpoints" / f"step_{step}.pt", "empty")
    assert run_cli(train_main, ["--resume", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {out}/checkpoints: no checkpoint of the run can be read (step_40.pt: cannot read")
    assert "Traceback" not in err and "warning" not in err
    assert Run(out).checkpoint_steps() == [40, 80]  # nothing is moved when there is nothing to resume from


def test_a_nan_stops_the_run_and_keeps_the_last_good_checkpoint(tmp_path, monkeypatch):
    original = trainer.CMAES.train
    calls = {"n": 0}

    def diverging(self, steps):
        calls["n"] += 1
        metrics = original(self, steps)
        return {**metrics, "cmaes/sigma": float("nan")} if calls["n"] == 2 else metrics

    monkeypatch.setattr(trainer.CMAES, "train", diverging)
    with pytest.raises(TrainingError, match="cmaes/sigma became NaN"):
        train(_config(), tmp_path / "run", progress=False)
    assert Run(tmp_path / "run").checkpoint_steps() == [40]
    assert len(Run(tmp_path / "run").read_log()) == 1


CLI_TRAINING = ["--circuit", str(SWIMMER), "--algo", "cmaes", "--links", "4", "--time-limit", "0.3", "--steps", "40",
                "--epoch-steps", "40", "--test-episodes", "1", "--set", "population=4", "--set", "episodes=1", "--no-progress"]


def test_cli_trains_and_bad_input_exits_2_writing_nothing(tmp_path, capsys):
    out = tmp_path / "cli"
    args = CLI_TRAINING
    assert run_cli(train_main, [*args, "--out", str(out)]) == 0
    assert "test score" in capsys.readouterr().err
    with open(out / "log.csv") as f:
        assert len(list(csv.DictReader(f))) == 1
    assert run_cli(train_main, [*args, "--out", str(out)]) == 2  # exists: refuse to overwrite
    assert "a run already exists" in capsys.readouterr().err
    bad = tmp_path / "bad"
    assert run_cli(train_main, [*args, "--set", "populaton=4", "--out", str(bad)]) == 2
    assert "did you mean 'population'?" in capsys.readouterr().err
    artifact = save_artifact(compile_circuit(SWIMMER, joints=5), tmp_path / "five.ncap")
    assert run_cli(train_main, [*args, "--circuit", str(artifact), "--out", str(bad)]) == 2
    assert "a 4-link swimmer has 3 joints" in capsys.readouterr().err
    assert run_cli(train_main, [*args[:-5], "--circuit", str(CPG), "--algo", "ddpg", "--out", str(bad)]) == 2
    assert "ddpg learns from single transitions" in capsys.readouterr().err
    assert run_cli(train_main, ["--resume", str(tmp_path / "nowhere")]) == 2
    for constant, message in (("oscillator_period=x", "--constant expects NAME=INTEGER, got 'oscillator_period=x'"),
                              ("oscilator_period=40", "did you mean 'oscillator_period'?"),
                              ("oscillator_period=1", "an oscillator period must be at least 2 steps")):
        capsys.readouterr()
        assert run_cli(train_main, [*args, "--constant", constant, "--out", str(bad)]) == 2
        assert message in capsys.readouterr().err
    assert not bad.exists() and not (tmp_path / "nowhere").exists()
    with pytest.raises(SystemExit):
        train_main(["--algo", "sac", "--out", str(bad)])
    assert not bad.exists()


def test_a_constant_given_on_the_command_line_reaches_the_circuit_and_the_config(tmp_path):
    args = CLI_TRAINING
    assert run_cli(train_main, [*args, "--constant", "oscillator_period=40", "--out", str(tmp_path / "run")]) == 0
    assert RunConfig.load(tmp_path / "run" / "config.yaml").compile == {"constants": {"oscillator_period": 40}}
    graph = load_artifact(tmp_path / "run" / "model.ncap").graph
    assert {data["period"] for _, data in graph.nodes(data=True) if data["source"] == "oscillator"} == {40}


def test_run_config_errors_are_located(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text("algo: cmaes\nenv: {links: 2}\n")
    with pytest.raises(ConfigError, match=r"run.yaml: links: links must be an integer >= 3"):
        RunConfig.load(path)
    path.write_text("algo: cmaes\nstep: 100\n")
    with pytest.raises(ConfigError, match=r"unknown run setting 'step' \(did you mean 'steps'\?\)"):
        RunConfig.load(path)
    for line, expected in [
        ("saturated_slope: 2", r"saturated_slope: saturated_slope must be <= 1, got 2"),
        ("action_std: -1", r"action_std: action_std must be > 0, got -1"),
        ("action_std: abc", r"action_std: action_std must be a number or null, got 'abc'"),
        ("learnable_std: maybe", r"learnable_std: learnable_std must be true or false or null, got 'maybe'"),
        ("seed: -3", r"seed: seed must be >= 0, got -3"),
        ("circuit: 3", r"circuit: circuit must be a string, got 3"),
        ("compile: {nonsense: 1}", r"compile.nonsense: unknown compile option 'nonsense'"),
        ("compile: {execution: sparse}", r"compile.execution: unknown compile option 'execution'"),  # training runs dense
        ("compile: {weight_sharing: maybe}", r"compile.weight_sharing: weight_sharing must be true or false, got 'maybe'"),
        ("compile: {sign_constraint: false}",
         r"compile.sign_constraint: unknown compile option 'sign_constraint' \(did you mean 'sign_constraints'\?\)"),
        ("compile: {constants: {oscillator_period: x}}",
         r"compile.constants: constants must be a mapping \(string: integer\) or null"),
    ]:
        path.write_text(f"algo: ppo\n{line}\n")
        with pytest.raises(ConfigError, match=r"run.yaml: " + expected):
            RunConfig.load(path)


def test_a_saturated_slope_reaches_the_trained_circuit():
    config = RunConfig(algo="ppo", env=TINY, saturated_slope=0.1, algo_config={"workers": 0, "n_envs": 2, "segment": 20})
    algo, policy = build(config)
    algo.close()
    assert isinstance(policy, CircuitActor) and policy.circuit.saturated_slope == 0.1


def test_tensorboard_log_holds_the_logged_columns(tmp_path):
    pytest.importorskip("tensorboard")
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    run = train(_config(tensorboard=True), tmp_path / "run", progress=False)
    events = EventAccumulator(str(run.path / "tensorboard"))
    events.Reload()
    scores = events.Scalars("test/episode_score/mean")
    assert [e.step for e in scores] == [40, 80, 120, 160]
    assert [e.value for e in scores] == pytest.approx([float(r["test/episode_score/mean"]) for r in run.read_log()])


@pytest.mark.parametrize("algo", ["cmaes", "ppo", "d4pg"])
def test_navigation_runs_log_reach_metrics_of_training_and_test_episodes(tmp_path, algo):
    config = RunConfig(algo=algo, circuit=str(SWIMMER.parent / "swimmer_navigate.yaml"), algo_config=SETTINGS[algo],
                       env={"env": "navigate", "links": 4, "time_limit": 0.3}, steps=80, epoch_steps=40, test_episodes=2)
    last = train(config, tmp_path / algo, progress=False).read_log()[-1]
    for phase in ("train", "test"):
        assert 0 <= float(last[f"{phase}/success_rate"]) <= 1
        assert float(last[f"{phase}/final_distance/mean"]) > 0
        assert float(last[f"{phase}/targets_reached/mean"]) >= 0


def test_planned_steps_follow_the_trainer_loop():
    assert planned_steps(0, 2000, 1000, 16_000) == (16_000, 1)
    assert planned_steps(0, 100_000, 32_000, 16_000) == (112_000, 4)  # the demo: 32k, 64k, 96k, then the 4k rest
    assert planned_steps(0, 80, 40, 40) == (80, 2)
    assert planned_steps(40, 80, 40, 40) == (80, 1)


def test_the_run_says_when_whole_rounds_change_its_steps_and_resume_extends_it(tmp_path, capsys):
    out = tmp_path / "run"
    args = [a if a != "40" else "30" for a in CLI_TRAINING]  # --steps 30 --epoch-steps 30: rounds of 4 x 1 x 10 steps
    assert run_cli(train_main, [*args, "--set", "workers=0", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "warning: cmaes trains in whole rounds of 40 environment steps" in err
    assert "30 steps with epochs of 30 train 40 steps in 1 epoch" in err
    assert [int(r["train/steps"]) for r in Run(out).read_log()] == [40]
    assert run_cli(train_main, ["--resume", str(out), "--steps", "80", "--no-progress"]) == 0
    assert f"{out}: 80 steps" in capsys.readouterr().err
    assert [int(r["train/steps"]) for r in Run(out).read_log()] == [40, 80]
    assert RunConfig.load(out / "config.yaml").steps == 80  # extended, and the run's config says so
    before = (out / "log.csv").read_text()
    assert run_cli(train_main, ["--resume", str(out), "--links", "5", "--no-progress"]) == 2
    assert "error: --resume continues a run as it was configured: --links cannot change it" in capsys.readouterr().err
    assert run_cli(train_main, ["--resume", str(out), "--steps", "40", "--no-progress"]) == 2
    assert "the run has trained 80 steps already; it cannot be shortened to 40" in capsys.readouterr().err
    assert (out / "log.csv").read_text() == before and RunConfig.load(out / "config.yaml").steps == 80


def test_cmaes_takes_a_diagonal_covariance_above_100_parameters_and_a_population_for_the_size_and_says_so(tmp_path, capsys):
    def built(circuit, **settings):
        config = RunConfig(circuit=str(ROOT / "connectomes" / circuit), algo="cmaes", env=TINY,
                           algo_config={"workers": 0, **settings})
        algo, _ = build(config)
        algo.close()
        return algo

    swimmer, motor, whole = built("swimmer.yaml"), built("celegans_motor.yaml"), built("celegans_cook2019.yaml")
    assert swimmer.optimizer.population_size == 8 and swimmer.announcement is None  # 4 weights: CMA-ES as usual
    assert motor.covariance == "full" and motor.optimizer.population_size == 8  # 97 parameters: CMA-ES as usual
    assert motor.announcement is None
    assert whole.covariance == "diagonal" and type(whole.optimizer).__name__ == "SepCMA"
    assert whole.optimizer.population_size == whole.rollout.population == 20
    assert whole.announcement.startswith("CMA-ES over 239 parameters with a diagonal covariance (sep-CMA-ES)")
    assert whole.announcement.endswith("and 20 candidates a generation (4 + floor(3 ln n))")
    forced = built("celegans_cook2019.yaml", covariance="full", population=8)
    assert type(forced.optimizer).__name__ == "CMA" and forced.announcement is None
    assert forced.optimizer.population_size == 8
    args = ["--circuit", str(ROOT / "connectomes" / "celegans_cook2019.yaml"), "--links", "4", "--time-limit", "0.3",
            "--steps", "40", "--epoch-steps", "40", "--test-episodes", "1", "--set", "population=2",
            "--set", "episodes=1", "--set", "workers=0", "--no-progress"]
    assert run_cli(train_main, [*args, "--out", str(tmp_path / "whole")]) == 0
    assert "cmaes: CMA-ES over 239 parameters with a diagonal covariance (sep-CMA-ES)" in capsys.readouterr().err
    assert run_cli(train_main, [*args, "--set", "covariance=sparse", "--out", str(tmp_path / "bad")]) == 2
    assert "covariance must be auto, full or diagonal, got 'sparse'" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()


def test_ppo_suggests_fewer_larger_steps_for_a_large_stateful_actor_only():
    def built(circuit, **settings):
        config = RunConfig(circuit=str(ROOT / "connectomes" / circuit), algo="ppo", env=TINY,
                           algo_config={"workers": 0, "critic_process": False, "n_envs": 2, "segment": 64, **settings})
        return build(config)[0]

    def announced(circuit, **settings):
        algo = built(circuit, **settings)
        algo.close()
        return algo.announcement

    whole = announced("celegans_cook2019.yaml")
    assert re.match(r"each of up to 80 epochs a segment backpropagates through 2\d\d leaky neurons over 10 substeps", whole)
    assert "--set actor_epochs=10 --set actor_lr=0.0024 (docs/whole-worm.md" in whole
    suggested = built("celegans_cook2019.yaml", actor_epochs=10, actor_lr=2.4e-3)
    assert suggested.announcement is None  # a choice made: nothing to suggest
    before = suggested.actor.mean.circuit.theta.detach().clone()
    metrics = suggested.train(suggested.steps_per_round)  # one segment: BPTT through the whole connectome's CSR layers
    suggested.close()
    assert "sparse" in suggested.actor.mean.circuit.execution and math.isfinite(metrics["ppo/policy_loss"])
    assert not torch.equal(suggested.actor.mean.circuit.theta.detach(), before)
    assert announced("swimmer_cpg.yaml") is None  # stateful, but small: tonic's epochs as documented
    assert announced("swimmer.yaml") is None  # memoryless
