"""Where a navigating policy swims: `ncap-plot-paths RUN_DIR [--episodes 8] [--links N] -o paths.png`.

Runs the run's deterministic policy on navigate episodes (episode k seeded `seed + k`, as in
`VectorEnv`), draws each episode's nose path (world x, y) in its own colour with its start and its
targets (circles of the target's radius, filled once reached), and prints what the episodes achieved:
the share that reached a target with its 95% (Wilson) interval, the mean time to the first reach, and
the targets reached per episode (with `--targets sequence`, a new target each time one is reached).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import numpy as np

from ncap_graph.plumbing import Location, atomic_write_bytes, run_cli

from .checkpoints import load_policy
from .envs import EnvSpec, flatten_observation, make_env
from .envs.navigate import target_radius
from .envs.spec import TARGETS
from .errors import ConfigError
from .plot import PALETTE, png_bytes

__all__ = ["SwimPath", "plot_paths", "summary", "swim_paths", "wilson_interval"]


@dataclass(frozen=True)
class SwimPath:
    """One navigate episode: where the nose went and the targets it was given.

    Attributes:
        nose: (steps + 1, 2) world x, y of the nose, from the first observation to the last.
        targets: (k, 2) the episode's targets, in the order they appeared.
        targets_reached: The targets reached.
        time_to_reach: Seconds to the first reach; NaN if none.
        radius: The targets' radius, in metres.

    Examples:
        >>> import numpy as np
        >>> from rl.paths import SwimPath, summary
        >>> path = SwimPath(np.array([[0.0, 0.0], [0.1, 0.05]]), np.array([[0.2, 0.1]]), targets_reached=1,
        ...                 time_to_reach=12.3, radius=0.1)
        >>> print(summary([path]))
        1 episodes: 1 reached a target (100%, 95% interval 21%-100%); mean time to the first reach 12.3 s; targets reached
        per episode 1.00
    """

    nose: np.ndarray  # (steps + 1, 2) world x, y of the nose, from the first observation to the last
    targets: np.ndarray  # (k, 2) the episode's targets in the order they appeared
    targets_reached: int
    time_to_reach: float  # seconds to the first reach, NaN if none
    radius: float  # the targets' radius, m


def swim_paths(act: Callable[[np.ndarray], np.ndarray], spec: EnvSpec, episodes: int, seed: int) -> list[SwimPath]:
    """`episodes` navigate episodes of `act`, stepped side by side (one policy call per step).

    Args:
        act: Actions (n, action_size) for observations (n, obs_size).
        spec: A navigate environment.
        episodes: Episodes to play; episode k is seeded `seed + k`.
        seed: The first episode's seed.

    Returns:
        One path per episode.

    Examples:
        A swimmer that never moves, on a 10-step episode:

        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.paths import swim_paths
        >>> spec = EnvSpec(env="navigate", links=4, time_limit=0.3)
        >>> [path] = swim_paths(lambda observations: np.zeros((len(observations), 3)), spec, episodes=1, seed=0)
        >>> path.nose.shape, path.targets.round(2), path.targets_reached, path.radius
        ((11, 2), array([[ 0.58, -0.25]]), 0, 0.1)
    """
    envs = [make_env(spec, seed + k) for k in range(episodes)]
    try:
        steps = [env.reset() for env in envs]
        noses = [[_xy(env, "nose")] for env in envs]
        targets = [[_xy(env, "target")] for env in envs]
        for index in range(spec.max_steps):
            observations = np.stack([flatten_observation(step, index, spec.max_steps) for step in steps])
            steps = [env.step(action) for env, action in zip(envs, act(observations), strict=True)]
            for env, nose, seen in zip(envs, noses, targets, strict=True):
                nose.append(_xy(env, "nose"))
                if not np.array_equal(_xy(env, "target"), seen[-1]):
                    seen.append(_xy(env, "target"))
        paths = []
        for env, nose, seen in zip(envs, noses, targets, strict=True):
            metrics = env.task.episode_metrics(env.physics)
            paths.append(SwimPath(np.array(nose), np.array(seen), int(metrics["targets_reached"]), metrics["time_to_reach"],
                                  target_radius(env.physics)))
        return paths
    finally:
        for env in envs:
            env.physics.free()


def _xy(env, geom: str) -> np.ndarray:
    return env.physics.named.data.geom_xpos[geom][:2].copy()


def wilson_interval(successes: int, trials: int, z: float = 1.96) -> tuple[float, float]:
    """95% interval of a success rate that stays inside [0, 1] and is honest near 0% and 100%.

    Args:
        successes: The trials that succeeded.
        trials: The trials (at least 1).
        z: The normal quantile: 1.96 for 95%.

    Returns:
        The interval's low and high ends.

    Examples:
        >>> from rl.paths import wilson_interval
        >>> [round(end, 3) for end in wilson_interval(0, 10)], [round(end, 3) for end in wilson_interval(8, 10)]
        ([0.0, 0.278], [0.49, 0.943])
    """
    rate = successes / trials
    centre = (rate + z * z / (2 * trials)) / (1 + z * z / trials)
    half = z * math.sqrt(rate * (1 - rate) / trials + z * z / (4 * trials * trials)) / (1 + z * z / trials)
    return max(0.0, centre - half), min(1.0, centre + half)


def summary(paths: Sequence[SwimPath]) -> str:
    """One line: success rate with its interval, mean time to the first reach, targets per episode.

    Args:
        paths: The episodes (`swim_paths`).

    Returns:
        The line `ncap-plot-paths` prints.

    Examples:
        >>> import numpy as np
        >>> from rl.paths import SwimPath, summary
        >>> reached = SwimPath(np.zeros((2, 2)), np.array([[0.2, 0.1]]), 1, 12.3, 0.1)
        >>> missed = SwimPath(np.zeros((2, 2)), np.array([[0.5, 0.5]]), 0, float("nan"), 0.1)
        >>> print(summary([reached, missed]))
        2 episodes: 1 reached a target (50%, 95% interval 9%-91%); mean time to the first reach 12.3 s; targets reached per
        episode 0.50
    """
    reached = sum(p.targets_reached > 0 for p in paths)
    low, high = wilson_interval(reached, len(paths))
    times = [p.time_to_reach for p in paths if p.targets_reached]
    mean_time = f"{np.mean(times):.1f} s" if times else "n/a"
    per_episode = np.mean([p.targets_reached for p in paths])
    return (f"{len(paths)} episodes: {reached} reached a target ({reached / len(paths):.0%}, 95% interval "
            f"{low:.0%}-{high:.0%}); mean time to the first reach {mean_time}; targets reached per episode {per_episode:.2f}")


def plot_paths(paths: Sequence[SwimPath], title: str) -> bytes:
    """PNG bytes: one colour per episode, its path, start (dot) and targets (circles, filled once reached).

    Args:
        paths: The episodes (`swim_paths`).
        title: The figure's title.

    Returns:
        The PNG file's bytes.

    Examples:
        >>> import numpy as np
        >>> from rl.paths import SwimPath, plot_paths
        >>> path = SwimPath(np.array([[0.0, 0.0], [0.1, 0.05], [0.2, 0.1]]), np.array([[0.2, 0.1]]), 1, 0.06, 0.1)
        >>> plot_paths([path], "one episode")[1:4]
        b'PNG'
    """
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    fig, ax = plt.subplots(figsize=(5.6, 5.6), dpi=100)
    for k, path in enumerate(paths):
        colour = PALETTE[k % len(PALETTE)]
        ax.plot(*path.nose.T, color=colour, linewidth=1.1, alpha=0.9)
        ax.plot(*path.nose[0], "o", color=colour, markersize=4)
        for j, target in enumerate(path.targets):
            reached = j < path.targets_reached
            ax.add_patch(Circle(target, path.radius, facecolor=colour if reached else "none", edgecolor=colour,
                                alpha=0.6 if reached else 1.0, linewidth=1.4))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return png_bytes(fig)


def paths_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-plot-paths`: draw a navigate run's swim paths and targets; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-plot-paths", description="Draw a navigate run's swim paths and targets.")
    parser.add_argument("run", help="run directory of a navigate run (made by ncap-train --env navigate)")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--episodes", type=int, default=8, help="episodes to draw and score (default 8)")
    parser.add_argument("--links", type=int, help="another body length (a shared circuit is recompiled for it)")
    parser.add_argument("--targets", choices=TARGETS, help="single or sequence (default: the run's)")
    parser.add_argument("--checkpoint", default="last", help="last (default), first, a step, or none (untrained)")
    parser.add_argument("--seed", type=int, default=12345, help="episode k is seeded seed + k (default 12345)")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        raise ValueError("--episodes must be at least 1")
    if Path(args.output).suffix.lower() != ".png":
        raise ValueError(f"--output must be a .png file, got {args.output!r}")
    overrides = {k: getattr(args, k) for k in ("links", "targets") if getattr(args, k) is not None}
    policy = load_policy(args.run, args.checkpoint, overrides)
    if policy.spec.env != "navigate":
        raise ConfigError(Location(str(Path(args.run) / "config.yaml"), None, "env"),
                           f"the run trained on the {policy.spec.env} task, which has no targets", "train with --env navigate")
    paths = swim_paths(policy.act, policy.spec, args.episodes, args.seed)
    print(summary(paths))
    reached = sum(path.targets_reached > 0 for path in paths)
    title = (f"{Path(args.run).name} (checkpoint {args.checkpoint}), {policy.spec.links} links, {policy.spec.targets} target: "
             f"{reached} of {len(paths)} reached")
    atomic_write_bytes(Path(args.output), plot_paths(paths, title))
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


def ncap_plot_paths() -> None:
    """The `ncap-plot-paths` command."""
    sys.exit(run_cli(paths_main))
