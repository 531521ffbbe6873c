"""The whole C. elegans hermaphrodite connectome (connectomes/celegans_cook2019.yaml) as a policy: compile time
and the cost of one control step, at batch 1 and 1024, on one core.

- `compile_seconds`: `compile_circuit(file, joints=5)` from the YAML (load, validate, instance, plan, module), the
  median of `--repeats` runs in this process after one warm-up (imports excluded). `import_seconds`: writing the
  YAML from the cect dataset (`ncap-import`'s library call), for reference.
- `step_ms`: the circuit actor's work per control step without autograd (what CMA-ES, ES and evaluation run):
  observations encoded into the circuit's inputs, `step` of the stateful module (auto execution: CSR where the
  layers are large and sparse), the median over timed blocks of `--steps` steps.

Goals (issue "Real connectomes"): compiles in <= 5 s; a step <= 1 ms at batch 1 and <= 20 ms at batch 1024.

    python bench/connectome.py [--repeats 3] [--steps 200]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time
import warnings
from pathlib import Path
from typing import Any

import torch

from ncap_graph import compile_circuit
from ncap_graph.data.datasets import load_dataset
from ncap_graph.data.importer import import_circuit
from ncap_graph.data.options import ImportOptions
from ncap_graph.language.errors import CircuitWarning

ROOT = Path(__file__).resolve().parent.parent
CIRCUIT = ROOT / "connectomes" / "celegans_cook2019.yaml"
GOALS = {"compile_seconds": 5.0, "step_ms_batch_1": 1.0, "step_ms_batch_1024": 20.0}


def _seconds(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def step_ms(module: torch.nn.Module, batch: int, steps: int, blocks: int = 5) -> float:
    """Median ms per control step over `blocks` blocks of `steps` steps, from random inputs, without autograd."""
    x = torch.rand(batch, len(module.input_names)) * 2 - 1
    state = module.initial_state(batch)
    times = []
    with torch.no_grad():
        for _ in range(steps):  # warm-up: weights built, buffers allocated
            _, state = module.step(x, state)
        for _ in range(blocks):
            start = time.perf_counter()
            for _ in range(steps):
                _, state = module.step(x, state)
            times.append((time.perf_counter() - start) / steps * 1e3)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=200)
    args = parser.parse_args()
    torch.set_num_threads(1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)
        options = ImportOptions(cells=["[A-Z]*"], exclude=["CEPsh*", "GLR*"])
        import_seconds = _seconds(lambda: import_circuit(load_dataset("cook2019"), options), args.repeats)
        compile_seconds = _seconds(lambda: compile_circuit(CIRCUIT, joints=5), args.repeats)
        compiled = compile_circuit(CIRCUIT, joints=5)
    module = compiled.module
    results: dict[str, Any] = {
        "units": compiled.graph.number_of_nodes(), "synapses": compiled.graph.number_of_edges(),
        "gap_junctions": len(compiled.graph.graph["gap_junctions"]), "parameters": len(module.parameter_names),
        "state_size": module.state_size, "execution": module.execution, "gap_execution": module.gap_execution,
        "import_seconds": round(import_seconds, 3), "compile_seconds": round(compile_seconds, 3),
    }
    for batch in (1, 1024):
        results[f"step_ms_batch_{batch}"] = round(step_ms(module, batch, args.steps if batch == 1 else args.steps // 10), 4)
    goals = {name: {"target": f"<= {limit}", "measured": results[name], "pass": results[name] <= limit}
             for name, limit in GOALS.items()}
    print(json.dumps({"benchmark": "connectome", "circuit": str(CIRCUIT.relative_to(ROOT)), "threads": 1,
                      "machine": platform.processor() or platform.machine(), "results": results, "goals": goals}, indent=1))


if __name__ == "__main__":
    main()
