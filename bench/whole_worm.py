"""Training speed of the whole connectome against the NCAP swimmer, with the same algorithm, in one run.

CMA-ES trains each circuit for `--generations` generations in this process (`workers=0`, one torch thread), 6
links, with the same settings for both (8 candidates, 2 episodes each: the NCAP swimmer's default):
`steps_per_second` counts environment steps. The whole connectome's circuit is stepped as a batched population,
so its cost should hide under the physics: the goal (issue "The whole worm swims") is a ratio >= 0.5. The whole
connectome's rate at its own default population (4 + floor(3 ln 239) = 20 candidates) is printed beside it.
Memory: the process's resident set after each generation of a longer whole-connectome run
(`--memory-generations`); `rss_growth_mb` is the last minus the one after the first generation (flat: near 0).

    python bench/whole_worm.py [--generations 6] [--memory-generations 30]
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import time
from pathlib import Path

import torch

from rl.trainer import RunConfig, build

ROOT = Path(__file__).resolve().parent.parent
CIRCUITS = {"ncap_swimmer": ROOT / "connectomes" / "swimmer.yaml",
            "whole_cook2019": ROOT / "connectomes" / "celegans_cook2019.yaml"}


def _rss_mb() -> float:
    """The current resident set (Linux /proc), MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def train_speed(circuit: Path, generations: int, population: int | None = 8) -> tuple[dict, list[float]]:
    """Steps per second over `generations` CMA-ES generations (after one untimed), with the parameters and
    population; the RSS after each generation.

    `population` None: CMA-ES's default for the circuit's size.
    """
    config = RunConfig(circuit=str(circuit), algo="cmaes", algo_config={"workers": 0, "population": population},
                       env={"links": 6})
    algo, _ = build(config)
    per_generation = algo.steps_per_round
    algo.train(per_generation)  # warm-up: first calls, allocations
    rss, start, before = [], time.perf_counter(), algo.env_steps
    for _ in range(generations):
        algo.train(per_generation)
        rss.append(_rss_mb())
    rate = (algo.env_steps - before) / (time.perf_counter() - start)
    figures = {"parameters": algo.actor.parameter_vector.numel(), "population": algo.rollout.population,
               "steps_per_second": round(rate, 1)}
    algo.close()
    return figures, rss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--generations", type=int, default=6)
    parser.add_argument("--memory-generations", type=int, default=30)
    args = parser.parse_args()
    torch.set_num_threads(1)
    out: dict = {"machine": platform.processor() or platform.machine(), "generations": args.generations}
    for name, path in CIRCUITS.items():
        out[name] = train_speed(path, args.generations)[0]
    out["ratio"] = round(out["whole_cook2019"]["steps_per_second"] / out["ncap_swimmer"]["steps_per_second"], 3)
    out["whole_cook2019_default_population"] = train_speed(CIRCUITS["whole_cook2019"], args.generations, None)[0]
    _, rss = train_speed(CIRCUITS["whole_cook2019"], args.memory_generations)
    out["memory"] = {"generations": args.memory_generations, "rss_mb_first": round(rss[0], 1),
                     "rss_mb_last": round(rss[-1], 1), "rss_growth_mb": round(rss[-1] - rss[0], 1)}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
