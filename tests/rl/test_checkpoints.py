"""A run's policy from its checkpoints: the trained actions, on its own body or recompiled for another."""

import re

import numpy as np
import pytest

from conftest import SWIMMER
from ncap_graph import compile_circuit, load_artifact, save_artifact
from rl.checkpoints import NotTransferable, load_policy
from rl.envs import EnvSpec
from rl.errors import ConfigError
from rl.run import CheckpointWarning
from rl.trainer import RunConfig, train

TINY = {"links": 4, "time_limit": 0.3}
CMAES = {"population": 4, "episodes": 1, "workers": 0}


def _observations(spec: EnvSpec, n: int = 8) -> np.ndarray:
    return np.random.default_rng(0).uniform(-1, 1, (n, spec.obs_size)).astype(np.float32)


def test_the_last_checkpoint_acts_as_the_trained_artifact(tmp_path):
    run = train(RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, steps=40, epoch_steps=40, test_episodes=1,
                          algo_config=CMAES), tmp_path / "run", progress=False)
    policy = load_policy(run.path)
    trained = load_artifact(run.path / "model.ncap").module.named_weights()
    assert policy.module.circuit.named_weights() == trained
    untrained = load_policy(run.path, "none").module.circuit.named_weights()
    assert untrained == compile_circuit(SWIMMER, joints=3).module.named_weights() != trained


def test_a_circuit_trained_from_an_artifact_transfers_and_an_unshared_one_does_not(tmp_path):
    artifact = tmp_path / "swimmer.ncap"
    save_artifact(compile_circuit(SWIMMER, joints=3), artifact)
    run = train(RunConfig(algo="cmaes", circuit=str(artifact), env=TINY, steps=40, epoch_steps=40, test_episodes=1,
                          algo_config=CMAES), tmp_path / "from-artifact", progress=False)
    longer = load_policy(run.path, env={"links": 9})
    assert longer.spec.links == 9 and longer.module.circuit.n_joints == 8
    assert longer.module.circuit.named_weights() == pytest.approx(load_policy(run.path).module.circuit.named_weights())
    assert longer.act(_observations(longer.spec)).shape == (8, 8)
    unshared = train(RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, steps=40, epoch_steps=40, test_episodes=1,
                               compile={"weight_sharing": False}, algo_config=CMAES), tmp_path / "unshared", progress=False)
    with pytest.raises(NotTransferable, match="unshared circuit"):
        load_policy(unshared.path, env={"links": 6})


def test_last_falls_back_to_the_newest_readable_checkpoint_and_a_damaged_named_one_is_an_error(tmp_path):
    run = train(RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, steps=40, epoch_steps=40, test_episodes=1,
                          algo_config=CMAES), tmp_path / "run", progress=False)
    run.checkpoint(80).write_bytes(b"")  # a save cut short, newer than the good one
    message = f"{run.checkpoint(80)}: cannot read the checkpoint (EOFError); using step 40, the newest readable one"
    with pytest.warns(CheckpointWarning, match=f"^{re.escape(message)}$"):
        policy = load_policy(run.path)
    assert policy.step == 40
    assert policy.module.circuit.named_weights() == load_artifact(run.path / "model.ncap").module.named_weights()
    hint = "(the newest readable one is step 40, which --checkpoint last uses)"
    with pytest.raises(ConfigError, match=re.escape(f"{run.checkpoint(80)}: cannot read the checkpoint (EOFError) {hint}")):
        load_policy(run.path, "80")
    assert run.checkpoint_steps() == [40, 80]  # reading sets nothing aside: that is for the run's own resume
