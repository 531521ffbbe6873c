"""What the start from rest costs on the swim task at best, against what a trained policy loses there.

The swim reward pays min(1, forward head speed / desired speed) each step, so a swimmer that starts at rest
loses points until it is up to speed. For each of `--poses` starting poses (the task's own random draws, one
episode seed each), CMA-ES searches the open-loop torques of the first `--steps` control steps for the most
reward over them: each joint's torque piecewise linear between knots every `--knot` steps, clipped to [-1, 1],
every candidate starting from that same pose. A controller that knew the pose could do no better with torques
of that form; the search is noisy, so `best_start_reward` is a lower bound on that ceiling and `floor_lost` an
upper bound on the least the start must cost.

With `--run`, the run's trained policy on the same poses: its reward over the same first steps, and its whole
episodes split into the start and the rest. Prints one JSON object.

    python bench/start_limit.py [--run RUN_DIR] [--links N] [--poses P] [--steps T] [--knot K] [--generations G]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch
from cmaes import CMA

from rl.checkpoints import load_policy
from rl.envs.batched import SwimmerBatch
from rl.envs.spec import EnvSpec

FIRST_POSE_SEED = 1000
CANDIDATES = 16


def knotted(theta: np.ndarray, steps: int, knot: int, joints: int) -> np.ndarray:
    """(steps, joints) torques, linear between the knots in `theta` ((steps // knot + 1) x joints), in [-1, 1]."""
    knots = theta.reshape(-1, joints)
    position = np.arange(steps) / knot
    left = np.floor(position).astype(int)
    fraction = (position - left)[:, None]
    right = np.minimum(left + 1, len(knots) - 1)
    return np.clip(knots[left] * (1 - fraction) + knots[right] * fraction, -1.0, 1.0)


def best_start(spec: EnvSpec, seed: int, steps: int, knot: int, generations: int) -> float:
    """The most reward over the first `steps` steps from episode `seed`'s pose that the search finds."""
    batch = SwimmerBatch(spec, [seed] * CANDIDATES)  # every swimmer draws the same pose
    joints = spec.action_size
    optimizer = CMA(mean=np.zeros((steps // knot + 1) * joints), sigma=0.5, seed=seed, population_size=CANDIDATES)
    best = -np.inf
    for _ in range(generations):
        candidates = [optimizer.ask() for _ in range(CANDIDATES)]
        batch.randoms = [np.random.RandomState(seed) for _ in range(CANDIDATES)]  # the same pose again
        batch.reset(range(CANDIDATES))
        torques = np.stack([knotted(c, steps, knot, joints) for c in candidates], axis=1)  # (steps, candidates, joints)
        rewards = np.zeros(CANDIDATES)
        for step_torques in torques:
            rewards += batch.step(step_torques)
        optimizer.tell([(c, -r) for c, r in zip(candidates, rewards, strict=True)])
        best = max(best, float(rewards.max()))
    return best


def policy_rewards(run: Path, spec: EnvSpec, seeds: list[int]) -> np.ndarray:
    """(max_steps, poses) rewards of the run's deterministic policy, one episode per pose seed."""
    policy = load_policy(run)
    batch = SwimmerBatch(spec, seeds)
    batch.reset(range(len(seeds)))
    rewards = np.zeros((spec.max_steps, len(seeds)))
    for t in range(spec.max_steps):
        rewards[t] = batch.step(np.asarray(policy.act(batch.observations()), dtype=np.float64))
    return rewards


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="a trained run to compare (its policy on the same poses)")
    parser.add_argument("--links", type=int, default=6)
    parser.add_argument("--poses", type=int, default=4)
    parser.add_argument("--steps", type=int, default=50, help="control steps of the start (default 50: 1.5 s)")
    parser.add_argument("--knot", type=int, default=5, help="control steps between torque knots")
    parser.add_argument("--generations", type=int, default=1500, help=f"CMA-ES generations per pose ({CANDIDATES} each)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    spec = EnvSpec(links=args.links)
    seeds = [FIRST_POSE_SEED + k for k in range(args.poses)]
    start = time.perf_counter()
    best = [best_start(spec, seed, args.steps, args.knot, args.generations) for seed in seeds]
    report: dict[str, object] = {
        "benchmark": "start_limit",
        "config": {"links": args.links, "steps": args.steps, "knot": args.knot, "generations": args.generations,
                   "candidates": CANDIDATES, "pose_seeds": seeds, "python": platform.python_version()},
        "open_loop": {"best_start_reward": [round(b, 2) for b in best],
                      "floor_lost": round(args.steps - float(np.mean(best)), 2)},
    }
    if args.run is not None:
        rewards = policy_rewards(args.run, spec, seeds)
        report["policy"] = {"run": str(args.run),
                            "start_reward": [round(float(r), 2) for r in rewards[: args.steps].sum(axis=0)],
                            "start_lost": round(args.steps - float(rewards[: args.steps].sum(axis=0).mean()), 2),
                            "rest_lost": round(spec.max_steps - args.steps - float(rewards[args.steps :].sum(axis=0).mean()), 2),
                            "score": round(float(rewards.sum(axis=0).mean()), 1)}
    report["total_s"] = round(time.perf_counter() - start, 1)
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
