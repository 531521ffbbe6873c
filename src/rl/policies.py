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

import numpy as np
import torch
from torch import Tensor, nn

from ncap_graph import CircuitError, Compiled, compile_circuit, load_artifact
from ncap_graph.compiler.population import NumpyPopulation, clamp
from ncap_graph.compiler.weights import Mask
from ncap_graph.plumbing import Location

from .envs import EnvSpec, joint_limit

__all__ = ["TARGET_SIGNALS", "CircuitActor", "PopulationPolicy", "load_circuit_model"]

# Control signals computed from the nose-to-target vector `to_target` (head frame; the head points along -y).
TARGET_SIGNALS: dict[str, Callable[[Tensor], Tensor]] = {
    "target_x": lambda to_target: -to_target[..., 0:1],  # > 0: the target is on the swimmer's right
    "target_y": lambda to_target: to_target[..., 1:2],  # < 0: the target is ahead
}


def load_circuit_model(source: str | Path, spec: EnvSpec, options: Mapping[str, Any] | None = None,
                       execution: str = "dense") -> Compiled:
    """Compile a circuit YAML for the body in `spec` (or load a `.ncap` artifact) and check it fits.

    Args:
        source: A circuit file, shipped circuit name or `.ncap` artifact.
        spec: The environment: the circuit gets one joint per joint of its body.
        options: `compile_circuit` keyword arguments (modules, weight_sharing, sign_constraints, init, seed, turn_joints,
            constants); `joints` always comes from the body.
        execution: 'dense' (masked layers: what a searched population of weight sets needs), or 'auto' for training
            through gradients (CSR where a layer is large and sparse: the whole connectome's backward stays sparse).

    Returns:
        The compiled circuit.

    Raises:
        CircuitError: The circuit is invalid, or its joint inputs or outputs do not match the body.

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> import ncap_graph as ng
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import load_circuit_model
        >>> compiled = load_circuit_model("swimmer", EnvSpec(links=4))
        >>> compiled.module.n_joints, compiled.module.parameter_names
        (3, ['bneuron_prop', 'bneuron_osc', 'muscle_ipsi', 'muscle_contra'])
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     artifact = ng.save_artifact(ng.compile_circuit("swimmer", joints=5), Path(folder) / "swimmer.ncap")
        ...     try:
        ...         load_circuit_model(artifact, EnvSpec(links=4))
        ...     except ng.CircuitError as error:
        ...         print(error.message)
        ...         print(error.hint)
        the circuit has 5 joint inputs and 5 outputs, but a 4-link swimmer has 3 joints
        compile it with --links 4
    """
    options = dict(options or {})
    if str(source).endswith(".ncap"):
        compiled = load_artifact(source)
    else:
        compiled = compile_circuit(source, joints=spec.action_size, execution=execution, **options)
    outputs = len(compiled.plan.outputs)
    if compiled.module.n_joints != spec.action_size or outputs != spec.action_size:
        raise CircuitError(
            Location(str(source), None, "joints"),
            f"the circuit has {compiled.module.n_joints} joint inputs and {outputs} outputs, "
            f"but a {spec.links}-link swimmer has {spec.action_size} joints",
            f"compile it with --links {spec.links}",
        )
    return compiled


