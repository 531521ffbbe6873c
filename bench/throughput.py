"""Training throughput: environment steps per second, end to end, for each algorithm and physics backend,
against the physics limit measured in the same run.

For 6 and 12 links, a short `rl.trainer.train` run per algorithm and backend (each in a fresh process, as
`ncap-train` runs it), reporting the `train/steps_per_second` of its epochs (collection + updates; test
episodes excluded), and just before it the limit, raw `mujoco.mj_step(model, data, 15)` per control step on
one core (no observation, reward or Python layer; `limit_steps_per_s`, measured next to each run so that a
shared machine's load changes both alike); for ES and CMA-ES, `of_limit` is the run's rate over `cores` ×
that limit, the most any CPU training loop can step here. On a shared machine the wall clock measures the
neighbours too, so each run also reports `cpu_s`, the CPU seconds of the run's process and its workers
(sampled every 0.2 s; the run's start-up included, the process's imports not), and `of_limit_cpu`: steps
(training and test episodes) per CPU second over the limit's steps per CPU second, the share of the busy
cores' time that went into physics (`of_limit` on a quiet machine whose workers never wait).

`shard`: what each ES / CMA-ES worker does, alone on one core and without start-up: a `PopulationRollout`
in-process over `--shard-swimmers` swimmers (8: the default CMA-ES population 8 x 2 episodes split over 2
workers; 32: 32 candidates), circuit included, timed in CPU seconds against the limit timed the same way just
before, per backend. On a quiet machine a worker's share of its core is the whole run's share of the limit,
bar one message per generation.

`cmaes-pop32` is CMA-ES with 32 candidates (64 swimmers a generation instead of
16): each circuit call then serves 32 swimmers per worker rather than 8. Goals on 2 cores: ES and CMA-ES
>= 85% of the limit at 6 links, PPO with the circuit >= 8,000 steps/s, D4PG with the circuit >= 3x tonic's ~110.

    python bench/throughput.py [--links 6,12] [--algos cmaes,es,ppo,ppo-mlp,d4pg] [--backends mujoco,dm_control]
                               [--steps 1e5]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import statistics
import tempfile
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import torch

from rl.algos.ddpg import D4PGConfig
from rl.algos.population import PopulationRollout
from rl.envs.batched import swimmer_model
from rl.envs.spec import CONTROL_TIMESTEP, EnvSpec
from rl.policies import CircuitActor, load_circuit_model
from rl.trainer import RunConfig, train

CIRCUIT = Path(__file__).resolve().parents[1] / "connectomes" / "swimmer.yaml"

GOALS = {"ppo": 8_000, "d4pg": 330}  # steps/s
LIMIT_GOALS = {"es": 0.85, "cmaes": 0.85, "cmaes-pop32": 0.85}  # share of cores x the one-core mj_step limit, 6 links
RUNS = {  # name: (algo, model, algo_config)
    "cmaes": ("cmaes", "circuit", {}), "cmaes-pop32": ("cmaes", "circuit", {"population": 32}),
    "es": ("es", "circuit", {}), "ppo": ("ppo", "circuit", {}), "ppo-mlp": ("ppo", "mlp", {}),
    "d4pg": ("d4pg", "circuit", {}),  # one update per step after 1e4 random steps: use --steps >= 2e4
}


def physics_limit(links: int, seconds: float = 2.0) -> tuple[float, float]:
    """Control steps per wall second and per CPU second of raw `mj_step` (15 substeps a call) on one core."""
    model = swimmer_model(EnvSpec(links=links))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    substeps = round(CONTROL_TIMESTEP / model.opt.timestep)
    controls = np.random.default_rng(0).uniform(-1, 1, (64, model.nu))
    calls, start, cpu = 0, time.perf_counter(), time.process_time()
    while (elapsed := time.perf_counter() - start) < seconds:
        data.ctrl[:] = controls[calls % 64]
        mujoco.mj_step(model, data, substeps)
        calls += 1
    return calls / elapsed, calls / (time.process_time() - cpu)


def _cpu_seconds() -> dict[int, float]:
    """User + system CPU seconds of this process and each of its descendants, by pid (Linux /proc)."""
    parents, times = {}, {}
    tick = os.sysconf("SC_CLK_TCK")
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()  # after the command name, which may hold spaces
        except OSError:
            continue  # exited meanwhile
        pid = int(stat.parent.name)
        parents[pid], times[pid] = int(fields[1]), (int(fields[11]) + int(fields[12])) / tick
    mine, frontier = {}, [os.getpid()]
    while frontier:
        pid = frontier.pop()
        mine[pid] = times.get(pid, 0.0)
        frontier.extend(child for child, parent in parents.items() if parent == pid)
    return mine


class CpuClock:
    """CPU seconds of this process and its descendants (the environment and population workers) while in use."""

    def __init__(self, interval: float = 0.2):
        self.interval = interval
        self.start: dict[int, float] = {}
        self.seen: dict[int, float] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True)

    def _watch(self) -> None:
        while not self._stop.wait(self.interval):
            self.seen.update(_cpu_seconds())

    def __enter__(self) -> CpuClock:
        self.start = _cpu_seconds()
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()
        self.seen.update(_cpu_seconds())

    @property
    def seconds(self) -> float:
        return sum(cpu - self.start.get(pid, 0.0) for pid, cpu in self.seen.items())


def _ready() -> None:
    """Nothing: the pool's process has started and imported this module."""


