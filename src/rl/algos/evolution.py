"""Evolution strategies over a circuit's learnable weights: OpenAI-ES and CMA-ES.

Both search only `theta`, the circuit's learnable parameters (4 for the swimmer, 239 for the whole worm), and
score a whole population per generation with `PopulationRollout` (whole episodes in worker processes). Every
environment step of every rollout counts towards `env_steps`. CMA-ES adapts a full covariance up to
`FULL_COVARIANCE_MAX` parameters and a diagonal one beyond (sep-CMA-ES, Ros & Hansen 2008): a full n x n
covariance needs on the order of n^2 evaluations to learn and its eigendecomposition each generation costs n^3.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

import cmaes
import numpy as np
import torch

from ..envs import EnvSpec
from ..policies import CircuitActor
from .base import deterministic_actions
from .population import PopulationRollout
from .settings import SettingError, check_settings

__all__ = ["CMAES", "ES", "FULL_COVARIANCE_MAX", "CMAESConfig", "ESConfig"]

FULL_COVARIANCE_MAX = 100  # CMA-ES's 'auto' covariance is full up to this many parameters, diagonal beyond
_BOUNDS = {"excitatory": (0.0, 1.0), "positive": (0.0, 1.0), "inhibitory": (-1.0, 0.0), "unsigned": (-1.0, 1.0)}


def _parameter_bounds(actor: CircuitActor, bound: float) -> np.ndarray:
    """Box per parameter from its sign.

    Searching below an excitatory weight's 0 is searching a flat, clamped direction (where an unbounded CMA-ES lets sigma drift to
    ~150).
    """
    signs = [p.sign for p in actor.compiled.plan.parameters]
    return np.array([_BOUNDS[s] for s in signs], dtype=np.float64) * bound


class _Search:
    """What CMA-ES and ES share: a circuit actor whose weights they set, evaluated by a rollout."""

    actor: CircuitActor
    rollout: PopulationRollout
    device: torch.device

    @property
    def env_steps(self) -> int:
        return self.rollout.env_steps

    @property
    def steps_per_round(self) -> int:
        """A generation: every candidate's episodes."""
        return self.rollout.steps_per_round

    def act(self, observations: np.ndarray) -> np.ndarray:
        """The circuit's actions with the search's current mean weights.

        Args:
            observations: (n, obs_size) observations.

        Returns:
            (n, action_size) actions.
        """
        return deterministic_actions(self.actor, observations, self.device)

    def close(self) -> None:
        """Stop the rollout workers."""
        self.rollout.close()


@dataclass
class CMAESConfig:
    """CMA-ES's settings.

    Attributes:
        population: Candidates per generation; None: 8 with a full covariance, Hansen's 4 + floor(3 ln n) with a diagonal one.
        episodes: Episodes per candidate.
        sigma: The initial step size.
        bound: |weight| <= bound, and sign-constrained weights stay on their side of 0.
        workers: Rollout processes; None: one per core.
        common_episodes: Every candidate plays the same episodes per generation (common random numbers).
        covariance: 'full', 'diagonal' (sep-CMA-ES) or 'auto': full up to `FULL_COVARIANCE_MAX` parameters.

    Raises:
        SettingError: A setting of the wrong type or out of range, named.

    Examples:
        >>> from rl.algos.evolution import CMAESConfig
        >>> CMAESConfig(population=4)
        CMAESConfig(population=4, episodes=2, sigma=0.25, bound=4.0, workers=None, common_episodes=False, covariance='auto')
        >>> CMAESConfig().resolved_population(4), CMAESConfig().resolved_population(97), CMAESConfig().resolved_population(239)
        (8, 8, 20)
        >>> CMAESConfig(covariance="ful")
        Traceback (most recent call last):
        ...
        rl.algos.settings.SettingError: covariance: must be auto, full or diagonal, got 'ful'
    """

    population: int | None = None  # None: 8 (full covariance), or 4 + floor(3 ln n) with a diagonal one (20 for 239)
    episodes: int = 2  # episodes per candidate
    sigma: float = 0.25  # initial step size
    bound: float = 4.0  # |weight| <= bound, and sign-constrained weights stay on their side of 0
    workers: int | None = None
    common_episodes: bool = False  # every candidate plays the same episodes per generation (common random numbers)
    covariance: str = "auto"  # full | diagonal (sep-CMA-ES) | auto: full up to FULL_COVARIANCE_MAX parameters

    def __post_init__(self) -> None:
        check_settings(self, at_least={"population": 2, "episodes": 1, "workers": 0}, above={"sigma": 0, "bound": 0})
        if self.covariance not in ("auto", "full", "diagonal"):
            raise SettingError("covariance", f"must be auto, full or diagonal, got {self.covariance!r}")

    def resolved_population(self, parameters: int) -> int:
        """The candidates per generation for a search over `parameters` weights.

        With a full covariance (up to `FULL_COVARIANCE_MAX` parameters) 8, the NCAP recipe's, on which every small
        circuit's documented result was measured. A diagonal search over hundreds of weights needs more candidates
        a generation to estimate its direction: Hansen's rule (the `cmaes` package's own default) gives the whole
        connectome's 239 gains 20.

        Args:
            parameters: The number of weights searched.

        Returns:
            `population`, or where it is None 8 with a full covariance and 4 + floor(3 ln n) with a diagonal one.
        """
        if self.population is not None:
            return self.population
        return 8 if self.resolved_covariance(parameters) == "full" else 4 + math.floor(3 * math.log(parameters))

    def resolved_covariance(self, parameters: int) -> str:
        """'full' or 'diagonal' for a search over `parameters` weights.

        Args:
            parameters: The number of weights searched.

        Returns:
            The covariance CMA-ES adapts.

        Examples:
            >>> from rl.algos.evolution import CMAESConfig
            >>> CMAESConfig().resolved_covariance(4), CMAESConfig().resolved_covariance(239)
            ('full', 'diagonal')
        """
        if self.covariance != "auto":
            return self.covariance
        return "full" if parameters <= FULL_COVARIANCE_MAX else "diagonal"


