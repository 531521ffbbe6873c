"""Compile and run a connectome-sized circuit: ~10,000 neuron instances and ~100,000 synapses.

The swimmer is tiny; whole-worm or multi-segment circuits are not. This script builds (as plain
data, passed to `load_circuit_data`) a synthetic layered circuit of one per-joint input class, four
per-joint hidden classes (graded / relu) and a per-joint output class, compiled for `--joints`
joints (default 1667, so 6 x 1667 ~ 10,000 instances). Consecutive classes are joined by `same`,
`previous` and `next` synapses plus three random `pairs` declarations (seeded numpy RNG), ~20,000
synapses per layer (~0.7% density), weights shared through six signed groups. It reports, as one
JSON object:

- the circuit: instances, synapses, layers with their shapes, densities and the execution the
  compiler's 'auto' rule chose for each;
- load / validate time (`load_circuit_data`) and compile time (`compile_circuit` on the loaded
  circuit), wall seconds; peak memory as the growth of the process's peak RSS
  (`resource.getrusage` ru_maxrss, which includes torch tensors) over load + compile, and as the
  tracemalloc peak of a second, traced load + compile (Python-side allocations only; skipped when
  the first took too long to repeat);
- forward time at batch 4096 (median ms, `torch.no_grad()`) with every layer dense (masked),
  every layer CSR, and the 'auto' choice, built from the same plan; forward + backward for 'auto';
  and the max abs difference between the three executions' outputs;
- a crossover probe for tuning the 'auto' rule (`SPARSE_MIN_ENTRIES` / `SPARSE_MAX_DENSITY` in
  ncap_graph/compiler/weights.py): one square layer of size 64..2000 at 1%, 5% and 20% density, run the
  way the module runs it (feature-major activations X of shape (n, B); dense W = `torch.take` of
  the value vector, CSR W = `torch.sparse_csr_tensor` on the gathered nonzeros; then W @ X) at
  batch 1 and 4096, the weight build and the product timed apart;
- a recurrent variant of the same size (`recurrent_circuit`): every hidden and output class leaky
  (tau 50 ms), the unsigned long-range synapses of each layer but the first reversed (from the later
  class back to the earlier: recurrent loops), and the next-joint synapses between leaky classes made gap junctions
  (one shared conductance), so the synapse count (chemical plus gap junctions) is the feed-forward
  circuit's; one control step of one substep at batch 4096 (`module.step`, 'auto' execution, no grad)
  and with autograd, and one of 4 substeps (per substep: every substep but the last writes into kept
  buffers, so only the last pays for fresh memory), against the feed-forward circuit's 'auto' forward
  (no grad; the three timed in alternating loops, medians);
- pass / fail for the goals: load + compile < 5 s; auto forward at batch 4096 < 150 ms and at
  least 3x faster than all-dense; the recurrent step <= 1.5x the feed-forward forward.

One intra-op thread by default (`--threads K` to change).

    python bench/scale.py [--threads K] [--joints N] [--no-probe]
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import statistics
import time
import tracemalloc
import warnings
from collections.abc import Callable
from itertools import pairwise
from typing import Any

import numpy as np
import torch
from torch import Tensor

from ncap_graph import CircuitModule, Compiled, compile_circuit, load_circuit_data
from ncap_graph.compiler.sparse import SPARSE_MAX_DENSITY, SPARSE_MIN_ENTRIES

CLASSES = ("q", "h1", "h2", "h3", "h4", "out")
GROUPS = {
    "local": "excitatory",  # same joint
    "chain_forward": "excitatory",  # previous joint
    "chain_backward": "inhibitory",  # next joint
    "long_excitatory": "excitatory",  # random pairs
    "long_inhibitory": "inhibitory",
    "long_unsigned": "unsigned",
}
PAIR_GROUPS = ("long_excitatory", "long_inhibitory", "long_unsigned")
PAIRS_PER_LAYER = 15_000  # random long-range synapses per layer, on top of 3 x joints local ones
BATCH = 4096
SECONDS = 1.0  # approximate wall time per timing (at least one warm-up and REPEATS timed calls)
REPEATS = 3
CALIBRATION_S = 0.01
TRACEMALLOC_MAX_S = 30.0  # repeat load + compile under tracemalloc (slower) only if it took less than this
PROBE_SIZES = (64, 256, 1024, 2000)
PROBE_DENSITIES = (0.01, 0.05, 0.20)
PROBE_BATCHES = (1, 4096)
GOAL_COMPILE_S = 5.0
GOAL_AUTO_FORWARD_MS = 150.0
GOAL_AUTO_VS_DENSE = 3.0
GOAL_RECURRENT_VS_FEEDFORWARD = 1.5
SUBSTEPS = 4  # the recurrent step also timed with this many substeps a control step


def synthetic_circuit(joints: int, seed: int = 0) -> dict[str, Any]:
    """The layered circuit as plain data in the YAML format."""
    rng = np.random.default_rng(seed)
    neurons: dict[str, dict[str, Any]] = {"q": {"role": "input", "per": "joint", "source": "joint_angle"}}
    for k, name in enumerate(CLASSES[1:-1]):
        neurons[name] = {"role": "hidden", "per": "joint", "activation": "graded" if k % 2 == 0 else "relu"}
    neurons["out"] = {"role": "output", "per": "joint", "activation": "identity"}
    # Random long-range (pre, post) joint pairs are at least 2 apart: closer ones are the local maps.
    pre_joint, post_joint = np.divmod(np.arange(joints * joints), joints)
    candidates = np.flatnonzero(np.abs(pre_joint - post_joint) > 1)
    synapses: list[dict[str, Any]] = []
    for pre, post in pairwise(CLASSES):
        synapses += [
            {"from": pre, "to": post, "map": "same", "group": "local"},
            {"from": pre, "to": post, "map": "previous", "group": "chain_forward"},
            {"from": pre, "to": post, "map": "next", "group": "chain_backward"},
        ]
        chosen = rng.choice(candidates, size=min(PAIRS_PER_LAYER, len(candidates)), replace=False)
        for group, part in zip(PAIR_GROUPS, np.array_split(chosen, len(PAIR_GROUPS)), strict=True):
            pairs = np.stack(np.divmod(part, joints), axis=1).tolist()
            synapses.append({"from": pre, "to": post, "map": {"pairs": pairs}, "group": group})
    return {
        "name": "synthetic_layered",
        "neurons": neurons,
        "groups": {name: {"sign": sign} for name, sign in GROUPS.items()},
        "synapses": synapses,
    }


def recurrent_circuit(joints: int, seed: int = 0, substeps: int = 1) -> dict[str, Any]:
    """`synthetic_circuit` made recurrent, with the same number of synapses (see the module docstring)."""
    data = synthetic_circuit(joints, seed)
    for name in CLASSES[1:]:
        data["neurons"][name]["tau"] = 0.05
    synapses = []
    for syn in data["synapses"]:
        if syn["group"] == "long_unsigned" and syn["from"] != "q":  # back from the later class: loops through leaky neurons
            syn = {**syn, "from": syn["to"], "to": syn["from"], "map": {"pairs": [[b, a] for a, b in syn["map"]["pairs"]]}}
        elif syn["group"] == "chain_backward" and syn["from"] != "q":
            syn = {"from": syn["from"], "to": syn["to"], "kind": "electrical", "map": "next", "group": "gap"}
        synapses.append(syn)
    data["synapses"] = synapses
    data["groups"]["gap"] = {"sign": "positive", "init": 0.1}
    data["integration"] = {"substeps": substeps}
    data["name"] = "synthetic_recurrent"
    return data


def recurrent_report(joints: int, feedforward: CircuitModule, batch: int) -> dict[str, Any]:
    """One control step of the recurrent variant against the feed-forward circuit's forward, timed in alternation."""
    start = time.perf_counter()
    compiled = compile_circuit(load_circuit_data(recurrent_circuit(joints)), joints=joints, init="uniform", seed=0)
    compile_s = time.perf_counter() - start
    module = compiled.module
    substepped = compile_circuit(load_circuit_data(recurrent_circuit(joints, substeps=SUBSTEPS)), joints=joints,
                                 init="uniform", seed=0).module
    x0 = module.encode(torch.rand(batch, joints, generator=torch.Generator().manual_seed(0)) * 2 - 1)
    state = module.initial_state(batch)
    joint_pos = torch.rand(batch, joints, generator=torch.Generator().manual_seed(0)) * 2 - 1
    with torch.no_grad():
        timed = interleaved_ms({"step": lambda: module.step(x0, state), "feedforward": lambda: feedforward(joint_pos),
                                "substepped": lambda: substepped.step(x0, state)})
    step_ms, feedforward_ms, substep_ms = timed["step"], timed["feedforward"], timed["substepped"] / SUBSTEPS

    def step_backward() -> tuple[Tensor, ...]:
        outputs, new_state = module.step(x0, state)
        return torch.autograd.grad(outputs.square().sum() + new_state.square().sum(), [module.theta])

    gaps = len(compiled.graph.graph["gap_junctions"])
    ratio = step_ms / feedforward_ms
    return {
        "neuron_instances": compiled.graph.number_of_nodes(),
        "leaky_neurons": len(module.state_names),
        "chemical_synapses": compiled.graph.number_of_edges(),
        "gap_junctions": gaps,
        "synapses": compiled.graph.number_of_edges() + gaps,
        "within_step_layers": ["x".join(map(str, layer.shape)) for layer in compiled.plan.layers],
        "auto_execution": module.execution,
        "gap_junction_execution": module.gap_execution,
        "load_plus_compile_s": round(compile_s, 3),
        "batch": batch,
        "step_ms": round(step_ms, 2),
        "feedforward_forward_ms": round(feedforward_ms, 2),
        "step_backward_ms": round(median_ms(step_backward), 2),
        "step_over_feedforward_forward": round(ratio, 3),
        f"substep_of_{SUBSTEPS}_ms": round(substep_ms, 2),
        f"substep_of_{SUBSTEPS}_over_feedforward_forward": round(substep_ms / feedforward_ms, 3),
    }


