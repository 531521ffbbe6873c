"""The environment layer reproduces the seed's swim task exactly, and batching never changes a trajectory."""

import importlib
import subprocess
import sys

import numpy as np
import pytest
from dm_control.suite import swimmer
from dm_control.utils import rewards

from rl.envs import EnvSpec, StepResult, VectorEnv, flatten_observation, joint_limit, make_env, time_feature
from rl.envs.spec import CONTROL_TIMESTEP
from rl.errors import ConfigError

SHORT = EnvSpec(time_limit=0.3)  # 10 steps per episode, so tests cross episode boundaries quickly


def _wave(step: int, joints: int) -> np.ndarray:
    """A travelling wave, so the swimmer actually moves forward and earns non-zero rewards."""
    return np.sin(2 * np.pi * step / 30 - np.arange(joints) * 2 * np.pi / joints)


def _episode_lengths(spec: EnvSpec) -> int:
    env = make_env(spec, seed=0)
    env.reset()
    steps = 0
    while not env.step(np.zeros(spec.action_size)).last():
        steps += 1
    env.physics.free()
    return steps + 1


def test_observation_and_reward_match_plain_dm_control():
    spec, seed, steps = EnvSpec(links=6), 3, 80
    env = make_env(spec, seed)
    ours = [flatten_observation(env.reset(), 0, spec.max_steps)]
    our_rewards = []
    for t in range(steps):
        time_step = env.step(_wave(t, 5))
        ours.append(flatten_observation(time_step, t + 1, spec.max_steps))
        our_rewards.append(time_step.reward)

    # The seed notebook's computation, from the stock model: same pose draws, 15 substeps, its reward formula.
    model, assets = swimmer.get_model_and_assets(6)
    physics = swimmer.Physics.from_xml_string(model, assets=assets)
    with physics.reset_context():
        swimmer.Swimmer(random=seed).initialize_episode(physics)

    def observe(step):
        velocities = physics.data.sensordata[12:].reshape(-1, 6)[:, [0, 1, 5]].ravel()
        return np.concatenate([physics.data.qpos[3:], velocities, [-1 + 2 * step / 1000]]).astype(np.float32)

    theirs, their_rewards = [observe(0)], []
    for t in range(steps):
        physics.set_control(_wave(t, 5))
        physics.step(15)
        theirs.append(observe(t + 1))
        their_rewards.append(rewards.tolerance(-physics.named.data.sensordata["head_vel"][1], bounds=(0.1, float("inf")),
                                               margin=0.1, value_at_margin=0.0, sigmoid="linear"))
    np.testing.assert_array_equal(np.stack(ours), np.stack(theirs))
    np.testing.assert_array_equal(our_rewards, their_rewards)
    assert max(our_rewards) > 0.1, "the wave should swim, or the reward comparison is vacuous"
    assert env.physics.named.model.mat_rgba["target", "a"] == 0
    env.physics.free()
    physics.free()


def test_sizes_and_joint_limit_follow_the_model():
    for links in (3, 6, 12):
        spec = EnvSpec(links=links)
        env = make_env(spec, seed=0)
        assert flatten_observation(env.reset(), 0, spec.max_steps).shape == (spec.obs_size,)
        assert env.action_spec().shape == (spec.action_size,) == (links - 1,)
        np.testing.assert_allclose(env.physics.named.model.jnt_range["joint_0"], [-joint_limit(links), joint_limit(links)])
        env.physics.free()
    assert EnvSpec().obs_size == 5 + 18 + 1


def test_max_steps_counts_episodes_like_dm_control():
    assert CONTROL_TIMESTEP == swimmer._CONTROL_TIMESTEP
    assert EnvSpec().max_steps == 1000
    for limit, steps in ((0.3, 10), (0.1, 4), (1.0, 34)):  # 0.1 / 0.03 = 3.3: dm_control runs a fourth, partial step
        spec = EnvSpec(time_limit=limit)
        assert spec.max_steps == steps == _episode_lengths(spec)


