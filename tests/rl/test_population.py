"""PopulationRollout: scores do not depend on how the population is sharded across worker processes."""

import dataclasses

import numpy as np
import pytest
import torch

from conftest import SWIMMER
from rl.algos.population import PopulationRollout
from rl.envs import EnvSpec
from rl.policies import CircuitActor, load_circuit_model

SHORT = EnvSpec(links=4, time_limit=0.6)  # 20-step episodes


@pytest.fixture(scope="module", params=["swimmer.yaml", "swimmer_cpg.yaml"])
def actor(request):
    """The swimmer, and the swimmer with a half-centre oscillator (stateful: each episode must start at rest)."""
    return CircuitActor(load_circuit_model(SWIMMER.parent / request.param, SHORT), SHORT)


def _scores(actor, workers, thetas, rounds_skipped=0):
    rollout = PopulationRollout(actor, SHORT, population=len(thetas), episodes=2, seed=5, workers=workers,
                                device=torch.device("cpu"))
    try:
        rollout.fast_forward(rounds_skipped)
        first, second = rollout.scores(thetas), rollout.scores(thetas)
        return first, second, rollout.env_steps
    finally:
        rollout.close()


def test_sharded_workers_give_the_in_process_scores_bit_for_bit(actor):
    size = len(actor.parameter_vector)
    thetas = actor.parameter_vector.detach().numpy() + 0.2 * np.random.default_rng(0).standard_normal((5, size))
    local = _scores(actor, 0, thetas)
    sharded = _scores(actor, 2, thetas)  # 3 + 2 members: uneven shards
    np.testing.assert_array_equal(local[0], sharded[0])
    np.testing.assert_array_equal(local[1], sharded[1])
    assert not np.array_equal(local[0], local[1])  # the second round plays new initial states
    assert local[2] == sharded[2] == 2 * 5 * 2 * SHORT.max_steps  # every step of every episode counted


def test_fast_forward_replays_the_episode_stream(actor):
    thetas = np.repeat(actor.parameter_vector.detach().numpy()[None], 3, axis=0)
    _, second, _ = _scores(actor, 0, thetas)
    skipped, _, _ = _scores(actor, 2, thetas, rounds_skipped=1)
    np.testing.assert_array_equal(second, skipped)


def test_a_failing_worker_is_reported_not_hung(actor):
    broken = dataclasses.replace(SHORT)
    object.__setattr__(broken, "links", 2)  # slips past validation; only the workers build environments
    with pytest.raises(RuntimeError, match="population worker failed"):
        PopulationRollout(actor, broken, population=2, episodes=1, seed=0, workers=2, device=torch.device("cpu"))


def test_common_episodes_give_every_member_the_same_episodes(actor):
    thetas = np.repeat(actor.parameter_vector.detach().numpy()[None], 3, axis=0)
    for workers in (0, 2):
        rollout = PopulationRollout(actor, SHORT, population=3, episodes=2, seed=5, workers=workers,
                                    device=torch.device("cpu"), common_episodes=True)
        try:
            shared = rollout.scores(thetas)
        finally:
            rollout.close()
        assert shared[0] == shared[1] == shared[2]  # the same weights on the same episodes
    independent, _, _ = _scores(actor, 0, thetas)
    assert len(set(independent.tolist())) == 3  # without: each member its own initial states
    assert independent[0] == shared[0]  # member 0's episodes are the same either way


def test_a_stateful_members_score_is_its_own_episode_from_rest(actor):
    """Member scores equal each member evaluated alone from a fresh circuit: no state leaks between rounds or members."""
    size = len(actor.parameter_vector)
    thetas = actor.parameter_vector.detach().numpy() + 0.3 * np.random.default_rng(1).standard_normal((3, size))
    rollout = PopulationRollout(actor, SHORT, population=3, episodes=1, seed=5, workers=0, device=torch.device("cpu"),
                                common_episodes=True)
    try:
        rollout.scores(thetas[::-1].copy())  # another round first: its final states must not carry over
        together = rollout.scores(thetas)
    finally:
        rollout.close()
    for theta, score in zip(thetas, together, strict=True):
        alone = CircuitActor(load_circuit_model(SWIMMER.parent / actor.compiled.circuit.file, SHORT), SHORT)
        with torch.no_grad():
            alone.parameter_vector.copy_(torch.as_tensor(theta))
        rerun = PopulationRollout(alone, SHORT, population=1, episodes=1, seed=5, workers=0, device=torch.device("cpu"))
        try:
            rerun.fast_forward(1)
            assert rerun.scores(theta[None])[0] == pytest.approx(score, rel=1e-6)
        finally:
            rerun.close()
