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


class Algorithm(Protocol):
    """What the trainer asks of a learning algorithm: learn for some steps, act, save and resume, close.

    Attributes:
        env_steps: Every environment step taken so far, all rollouts counted.
        steps_per_round: `train` takes whole rounds of this many steps (a generation, a segment, one step of each env).
    """

    env_steps: int  # every environment step taken so far, all rollouts counted
    steps_per_round: int  # `train` takes whole rounds of this many steps (a generation, a segment, one step of each env)

    def train(self, steps: int) -> dict[str, float]:
        """Learn until at least `steps` more environment steps are taken; returns metrics to log."""

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Deterministic test actions (n, action_size) for observations (n, obs_size)."""

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to resume: weights, optimiser, normaliser, RNG states (plain data + tensors)."""

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume from a `state_dict`."""

    def close(self) -> None:
        """Stop the environment workers and any learner process."""


class FinishedEpisodes:
    """The episodes that finish during one `train` call, gathered from each batched step.

    Their scores, lengths and the task's metrics (the navigate task's reaches).
    """

    def __init__(self, spec: EnvSpec):
        self.metric_names = spec.metric_names
        self.scores: list[float] = []
        self.lengths: list[int] = []
        self.metrics: list[np.ndarray] = []

    def add(self, result: StepResult) -> None:
        """Gather the episodes that ended with this step."""
        ended = result.resets
        if not ended.any():
            return
        self.scores.extend(result.episode_scores[ended].tolist())
        self.lengths.extend(result.episode_lengths[ended].tolist())
        self.metrics.extend(result.episode_metrics[ended])

    def log(self) -> dict[str, float]:
        """The mean score and length of the gathered episodes, and their metrics' summaries; {} if none ended."""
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
    """
    metrics = {}
    for key in updates[0] if updates else ():
        values = [u[key] for u in updates]
        metrics[key] = float(np.mean(torch.stack(values).tolist() if isinstance(values[0], torch.Tensor) else values))
    return {**metrics, **episodes.log()}


def deterministic_actions(policy: nn.Module, observations: np.ndarray, device: torch.device | str) -> np.ndarray:
    """A policy's noise-free actions for numpy observations: every algorithm's `act`."""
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