class CMAES(_Search):
    """CMA-ES (the `cmaes` package) on the circuit's weights, started from their current values.

    Each weight is searched within ±`bound`, on its side of 0 where its sign is constrained; after each `train` the
    actor holds the search's mean.

    Args:
        actor: The circuit actor whose weights are searched.
        spec: The environment the candidates are scored in.
        config: The settings.
        seed: Seeds the search and the episodes (`PopulationRollout`).
        device: Where the actor runs.

    Examples:
        >>> import numpy as np
        >>> from rl.algos.evolution import CMAES, CMAESConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10-step episodes
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> algo = CMAES(actor, spec, CMAESConfig(population=4, episodes=1, workers=0), seed=0)
        >>> algo.covariance, algo.steps_per_round
        ('full', 40)
        >>> algo.train(algo.steps_per_round)  # one generation
        {'train/episode_score/mean': 2.2358..., 'train/episode_score/max': 5.8706..., 'cmaes/sigma': 0.2253...,
         'cmaes/generations': 1.0}
        >>> actor.parameter_vector  # the search's mean
        Parameter containing:
        tensor([ 1.0707,  1.0347,  1.0755, -0.7150], requires_grad=True)
        >>> algo.close()
    """

    def __init__(self, actor: CircuitActor, spec: EnvSpec, config: CMAESConfig, seed: int, device: torch.device | str = "cpu"):
        self.device = torch.device(device)
        self.actor, self.config = actor.to(self.device), config
        bounds = _parameter_bounds(actor, config.bound)
        start = np.clip(actor.parameter_vector.detach().cpu().double().numpy(), bounds[:, 0], bounds[:, 1])
        population = config.resolved_population(len(start))
        self.rollout = PopulationRollout(actor, spec, population, config.episodes, seed, config.workers, self.device,
                                         config.common_episodes)
        self.covariance = config.resolved_covariance(len(start))
        strategy = cmaes.CMA if self.covariance == "full" else cmaes.SepCMA
        self.optimizer = strategy(mean=start, sigma=config.sigma, bounds=bounds, seed=seed, population_size=population)
        self.announcement = self._announcement(len(start), population)

    def _announcement(self, parameters: int, population: int) -> str | None:
        """What ncap-train says where the circuit's size made a choice (a full covariance at 8 candidates is CMA-ES as usual)."""
        said = []
        if self.config.covariance == "auto" and self.covariance == "diagonal":
            said.append(f"a diagonal covariance (sep-CMA-ES), as more than {FULL_COVARIANCE_MAX} make a full one slow to learn")
        if self.config.population is None and population != 8:
            said.append(f"{population} candidates a generation (4 + floor(3 ln n))")
        return f"CMA-ES over {parameters} parameters with {' and '.join(said)}" if said else None

    def train(self, steps: int) -> dict[str, float]:
        """Run whole generations until at least `steps` more environment steps are taken; metrics to log.

        Args:
            steps: Environment steps to take at least.

        Returns:
            The generations' mean and best scores, the step size, the generation count, the task's metrics.
        """
        target, scores = self.env_steps + steps, []
        while self.env_steps < target:
            candidates = np.stack([self.optimizer.ask() for _ in range(self.optimizer.population_size)])
            fitness = self.rollout.scores(candidates)
            self.optimizer.tell(list(zip(candidates, -fitness, strict=True)))  # cmaes minimises
            scores.append(fitness)
        self._publish_mean()
        population = np.concatenate(scores)
        return {
            "train/episode_score/mean": float(population.mean()),
            "train/episode_score/max": float(population.max()),
            "cmaes/sigma": float(self.optimizer._sigma),
            "cmaes/generations": float(self.optimizer.generation),
            **self.rollout.take_metrics(),
        }

    def _publish_mean(self) -> None:
        with torch.no_grad():
            self.actor.parameter_vector.copy_(torch.from_numpy(self.optimizer._mean))

    def state_dict(self) -> dict[str, Any]:
        """The optimiser's full state (the `cmaes` package keeps it in private attributes).

        Returns:
            The optimiser's state (`cmaes`), the steps taken and the rollouts' rounds.
        """
        state: dict[str, Any] = {}
        for name, value in vars(self.optimizer).items():
            if name == "_rng":
                state[name] = json.dumps(value.get_state(legacy=False), default=lambda a: a.tolist())
            elif isinstance(value, np.ndarray):
                state[name] = torch.from_numpy(value.copy())
            elif isinstance(value, np.generic):
                state[name] = value.item()
            else:
                state[name] = value
        return {"cmaes": state, "env_steps": self.env_steps, "rounds": self.rollout.rounds}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume the search (its RNG included) and the rollouts' episode seeds.

        Args:
            state: `state_dict`'s data, from a search built with the same settings.
        """
        for name, value in state["cmaes"].items():
            if name == "_rng":
                rng_state = json.loads(value)
                rng_state["state"]["key"] = np.array(rng_state["state"]["key"], dtype=np.uint32)
                self.optimizer._rng.set_state(rng_state)
            else:
                setattr(self.optimizer, name, value.numpy() if isinstance(value, torch.Tensor) else value)
        self.rollout.env_steps = state["env_steps"]
        self.rollout.fast_forward(state["rounds"])
        self._publish_mean()


@dataclass
class ESConfig:
    """OpenAI-style evolution strategies' settings (antithetic pairs, centred ranks, Adam).

    Attributes:
        population: Candidates per generation, in antithetic pairs: population / 2 noise vectors (even).
        episodes: Episodes per candidate.
        sigma: The noise's standard deviation.
        learning_rate: Adam's step size.
        l2: Weight decay on the mean.
        workers: Rollout processes; None: one per core.
        common_episodes: Every candidate plays the same episodes per generation (common random numbers).

    Raises:
        SettingError: A setting of the wrong type or out of range, or an odd population.

    Examples:
        >>> from rl.algos.evolution import ESConfig
        >>> ESConfig(population=8, sigma=0.05)
        ESConfig(population=8, episodes=1, sigma=0.05, learning_rate=0.01, l2=0.005, workers=None, common_episodes=False)
        >>> ESConfig(population=3)
        Traceback (most recent call last):
        ...
        rl.algos.settings.SettingError: population: must be even (antithetic pairs), got 3
    """

    population: int = 16  # antithetic pairs: population / 2 noise vectors
    episodes: int = 1
    sigma: float = 0.02
    learning_rate: float = 0.01
    l2: float = 0.005
    workers: int | None = None
    common_episodes: bool = False  # every candidate plays the same episodes per generation (common random numbers)

    def __post_init__(self) -> None:
        check_settings(self, at_least={"population": 2, "episodes": 1, "l2": 0, "workers": 0},
                       above={"sigma": 0, "learning_rate": 0})
        if self.population % 2:
            raise SettingError("population", f"must be even (antithetic pairs), got {self.population}")


class ES(_Search):
    """OpenAI-style evolution strategies: antithetic sampling, centred ranks, Adam, L2 decay.

    After each `train` the actor holds the search's mean.

    Args:
        actor: The circuit actor whose weights are searched.
        spec: The environment the candidates are scored in.
        config: The settings.
        seed: Seeds the noise and the episodes (`PopulationRollout`).
        device: Where the actor runs.

    Examples:
        >>> from rl.algos.evolution import ES, ESConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10-step episodes
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> algo = ES(actor, spec, ESConfig(population=2, workers=0), seed=0)
        >>> algo.train(algo.steps_per_round)  # one generation: an antithetic pair
        {'train/episode_score/mean': 0.1704..., 'train/episode_score/max': 0.3408..., 'es/gradient_norm': 16.856...}
        >>> sorted(algo.state_dict())
        ['env_steps', 'moment1', 'moment2', 'rng', 'rounds', 'theta', 'updates']
        >>> algo.close()
    """

    def __init__(self, actor: CircuitActor, spec: EnvSpec, config: ESConfig, seed: int, device: torch.device | str = "cpu"):
        self.device = torch.device(device)
        self.actor, self.config = actor.to(self.device), config
        self.rollout = PopulationRollout(actor, spec, config.population, config.episodes, seed, config.workers, self.device,
                                         config.common_episodes)
        self.theta = actor.parameter_vector.detach().cpu().double().numpy().copy()
        self.moment1, self.moment2, self.updates = np.zeros_like(self.theta), np.zeros_like(self.theta), 0
        self.rng = np.random.default_rng(seed)

    def train(self, steps: int) -> dict[str, float]:
        """Run whole generations until at least `steps` more environment steps are taken; metrics to log.

        Args:
            steps: Environment steps to take at least.

        Returns:
            The generations' mean and best scores, the mean gradient norm, the task's metrics.
        """
        target, scores, norms = self.env_steps + steps, [], []
        while self.env_steps < target:
            noise = self.rng.standard_normal((self.config.population // 2, self.theta.size))
            candidates = self.theta + self.config.sigma * np.concatenate([noise, -noise])
            fitness = self.rollout.scores(candidates)
            ranks = _centred_ranks(fitness)
            half = len(noise)
            gradient = (ranks[:half] - ranks[half:]) @ noise / (len(candidates) * self.config.sigma)
            gradient -= self.config.l2 * self.theta
            self.theta += self._adam(gradient)
            scores.append(fitness)
            norms.append(float(np.linalg.norm(gradient)))
        with torch.no_grad():
            self.actor.parameter_vector.copy_(torch.from_numpy(self.theta))
        population = np.concatenate(scores)
        return {
            "train/episode_score/mean": float(population.mean()),
            "train/episode_score/max": float(population.max()),
            "es/gradient_norm": float(np.mean(norms)),
            **self.rollout.take_metrics(),
        }

    def _adam(self, gradient: np.ndarray, beta1: float = 0.9, beta2: float = 0.999, eps: float = 1e-8) -> np.ndarray:
        """Adam ascent step for the fitness gradient."""
        self.updates += 1
        self.moment1 = beta1 * self.moment1 + (1 - beta1) * gradient
        self.moment2 = beta2 * self.moment2 + (1 - beta2) * gradient**2
        step_size = self.config.learning_rate * math.sqrt(1 - beta2**self.updates) / (1 - beta1**self.updates)
        return step_size * self.moment1 / (np.sqrt(self.moment2) + eps)

    def state_dict(self) -> dict[str, Any]:
        """The mean, Adam's moments, the RNG and the rollouts' position, to resume exactly.

        Returns:
            Tensors and plain data by name.
        """
        return {
            "theta": torch.from_numpy(self.theta.copy()),
            "moment1": torch.from_numpy(self.moment1.copy()),
            "moment2": torch.from_numpy(self.moment2.copy()),
            "updates": self.updates,
            "rng": json.dumps(self.rng.bit_generator.state),
            "env_steps": self.env_steps,
            "rounds": self.rollout.rounds,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume from a `state_dict`.

        Args:
            state: `state_dict`'s data, from a search built with the same settings.
        """
        self.theta, self.moment1, self.moment2 = (state[k].numpy().copy() for k in ("theta", "moment1", "moment2"))
        self.updates = state["updates"]
        self.rng.bit_generator.state = json.loads(state["rng"])
        self.rollout.env_steps = state["env_steps"]
        self.rollout.fast_forward(state["rounds"])
        with torch.no_grad():
            self.actor.parameter_vector.copy_(torch.from_numpy(self.theta))



def _centred_ranks(values: np.ndarray) -> np.ndarray:
    """Ranks scaled to [-0.5, 0.5]: ES is then invariant to the scale of the returns."""
    ranks = np.empty(len(values))
    ranks[np.argsort(values)] = np.arange(len(values))
    return ranks / (len(values) - 1) - 0.5
