"""PPO's critic learning.

The values of a segment, then full-batch regression on its lambda-returns, in turn with the actor or in a process of its own.

Fitting the critic needs only the segment's observations and returns, and neither the actor's epochs nor the
collection of the next segment read the critic, so on the CPU it can learn in a second process meanwhile
(`CriticProcess`), on a core that would otherwise wait. That process holds the critic, its optimiser and its own
copy of the observation normaliser, and does what fitting in turn (`CriticFit`) does, in the same order: the
values, the fit on observations normalised with the statistics from before the segment, then the normaliser's
update with the segment. With one torch thread on both sides the two give the same numbers bit for bit (tested).
"""

from __future__ import annotations

import copy
import importlib
from concurrent.futures import Future
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from typing import Any

import torch

from ..networks import Critic, ObservationNormalizer
from ..workers import PRELOAD, Worker, process_context, serve, stop
from .base import adam, gradient_step, trainable


class CriticFit:
    """The critic learning in this process; `fit` returns once it has learnt."""

    def __init__(self, critic: Critic, lr: float, epochs: int, max_grad_norm: float | None):
        self.critic, self.epochs, self.max_grad_norm = critic, epochs, max_grad_norm
        self.optimizer = adam(trainable(critic), lr)

    def values(self, observations: torch.Tensor, next_observations: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """V of every observation (flat) and of the state each step reached."""
        with torch.no_grad():
            return self.critic(observations), self.critic(next_observations)

    def fit(self, observations: torch.Tensor, returns: torch.Tensor) -> Future[float]:
        """`learn`, its loss as a future (done here; `CriticProcess` answers later)."""
        done: Future[float] = Future()
        done.set_result(self.learn(observations, returns))
        return done

    def learn(self, observations: torch.Tensor, returns: torch.Tensor) -> float:
        """`epochs` full-batch steps on the squared error to `returns`; the last step's loss."""
        inputs = self.critic.inputs(observations)  # normalised once for every epoch
        for _ in range(self.epochs):
            loss = (self.critic.value(inputs) - returns).square().mean()
            gradient_step(self.optimizer, self.critic, loss, self.max_grad_norm)
        return loss.item()

    def learnt(self) -> None:
        """Every fit has finished and `critic` holds its weights (here: always)."""

    def optimizer_state(self) -> dict[str, Any]:
        """The critic optimiser's state, for a checkpoint."""
        return self.optimizer.state_dict()

    def load(self, critic: dict[str, Any], optimizer: dict[str, Any]) -> None:
        """Resume the critic and its optimiser from a checkpoint."""
        self.critic.load_state_dict(critic)
        self.optimizer.load_state_dict(optimizer)

    def close(self) -> None:
        """Nothing to release here."""
        pass


class _Learner(CriticFit):
    """A `CriticFit` in the critic's process.

    After each fit its normaliser (a copy) learns the segment too, as PPO's does in the main process.
    """

    def learn(self, observations: torch.Tensor, returns: torch.Tensor) -> float:
        loss = super().learn(observations, returns)
        for module in self.critic.modules():
            if isinstance(module, ObservationNormalizer):
                module.update(observations)
        return loss

    def critic_state(self) -> dict[str, Any]:
        return self.critic.state_dict()


# The critic's process steps a torch optimiser, whose first `zero_grad` (like its constructor) imports torch._dynamo:
# ~1.1 s here, which PPO's first epoch waited for. The process server imports it once, before it forks; a server
# that some other caller started without it leaves the import to `_serve`, at the start, beside PPO's own start-up.
_PRELOAD = (*PRELOAD, "torch._dynamo")


def _serve(conn: Connection, learner: _Learner) -> None:
    """The critic's process: the learner's methods, answered in order (`rl.workers.serve`)."""
    torch.set_num_threads(1)
    importlib.import_module("torch._dynamo")  # already there when the server preloaded it (see _PRELOAD)
    serve(conn, learner)


class CriticProcess:
    """`CriticFit`'s interface, the learning done in a process of its own (CPU only).

    `fit` returns at once; its loss, and every later call's answer, come back in order, so `values` for the next
    segment waits for the fit before. `learnt` waits for every fit and copies the weights into `critic`, which
    this process keeps as the critic's mirror (for checkpoints and callers).
    """

    def __init__(self, critic: Critic, lr: float, epochs: int, max_grad_norm: float | None):
        self.critic = critic
        learner = _Learner(copy.deepcopy(critic).cpu(), lr, epochs, max_grad_norm)
        self._worker = Worker(process_context(preload=_PRELOAD), _serve, (learner,), "ppo-critic", "the critic's process")
        self._pending: list[Future[float]] = []  # fits whose answer has not been read yet

    @property
    def _process(self) -> BaseProcess:
        """The critic's process."""
        return self._worker.process

    @staticmethod
    def start_server() -> None:
        """Start the process server now, so that its imports overlap this process's own start-up."""
        process_context(preload=_PRELOAD, start=True)

    def _call(self, method: str, *arguments: Any) -> Any:
        self._worker.request(method, *arguments)
        self._drain()
        return self._worker.reply()

    def _drain(self) -> None:
        """Read the answers of the fits sent before (each a loss), oldest first."""
        while self._pending:
            self._pending.pop(0).set_result(self._worker.reply())

    def values(self, observations: torch.Tensor, next_observations: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """V of `observations` and of `next_observations`, computed in the critic's process."""
        return self._call("values", observations, next_observations)

    def fit(self, observations: torch.Tensor, returns: torch.Tensor) -> Future[float]:
        """Start fitting the critic to `returns` in its process; the future holds the loss."""
        self._worker.request("learn", observations, returns)
        self._pending.append(Future())
        return self._pending[-1]

    def learnt(self) -> None:
        """Copy the fitted critic's weights back into this process."""
        self.critic.load_state_dict(self._call("critic_state"))

    def optimizer_state(self) -> dict[str, Any]:
        """The critic optimiser's state, from its process."""
        return self._call("optimizer_state")

    def load(self, critic: dict[str, Any], optimizer: dict[str, Any]) -> None:
        """Resume the critic and its optimiser, here and in its process."""
        self._call("load", critic, optimizer)
        self.critic.load_state_dict(critic)

    def close(self) -> None:
        """Stop the critic's process."""
        stop([self._worker])
