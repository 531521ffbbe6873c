"""The navigate task reproduces dm_control's target task; its controller circuits steer; runs log navigation metrics."""

import math

import numpy as np
import pytest
import torch
from dm_control.rl import control
from dm_control.suite import swimmer

from conftest import ROOT
from ncap_graph import CircuitError, compile_circuit
from ncap_graph.plumbing import run_cli
from rl.envs import EnvSpec, VectorEnv, flatten_observation, make_env
from rl.envs.navigate import REACH_BONUS, summarize, target_radius
from rl.episodes import run_episodes
from rl.errors import ConfigError
from rl.paths import paths_main, wilson_interval
from rl.policies import CircuitActor, load_circuit_model
from rl.trainer import RunConfig, train

NAVIGATE = ROOT / "connectomes" / "swimmer_navigate.yaml"
LINEAR = ROOT / "connectomes" / "swimmer_navigate_linear.yaml"
SHORT = EnvSpec(env="navigate", time_limit=0.3)  # 10 steps per episode


def _wave(step: int, joints: int) -> np.ndarray:
    return np.sin(2 * np.pi * step / 30 - np.arange(joints) * 2 * np.pi / joints)


def _put_target_on_nose(env: control.Environment) -> None:
    nose = env.physics.named.data.geom_xpos["nose"][:2]
    env.physics.named.model.geom_pos["target"][:2] = nose
    env.physics.forward()


def test_reward_and_target_observation_match_the_stock_target_task():
    spec, seed, steps = EnvSpec(env="navigate", links=6), 4, 60
    ours = make_env(spec, seed)
    stock = swimmer.swimmer(n_links=6, random=seed)  # dm_control's own task, same seed
    our_step, their_step = ours.reset(), stock.reset()
    for t in range(steps + 1):
        for key in ("joints", "to_target", "body_velocities"):
            np.testing.assert_array_equal(our_step.observation[key], their_step.observation[key], err_msg=key)
        if t:
            assert our_step.reward == their_step.reward
        flat = flatten_observation(our_step, t, spec.max_steps)
        to_target = flat[spec.observation_layout["to_target"]]
        np.testing.assert_array_equal(to_target, their_step.observation["to_target"].astype(np.float32))
        our_step, their_step = ours.step(_wave(t, 5)), stock.step(_wave(t, 5))
    # to_target is the nose-to-target vector in the head frame, and the reward dm_control's tolerance of its length.
    physics = stock.physics
    head = physics.named.data.xmat["head"].reshape(3, 3)
    offset = physics.named.data.geom_xpos["target"] - physics.named.data.geom_xpos["nose"]
    np.testing.assert_allclose(their_step.observation["to_target"], (head.T @ offset)[:2], atol=1e-12)
    assert ours.physics.named.model.mat_rgba["target", "a"] > 0  # visible, so videos show it
    assert spec.observation_layout["time"] == slice(spec.obs_size - 1, spec.obs_size)
    ours.physics.free()
    physics.free()


def test_a_reach_is_counted_once_or_moves_the_target_in_a_sequence():
    for targets, expected in (("single", 1), ("sequence", 2)):
        env = make_env(EnvSpec(env="navigate", targets=targets, time_limit=0.3), seed=0)
        env.reset()
        first = env.physics.named.model.geom_pos["target"][:2].copy()
        _put_target_on_nose(env)
        env.step(np.zeros(5))
        assert env.task.targets_reached == 1 and env.task.episode_metrics(env.physics)["time_to_reach"] == pytest.approx(0.03)
        env.step(np.zeros(5))  # single: still on the target, not counted again; sequence: a new target, away from the nose
        moved = not np.allclose(env.physics.named.model.geom_pos["target"][:2], env.physics.named.data.geom_xpos["nose"][:2])
        assert moved == (targets == "sequence")
        _put_target_on_nose(env)
        env.step(np.zeros(5))
        assert env.task.targets_reached == expected
        assert env.physics.nose_to_target_dist() <= target_radius(env.physics) or targets == "sequence"
        assert not np.allclose(first, env.physics.named.model.geom_pos["target"][:2])
        env.physics.free()


