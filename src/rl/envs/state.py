"""One swimmer's complete state mid-episode, as checkpointable plain data (tensors and numbers).

A resumed run must continue its episodes in flight bit for bit. That takes MuJoCo's integration state
(`mjSTATE_INTEGRATION`: time, positions, velocities, actuation and the solver's warm start, without which the
next step differs in the last bits), the model fields a task changes per episode (the fluid, the target's
position), the control loop's step counter, and the task's own state: its RandomState (the next episode's
draws) and its plain attributes (numbers and flags, such as the navigate task's reach counters).

Both physics backends write and read this one format (`rl.envs.batched` through `physics_state` and
`random_state`), so a checkpoint taken under one continues under the other.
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


def physics_state(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, torch.Tensor]:
    """The integration state and the model fields tasks change per episode."""
    integration = np.empty(mujoco.mj_stateSize(model, _INTEGRATION))
    mujoco.mj_getState(model, data, integration, _INTEGRATION)
    return {
        "integration": torch.from_numpy(integration),
        "medium": torch.tensor([model.opt.viscosity, model.opt.density], dtype=torch.float64),
        **{name: torch.from_numpy(getattr(model, name).copy()) for name in _MODEL_FIELDS},
    }


def restore_physics(model: mujoco.MjModel, data: mujoco.MjData, state: dict[str, Any]) -> None:
    """Put a model and data (of the same body) where `physics_state` found its twin."""
    model.opt.viscosity, model.opt.density = state["medium"].tolist()
    for name in _MODEL_FIELDS:
        getattr(model, name)[:] = state[name].numpy()
    mujoco.mj_setState(model, data, state["integration"].numpy(), _INTEGRATION)
    mujoco.mj_forward(model, data)  # the derived quantities observations read


def random_state(random: np.random.RandomState) -> dict[str, Any]:
    """A NumPy RandomState's state as checkpointable data."""
    _, key, position, has_gauss, cached_gaussian = random.get_state()
    return {"key": torch.from_numpy(key.astype(np.int64)), "position": position, "has_gauss": has_gauss,
            "cached_gaussian": cached_gaussian}


def restore_random(random: np.random.RandomState, state: dict[str, Any]) -> None:
    """Set a RandomState back to `random_state`'s data."""
    random.set_state(("MT19937", state["key"].numpy().astype(np.uint32), state["position"], state["has_gauss"],
                      state["cached_gaussian"]))


def env_state(env: control.Environment) -> dict[str, Any]:
    """A dm_control environment's whole state: physics, step count, RNG and the task's plain fields."""
    physics, task = env.physics, env.task
    return {
        **physics_state(physics.model.ptr, physics.data.ptr),
        "step_count": env._step_count,
        "reset_next_step": env._reset_next_step,
        "random": random_state(task.random),
        "task": {name: _plain(value) for name, value in vars(task).items() if isinstance(value, _PLAIN)},
    }


def _plain(value: Any) -> Any:
    """Python numbers only: a numpy scalar would not load with `torch.load(weights_only=True)`."""
    return value.item() if isinstance(value, np.generic) else value


def restore_env_state(env: control.Environment, state: dict[str, Any]) -> None:
    """Put `env` (built from the same spec) exactly where `env_state` found its twin."""
    restore_physics(env.physics.model.ptr, env.physics.data.ptr, state)
    env._step_count, env._reset_next_step = state["step_count"], state["reset_next_step"]
    restore_random(env.task.random, state["random"])
    for name, value in state["task"].items():
        setattr(env.task, name, value)
