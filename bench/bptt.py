"""Gradient training of the whole connectome: its unrolled backward, CSR against dense, and PPO's rate, in one run.

`unroll`: one PPO update's chunk through time (PPO's defaults: `bptt` 32 control steps, 128 sequences: a 4,096-step
segment of 16 environments), forward and backward, the whole connectome's layers and gap junctions as CSR
(`compiler/sparse.py`, what gradient training compiles) against dense masked matrices (what it compiled before),
best of `--repeats`. `ppo`: PPO's environment steps per second with its defaults (2 cores: environment workers and
the critic's process), over `--segments` segments after one untimed, on the NCAP swimmer and the whole connectome, and on
the whole connectome with the settings PPO suggests for a stateful actor of its size (fewer epochs, a larger step; the
KL stop then ends most updates early, so the rate depends on how far the policy moves: a figure of this run, not a law).

    python bench/bptt.py [--repeats 3] [--segments 2]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import torch

from ncap_graph import compile_circuit
from rl.algos.ppo import LARGE_STATE_EPOCHS, LARGE_STATE_LR
from rl.trainer import RunConfig, build

ROOT = Path(__file__).resolve().parent.parent
WHOLE = ROOT / "connectomes" / "celegans_cook2019.yaml"
RECIPE = {"actor_epochs": LARGE_STATE_EPOCHS, "actor_lr": LARGE_STATE_LR}  # what PPO suggests at this size (docs/whole-worm.md)


def unroll_seconds(execution: str, repeats: int, steps: int = 32, batch: int = 128) -> float:
    """Seconds of one chunk's forward and backward (best of `repeats`), the layers compiled as `execution`."""
    module = compile_circuit(WHOLE, joints=5, execution=execution).module
    x0 = module.encode(torch.rand(batch, 5) * 2 - 1, torch.zeros(batch, 1))
    best = float("inf")
    for _ in range(repeats + 1):  # the first is a warm-up
        start = time.perf_counter()
        with module.shared_weights():
            state, loss = module.initial_state(batch), 0
            for _ in range(steps):
                y, state = module.step(x0, state)
                loss = loss + y.square().sum()
        loss.backward()
        module.theta.grad = None
        best = min(best, time.perf_counter() - start)
    return best


def ppo_rate(circuit: Path, segments: int, settings: dict | None = None) -> float:
    """PPO's environment steps per second on `circuit` (6 links, its defaults but `settings`), after one untimed segment."""
    algo, _ = build(RunConfig(circuit=str(circuit), algo="ppo", env={"links": 6}, algo_config=settings or {}))
    per_segment = algo.steps_per_round
    algo.train(per_segment)
    start, before = time.perf_counter(), algo.env_steps
    algo.train(segments * per_segment)
    rate = (algo.env_steps - before) / (time.perf_counter() - start)
    algo.close()
    return rate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--segments", type=int, default=2)
    args = parser.parse_args()
    torch.set_num_threads(1)
    csr, dense = unroll_seconds("auto", args.repeats), unroll_seconds("dense", args.repeats)
    out: dict = {"machine": platform.processor() or platform.machine(),
                 "unroll": {"csr_seconds": round(csr, 4), "dense_seconds": round(dense, 4),
                            "speedup": round(dense / csr, 2)},
                 "ppo": {name: {"steps_per_second": round(ppo_rate(path, args.segments, settings), 1)}
                         for name, path, settings in (("ncap_swimmer", ROOT / "connectomes" / "swimmer.yaml", None),
                                                      ("whole_cook2019", WHOLE, None),
                                                      ("whole_cook2019_recipe", WHOLE, RECIPE))}}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
