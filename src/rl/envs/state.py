"""One dm_control environment's complete state mid-episode, as checkpointable plain data (tensors and numbers).

A resumed run must continue its episodes in flight bit for bit. That takes MuJoCo's integration state
(`mjSTATE_INTEGRATION`: time, positions, velocities, actuation and the solver's warm start, without which the
next step differs in the last bits), the model fields a task changes per episode (the fluid, the target's
position), the control loop's step counter, and the task's own state: its RandomState (the next episode's
draws) and its plain attributes (numbers and flags, such as the navigate task's reach counters).
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
import torch
from dm_control.rl import control

_INTEGRATION = mujoco.mjtState.mjSTATE_INTEGRATION
_MODEL_FIELDS = ("geom_pos", "light_pos")  # where tasks move the target (and its light)
_PLAIN = (bool, int, float, type(None), np.generic)


def env_state(env: control.Environment) -> dict[str, Any]:
    physics, task = env.physics, env.task
    integration = np.empty(mujoco.mj_stateSize(physics.model.ptr, _INTEGRATION))
    mujoco.mj_getState(physics.model.ptr, physics.data.ptr, integration, _INTEGRATION)
    _, key, position, has_gauss, cached_gaussian = task.random.get_state()
    return {
        "integration": torch.from_numpy(integration),
        "medium": torch.tensor([physics.model.opt.viscosity, physics.model.opt.density], dtype=torch.float64),
        **{name: torch.from_numpy(getattr(physics.model, name).copy()) for name in _MODEL_FIELDS},
        "step_count": env._step_count,
        "reset_next_step": env._reset_next_step,
        "random": {"key": torch.from_numpy(key.astype(np.int64)), "position": position, "has_gauss": has_gauss,
                   "cached_gaussian": cached_gaussian},
        "task": {name: _plain(value) for name, value in vars(task).items() if isinstance(value, _PLAIN)},
    }


def _plain(value: Any) -> Any:
    """Python numbers only: a numpy scalar would not load with `torch.load(weights_only=True)`."""
    return value.item() if isinstance(value, np.generic) else value


def restore_env_state(env: control.Environment, state: dict[str, Any]) -> None:
    """Put `env` (built from the same spec) exactly where `env_state` found its twin."""
    physics, task = env.physics, env.task
    physics.model.opt.viscosity, physics.model.opt.density = state["medium"].tolist()
    for name in _MODEL_FIELDS:
        getattr(physics.model, name)[:] = state[name].numpy()
    mujoco.mj_setState(physics.model.ptr, physics.data.ptr, state["integration"].numpy(), _INTEGRATION)
    mujoco.mj_forward(physics.model.ptr, physics.data.ptr)  # the derived quantities observations read
    env._step_count, env._reset_next_step = state["step_count"], state["reset_next_step"]
    rs = state["random"]
    task.random.set_state(("MT19937", rs["key"].numpy().astype(np.uint32), rs["position"], rs["has_gauss"],
                           rs["cached_gaussian"]))
    for name, value in state["task"].items():
        setattr(task, name, value)
