"""The seed notebook's swim task on dm_control.

Swim forward (head's -y) at `desired_speed` or faster, target hidden; its reward and the flat float32 vector the policies read are
`rl.envs.task`'s.
"""

from __future__ import annotations

import collections
import math

import dm_env
import numpy as np
from dm_control.suite import swimmer

from . import task
from .spec import EnvSpec


def joint_limit(links: int) -> float:
    """Joint range half-width in radians: dm_control builds each hinge with range ±360°/links."""
    return 2 * math.pi / links


class Swim(swimmer.Swimmer):
    """Swimmer task rewarding forward speed, in a fluid set (or drawn per episode) by the spec."""

    def __init__(self, spec: EnvSpec, random: np.random.RandomState | int | None = None):
        super().__init__(random=random)
        self.spec = spec

    def initialize_episode(self, physics: swimmer.Physics) -> None:
        """Stock pose and target draws, the target hidden, then the fluid."""
        super().initialize_episode(physics)
        for name in ("target", "target_default", "target_highlight"):
            physics.named.model.mat_rgba[name, "a"] = 0
        task.draw_medium(physics.model.opt, self.spec.randomize, self.random)
        # where the head velocimeter's y component sits in sensordata: its negative is the forward speed
        self.forward_index = int(physics.model.sensor_adr[physics.model.name2id("head_vel", "sensor")]) + 1

    def get_observation(self, physics: swimmer.Physics) -> collections.OrderedDict[str, np.ndarray]:
        """Body-only observation: no target direction, the task is to swim, not to reach."""
        return collections.OrderedDict(joints=physics.joints(), body_velocities=physics.body_velocities())

    def get_reward(self, physics: swimmer.Physics) -> float:
        """`task.swim_reward` of the head's forward speed."""
        return float(task.swim_reward(-float(physics.data.sensordata[self.forward_index]), self.spec.desired_speed))


def flatten_observation(time_step: dm_env.TimeStep, step_index: int, max_steps: int) -> np.ndarray:
    """Flat float32 observation.

    The task's parts in order (see `EnvSpec.observation_layout`), then the time feature for `step_index`.
    """
    return task.observation(list(time_step.observation.values()), step_index, max_steps)
