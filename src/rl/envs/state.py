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

__all__ = ["env_state", "physics_state", "random_state", "restore_env_state", "restore_physics", "restore_random"]

_INTEGRATION = mujoco.mjtState.mjSTATE_INTEGRATION
_MODEL_FIELDS = ("geom_pos", "light_pos")  # where tasks move the target (and its light)
_PLAIN = (bool, int, float, type(None), np.generic)


def physics_state(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, torch.Tensor]:
    """The integration state and the model fields tasks change per episode.

    Args:
        model: A swimmer's MuJoCo model (its fluid and target are read).
        data: Its MuJoCo data.

    Returns:
        Tensors by name: `integration` (MuJoCo's integration state), `medium` (viscosity, density), `geom_pos`, `light_pos`.

    Examples:
        >>> import mujoco
        >>> from rl.envs.batched import swimmer_model
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.state import physics_state
        >>> model = swimmer_model(EnvSpec(links=4))
        >>> data = mujoco.MjData(model)
        >>> {name: tuple(tensor.shape) for name, tensor in physics_state(model, data).items()}
        {'integration': (58,), 'medium': (2,), 'geom_pos': (13, 3), 'light_pos': (2, 3)}
    """
    integration = np.empty(mujoco.mj_stateSize(model, _INTEGRATION))
    mujoco.mj_getState(model, data, integration, _INTEGRATION)
    return {
        "integration": torch.from_numpy(integration),
        "medium": torch.tensor([model.opt.viscosity, model.opt.density], dtype=torch.float64),
        **{name: torch.from_numpy(getattr(model, name).copy()) for name in _MODEL_FIELDS},
    }


def restore_physics(model: mujoco.MjModel, data: mujoco.MjData, state: dict[str, Any]) -> None:
    """Put a model and data (of the same body) where `physics_state` found its twin.

    Args:
        model: A MuJoCo model of the same body; its fluid and target move.
        data: Its MuJoCo data, set to the state and brought forward (the derived quantities computed).
        state: `physics_state`'s data (or a whole `env_state`).

    Examples:
        >>> import mujoco
        >>> import numpy as np
        >>> from rl.envs.batched import swimmer_model
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.state import physics_state, restore_physics
        >>> model = swimmer_model(EnvSpec(links=4))
        >>> data, twin = mujoco.MjData(model), mujoco.MjData(model)
        >>> data.ctrl[:] = 0.5
        >>> mujoco.mj_step(model, data, 10)
        >>> restore_physics(model, twin, physics_state(model, data))
        >>> twin.time, np.array_equal(twin.qpos, data.qpos)
        (0.02..., True)
    """
    model.opt.viscosity, model.opt.density = state["medium"].tolist()
    for name in _MODEL_FIELDS:
        getattr(model, name)[:] = state[name].numpy()
    mujoco.mj_setState(model, data, state["integration"].numpy(), _INTEGRATION)
    mujoco.mj_forward(model, data)  # the derived quantities observations read


def random_state(random: np.random.RandomState) -> dict[str, Any]:
    """A NumPy RandomState's state as checkpointable data.

    Args:
        random: The RandomState.

    Returns:
        Its Mersenne Twister key (a tensor), position and cached Gaussian, by name.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.state import random_state
        >>> sorted(random_state(np.random.RandomState(0)))
        ['cached_gaussian', 'has_gauss', 'key', 'position']
    """
    _, key, position, has_gauss, cached_gaussian = random.get_state()
    return {"key": torch.from_numpy(key.astype(np.int64)), "position": position, "has_gauss": has_gauss,
            "cached_gaussian": cached_gaussian}


def restore_random(random: np.random.RandomState, state: dict[str, Any]) -> None:
    """Set a RandomState back to `random_state`'s data.

    Args:
        random: The RandomState to set.
        state: `random_state`'s data.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.state import random_state, restore_random
        >>> random = np.random.RandomState(0)
        >>> saved = random_state(random)
        >>> first = random.rand()
        >>> other = np.random.RandomState(5)
        >>> restore_random(other, saved)
        >>> other.rand() == first
        True
    """
    random.set_state(("MT19937", state["key"].numpy().astype(np.uint32), state["position"], state["has_gauss"],
                      state["cached_gaussian"]))


def env_state(env: control.Environment) -> dict[str, Any]:
    """A dm_control environment's whole state: physics, step count, RNG and the task's plain fields.

    Args:
        env: An environment of `make_env`.

    Returns:
        `physics_state`'s tensors, `step_count`, `reset_next_step`, `random` (`random_state`) and `task` (the task's
        numbers and flags).

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.state import env_state
        >>> env = make_env(EnvSpec(links=4), seed=0)
        >>> _ = env.reset()
        >>> _ = env.step(np.full(3, 0.5))
        >>> state = env_state(env)
        >>> sorted(state), state["step_count"]
        (['geom_pos', 'integration', 'light_pos', 'medium', 'random', 'reset_next_step', 'step_count', 'task'], 1)
        >>> env.physics.free()
    """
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
    """Put `env` (built from the same spec) exactly where `env_state` found its twin.

    Args:
        env: An environment of `make_env` for the same spec (any seed, reset or not).
        state: `env_state`'s data.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.make import make_env
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.state import env_state, restore_env_state
        >>> spec = EnvSpec(env="navigate", links=4)
        >>> env, twin = make_env(spec, seed=0), make_env(spec, seed=1)
        >>> _ = env.reset()
        >>> _ = env.step(np.full(3, 0.5))
        >>> restore_env_state(twin, env_state(env))
        >>> ours, theirs = env.step(np.full(3, 0.5)), twin.step(np.full(3, 0.5))  # the same step, bit for bit
        >>> ours.reward == theirs.reward, np.array_equal(ours.observation["to_target"], theirs.observation["to_target"])
        (True, True)
        >>> env.physics.free()
        >>> twin.physics.free()
    """
    restore_physics(env.physics.model.ptr, env.physics.data.ptr, state)
    env._step_count, env._reset_next_step = state["step_count"], state["reset_next_step"]
    restore_random(env.task.random, state["random"])
    for name, value in state["task"].items():
        setattr(env.task, name, value)