def test_time_feature_runs_from_minus_one_to_one():
    assert time_feature(0, 1000) == -1 and time_feature(1000, 1000) == 1 and time_feature(500, 1000) == 0
    with VectorEnv(SHORT, n_envs=1, workers=0) as env:
        assert env.reset()[0, -1] == -1
        features = [env.step(np.zeros((1, 5))) for _ in range(SHORT.max_steps)]
    reached = np.array([result.next_observations[0, -1] for result in features])
    np.testing.assert_allclose(reached, -1 + 2 * np.arange(1, 11) / 10, rtol=0, atol=1e-7)
    np.testing.assert_allclose((reached + 1) / 2 * 10, np.arange(1, 11), atol=1e-5)  # the circuit's step index
    assert reached[-1] == 1 and features[-1].resets[0] and features[-1].observations[0, -1] == -1


def test_medium_knobs_set_the_model_and_change_the_trajectory():
    stock, thick = make_env(EnvSpec(), seed=1), make_env(EnvSpec(viscosity=0.1, density=500.0), seed=1)
    assert (stock.physics.model.opt.viscosity, stock.physics.model.opt.density) == (0.0, 3000.0)
    assert (thick.physics.model.opt.viscosity, thick.physics.model.opt.density) == (0.1, 500.0)
    first = [flatten_observation(env.reset(), 0, 1000) for env in (stock, thick)]
    np.testing.assert_array_equal(*first)  # same seed, same starting pose
    for t in range(20):
        last = [flatten_observation(env.step(_wave(t, 5)), t + 1, 1000) for env in (stock, thick)]
    assert np.abs(last[0] - last[1]).max() > 1e-2
    stock.physics.free()
    thick.physics.free()


def test_randomization_draws_per_episode_and_follows_the_seed():
    spec = EnvSpec(time_limit=0.06, randomize={"viscosity": (0.0, 0.2), "density": (1000.0, 4000.0)})

    def media(seed):
        env = make_env(spec, seed)
        drawn = []
        for _ in range(3):
            env.reset()
            drawn.append((env.physics.model.opt.viscosity, env.physics.model.opt.density))
        env.physics.free()
        return drawn

    drawn = media(5)
    assert len(set(drawn)) == 3
    assert all(0 <= v <= 0.2 and 1000 <= d <= 4000 for v, d in drawn)
    assert media(5) == drawn and media(6) != drawn
    # The medium is drawn after dm_control's pose draws, so randomizing does not move the starting pose.
    plain, varied = make_env(EnvSpec(time_limit=0.06), 5), make_env(spec, 5)
    np.testing.assert_array_equal(plain.reset().observation["joints"], varied.reset().observation["joints"])
    plain.physics.free()
    varied.physics.free()


def _rollout(workers: int, n_envs: int = 3, seed: int = 7, steps: int = 25,
             main_share: bool = False) -> tuple[np.ndarray, list[StepResult]]:
    actions = np.random.default_rng(0).uniform(-1.5, 1.5, (steps, n_envs, SHORT.action_size)).astype(np.float32)
    with VectorEnv(SHORT, n_envs=n_envs, seed=seed, workers=workers, main_share=main_share) as env:
        first = env.reset()
        return first, [env.step(a) for a in actions]


def test_a_single_environment_steps_in_process_unless_asked():
    with VectorEnv(SHORT, n_envs=1) as alone, VectorEnv(SHORT, n_envs=1, workers=1) as asked:
        assert (alone.workers, asked.workers) == (0, 1)
        assert np.array_equal(alone.reset(), asked.reset())
    with VectorEnv(SHORT, n_envs=2, workers=2, main_share=True) as shared:  # a share each: one worker, not two
        assert shared.workers == 1 and shared.reset().shape == (2, SHORT.obs_size)


@pytest.mark.parametrize(("workers", "main_share"), [(2, False), (1, True)])
def test_workers_match_in_process_stepping_bit_for_bit(workers, main_share):
    """Two workers, or one worker and this process stepping the first rows."""
    first, sequential = _rollout(workers=0)
    first_2, parallel = _rollout(workers=workers, main_share=main_share)
    np.testing.assert_array_equal(first, first_2)
    for a, b in zip(sequential, parallel, strict=True):
        for name in StepResult.__dataclass_fields__:
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    # Environment k is make_env(spec, seed + k).
    for k in range(3):
        env = make_env(SHORT, 7 + k)
        np.testing.assert_array_equal(first[k], flatten_observation(env.reset(), 0, SHORT.max_steps))
        env.physics.free()


