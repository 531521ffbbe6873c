"""Forward / backward speed of the compiled swimmer circuit against the seed notebook's loop.

The compiled `CircuitModule` replaces the seed's Python loop over joints (`ReferenceSwimmer` in
tests/reference_swimmer.py) with a few batched matrix products, so it should win most where the
loop's per-joint overhead dominates: long bodies and big batches (vectorised rollouts, training).
This script measures both in the same process, on the same inputs and weights:

- µs per forward call under `torch.no_grad()` at batch 1 (a single environment step), 64 and 4096;
- µs per forward + backward at batch 4096 (loss = output.square().sum(), gradients of the
  parameters via `torch.autograd.grad`, so nothing accumulates between calls);

for bodies of 5 and 11 joints, and the speedups reference / compiled. Inputs are random joint
positions in [-1, 1] and random integer timesteps in [0, 1000); the two models get the same
weights, and their outputs and gradients are compared as a check. Each measurement warms up, picks
a call count so that its repeats together take about `--seconds`, and reports the median µs per
call over `--repeats` repeats; compiled and reference loops alternate, so the speedups are fair
on a noisy machine. One intra-op thread by default (`--threads K` to change), as in per-process
rollout workers. It prints one JSON object, with a `goals` section saying whether the speed
targets are met.

    python bench/forward.py [--threads K] [--seconds S] [--repeats R]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import platform
import statistics
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import torch
from torch import Tensor, nn

from ncap_graph import compile_circuit

ROOT = Path(__file__).resolve().parent.parent
CIRCUIT = ROOT / "connectomes" / "swimmer.yaml"
JOINTS = (5, 11)
FORWARD_BATCHES = (1, 64, 4096)
BACKWARD_BATCH = 4096
WARMUP_CALLS = 10
CALIBRATION_S = 0.02  # time the calibration loop must reach before its per-call estimate is trusted
GOAL_SPEEDUP = {5: 5.0, 11: 10.0}  # reference / compiled at batch 4096
GOAL_BATCH1_US = 60.0


def load_reference() -> type[nn.Module]:
    """`ReferenceSwimmer` from tests/reference_swimmer.py (tests/ is not a package)."""
    spec = importlib.util.spec_from_file_location("reference_swimmer", ROOT / "tests" / "reference_swimmer.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.ReferenceSwimmer


def calls_per_loop(fn: Callable[[], object], seconds: float) -> int:
    """Warm `fn` up, then the number of calls that takes about `seconds`."""
    for _ in range(WARMUP_CALLS):
        fn()
    calls = 1
    while True:
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        elapsed = time.perf_counter() - start
        if elapsed >= CALIBRATION_S:
            return max(1, round(seconds * calls / elapsed))
        calls *= 2


def median_us_per_call(fns: Mapping[str, Callable[[], object]], seconds: float, repeats: int) -> dict[str, float]:
    """Median µs per call of each function over `repeats` timed loops, about `seconds` in all per function.

    The functions' loops alternate, so a slow spell of the (shared, noisy) machine hits all of them alike.
    """
    calls = {name: calls_per_loop(fn, seconds / repeats) for name, fn in fns.items()}
    samples: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            start = time.perf_counter()
            for _ in range(calls[name]):
                fn()
            samples[name].append((time.perf_counter() - start) / calls[name])
    return {name: statistics.median(times) * 1e6 for name, times in samples.items()}


def inputs(batch: int, joints: int, generator: torch.Generator) -> tuple[Tensor, Tensor]:
    joint_pos = torch.rand(batch, joints, generator=generator) * 2 - 1
    timesteps = torch.randint(0, 1000, (batch, 1), generator=generator).float()
    return joint_pos, timesteps


def forward_fn(model: nn.Module, joint_pos: Tensor, timesteps: Tensor) -> Callable[[], Tensor]:
    def call() -> Tensor:
        with torch.no_grad():
            return model(joint_pos, timesteps=timesteps)

    return call


def backward_fn(model: nn.Module, joint_pos: Tensor, timesteps: Tensor) -> Callable[[], tuple[Tensor, ...]]:
    params = [p for p in model.parameters() if p.requires_grad]

    def call() -> tuple[Tensor, ...]:
        loss = model(joint_pos, timesteps=timesteps).square().sum()
        return torch.autograd.grad(loss, params)

    return call


def bench_body(joints: int, reference_cls: type[nn.Module], seconds: float, repeats: int) -> dict[str, Any]:
    """All measurements for one body length, compiled and reference on the same inputs and weights."""
    built = compile_circuit(CIRCUIT, joints=joints)
    compiled = built.module
    reference = reference_cls(joints)
    with torch.no_grad():  # the reference starts at all-ones; give it the compiled circuit's weights
        for name, value in compiled.named_weights().items():
            reference.params[name].fill_(value)
    models = {"compiled": compiled, "reference": reference}
    generator = torch.Generator().manual_seed(joints)
    data = {b: inputs(b, joints, generator) for b in {*FORWARD_BATCHES, BACKWARD_BATCH}}

    with torch.no_grad():
        max_abs_diff = max((compiled(q, timesteps=t) - reference(q, timesteps=t)).abs().max().item() for q, t in data.values())
    (compiled_grad,) = backward_fn(compiled, *data[BACKWARD_BATCH])()
    reference_grad = torch.cat(backward_fn(reference, *data[BACKWARD_BATCH])())  # one element per name in reference.params
    order = [list(reference.params).index(name) for name in compiled.parameter_names]
    grad_diff = ((compiled_grad - reference_grad[order]).abs().max() / reference_grad.abs().max()).item()
    forward: dict[str, dict[str, float]] = {name: {} for name in models}
    for b in FORWARD_BATCHES:
        timed = median_us_per_call({name: forward_fn(model, *data[b]) for name, model in models.items()}, seconds, repeats)
        for name, us in timed.items():
            forward[name][str(b)] = us
    timed = median_us_per_call(
        {name: backward_fn(model, *data[BACKWARD_BATCH]) for name, model in models.items()}, seconds, repeats
    )
    backward = {name: {str(BACKWARD_BATCH): us} for name, us in timed.items()}

    def speedup(table: dict[str, dict[str, float]]) -> dict[str, float]:
        return {b: round(table["reference"][b] / table["compiled"][b], 2) for b in table["compiled"]}

    return {
        "execution": compiled.execution,
        "layer_shapes": ["x".join(map(str, layer.shape)) for layer in built.plan.layers],
        "vs_reference": {"output_max_abs_diff": max_abs_diff, "gradient_max_rel_diff": grad_diff},
        "forward_us": _rounded(forward),
        "forward_backward_us": _rounded(backward),
        "speedup_forward": speedup(forward),
        "speedup_forward_backward": speedup(backward),
    }


def _rounded(table: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    return {name: {b: round(us, 1) for b, us in row.items()} for name, row in table.items()}


def goal(target: str, measured: float, passed: bool) -> dict[str, Any]:
    return {"target": target, "measured": measured, "pass": passed}


def goals(results: dict[int, dict[str, Any]]) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    b = str(BACKWARD_BATCH)
    for joints, target in GOAL_SPEEDUP.items():
        for kind in ("forward", "forward_backward"):
            measured = results[joints][f"speedup_{kind}"][b]
            out[f"N{joints}_{kind}_b{b}_speedup"] = goal(f">= {target:g}x", measured, measured >= target)
    for joints in JOINTS:
        measured = results[joints]["forward_us"]["compiled"]["1"]
        out[f"N{joints}_forward_b1_us"] = goal(f"<= {GOAL_BATCH1_US:g} us", measured, measured <= GOAL_BATCH1_US)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1, help="torch intra-op threads (default 1)")
    parser.add_argument("--seconds", type=float, default=0.75, help="approximate wall time per measurement")
    parser.add_argument("--repeats", type=int, default=15, help="timed repeats per measurement (the median is reported)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)

    start = time.perf_counter()
    reference_cls = load_reference()
    results = {joints: bench_body(joints, reference_cls, args.seconds, args.repeats) for joints in JOINTS}
    report = {
        "benchmark": "forward",
        "config": {
            "threads": torch.get_num_threads(),
            "seconds_per_measurement": args.seconds,
            "repeats": args.repeats,
            "statistic": "median us per call",
            "torch": torch.__version__,
            "python": platform.python_version(),
            "machine": platform.machine(),
        },
        "results": {f"N={joints}": r for joints, r in results.items()},
        "goals": goals(results),
        "total_s": round(time.perf_counter() - start, 1),
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
