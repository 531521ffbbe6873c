"""What environment to build, as plain data: specs come from YAML/JSON configs, never from code strings.

Two tasks share the body and the fluid: `swim` (the seed's: swim forward, target hidden) and `navigate`
(dm_control's target task: reach a target drawn at random, `targets: sequence` for a new one each time
the current one is reached; `reward: progress` pays the distance gained towards the target instead of
dm_control's nearness).

The stock dm_control swimmer XML sets `density="3000"` and no viscosity, so MuJoCo's fluid model sees
viscosity 0.0 and density 3000.0 (`physics.model.opt`): the swimmer is pushed only by the quadratic,
density-driven drag. `None` keeps those stock values; a number overrides them for every episode, and
`randomize` draws them afresh at each episode start.

`backend` picks the physics under the tasks: `mujoco` (default) steps the batch straight in MuJoCo
(`rl.envs.batched`), `dm_control` steps one `control.Environment` per swimmer. Both give the same
observations, rewards and episodes bit for bit (tests/rl/test_batched.py); rendering always uses dm_control.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from ncap_graph.plumbing import LocatedError, Location, did_you_mean
from ncap_graph.reader import MUST_BE, Reader
from ncap_graph.values import is_number

from ..errors import ConfigError

__all__ = ["BACKENDS", "CONTROL_TIMESTEP", "ENVS", "MEDIUM", "NAVIGATION_METRICS", "REWARDS", "TARGETS", "EnvSpec"]

ENVS = ("swim", "navigate")
TARGETS = ("single", "sequence")  # navigate: one target per episode, or a new one whenever the current is reached
REWARDS = ("target", "progress")  # navigate: dm_control's nearness to the target, or the distance gained per step
MEDIUM = ("viscosity", "density")
BACKENDS = ("mujoco", "dm_control")  # batched MuJoCo (rl.envs.batched) or one dm_control Environment per swimmer
NAVIGATION_METRICS = ("targets_reached", "time_to_reach", "final_distance")  # per episode; see rl.envs.navigate
CONTROL_TIMESTEP = 0.03  # seconds per action: dm_control.suite.swimmer._CONTROL_TIMESTEP (15 physics steps of 2 ms)


@dataclass(frozen=True)
class EnvSpec:
    """One swimmer environment: the task, body length, reward target and the fluid it swims in.

    Checked on construction: a located `ConfigError` names a bad field.

    Attributes:
        env: 'swim' (swim forward) or 'navigate' (reach targets).
        links: The body's links (at least 3); it has links - 1 joints.
        desired_speed: The speed swim's reward asks for.
        targets: navigate: 'single', or 'sequence' for a new target whenever one is reached.
        reward: navigate: 'target' (dm_control's nearness) or 'progress' (the distance gained per step).
        viscosity: The fluid's viscosity; None: the stock 0.
        density: The fluid's density; None: the stock 3000.
        time_limit: The episode's length, in seconds.
        randomize: Ranges (low, high) of viscosity or density to draw at each episode start.
        backend: 'mujoco' (batched) or 'dm_control'; the same episodes bit for bit.

    Examples:
        >>> from rl.envs.spec import EnvSpec
        >>> spec = EnvSpec(links=4, viscosity=0.1)
        >>> spec.action_size, spec.max_steps
        (3, 1000)
        >>> EnvSpec.from_dict(spec.to_dict()) == spec
        True
    """

    env: str = "swim"
    links: int = 6
    desired_speed: float = 0.1  # swim's reward; navigate rewards nearness to the target instead
    targets: str = "single"  # navigate only: 'single' or 'sequence'
    reward: str = "target"  # navigate only: 'target' (dm_control's) or 'progress' (see rl.envs.navigate)
    viscosity: float | None = None
    density: float | None = None
    time_limit: float = 30.0
    randomize: dict[str, tuple[float, float]] = field(default_factory=dict)
    backend: str = "mujoco"  # 'mujoco' (batched, rl.envs.batched) or 'dm_control'; same episodes bit for bit

    def __post_init__(self) -> None:
        """Reject specs that would build a broken or silently different environment."""
        reader, values = Reader(None, ConfigError, MUST_BE), vars(self)
        reader.choice(values, "env", "", ENVS, "environment")
        reader.choice(values, "backend", "", BACKENDS, "physics backend")
        reader.choice(values, "targets", "", TARGETS, "target mode")
        if self.targets != "single" and self.env != "navigate":
            raise reader.field_error(values, "targets", "", f"the {self.env} task has no targets", "use env: navigate")
        reader.choice(values, "reward", "", REWARDS, "navigate reward")
        if self.reward != "target" and self.env != "navigate":
            raise reader.field_error(values, "reward", "", f"the {self.env} task rewards speed only", "use env: navigate")
        reader.integer(values, "links", "", at_least=3, expected="an integer >= 3",
                       hint="dm_control's swimmer needs at least 3 bodies")
        for name in ("desired_speed", "time_limit"):
            reader.number(values, name, "", above=0, finite=True, expected="a positive number")
        for name in MEDIUM:
            if values[name] is not None:
                reader.number(values, name, "", at_least=0, finite=True, expected="a non-negative number or null")
        reader.value(values, "randomize", "", lambda v: isinstance(v, Mapping), "a mapping", "e.g. {viscosity: [0.0, 0.2]}")
        ranges = {name: _medium_range(self, reader, name) for name in self.randomize}
        object.__setattr__(self, "randomize", ranges)  # tuples of floats, whatever sequence type came in

    @property
    def action_size(self) -> int:
        """One motor per joint; a body of n links has n - 1 joints."""
        return self.links - 1

    @property
    def observation_layout(self) -> dict[str, slice]:
        """Where each part sits in the flat observation.

        Joint angles (links - 1), body velocities (3 per link: vx, vy, wz), for navigate the nose-to-target vector in the head
        frame (2), and the time feature, always last.
        """
        sizes = {"joints": self.links - 1, "body_velocities": 3 * self.links}
        if self.env == "navigate":
            sizes["to_target"] = 2
        sizes["time"] = 1
        ends = list(itertools.accumulate(sizes.values()))
        return {name: slice(end - size, end) for (name, size), end in zip(sizes.items(), ends, strict=True)}

    @property
    def obs_size(self) -> int:
        """Length of the flat observation (see `observation_layout`)."""
        return self.observation_layout["time"].stop

    @property
    def metric_names(self) -> tuple[str, ...]:
        """What the task reports about each finished episode besides its score and length."""
        return NAVIGATION_METRICS if self.env == "navigate" else ()

    @property
    def max_steps(self) -> int:
        """Actions per episode, counted exactly as dm_control's `control.Environment` ends episodes."""
        return math.ceil(self.time_limit / CONTROL_TIMESTEP)

    def to_dict(self) -> dict[str, Any]:
        """Plain data (YAML/JSON friendly) that `from_dict` turns back into an equal spec.

        Returns:
            Every field by name, `randomize`'s ranges as lists.
        """
        data = asdict(self)
        data["randomize"] = {name: list(bounds) for name, bounds in self.randomize.items()}
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str | None = None) -> EnvSpec:
        """Build a spec from config data; errors name `where` (the config file) and the offending key.

        Args:
            data: `EnvSpec` fields by name (a run config's `env:` mapping); absent ones take their defaults.
            where: The file the data came from, for the errors.

        Returns:
            The checked spec.

        Raises:
            ConfigError: `data` is not a mapping, has an unknown key, or a value out of range.

        Examples:
            >>> from rl.envs.spec import EnvSpec
            >>> EnvSpec.from_dict({"env": "navigate", "targets": "sequence", "links": 5}).obs_size
            22
            >>> EnvSpec.from_dict({"link": 5}, where="run.yaml")
            Traceback (most recent call last):
            ...
            rl.errors.ConfigError: run.yaml: link: unknown environment setting 'link' (did you mean 'links'?)
        """
        if not isinstance(data, Mapping):
            raise ConfigError(Location(where), f"an environment spec must be a mapping, got {type(data).__name__}",
                               "e.g. {env: swim, links: 12, viscosity: 0.1} or {env: navigate, targets: sequence}")
        Reader(where, ConfigError).unknown(data, "", [f.name for f in fields(cls)], "unknown environment setting '{key}'")
        try:
            return cls(**data)
        except LocatedError as error:
            raise ConfigError(Location(where, None, error.location.key), error.message, error.hint) from None


def _medium_range(spec: EnvSpec, reader: Reader[ConfigError], name: str) -> tuple[float, float]:
    """The range `randomize.NAME` draws a fluid property from, each episode: [low, high] with 0 <= low <= high."""
    message, hint = None, None
    bounds = spec.randomize[name]
    if name not in MEDIUM:
        message, hint = f"cannot randomize {name!r}", did_you_mean(name, MEDIUM)
    elif getattr(spec, name) is not None:
        message, hint = f"{name} is both fixed and randomized", f"drop {name} or randomize.{name}"
    elif isinstance(bounds, (str, bytes)) or not isinstance(bounds, (tuple, list)) or len(bounds) != 2 \
            or not all(is_number(b) and math.isfinite(b) for b in bounds):
        message = f"expected a range [low, high], got {bounds!r}"
    elif not 0 <= bounds[0] <= bounds[1]:
        message = f"range must satisfy 0 <= low <= high, got [{bounds[0]}, {bounds[1]}]"
    if message:
        raise reader.field_error(spec.randomize, name, "randomize", message, hint)
    return float(bounds[0]), float(bounds[1])