def test_finished_episodes_report_their_metrics_through_the_vector_env():
    with VectorEnv(SHORT, n_envs=3, seed=2, workers=0) as env:
        env.reset()
        results = [env.step(np.zeros((3, 5))) for _ in range(SHORT.max_steps)]
    assert np.isnan(results[0].episode_metrics).all() and results[-1].resets.all()
    final = results[-1].episode_metrics
    assert final.shape == (3, 3) and (final[:, 0] >= 0).all()
    reference = make_env(SHORT, seed=2)
    reference.reset()
    for _ in range(SHORT.max_steps):
        reference.step(np.zeros(5))
    assert final[0, 2] == pytest.approx(reference.physics.nose_to_target_dist())
    reference.physics.free()
    rows = {"targets_reached": np.array([0.0, 1.0, 3.0]), "time_to_reach": np.array([math.nan, 2.0, 4.0]),
            "final_distance": np.array([1.0, 0.5, 0.0])}
    assert summarize(rows, "test") == {"test/targets_reached/mean": pytest.approx(4 / 3),
                                       "test/success_rate": pytest.approx(2 / 3),
                                       "test/time_to_reach/mean": 3.0, "test/final_distance/mean": 0.5}
    assert math.isnan(summarize({**rows, "time_to_reach": np.full(3, math.nan)}, "test")["test/time_to_reach/mean"])
    assert summarize({}, "test") == {}


def test_workers_step_navigate_like_in_process_metrics_included():
    spec = EnvSpec(env="navigate", targets="sequence", time_limit=0.3)
    actions = np.random.default_rng(1).uniform(-1, 1, (25, 3, 5))
    runs = []
    for workers in (0, 2):
        with VectorEnv(spec, n_envs=3, seed=9, workers=workers) as env:
            env.reset()
            runs.append([env.step(a) for a in actions])
    for ours, theirs in zip(*runs, strict=True):
        np.testing.assert_array_equal(ours.observations, theirs.observations)
        np.testing.assert_array_equal(ours.episode_metrics, theirs.episode_metrics)


def test_the_progress_reward_adds_up_to_the_distance_gained_and_a_bonus_per_reach():
    # No reach: an episode's rewards sum to the initial minus the final nose-to-target distance.
    spec = EnvSpec(env="navigate", reward="progress", time_limit=3.0)
    env = make_env(spec, seed=4)
    env.reset()
    start = env.physics.nose_to_target_dist()
    rewards = [env.step(_wave(t, 5)).reward for t in range(spec.max_steps)]
    assert env.task.targets_reached == 0 and max(map(abs, rewards)) < 0.01  # metres per 0.03-s step
    assert sum(rewards) == pytest.approx(start - env.physics.nose_to_target_dist(), abs=1e-9)
    env.physics.free()
    # A reach adds the bonus; a single target pays nothing after it, a sequence starts over on the new target.
    for targets in ("single", "sequence"):
        env = make_env(EnvSpec(env="navigate", reward="progress", targets=targets, time_limit=0.3), seed=0)
        env.reset()
        _put_target_on_nose(env)
        start = env.physics.nose_to_target_dist()
        first = env.step(np.zeros(5))
        assert env.task.targets_reached == 1
        assert first.reward == pytest.approx(start - env.physics.nose_to_target_dist() + REACH_BONUS, abs=1e-9)
        before = env.physics.nose_to_target_dist() if targets == "single" else None
        second = env.step(_wave(0, 5))
        if targets == "single":
            assert second.reward == 0 and env.physics.nose_to_target_dist() != before
        else:  # measured from the new target, which the nose is far from
            new = np.linalg.norm(env.physics.named.model.geom_pos["target"][:2] - env.physics.named.data.geom_xpos["nose"][:2])
            assert abs(second.reward) < 0.01 and new > 2 * target_radius(env.physics)
        env.physics.free()
    # The default stays dm_control's reward.
    assert EnvSpec(env="navigate").reward == "target"


@pytest.mark.parametrize(("data", "key", "match"), [
    ({"env": "navigat"}, "env", "did you mean 'navigate'"),
    ({"env": "navigate", "targets": "many"}, "targets", "did you mean|expected one of"),
    ({"env": "swim", "targets": "sequence"}, "targets", "has no targets"),
    ({"env": "navigate", "reward": "distance"}, "reward", "unknown navigate reward 'distance'"),
    ({"env": "swim", "reward": "progress"}, "reward", "rewards speed only"),
])
def test_bad_navigate_specs_are_located_errors(data, key, match):
    with pytest.raises(ConfigError, match=match) as error:
        EnvSpec.from_dict(data, where="run.yaml")
    assert error.value.location.file == "run.yaml" and error.value.location.key == key


def _actor(path, links=6):
    spec = EnvSpec(env="navigate", links=links)
    return CircuitActor(load_circuit_model(path, spec), spec), spec


def _observations(spec, to_target, steps):
    """A still body with the target at `to_target` (head frame), one row per timestep of an oscillator period."""
    rows = torch.zeros(steps, spec.obs_size)
    rows[:, spec.observation_layout["to_target"]] = torch.tensor(to_target)
    rows[:, -1] = torch.arange(steps) / spec.max_steps * 2 - 1
    return rows