class CircuitActor(nn.Module):
    """Deterministic mean actions of a compiled circuit for flat observations (..., obs_size).

    A stateful circuit's state lives beside it: `step` takes and returns it (training code: PPO's
    rollout and its unroll), `forward` keeps its own (acting, testing, playing, evolution strategies).
    Either way a row whose observation is an episode's first (time feature -1) starts at rest, so an
    episode's actions never depend on the episode before it, whoever steps the environments.

    Args:
        compiled: A circuit compiled for the body in `spec` (see `load_circuit_model`).
        spec: The environment it acts in: the joints' limits, the episode's length, the control signals it provides.

    Raises:
        CircuitError: The circuit reads a control signal the task does not provide.

    Examples:
        >>> import torch
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> actor(torch.zeros(2, spec.obs_size)).shape
        torch.Size([2, 3])
    """

    def __init__(self, compiled: Compiled, spec: EnvSpec):
        super().__init__()
        self.compiled = compiled
        self.circuit = compiled.module
        self.action_size = spec.action_size
        self.joint_limit = joint_limit(spec.links)
        self.to_target = spec.observation_layout.get("to_target")
        provided = list(TARGET_SIGNALS) if self.to_target else []
        unknown = [signal for signal in self.circuit.signals if signal not in provided]
        if unknown:
            offered = f"the control signals {provided}" if provided else "no control signals"
            hint = ("drive right/left/speed from the target, as connectomes/swimmer_navigate.yaml does" if provided
                    else "switch speed/turn control off for swimming, or use env: navigate")
            raise CircuitError(Location(compiled.circuit.file, None, "neurons"),
                               f"the {spec.env} task provides {offered}, but the circuit reads {unknown}", hint)
        self.state: Tensor | None = None  # forward's state of a stateful circuit, one row per observation
        self.time_episodes(spec)

    def time_episodes(self, spec: EnvSpec) -> CircuitActor:
        """Decode the time feature for episodes of `spec`'s length from now on (only its `max_steps` is read).

        The time feature is the share of the episode played, -1 + 2 s / max_steps (`rl.envs.task.time_feature`);
        the length is not in the observation, so the step index s that the oscillators read (and the first step,
        where a stateful circuit starts at rest) can be recovered only with the length of the episode the actor
        acts in, not the one it trained on. Retimed so (`load_policy` for `ncap-play --time-limit`), step s is step
        s whatever the length, and a shorter episode is exactly the start of a longer one with the same seed.
        A `PopulationPolicy` keeps the length its actor had when it was made.

        Args:
            spec: The environment whose episodes the actor acts in from now on.

        Returns:
            This actor.

        Examples:
            >>> from rl.envs.spec import EnvSpec
            >>> from rl.policies import CircuitActor, load_circuit_model
            >>> spec = EnvSpec(links=4)
            >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
            >>> actor.max_steps, actor.time_episodes(EnvSpec(links=4, time_limit=3.0)).max_steps
            (1000, 100)
        """
        self.max_steps = spec.max_steps
        self.episode_start = -1.0 + 1.0 / spec.max_steps  # a time feature at or below it: an episode's first step
        self.state = None  # episodes of another length: forward's next call starts at rest
        return self

    @property
    def stateful(self) -> bool:
        """Whether the circuit has state (leaky neurons or delayed synapses)."""
        return self.circuit.stateful

    def encode(self, observations: Tensor) -> Tensor:
        """The circuit's input layer for a batch of observations (B, obs_size).

        Args:
            observations: Flat observations (B, obs_size).

        Returns:
            The input layer (B, the circuit's input width).
        """
        return self.circuit.encode(*self.circuit_inputs(observations, lambda x: x.clamp_(-1.0, 1.0), self.joint_limit,
                                                        self.max_steps / 2))

    def circuit_inputs(self, observations: Tensor | np.ndarray, clip: Callable, joint_limit: float, half_episode: float) -> tuple:
        """(joint angles in [-1, 1], step indices, control signals) from observations (B, obs_size).

        Torch or numpy (`clip` clamps to [-1, 1]): the time feature runs from -1 to 1 over an episode, so (f + 1) x half an
        episode's steps is the step index, to within rounding.

        Args:
            observations: Flat observations (B, obs_size), a tensor or an array.
            clip: Clamps its argument to [-1, 1] (torch's or numpy's way).
            joint_limit: The joints' limit, in radians (`rl.envs.swim.joint_limit`).
            half_episode: Half the episode's steps.

        Returns:
            (joint angles (B, joints), step indices (B, 1), control signals by name).
        """
        joint_pos = clip(observations[..., : self.action_size] / joint_limit)
        timesteps = (observations[..., -1:] + 1.0) * half_episode
        signals = self.circuit.signals
        to_target = observations[..., self.to_target] if signals else None
        return joint_pos, timesteps, {signal: TARGET_SIGNALS[signal](to_target) for signal in signals}

    def forward(self, observations: Tensor, theta: Tensor | None = None) -> Tensor:
        """Torques (B, action_size); `theta` (B, n_parameters) gives each row its own weights.

        Args:
            observations: Flat observations (..., obs_size).
            theta: One weight set per row; None: the circuit's own.

        Returns:
            The torques (..., action_size); a stateful circuit's state steps on.
        """
        if not self.circuit.stateful:
            lead = observations.shape[:-1]
            x0 = self.encode(observations.reshape(-1, observations.shape[-1]))
            return self.circuit.run(x0, theta=theta).reshape(*lead, -1)
        batch = observations[..., 0].numel()
        if self.state is None or len(self.state) != batch:  # a new set of episodes
            self.state = self.circuit.initial_state(batch).to(observations.device)
        torques, self.state = self.step(observations, self.state, theta)
        return torques

    def inputs(self, observations: Tensor) -> Tensor:
        """A memoryless circuit's input layer for observations (B, obs_size).

        `from_inputs` of it is `forward`'s torques, so that many evaluations on one batch (PPO's epochs) encode it once.

        Args:
            observations: Flat observations (B, obs_size).

        Returns:
            The input layer (`encode`).
        """
        return self.encode(observations)

    def from_inputs(self, inputs: Tensor) -> Tensor:
        """Torques from a memoryless circuit's input layer (`inputs`' output).

        Args:
            inputs: `inputs`' output.

        Returns:
            The torques (B, action_size).

        Raises:
            ValueError: The circuit is stateful.

        Examples:
            >>> import torch
            >>> from rl.envs.spec import EnvSpec
            >>> from rl.policies import CircuitActor, load_circuit_model
            >>> spec = EnvSpec(links=4)
            >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
            >>> observations = torch.zeros(2, spec.obs_size)
            >>> torch.equal(actor.from_inputs(actor.inputs(observations)), actor(observations))
            True
        """
        if self.stateful:
            raise ValueError("a stateful circuit's torques depend on its state as well: use step or unroll")
        return self.circuit.run(inputs)

    def step(self, observations: Tensor, state: Tensor, theta: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """(torques (..., action_size), new state (B, state_size)) one control step on.

        For observations (..., obs_size) and a state (B, state_size), B the observations' batch; rows at an episode's first
        observation start at rest.

        Args:
            observations: Flat observations (..., obs_size).
            state: The circuit's state (B, state_size) (`circuit.initial_state(B)` at rest).
            theta: One weight set per row; None: the circuit's own.

        Returns:
            (torques, the state after the step).

        Examples:
            >>> import torch
            >>> from rl.envs.spec import EnvSpec
            >>> from rl.policies import CircuitActor, load_circuit_model
            >>> spec = EnvSpec(links=4)
            >>> actor = CircuitActor(load_circuit_model("swimmer_cpg", spec), spec)
            >>> actor.stateful
            True
            >>> torques, state = actor.step(torch.zeros(2, spec.obs_size), actor.circuit.initial_state(2))
            >>> torques.shape, state.shape
            (torch.Size([2, 3]), torch.Size([2, 4]))
        """
        lead = observations.shape[:-1]
        flat = observations.reshape(-1, observations.shape[-1])
        first = flat[:, -1:] <= self.episode_start
        torques, state = self.circuit.step(self.encode(flat), self.circuit.restart(state, first), theta)
        return torques.reshape(*lead, -1), state

    def unroll(self, observations: Tensor, state: Tensor) -> Tensor:
        """Torques (T, B, action_size) for a sequence of observations (T, B, obs_size) from a state (B, state_size).

        `step` in a loop, so gradients flow through the whole sequence (and not into `state`, which is given).

        Args:
            observations: A sequence of flat observations (T, B, obs_size).
            state: The circuit's state before the first (B, state_size).

        Returns:
            The torques of every step, (T, B, action_size).
        """
        torques = []
        with self.circuit.shared_weights():
            for obs in observations:
                action, state = self.step(obs, state)
                torques.append(action)
        return torch.stack(torques)

    def population(self, theta: Tensor, mask: Mask | None = None, repeats: int = 1) -> PopulationPolicy:
        """This actor with a weight set per row of `theta`, stepped in numpy (see `PopulationPolicy`).

        Observation rows i * repeats .. (i + 1) * repeats - 1 use the weights `theta[i]` (times `mask[i]`).

        Args:
            theta: Weight sets (members, n_parameters).
            mask: Per-member masks on the weights (lesions); None: none.
            repeats: Observation rows per member (its episodes side by side).

        Returns:
            The population's numpy policy.
        """
        return PopulationPolicy(self, theta, mask, repeats)

    @property
    def parameter_vector(self) -> Tensor:
        """The learnable weights that search methods (ES, CMA-ES) vary: the circuit's `theta`."""
        return self.circuit.theta


class PopulationPolicy:
    """A `CircuitActor` with a weight set per row, numpy observations (B, obs_size) in and torques out.

    For search methods on the CPU: the actor's encoding and the circuit (`ncap_graph.compiler.population.NumpyPopulation`)
    as the same float32 operations, without torch's per-operation dispatch. A stateful circuit keeps its state here, and
    rows at an episode's first observation start at rest, as in `CircuitActor.step`.

    Args:
        actor: The actor whose encoding and circuit it runs.
        theta: Weight sets (members, n_parameters).
        mask: Per-member masks on the weights (lesions); None: none.
        repeats: Observation rows per member.

    Examples:
        >>> import numpy as np
        >>> import torch
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> weights = actor.parameter_vector.detach()
        >>> policy = actor.population(torch.stack([weights, 2 * weights]))  # two members
        >>> observations = np.zeros((2, spec.obs_size), dtype=np.float32)
        >>> observations[:, 0] = 0.5  # the first joint bent
        >>> policy(observations)
        array([[1.        , 0.31830987, 0.        ],
               [1.        , 1.        , 0.        ]], dtype=float32)
    """

    def __init__(self, actor: CircuitActor, theta: Tensor, mask: Mask | None = None, repeats: int = 1):
        self.actor, self.circuit = actor, NumpyPopulation(actor.circuit, theta, mask, repeats)
        self._joint_limit = np.float32(actor.joint_limit)
        self._half_episode = np.float32(actor.max_steps / 2)
        self._episode_start = np.float32(actor.episode_start)

    def encode(self, observations: np.ndarray) -> np.ndarray:
        """`CircuitActor.encode` in numpy, bit for bit.

        Args:
            observations: Flat observations (B, obs_size).

        Returns:
            The circuit's input layer (B, input width), float32.
        """
        clip = lambda x: clamp(x, -1.0, 1.0)  # noqa: E731
        return self.circuit.encode(*self.actor.circuit_inputs(observations, clip, self._joint_limit, self._half_episode))

    def __call__(self, observations: np.ndarray) -> np.ndarray:
        """Torques (B, action_size) for observations (B, obs_size), row i with its weight set; steps the state."""
        return self.circuit.step(self.encode(observations), observations[:, -1] <= self._episode_start)
