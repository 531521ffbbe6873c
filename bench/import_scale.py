"""Importing and compiling a large edge list: a 50,000-edge, 400-cell connectome of no particular species.

The edge list is made here from a fixed seed: 352 neurons (n000 ...) and the 48 body-wall muscles (MDL01-24,
MVL01-24) that bind it to the swimmer, 50,000 distinct (pre, post) pairs from neurons, a tenth of those between
neurons electrical, counts 1-20, each neuron's chemical synapses of one sign. Timed in this process, one torch
thread, best of `--repeats`: `ncap-import`'s body (read the CSV, build the circuit, validate it, write the file)
and `ncap-compile`'s (read and validate the file, instance, plan, build the module). Goals: each <= 5 s.

    python bench/import_scale.py [--edges 50000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import csv
import json
import random
import tempfile
import time
import warnings
from pathlib import Path

import torch

from ncap_graph import compile_circuit
from ncap_graph.import_cli import import_main
from ncap_graph.language.errors import CircuitWarning

GOAL_S = 5.0


def edge_list(path: Path, edges: int, seed: int = 0) -> None:
    rng = random.Random(seed)
    neurons = [f"n{k:03d}" for k in range(352)]
    cells = neurons + [f"M{side}L{k:02d}" for side in "DV" for k in range(1, 25)]
    sign = {n: rng.choice(("excitatory", "inhibitory")) for n in neurons}
    pairs: set[tuple[str, str]] = set()
    while len(pairs) < edges:
        a, b = rng.choice(neurons), rng.choice(cells)
        if a != b and (b, a) not in pairs:
            pairs.add((a, b))
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["pre", "post", "kind", "count", "sign"])
        for a, b in sorted(pairs):
            electrical = b in sign and rng.random() < 0.1
            writer.writerow([a, b, "electrical" if electrical else "chemical", rng.randint(1, 20),
                             "" if electrical else sign[a]])


def best_of(repeats: int, fn) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edges", type=int, default=50_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    warnings.simplefilter("ignore", CircuitWarning)
    with tempfile.TemporaryDirectory() as tmp:
        edges, circuit = Path(tmp) / "edges.csv", Path(tmp) / "big.yaml"
        edge_list(edges, args.edges)
        import_s = best_of(args.repeats, lambda: import_main([str(edges), "-o", str(circuit)]))
        compiled = compile_circuit(circuit, joints=5)
        compile_s = best_of(args.repeats, lambda: compile_circuit(circuit, joints=5))
        figures = {"edges": args.edges, "cells": 400, "file_mb": round(circuit.stat().st_size / 1e6, 1),
                   "learnable_parameters": len(compiled.plan.parameters), "import_s": round(import_s, 2),
                   "compile_s": round(compile_s, 2)}
    goals = {name: {"target": f"<= {GOAL_S} s", "measured": figures[name], "pass": figures[name] <= GOAL_S}
             for name in ("import_s", "compile_s")}
    print(json.dumps({"benchmark": "import_scale", "figures": figures, "goals": goals}, indent=1))


if __name__ == "__main__":
    main()
