"""Swimmer environments.

Plain-data specs, the tasks (written once in `rl.envs.task`, on dm_control in `swim` and `navigate`, batched in `batched`), and
batched stepping in worker processes.

The Gymnasium adapter lives in `rl.envs.gym` and is imported on its own, so gymnasium stays optional.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering; also keeps dm_control from probing for a display

from .make import make_env
from .navigate import Navigate
from .spec import EnvSpec
from .swim import Swim, flatten_observation, joint_limit
from .task import retime, time_feature
from .vector import StepResult, VectorEnv

__all__ = ["EnvSpec", "Navigate", "StepResult", "Swim", "VectorEnv", "flatten_observation", "joint_limit", "make_env",
           "retime", "time_feature"]