def _unit_index(circuit):
    """(layer, row) of every unit by name, for reading `run(..., record=True)` traces."""
    return {name: (k, j) for k, layer in enumerate(circuit.unit_names) for j, name in enumerate(layer)}


def _unit_values(actor, rows, names):
    """The named units' values for the first of `rows` (raw observations)."""
    trace, units = actor.circuit.run(actor.encode(rows), record=True), _unit_index(actor.circuit)
    return tuple(trace[units[name][0]][0, units[name][1]].item() for name in names)


def test_the_fixed_controller_turns_right_when_the_target_is_on_the_right():
    actor, spec = _actor(NAVIGATE)
    circuit = actor.circuit
    period = 60
    units = _unit_index(circuit)

    def run(to_target):
        trace = circuit.run(actor.encode(_observations(spec, to_target, period)), record=True)
        return {name: trace[k][:, j] for name, (k, j) in units.items()}

    right, left, ahead = run([-0.5, -0.5]), run([0.5, -0.5]), run([0.0, -1.0])  # x = -to_target[0] > 0: on the right
    assert (right["right"] == 1).all() and (right["left"] == 0).all()
    assert (left["left"] == 1).all() and (left["right"] == 0).all()
    assert (ahead["right"] == 0).all() and (ahead["left"] == 0).all() and (ahead["speed"] == 1).all()
    # The right command excites the head's dorsal B-neuron: over a cycle the head torque leans dorsal (the
    # swimmer's right, as the next test shows), opposite for the left, and the rest of the body is unchanged.
    head = {name: trace["torque[0]"].mean().item() for name, trace in (("right", right), ("left", left), ("ahead", ahead))}
    assert head["right"] > head["ahead"] + 0.3 > head["left"] + 0.6
    torch.testing.assert_close(right["torque[3]"], ahead["torque[3]"])


def test_the_turn_commands_leave_a_dead_zone_ahead_as_wide_as_the_head_yaw():
    actor, spec = _actor(NAVIGATE)

    def commands(bearing_deg, distance=1.0):
        """right, left for a target `distance` m away at `bearing_deg` (> 0 on the right, 0 ahead, 180 behind)."""
        b = np.radians(bearing_deg)
        to_target = [-distance * np.sin(b), -distance * np.cos(b)]  # x = -to_target[0], y = to_target[1]
        return _unit_values(actor, _observations(spec, to_target, 1), ("right", "left"))

    assert commands(20) == commands(-20) == commands(25, 0.3) == (0, 0)  # within 26.6 deg of the nose: no command
    assert commands(35) == commands(40, 0.3) == (1, 0) and commands(-35) == (0, 1)  # steep beyond it, near or far
    assert commands(175) == (1, 0) and commands(-175) == (0, 1)  # behind, the commands turn it at any bearing


def test_own_stretch_excites_the_b_neuron_opposite_its_own_joints_bend():
    actor, spec = _actor(NAVIGATE)

    def b_neurons(module_actor, joint_bend):
        rows = _observations(spec, [0.0, -1.0], 1)
        rows[:, 2] = joint_bend * module_actor.joint_limit  # joint 2 bent, the joint in front of it straight
        return _unit_values(module_actor, rows, ("b_d[2]", "b_v[2]"))

    assert b_neurons(actor, -0.5) == pytest.approx((0.3, 0))  # bent ventrally: 0.6 x 0.5 onto the dorsal B-neuron
    assert b_neurons(actor, 0.5) == pytest.approx((0, 0.3))
    plain = CircuitActor(load_circuit_model(NAVIGATE, spec, {"modules": ["-own_stretch"]}), spec)
    assert b_neurons(plain, -0.5) == b_neurons(plain, 0.5) == (0, 0)


def test_the_coil_reflex_silences_the_turn_command_of_a_curled_head_and_nothing_else():
    def turn_d(actor, spec, head_bend):
        """turn_d for a target on the right, the body still, joints 0..k-1 bent by `head_bend` joint limits."""
        rows = _observations(spec, [-0.5, -0.5], 1)
        rows[:, : len(head_bend)] = torch.tensor(head_bend) * actor.joint_limit
        (value,) = _unit_values(actor, rows, ("turn_d",))
        return value

    actor, spec = _actor(NAVIGATE)
    assert turn_d(actor, spec, [1, 1, 1]) == 0  # curled towards the target: the command that curled it is off
    assert turn_d(actor, spec, [0.9, 0.9, 0.9]) == pytest.approx(0.3)  # graded from 2/3 of the limit on average
    assert turn_d(actor, spec, [1, 1, 0]) == turn_d(actor, spec, [-1, -1, -1]) == turn_d(actor, spec, [0, 0, 0]) == 1
    plain = CircuitActor(load_circuit_model(NAVIGATE, spec, {"modules": ["-coil_reflex"]}), spec)
    assert turn_d(plain, spec, [1, 1, 1]) == 1


