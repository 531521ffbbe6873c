"""Policies that read the flat swimmer observation: the compiled circuit as an actor.

The circuit sees what the seed's `SwimmerActor` gives it: joint angles divided by the joint limit
2π/links and clipped to [-1, 1], and the timestep recovered from the time feature. It reads raw
observations (no normalisation): the circuit's weights are meaningful only in those units. On the
navigate task its control inputs may read the target (`TARGET_SIGNALS`), in metres in the head frame,
so a controller declared in the circuit turns the target's direction into turn and speed commands.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import torch
from torch import Tensor, nn

from ncap_graph import CircuitError, Compiled, compile_circuit, load_artifact
from ncap_graph.errors import Location

from .envs import EnvSpec, joint_limit

# Control signals computed from the nose-to-target vector `to_target` (head frame; the head points along -y).
TARGET_SIGNALS: dict[str, Callable[[Tensor], Tensor]] = {
    "target_x": lambda to_target: -to_target[..., 0:1],  # > 0: the target is on the swimmer's right
    "target_y": lambda to_target: to_target[..., 1:2],  # < 0: the target is ahead
}


def load_circuit_model(source: str | Path, spec: EnvSpec, options: Mapping[str, Any] | None = None) -> Compiled:
    """Compile a circuit YAML for the body in `spec` (or load a `.ncap` artifact) and check it fits.

    `options` are `compile_circuit` keyword arguments (modules, weight_sharing, sign_constraints,
    init, seed, turn_joints, constants); `joints` always comes from the body.
    """
    options = dict(options or {})
    if str(source).endswith(".ncap"):
        compiled = load_artifact(source)
    else:
        compiled = compile_circuit(source, joints=spec.action_size, execution="dense", **options)
    outputs = len(compiled.plan.outputs)
    if compiled.module.n_joints != spec.action_size or outputs != spec.action_size:
        raise CircuitError(
            Location(str(source), None, "joints"),
            f"the circuit has {compiled.module.n_joints} joint inputs and {outputs} outputs, "
            f"but a {spec.links}-link swimmer has {spec.action_size} joints",
            f"compile it with --joints {spec.action_size}",
        )
    return compiled


class CircuitActor(nn.Module):
    """Deterministic mean actions of a compiled circuit for flat observations (..., obs_size)."""

    def __init__(self, compiled: Compiled, spec: EnvSpec):
        super().__init__()
        self.compiled = compiled
        self.circuit = compiled.module
        self.action_size = spec.action_size
        self.joint_limit = joint_limit(spec.links)
        self.max_steps = spec.max_steps
        self.to_target = spec.observation_layout.get("to_target")
        provided = list(TARGET_SIGNALS) if self.to_target else []
        unknown = [signal for signal in self.circuit.signals if signal not in provided]
        if unknown:
            offered = f"the control signals {provided}" if provided else "no control signals"
            hint = ("drive right/left/speed from the target, as connectomes/swimmer_navigate.yaml does" if provided
                    else "switch speed/turn control off for swimming, or use env: navigate")
            raise CircuitError(Location(compiled.circuit.file, None, "neurons"),
                               f"the {spec.env} task provides {offered}, but the circuit reads {unknown}", hint)

    def encode(self, observations: Tensor) -> Tensor:
        """The circuit's input layer for a batch of observations (B, obs_size)."""
        joint_pos = torch.clamp(observations[..., : self.action_size] / self.joint_limit, -1.0, 1.0)
        timesteps = (observations[..., -1:] + 1.0) / 2.0 * self.max_steps
        controls = {}
        if self.circuit.signals:
            to_target = observations[..., self.to_target]
            controls = {signal: TARGET_SIGNALS[signal](to_target) for signal in self.circuit.signals}
        return self.circuit.encode(joint_pos, timesteps, controls)

    def forward(self, observations: Tensor, theta: Tensor | None = None) -> Tensor:
        """Torques (B, action_size); `theta` (B, n_parameters) gives each row its own weights."""
        lead = observations.shape[:-1]
        x0 = self.encode(observations.reshape(-1, observations.shape[-1]))
        return self.circuit.run(x0, theta=theta).reshape(*lead, -1)

    @property
    def parameter_vector(self) -> Tensor:
        """The learnable weights that search methods (ES, CMA-ES) vary: the circuit's `theta`."""
        return self.circuit.theta
