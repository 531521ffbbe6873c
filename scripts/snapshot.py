"""Behaviour snapshot: digests of what every shipped circuit computes and of short training runs, for a refactoring.

    python scripts/snapshot.py --out before.json        # on the old code
    python scripts/snapshot.py --out after.json         # on the new code
    python scripts/snapshot.py --compare before.json after.json

Compiled circuits: every file in connectomes/, under the default options and the three ablations, is stepped
200 control steps from rest at batch 1 and 4096 (random joint angles, step indices and controls from a fixed seed,
random weights near the initial ones), through `step` with one weight set, `step` with a weight set per sample, and
the numpy population; the digest is a SHA-256 of every step's outputs and state, bit for bit. Training: each
algorithm for a few hundred steps on 4 links, in-process, from seed 0; the digest is the log without its timings.
Only public entry points are used, so the same script runs on both sides of a change.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import sys
import tempfile
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
CIRCUITS = sorted((ROOT / "connectomes").glob("*.yaml"))
ABLATIONS = {"default": {}, "unshared": {"weight_sharing": False}, "unsigned": {"sign_constraints": False},
             "uniform": {"init": "uniform", "seed": 1}}
TRAINING = {  # algorithm: its settings, small enough for seconds
    "cmaes": {"population": 4, "episodes": 1, "workers": 0},
    "es": {"population": 4, "episodes": 1, "workers": 0},
    "ppo": {"n_envs": 2, "workers": 0, "critic_process": False, "segment": 64, "actor_epochs": 2, "critic_epochs": 2,
            "bptt": 8},
    "ddpg": {"workers": 0, "warmup_steps": 100, "batch_size": 16, "steps_between_updates": 20, "updates_per_step_block": 4,
             "critic_hidden": [32]},
    "d4pg": {"workers": 0, "warmup_steps": 100, "batch_size": 16, "steps_between_updates": 20, "updates_per_step_block": 4,
             "critic_hidden": [32]},
}


def _numpy_population():
    try:
        from ncap_graph.compiler.population import NumpyPopulation
    except ImportError:
        from ncap_graph.population import NumpyPopulation
    return NumpyPopulation


def _digest(arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        a = a.detach().cpu().numpy() if isinstance(a, torch.Tensor) else np.asarray(a)
        h.update(str(a.shape).encode())
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def circuit_digests(steps: int, batches: tuple[int, ...]) -> dict[str, str]:
    from ncap_graph import compile_circuit

    out: dict[str, str] = {}
    for path in CIRCUITS:
        for ablation, options in ABLATIONS.items():
            compiled = compile_circuit(path, joints=5, **options)
            module = compiled.module
            generator = torch.Generator().manual_seed(0)
            with torch.no_grad():
                module.theta.add_(0.1 * torch.randn(module.theta.shape, generator=generator))
            for batch in batches:
                key = f"{path.name}/{ablation}/batch{batch}"
                joints = [2 * torch.rand(batch, module.n_joints, generator=generator) - 1 for _ in range(steps)]
                controls = [{s: torch.rand(batch, 1, generator=generator) for s in module.signals} for _ in range(steps)]
                theta = module.theta.detach() + 0.05 * torch.randn(batch, len(module.theta), generator=generator)
                inputs = [module.encode(q, torch.full((batch, 1), float(t)), c)
                          for t, (q, c) in enumerate(zip(joints, controls, strict=True))]
                for name, weights in (("shared", None), ("population", theta)):
                    if weights is not None and len(module.theta) == 0:
                        continue
                    try:
                        trace = []
                        with torch.no_grad():
                            state = module.initial_state(batch)
                            for x0 in inputs:
                                y, state = module.step(x0, state, weights)
                                trace += [y, state]
                        out[f"{key}/{name}"] = _digest(trace)
                    except ValueError as error:  # per-sample weights of a CSR layer
                        out[f"{key}/{name}"] = f"refused: {error}"
                if batch > 64 or any(v.startswith("refused") for k, v in out.items() if k.startswith(key)):
                    continue
                population = _numpy_population()(module, theta)
                trace = []
                for x0 in inputs:
                    trace.append(population.step(x0.numpy()))
                    trace.append(population.state if population.state is not None else np.zeros(0))
                out[f"{key}/numpy"] = _digest(trace)
            print(f"{path.name} {ablation}", file=sys.stderr, flush=True)
    return out


def training_digests() -> dict[str, str]:
    from rl.trainer import RunConfig, train

    out: dict[str, str] = {}
    for algo, settings in TRAINING.items():
        for circuit in ("swimmer.yaml",) if algo in ("ddpg", "d4pg") else ("swimmer.yaml", "swimmer_cpg.yaml"):
            config = RunConfig(algo=algo, circuit=str(ROOT / "connectomes" / circuit), env={"links": 4, "time_limit": 0.6},
                               algo_config=settings, steps=400, epoch_steps=200, test_episodes=1)
            with tempfile.TemporaryDirectory() as tmp:
                train(config, Path(tmp) / "run", progress=False)
                with open(Path(tmp) / "run" / "log.csv") as f:
                    rows = [{k: v for k, v in row.items() if "seconds" not in k and "per_second" not in k
                             and "time" not in k} for row in csv.DictReader(f)]
            out[f"train/{algo}/{circuit}"] = hashlib.sha256(json.dumps(rows, sort_keys=True).encode()).hexdigest()
            print(f"train {algo} {circuit}", file=sys.stderr, flush=True)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path)
    parser.add_argument("--compare", nargs=2, type=Path)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--only", choices=("circuits", "training"))
    args = parser.parse_args()
    if args.compare:
        a, b = (json.loads(p.read_text()) for p in args.compare)
        differ = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
        print(json.dumps({"compared": len(a.keys() | b.keys()), "differ": differ}, indent=1))
        return 1 if differ else 0
    torch.set_num_threads(1)
    digests = {} if args.only == "training" else circuit_digests(args.steps, (1, 4096))
    if args.only != "circuits":
        digests |= training_digests()
    args.out.write_text(json.dumps(digests, indent=1, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
