"""Environment steps per second for the swim task, from the physics limit up to batched worker processes.

Random actions in [-1, 1] on the 6- and 12-link swimmer, measured in this order:

- `mj_step`: raw MuJoCo on the same model, `n_substeps` (control timestep / physics timestep = 15) calls
  per control step: the physics limit, with no observation, reward or Python wrapper;
- `single_env`: one dm_control environment in a plain loop (step, reset when an episode ends);
- `vector`: `VectorEnv` on each physics backend (`mujoco`: batched, `dm_control`: one Environment per
  swimmer) with workers in {0 (in-process), 1, 2} and n_envs in {2, 8, 16}; steps/s counts environment steps
  (n_envs per batched step), `startup_s` is construction time (worker start-up included), `of_limit` is
  steps/s over the `mj_step` limit times the cores the workers can use (one in-process, else `workers`).

`overhead_us_per_env_step` = µs per environment step minus raw `mj_step`'s, given for workers 0 and 1
(for 2 workers, parallel speed-up hides it): the cost of the Python layers, batching, observations, rewards,
bookkeeping and messaging.
Each measurement warms up, then steps for `--seconds`. Prints one JSON object.

    python bench/env_throughput.py [--seconds S]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections.abc import Callable
from importlib import metadata

import mujoco
import numpy as np

from rl.envs import EnvSpec, VectorEnv, make_env
from rl.envs.spec import BACKENDS, CONTROL_TIMESTEP

LINKS = (6, 12)
WORKERS = (0, 1, 2)
N_ENVS = (2, 8, 16)


def _rate(step: Callable[[], object], seconds: float, warmup: int = 20) -> float:
    """Calls of `step` per second, over at least `seconds` after a short warm-up."""
    for _ in range(warmup):
        step()
    calls, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < seconds:
        step()
        calls += 1
    return calls / elapsed


def _actions(shape: tuple[int, ...]) -> Callable[[], np.ndarray]:
    """Cycle through a pool of random actions, so random number generation stays out of the timings."""
    pool = np.random.default_rng(0).uniform(-1, 1, (64, *shape))
    state = {"k": 0}

    def next_action() -> np.ndarray:
        state["k"] = (state["k"] + 1) % len(pool)
        return pool[state["k"]]

    return next_action


def bench_mj_step(spec: EnvSpec, seconds: float) -> dict[str, float]:
    env = make_env(spec, seed=0)
    env.reset()
    model, data = env.physics.model.ptr, env.physics.data.ptr
    n_substeps = round(CONTROL_TIMESTEP / model.opt.timestep)
    action = _actions((spec.action_size,))

    def control_step() -> None:
        data.ctrl[:] = action()
        for _ in range(n_substeps):
            mujoco.mj_step(model, data)

    rate = _rate(control_step, seconds)
    env.physics.free()
    return {"n_substeps": n_substeps, "steps_per_s": round(rate)}


def bench_single_env(spec: EnvSpec, seconds: float) -> float:
    env = make_env(spec, seed=0)
    env.reset()
    action = _actions((spec.action_size,))

    def step() -> None:
        if env.step(action()).last():
            env.reset()

    rate = _rate(step, seconds)
    env.physics.free()
    return rate


def bench_vector(spec: EnvSpec, workers: int, n_envs: int, seconds: float) -> dict[str, float | str]:
    start = time.perf_counter()
    with VectorEnv(spec, n_envs, seed=0, workers=workers) as env:
        startup = time.perf_counter() - start
        env.reset()
        action = _actions((n_envs, spec.action_size))
        rate = _rate(lambda: env.step(action()), seconds) * n_envs
    return {"backend": spec.backend, "workers": workers, "n_envs": n_envs, "steps_per_s": round(rate),
            "startup_s": round(startup, 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0, help="timed stepping per measurement")
    args = parser.parse_args()
    report: dict[str, object] = {
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "mujoco": mujoco.__version__,
                    "dm_control": metadata.version("dm_control")},
        "seconds_per_measurement": args.seconds,
    }
    for links in LINKS:
        spec = EnvSpec(links=links)
        raw = bench_mj_step(spec, args.seconds)
        limit = raw["steps_per_s"]
        single = bench_single_env(spec, args.seconds)
        vector = [bench_vector(EnvSpec(links=links, backend=b), w, n, args.seconds)
                  for b in BACKENDS for w in WORKERS for n in N_ENVS]
        for row in vector:
            row["speedup_vs_single_env"] = round(row["steps_per_s"] / single, 2)
            row["of_limit"] = round(row["steps_per_s"] / (limit * max(1, row["workers"])), 3)
            if row["workers"] <= 1:
                row["overhead_us_per_env_step"] = round(1e6 / row["steps_per_s"] - 1e6 / limit, 1)
        report[f"links_{links}"] = {"mj_step": raw, "single_env_steps_per_s": round(single),
                                    "single_env_of_limit": round(single / limit, 3), "vector": vector}
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
