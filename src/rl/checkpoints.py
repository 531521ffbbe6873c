"""Policies from run directories: a run's policy at a checkpoint, for the body it trained on or another.

A shared circuit transfers to any body length: it is recompiled for the new body with its trained
shared weights (the same parameter names). An unshared circuit (one weight per joint) or an MLP whose
observation size changes does not: that is a `NotTransferable`, not a crash.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ncap_graph import CircuitError, compile_with_options, set_weights
from ncap_graph.errors import Location

from .algos.base import deterministic_actions
from .envs import EnvSpec
from .policies import CircuitActor
from .trainer import Run, RunConfig, build_policy


class NotTransferable(CircuitError):
    """The run's policy cannot act in the requested body (its input or parameter layout would change)."""


@dataclass
class Policy:
    """A run's deterministic policy for one environment spec."""

    act: Callable[[np.ndarray], np.ndarray]
    config: RunConfig  # the run's training config
    spec: EnvSpec  # the environment the policy acts in (the training one, or the transfer target)
    module: torch.nn.Module  # the CircuitActor or the MLP actor
    step: int | None  # the checkpoint's step; None: the untrained policy


def checkpoint_step(run: Run, checkpoint: str) -> int | None:
    """The step of a checkpoint name: 'last', 'first', a step number, or 'none' (untrained: None)."""
    steps = run.checkpoint_steps()
    if checkpoint == "none":
        return None
    if checkpoint in ("last", "first"):
        if not steps:
            raise CircuitError(Location(str(run.checkpoints)), "the run has no checkpoint yet")
        return steps[-1] if checkpoint == "last" else steps[0]
    if checkpoint.isdigit() and int(checkpoint) in steps:
        return int(checkpoint)
    raise CircuitError(Location(str(run.checkpoints)), f"no checkpoint '{checkpoint}'",
                       f"expected last, first, none or one of {steps}")


def load_policy(run_dir: str | Path, checkpoint: str = "last", env: Mapping[str, Any] | None = None) -> Policy:
    """The run's deterministic policy at `checkpoint`, acting in the training environment changed by `env`
    (EnvSpec fields such as links, viscosity, density, time_limit)."""
    run = Run(run_dir)
    if not run.config_path.exists():
        raise CircuitError(Location(str(run.path)), "not a run directory (config.yaml is missing)")
    config = RunConfig.load(run.config_path, device="cpu")  # playing needs no GPU, whatever trained it
    step = checkpoint_step(run, checkpoint)
    torch.manual_seed(config.seed)  # an untrained MLP is the one the run started from
    module, _ = build_policy(config)
    if step is not None:
        module.load_state_dict(run.load_checkpoint(step)["policy"])
    spec = EnvSpec.from_dict({**config.env, **(env or {})})
    if spec.links == config.env_spec.links:
        return Policy(_acting(module), config, spec, module, step)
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


def _acting(module: torch.nn.Module) -> Callable[[np.ndarray], np.ndarray]:
    return lambda observations: deterministic_actions(module, observations, "cpu")
