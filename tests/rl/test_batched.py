"""The batched MuJoCo backend is dm_control, bit for bit: initial states, every step's observations and rewards,
episode ends, resets and per-episode draws, the navigate task's reaches, a circuit's returns, checkpoints."""

import dataclasses

import mujoco
import numpy as np
import pytest
import torch
from dm_control.rl import control
from dm_control.utils import rewards

from conftest import SWIMMER
from rl.envs import EnvSpec, StepResult, VectorEnv
from rl.envs.batched import SwimmerBatch
from rl.episodes import run_episodes
from rl.errors import ConfigError
from rl.policies import CircuitActor, load_circuit_model

SPECS = {  # 30-step episodes unless the episode length is the point; the runs below cross into new episodes
    "swim, 4 links": EnvSpec(links=4, time_limit=0.9),
    "swim, 14 links": EnvSpec(links=14, time_limit=0.9),
    "swim, viscous and light": EnvSpec(links=6, viscosity=0.1, density=1000.0, time_limit=0.9),
    "swim, fluid drawn per episode": EnvSpec(links=5, time_limit=0.9,
                                             randomize={"viscosity": [0.0, 0.2], "density": [500.0, 4000.0]}),
    "navigate, dm_control's reward": EnvSpec(env="navigate", links=6, time_limit=0.9),
    "navigate, progress over a target sequence": EnvSpec(env="navigate", links=8, time_limit=0.9, targets="sequence",
                                                         reward="progress", randomize={"viscosity": [0.0, 0.1]}),
}


def _on(spec: EnvSpec, backend: str) -> EnvSpec:
    return dataclasses.replace(spec, backend=backend)


def _steps(spec: EnvSpec, actions: np.ndarray, seed: int = 3, state: dict | None = None) -> tuple[np.ndarray, list[StepResult]]:
    """First observations and each step's results; with `state`, continued from it instead of reset."""
    with VectorEnv(spec, actions.shape[1], seed=seed, workers=0) as env:
        first = env.reset() if state is None else env.load_state(state)
        return first, [env.step(a) for a in actions]


def _assert_same(ours: tuple[np.ndarray, list[StepResult]], theirs: tuple[np.ndarray, list[StepResult]]) -> None:
    np.testing.assert_array_equal(ours[0], theirs[0], err_msg="first observations")
    for t, (mine, reference) in enumerate(zip(ours[1], theirs[1], strict=True)):
        for name in StepResult.__dataclass_fields__:
            np.testing.assert_array_equal(getattr(mine, name), getattr(reference, name), err_msg=f"step {t}: {name}")


@pytest.mark.parametrize("spec", SPECS.values(), ids=SPECS.keys())
def test_every_step_matches_dm_control_bit_for_bit(spec):
    actions = np.random.default_rng(0).uniform(-1.2, 1.2, (75, 3, spec.action_size))  # 2.5 episodes, some clipped
    ours, theirs = _steps(_on(spec, "mujoco"), actions), _steps(_on(spec, "dm_control"), actions)
    _assert_same(ours, theirs)
    assert sum(r.resets.sum() for r in ours[1]) == 6  # two episodes ended in each environment
    assert len({float(r) for result in ours[1] for r in result.rewards}) > 10  # the rewards vary: not a vacuous match


def test_the_default_spec_is_batched_and_a_whole_episode_matches():
    spec = EnvSpec(links=6)
    assert spec.backend == "mujoco"
    t = np.arange(spec.max_steps)[:, None, None]
    wave = np.sin(2 * np.pi * t / 30 - np.arange(spec.action_size) * 2 * np.pi / spec.action_size) * [[1.0], [0.5]]
    ours, theirs = _steps(spec, wave), _steps(_on(spec, "dm_control"), wave)
    _assert_same(ours, theirs)
    assert ours[1][-1].resets.all() and ours[1][-1].episode_scores.min() > 100  # it swam a whole episode


