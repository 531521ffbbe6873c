"""Training throughput: environment steps per second, end to end, for each algorithm.

For 6 and 12 links, a short `rl.trainer.train` run per algorithm, reporting the
`train/steps_per_second` of its epochs (collection + updates; test episodes excluded). The limit,
stepping with random actions, is `bench/env_throughput.py`. Goals on 2 cores: PPO with the circuit
>= 5,000 steps/s, ES and CMA-ES >= 15,000 steps/s, D4PG with the circuit >= 3x tonic's ~110.

    python bench/throughput.py [--links 6,12] [--algos cmaes,es,ppo,ppo-mlp,d4pg] [--steps 1e5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
from pathlib import Path
from typing import Any

from rl.algos.ddpg import D4PGConfig
from rl.trainer import RunConfig, train

GOALS = {"ppo": 5_000, "es": 15_000, "cmaes": 15_000, "d4pg": 330}
RUNS = {  # name: (algo, model)
    "cmaes": ("cmaes", "circuit"), "es": ("es", "circuit"), "ppo": ("ppo", "circuit"), "ppo-mlp": ("ppo", "mlp"),
    "d4pg": ("d4pg", "circuit"),  # one update per step after 1e4 random steps: use --steps >= 2e4
}


def training(name: str, links: int, steps: int, out: Path) -> dict[str, Any]:
    """One run's mean steps/s over its epochs; D4PG's first epoch is its random warm-up, left out of the mean."""
    algo, model = RUNS[name]
    warmup = D4PGConfig().warmup_steps if algo == "d4pg" else 0
    epoch_steps = warmup or steps // 2
    config = RunConfig(algo=algo, model=model, env={"links": links}, steps=steps, epoch_steps=epoch_steps, test_episodes=1)
    rows = train(config, out / f"{name}-{links}", progress=False).read_log()
    rates = [float(r["train/steps_per_second"]) for r in rows][1 if warmup else 0:]
    score = round(float(rows[-1]["test/episode_score/mean"]), 1)
    return {"steps_per_second": round(statistics.mean(rates), 1), "epochs": rates, "score": score}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", default="6,12")
    parser.add_argument("--algos", default="cmaes,es,ppo,ppo-mlp")
    parser.add_argument("--steps", type=float, default=1e5)
    args = parser.parse_args()
    results: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for links in (int(n) for n in args.links.split(",")):
            entry: dict[str, Any] = {}
            for name in args.algos.split(","):
                entry[name] = training(name, links, int(args.steps), Path(tmp))
            results[f"links_{links}"] = entry
    goals = {
        f"{name}_links_{links}": {"target": f">= {GOALS[name]}", "measured": results[f"links_{links}"][name]["steps_per_second"],
                                  "pass": results[f"links_{links}"][name]["steps_per_second"] >= GOALS[name]}
        for links in (int(n) for n in args.links.split(",")) for name in args.algos.split(",") if name in GOALS
    }
    print(json.dumps({"benchmark": "throughput", "threads": 1, "results": results, "goals": goals}, indent=1))


if __name__ == "__main__":
    main()
