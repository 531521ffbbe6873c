"""The batched MuJoCo backend.

A batch of dm_control swimmers stepped straight in MuJoCo, the tasks computed as numpy over the whole batch.

A dm_control `control.Environment` spends ~15-25 µs of Python per step around ~55 µs of physics (6 links); this
backend keeps the physics and drops the layers. Each swimmer owns an `MjModel` (a copy of one compiled model, so
its fluid and target are fields of its own) and an `MjData`. A control step sets the controls, calls MuJoCo in
dm_control's order (`mj_step2`, `mj_step` n - 1 times, `mj_step1`, so observations see the new state; sensors
off until that last `mj_step1`, since nothing reads them in between and they never feed back into the dynamics:
4-7% less per step), gathers each swimmer's `qpos` and `sensordata` into one array, and measures from those
arrays at once what `rl.envs.task` turns into every observation, reward and reach. Episodes start exactly as
`Swim` and `Navigate` start them: the same RandomState calls in the same order, and the same two
actuation-free `mj_forward` calls of dm_control's `reset_context`.

Bit for bit with dm_control (tests/rl/test_batched.py): the same MuJoCo dynamics on the same model, the same
draws, and the same task functions on the same measurements. The nose-to-target vector in the head frame
and its length use `np.matmul`, which rounds like dm_control's `ndarray.dot` on each row (an einsum or a
written-out sum does not, in about 8% of rows); the head's axes and the nose and target positions are read
from the model's own sensors (`head_xaxis`, `head_yaxis`, `nose_pos`, `target_pos`), which copy `xmat` and
`geom_xpos`.

Why a Python loop over MjData, not `mujoco.rollout`: on this 2-core machine, one thread, 6 links, the loop
stepped 15.9-16.8k swimmer steps/s for 8-64 swimmers against Rollout's 14.9-15.5k (one call per control step,
16 substeps for the final sensors), and Rollout restarts each call from a state vector, which cannot carry
dm_control's split step.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np
from dm_control.rl import control
from dm_control.suite import swimmer

from . import task
from .spec import CONTROL_TIMESTEP, MEDIUM, EnvSpec
from .state import physics_state, random_state, restore_physics, restore_random

__all__ = ["SwimmerBatch", "swimmer_model"]

_NOSE, _TARGET, _XAXIS, _YAXIS = slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 12)  # the swimmer's first sensors
_VELOCITIES = 12  # sensordata[12:]: a velocimeter and a gyro per body, as dm_control's Physics.body_velocities
_UNACTUATED = int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
_HINGE, _SLIDE = int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)


def swimmer_model(spec: EnvSpec) -> mujoco.MjModel:
    """dm_control's swimmer of `spec.links` bodies, in the spec's fixed fluid (as `make_env` builds it).

    Args:
        spec: The environment: its links and fixed viscosity or density.

    Returns:
        The compiled MuJoCo model.

    Examples:
        >>> from rl.envs.batched import swimmer_model
        >>> from rl.envs.spec import EnvSpec
        >>> model = swimmer_model(EnvSpec(links=4, viscosity=0.1))
        >>> model.nu, model.opt.viscosity, model.opt.density
        (3, 0.1, 3000.0)
    """
    xml, assets = swimmer.get_model_and_assets(spec.links)
    model = mujoco.MjModel.from_xml_string(xml, assets)
    for name in MEDIUM:
        if getattr(spec, name) is not None:
            setattr(model.opt, name, getattr(spec, name))
    return model


def _joint_draws(model: mujoco.MjModel) -> list[tuple[int, float, float]]:
    """(qpos address, low, high) per joint, as dm_control's `randomize_limited_and_rotational_joints` draws them.

    A limited hinge within its range, a free hinge within ±π, a free slide not at all.
    """
    draws = []
    for joint in range(model.njnt):
        kind, address = int(model.jnt_type[joint]), int(model.jnt_qposadr[joint])
        if kind not in (_HINGE, _SLIDE):
            raise ValueError(f"joint {joint} is neither a hinge nor a slide: not dm_control's swimmer")
        if model.jnt_limited[joint]:
            low, high = model.jnt_range[joint]
            draws.append((address, low, high))
        elif kind == _HINGE:
            draws.append((address, -np.pi, np.pi))
    return draws


def _forward_unactuated(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """dm_control's `with model.disable('actuation'): forward()`, as its reset runs it."""
    flags = model.opt.disableflags
    model.opt.disableflags = flags | _UNACTUATED
    mujoco.mj_forward(model, data)
    model.opt.disableflags = flags


