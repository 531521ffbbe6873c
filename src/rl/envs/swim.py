"""The seed notebook's swim task: swim forward (head's -y) at `desired_speed` or faster, target hidden.

Also what every task shares: the fluid drawn per episode, and the flat float32 vector the policies read
(the task's observation parts in order, then the time feature).
"""

from __future__ import annotations

import collections
import math

import dm_env
import numpy as np
from dm_control.suite import swimmer

from .spec import EnvSpec


def joint_limit(links: int) -> float:
    """Joint range half-width in radians: dm_control builds each hinge with range ±360°/links."""
    return 2 * math.pi / links


def time_feature(step_index: int, max_steps: int) -> float:
    """Tonic's TimeFeature: -1 at an episode's first observation, +1 at its last (after `max_steps` actions)."""
    return -1.0 + 2.0 * step_index / max_steps


def draw_medium(physics: swimmer.Physics, spec: EnvSpec, random: np.random.RandomState) -> None:
    """This episode's fluid, for the settings `spec` randomizes; drawn after dm_control's own draws, so an
    unrandomized spec sees dm_control's exact random stream."""
    for name, (low, high) in spec.randomize.items():
        setattr(physics.model.opt, name, random.uniform(low, high))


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
        draw_medium(physics, self.spec, self.random)
        # where the head velocimeter's y component sits in sensordata: its negative is the forward speed
        self.forward_index = int(physics.model.sensor_adr[physics.model.name2id("head_vel", "sensor")]) + 1

    def get_observation(self, physics: swimmer.Physics) -> collections.OrderedDict[str, np.ndarray]:
        """Body-only observation: no target direction, the task is to swim, not to reach."""
        return collections.OrderedDict(joints=physics.joints(), body_velocities=physics.body_velocities())

    def get_reward(self, physics: swimmer.Physics) -> float:
        """1 at or above `desired_speed` forward, falling linearly to 0 at standstill or backwards.

        This is dm_control's `tolerance(forward, bounds=(speed, inf), margin=speed, sigmoid='linear',
        value_at_margin=0)` written out with the same float operations, so bit-identical (tested): the library
        call and the named sensor lookup cost ~17 µs of a swimmer's ~84 µs step.
        """
        forward = -float(physics.data.sensordata[self.forward_index])
        speed = self.spec.desired_speed
        if forward >= speed:
            return 1.0
        distance = (speed - forward) / speed
        return 1.0 - distance if abs(distance) < 1 else 0.0


def flatten_observation(time_step: dm_env.TimeStep, step_index: int, max_steps: int) -> np.ndarray:
    """Flat float32 observation: the task's parts in order (see `EnvSpec.observation_layout`), then the time
    feature for `step_index`."""
    parts = [*time_step.observation.values(), [time_feature(step_index, max_steps)]]
    return np.concatenate(parts).astype(np.float32)
