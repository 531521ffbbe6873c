"""Every algorithm setting is checked where it is made: a wrong type or a value out of range is a located error."""

import dataclasses
import math

import pytest

from ncap_graph.plumbing import run_cli
from rl.algos.ddpg import D4PGConfig, DDPGConfig
from rl.algos.evolution import CMAESConfig, ESConfig
from rl.algos.ppo import PPOConfig
from rl.algos.settings import SettingError
from rl.cli import train_main
from rl.errors import ConfigError
from rl.trainer import RunConfig

CONFIGS = (CMAESConfig, ESConfig, PPOConfig, DDPGConfig, D4PGConfig)
OUT_OF_RANGE = {  # a value just outside each bounded setting's range
    CMAESConfig: {"population": 1, "episodes": 0, "sigma": 0.0, "bound": 0.0, "workers": -1},
    ESConfig: {"population": 0, "episodes": 0, "sigma": 0.0, "learning_rate": 0.0, "l2": -1e-9, "workers": -1},
    PPOConfig: {"n_envs": 0, "workers": -1, "segment": 0, "gamma": 1.01, "gae_lambda": -0.1, "clip_ratio": 0.0,
                "actor_epochs": 0, "critic_epochs": 0, "actor_lr": 0.0, "critic_lr": -1.0, "max_grad_norm": 0.0,
                "update_threads": 0, "bptt": 0},
    DDPGConfig: {"n_envs": 0, "replay_size": 0, "batch_size": 0, "steps_between_updates": 0, "warmup_steps": -1,
                 "actor_lr": 0.0, "tau": 1.5, "exploration_std": -0.1, "gamma": 2.0, "critic_hidden": [256, 0],
                 "atoms": 1, "n_step": 0},
}


@pytest.mark.parametrize("config", CONFIGS, ids=lambda c: c.__name__)
def test_the_defaults_pass_and_every_setting_of_the_wrong_type_is_named(config):
    defaults = config()
    for field in dataclasses.fields(config):
        wrong = 3 if isinstance(getattr(defaults, field.name), str) else "abc"
        with pytest.raises(SettingError, match=f"^{field.name}: must be ") as error:
            config(**{field.name: wrong})
        assert error.value.name == field.name


@pytest.mark.parametrize("config", CONFIGS, ids=lambda c: c.__name__)
def test_every_bounded_setting_just_outside_its_range_is_named(config):
    for name, value in OUT_OF_RANGE[DDPGConfig if config is D4PGConfig else config].items():
        with pytest.raises(SettingError, match=f"^{name}: must be ") as error:
            config(**{name: value})
        assert error.value.name == name
    floats = [f.name for f in dataclasses.fields(config) if isinstance(getattr(config(), f.name), float)]
    for name in floats:
        if name in OUT_OF_RANGE[DDPGConfig if config is D4PGConfig else config]:
            with pytest.raises(SettingError, match=f"^{name}: "):  # NaN is in no range
                config(**{name: math.nan})


def test_cross_setting_checks_and_values_that_are_in_range():
    with pytest.raises(SettingError, match="population: must be even"):
        ESConfig(population=3)
    with pytest.raises(SettingError, match=r"segment: must be a multiple of n_envs \(16\), got 100"):
        PPOConfig(segment=100)
    with pytest.raises(SettingError, match="v_min: must be below v_max"):
        D4PGConfig(v_min=10.0, v_max=10.0)
    assert PPOConfig(gamma=1, target_kl=-1.0, workers=None, max_grad_norm=None).gamma == 1  # an int for a float
    assert PPOConfig(target_kl=math.inf).target_kl == math.inf


def test_a_run_config_locates_the_setting_and_the_cli_exits_without_a_traceback(tmp_path, capsys):
    with pytest.raises(ConfigError, match=r"algo_config\.population: cmaes population must be >= 2, got 1"):
        RunConfig(algo="cmaes", algo_config={"population": 1})
    assert run_cli(train_main, ["--algo", "ppo", "--set", "gamma=abc", "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert "algo_config.gamma: ppo gamma must be a number, got 'abc'" in err and "Traceback" not in err
    assert not (tmp_path / "run").exists()
