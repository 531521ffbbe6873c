"""Gymnasium adapter: the swim task for tools that speak `gymnasium.Env` (checkers, baselines, recorders).

Observations are the same flat float32 vectors as `VectorEnv`'s (joints, body velocities, time feature);
episodes end by truncation at the time limit, never by termination.
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as error:
    raise ImportError("rl.envs.gym needs gymnasium: pip install .[gymnasium]") from error

from .make import make_env
from .spec import CONTROL_TIMESTEP, EnvSpec
from .swim import flatten_observation

SWIM_ID = "ncap/Swim-v0"


class SwimEnv(gymnasium.Env):
    """One swimmer as a `gymnasium.Env`; keyword overrides (links=12, viscosity=0.1) edit `spec` and are validated."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1 / CONTROL_TIMESTEP}  # noqa: RUF012 - gymnasium's convention

    def __init__(self, spec: EnvSpec | None = None, render_mode: str | None = None, **overrides: Any):
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.swim_spec = EnvSpec.from_dict({**(spec or EnvSpec()).to_dict(), **overrides}, where=SWIM_ID)
        self.render_mode = render_mode
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.swim_spec.obs_size,), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (self.swim_spec.action_size,), np.float32)
        self._env = make_env(self.swim_spec)
        self._steps = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode; a seed reseeds the task, so `reset(seed=s)` matches `make_env(spec, s).reset()`."""
        super().reset(seed=seed, options=options)
        if seed is not None:
            self._env.task.random.seed(seed)
        self._steps = 0
        return flatten_observation(self._env.reset(), 0, self.swim_spec.max_steps), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Advance one control step (15 physics steps); actions are clipped to [-1, 1] like `VectorEnv`'s."""
        time_step = self._env.step(np.clip(action, -1.0, 1.0))
        self._steps += 1
        terminated = time_step.last() and time_step.discount == 0
        truncated = time_step.last() and not terminated
        observation = flatten_observation(time_step, self._steps, self.swim_spec.max_steps)
        return observation, time_step.reward, terminated, truncated, {}

    def render(self) -> np.ndarray | None:
        """An RGB frame from the tracking camera (needs an OpenGL backend: MUJOCO_GL=egl on headless machines)."""
        if self.render_mode is None:
            return None
        return self._env.physics.render(height=240, width=320, camera_id=0)

    def close(self) -> None:
        """Free MuJoCo's data and any rendering context now rather than in a noisy atexit hook."""
        if self._env is not None:
            self._env.physics.free()
            self._env = None


def register() -> None:
    """Register `ncap/Swim-v0`: `gymnasium.make("ncap/Swim-v0", links=12, viscosity=0.1)` passes the overrides on."""
    if SWIM_ID not in gymnasium.registry:
        gymnasium.register(SWIM_ID, entry_point=f"{__name__}:SwimEnv")
