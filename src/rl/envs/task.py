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

CLOSE_ODDS, CLOSE_BOX, FAR_BOX = 0.2, 0.3, 2.0  # dm_control's target draw: Swimmer.initialize_episode
REACH_BONUS = 1.0  # reward: progress, per counted reach (about the distance the 6-link swimmer covers in 12 s)

Value = TypeVar("Value", float, np.ndarray)  # one swimmer's number, or an array with one entry per swimmer


def time_feature(steps: Value, max_steps: int) -> Value:
    """Tonic's TimeFeature: -1 at an episode's first observation, +1 at its last (after `max_steps` actions)."""
    return -1.0 + 2.0 * steps / max_steps


def observation(parts: Sequence[np.ndarray], steps: int | np.ndarray, max_steps: int) -> np.ndarray:
    """The flat float32 observation (`EnvSpec.observation_layout`).

    The task's parts in order along the last axis, then the time feature for `steps` actions into the episode.
    """
    time = np.asarray(time_feature(steps, max_steps))[..., None]
    return np.concatenate([*parts, time], axis=-1, dtype=np.float32)


def retime(observations: np.ndarray, max_steps: int, trained_steps: int) -> np.ndarray:
    """Observations of `max_steps`-long episodes, retimed to the time feature of `trained_steps`-long ones.

    Float32 as the environment makes it: a network that reads the feature (the MLP actor) then sees at step s what it saw at step
    s in training, so a shorter episode is exactly the start of a longer one.

    The step index is exact: the float32 feature carries it to far under half a step for any practical length.
    Past `trained_steps` the feature runs beyond 1, the time the network never saw (it extrapolates).
    """
    steps = np.rint((observations[..., -1].astype(np.float64) + 1.0) * (max_steps / 2))
    retimed = np.array(observations, dtype=np.float32)
    retimed[..., -1] = time_feature(steps, trained_steps)
    return retimed


def draw_medium(options: Any, randomize: Mapping[str, tuple[float, float]], random: np.random.RandomState) -> None:
    """Draw this episode's fluid into a model's `opt`, for the settings `randomize` ranges over.

    Drawn after dm_control's own draws, so an unrandomized spec sees dm_control's exact random stream.
    """
    for name, (low, high) in randomize.items():
        setattr(options, name, random.uniform(low, high))


def draw_target(random: np.random.RandomState) -> np.ndarray:
    """A target position (x, y), as dm_control's `Swimmer.initialize_episode` draws it."""
    box = CLOSE_BOX if random.rand() < CLOSE_ODDS else FAR_BOX
    return random.uniform(-box, box, size=2)


def draw_next_target(random: np.random.RandomState, nose: np.ndarray, radius: float) -> np.ndarray:
    """The next target of a sequence.

    Dm_control's draw, at least two radii from the nose (a target that appears on the nose would count as reached for nothing).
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
    """
    return np.minimum(np.maximum(1.0 - (speed - forward) / speed, 0.0), 1.0)


def target_reward(distance: Value, radius: float) -> Value:
    """dm_control's target reward: nearness of the nose to the target, 1 within its radius."""
    return rewards.tolerance(distance, bounds=(0, radius), margin=5 * radius, sigmoid="long_tail")


def reaches(distance: Value, radius: float, targets_reached: Value, targets: str) -> tuple[Value, Value]:
    """(pending, reached).

    Whether a step can count a reach (always for a sequence, else until the first one), and whether it does (the nose within the
    target's radius after the step).
    """
    pending = (targets_reached == 0) | (targets == "sequence")
    return pending, pending & (distance <= radius)


def count_reaches(targets_reached: Value, first_reach_step: Value, steps: Value, reached: Value,
                  targets: str) -> tuple[Value, Value, Value]:
    """The reach counters after a step.

    (targets reached, step of the first reach (0: none yet), whether the next step starts by drawing a new target).
    """
    first = np.where(reached & (first_reach_step == 0), steps, first_reach_step)
    return targets_reached + reached, first, reached & (targets == "sequence")


def progress(distance_before: Value, distance_after: Value, pending: Value, reached: Value) -> Value:
    """`reward: progress`.

    The distance a step brought the nose nearer its target plus `REACH_BONUS` per reach, 0 once a single target is reached (see
    `rl.envs.navigate`).
    """
    return np.where(pending, distance_before - distance_after + REACH_BONUS * reached, 0.0)


def navigate_metrics(targets_reached: Value, first_reach_step: Value, final_distance: Value) -> dict[str, Value]:
    """An episode's metrics so far, by `EnvSpec.metric_names`; `first_reach_step` 0 for no reach yet."""
    first = np.where(first_reach_step > 0, first_reach_step * CONTROL_TIMESTEP, math.nan)
    values = (np.asarray(targets_reached, dtype=np.float64), first, np.asarray(final_distance, dtype=np.float64))
    return dict(zip(NAVIGATION_METRICS, values, strict=True))
