"""The navigate task: dm_control's swimmer target task, with a sequence of targets and per-episode metrics.

The stock `swimmer.Swimmer` draws the pose and a target at random (with odds 0.2 within ±0.3 m of the
origin, else within ±2 m), rewards `tolerance(nose-to-target distance, bounds=(0, radius), margin=5 radius,
sigmoid='long_tail')` (radius 0.1 m) and observes `to_target`, the nose-to-target vector in the head frame
(the head points along its -y, so `to_target[1] < 0` is ahead and `to_target[0] < 0` is on the right).
This task keeps all of that, the first target being dm_control's own draw, and the target stays visible,
so videos show it. A target is *reached* when the nose is within its radius after a step; with
`targets: sequence` a new one is drawn (same boxes and odds) at the start of the next step.

`reward: progress` replaces dm_control's reward (≈ 1 per step within a radius of the target, ≈ 0 beyond a
few radii, so an episode's return mostly counts the steps spent at a close target) by the distance the
step brought the nose nearer its target, in metres, plus `REACH_BONUS` for each reach it counts, and 0 once a
single target is reached (the episode's goal is met; swimming on past it costs nothing). A step measures
both distances to the same target, so over an episode the rewards add up to the initial minus the final
distance (at the reach, or at the end) plus the bonuses, and with `targets: sequence` to the distance covered
towards each target: the return grows with getting to far targets as much as with near ones.
"""

from __future__ import annotations

import collections
import math
from collections.abc import Mapping

import numpy as np
from dm_control.suite import swimmer

from . import task
from .spec import EnvSpec
from .task import REACH_BONUS

__all__ = ["REACH_BONUS", "Navigate", "place_target", "summarize", "target_distance", "target_radius"]


def target_radius(physics: swimmer.Physics) -> float:
    """The target's radius: a reach is the nose within it.

    Args:
        physics: A swimmer's physics.

    Returns:
        The radius in metres (0.1 for dm_control's swimmer).

    Examples:
        >>> from rl.envs.make import make_env
        >>> from rl.envs.navigate import target_radius
        >>> from rl.envs.spec import EnvSpec
        >>> env = make_env(EnvSpec(env="navigate", links=4), seed=0)
        >>> target_radius(env.physics)
        0.1
        >>> env.physics.free()
    """
    return float(physics.named.model.geom_size["target", 0])


def target_distance(physics: swimmer.Physics) -> float:
    """Nose to target in the plane, from the target's model position.

    Right even before the physics has seen a target just moved (`nose_to_target_dist` reads the target's position as of the last
    physics step).

    Args:
        physics: A swimmer's physics.

    Returns:
        The distance in metres.

    Examples:
        >>> from rl.envs.make import make_env
        >>> from rl.envs.navigate import target_distance
        >>> from rl.envs.spec import EnvSpec
        >>> env = make_env(EnvSpec(env="navigate", links=4), seed=0)
        >>> _ = env.reset()
        >>> target_distance(env.physics)
        0.6108940386610714
        >>> env.physics.free()
    """
    return float(np.linalg.norm(physics.named.model.geom_pos["target"][:2] - physics.named.data.geom_xpos["nose"][:2]))


def place_target(physics: swimmer.Physics, random: np.random.RandomState) -> None:
    """Move the target (and its light) to `task.draw_next_target`'s draw.

    Args:
        physics: A swimmer's physics; its model's target moves.
        random: The task's RandomState.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.navigate import place_target, target_distance
        >>> from rl.envs.spec import EnvSpec
        >>> env = make_env(EnvSpec(env="navigate", links=4), seed=0)
        >>> _ = env.reset()
        >>> place_target(env.physics, np.random.RandomState(0))
        >>> env.physics.named.model.geom_pos["target"]
        array([0.86075747, 0.4110535 , 0.05      ])
        >>> target_distance(env.physics)  # never within two radii of the nose
        0.9783490869755189
        >>> env.physics.free()
    """
    xy = task.draw_next_target(random, physics.named.data.geom_xpos["nose"][:2], target_radius(physics))
    physics.named.model.geom_pos["target"][:2] = xy
    physics.named.model.light_pos["target_light"][:2] = xy


