"""Policies from run directories: a run's policy at a checkpoint, for the body it trained on or another.

A shared circuit transfers to any body length: it is recompiled for the new body with its trained
shared weights (the same parameter names). An unshared circuit (one weight per joint) or an MLP whose
observation size changes does not: that is a `NotTransferable`, not a crash.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ncap_graph import compile_with_options, set_weights
from ncap_graph.plumbing import LocatedError, Location

from .algos.base import deterministic_actions
from .envs import EnvSpec, retime
from .errors import ConfigError
from .policies import CircuitActor
from .run import CheckpointWarning, Run
from .trainer import RunConfig, build_policy

__all__ = ["NotTransferable", "Policy", "load_policy", "read_checkpoint"]


class NotTransferable(ConfigError):
    """The run's policy cannot act in the requested body (its input or parameter layout would change).

    Examples:
        >>> import tempfile
        >>> from rl.checkpoints import NotTransferable, load_policy
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(algo="cmaes", circuit="swimmer", compile={"weight_sharing": False},
        ...                    env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40, test_episodes=1,
        ...                    algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     run = train(config, f"{folder}/run", progress=False)
        ...     try:
        ...         load_policy(run.path, env={"links": 6})
        ...     except NotTransferable as error:
        ...         print(error.message)
        an unshared circuit has one weight per joint and does not transfer to another body
    """


@dataclass
class Policy:
    """A run's deterministic policy for one environment spec (`load_policy` makes it).

    Attributes:
        act: Actions (n, action_size) for observations (n, obs_size) of `spec`'s episodes.
        config: The run's training config.
        spec: The environment the policy acts in (the training one, or the transfer target).
        module: The `CircuitActor` or the MLP actor.
        step: The checkpoint's step; None: the untrained policy.

    Examples:
        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(algo="cmaes", circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> folder = tempfile.TemporaryDirectory()
        >>> run = train(config, f"{folder.name}/run", progress=False)  # one generation of 4 ten-step episodes
        >>> from rl.checkpoints import load_policy
        >>> policy = load_policy(run.path)
        >>> policy.step, policy.spec.links, type(policy.module).__name__, policy.config.algo
        (40, 4, 'CircuitActor', 'cmaes')
        >>> folder.cleanup()
    """

    act: Callable[[np.ndarray], np.ndarray]  # actions for observations of `spec`'s episodes
    config: RunConfig  # the run's training config
    spec: EnvSpec  # the environment the policy acts in (the training one, or the transfer target)
    module: torch.nn.Module  # the CircuitActor or the MLP actor
    step: int | None  # the checkpoint's step; None: the untrained policy


def read_checkpoint(run: Run, checkpoint: str) -> tuple[int, dict[str, Any]] | None:
    """The step and data of a checkpoint name.

    'last' (the newest readable one, each newer damaged one reported as a `CheckpointWarning`), 'first', a step number; None for
    'none' (untrained). A damaged named one is an error.

    Args:
        run: The run directory.
        checkpoint: 'last', 'first', 'none' or a step.

    Returns:
        (step, the checkpoint's data: `algo`, `policy`, `log_rows`), or None for 'none'.

    Raises:
        ConfigError: There is no such checkpoint, none at all, or the named one cannot be read.

    Examples:
        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(algo="cmaes", circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> folder = tempfile.TemporaryDirectory()
        >>> run = train(config, f"{folder.name}/run", progress=False)  # one generation of 4 ten-step episodes
        >>> from rl.checkpoints import read_checkpoint
        >>> step, state = read_checkpoint(run, "last")
        >>> step, sorted(state), read_checkpoint(run, "none")
        (40, ['algo', 'log_rows', 'policy'], None)
        >>> read_checkpoint(run, "7")
        Traceback (most recent call last):
        ...
        rl.errors.ConfigError: .../run/checkpoints: no checkpoint '7' (expected last, first, none or one of [40])
        >>> folder.cleanup()
    """
    steps = run.checkpoint_steps()
    if checkpoint == "none":
        return None
    if checkpoint == "last" or not steps:
        step, state, damaged = run.newest_readable_checkpoint()  # with none at all, it says so
        for error in damaged:
            warnings.warn(f"{error}; using step {step}, the newest readable one", CheckpointWarning, stacklevel=2)
        return step, state
    if checkpoint == "first" or (checkpoint.isdigit() and int(checkpoint) in steps):
        step = steps[0] if checkpoint == "first" else int(checkpoint)
        try:
            return step, run.load_checkpoint(step)
        except LocatedError as error:
            raise ConfigError(error.location, error.message, _readable_hint(run)) from None
    raise ConfigError(Location(str(run.checkpoints)), f"no checkpoint '{checkpoint}'",
                       f"expected last, first, none or one of {steps}")


def _readable_hint(run: Run) -> str:
    """Which checkpoint to ask for instead of a damaged one."""
    try:
        step = run.newest_readable_checkpoint()[0]
    except LocatedError as none:
        return none.message
    return f"the newest readable one is step {step}, which --checkpoint last uses"


def load_policy(run_dir: str | Path, checkpoint: str = "last", env: Mapping[str, Any] | None = None) -> Policy:
    """The run's deterministic policy at `checkpoint`, acting in the training environment changed by `env`.

    Another time limit changes what the time feature means (the share of the episode played): a circuit is retimed
    to decode step indices with the played length (`CircuitActor.time_episodes`), and an MLP's `act` re-expresses the
    feature in the training episode's units (`rl.envs.task.retime`), so either acts at step s as it would at step s
    of a training-length episode, and a shorter episode is exactly the start of a longer one.

    Args:
        run_dir: A run directory made by `train` (or `ncap-train`).
        checkpoint: 'last', 'first', a step, or 'none' (the untrained policy).
        env: `EnvSpec` fields to change, such as links, viscosity, density, time_limit.

    Returns:
        The policy: `act` maps observations (n, obs_size) to actions, with the spec it acts in.

    Raises:
        ConfigError: `run_dir` is not a run, or the checkpoint is missing or unreadable.
        NotTransferable: Another body length for a policy that cannot act in it (an MLP, an unshared circuit).

    Examples:
        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(algo="cmaes", circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> folder = tempfile.TemporaryDirectory()
        >>> run = train(config, f"{folder.name}/run", progress=False)  # one generation of 4 ten-step episodes
        >>> import numpy as np
        >>> from rl.checkpoints import load_policy
        >>> trained = load_policy(run.path)
        >>> trained.module.circuit.named_weights()
        {'bneuron_prop': 1.0706..., 'bneuron_osc': 1.0347..., 'muscle_ipsi': 1.0754..., 'muscle_contra': -0.7150...}
        >>> trained.act(np.zeros((2, trained.spec.obs_size), dtype=np.float32))
        array([[1., 0., 0.],
               [1., 0., 0.]], dtype=float32)
        >>> longer = load_policy(run.path, env={"links": 6})  # the shared weights, recompiled for 5 joints
        >>> longer.module.circuit.n_joints, longer.module.circuit.named_weights() == trained.module.circuit.named_weights()
        (5, True)
        >>> load_policy(run.path, "none").module.circuit.named_weights()  # the run's start
        {'bneuron_prop': 1.0, 'bneuron_osc': 1.0, 'muscle_ipsi': 1.0, 'muscle_contra': -1.0}
        >>> folder.cleanup()
    """
    run = Run(run_dir)
    if not run.config_path.exists():
        raise ConfigError(Location(str(run.path)), "not a run directory (config.yaml is missing)")
    config = RunConfig.load(run.config_path, device="cpu")  # playing needs no GPU, whatever trained it
    checkpointed = read_checkpoint(run, checkpoint)
    torch.manual_seed(config.seed)  # an untrained MLP is the one the run started from
    module, _ = build_policy(config)
    step = None
    if checkpointed is not None:
        step, state = checkpointed
        module.load_state_dict(state["policy"])
    spec = EnvSpec.from_dict({**config.env, **(env or {})})
    if spec.links == config.env_spec.links:
        if isinstance(module, CircuitActor):
            return Policy(_acting(module.time_episodes(spec)), config, spec, module, step)
        return Policy(_acting(module, spec.max_steps, config.env_spec.max_steps), config, spec, module, step)
    where = Location(str(run.config_path), None, "links")
    if not isinstance(module, CircuitActor):
        raise NotTransferable(where, f"an MLP trained on {config.env_spec.links} links cannot read a {spec.links}-link body",
                              "its input size depends on the body; only a shared circuit transfers")
    if not module.compiled.options.weight_sharing:
        raise NotTransferable(where, "an unshared circuit has one weight per joint and does not transfer to another body",
                              "train with weight sharing on")
    circuit = module.circuit
    trained = dict(zip(circuit.parameter_names, circuit.theta.detach().tolist(), strict=True))
    compiled = module.compiled  # recompiled from its own spec and options: a YAML or an artifact source alike
    options = dataclasses.replace(compiled.options, joints=spec.action_size)
    actor = CircuitActor(compile_with_options(compiled.circuit, options), spec)
    if set(actor.circuit.parameter_names) != set(trained):
        raise NotTransferable(where, f"the circuit's parameters differ on {spec.links} links",
                              f"trained {sorted(trained)}, recompiled {sorted(actor.circuit.parameter_names)}")
    set_weights(actor.circuit, trained)
    return Policy(_acting(actor), config, spec, actor, step)


def _acting(module: torch.nn.Module, max_steps: int = 0, trained_steps: int = 0) -> Callable[[np.ndarray], np.ndarray]:
    """The module's deterministic actions.

    With two different lengths, for observations of `max_steps`-action episodes retimed to the `trained_steps` the module learnt
    on (an MLP: it reads the time feature itself).
    """
    if max_steps == trained_steps:
        return lambda observations: deterministic_actions(module, observations, "cpu")
    return lambda observations: deterministic_actions(module, retime(observations, max_steps, trained_steps), "cpu")