def timed_s(fn: Callable[[], object], calls: int) -> float:
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return time.perf_counter() - start


def median_ms(fn: Callable[[], object], seconds: float = SECONDS, repeats: int = REPEATS) -> float:
    """Median ms per call over `repeats` timed loops of about `seconds / repeats` each.

    The first call is the warm-up and the first estimate; fast functions are re-estimated on
    doubling call counts until a loop takes CALIBRATION_S.
    """
    calls, elapsed = 1, timed_s(fn, 1)
    while elapsed < CALIBRATION_S:
        calls *= 2
        elapsed = timed_s(fn, calls)
    per_loop = max(1, round(seconds / repeats * calls / elapsed))
    return statistics.median(timed_s(fn, per_loop) / per_loop for _ in range(repeats)) * 1e3


def interleaved_ms(fns: dict[str, Callable[[], object]], seconds: float = SECONDS,
                   repeats: int = 2 * REPEATS) -> dict[str, float]:
    """Median ms per call of each function over `repeats` timed loops each, the functions' loops alternating: a slow
    spell of the (shared) machine hits all of them alike."""
    calls = {}
    for name, fn in fns.items():
        fn()  # the warm-up
        calls[name] = max(1, round(seconds / repeats / timed_s(fn, 1)))
    samples: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            samples[name].append(timed_s(fn, calls[name]) / calls[name])
    return {name: statistics.median(times) * 1e3 for name, times in samples.items()}


