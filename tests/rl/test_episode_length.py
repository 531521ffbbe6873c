"""Another episode length (`ncap-play --time-limit`): step s of an episode is step s whatever its length.

The time feature is the share of the episode played, so an actor must decode it with the length of the episode
it acts in; with the same seed and weights a shorter episode is then exactly (bit for bit, actions and rewards)
the start of a longer one. Each check also shows that an actor left at its training length breaks that, so the
check can fail.
"""

from collections.abc import Callable

import numpy as np
import pytest
import torch
import yaml

from conftest import ROOT, SWIMMER
from rl.algos.base import deterministic_actions
from rl.checkpoints import load_policy
from rl.envs import EnvSpec, VectorEnv, retime, time_feature
from rl.policies import CircuitActor, load_circuit_model
from rl.trainer import RunConfig

CPG = ROOT / "connectomes" / "swimmer_cpg.yaml"
TRAINED = EnvSpec(links=4, time_limit=0.15)  # 5 steps: shorter than both played episodes
SHORT, LONG = EnvSpec(links=4, time_limit=0.3), EnvSpec(links=4, time_limit=0.6)  # 10 and 20 steps
FAST_CLOCK = {"constants": {"oscillator_period": 4}}  # misdecoded steps show within a few steps
SEED = 7

Act = Callable[[np.ndarray], np.ndarray]


def episode(act: Act, spec: EnvSpec, seed: int = SEED) -> tuple[np.ndarray, np.ndarray]:
    """(actions (steps, joints), rewards (steps,)) of one seeded episode of `spec`."""
    with VectorEnv(spec, 1, seed=seed, workers=0) as env:
        observations, actions, rewards = env.reset(), [], []
        for _ in range(spec.max_steps):
            actions.append(act(observations)[0])
            result = env.step(actions[-1][None])
            rewards.append(result.rewards[0])
            observations = result.observations
    return np.stack(actions), np.array(rewards)


def is_start_of(short: tuple[np.ndarray, np.ndarray], long: tuple[np.ndarray, np.ndarray]) -> bool:
    """Whether the short episode is bit for bit the first steps of the long one."""
    steps = len(short[0])
    return all(np.array_equal(a, b[:steps]) for a, b in zip(short, long, strict=True))


def torch_act(actor: CircuitActor) -> Act:
    return lambda observations: deterministic_actions(actor, observations, "cpu")


def population_act(actor: CircuitActor) -> Act:
    """The actor's own weights as a one-row `PopulationPolicy`, made with the actor's current episode length."""
    return actor.population(actor.parameter_vector.detach()[None])


@pytest.mark.parametrize("circuit,options", [(SWIMMER, FAST_CLOCK), (CPG, {})], ids=["clocked", "stateful"])
@pytest.mark.parametrize("acting", [torch_act, population_act], ids=["torch", "numpy"])
def test_a_retimed_circuit_plays_a_shorter_episode_as_the_start_of_a_longer_one(circuit, options, acting):
    actor = CircuitActor(load_circuit_model(circuit, TRAINED, options), TRAINED)
    untimed = is_start_of(episode(acting(actor), SHORT), episode(acting(actor), LONG))
    short = episode(acting(actor.time_episodes(SHORT)), SHORT)
    assert actor.max_steps == SHORT.max_steps
    long = episode(acting(actor.time_episodes(LONG)), LONG)
    assert is_start_of(short, long)
    assert not untimed  # decoded with the training length, the same steps act differently


def test_a_population_keeps_the_length_its_actor_had():
    actor = CircuitActor(load_circuit_model(SWIMMER, SHORT, FAST_CLOCK), SHORT)
    policy = population_act(actor)
    actor.time_episodes(LONG)
    assert is_start_of(episode(policy, SHORT), episode(population_act(actor), LONG))


def test_retime_gives_the_training_episodes_time_feature_at_each_step():
    steps = np.arange(LONG.max_steps + 1)
    played = np.zeros((len(steps), 3), dtype=np.float32)
    played[:, -1] = time_feature(steps, LONG.max_steps)
    expected = np.float32(time_feature(steps, TRAINED.max_steps))
    np.testing.assert_array_equal(retime(played, LONG.max_steps, TRAINED.max_steps)[:, -1], expected)
    assert retime(played, LONG.max_steps, TRAINED.max_steps).dtype == np.float32 and (played[:, :-1] == 0).all()


def untrained_run(path, model: str, circuit=SWIMMER) -> str:
    """A run directory with only its config, enough for `load_policy(run, 'none')` (the untrained policy)."""
    algo = "ppo" if model == "mlp" else "cmaes"
    config = RunConfig(algo=algo, model=model, circuit=str(circuit), compile=FAST_CLOCK if model == "circuit" else {},
                       env=TRAINED.to_dict(), steps=40, epoch_steps=40)
    path.mkdir()
    (path / "config.yaml").write_text(yaml.safe_dump(config.to_dict()))
    return str(path)


@pytest.mark.parametrize("model", ["circuit", "mlp"])
def test_a_loaded_policy_plays_a_shorter_episode_as_the_start_of_a_longer_one(tmp_path, model):
    run = untrained_run(tmp_path / model, model)
    torch.manual_seed(0)
    short = episode(load_policy(run, "none", {"time_limit": SHORT.time_limit}).act, SHORT)
    long = episode(load_policy(run, "none", {"time_limit": LONG.time_limit}).act, LONG)
    assert is_start_of(short, long)
    trained = episode(load_policy(run, "none").act, TRAINED)
    assert is_start_of(trained, long)  # within the training length, what it does in training
    module = load_policy(run, "none", {"time_limit": LONG.time_limit}).module
    direct = episode(lambda observations: deterministic_actions(module, observations, "cpu"), LONG)
    # a circuit module is itself retimed (the activity recorder reads it); an MLP reads the played feature as given
    assert is_start_of(trained, direct) == (model == "circuit")