def test_auto_reset_bookkeeping():
    first, results = _rollout(workers=0)
    resets = np.array([r.resets for r in results])
    assert resets.any(axis=1).tolist() == [(t + 1) % 10 == 0 for t in range(25)]
    rewards_ = np.array([r.rewards for r in results], dtype=np.float64)
    for t in (9, 19):
        r = results[t]
        np.testing.assert_allclose(r.episode_scores, rewards_[t - 9 : t + 1].sum(axis=0), rtol=1e-6)
        assert (r.episode_lengths == 10).all() and not r.terminations.any()
        assert (r.next_observations[:, -1] == 1).all() and (r.observations[:, -1] == -1).all()
        assert not np.array_equal(r.next_observations[:, :-1], r.observations[:, :-1])
    quiet = results[4]
    assert np.isnan(quiet.episode_scores).all() and (quiet.episode_lengths == 0).all()
    np.testing.assert_array_equal(quiet.observations, quiet.next_observations)
    assert results[0].observations.dtype == np.float32 and results[0].rewards.dtype == np.float32
    assert first.shape == (3, SHORT.obs_size)


def test_actions_are_clipped():
    def final(scale):
        with VectorEnv(SHORT, n_envs=2, workers=0) as env:
            env.reset()
            for t in range(5):
                result = env.step(np.sign(np.stack([_wave(t, 5)] * 2)) * scale)
        return result.observations

    np.testing.assert_array_equal(final(1.0), final(7.0))


def test_vector_env_misuse_is_reported():
    env = VectorEnv(SHORT, n_envs=2, workers=0)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros((2, 5)))
    env.reset()
    with pytest.raises(ValueError, match=r"\(2, 5\)"):
        env.step(np.zeros((2, 4)))
    env.close()
    env.close()  # closing twice is harmless
    with pytest.raises(ValueError, match="n_envs"):
        VectorEnv(SHORT, n_envs=0)


def test_worker_failures_surface_with_their_traceback():
    broken = EnvSpec()
    object.__setattr__(broken, "links", 2)  # slips past validation; only the workers build environments
    with pytest.raises(RuntimeError, match=r"(?s)environment worker failed.*At least 3 bodies"):
        VectorEnv(broken, n_envs=2, workers=2)

    for workers, main_share in ((2, False), (1, True)):  # also while this process steps its own share
        env = VectorEnv(SHORT, n_envs=2, workers=workers, main_share=main_share)
        env.reset()
        env._processes[-1].kill()  # a hard death (OOM killer, segfault): no traceback, but no hang either
        with pytest.raises(RuntimeError, match="exited with code -9"):
            env.step(np.zeros((2, 5)))
        env.close()


def test_spec_round_trips_plain_data():
    spec = EnvSpec.from_dict({"env": "swim", "links": 12, "viscosity": 0.1, "randomize": {"density": [1000, 3000]}})
    assert spec.links == 12 and spec.randomize == {"density": (1000.0, 3000.0)}
    assert EnvSpec.from_dict(spec.to_dict()) == spec
    assert spec.to_dict()["randomize"] == {"density": [1000.0, 3000.0]}


@pytest.mark.parametrize(
    ("data", "key", "text"),
    [
        ({"link": 12}, "link", "did you mean 'links'?"),
        ({"links": 2}, "links", "at least 3 bodies"),
        ({"links": 6.0}, "links", "integer"),
        ({"viscosity": -0.1}, "viscosity", "non-negative"),
        ({"env": "swimm"}, "env", "did you mean 'swim'?"),
        ({"time_limit": 0}, "time_limit", "positive"),
        ({"randomize": {"viscosty": [0, 1]}}, "randomize.viscosty", "did you mean 'viscosity'?"),
        ({"randomize": {"density": [3000, 1000]}}, "randomize.density", "low <= high"),
        ({"randomize": {"density": "1000-3000"}}, "randomize.density", "range"),
        ({"viscosity": 0.1, "randomize": {"viscosity": [0, 1]}}, "randomize.viscosity", "both fixed and randomized"),
    ],
)
def test_spec_errors_name_the_key(data, key, text):
    with pytest.raises(ConfigError) as caught:
        EnvSpec.from_dict(data, where="run.yaml")
    assert caught.value.location.file == "run.yaml" and caught.value.location.key == key
    assert text in str(caught.value)
    assert str(caught.value).startswith(f"run.yaml: {key}:")