def maxrss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def build(data: dict[str, Any], joints: int) -> tuple[Compiled, float, float]:
    """Load + compile; returns the result and the two wall times."""
    start = time.perf_counter()
    circuit = load_circuit_data(data)
    loaded = time.perf_counter()
    compiled = compile_circuit(circuit, joints=joints, init="uniform", seed=0, execution="auto")
    return compiled, loaded - start, time.perf_counter() - loaded


def compile_report(data: dict[str, Any], joints: int) -> tuple[Compiled, dict[str, Any]]:
    rss_before = maxrss_mib()
    compiled, load_s, compile_s = build(data, joints)
    report: dict[str, Any] = {
        "load_validate_s": round(load_s, 3),
        "compile_s": round(compile_s, 3),
        "total_s": round(load_s + compile_s, 3),
        "peak_rss_growth_mib": round(maxrss_mib() - rss_before, 1),
        "peak_rss_note": "growth of ru_maxrss (process peak RSS, torch tensors included) over the first load + compile",
    }
    if load_s + compile_s < TRACEMALLOC_MAX_S:
        tracemalloc.start()
        build(data, joints)
        report["tracemalloc_peak_mib"] = round(tracemalloc.get_traced_memory()[1] / 2**20, 1)
        tracemalloc.stop()
        report["tracemalloc_note"] = "Python-side allocations of a second load + compile (torch tensor storage is not traced)"
    else:
        report["tracemalloc_peak_mib"] = None
        report["tracemalloc_note"] = f"skipped: load + compile took over {TRACEMALLOC_MAX_S:g} s, too slow to repeat traced"
    return compiled, report


