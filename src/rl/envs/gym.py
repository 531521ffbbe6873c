"""Gymnasium adapter.

The swim and navigate tasks for tools that speak Gymnasium (checkers, baselines, recorders), one swimmer as a `gymnasium.Env` or a
batch as a `gymnasium.vector.VectorEnv`.

Observations are the same flat float32 vectors as `VectorEnv`'s (joints, body velocities, for navigate the
target in the head frame, time feature); episodes end by truncation at the time limit, never by termination.
The single `SwimEnv` steps a dm_control environment (it renders, and its episodes are the batched backend's
bit for bit); `SwimVectorEnv` steps `rl.envs.VectorEnv` with the spec's backend, batched MuJoCo by default,
for libraries that train on vectorised environments.
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.vector import AutoresetMode
    from gymnasium.vector.utils import batch_space
except ImportError as error:
    raise ImportError("rl.envs.gym needs gymnasium: pip install .[gymnasium]") from error

from .make import make_env
from .spec import CONTROL_TIMESTEP, EnvSpec
from .swim import flatten_observation
from .vector import VectorEnv

__all__ = ["IDS", "NAVIGATE_ID", "SWIM_ID", "SwimEnv", "SwimVectorEnv", "register"]

SWIM_ID, NAVIGATE_ID = "ncap/Swim-v0", "ncap/Navigate-v0"  # the ids `register` registers
IDS = {"swim": SWIM_ID, "navigate": NAVIGATE_ID}  # each task's id


def _spec(spec: EnvSpec | None, overrides: dict[str, Any]) -> EnvSpec:
    """`spec` (the default swimmer if None) edited by keyword overrides, validated; errors name the task's id."""
    data = {**(spec or EnvSpec()).to_dict(), **overrides}
    return EnvSpec.from_dict(data, where=IDS.get(data.get("env"), SWIM_ID))


def _spaces(spec: EnvSpec) -> tuple[spaces.Box, spaces.Box]:
    """One swimmer's observation and action spaces."""
    return (spaces.Box(-np.inf, np.inf, (spec.obs_size,), np.float32),
            spaces.Box(-1.0, 1.0, (spec.action_size,), np.float32))


class SwimEnv(gymnasium.Env):
    """One swimmer as a `gymnasium.Env`.

    Args:
        spec: The environment; None: the default swimmer.
        render_mode: None, or 'rgb_array' for `render` frames.
        **overrides: `EnvSpec` fields that edit `spec` (links=12, viscosity=0.1, env='navigate'), validated.

    Raises:
        ValueError: `render_mode` is unknown.
        ConfigError: An override is unknown or out of range.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.gym import SwimEnv
        >>> env = SwimEnv(links=4)
        >>> observation, info = env.reset(seed=0)
        >>> observation.shape, env.action_space.shape
        ((16,), (3,))
        >>> observation, reward, terminated, truncated, info = env.step(np.zeros(3))
        >>> terminated, truncated
        (False, False)
        >>> env.close()
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1 / CONTROL_TIMESTEP}  # noqa: RUF012 - gymnasium's convention

    def __init__(self, spec: EnvSpec | None = None, render_mode: str | None = None, **overrides: Any):
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.swim_spec = _spec(spec, overrides)
        self.render_mode = render_mode
        self.observation_space, self.action_space = _spaces(self.swim_spec)
        self._env = make_env(self.swim_spec)
        self._steps = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode; a seed reseeds the task, so `reset(seed=s)` matches `make_env(spec, s).reset()`.

        Args:
            seed: Reseeds the task's draws; None: the episode after the last one.
            options: Unused (Gymnasium's signature).

        Returns:
            (the first observation, an empty info dict).
        """
        super().reset(seed=seed, options=options)
        if seed is not None:
            self._env.task.random.seed(seed)
        self._steps = 0
        return flatten_observation(self._env.reset(), 0, self.swim_spec.max_steps), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Advance one control step (15 physics steps); actions are clipped to [-1, 1] like `VectorEnv`'s.

        Args:
            action: (action_size,) controls.

        Returns:
            (observation, reward, terminated, truncated, info): truncated at the time limit, never terminated.
        """
        time_step = self._env.step(np.clip(action, -1.0, 1.0))
        self._steps += 1
        terminated = time_step.last() and time_step.discount == 0
        truncated = time_step.last() and not terminated
        observation = flatten_observation(time_step, self._steps, self.swim_spec.max_steps)
        return observation, time_step.reward, terminated, truncated, {}

    def render(self) -> np.ndarray | None:
        """An RGB frame from the tracking camera (needs an OpenGL backend: MUJOCO_GL=egl on headless machines).

        Returns:
            A (240, 320, 3) uint8 frame with `render_mode='rgb_array'`, else None.
        """
        if self.render_mode is None:
            return None
        return self._env.physics.render(height=240, width=320, camera_id=0)

    def close(self) -> None:
        """Free MuJoCo's data and any rendering context now rather than in a noisy atexit hook."""
        if self._env is not None:
            self._env.physics.free()
            self._env = None