def test_envs_package_does_not_import_gymnasium():
    code = "import sys, rl.envs; assert 'gymnasium' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_gym_adapter_explains_a_missing_gymnasium(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # makes `import gymnasium` fail
    monkeypatch.delitem(sys.modules, "rl.envs.gym", raising=False)
    with pytest.raises(ImportError, match=r"pip install \.\[gymnasium\]"):
        importlib.import_module("rl.envs.gym")


def test_gym_adapter_passes_the_checker():
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env

    from rl.envs.gym import SwimEnv, register

    env = SwimEnv(EnvSpec(links=4, time_limit=0.3))
    check_env(env, skip_render_check=True)
    observation, _ = env.reset(seed=11)
    reference = make_env(env.swim_spec, 11)
    np.testing.assert_array_equal(observation, flatten_observation(reference.reset(), 0, 10))
    for t in range(10):
        action = _wave(t, 3).astype(np.float32)
        observation, reward, terminated, truncated, _ = env.step(action)
        time_step = reference.step(action)
        assert reward == time_step.reward and not terminated and truncated == (t == 9)
    np.testing.assert_array_equal(observation, flatten_observation(time_step, 10, 10))
    env.close()
    reference.physics.free()

    register()
    made = gymnasium.make("ncap/Swim-v0", links=12, viscosity=0.1)
    assert made.unwrapped.swim_spec == EnvSpec(links=12, viscosity=0.1)
    assert made.observation_space.shape == (EnvSpec(links=12).obs_size,)
    made.close()
    with pytest.raises(ConfigError, match="did you mean 'links'"):
        SwimEnv(link=5)


def test_gym_adapter_renders_frames():
    pytest.importorskip("gymnasium")
    from rl.envs.gym import SwimEnv

    env = SwimEnv(render_mode="rgb_array")
    env.reset(seed=0)
    try:
        frame = env.render()
    except Exception as error:  # no OpenGL backend here (set MUJOCO_GL=egl on headless machines)
        env.close()
        pytest.skip(f"cannot render: {error}")
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8 and frame.std() > 0
    env.close()


def test_gym_adapter_registers_navigate_and_a_vector_env_over_the_batched_backend():
    gymnasium = pytest.importorskip("gymnasium")
    from rl.envs.gym import NAVIGATE_ID, SwimVectorEnv, register

    register()
    made = gymnasium.make(NAVIGATE_ID, links=5, targets="sequence")
    assert made.unwrapped.swim_spec == EnvSpec(env="navigate", links=5, targets="sequence")
    assert made.observation_space.shape == (made.unwrapped.swim_spec.obs_size,)
    made.close()

    spec = EnvSpec(env="navigate", links=4, time_limit=0.3)
    envs = gymnasium.make_vec(NAVIGATE_ID, num_envs=3, links=4, time_limit=0.3)
    assert isinstance(envs, SwimVectorEnv) and envs.swim_spec == spec and envs.observation_space.shape == (3, spec.obs_size)
    observations, _ = envs.reset(seed=5)
    with VectorEnv(spec, 3, seed=5, workers=0) as reference:
        np.testing.assert_array_equal(observations, reference.reset())
        for t in range(spec.max_steps):
            actions = np.tile(_wave(t, 3), (3, 1))
            observations, rewards, terminations, truncations, infos = envs.step(actions)
            want = reference.step(actions)
            np.testing.assert_array_equal(observations, want.observations)
            np.testing.assert_array_equal(rewards, want.rewards)
            assert not terminations.any() and (truncations == (t == spec.max_steps - 1)).all()
    np.testing.assert_array_equal(np.stack(infos["final_obs"]), want.next_observations)
    assert infos["_final_obs"].all()
    envs.close()
