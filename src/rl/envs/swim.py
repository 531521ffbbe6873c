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

__all__ = ["Swim", "flatten_observation", "joint_limit"]


def joint_limit(links: int) -> float:
    """Joint range half-width in radians: dm_control builds each hinge with range ±360°/links.

    Args:
        links: The body's links.

    Returns:
        2π / links.

    Examples:
        >>> from rl.envs.swim import joint_limit
        >>> joint_limit(6), joint_limit(4)
        (1.0471975511965976, 1.5707963267948966)
    """
    return 2 * math.pi / links


class Swim(swimmer.Swimmer):
    """Swimmer task rewarding forward speed, in a fluid set (or drawn per episode) by the spec.

    `make_env` builds it for a swim spec; the batched backend (`rl.envs.batched`) runs the same task bit for bit.

    Args:
        spec: The environment: its desired speed and the fluid draws.
        random: The task's RandomState, or a seed for one; None: a random one.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.swim import Swim
        >>> env = make_env(EnvSpec(links=4), seed=0)
        >>> isinstance(env.task, Swim), list(env.reset().observation)
        (True, ['joints', 'body_velocities'])
        >>> env.step(np.full(3, 0.5)).reward  # not yet swimming forward
        0.0
        >>> env.physics.free()
    """

    def __init__(self, spec: EnvSpec, random: np.random.RandomState | int | None = None):
        super().__init__(random=random)
        self.spec = spec

    def initialize_episode(self, physics: swimmer.Physics) -> None:
        """Stock pose and target draws, the target hidden, then the fluid.

        Args:
            physics: The swimmer's physics, at the episode's start.
        """
        super().initialize_episode(physics)
        for name in ("target", "target_default", "target_highlight"):
            physics.named.model.mat_rgba[name, "a"] = 0
        task.draw_medium(physics.model.opt, self.spec.randomize, self.random)
        # where the head velocimeter's y component sits in sensordata: its negative is the forward speed
        self.forward_index = int(physics.model.sensor_adr[physics.model.name2id("head_vel", "sensor")]) + 1

    def get_observation(self, physics: swimmer.Physics) -> collections.OrderedDict[str, np.ndarray]:
        """Body-only observation: no target direction, the task is to swim, not to reach.

        Args:
            physics: The swimmer's physics.

        Returns:
            The joint angles (links - 1) and body velocities (3 per link) by name.
        """
        return collections.OrderedDict(joints=physics.joints(), body_velocities=physics.body_velocities())

    def get_reward(self, physics: swimmer.Physics) -> float:
        """`task.swim_reward` of the head's forward speed.

        Args:
            physics: The swimmer's physics, after the step.

        Returns:
            The step's reward in [0, 1].
        """
        return float(task.swim_reward(-float(physics.data.sensordata[self.forward_index]), self.spec.desired_speed))


def flatten_observation(time_step: dm_env.TimeStep, step_index: int, max_steps: int) -> np.ndarray:
    """Flat float32 observation.

    The task's parts in order (see `EnvSpec.observation_layout`), then the time feature for `step_index`.

    Args:
        time_step: A dm_control time step of `make_env`'s environment.
        step_index: Actions taken in the episode so far.
        max_steps: Actions per episode (`EnvSpec.max_steps`).

    Returns:
        The (obs_size,) float32 observation the policies read.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.swim import flatten_observation
        >>> spec = EnvSpec(links=4)
        >>> env = make_env(spec, seed=0)
        >>> observation = flatten_observation(env.reset(), 0, spec.max_steps)
        >>> observation.shape, observation.dtype, float(observation[-1])
        ((16,), dtype('float32'), -1.0)
        >>> env.physics.free()
    """
    return task.observation(list(time_step.observation.values()), step_index, max_steps)