def circuit_report(compiled: Compiled) -> dict[str, Any]:
    layers = compiled.plan.layers
    return {
        "neuron_instances": compiled.graph.number_of_nodes(),
        "synapses": compiled.graph.number_of_edges(),
        "parameters": compiled.n_parameters,
        "layers": [
            {
                "shape": list(layer.shape),
                "nonzeros": len(layer.slots),
                "relays": layer.relays,
                "density": round(layer.density, 5),
                "auto_execution": execution,
            }
            for layer, execution in zip(layers, compiled.module.execution, strict=True)
        ],
    }


def forward_report(compiled: Compiled, batch: int) -> dict[str, Any]:
    """The three executions of one plan: forward times, auto forward + backward, agreement."""
    start = time.perf_counter()
    modules = {execution: CircuitModule(compiled.plan, execution=execution) for execution in ("dense", "sparse")}
    build_s = time.perf_counter() - start
    modules["auto"] = compiled.module
    joint_pos = torch.rand(batch, compiled.module.n_joints, generator=torch.Generator().manual_seed(0)) * 2 - 1

    with torch.no_grad():
        outputs = {name: module(joint_pos) for name, module in modules.items()}
    forward = {}
    for name, module in modules.items():
        with torch.no_grad():
            forward[name] = median_ms(lambda module=module: module(joint_pos))

    auto = modules["auto"]

    def forward_backward() -> tuple[Tensor, ...]:
        return torch.autograd.grad(auto(joint_pos).square().sum(), [auto.theta])

    backward_ms = median_ms(forward_backward)
    diffs = {
        f"{a}_vs_{b}": (outputs[a] - outputs[b]).abs().max().item()
        for a, b in (("dense", "sparse"), ("dense", "auto"), ("sparse", "auto"))
    }
    return {
        "batch": batch,
        "forward_ms": {name: round(ms, 2) for name, ms in forward.items()},
        "auto_execution": auto.execution,
        "auto_forward_backward_ms": round(backward_ms, 2),
        "speedup_auto_vs_dense": round(forward["dense"] / forward["auto"], 2),
        "max_abs_diff": diffs,
        "max_abs_output": outputs["dense"].abs().max().item(),
        "dense_and_sparse_module_build_s": round(build_s, 3),
    }


def probe_layer(size: int, density: float, generator: torch.Generator) -> list[dict[str, Any]]:
    """One square layer, dense vs CSR, built and multiplied the way the module does it.

    The weight build (dense: `torch.take` of an index matrix; CSR: `index_select` of the nonzeros
    into `torch.sparse_csr_tensor`) runs on every call under autograd but is cached in no-grad
    rollouts, so it is timed apart from the product W @ X; `faster_cached` compares the products
    alone, `faster_rebuilt` build + product.
    """
    nonzeros = max(1, round(density * size * size))
    flat = torch.randperm(size * size, generator=generator)[:nonzeros].sort().values
    rows, cols = flat // size, flat % size
    values = torch.cat([torch.zeros(1), torch.randn(nonzeros, generator=generator)])  # slot 0 is the zero
    slots = torch.arange(1, nonzeros + 1)
    dense_index = torch.zeros(size * size, dtype=torch.long)
    dense_index[flat] = slots
    dense_index = dense_index.view(size, size)
    crow = torch.zeros(size + 1, dtype=torch.long)
    crow[1:] = torch.bincount(rows, minlength=size).cumsum(0)

    def build_dense() -> Tensor:
        return torch.take(values, dense_index)

    def build_csr() -> Tensor:
        return torch.sparse_csr_tensor(crow, cols, values.index_select(0, slots), (size, size), check_invariants=False)

    build_ms = {"dense": median_ms(build_dense, seconds=0.2), "csr": median_ms(build_csr, seconds=0.2)}
    weights = {"dense": build_dense(), "csr": build_csr()}
    rule = "csr" if size * size >= SPARSE_MIN_ENTRIES and nonzeros / (size * size) <= SPARSE_MAX_DENSITY else "dense"
    out = []
    for batch in PROBE_BATCHES:
        x = torch.randn(size, batch, generator=generator)
        with torch.no_grad():
            matmul_ms = {name: median_ms(lambda w=w, x=x: w @ x, seconds=0.3) for name, w in weights.items()}
        rebuilt_ms = {name: build_ms[name] + matmul_ms[name] for name in weights}
        out.append(
            {
                "size": size,
                "density": density,
                "batch": batch,
                "matmul_us": {name: round(ms * 1e3, 1) for name, ms in matmul_ms.items()},
                "build_us": {name: round(ms * 1e3, 1) for name, ms in build_ms.items()},
                "faster_cached": min(matmul_ms, key=matmul_ms.__getitem__),
                "faster_rebuilt": min(rebuilt_ms, key=rebuilt_ms.__getitem__),
                "dense_over_csr_cached": round(matmul_ms["dense"] / matmul_ms["csr"], 2),
                "dense_over_csr_rebuilt": round(rebuilt_ms["dense"] / rebuilt_ms["csr"], 2),
                "auto_rule_picks": rule,
            }
        )
    return out