class SwimVectorEnv(gymnasium.vector.VectorEnv):
    """`num_envs` swimmers stepped together by `rl.envs.VectorEnv`, as a `gymnasium.vector.VectorEnv`.

    `reset(seed=s)` seeds swimmer k with s + k, exactly as `make_env(spec, s + k)`; `reset()` starts new
    episodes where the swimmers' draws left off. An ended episode restarts in the same step (Gymnasium's
    `AutoresetMode.SAME_STEP`): the observation returned is the new episode's first, and the last one is in
    `infos['final_obs']` (masked by `infos['_final_obs']`).

    Args:
        num_envs: How many swimmers.
        spec: The environment; None: the default swimmer.
        workers: Environment processes (the spec's backend steps them); 0: in-process.
        **overrides: `EnvSpec` fields that edit `spec`, validated.

    Examples:
        >>> from rl.envs.gym import SwimVectorEnv
        >>> envs = SwimVectorEnv(2, links=4)
        >>> observations, infos = envs.reset(seed=0)
        >>> observations.shape
        (2, 16)
        >>> envs.close()
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP}  # noqa: RUF012 - gymnasium's convention

    def __init__(self, num_envs: int = 8, spec: EnvSpec | None = None, workers: int = 0, **overrides: Any):
        self.swim_spec = _spec(spec, overrides)
        self.num_envs, self.workers = num_envs, workers
        self.single_observation_space, self.single_action_space = _spaces(self.swim_spec)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._envs: VectorEnv | None = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """First observations (num_envs, obs_size) of new episodes; a seed rebuilds the swimmers from it.

        Args:
            seed: Swimmer k's seed is seed + k; None: the first reset draws one, later ones continue the draws.
            options: Unused (Gymnasium's signature).

        Returns:
            (the first observations, an empty info dict).
        """
        super().reset(seed=seed, options=options)
        if seed is not None or self._envs is None:
            if self._envs is not None:
                self._envs.close()
            start = int(self.np_random.integers(2**31)) if seed is None else seed
            self._envs = VectorEnv(self.swim_spec, self.num_envs, seed=start, workers=self.workers)
        return self._envs.reset(), {}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One step of every swimmer; actions (num_envs, action_size) are clipped to [-1, 1].

        Args:
            actions: One row of controls per swimmer.

        Returns:
            (observations, rewards, terminations, truncations, infos); infos holds `final_obs` where episodes ended.

        Raises:
            RuntimeError: `reset` was not called.

        Examples:
            >>> import numpy as np
            >>> from rl.envs.gym import SwimVectorEnv
            >>> envs = SwimVectorEnv(2, links=4, time_limit=0.06)  # episodes of 2 steps
            >>> _ = envs.reset(seed=0)
            >>> _ = envs.step(np.zeros((2, 3)))
            >>> observations, rewards, terminations, truncations, infos = envs.step(np.zeros((2, 3)))
            >>> truncations, sorted(infos), observations[:, -1]  # new episodes' first observations
            (array([ True,  True]), ['_final_obs', 'final_obs'], array([-1., -1.], dtype=float32))
            >>> envs.close()
        """
        if self._envs is None:
            raise RuntimeError("call reset() before step()")
        result = self._envs.step(np.asarray(actions, dtype=np.float64))
        truncations = result.resets & ~result.terminations
        infos: dict[str, Any] = {}
        if result.resets.any():
            final = np.full(self.num_envs, None, dtype=object)
            for k in np.flatnonzero(result.resets):
                final[k] = result.next_observations[k]
            infos = {"final_obs": final, "_final_obs": result.resets.copy()}
        return result.observations, result.rewards, result.terminations, truncations, infos

    def close_extras(self, **kwargs: Any) -> None:  # noqa: ARG002 - gymnasium passes close() its keywords
        """Stop the underlying `VectorEnv`."""
        if self._envs is not None:
            self._envs.close()
            self._envs = None


def register() -> None:
    """Register `ncap/Swim-v0` and `ncap/Navigate-v0`.

    `gymnasium.make("ncap/Swim-v0", links=12, viscosity=0.1)` passes the overrides on, and `gymnasium.make_vec(id, num_envs=16)`
    builds a `SwimVectorEnv`. Registering twice changes nothing.

    Examples:
        >>> import gymnasium
        >>> import numpy as np
        >>> from rl.envs.gym import register
        >>> register()
        >>> env = gymnasium.make("ncap/Navigate-v0", links=4, targets="sequence")
        >>> observation, info = env.reset(seed=0)
        >>> observation.shape
        (18,)
        >>> env.step(np.full(3, 0.5, dtype=np.float32))[1]  # the reward of make_env(spec, 0)'s first step
        0.09604356010252212
        >>> env.close()
    """
    for task, env_id in IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point=f"{__name__}:SwimEnv", vector_entry_point=f"{__name__}:SwimVectorEnv",
                               kwargs={"env": task})
