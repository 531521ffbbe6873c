"""Learning curves: test score vs environment steps for each algorithm on the 6-link swim task.

Each (algorithm, seed) trains into a temporary run directory through `rl.trainer.train`, exactly
as `ncap-train` would; the curve is read back from its log.csv. Prints one JSON object with the
curves, the final scores (mean ± std over seeds) and the wall time, plus the goal checks.

    python bench/learning.py [--algos cmaes,es,ppo,ppo:mlp,d4pg] [--seeds 3] [--steps 3e5] [--test-episodes 10]
                             [--saturated-slope 0.1]

An entry `ALGO:MODEL` trains MODEL (circuit by default, or mlp) with ALGO. `--saturated-slope` is the
circuit's surrogate gradient through clamped units (gradient learners only; 0 is the exact gradient).
Goals: circuit+CMA-ES >= 920 within 2 minutes of training, circuit+PPO >= 900 (mean over seeds) by 1e6 steps.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from rl.trainer import RunConfig, train

GOAL_CMAES_SCORE, GOAL_CMAES_SECONDS = 920.0, 120.0
GOAL_PPO_SCORE, GOAL_PPO_STEPS = 900.0, 1_000_000


def curve(name: str, seed: int, steps: int, epoch_steps: int, test_episodes: int, slope: float, out: Path) -> dict[str, Any]:
    algo, _, model = name.partition(":")
    config = RunConfig(algo=algo, model=model or "circuit", circuit="connectomes/swimmer.yaml", env={"links": 6}, steps=steps,
                       seed=seed, epoch_steps=epoch_steps, test_episodes=test_episodes, saturated_slope=slope)
    start = time.perf_counter()
    run = train(config, out / f"{algo}-{model or 'circuit'}-{seed}", progress=False)
    wall = time.perf_counter() - start
    rows = run.read_log()
    return {
        "steps": [int(r["train/steps"]) for r in rows],
        "train_seconds": [float(r["train/seconds"]) for r in rows],
        "score": [round(float(r["test/episode_score/mean"]), 1) for r in rows],
        "wall_seconds": round(wall, 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algos", default="cmaes,es")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--steps", type=float, default=3e5)
    parser.add_argument("--epoch-steps", type=float, default=3.2e4)
    parser.add_argument("--test-episodes", type=int, default=10)
    parser.add_argument("--saturated-slope", type=float, default=0.0)
    args = parser.parse_args()
    results: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for algo in args.algos.split(","):
            runs = [curve(algo, seed, int(args.steps), int(args.epoch_steps), args.test_episodes, args.saturated_slope, Path(tmp))
                    for seed in range(args.seeds)]
            finals = [r["score"][-1] for r in runs]
            results[algo] = {
                "final_score_mean": round(statistics.mean(finals), 1),
                "final_score_std": round(statistics.pstdev(finals), 1),
                "best_score_mean": round(statistics.mean(max(r["score"]) for r in runs), 1),
                "runs": runs,
            }
    goals = {}
    if "cmaes" in results:
        reached = [next((t for t, s in zip(r["train_seconds"], r["score"], strict=True) if s >= GOAL_CMAES_SCORE), None)
                   for r in results["cmaes"]["runs"]]
        goals["cmaes_920_within_2_minutes"] = {
            "seconds_to_920_per_seed": reached,
            "pass": all(t is not None and t <= GOAL_CMAES_SECONDS for t in reached),
        }
    if "ppo" in results:
        by_goal = [max((s for n, s in zip(r["steps"], r["score"], strict=True) if n <= GOAL_PPO_STEPS * 1.01), default=None)
                   for r in results["ppo"]["runs"]]  # the last epoch ends at 1e6 rounded up to whole segments
        mean = statistics.mean(by_goal) if None not in by_goal else None
        goals["ppo_900_by_1e6_steps"] = {"best_score_by_1e6_per_seed": by_goal, "mean": mean,
                                         "pass": mean is not None and mean >= GOAL_PPO_SCORE}
    print(json.dumps({"benchmark": "learning", "env": {"env": "swim", "links": 6}, "saturated_slope": args.saturated_slope,
                      "results": results, "goals": goals}, indent=1))


if __name__ == "__main__":
    main()
