"""A slice of a batch's environments, stepped in one process over its rows of the shared arrays.

`VectorEnv` (`vector.py`) gives each worker process, or its own process with `workers=0`, one slice: a reset or step
command runs the same way in either. Both backends' slices write the same arrays: `ControlSlice` one dm_control
environment per swimmer, `BatchedSlice` the batched MuJoCo backend (`SwimmerBatch`).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np

from .batched import SwimmerBatch
from .make import make_env
from .spec import EnvSpec
from .state import env_state, restore_env_state
from .swim import flatten_observation

__all__ = ["REQUEST", "RESET", "STEP", "BatchedSlice", "Commands", "ControlSlice", "Slice", "make_slice"]

RESET, STEP, REQUEST = 1, 2, 3  # the shared block's command byte; REQUEST: answer the request waiting on the worker's pipe


class Commands(ABC):
    """What both backends' slices share: a reset or step command runs the same way in a worker or in-process."""

    @abstractmethod
    def reset(self) -> None:
        """Start every environment's episode."""

    @abstractmethod
    def step(self) -> None:
        """Step every environment with its row of the actions; an ended episode starts again."""

    def run(self, command: int) -> None:
        """Execute a reset or step command, the same way in a worker or in-process."""
        if command == RESET:
            self.reset()
        else:
            self.step()


class ControlSlice(Commands):
    """Environments [lo, hi) of a batch on the dm_control backend, reading and writing their rows of the shared arrays."""

    def __init__(self, spec: EnvSpec, seeds: Sequence[int], arrays: dict[str, np.ndarray]):
        self.envs = [make_env(spec, seed) for seed in seeds]
        self.max_steps = spec.max_steps
        self.metric_names = spec.metric_names
        self.arrays = arrays
        self.steps = [0] * len(self.envs)
        self.scores = [0.0] * len(self.envs)

    def _begin(self, k: int) -> None:
        self.arrays["observations"][k] = flatten_observation(self.envs[k].reset(), 0, self.max_steps)
        self.steps[k], self.scores[k] = 0, 0.0

    def reset(self) -> None:
        """Start every environment's episode."""
        for k in range(len(self.envs)):
            self._begin(k)

    def step(self) -> None:
        """Step every environment with its row of the actions; an ended episode starts again."""
        a = self.arrays
        for k, env in enumerate(self.envs):
            time_step = env.step(a["actions"][k])
            self.steps[k] += 1
            self.scores[k] += time_step.reward
            a["next_observations"][k] = flatten_observation(time_step, self.steps[k], self.max_steps)
            a["rewards"][k] = time_step.reward
            ended = time_step.last()
            a["resets"][k], a["terminations"][k] = ended, ended and time_step.discount == 0
            a["episode_scores"][k] = self.scores[k] if ended else math.nan
            a["episode_lengths"][k] = self.steps[k] if ended else 0
            if self.metric_names:  # read from the task only when its episode ends
                metrics = env.task.episode_metrics(env.physics) if ended else None
                a["episode_metrics"][k] = [metrics[name] for name in self.metric_names] if metrics else math.nan
            if ended:
                self._begin(k)
            else:
                a["observations"][k] = a["next_observations"][k]

    def state(self) -> list[dict]:
        """Each environment's episode in flight (see `rl.envs.state`) with its step count and score so far."""
        return [{"env": env_state(env), "steps": steps, "score": float(score)}
                for env, steps, score in zip(self.envs, self.steps, self.scores, strict=True)]

    def load_state(self, states: list[dict]) -> None:
        """Resume each environment's episode from `state()`'s entry."""
        for k, (env, state) in enumerate(zip(self.envs, states, strict=True)):
            restore_env_state(env, state["env"])
            self.steps[k], self.scores[k] = state["steps"], state["score"]

    def close(self) -> None:
        """Free the environments' physics."""
        for env in self.envs:
            env.physics.free()  # else dm_control's atexit hooks may print tracebacks
        self.envs, self.arrays = [], {}


class BatchedSlice(Commands):
    """Environments [lo, hi) of a batch on the batched MuJoCo backend: `ControlSlice`'s bookkeeping, over arrays."""

    def __init__(self, spec: EnvSpec, seeds: Sequence[int], arrays: dict[str, np.ndarray]):
        self.batch = SwimmerBatch(spec, seeds)
        self.max_steps = spec.max_steps
        self.arrays = arrays
        self.scores = np.zeros(len(seeds))
        self._reported = True  # the episode columns may hold an ended episode (they are written only when one ends)

    def reset(self) -> None:
        """Start every environment's episode."""
        self.batch.reset(range(self.batch.n))
        self.scores[:] = 0.0
        self.arrays["observations"][:] = self.batch.observations()
        self.arrays["terminations"][:] = False  # the swimmer has no terminal states: episodes only time out

    def step(self) -> None:
        """Step every environment with its row of the actions; an ended episode starts again."""
        a, batch = self.arrays, self.batch
        rewards = batch.step(a["actions"])
        self.scores += rewards
        observations = batch.observations()
        a["next_observations"][:] = observations
        a["rewards"][:] = rewards
        ended = batch.steps >= self.max_steps
        a["resets"][:] = ended
        ending = ended.any()
        if ending or self._reported:  # one step in a thousand: the others leave "no episode ended" as it was
            a["episode_scores"][:] = np.where(ended, self.scores, math.nan)
            a["episode_lengths"][:] = np.where(ended, batch.steps, 0)
            a["episode_metrics"][:] = np.where(ended[:, None], batch.episode_metrics(), math.nan)
            self._reported = ending
        a["observations"][:] = observations
        if ending:
            rows = np.flatnonzero(ended)
            batch.reset(rows)
            self.scores[rows] = 0.0
            a["observations"][rows] = batch.observations()[rows]

    def state(self) -> list[dict]:
        """Each environment's episode in flight with its step count and score so far."""
        return [{"env": self.batch.state(k), "steps": int(self.batch.steps[k]), "score": float(self.scores[k])}
                for k in range(self.batch.n)]

    def load_state(self, states: list[dict]) -> None:
        """Resume each environment's episode from `state()`'s entry."""
        for k, state in zip(range(self.batch.n), states, strict=True):
            self.batch.load_state(k, state["env"])
            self.scores[k] = state["score"]
        self.arrays["terminations"][:] = False
        self._reported = True

    def close(self) -> None:
        """Drop the batch and the views of the shared block."""
        self.batch, self.arrays = None, {}


Slice = ControlSlice | BatchedSlice


def make_slice(spec: EnvSpec, seeds: Sequence[int], arrays: dict[str, np.ndarray]) -> Slice:
    """The slice stepping `seeds`' environments with the spec's backend."""
    return (BatchedSlice if spec.backend == "mujoco" else ControlSlice)(spec, seeds, arrays)

