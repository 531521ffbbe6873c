"""The circuit actor reads observations the way the seed's SwimmerActor does."""

import numpy as np
import pytest
import torch

from conftest import ROOT, SWIMMER
from ncap_graph import CircuitError, compile_circuit, save_artifact
from reference_swimmer import ReferenceActor, ReferenceSwimmer
from rl.envs import EnvSpec
from rl.policies import CircuitActor, load_circuit_model

NAVIGATE = ROOT / "connectomes" / "swimmer_navigate.yaml"


def test_circuit_actor_matches_the_seed_actor_on_observations():
    spec = EnvSpec(links=6)
    actor = CircuitActor(load_circuit_model(SWIMMER, spec), spec)
    generator = torch.Generator().manual_seed(0)
    observations = (torch.rand(64, spec.obs_size, generator=generator) * 2 - 1) * 1.5
    observations[:, -1] = torch.randint(0, 1001, (64,), generator=generator) / 500.0 - 1.0
    expected = ReferenceActor(ReferenceSwimmer(5), action_size=5)(observations)
    torch.testing.assert_close(actor(observations), expected, rtol=0, atol=1e-6)


def test_population_rows_use_their_own_weights():
    spec = EnvSpec(links=4)
    actor = CircuitActor(load_circuit_model(SWIMMER, spec), spec)
    observations = torch.rand(3, spec.obs_size) * 2 - 1
    population = torch.tensor([[1.0, 1.0, 1.0, -1.0], [0.5, 2.0, 1.0, -0.5], [1.0, 1.0, 0.0, 0.0]])
    actions = actor(observations, theta=population)
    assert actions[2].abs().max() == 0  # both muscle weights zero: no torque
    torch.testing.assert_close(actions[0], actor(observations[:1])[0])


@pytest.mark.parametrize("name", ["swimmer", "swimmer_fast", "swimmer_cpg", "swimmer_navigate", "celegans_motor"])
def test_a_population_stepped_in_numpy_acts_as_the_actor_does(name):
    """`PopulationPolicy` against the actor with per-row weights over 60 steps, rows restarting mid-way: the same
    inputs bit for bit, the same torques to float32 rounding (a stateful circuit's rows start at rest at an
    episode's first observation)."""
    spec = EnvSpec(env="navigate" if "navigate" in name else "swim", links=6)
    actor = CircuitActor(load_circuit_model(ROOT / "connectomes" / f"{name}.yaml", spec), spec)
    rng = np.random.default_rng(0)
    theta = actor.parameter_vector.detach().numpy() * rng.uniform(0.5, 1.5, (4, len(actor.parameter_vector)))
    rows = torch.as_tensor(theta, dtype=torch.float32)
    policy = actor.population(rows)
    for step in range(60):
        observations = rng.uniform(-1.5, 1.5, (4, spec.obs_size)).astype(np.float32)
        observations[:, -1] = -1.0 + 2.0 * (step % 40) / spec.max_steps  # rows restart at step 40
        if step == 50:
            observations[[0, 2], -1] = -1.0  # and two of them again
        with torch.no_grad():
            np.testing.assert_array_equal(policy.encode(observations), actor.encode(torch.from_numpy(observations)))
            expected = actor(torch.from_numpy(observations), theta=rows).numpy()
        np.testing.assert_allclose(policy(observations), expected, rtol=1e-5, atol=1e-5)


def test_a_circuit_for_another_body_is_refused(tmp_path):
    path = save_artifact(compile_circuit(SWIMMER, joints=3), tmp_path / "three.ncap")
    with pytest.raises(CircuitError, match="a 6-link swimmer has 5 joints"):
        load_circuit_model(path, EnvSpec(links=6))
    with pytest.raises(CircuitError, match="no control signals"):
        CircuitActor(load_circuit_model(SWIMMER, EnvSpec(links=6), {"modules": ["speed"]}), EnvSpec(links=6))


def test_navigate_observations_feed_the_target_signals_in_the_head_frame():
    spec = EnvSpec(env="navigate", links=5)
    actor = CircuitActor(load_circuit_model(NAVIGATE, spec), spec)
    observations = torch.rand(7, spec.obs_size) * 2 - 1
    inputs = dict(zip(actor.circuit.input_names, actor.encode(observations).T, strict=True))
    to_target = observations[:, spec.observation_layout["to_target"]]
    torch.testing.assert_close(inputs["target_x"], -to_target[:, 0])  # > 0: on the swimmer's right
    torch.testing.assert_close(inputs["target_y"], to_target[:, 1])
    swim = EnvSpec(links=5)  # the same body on the swim task: joints and timestep read as before
    swim_actor = CircuitActor(load_circuit_model(SWIMMER, swim), swim)
    body = torch.cat([observations[:, :19], observations[:, -1:]], dim=1)
    torch.testing.assert_close(actor.encode(observations)[:, :6], swim_actor.encode(body)[:, :6])
