"""DDPG and D4PG learn from the swimmer reproducibly, resume exactly, and their return targets are what they claim."""

import io
import math
from collections.abc import Callable, Iterator

import numpy as np
import pytest
import torch
from torch import nn

from conftest import SWIMMER
from rl.algos.ddpg import D4PG, DDPG, D4PGConfig, DDPGConfig, categorical_projection
from rl.algos.replay import n_step_transition
from rl.envs import EnvSpec
from rl.networks import MeanMLP
from rl.policies import CircuitActor, load_circuit_model

SPEC = EnvSpec(links=4, time_limit=0.3)  # 10 steps per episode: n-step windows cross episode ends all the time
SMALL = {"workers": 0, "warmup_steps": 20, "batch_size": 16, "replay_size": 1000, "steps_between_updates": 10,
         "updates_per_step_block": 10, "critic_hidden": [32, 32]}
CONFIGS = {DDPG: DDPGConfig, D4PG: D4PGConfig}
METRICS = ("ddpg/actor_loss", "ddpg/critic_loss", "ddpg/q", "train/episode_score/mean", "train/episode_length/mean",
           "train/episodes")

Make = Callable[..., DDPG]


@pytest.fixture
def make() -> Iterator[Make]:
    """Build seeded learners on SPEC with an MLP actor (unless given one) and small settings; all are closed after."""
    made: list[DDPG] = []

    def build(cls: type[DDPG] = DDPG, seed: int = 0, actor: nn.Module | None = None, **config: object) -> DDPG:
        torch.manual_seed(seed)
        actor = actor or MeanMLP(SPEC.obs_size, SPEC.action_size, (32, 32))
        algo = cls(actor, SPEC, CONFIGS[cls](**{**SMALL, **config}), seed=seed)
        made.append(algo)
        return algo

    yield build
    for algo in made:
        algo.close()


def _tensors(algo: DDPG) -> list[torch.Tensor]:
    """Every learnt number: online and target weights, normalisers and the replay's contents."""
    nets = (algo.actor, algo.critic, algo.target_actor, algo.target_critic)
    return [*(t for net in nets for t in net.state_dict().values()), *algo.replay.state_dict().values()]


def _assert_same(first: DDPG, second: DDPG) -> None:
    for a, b in zip(_tensors(first), _tensors(second), strict=True):
        assert torch.equal(torch.as_tensor(a), torch.as_tensor(b))


def test_categorical_projection_matches_a_hand_computation():
    support = torch.tensor([-1.0, 0.0, 1.0])
    probs = torch.tensor([[0.2, 0.5, 0.3]]).expand(4, 3)
    returns = torch.tensor([0.5, 2.0, -0.25, -0.5])
    discounts = torch.tensor([0.5, 1.0, 0.0, 1.0])
    expected = torch.tensor([
        [0.0, 0.2 + 0.5 * 0.5, 0.5 * 0.5 + 0.3],  # atoms land on 0, 0.5, 1: the middle one splits evenly
        [0.0, 0.0, 1.0],  # all of it beyond the upper edge: onto the edge
        [0.25, 0.75, 0.0],  # a termination: one atom at -0.25
        [0.2 + 0.5 * 0.5, 0.5 * 0.5 + 0.3 * 0.5, 0.3 * 0.5],  # -1.5 clipped onto the lower edge, -0.5 and 0.5 split
    ])
    projected = categorical_projection(probs, returns, discounts, support)
    torch.testing.assert_close(projected, expected)
    torch.testing.assert_close(projected.sum(-1), torch.ones(4))


