"""The tasks' arithmetic and draws, written once for both physics backends.

A backend measures the swimmer (the forward speed, the nose-to-target distances and vector, the body's
joint angles and velocities): dm_control's `Physics` for `Swim` and `Navigate`, the batch's sensor arrays
for `rl.envs.batched`. What the task makes of those measurements is here: the flat observation and its
time feature, the swim and navigate rewards, the reach bookkeeping, the navigate metrics, the target and
fluid draws. Every function takes one swimmer's numbers or arrays with one entry per swimmer, so both
backends run the same float operations and agree bit for bit (tests/rl/test_batched.py).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, TypeVar

import numpy as np
from dm_control.utils import rewards

from .spec import CONTROL_TIMESTEP, NAVIGATION_METRICS

__all__ = ["CLOSE_BOX", "CLOSE_ODDS", "FAR_BOX", "REACH_BONUS", "count_reaches", "draw_medium", "draw_next_target",
           "draw_target", "navigate_metrics", "observation", "progress", "reaches", "retime", "swim_reward", "target_reward",
           "time_feature"]

CLOSE_ODDS, CLOSE_BOX, FAR_BOX = 0.2, 0.3, 2.0  # dm_control's target draw: Swimmer.initialize_episode
REACH_BONUS = 1.0  # reward: progress, per counted reach (about the distance the 6-link swimmer covers in 12 s)

Value = TypeVar("Value", float, np.ndarray)  # one swimmer's number, or an array with one entry per swimmer


def time_feature(steps: Value, max_steps: int) -> Value:
    """Tonic's TimeFeature: -1 at an episode's first observation, +1 at its last (after `max_steps` actions).

    Args:
        steps: Actions taken in the episode so far.
        max_steps: Actions per episode (`EnvSpec.max_steps`).

    Returns:
        -1 + 2 steps / max_steps, a number or an array like `steps`.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import time_feature
        >>> time_feature(0, 1000), time_feature(500, 1000)
        (-1.0, 0.0)
        >>> time_feature(np.array([0, 250, 1000]), 1000)
        array([-1. , -0.5,  1. ])
    """
    return -1.0 + 2.0 * steps / max_steps


def observation(parts: Sequence[np.ndarray], steps: int | np.ndarray, max_steps: int) -> np.ndarray:
    """The flat float32 observation (`EnvSpec.observation_layout`).

    The task's parts in order along the last axis, then the time feature for `steps` actions into the episode.

    Args:
        parts: The task's measurements in layout order (joints, body velocities, for navigate the target), each
            (..., size).
        steps: Actions taken in the episode so far: one number, or one per row of the parts.
        max_steps: Actions per episode.

    Returns:
        The parts and the time feature side by side, float32 (..., obs_size).

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import observation
        >>> observation([np.array([0.1, -0.2]), np.array([1.0, 2.0, 3.0])], 0, 1000)
        array([ 0.1, -0.2,  1. ,  2. ,  3. , -1. ], dtype=float32)
        >>> observation([np.zeros((2, 2))], np.array([0, 10]), 100)
        array([[ 0. ,  0. , -1. ],
               [ 0. ,  0. , -0.8]], dtype=float32)
    """
    time = np.asarray(time_feature(steps, max_steps))[..., None]
    return np.concatenate([*parts, time], axis=-1, dtype=np.float32)


def retime(observations: np.ndarray, max_steps: int, trained_steps: int) -> np.ndarray:
    """Observations of `max_steps`-long episodes, retimed to the time feature of `trained_steps`-long ones.

    Float32 as the environment makes it: a network that reads the feature (the MLP actor) then sees at step s what it saw at step
    s in training, so a shorter episode is exactly the start of a longer one.

    The step index is exact: the float32 feature carries it to far under half a step for any practical length.
    Past `trained_steps` the feature runs beyond 1, the time the network never saw (it extrapolates).

    Args:
        observations: Flat observations (..., obs_size), the time feature last.
        max_steps: The length of the episodes they come from.
        trained_steps: The length of the episodes the network trained on.

    Returns:
        A float32 copy, the time feature re-expressed for `trained_steps`-long episodes.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import observation, retime
        >>> step_100 = observation([np.zeros(2)], 100, 1000)
        >>> retime(step_100, 1000, 500)  # step 100 of a 500-step episode
        array([ 0. ,  0. , -0.6], dtype=float32)
    """
    steps = np.rint((observations[..., -1].astype(np.float64) + 1.0) * (max_steps / 2))
    retimed = np.array(observations, dtype=np.float32)
    retimed[..., -1] = time_feature(steps, trained_steps)
    return retimed


def draw_medium(options: Any, randomize: Mapping[str, tuple[float, float]], random: np.random.RandomState) -> None:
    """Draw this episode's fluid into a model's `opt`, for the settings `randomize` ranges over.

    Drawn after dm_control's own draws, so an unrandomized spec sees dm_control's exact random stream.

    Args:
        options: A MuJoCo model's `opt` (anything with `viscosity` and `density` attributes).
        randomize: `EnvSpec.randomize`: (low, high) per fluid setting to draw.
        random: The task's RandomState.

    Examples:
        >>> import numpy as np
        >>> from types import SimpleNamespace
        >>> from rl.envs.task import draw_medium
        >>> options = SimpleNamespace(viscosity=0.0, density=3000.0)
        >>> draw_medium(options, {"viscosity": (0.0, 0.2)}, np.random.RandomState(0))
        >>> options
        namespace(viscosity=0.1097..., density=3000.0)
    """
    for name, (low, high) in randomize.items():
        setattr(options, name, random.uniform(low, high))


def draw_target(random: np.random.RandomState) -> np.ndarray:
    """A target position (x, y), as dm_control's `Swimmer.initialize_episode` draws it.

    Within ±`CLOSE_BOX` m of the origin with odds `CLOSE_ODDS`, else within ±`FAR_BOX` m.

    Args:
        random: The task's RandomState.

    Returns:
        The target's (x, y), in metres.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import draw_target
        >>> draw_target(np.random.RandomState(0))
        array([0.86075747, 0.4110535 ])
    """
    box = CLOSE_BOX if random.rand() < CLOSE_ODDS else FAR_BOX
    return random.uniform(-box, box, size=2)


def draw_next_target(random: np.random.RandomState, nose: np.ndarray, radius: float) -> np.ndarray:
    """The next target of a sequence.

    Dm_control's draw, at least two radii from the nose (a target that appears on the nose would count as reached for nothing).

    Args:
        random: The task's RandomState.
        nose: The nose's (x, y).
        radius: The target's radius.

    Returns:
        The new target's (x, y), more than 2 radii from the nose.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import draw_next_target
        >>> draw_next_target(np.random.RandomState(0), nose=np.zeros(2), radius=0.1)
        array([0.86075747, 0.4110535 ])
    """
    while True:
        xy = draw_target(random)
        if np.linalg.norm(xy - nose) > 2 * radius:
            return xy


def swim_reward(forward: Value, speed: float) -> Value:
    """1 at or above `speed` forward, falling linearly to 0 at standstill or backwards.

    This is dm_control's `tolerance(forward, bounds=(speed, inf), margin=speed, sigmoid='linear',
    value_at_margin=0)` with the same float operations, so bit-identical (tested), and cheaper: the library
    call and the named sensor lookup cost ~17 µs of a swimmer's ~84 µs step.

    Args:
        forward: The head's forward speed (m/s): a number, or an array with one per swimmer.
        speed: The desired speed (`EnvSpec.desired_speed`).

    Returns:
        The reward in [0, 1], like `forward`.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import swim_reward
        >>> swim_reward(np.array([-0.1, 0.0, 0.05, 0.2]), 0.1)
        array([0. , 0. , 0.5, 1. ])
    """
    return np.minimum(np.maximum(1.0 - (speed - forward) / speed, 0.0), 1.0)


def target_reward(distance: Value, radius: float) -> Value:
    """dm_control's target reward: nearness of the nose to the target, 1 within its radius.

    Args:
        distance: Nose to target (m): a number, or an array with one per swimmer.
        radius: The target's radius.

    Returns:
        The reward in [0, 1], falling with a long tail over 5 radii beyond the target's.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import target_reward
        >>> target_reward(np.array([0.05, 0.2, 1.0]), 0.1)
        array([1.        , 0.73529412, 0.0331565 ])
    """
    return rewards.tolerance(distance, bounds=(0, radius), margin=5 * radius, sigmoid="long_tail")


def reaches(distance: Value, radius: float, targets_reached: Value, targets: str) -> tuple[Value, Value]:
    """(pending, reached).

    Whether a step can count a reach (always for a sequence, else until the first one), and whether it does (the nose within the
    target's radius after the step).

    Args:
        distance: Nose to target after the step.
        radius: The target's radius.
        targets_reached: Reaches counted in the episode before the step.
        targets: `EnvSpec.targets`: 'single' or 'sequence'.

    Returns:
        (pending, reached), booleans like `distance`.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import reaches
        >>> reaches(np.array([0.05, 0.05, 0.3]), 0.1, np.array([0, 1, 0]), "single")
        (array([ True, False,  True]), array([ True, False, False]))
    """
    pending = (targets_reached == 0) | (targets == "sequence")
    return pending, pending & (distance <= radius)


def count_reaches(targets_reached: Value, first_reach_step: Value, steps: Value, reached: Value,
                  targets: str) -> tuple[Value, Value, Value]:
    """The reach counters after a step.

    (targets reached, step of the first reach (0: none yet), whether the next step starts by drawing a new target).

    Args:
        targets_reached: Reaches counted before the step.
        first_reach_step: The step of the first reach; 0: none yet.
        steps: Actions taken in the episode, this step included.
        reached: Whether this step reached the target (`reaches`).
        targets: `EnvSpec.targets`: 'single' or 'sequence'.

    Returns:
        (targets reached, first reach step, replace the target), like the arguments.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import count_reaches
        >>> count_reaches(np.array([0, 1, 0]), np.array([0, 40, 0]), np.array([120, 120, 120]),
        ...               np.array([True, True, False]), "sequence")
        (array([1, 2, 0]), array([120,  40,   0]), array([ True,  True, False]))
    """
    first = np.where(reached & (first_reach_step == 0), steps, first_reach_step)
    return targets_reached + reached, first, reached & (targets == "sequence")


def progress(distance_before: Value, distance_after: Value, pending: Value, reached: Value) -> Value:
    """`reward: progress`.

    The distance a step brought the nose nearer its target plus `REACH_BONUS` per reach, 0 once a single target is reached (see
    `rl.envs.navigate`).

    Args:
        distance_before: Nose to target before the step.
        distance_after: Nose to the same target after it.
        pending: Whether the step could count a reach (`reaches`).
        reached: Whether it did.

    Returns:
        The step's reward, like the distances.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import progress
        >>> progress(np.array([1.0, 0.5, 0.2]), np.array([0.9, 0.08, 0.1]), np.array([True, True, False]),
        ...          np.array([False, True, False]))
        array([0.1 , 1.42, 0.  ])
    """
    return np.where(pending, distance_before - distance_after + REACH_BONUS * reached, 0.0)


def navigate_metrics(targets_reached: Value, first_reach_step: Value, final_distance: Value) -> dict[str, Value]:
    """An episode's metrics so far, by `EnvSpec.metric_names`; `first_reach_step` 0 for no reach yet.

    Args:
        targets_reached: Reaches counted in the episode.
        first_reach_step: The step of the first reach; 0: none yet.
        final_distance: Nose to target now.

    Returns:
        float64 values by metric name; `time_to_reach` in seconds, NaN for no reach.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.task import navigate_metrics
        >>> navigate_metrics(np.array([2, 0]), np.array([120, 0]), np.array([0.4, 1.5]))
        {'targets_reached': array([2., 0.]), 'time_to_reach': array([3.6, nan]), 'final_distance': array([0.4, 1.5])}
    """
    first = np.where(first_reach_step > 0, first_reach_step * CONTROL_TIMESTEP, math.nan)
    values = (np.asarray(targets_reached, dtype=np.float64), first, np.asarray(final_distance, dtype=np.float64))
    return dict(zip(NAVIGATION_METRICS, values, strict=True))