def test_the_fixed_controller_swims_towards_the_side_of_the_target():
    actor, spec = _actor(NAVIGATE)
    headings = {}
    for side, target in (("right", -0.8), ("left", 0.8)):  # to_target[0] < 0: on the right
        env = make_env(spec, seed=3)
        step = env.reset()
        env.physics.named.data.qpos["rootz"] = 0.0  # head along -y in the world too
        env.physics.named.model.geom_pos["target"][:2] = [target, -0.3]
        env.physics.forward()
        step = env.step(np.zeros(5))
        start = float(env.physics.named.data.qpos["rootz"][0])
        for t in range(1, 200):
            action = actor(torch.from_numpy(flatten_observation(step, t, spec.max_steps))[None]).detach().numpy()[0]
            step = env.step(action)
        headings[side] = float(env.physics.named.data.qpos["rootz"][0]) - start
        env.physics.free()
    assert headings["right"] < -0.3 and headings["left"] > 0.3  # clockwise seen from above is a right turn


def test_the_linear_controller_has_tens_of_parameters_and_both_variants_transfer():
    for path, count in ((NAVIGATE, 7), (LINEAR, 16)):
        actor, _ = _actor(path)
        assert len(actor.circuit.parameter_names) == count
        longer, _ = _actor(path, links=10)
        assert longer.circuit.parameter_names == actor.circuit.parameter_names
    assert set(compile_circuit(LINEAR, joints=5).module.signals) == {"target_x", "target_y"}


def test_the_actor_feeds_only_signals_the_task_provides():
    swim_with_turns = load_circuit_model(ROOT / "connectomes" / "swimmer.yaml", EnvSpec(), {"modules": ["turn"]})
    with pytest.raises(CircuitError, match=r"navigate task provides the control signals .*reads \['right', 'left'\]"):
        CircuitActor(swim_with_turns, EnvSpec(env="navigate"))
    with pytest.raises(CircuitError, match="swim task provides no control signals"):
        CircuitActor(load_circuit_model(NAVIGATE, EnvSpec()), EnvSpec())


def _short_run(tmp_path, targets="single"):
    env = {"env": "navigate", "targets": targets, "links": 4, "time_limit": 0.3}
    config = RunConfig(algo="cmaes", circuit=str(LINEAR), env=env,
                       algo_config={"population": 4, "episodes": 1, "workers": 0}, steps=80, epoch_steps=40, test_episodes=3)
    return train(config, tmp_path / "run", progress=False)


def test_a_short_navigate_run_logs_the_navigation_metrics(tmp_path):
    run = _short_run(tmp_path, "sequence")
    rows = run.read_log()
    assert [int(r["train/steps"]) for r in rows] == [40, 80]
    for column in ("test/targets_reached/mean", "test/success_rate", "test/final_distance/mean"):
        assert np.isfinite(float(rows[-1][column]))
    assert "test/time_to_reach/mean" in rows[-1]
    assert 0 <= float(rows[-1]["test/success_rate"]) <= 1


def test_run_episodes_keeps_evaluate_s_scores_and_adds_the_metrics():
    actor, _ = _actor(NAVIGATE, links=4)
    short = EnvSpec(env="navigate", links=4, time_limit=0.6)
    with torch.no_grad():
        episodes = run_episodes(lambda o: actor(torch.from_numpy(o)).numpy(), short, 3, seed=5)
    assert episodes.scores.shape == (3,) and set(episodes.metrics) == set(short.metric_names)
    assert all(values.shape == (3,) for values in episodes.metrics.values())


def test_ncap_plot_paths_draws_a_png_and_refuses_bad_input(tmp_path, capsys):
    run = _short_run(tmp_path)
    out = tmp_path / "paths.png"
    assert run_cli(paths_main, [str(run.path), "--episodes", "2", "--links", "5", "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "2 episodes:" in capsys.readouterr().out
    assert run_cli(paths_main, [str(tmp_path / "nothing"), "-o", str(out)]) == 2
    assert run_cli(paths_main, [str(run.path), "--episodes", "0", "-o", str(out)]) == 2
    assert run_cli(paths_main, [str(run.path), "-o", str(tmp_path / "paths.txt")]) == 2
    assert "error:" in capsys.readouterr().err


def test_the_wilson_interval_brackets_the_rate():
    low, high = wilson_interval(95, 100)
    assert 0.88 < low < 0.95 < high < 0.98
    assert wilson_interval(0, 10)[0] == 0 and wilson_interval(10, 10)[1] == 1