def _norm(vectors: np.ndarray) -> np.ndarray:
    """Row lengths, rounded as `np.linalg.norm` rounds one row (its `x.dot(x)`)."""
    return np.sqrt(np.matmul(vectors[:, None, :], vectors[:, :, None])[:, 0, 0])


class SwimmerBatch:
    """`len(seeds)` swimmers of one spec; swimmer k draws its episodes like `make_env(spec, seeds[k])`.

    The caller starts episodes (`reset`), steps all swimmers at once (`step`) and reads `observations`;
    `steps` counts each episode's actions, and an episode is over at `spec.max_steps`, as dm_control ends it.
    `VectorEnv` steps it for the `mujoco` backend (episode ends, resets, scores).

    Args:
        spec: The environment, the same for every swimmer.
        seeds: One seed per swimmer, for its task's RandomState.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.batched import SwimmerBatch
        >>> from rl.envs.spec import EnvSpec
        >>> batch = SwimmerBatch(EnvSpec(env="navigate", links=4), seeds=[0, 1, 2])
        >>> batch.reset(range(3))
        >>> batch.observations().shape
        (3, 18)
        >>> batch.step(np.full((3, 3), 0.5))  # swimmer 0's reward is make_env(spec, 0)'s
        array([0.09604356, 0.48367263, 0.01863819])
        >>> batch.steps
        array([1, 1, 1])
    """

    def __init__(self, spec: EnvSpec, seeds: Sequence[int]):
        self.spec, self.n = spec, len(seeds)
        model = swimmer_model(spec)
        self.models = [copy.copy(model) for _ in seeds]
        self.datas = [mujoco.MjData(m) for m in self.models]
        self.randoms = [np.random.RandomState(seed) for seed in seeds]
        self.n_substeps = control.compute_n_steps(CONTROL_TIMESTEP, model.opt.timestep)
        self._draws = _joint_draws(model)
        self._target = model.geom("target").id
        self._light = model.light("target_light").id
        self._radius = model.geom_size[self._target, 0]
        # where the head velocimeter's y component sits in sensordata: its negative is the forward speed
        self._forward = int(model.sensor_adr[model.sensor("head_vel").id]) + 1
        # each swimmer's qpos and sensordata side by side, so that an observation's physics is one gather (`observed`)
        self._physics = np.zeros((self.n, model.nq + model.nsensordata))
        self.qpos, self.sensors = self._physics[:, : model.nq], self._physics[:, model.nq :]
        velocities = _VELOCITIES + np.arange(model.nsensordata - _VELOCITIES).reshape(-1, 6)[:, [0, 1, 5]].ravel()
        self._observed = np.concatenate([np.arange(3, model.nq), model.nq + velocities])  # joint angles, velocities
        self.targets = np.zeros((self.n, 2))  # each model's target position (x, y)
        self.steps = np.zeros(self.n, dtype=np.int64)
        # the navigate task's counters (Navigate's attributes, one entry per swimmer)
        self.targets_reached = np.zeros(self.n, dtype=np.int64)
        self.first_reach_step = np.zeros(self.n, dtype=np.int64)  # 0: no reach yet
        self.replace_target = np.zeros(self.n, dtype=bool)
        self.distance_before = np.full(self.n, math.nan)
        self.progress = np.zeros(self.n)
        # each swimmer's arrays that a step touches, as views made once (an MjData attribute makes a new view per read);
        # MuJoCo counts its warnings in `warning.number`, compared as bytes with none (cheaper than `.any()`)
        self._views = [(m.opt, d.ctrl, d.qpos, d.sensordata, d.warning.number)
                       for m, d in zip(self.models, self.datas, strict=True)]
        # sensors read only what the last substep's `mj_step1` leaves: the substeps before it skip them
        self._flags = int(model.opt.disableflags)
        self._flags_without_sensors = self._flags | int(mujoco.mjtDisableBit.mjDSBL_SENSOR)
        self._no_warnings = bytes(self._views[0][4].nbytes)

    def reset(self, rows: Sequence[int]) -> None:
        """Start a new episode for each swimmer in `rows`: pose, target and fluid drawn as dm_control does.

        Args:
            rows: The swimmers' indices.
        """
        for k in rows:
            model, data, random = self.models[k], self.datas[k], self.randoms[k]
            mujoco.mj_resetData(model, data)
            _forward_unactuated(model, data)
            for address, low, high in self._draws:
                data.qpos[address] = random.uniform(low, high)
            self._place(k, task.draw_target(random))
            task.draw_medium(model.opt, self.spec.randomize, random)
            _forward_unactuated(model, data)
            self._gather(k)
        self.steps[rows] = 0
        self.targets_reached[rows], self.first_reach_step[rows], self.replace_target[rows] = 0, 0, False

    def _place(self, k: int, xy: np.ndarray) -> None:
        self.models[k].geom_pos[self._target, :2] = xy
        self.models[k].light_pos[self._light, :2] = xy
        self.targets[k] = xy

    def _gather(self, k: int) -> None:
        _, _, qpos, sensors, _ = self._views[k]
        self.qpos[k], self.sensors[k] = qpos, sensors

    def step(self, actions: np.ndarray) -> np.ndarray:
        """Apply (n, action_size) float64 controls for one control step; returns the (n,) float64 rewards.

        Args:
            actions: (n, action_size) controls, already in [-1, 1].

        Returns:
            (n,) float64 rewards of the step.

        Raises:
            PhysicsError: MuJoCo warned for a swimmer (an unstable state), as dm_control's environment raises.
        """
        navigate = self.spec.env == "navigate"
        if navigate:
            self._before_step()
        views = zip(self.models, self.datas, self._views, strict=True)
        for k, (model, data, (options, ctrl, qpos, sensors, warnings)) in enumerate(views):
            ctrl[:] = actions[k]
            options.disableflags = self._flags_without_sensors
            mujoco.mj_step2(model, data)
            mujoco.mj_step(model, data, self.n_substeps - 1)
            options.disableflags = self._flags
            mujoco.mj_step1(model, data)
            if warnings.tobytes() != self._no_warnings:
                self._diverged(k)
            self.qpos[k], self.sensors[k] = qpos, sensors
        self.steps += 1
        return self._after_step() if navigate else self._swim_reward()

    def _diverged(self, k: int) -> None:
        """dm_control's `check_invalid_state`: a MuJoCo warning (an unstable state) ends the run."""
        names = [name for name, count in zip(mujoco.mjtWarning.__members__, self._views[k][4], strict=False) if count]
        raise control.PhysicsError(f"swimmer {k}: MuJoCo warned {', '.join(names)} (the physics state is invalid)")

    def _swim_reward(self) -> np.ndarray:
        """`Swim.get_reward` over the batch."""
        return task.swim_reward(-self.sensors[:, self._forward], self.spec.desired_speed)

    def _target_distance(self) -> np.ndarray:
        """`navigate.target_distance`: nose to the model's target position, in the plane."""
        return _norm(self.targets - self.sensors[:, _NOSE][:, :2])

    def _before_step(self) -> None:
        """`Navigate.before_step`: a target reached last step is replaced, then the distance to beat is measured."""
        for k in np.flatnonzero(self.replace_target):
            self._place(k, task.draw_next_target(self.randoms[k], self.sensors[k, _NOSE][:2], self._radius))
        self.replace_target[:] = False
        self.distance_before = self._target_distance()

    def _after_step(self) -> np.ndarray:
        """`Navigate.after_step` and `get_reward`: count reaches, measure progress, reward by `spec.reward`."""
        distance, targets = _norm(self.to_target()), self.spec.targets
        pending, reached = task.reaches(distance, self._radius, self.targets_reached, targets)
        self.targets_reached, self.first_reach_step, self.replace_target = task.count_reaches(
            self.targets_reached, self.first_reach_step, self.steps, reached, targets)
        self.progress = task.progress(self.distance_before, self._target_distance(), pending, reached)
        return self.progress if self.spec.reward == "progress" else task.target_reward(distance, self._radius)

    def to_target(self) -> np.ndarray:
        """dm_control's `nose_to_target` per swimmer, (n, 2): the nose-to-target vector in the head frame.

        Returns:
            (n, 2) float64 vectors, in metres.
        """
        offset = self.sensors[:, _TARGET] - self.sensors[:, _NOSE]
        head = np.stack([self.sensors[:, _XAXIS], self.sensors[:, _YAXIS]], axis=2)  # xmat's first two columns
        return np.matmul(offset[:, None, :], head)[:, 0]

    def observations(self) -> np.ndarray:
        """(n, obs_size) float32, laid out as `EnvSpec.observation_layout`, time feature from `steps`.

        Returns:
            Every swimmer's flat observation now.
        """
        parts = [self._physics[:, self._observed]]
        if self.spec.env == "navigate":
            parts.append(self.to_target())
        return task.observation(parts, self.steps, self.spec.max_steps)

    def episode_metrics(self) -> np.ndarray:
        """(n, len(spec.metric_names)) float64: `Navigate.episode_metrics` of each swimmer's episode so far.

        Returns:
            One row per swimmer (no columns for the swim task).
        """
        if self.spec.env != "navigate":
            return np.empty((self.n, 0))
        metrics = task.navigate_metrics(self.targets_reached, self.first_reach_step, _norm(self.to_target()))
        return np.stack(list(metrics.values()), axis=1)

    def state(self, k: int) -> dict[str, Any]:
        """Swimmer k mid-episode, in `rl.envs.state`'s format: a dm_control environment can load it, and back.

        Args:
            k: The swimmer's index.

        Returns:
            `env_state`'s data for that swimmer.
        """
        if self.spec.env == "navigate":
            task_state = {"steps": int(self.steps[k]), "targets_reached": int(self.targets_reached[k]),
                    "first_reach_step": int(self.first_reach_step[k]) or None,
                    "replace_target": bool(self.replace_target[k]), "distance_before": float(self.distance_before[k]),
                    "progress": float(self.progress[k])}
        else:
            task_state = {"forward_index": self._forward}
        return {**physics_state(self.models[k], self.datas[k]), "step_count": int(self.steps[k]),
                "reset_next_step": False, "random": random_state(self.randoms[k]), "task": task_state}

    def load_state(self, k: int, state: dict[str, Any]) -> None:
        """Put swimmer `k` back in a checkpointed state (physics, RNG, task).

        Args:
            k: The swimmer's index.
            state: `state`'s (or `env_state`'s) data for a swimmer of the same spec.

        Raises:
            ValueError: The state is between two episodes (a dm_control environment's after its last step).
        """
        if state["reset_next_step"]:
            raise ValueError(f"swimmer {k}'s state is between episodes; VectorEnv states never are")
        restore_physics(self.models[k], self.datas[k], state)
        restore_random(self.randoms[k], state["random"])
        self.targets[k] = self.models[k].geom_pos[self._target, :2]
        self.steps[k] = state["step_count"]
        self._gather(k)
        if self.spec.env == "navigate":
            task_state = state["task"]
            self.targets_reached[k], self.first_reach_step[k] = task_state["targets_reached"], task_state["first_reach_step"] or 0
            self.replace_target[k], self.distance_before[k] = task_state["replace_target"], task_state["distance_before"]
            self.progress[k] = task_state["progress"]