def crossover_probe() -> dict[str, Any]:
    generator = torch.Generator().manual_seed(0)
    rows = [row for size in PROBE_SIZES for density in PROBE_DENSITIES for row in probe_layer(size, density, generator)]
    return {
        "rule": f"csr when rows*cols >= {SPARSE_MIN_ENTRIES} and density <= {SPARSE_MAX_DENSITY}",
        "cases": len(rows),
        "rule_agrees_cached": sum(r["faster_cached"] == r["auto_rule_picks"] for r in rows),
        "rule_agrees_rebuilt": sum(r["faster_rebuilt"] == r["auto_rule_picks"] for r in rows),
        "results": rows,
    }


def goal(target: str, measured: float, passed: bool) -> dict[str, Any]:
    return {"target": target, "measured": measured, "pass": passed}


def goals(compile_info: dict[str, Any], forward: dict[str, Any], recurrent: dict[str, Any]) -> dict[str, dict[str, Any]]:
    total_s = compile_info["total_s"]
    auto_ms = forward["forward_ms"]["auto"]
    speedup = forward["speedup_auto_vs_dense"]
    ratio = recurrent["step_over_feedforward_forward"]
    return {
        "recurrent_step_vs_feedforward": goal(f"<= {GOAL_RECURRENT_VS_FEEDFORWARD:g}x at batch {BATCH}", ratio,
                                              ratio <= GOAL_RECURRENT_VS_FEEDFORWARD),
        "load_plus_compile_s": goal(f"< {GOAL_COMPILE_S:g} s", total_s, total_s < GOAL_COMPILE_S),
        "auto_forward_ms": goal(f"< {GOAL_AUTO_FORWARD_MS:g} ms at batch {BATCH}", auto_ms, auto_ms < GOAL_AUTO_FORWARD_MS),
        "auto_vs_dense_speedup": goal(f">= {GOAL_AUTO_VS_DENSE:g}x", speedup, speedup >= GOAL_AUTO_VS_DENSE),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1, help="torch intra-op threads (default 1)")
    parser.add_argument("--joints", type=int, default=1667, help="joints, i.e. instances per class (default 1667)")
    parser.add_argument("--no-probe", action="store_true", help="skip the dense / CSR crossover probe")
    args = parser.parse_args()
    if args.joints < 4:
        parser.error("--joints must be at least 4 (the random pairs are at least 2 joints apart)")
    torch.set_num_threads(args.threads)
    warnings.filterwarnings("ignore", message="Sparse CSR tensor support is in beta", category=UserWarning)

    start = time.perf_counter()
    data = synthetic_circuit(args.joints)
    compiled, compile_info = compile_report(data, args.joints)
    forward = forward_report(compiled, BATCH)
    recurrent = recurrent_report(args.joints, compiled.module, BATCH)
    report: dict[str, Any] = {
        "benchmark": "scale",
        "config": {
            "threads": torch.get_num_threads(),
            "joints": args.joints,
            "timing": f"median of {REPEATS} loops after warm-up; ~{SECONDS:g} s per forward timing, 0.2-0.3 s per probe one",
            "torch": torch.__version__,
            "python": platform.python_version(),
            "machine": platform.machine(),
        },
        "circuit": circuit_report(compiled),
        "compile": compile_info,
        "forward": forward,
        "recurrent": recurrent,
        "goals": goals(compile_info, forward, recurrent),
    }
    if not args.no_probe:
        report["crossover_probe"] = crossover_probe()
    report["total_s"] = round(time.perf_counter() - start, 1)
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