def _train_rows(config: dict[str, Any], out: str) -> list[dict[str, Any]]:
    torch.set_num_threads(1)
    return train(RunConfig.from_dict(config), out, progress=False).read_log()


def training(name: str, links: int, backend: str, steps: int, out: Path) -> dict[str, Any]:
    """One run's mean steps/s over its epochs; D4PG's first epoch is its random warm-up, left out of the mean.

    The run has a process of its own, as under `ncap-train`, so that what it starts is its own (the process server
    its workers fork from imports what the first algorithm of a process asks for); the clock starts once that
    process has imported its libraries."""
    algo, model, algo_config = RUNS[name]
    warmup = D4PGConfig().warmup_steps if algo == "d4pg" else 0
    epoch_steps = warmup or steps // 2
    config = RunConfig(algo=algo, model=model, env={"links": links, "backend": backend}, algo_config=algo_config,
                       steps=steps, epoch_steps=epoch_steps, test_episodes=1)
    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        pool.submit(_ready).result()
        with CpuClock() as clock:
            rows = pool.submit(_train_rows, config.to_dict(), str(out / f"{name}-{links}-{backend}")).result()
    rates = [float(r["train/steps_per_second"]) for r in rows][1 if warmup else 0:]
    score = round(float(rows[-1]["test/episode_score/mean"]), 1)
    return {"steps_per_second": round(statistics.mean(rates), 1), "epochs": rates, "score": score,
            "steps_stepped": int(rows[-1]["train/steps"]) + len(rows) * config.env_spec.max_steps,  # tests too
            "cpu_s": round(clock.seconds, 2)}


def shard(links: int, backend: str, swimmers: int, repeats: int = 5) -> dict[str, float]:
    """One worker's rollout on one core: swimmer steps per CPU second, and that over the limit's; the best of
    `repeats` alternating measurements of each (a neighbour's load only ever slows one down)."""
    spec = EnvSpec(links=links, time_limit=3.0, backend=backend)  # 100-step episodes: the per-step cost is the point
    actor = CircuitActor(load_circuit_model(CIRCUIT, spec), spec)
    rollout = PopulationRollout(actor, spec, population=swimmers // 2, episodes=2, seed=0, workers=0,
                                device=torch.device("cpu"))
    thetas = np.repeat(actor.parameter_vector.detach().double().numpy()[None], swimmers // 2, axis=0)
    rounds = max(1, 64 // swimmers)  # ~6,400 steps a measurement
    rollout.scores(thetas)  # warm-up
    rates, limits = [], []
    for _ in range(repeats):
        limits.append(physics_limit(links, seconds=0.5)[1])
        start = time.process_time()
        for _ in range(rounds):
            rollout.scores(thetas)
        rates.append(rounds * swimmers * spec.max_steps / (time.process_time() - start))
    rollout.close()
    return {"steps_per_cpu_s": round(max(rates)), "limit_steps_per_cpu_s": round(max(limits)),
            "of_limit_cpu": round(max(rates) / max(limits), 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", default="6,12")
    parser.add_argument("--algos", default="cmaes,cmaes-pop32,es,ppo,ppo-mlp")
    parser.add_argument("--backends", default="mujoco,dm_control")
    parser.add_argument("--steps", type=float, default=1e5)
    parser.add_argument("--shard-swimmers", default="8,32")
    args = parser.parse_args()
    torch.set_num_threads(1)
    cores = os.cpu_count() or 1
    links_list, algos, backends = ([int(n) for n in args.links.split(",")], args.algos.split(","),
                                   args.backends.split(","))
    results: dict[str, Any] = {}
    goals: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for links in links_list:
            entry: dict[str, Any] = {f"shard/{backend}/{n}": shard(links, backend, int(n))
                                     for backend in backends for n in args.shard_swimmers.split(",")}
            for backend in backends:
                for name in algos:
                    limit, limit_cpu = physics_limit(links)
                    run = {"limit_steps_per_s": round(limit), "limit_steps_per_cpu_s": round(limit_cpu),
                           **training(name, links, backend, int(args.steps), Path(tmp))}
                    if name in LIMIT_GOALS:
                        run["of_limit"] = round(run["steps_per_second"] / (cores * limit), 3)
                        run["of_limit_cpu"] = round(run["steps_stepped"] / run["cpu_s"] / limit_cpu, 3)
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
