"""Swimmer environments: plain-data specs, the seed's swim task, and batched stepping in worker processes.

The Gymnasium adapter lives in `rl.envs.gym` and is imported on its own, so gymnasium stays optional.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering; also keeps dm_control from probing for a display

from .spec import EnvSpec
from .swim import Swim, flatten_observation, joint_limit, make_env, time_feature
from .vector import StepResult, VectorEnv

__all__ = ["EnvSpec", "StepResult", "Swim", "VectorEnv", "flatten_observation", "joint_limit", "make_env", "time_feature"]
