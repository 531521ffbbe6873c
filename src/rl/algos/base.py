"""What every learning algorithm offers the trainer: train for a step budget, act, checkpoint.

Algorithms read top to bottom in their own module; the trainer only sees this protocol, so PPO,
DDPG, ES and CMA-ES share one run directory format, one log and one checkpoint scheme.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import Any, Protocol

import numpy as np
import torch
from torch import nn

from ..envs import EnvSpec, StepResult
from ..envs.navigate import summarize

__all__ = ["Algorithm", "FinishedEpisodes", "deterministic_actions", "epoch_metrics"]


class Algorithm(Protocol):
    """What the trainer asks of a learning algorithm: learn for some steps, act, save and resume, close.

    Attributes:
        env_steps: Every environment step taken so far, all rollouts counted.
        steps_per_round: `train` takes whole rounds of this many steps (a generation, a segment, one step of each env).

    Examples:
        >>> import numpy as np
        >>> from rl.algos.evolution import ES, ESConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10-step episodes
        >>> algo = ES(CircuitActor(load_circuit_model("swimmer", spec), spec), spec, ESConfig(population=2, workers=0), seed=0)
        >>> algo.steps_per_round  # a generation: 2 candidates x 1 episode x 10 steps
        20
        >>> sorted(algo.train(algo.steps_per_round)), algo.env_steps
        (['es/gradient_norm', 'train/episode_score/max', 'train/episode_score/mean'], 20)
        >>> algo.act(np.zeros((1, spec.obs_size), dtype=np.float32)).shape
        (1, 3)
        >>> algo.close()
    """

    env_steps: int  # every environment step taken so far, all rollouts counted
    steps_per_round: int  # `train` takes whole rounds of this many steps (a generation, a segment, one step of each env)

    def train(self, steps: int) -> dict[str, float]:
        """Learn until at least `steps` more environment steps are taken; returns metrics to log.

        Args:
            steps: Environment steps to take at least (whole rounds).

        Returns:
            Log columns by name (`train/episode_score/mean`, the algorithm's own).
        """

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Deterministic test actions (n, action_size) for observations (n, obs_size).

        Args:
            observations: (n, obs_size) observations.

        Returns:
            (n, action_size) actions.
        """

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to resume: weights, optimiser, normaliser, RNG states (plain data + tensors).

        Returns:
            Data `torch.save` writes and `torch.load(weights_only=True)` reads.
        """

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume from a `state_dict`.

        Args:
            state: `state_dict`'s data, from an algorithm built with the same settings.
        """

    def close(self) -> None:
        """Stop the environment workers and any learner process."""


class FinishedEpisodes:
    """The episodes that finish during one `train` call, gathered from each batched step.

    Their scores, lengths and the task's metrics (the navigate task's reaches).

    Args:
        spec: The environment, for its metrics' names.

    Examples:
        >>> import numpy as np
        >>> from rl.algos.base import FinishedEpisodes
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.vector import VectorEnv
        >>> spec = EnvSpec(env="navigate", links=4, time_limit=0.06)  # episodes of 2 steps
        >>> episodes = FinishedEpisodes(spec)
        >>> with VectorEnv(spec, n_envs=2, seed=0, workers=0) as env:
        ...     _ = env.reset()
        ...     for _ in range(2):
        ...         episodes.add(env.step(np.full((2, 3), 0.5)))
        >>> episodes.scores, episodes.lengths
        ([0.1916949..., 0.9689084...], [2, 2])
        >>> episodes.log()
        {'train/episode_score/mean': 0.58030168..., 'train/episode_length/mean': 2.0, 'train/episodes': 2.0,
         'train/targets_reached/mean': 0.0, 'train/success_rate': 0.0, 'train/time_to_reach/mean': nan,
         'train/final_distance/mean': 0.44206805...}
    """

    def __init__(self, spec: EnvSpec):
        self.metric_names = spec.metric_names
        self.scores: list[float] = []
        self.lengths: list[int] = []
        self.metrics: list[np.ndarray] = []

    def add(self, result: StepResult) -> None:
        """Gather the episodes that ended with this step.

        Args:
            result: A batched step of `VectorEnv`.
        """
        ended = result.resets
        if not ended.any():
            return
        self.scores.extend(result.episode_scores[ended].tolist())
        self.lengths.extend(result.episode_lengths[ended].tolist())
        self.metrics.extend(result.episode_metrics[ended])

    def log(self) -> dict[str, float]:
        """The mean score and length of the gathered episodes, and their metrics' summaries; {} if none ended.

        Returns:
            Log columns by name (`train/...`).
        """
        if not self.scores:
            return {}
        metrics = np.array(self.metrics).reshape(len(self.scores), len(self.metric_names))
        return {
            "train/episode_score/mean": float(np.mean(self.scores)),
            "train/episode_length/mean": float(np.mean(self.lengths)),
            "train/episodes": float(len(self.scores)),
            **summarize(dict(zip(self.metric_names, metrics.T, strict=True)), "train"),
        }


def epoch_metrics(updates: Sequence[Mapping[str, float | torch.Tensor]], episodes: FinishedEpisodes) -> dict[str, float]:
    """What a gradient-based algorithm logs per `train` call.

    Its update metrics averaged (floats, or 0-d tensors read here in one go), and the episodes that finished meanwhile.

    Args:
        updates: Each gradient update's metrics, the same keys in each.
        episodes: The episodes finished during the call.

    Returns:
        Each update metric's mean, then `episodes.log()`.

    Examples:
        >>> import torch
        >>> from rl.algos.base import FinishedEpisodes, epoch_metrics
        >>> from rl.envs.spec import EnvSpec
        >>> updates = [{"ppo/kl": torch.tensor(0.01)}, {"ppo/kl": torch.tensor(0.02)}]
        >>> epoch_metrics(updates, FinishedEpisodes(EnvSpec()))  # no episode ended
        {'ppo/kl': 0.0149...}
    """
    metrics = {}
    for key in updates[0] if updates else ():
        values = [u[key] for u in updates]
        metrics[key] = float(np.mean(torch.stack(values).tolist() if isinstance(values[0], torch.Tensor) else values))
    return {**metrics, **episodes.log()}


def deterministic_actions(policy: nn.Module, observations: np.ndarray, device: torch.device | str) -> np.ndarray:
    """A policy's noise-free actions for numpy observations: every algorithm's `act`.

    Args:
        policy: Maps float32 observations to actions (a `CircuitActor`, a `GaussianActor`'s mean, any module).
        observations: (n, obs_size) observations.
        device: Where the policy lives.

    Returns:
        (n, action_size) actions, on the CPU, without gradient.

    Examples:
        >>> import numpy as np
        >>> import torch
        >>> from rl.algos.base import deterministic_actions
        >>> deterministic_actions(torch.nn.Tanh(), np.array([[0.0, 10.0]]), "cpu")
        array([[0., 1.]], dtype=float32)
    """
    with torch.no_grad():
        return policy(torch.as_tensor(observations, dtype=torch.float32, device=device)).cpu().numpy()


def trainable(module: nn.Module) -> list[nn.Parameter]:
    """Parameters an optimiser may change (fixed buffers and frozen weights left out)."""
    return [p for p in module.parameters() if p.requires_grad]


def adam(parameters: Iterable[nn.Parameter], lr: float) -> torch.optim.Adam:
    """Adam as one fused kernel per step (on the CPU too): ~0.6 ms less per D4PG update than the foreach loop."""
    return torch.optim.Adam(parameters, lr=lr, fused=True)


def gradient_step(optimizer: torch.optim.Optimizer, module: nn.Module, loss: torch.Tensor,
                  max_grad_norm: float | None = None) -> None:
    """One optimiser step on `loss`, the module's gradients clipped to `max_grad_norm` first if given."""
    optimizer.zero_grad()
    loss.backward()
    if max_grad_norm is not None:
        nn.utils.clip_grad_norm_(trainable(module), max_grad_norm)
    optimizer.step()


@contextmanager
def learner_threads(configured: int | None, workers: int) -> Iterator[None]:
    """Let the learner use `configured` torch threads for the duration (by default one per environment worker).

    Never fewer than it has).

    Collection and learning take turns: while the learner updates, the environment workers wait, each
    with its core idle, so an update may use one thread per worker (PPO with the circuit: 446 -> 374 ms
    per 4096-step segment on 2 cores). Torch's CPU kernels split work by thread count alone, so a run
    stays reproducible on the same machine.
    """
    threads = workers if configured is None else configured
    previous = torch.get_num_threads()
    torch.set_num_threads(max(previous, threads))
    try:
        yield
    finally:
        torch.set_num_threads(previous)
