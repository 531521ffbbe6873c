"""Build the dm_control environment for a spec: the body, the fluid, the task."""

from __future__ import annotations

from dm_control.rl import control
from dm_control.suite import swimmer

from .navigate import Navigate
from .spec import CONTROL_TIMESTEP, MEDIUM, EnvSpec
from .swim import Swim

__all__ = ["TASKS", "make_env"]

TASKS = {"swim": Swim, "navigate": Navigate}  # the task class of each `EnvSpec.env`


def make_env(spec: EnvSpec, seed: int | None = None) -> control.Environment:
    """A dm_control environment for `spec`: the body, the fluid and the task (rendering and the dm_control backend).

    Args:
        spec: The environment.
        seed: Seeds the task's RandomState (poses, targets and fluid draws); None: a random one.

    Returns:
        The dm_control environment, one action every `CONTROL_TIMESTEP` seconds.

    Examples:
        >>> from rl.envs.make import make_env
        >>> from rl.envs.spec import EnvSpec
        >>> env = make_env(EnvSpec(links=4), seed=0)
        >>> sorted(env.reset().observation), env.action_spec().shape
        (['body_velocities', 'joints'], (3,))
        >>> env.physics.free()  # MuJoCo's memory now, rather than in dm_control's noisy atexit hook
    """
    model, assets = swimmer.get_model_and_assets(spec.links)
    physics = swimmer.Physics.from_xml_string(model, assets=assets)
    for name in MEDIUM:
        if getattr(spec, name) is not None:
            setattr(physics.model.opt, name, getattr(spec, name))
    return control.Environment(physics, TASKS[spec.env](spec, random=seed), time_limit=spec.time_limit,
                               control_timestep=CONTROL_TIMESTEP)
