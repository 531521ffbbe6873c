"""Sweep throughput: a small sweep of CPU-bound runs on the local backend vs the same runs one after another,
and Ray's overhead per run.

Every run is CMA-ES on the 6-link swimmer with its environments in-process (as a sweep runs them), one
test at the end. "One after another" executes each run exactly as a sweep's worker does, in this
process; the local backend runs them `--parallel` at a time in processes forked from a server that
imports the trainer once (its start-up is part of the sweep's wall time, and is also reported alone);
Ray runs them as tasks on a local Ray started with `--parallel` CPUs (its start-up reported alone).
Each phase also reports the CPU seconds its runs used and those everything else on the machine used
(from /proc/stat): on a shared machine, other_cpu_seconds > 0 means the figure was disturbed.
Prints one JSON object.

    python bench/sweep.py [--runs 4] [--steps 4e4] [--parallel 2] [--no-ray]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import torch
import yaml

from rl.sweep import LocalBackend, RayBackend, execute_run, load_sweep, read_result, run_directory, run_sweep

GOAL_SPEEDUP = 1.8


def _sweep_file(folder: Path, runs: int, steps: int) -> Path:
    path = folder / "bench.yaml"
    base = {"algo": "cmaes", "circuit": "connectomes/swimmer.yaml", "env": {"links": 6}, "steps": steps,
            "epoch_steps": steps, "test_episodes": 2}
    path.write_text(yaml.safe_dump({"name": "bench", "base": base, "seeds": runs}))
    return path


def _busy_core_seconds() -> float:
    """CPU time every process of the machine has used so far (Linux /proc/stat), to see who else ran."""
    fields = [float(v) for v in Path("/proc/stat").read_text().split("\n")[0].split()[1:]]
    return (sum(fields) - fields[3] - fields[4]) / os.sysconf("SC_CLK_TCK")  # all but idle and iowait


def _timed(phase, sweep, study: Path) -> dict[str, float]:
    """Wall seconds of `phase`, the CPU seconds its runs used, and the CPU seconds everything else on the machine used."""
    busy, start = _busy_core_seconds(), time.perf_counter()
    phase()
    wall, busy = time.perf_counter() - start, _busy_core_seconds() - busy
    ours = sum(read_result(run_directory(study, run))["cpu_seconds"] for run in sweep.runs)
    return {"seconds": round(wall, 1), "run_cpu_seconds": round(ours, 1), "other_cpu_seconds": round(max(0.0, busy - ours), 1)}


def _sweep_phase(sweep, study: Path, backend):
    def phase() -> None:
        outcome = run_sweep(sweep, study, backend)
        if outcome.done != len(sweep.runs):
            raise RuntimeError(f"the sweep did not finish: {outcome}")
    return phase


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=4)
    parser.add_argument("--steps", type=float, default=4e4)
    parser.add_argument("--parallel", type=int, default=2)
    parser.add_argument("--no-ray", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(1)
    results: dict[str, object] = {"cpus": os.cpu_count(), "runs": args.runs, "steps_per_run": int(args.steps),
                                   "parallel": args.parallel, "load_average_before": os.getloadavg()}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sweep = load_sweep(_sweep_file(folder, args.runs, int(args.steps)))

        def one_after_another() -> None:
            for run in sweep.runs:
                execute_run(run.config.to_dict(), str(run_directory(folder / "sequential", run)))

        sequential = _timed(one_after_another, sweep, folder / "sequential")
        backend = LocalBackend(args.parallel)
        start = time.perf_counter()
        probe = backend.context.Process(target=time.sleep, args=(0,))
        probe.start()
        probe.join()
        server_start = time.perf_counter() - start
        local = _timed(_sweep_phase(sweep, folder / "local", backend), sweep, folder / "local")
        results |= {"one_after_another": sequential, "local": local, "local_server_start_seconds": round(server_start, 1),
                    "local_speedup": round(sequential["seconds"] / (local["seconds"] + server_start), 2)}
        if not args.no_ray:
            import ray

            start = time.perf_counter()
            ray.init(num_cpus=args.parallel, include_dashboard=False, configure_logging=False)
            ray_start = time.perf_counter() - start
            try:
                on_ray = _timed(_sweep_phase(sweep, folder / "ray", RayBackend(None, args.parallel, 1)), sweep, folder / "ray")
            finally:
                ray.shutdown()
            results |= {"ray": on_ray, "ray_init_seconds": round(ray_start, 1),
                        "ray_overhead_per_run_seconds": round((on_ray["seconds"] - local["seconds"]) / args.runs, 2),
                        "ray_speedup": round(sequential["seconds"] / on_ray["seconds"], 2)}
    results["load_average_after"] = os.getloadavg()
    results["goal_local_speedup_1.8"] = results["local_speedup"] >= GOAL_SPEEDUP  # other_cpu_seconds > 0: disturbed
    print(json.dumps({"benchmark": "sweep", **results}, indent=1))


if __name__ == "__main__":
    main()
