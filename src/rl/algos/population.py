"""Scores of a population of circuit weight vectors, each over whole episodes.

In one process, the population's episodes run as one batch of environments and the circuit is called
once per step with per-member weights. With workers, the population is split into shards, and each
worker process runs its shard's episodes start to end, circuit included: the policy call no longer
waits between the workers' environment steps, and only the weight vectors and the returns cross the
process boundary, once per generation. Member i's episode e is environment `seed + i * episodes + e`
(`seed + e` with common episodes) whatever the sharding, so the scores do not depend on the number of workers.
"""

from __future__ import annotations

import copy
import itertools
import os
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any

import numpy as np
import torch

from ..envs import EnvSpec, VectorEnv
from ..envs.navigate import summarize
from ..memory import release_freed_memory
from ..policies import CircuitActor
from ..workers import Worker, process_context, serve, stop

__all__ = ["PopulationRollout"]


class _Batch:
    """A slice of the population, stepped in this process: its episodes side by side."""

    def __init__(self, actor: CircuitActor, spec: EnvSpec, episodes: int, seeds: list[int], device: torch.device):
        self.actor, self.episodes, self.device = actor, episodes, device
        self.env = VectorEnv(spec, len(seeds), seed=seeds, workers=0)
        self.observations = self.env.reset()
        self.max_steps = spec.max_steps

    def skip(self, rounds: int) -> None:
        """Skip `rounds` episodes of every environment: an episode's only randomness is its initial state."""
        for _ in range(rounds):
            self.observations = self.env.reset()

    def scores(self, thetas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Run one episode in every environment (they all start and end together).

        (members,) mean returns, and each episode's task metrics (environments × `spec.metric_names`).
        """
        rows = torch.as_tensor(np.repeat(thetas, self.episodes, axis=0), dtype=torch.float32, device=self.device)
        returns = np.zeros(self.env.n_envs)
        act = self._policy(rows)
        for _ in range(self.max_steps):
            result = self.env.step(act(self.observations))
            returns += result.rewards
            self.observations = result.observations
        del act  # this generation's weights, before the heap is trimmed
        release_freed_memory()  # a long run's memory stays flat (see rl.memory)
        return returns.reshape(len(thetas), self.episodes).mean(axis=1), result.episode_metrics

    def _policy(self, rows: torch.Tensor) -> Callable[[np.ndarray], np.ndarray]:
        """Torques for numpy observations, row i with the weights `rows[i]`.

        In numpy on the CPU (`PopulationPolicy`: the circuit's small products cost less there than torch's dispatch), else the
        actor on the device.
        """
        if self.device.type == "cpu":
            return self.actor.population(rows)

        def act(observations: np.ndarray) -> np.ndarray:
            with torch.no_grad():
                return self.actor(torch.from_numpy(observations).to(self.device), theta=rows).cpu().numpy()
        return act

    def close(self) -> None:
        self.env.close()


def _serve(conn: Connection, actor: CircuitActor, spec: EnvSpec, episodes: int, seeds: list[int]) -> None:
    """A worker.

    One `_Batch` on the CPU, answering `scores` and `skip` requests (`rl.workers.serve`); its first reply, once the batch is
    built, says it is ready.
    """
    torch.set_num_threads(1)
    batch = _Batch(actor, spec, episodes, seeds, torch.device("cpu"))
    try:
        conn.send(None)
        serve(conn, batch)
    finally:
        batch.close()


class PopulationRollout:
    """Mean episode return of each population member over `episodes` episodes; counts every env step.

    `workers=None` uses one process per core (up to the population size), `workers=0` runs in-process.
    With `common_episodes`, every member plays the same `episodes` episodes each round (common random numbers:
    members are ranked on their weights, not on their luck with the initial states and targets).

    Args:
        actor: The circuit actor; each member sets its weights.
        spec: The environment.
        population: Members per round.
        episodes: Episodes per member per round.
        seed: The first environment's seed.
        workers: Rollout processes (see above).
        device: Where the actor runs in this process (workers step on the CPU).
        common_episodes: Every member plays the same episodes.

    Raises:
        ValueError: `workers` is negative.

    Examples:
        >>> import numpy as np
        >>> import torch
        >>> from rl.algos.population import PopulationRollout
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(env="navigate", links=4, time_limit=0.3)  # 10-step episodes
        >>> actor = CircuitActor(load_circuit_model("swimmer_navigate", spec), spec)
        >>> rollout = PopulationRollout(actor, spec, population=2, episodes=2, seed=0, workers=0, device=torch.device("cpu"))
        >>> weights = actor.parameter_vector.detach().numpy()
        >>> rollout.scores(np.stack([weights, 0.5 * weights])), rollout.env_steps
        (array([3.04138158, 0.12750851]), 40)
        >>> rollout.take_metrics()  # the navigate task's, over the round's 4 episodes
        {'train/targets_reached/mean': 0.0, 'train/success_rate': 0.0, 'train/time_to_reach/mean': nan,
         'train/final_distance/mean': 1.0726...}
        >>> rollout.close()
    """

    def __init__(self, actor: CircuitActor, spec: EnvSpec, population: int, episodes: int, seed: int, workers: int | None,
                 device: torch.device, common_episodes: bool = False):
        workers = min(population, os.cpu_count() or 1) if workers is None else min(workers, population)
        if workers < 0:
            raise ValueError(f"workers must be >= 0, got {workers}")
        self.population, self.episodes, self.max_steps = population, episodes, spec.max_steps
        self.metric_names = spec.metric_names
        self.episode_metrics: list[np.ndarray] = []  # since the last `take_metrics`
        self.env_steps = 0
        self.rounds = 0  # episodes each environment has run
        self._local: _Batch | None = None
        self._shards: list[tuple[slice, Worker]] = []
        seeds = [seed + (e if common_episodes else member * episodes + e)
                 for member in range(population) for e in range(episodes)]
        if workers == 0:
            self._local = _Batch(actor, spec, episodes, seeds, device)
            return
        context, cpu_actor = process_context(), copy.deepcopy(actor).cpu()  # workers step on the CPU
        bounds = np.linspace(0, population, workers + 1).round().astype(int)
        try:
            for lo, hi in itertools.pairwise(bounds):
                arguments = (cpu_actor, spec, episodes, seeds[lo * episodes : hi * episodes])
                worker = Worker(context, _serve, arguments, f"population-{lo}-{hi}", "population worker")
                self._shards.append((slice(lo, hi), worker))
            for _, worker in self._shards:
                worker.reply()  # ready
        except BaseException:
            self.close()
            raise

    @property
    def steps_per_round(self) -> int:
        """Environment steps per generation: every candidate's episodes played in full.

        Returns:
            population x episodes x max_steps.
        """
        return self.population * self.episodes * self.max_steps

    def fast_forward(self, rounds: int) -> None:
        """Advance every environment's episode stream to episode `rounds`, as a resumed run must.

        Args:
            rounds: The rounds a checkpointed rollout had run (`rounds`).
        """
        self._run("skip", rounds - self.rounds)
        self.rounds = rounds

    def scores(self, thetas: np.ndarray) -> np.ndarray:
        """(population,) mean returns of one round of episodes, one weight vector per member.

        Args:
            thetas: (population, n_parameters) weights.

        Returns:
            Each member's mean return over its episodes.

        Raises:
            WorkerError: A rollout worker failed.
        """
        scores, metrics = self._run("scores", thetas)
        self.episode_metrics.append(metrics)
        self.env_steps += self.steps_per_round
        self.rounds += 1
        return scores

    def take_metrics(self) -> dict[str, float]:
        """Log columns of the task metrics of the episodes run since the last call (none for the swim task).

        Returns:
            `rl.envs.navigate.summarize`'s columns, prefixed `train`.
        """
        metrics = np.concatenate(self.episode_metrics) if self.episode_metrics else np.empty((0, len(self.metric_names)))
        self.episode_metrics = []
        return summarize(dict(zip(self.metric_names, metrics.T, strict=True)), "train")

    def _run(self, command: str, argument: Any) -> Any:
        if self._local is not None:
            return getattr(self._local, command)(argument)
        for members, worker in self._shards:  # all shards start before any answer is awaited
            worker.request(command, argument[members] if command == "scores" else argument)
        answers = [worker.reply() for _, worker in self._shards]
        if command == "scores":
            return tuple(np.concatenate(part) for part in zip(*answers, strict=True))
        return None

    def close(self) -> None:
        """Stop the rollout workers."""
        if self._local is not None:
            self._local.close()
        stop([worker for _, worker in self._shards])
        self._shards = []
