"""Training throughput: environment steps per second, end to end, for each algorithm and physics backend,
against the physics limit measured in the same run.

For 6 and 12 links, a short `rl.trainer.train` run per algorithm and backend, reporting the
`train/steps_per_second` of its epochs (collection + updates; test episodes excluded), and just before it
the limit, raw `mujoco.mj_step(model, data, 15)` per control step on one core (no observation, reward or
Python layer; `limit_steps_per_s`, measured next to each run so that a shared machine's load changes both
alike); for ES and CMA-ES, `of_limit` is the run's rate over `cores` × that limit, the most any CPU
training loop can step here. `cmaes-pop32` is CMA-ES with 32 candidates (64 swimmers a generation instead of
16): each circuit call then serves 32 swimmers per worker rather than 8. Goals on 2 cores: ES and CMA-ES
>= 85% of the limit at 6 links, PPO with the circuit >= 8,000 steps/s, D4PG with the circuit >= 3x tonic's ~110.

    python bench/throughput.py [--links 6,12] [--algos cmaes,es,ppo,ppo-mlp,d4pg] [--backends mujoco,dm_control]
                               [--steps 1e5]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import torch

from rl.algos.ddpg import D4PGConfig
from rl.envs.batched import swimmer_model
from rl.envs.spec import CONTROL_TIMESTEP, EnvSpec
from rl.trainer import RunConfig, train

GOALS = {"ppo": 8_000, "d4pg": 330}  # steps/s
LIMIT_GOALS = {"es": 0.85, "cmaes": 0.85, "cmaes-pop32": 0.85}  # share of cores x the one-core mj_step limit, 6 links
RUNS = {  # name: (algo, model, algo_config)
    "cmaes": ("cmaes", "circuit", {}), "cmaes-pop32": ("cmaes", "circuit", {"population": 32}),
    "es": ("es", "circuit", {}), "ppo": ("ppo", "circuit", {}), "ppo-mlp": ("ppo", "mlp", {}),
    "d4pg": ("d4pg", "circuit", {}),  # one update per step after 1e4 random steps: use --steps >= 2e4
}


def physics_limit(links: int, seconds: float = 2.0) -> float:
    """Control steps per second of raw `mj_step` (15 substeps a call) on one core, random controls."""
    model = swimmer_model(EnvSpec(links=links))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    substeps = round(CONTROL_TIMESTEP / model.opt.timestep)
    controls = np.random.default_rng(0).uniform(-1, 1, (64, model.nu))
    calls, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < seconds:
        data.ctrl[:] = controls[calls % 64]
        mujoco.mj_step(model, data, substeps)
        calls += 1
    return calls / elapsed


def training(name: str, links: int, backend: str, steps: int, out: Path) -> dict[str, Any]:
    """One run's mean steps/s over its epochs; D4PG's first epoch is its random warm-up, left out of the mean."""
    algo, model, algo_config = RUNS[name]
    warmup = D4PGConfig().warmup_steps if algo == "d4pg" else 0
    epoch_steps = warmup or steps // 2
    config = RunConfig(algo=algo, model=model, env={"links": links, "backend": backend}, algo_config=algo_config,
                       steps=steps, epoch_steps=epoch_steps, test_episodes=1)
    rows = train(config, out / f"{name}-{links}-{backend}", progress=False).read_log()
    rates = [float(r["train/steps_per_second"]) for r in rows][1 if warmup else 0:]
    score = round(float(rows[-1]["test/episode_score/mean"]), 1)
    return {"steps_per_second": round(statistics.mean(rates), 1), "epochs": rates, "score": score}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", default="6,12")
    parser.add_argument("--algos", default="cmaes,cmaes-pop32,es,ppo,ppo-mlp")
    parser.add_argument("--backends", default="mujoco,dm_control")
    parser.add_argument("--steps", type=float, default=1e5)
    args = parser.parse_args()
    torch.set_num_threads(1)
    cores = os.cpu_count() or 1
    links_list, algos, backends = ([int(n) for n in args.links.split(",")], args.algos.split(","),
                                   args.backends.split(","))
    results: dict[str, Any] = {}
    goals: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for links in links_list:
            entry: dict[str, Any] = {}
            for backend in backends:
                for name in algos:
                    limit = physics_limit(links)
                    run = {"limit_steps_per_s": round(limit), **training(name, links, backend, int(args.steps), Path(tmp))}
                    if name in LIMIT_GOALS:
                        run["of_limit"] = round(run["steps_per_second"] / (cores * limit), 3)
                    entry[f"{name}/{backend}"] = run
                    key = f"{name}_links_{links}_{backend}"
                    if name in LIMIT_GOALS and links == 6:
                        goals[key] = {"target": f">= {LIMIT_GOALS[name]:.0%} of {cores} x limit",
                                      "measured": run["of_limit"], "pass": run["of_limit"] >= LIMIT_GOALS[name]}
                    elif name in GOALS:
                        goals[key] = {"target": f">= {GOALS[name]}", "measured": run["steps_per_second"],
                                      "pass": run["steps_per_second"] >= GOALS[name]}
            results[f"links_{links}"] = entry
    print(json.dumps({"benchmark": "throughput", "cores": cores, "threads": 1, "results": results, "goals": goals},
                     indent=1))


if __name__ == "__main__":
    main()
