"""Test episodes of a policy: its score on a fixed set of seeded episodes, run side by side.

Training's tests, `ncap-eval`, sweeps and lesions all score a policy this way; test episodes are seeded apart from
the training episodes (`TEST_SEED_OFFSET`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from .envs import EnvSpec, VectorEnv

TEST_SEED_OFFSET = 1_000_003  # test episodes are seeded seed + this: never the training episodes' seeds

__all__ = ["TEST_SEED_OFFSET", "Episodes", "TrainingError", "evaluate", "run_episodes"]


class TrainingError(RuntimeError):
    """Training cannot go on (a NaN in a loss or an action); the last good checkpoint is kept.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.episodes import run_episodes
        >>> spec = EnvSpec(links=4, time_limit=0.3)
        >>> run_episodes(lambda observations: np.full((len(observations), 3), np.nan), spec, episodes=1, seed=0)
        Traceback (most recent call last):
        rl.episodes.TrainingError: the policy produced a NaN or infinite action
    """


@dataclass(frozen=True)
class Episodes:
    """Test episodes of a policy: their scores and the task's per-episode metrics (by `EnvSpec.metric_names`).

    Attributes:
        scores: (episodes,) each episode's score.
        metrics: Name -> (episodes,) the task's per-episode metrics; empty for the swim task.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.episodes import run_episodes
        >>> spec = EnvSpec(env="navigate", links=4, time_limit=0.3)
        >>> episodes = run_episodes(lambda observations: np.zeros((len(observations), 3)), spec, episodes=2, seed=0)
        >>> episodes.scores.round(2), sorted(episodes.metrics)
        (array([0.96, 4.83]), ['final_distance', 'targets_reached', 'time_to_reach'])
    """

    scores: np.ndarray  # (episodes,)
    metrics: dict[str, np.ndarray]  # name -> (episodes,); empty for the swim task


def run_episodes(act: Callable[[np.ndarray], np.ndarray], spec: EnvSpec, episodes: int, seed: int | Sequence[int]) -> Episodes:
    """`episodes` test episodes of the deterministic policy, all run side by side.

    Episode e in environment `seed + e`, or `seed[e]` (a population's members playing the same episodes).

    Args:
        act: Actions (n, action_size) for observations (n, obs_size).
        spec: The environment.
        episodes: Episodes to play.
        seed: The first episode's seed, or one seed per episode.

    Returns:
        Their scores and the task's per-episode metrics.

    Raises:
        TrainingError: The policy produced a NaN or infinite action.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.episodes import run_episodes
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10 steps
        >>> still = lambda observations: np.zeros((len(observations), spec.action_size))  # never moves
        >>> run_episodes(still, spec, episodes=2, seed=0)
        Episodes(scores=array([0., 0.]), metrics={})
    """
    with VectorEnv(spec, episodes, seed=seed, workers=0) as env:  # in-process: no worker start-up per test
        observations, scores = env.reset(), np.zeros(episodes)
        for _ in range(spec.max_steps):
            actions = act(observations)
            if not np.isfinite(actions).all():
                raise TrainingError("the policy produced a NaN or infinite action")
            result = env.step(actions)
            scores += result.rewards
            observations = result.observations
    return Episodes(scores, dict(zip(spec.metric_names, result.episode_metrics.T, strict=True)))


def evaluate(act: Callable[[np.ndarray], np.ndarray], spec: EnvSpec, episodes: int, seed: int) -> np.ndarray:
    """Scores of `episodes` test episodes of the deterministic policy, all run side by side.

    Args:
        act: Actions (n, action_size) for observations (n, obs_size).
        spec: The environment.
        episodes: Episodes to play.
        seed: Episode e is seeded `seed + e`.

    Returns:
        (episodes,) the scores.

    Raises:
        TrainingError: The policy produced a NaN or infinite action.

    Examples:
        >>> import torch
        >>> from rl.episodes import evaluate
        >>> from rl.trainer import RunConfig, build_policy
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3})
        >>> policy, _ = build_policy(config)  # the untrained circuit
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return policy(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> evaluate(act, config.env_spec, episodes=3, seed=0).round(2)  # 10-step episodes
        array([0.  , 0.36, 5.86])
    """
    return run_episodes(act, spec, episodes, seed).scores
