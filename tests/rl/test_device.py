"""Device selection: CPU by default and exactly as before, CUDA only where there is one, checkpoints readable anywhere."""

import dataclasses

import numpy as np
import pytest
import torch
import yaml

from conftest import SWIMMER
from ncap_graph.plumbing import run_cli
from rl.cli import train_main
from rl.errors import ConfigError
from rl.run import Run
from rl.trainer import RunConfig, build, train

TINY = {"links": 4, "time_limit": 0.3}  # 10-step episodes
TIMING = ("train/seconds", "train/steps_per_second")
SETTINGS = {  # a few gradient steps or generations each
    "cmaes": {"population": 4, "episodes": 1, "workers": 0},
    "es": {"population": 4, "workers": 0},
    "ppo": {"n_envs": 2, "workers": 0, "segment": 20, "actor_epochs": 2, "critic_epochs": 2},
    "ddpg": {"workers": 0, "warmup_steps": 10, "batch_size": 8, "replay_size": 100, "steps_between_updates": 10,
             "updates_per_step_block": 2, "critic_hidden": [8]},
    "d4pg": {"workers": 0, "warmup_steps": 10, "batch_size": 8, "replay_size": 100, "steps_between_updates": 10,
             "updates_per_step_block": 2, "critic_hidden": [8], "atoms": 11},
}
CASES = [("cmaes", "circuit"), ("es", "circuit"), ("ppo", "circuit"), ("ppo", "mlp"), ("ddpg", "mlp"), ("d4pg", "circuit")]
NO_CUDA = pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has a CUDA device")


def _config(algo, model, **kw):
    return RunConfig(algo=algo, model=model, circuit=str(SWIMMER), env=TINY, algo_config=SETTINGS[algo], steps=40,
                     epoch_steps=20, test_episodes=1, hidden=[8], **kw)


def _tensors(algo):
    """Every tensor the algorithm learns with: its networks' parameters and buffers, optimiser state, replay, support."""
    modules = [getattr(algo, name) for name in ("actor", "critic", "target_actor", "target_critic") if hasattr(algo, name)]
    tensors = [t for m in modules for t in (*m.parameters(), *m.buffers())]
    optimizers = [getattr(algo, name) for name in ("actor_optimizer", "critic_optimizer") if hasattr(algo, name)]
    tensors += [v for o in optimizers for s in o.state.values() for k, v in s.items() if k != "step"]  # Adam's step: CPU
    if hasattr(algo, "replay"):
        tensors += [algo.replay.rows, algo.support]
    return tensors


def _leaves(state):
    """The tensors of a (nested) checkpoint."""
    if isinstance(state, dict):
        return [t for value in state.values() for t in _leaves(value)]
    return [state] if isinstance(state, torch.Tensor) else []


def _log(run):
    return [{k: v for k, v in row.items() if k not in TIMING} for row in run.read_log()]


def test_the_device_defaults_to_cpu_and_is_written_to_the_run_config(tmp_path):
    run = train(_config("cmaes", "circuit"), tmp_path / "run", progress=False)
    assert yaml.safe_load(run.config_path.read_text())["device"] == "cpu"


def test_cli_device_cpu_trains_exactly_as_without_the_flag(tmp_path):
    args = ["--circuit", str(SWIMMER), "--algo", "ppo", "--model", "mlp", "--hidden", "8", "--links", "4",
            "--time-limit", "0.3", "--steps", "40", "--epoch-steps", "20", "--test-episodes", "1", "--no-progress",
            *(f"--set={k}={v}" for k, v in SETTINGS["ppo"].items())]
    assert run_cli(train_main, [*args, "--out", str(tmp_path / "default")]) == 0
    assert run_cli(train_main, [*args, "--device", "cpu", "--out", str(tmp_path / "cpu")]) == 0
    default, cpu = Run(tmp_path / "default"), Run(tmp_path / "cpu")
    assert _log(default) == _log(cpu) and len(_log(cpu)) == 2
    assert (tmp_path / "default" / "config.yaml").read_text() == (tmp_path / "cpu" / "config.yaml").read_text()


@NO_CUDA
@pytest.mark.parametrize("device", ["cuda", "cuda:0"])
def test_cli_asking_for_cuda_without_one_exits_2_writing_nothing(tmp_path, capsys, device):
    out = tmp_path / "run"
    args = ["--circuit", str(SWIMMER), "--links", "4", "--steps", "40", "--no-progress", "--device", device, "--out", str(out)]
    assert run_cli(train_main, args) == 2
    err = capsys.readouterr().err
    assert "device: CUDA was requested but no CUDA device is available" in err
    assert "use --device cpu" in err
    assert not out.exists()


@pytest.mark.parametrize("device", ["gpu", "cuda:", "cuda:x", "CPU", "cpu:0", ""])
def test_an_unknown_device_is_a_located_error(device):
    with pytest.raises(ConfigError, match=r"device: unknown device .*expected cpu, cuda or cuda:N"):
        RunConfig(device=device)


def test_cuda_device_syntax_is_accepted_where_cuda_is_available(monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)  # only the config is checked: nothing is built
    for device in ("cuda", "cuda:0", "cuda:3"):
        assert RunConfig(device=device).to_dict()["device"] == device


@pytest.mark.parametrize(("algo", "model"), CASES)
def test_algorithms_keep_their_networks_on_the_given_device(algo, model):
    config = _config(algo, model)
    learner, policy = build(config)
    try:
        learner.train(20)  # optimiser state and replay rows exist once it has learnt
        assert learner.device == torch.device("cpu")
        assert {t.device for t in [*_tensors(learner), *policy.parameters()]} == {torch.device("cpu")}
        if hasattr(learner, "generator"):
            assert learner.generator.device == torch.device("cpu")
        assert isinstance(learner.act(np.zeros((2, config.env_spec.obs_size), np.float32)), np.ndarray)
    finally:
        learner.close()


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
@pytest.mark.parametrize(("algo", "model"), CASES)
def test_a_cuda_run_learns_on_the_gpu_and_its_checkpoints_load_on_the_cpu(tmp_path, algo, model):
    run = train(_config(algo, model, device="cuda"), tmp_path / "run", progress=False)
    cuda = RunConfig.load(run.config_path)
    learner, _ = build(cuda)
    state = run.load_checkpoint(run.checkpoint_steps()[-1])
    assert {t.device.type for t in _leaves(state)} == {"cpu"}
    learner.load_state_dict(state["algo"])
    assert {t.device.type for t in _tensors(learner)} <= {"cuda"}
    on_cpu, _ = build(dataclasses.replace(cuda, device="cpu"))
    on_cpu.load_state_dict(run.load_checkpoint(run.checkpoint_steps()[-1])["algo"])
    observations = np.random.default_rng(0).uniform(-1, 1, (3, cuda.env_spec.obs_size)).astype(np.float32)
    np.testing.assert_allclose(learner.act(observations), on_cpu.act(observations), atol=1e-5)
    learner.close()
    on_cpu.close()