class Navigate(swimmer.Swimmer):
    """Reach the target (dm_control's reward and draws), in a fluid set or drawn per episode by the spec.

    `make_env` builds it for a navigate spec; the batched backend (`rl.envs.batched`) runs the same task bit for bit.

    Args:
        spec: The environment: its target mode, reward and fluid draws.
        random: The task's RandomState, or a seed for one; None: a random one.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.navigate import Navigate
        >>> from rl.envs.spec import EnvSpec
        >>> env = make_env(EnvSpec(env="navigate", targets="sequence", reward="progress", links=4), seed=0)
        >>> isinstance(env.task, Navigate), list(env.reset().observation)
        (True, ['joints', 'body_velocities', 'to_target'])
        >>> env.step(np.full(3, 0.5)).reward  # metres gained towards the target
        -0.00042...
        >>> env.task.episode_metrics(env.physics)
        {'targets_reached': 0.0, 'time_to_reach': nan, 'final_distance': 0.6113...}
        >>> env.physics.free()
    """

    def __init__(self, spec: EnvSpec, random: np.random.RandomState | int | None = None):
        super().__init__(random=random)
        self.spec = spec
        self.steps, self.targets_reached, self.first_reach_step, self.replace_target = 0, 0, None, False
        self.distance_before, self.progress = math.nan, 0.0

    def initialize_episode(self, physics: swimmer.Physics) -> None:
        """Stock pose and target draws first (the same random stream as dm_control's), then the fluid.

        Args:
            physics: The swimmer's physics, at the episode's start.
        """
        super().initialize_episode(physics)
        task.draw_medium(physics.model.opt, self.spec.randomize, self.random)
        self.steps, self.targets_reached, self.first_reach_step, self.replace_target = 0, 0, None, False

    def before_step(self, action: np.ndarray, physics: swimmer.Physics) -> None:
        """Place a new target if the last was reached, and note the distance before the step.

        Args:
            action: The step's controls.
            physics: The swimmer's physics.
        """
        if self.replace_target:
            place_target(physics, self.random)
            self.replace_target = False
        self.distance_before = target_distance(physics)
        super().before_step(action, physics)

    def after_step(self, physics: swimmer.Physics) -> None:
        """Count a reach; the reward and observation of this step still see the reached target.

        Args:
            physics: The swimmer's physics, after the step.
        """
        super().after_step(physics)
        self.steps += 1
        targets = self.spec.targets
        pending, reached = task.reaches(physics.nose_to_target_dist(), target_radius(physics), self.targets_reached,
                                        targets)
        if reached:  # the counters change only then (`replace_target` is False since `before_step`)
            count, first, replace = task.count_reaches(self.targets_reached, self.first_reach_step or 0, self.steps,
                                                       reached, targets)
            self.targets_reached, self.first_reach_step, self.replace_target = int(count), int(first), bool(replace)
        self.progress = float(task.progress(self.distance_before, target_distance(physics), pending, reached))

    def get_reward(self, physics: swimmer.Physics) -> float:
        """dm_control's nearness to the target, or with `reward: progress` this step's progress (module doc).

        Args:
            physics: The swimmer's physics, after the step.

        Returns:
            The step's reward.
        """
        if self.spec.reward == "progress":
            return self.progress
        return task.target_reward(physics.nose_to_target_dist(), target_radius(physics))

    def get_observation(self, physics: swimmer.Physics) -> collections.OrderedDict[str, np.ndarray]:
        """Swim's parts, then the target: the flat layout keeps the time feature last for every task.

        Args:
            physics: The swimmer's physics.

        Returns:
            The joint angles, body velocities and nose-to-target vector (head frame) by name.
        """
        return collections.OrderedDict(joints=physics.joints(), body_velocities=physics.body_velocities(),
                                       to_target=physics.nose_to_target())

    def episode_metrics(self, physics: swimmer.Physics) -> dict[str, float]:
        """The episode so far, by `EnvSpec.metric_names`: read it at the last step, before the reset.

        Args:
            physics: The swimmer's physics.

        Returns:
            Targets reached, seconds to the first reach (NaN: none), the final distance to the target.
        """
        metrics = task.navigate_metrics(self.targets_reached, self.first_reach_step or 0, physics.nose_to_target_dist())
        return {name: float(value) for name, value in metrics.items()}


def summarize(metrics: Mapping[str, np.ndarray], prefix: str) -> dict[str, float]:
    """Log columns for finished episodes' metrics (empty for tasks without any).

    Mean targets reached, the success rate (share of episodes reaching a target), mean seconds to the first reach over the
    episodes that reached one (NaN if none did), mean final distance.

    Args:
        metrics: Finished episodes' metrics by `EnvSpec.metric_names`, one array entry per episode.
        prefix: The columns' prefix ('train', 'test').

    Returns:
        The log columns by name; empty when no episode finished.

    Examples:
        >>> import math
        >>> import numpy as np
        >>> from rl.envs.navigate import summarize
        >>> summarize({"targets_reached": np.array([2.0, 0.0, 1.0]), "time_to_reach": np.array([3.6, math.nan, 9.0]),
        ...            "final_distance": np.array([0.4, 1.5, 0.05])}, "test")
        {'test/targets_reached/mean': 1.0, 'test/success_rate': 0.666..., 'test/time_to_reach/mean': 6.3,
         'test/final_distance/mean': 0.65}
    """
    if not metrics or not len(metrics["targets_reached"]):
        return {}
    times = metrics["time_to_reach"][np.isfinite(metrics["time_to_reach"])]
    return {
        f"{prefix}/targets_reached/mean": float(metrics["targets_reached"].mean()),
        f"{prefix}/success_rate": float((metrics["targets_reached"] > 0).mean()),
        f"{prefix}/time_to_reach/mean": float(times.mean()) if times.size else math.nan,
        f"{prefix}/final_distance/mean": float(metrics["final_distance"].mean()),
    }