def _near_target(spec: EnvSpec, seed: int) -> dict:
    """A state in which each environment's target sits within its radius of the nose, so that reaches happen."""
    with VectorEnv(_on(spec, "dm_control"), 2, seed=seed, workers=0) as env:
        env.reset()
        state = env.state()
    for k, entry in enumerate(state["envs"]):
        batch = SwimmerBatch(spec, [seed + k])
        batch.load_state(0, entry["env"])
        nose, target = batch.sensors[0, :2], batch.models[0].geom("target").id
        entry["env"]["geom_pos"][target, :2] = torch.from_numpy(nose + np.array([0.0, 0.03 * (k + 1)]))
    return state


@pytest.mark.parametrize("targets", ["single", "sequence"])
def test_reaches_replacements_and_metrics_match(targets):
    spec = EnvSpec(env="navigate", links=5, time_limit=0.9, targets=targets, reward="progress")
    actions = np.random.default_rng(2).uniform(-1, 1, (40, 2, spec.action_size))
    state = _near_target(spec, seed=8)
    ours = _steps(_on(spec, "mujoco"), actions, state=state)
    theirs = _steps(_on(spec, "dm_control"), actions, state=state)
    _assert_same(ours, theirs)
    ended = ours[1][spec.max_steps - 1]
    assert ended.resets.all() and (ended.episode_metrics[:, 0] >= 1).all()  # every environment reached a target


@pytest.mark.parametrize(("saved_on", "continued_on"), [("dm_control", "mujoco"), ("mujoco", "dm_control")])
def test_a_checkpoint_continues_on_the_other_backend(saved_on, continued_on):
    spec = SPECS["navigate, progress over a target sequence"]
    actions = np.random.default_rng(4).uniform(-1, 1, (50, 3, spec.action_size))
    with VectorEnv(_on(spec, saved_on), 3, seed=6, workers=0) as env:
        env.reset()
        for a in actions[:13]:
            env.step(a)
        state = env.state()
    expected = _steps(_on(spec, saved_on), actions[13:], seed=0, state=state)
    _assert_same(_steps(_on(spec, continued_on), actions[13:], seed=0, state=state), expected)


def test_a_circuit_scores_the_same_on_both_backends():
    """The issue asks for returns within 0.1%; they are equal."""
    spec = EnvSpec(links=6, time_limit=6.0, randomize={"viscosity": [0.0, 0.1]})
    actor = CircuitActor(load_circuit_model(SWIMMER, spec), spec)

    def act(observations: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return actor(torch.from_numpy(observations)).numpy()

    ours, theirs = (run_episodes(act, _on(spec, backend), episodes=3, seed=1).scores for backend in ("mujoco", "dm_control"))
    np.testing.assert_array_equal(ours, theirs)
    assert ours.min() > 20  # the circuit swims: 200 steps, most of them rewarded


def test_a_diverged_state_stops_the_run_as_dm_control_does():
    batch = SwimmerBatch(EnvSpec(links=4), [0, 1])
    batch.reset([0, 1])
    batch.datas[1].warning[int(mujoco.mjtWarning.mjWARN_BADQACC)].number = 1  # what MuJoCo records on a blow-up
    with pytest.raises(control.PhysicsError, match="swimmer 1: MuJoCo warned mjWARN_BADQACC"):
        batch.step(np.zeros((2, 3)))


def test_an_unknown_backend_is_named():
    with pytest.raises(ConfigError, match="backend: unknown physics backend 'mjx'"):
        EnvSpec.from_dict({"backend": "mjx"}, where="run.yaml")


def test_the_swim_reward_is_dm_controls_tolerance_at_every_speed():
    """At, above and below the reward's speed, at rest and backwards, and at speeds of every rounding in between."""
    spec = EnvSpec(links=4)
    speed = spec.desired_speed
    forward = np.concatenate([[speed, np.nextafter(speed, 0), np.nextafter(speed, 1), 2 * speed, 0.0, -0.0, -speed,
                               1e-300, -1e-300], np.random.default_rng(0).uniform(-2 * speed, 3 * speed, 500)])
    batch = SwimmerBatch(spec, [0] * len(forward))
    batch.sensors[:, batch._forward] = -forward  # the head velocimeter's y: minus the forward speed
    expected = [rewards.tolerance(f, bounds=(speed, float("inf")), margin=speed, sigmoid="linear", value_at_margin=0)
                for f in forward]
    np.testing.assert_array_equal(batch._swim_reward(), expected)