def test_n_step_transitions_match_a_hand_computation():
    gamma, n = 0.5, 3
    # Two environments over six steps, rewards 1..6: env 0 hits a time limit at step 2, env 1 terminates at step 3.
    rewards = torch.arange(1.0, 7.0)[:, None].expand(6, 2)
    next_observations = (torch.arange(6.0)[:, None] + torch.tensor([0.0, 10.0]))[..., None]  # step + 10 * env
    resets = torch.zeros(6, 2, dtype=torch.bool)
    resets[2, 0] = resets[3, 1] = True
    terminations = torch.zeros(6, 2, dtype=torch.bool)
    terminations[3, 1] = True
    expected = {  # start: (returns, bootstrap observations, discounts) per env
        0: ([1 + 0.5 * 2 + 0.25 * 3] * 2, [2.0, 12.0], [0.125, 0.125]),
        1: ([2 + 0.5 * 3, 2 + 0.5 * 3 + 0.25 * 4], [2.0, 13.0], [0.25, 0.0]),  # env 0 stops at its time limit
        2: ([3.0, 3 + 0.5 * 4], [2.0, 13.0], [0.5, 0.0]),  # time limit: bootstrapped; termination: not
        3: ([4 + 0.5 * 5 + 0.25 * 6, 4.0], [5.0, 13.0], [0.125, 0.0]),  # env 0's next episode, env 1's last step
    }
    for start, (returns, observations, discounts) in expected.items():
        window = slice(start, start + n)
        got = n_step_transition(rewards[window], next_observations[window], resets[window], terminations[window], gamma)
        torch.testing.assert_close(got[0], torch.tensor(returns))
        torch.testing.assert_close(got[1], torch.tensor(observations)[:, None])
        torch.testing.assert_close(got[2], torch.tensor(discounts))


@pytest.mark.parametrize("cls", [DDPG, D4PG])
def test_train_reports_finite_metrics_and_counts_every_step(make: Make, cls: type[DDPG]):
    algo = make(cls, n_envs=2)
    calls = 0
    step = algo.env.step

    def counting_step(actions: np.ndarray):
        nonlocal calls
        calls += 1
        assert np.abs(actions).max() <= 1.0
        return step(actions)

    algo.env.step = counting_step
    assert algo.train(10) == {}  # warm-up: no learning, no episode finished yet
    metrics = algo.train(290)
    assert algo.env_steps == 2 * calls == 300
    for key in METRICS:
        assert math.isfinite(metrics[key]), key
    assert metrics["train/episode_length/mean"] == SPEC.max_steps
    assert algo.blocks == (300 - 20) // 10 + 1
    assert algo.replay.size == 300 - 2 * (algo.config.n_step - 1)  # the newest windows are not complete yet
    assert algo.critic.normalizer.count.item() == 300  # it saw every observation acted on
    assert algo.config.distributional == (cls is D4PG) and algo.config.n_step == (5 if cls is D4PG else 1)


def test_same_seed_same_run_other_seed_other_run(make: Make):
    first, second, other = make(D4PG, 0), make(D4PG, 0), make(D4PG, 1)
    results = [algo.train(150) for algo in (first, second, other)]
    assert results[0] == results[1]
    _assert_same(first, second)
    assert results[0] != results[2]


@pytest.mark.parametrize("cls", [DDPG, D4PG])
def test_checkpoint_restores_actions_and_resumes_the_same_run(make: Make, cls: type[DDPG]):
    original = make(cls, 0)
    original.train(155)  # mid-episode and between update blocks
    buffer = io.BytesIO()
    torch.save(original.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer, weights_only=True)

    resumed = make(cls, seed=7)  # other weights, noise and replay: everything must come from the checkpoint
    resumed.load_state_dict(state)
    assert resumed.env_steps == 155
    np.testing.assert_array_equal(resumed.act(original.observations), original.act(original.observations))
    np.testing.assert_array_equal(resumed.observations, original.observations)  # the episodes in flight, restored
    assert len(resumed.window) == len(original.window) > 0
    assert resumed.train(100) == original.train(100)
    _assert_same(resumed, original)
    assert resumed.env_steps == original.env_steps == 255


def test_a_circuit_actor_learns_and_its_target_follows(make: Make):
    actor = CircuitActor(load_circuit_model(SWIMMER, SPEC), SPEC)
    initial = actor.parameter_vector.detach().clone()
    algo = make(D4PG, actor=actor)
    metrics = algo.train(100)
    for key in METRICS:
        assert math.isfinite(metrics[key]), key
    theta, target_theta = actor.parameter_vector.detach(), algo.target_actor.parameter_vector
    assert not torch.equal(theta, initial) and not torch.equal(target_theta, initial)
    assert (target_theta - initial).abs().sum() < (theta - initial).abs().sum()  # Polyak: the target lags
    assert np.isfinite(algo.act(algo.observations)).all()


def test_warmup_must_leave_a_transition_to_learn_from():
    with pytest.raises(ValueError, match="warmup_steps"):
        D4PG(MeanMLP(SPEC.obs_size, SPEC.action_size), SPEC, D4PGConfig(**{**SMALL, "warmup_steps": 4}), seed=0)
