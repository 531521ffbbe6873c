"""What circuits with time cost: memoryless circuits no slower than before them, stateful ones little more.

Two comparisons, each measured in one run of this script:

- `memoryless`: the swimmer's compiled forward (5 and 11 joints; batch 1, 64 and 4096 under no_grad;
  forward + backward at 4096) at the working tree against `--baseline` (default: b3d81a6, the last
  commit before stateful circuits). Each version runs in its own child process (it imports its own
  `src/`, the baseline's unpacked by `git archive`); the children alternate, `--rounds` times, and
  each reports medians; the figures are medians over rounds and the ratio new / old.
- `stateful`: the swimmer against the same circuit with leaky B-neurons (tau 50 ms, substeps 1; the
  same units and synapses), both at the working tree, at batch 1 and 4096: the seed-style forward
  (which keeps the state) and the functional `step`, against the memoryless forward. Each round is
  a fresh child process too (the machine's caches are shared: one process can run slow throughout);
  the ratios are medians over rounds of each round's ratio.

One torch thread per process. It prints one JSON object with a `goals` section: memoryless no slower
(new / old <= 1.05 everywhere: within the machine's noise) and stateful <= 1.5x the memoryless forward.

    python bench/dynamics.py [--baseline REV] [--rounds R] [--seconds S]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
BASELINE = "b3d81a6"
JOINTS = (5, 11)
BATCHES = (1, 64, 4096)
GOAL_NO_SLOWER = 1.05
GOAL_STATEFUL = 1.5


def child(src: str, seconds: float) -> dict[str, float]:
    """In a child process: the swimmer's forward timings (us) with the ncap_graph found in `src`."""
    sys.path.insert(0, src)
    import torch

    torch.set_num_threads(1)
    import ncap_graph
    from forward import backward_fn, forward_fn, inputs, median_us_per_call

    assert Path(ncap_graph.__file__).is_relative_to(src), ncap_graph.__file__
    out = {}
    for joints in JOINTS:
        module = ncap_graph.compile_circuit(ROOT / "connectomes" / "swimmer.yaml", joints=joints).module
        generator = torch.Generator().manual_seed(joints)
        fns = {f"N{joints}/forward/{b}": forward_fn(module, *inputs(b, joints, generator)) for b in BATCHES}
        fns[f"N{joints}/forward_backward/4096"] = backward_fn(module, *inputs(4096, joints, generator))
        out |= median_us_per_call(fns, seconds, repeats=5)
    return out


def memoryless(baseline: str, rounds: int, seconds: float) -> dict[str, Any]:
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", baseline, "src"], check=True, capture_output=True).stdout
    with tempfile.TemporaryDirectory() as tmp:
        with tarfile.open(fileobj=BytesIO(archive)) as files:
            files.extractall(tmp, filter="data")
        sources = {"old": str(Path(tmp) / "src"), "new": str(ROOT / "src")}
        samples: dict[str, list[dict[str, float]]] = {"old": [], "new": []}
        for _ in range(rounds):
            for version, src in sources.items():
                result = subprocess.run([sys.executable, __file__, "--child", src, "--seconds", str(seconds)],
                                        check=True, capture_output=True, text=True)
                samples[version].append(json.loads(result.stdout))
    medians = {v: {k: statistics.median(s[k] for s in runs) for k in runs[0]} for v, runs in samples.items()}
    ratio = {k: round(medians["new"][k] / medians["old"][k], 3) for k in medians["new"]}
    return {"baseline": baseline, "rounds": rounds,
            "us": {v: {k: round(us, 1) for k, us in m.items()} for v, m in medians.items()},
            "new_over_old": ratio, "worst": max(ratio.values())}


def stateful_child(seconds: float) -> dict[str, Any]:
    """In a child process: the swimmer against itself with leaky B-neurons (same units, same synapses), us."""
    import torch
    import yaml

    from forward import forward_fn, inputs, median_us_per_call
    from ncap_graph import compile_circuit, load_circuit_data

    torch.set_num_threads(1)
    data = yaml.safe_load((ROOT / "connectomes" / "swimmer.yaml").read_text())
    for name in ("b_d", "b_v"):
        data["neurons"][name]["tau"] = 0.05
    out: dict[str, Any] = {}
    for joints in JOINTS:
        plain_compiled = compile_circuit(ROOT / "connectomes" / "swimmer.yaml", joints=joints)
        leaky_compiled = compile_circuit(load_circuit_data(data, "swimmer_leaky"), joints=joints)
        assert leaky_compiled.graph.number_of_edges() == plain_compiled.graph.number_of_edges()
        plain, leaky = plain_compiled.module, leaky_compiled.module
        generator = torch.Generator().manual_seed(joints)
        for batch in (1, 4096):
            joint_pos, timesteps = inputs(batch, joints, generator)
            x0 = leaky.encode(joint_pos, timesteps)
            state = leaky.initial_state(batch)
            leaky.reset()

            def step(x0=x0, state=state, leaky=leaky):
                with torch.no_grad():
                    return leaky.step(x0, state)

            timed = median_us_per_call({"memoryless forward": forward_fn(plain, joint_pos, timesteps),
                                        "stateful forward": forward_fn(leaky, joint_pos, timesteps),
                                        "stateful step": step}, seconds, repeats=9)
            base = timed["memoryless forward"]
            out[f"N{joints}/batch{batch}"] = {**timed, "forward_ratio": timed["stateful forward"] / base,
                                              "step_ratio": timed["stateful step"] / base}
    return out


def stateful(rounds: int, seconds: float) -> dict[str, Any]:
    """`stateful_child` in `rounds` fresh processes: the medians of its figures."""
    runs = [json.loads(subprocess.run([sys.executable, __file__, "--stateful-child", "--seconds", str(seconds)],
                                      check=True, capture_output=True, text=True).stdout) for _ in range(rounds)]
    return {cell: {k: round(statistics.median(run[cell][k] for run in runs), 3 if k.endswith("ratio") else 1)
                   for k in runs[0][cell]} for cell in runs[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default=BASELINE, help=f"the commit to compare memoryless circuits with ({BASELINE})")
    parser.add_argument("--rounds", type=int, default=5,
                        help="child processes per version, and for the stateful comparison (medians over them)")
    parser.add_argument("--seconds", type=float, default=0.5, help="approximate wall time per measurement")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    parser.add_argument("--stateful-child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(child(args.child, args.seconds)))
        return
    if args.stateful_child:
        print(json.dumps(stateful_child(args.seconds)))
        return
    start = time.perf_counter()
    old_new = memoryless(args.baseline, args.rounds, args.seconds)
    timed = stateful(args.rounds, args.seconds)
    worst_stateful = max(max(row["forward_ratio"], row["step_ratio"]) for row in timed.values())
    report = {
        "benchmark": "dynamics",
        "config": {"threads": 1, "statistic": "median us per call", "python": platform.python_version(),
                   "machine": platform.machine()},
        "memoryless": old_new,
        "stateful": timed,
        "goals": {
            "memoryless_no_slower": {"target": f"new / old <= {GOAL_NO_SLOWER}", "measured": old_new["worst"],
                                     "pass": old_new["worst"] <= GOAL_NO_SLOWER},
            "stateful_vs_memoryless": {"target": f"<= {GOAL_STATEFUL}x at batch 1 and 4096", "measured": worst_stateful,
                                       "pass": worst_stateful <= GOAL_STATEFUL},
        },
        "total_s": round(time.perf_counter() - start, 1),
    }
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
