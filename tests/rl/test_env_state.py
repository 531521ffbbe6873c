"""Episodes in flight survive a checkpoint: a restored VectorEnv continues them bit for bit."""

import io

import numpy as np
import pytest
import torch

from rl.envs import EnvSpec, StepResult, VectorEnv

SPECS = {
    "swim, viscosity drawn per episode": EnvSpec(links=5, time_limit=0.6, randomize={"viscosity": [0.0, 0.2]}),
    "navigate, a target sequence": EnvSpec(env="navigate", links=4, time_limit=0.6, targets="sequence"),
    "navigate on dm_control": EnvSpec(env="navigate", links=4, time_limit=0.6, targets="sequence", backend="dm_control"),
}


def _actions(spec: EnvSpec, n_envs: int, steps: int) -> np.ndarray:
    return np.random.default_rng(1).uniform(-1, 1, (steps, n_envs, spec.action_size))


def _roundtrip(state: dict) -> dict:
    """Through torch.save and a weights-only load, as checkpoints go."""
    buffer = io.BytesIO()
    torch.save(state, buffer)
    buffer.seek(0)
    return torch.load(buffer, weights_only=True)


def _env(spec: EnvSpec, n_envs: int, seed: int, steppers: str) -> VectorEnv:
    """'0': in-process; '2': two workers; '1+main': one worker, and this process stepping the first rows."""
    return VectorEnv(spec, n_envs, seed=seed, workers=int(steppers[0]), main_share=steppers.endswith("+main"))


@pytest.mark.parametrize("spec", SPECS.values(), ids=SPECS.keys())
@pytest.mark.parametrize(("saved_by", "restored_by"), [("0", "0"), ("2", "0"), ("0", "2"), ("1+main", "2"), ("0", "1+main")])
def test_a_restored_vector_env_continues_its_episodes_bit_for_bit(spec, saved_by, restored_by):
    n_envs, before, after = 3, 13, 30  # 20-step episodes: the cut is mid-episode, and episodes end after it
    actions = _actions(spec, n_envs, before + after)
    with _env(spec, n_envs, 4, saved_by) as original:
        original.reset()
        for a in actions[:before]:
            original.step(a)
        state = _roundtrip(original.state())
        expected = [original.step(a) for a in actions[before:]]
    with _env(spec, n_envs, 99, restored_by) as restored:  # another seed: all must come from the state
        restored.reset()
        observations = restored.load_state(state)
        np.testing.assert_array_equal(observations, state["observations"].numpy())
        for a, want in zip(actions[before:], expected, strict=True):
            got = restored.step(a)
            for name in StepResult.__dataclass_fields__:
                np.testing.assert_array_equal(getattr(got, name), getattr(want, name), err_msg=name)
    assert any(r.resets.any() for r in expected)  # the continued stream crossed into new episodes


def test_a_state_of_another_size_is_refused():
    spec = SPECS["swim, viscosity drawn per episode"]
    with VectorEnv(spec, 2, workers=0) as two, VectorEnv(spec, 3, workers=0) as three:
        two.reset()
        three.reset()
        with pytest.raises(ValueError, match="holds 2 environments"):
            three.load_state(two.state())
