"""The `ncap-sweep` command: check a sweep file and list its runs (--dry-run), or run it here or on Ray."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from ncap_graph.plumbing import run_cli

from .backends import Backend, LocalBackend, RayBackend, read_result, run_directory
from .file import load_sweep
from .results import evaluate_transfer
from .runner import run_sweep


def sweep_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-sweep`: run a sweep of training runs into a study directory; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-sweep", description="Run a sweep of training runs into a study directory.")
    parser.add_argument("sweep", help="sweep YAML (e.g. sweeps/ablations.yaml)")
    parser.add_argument("--out", help="study directory (default studies/NAME)")
    parser.add_argument("--backend", choices=("local", "ray"), default="local",
                        help="run on local processes (default) or as Ray tasks (pip install .[ray])")
    parser.add_argument("--address", help="Ray cluster to join: auto or HOST:PORT (default: a local Ray for the sweep)")
    parser.add_argument("--max-parallel", type=int, help="runs at a time (default: the cores, or the cluster's CPUs)")
    parser.add_argument("--dry-run", action="store_true", help="validate and list the runs, run nothing")
    args = parser.parse_args(argv)
    if args.max_parallel is not None and args.max_parallel < 1:
        raise ValueError(f"--max-parallel must be at least 1, got {args.max_parallel}")
    if args.address and args.backend != "ray":
        raise ValueError("--address is for --backend ray")
    sweep = load_sweep(args.sweep)
    study = Path(args.out or Path("studies") / sweep.name)
    for reason in sweep.skipped:
        print(f"skipped (skip_invalid): {reason}", file=sys.stderr)
    if args.dry_run:
        for run in sweep.runs:
            status = read_result(run_directory(study, run)).get("status", "to run")
            print(f"{run_directory(study, run)}  {run.label}, seed {run.config.seed}  [{status}]")
        print(f"{len(sweep.runs)} runs", file=sys.stderr)
        return 0
    threads = max(run.config.threads for run in sweep.runs)
    if args.backend == "ray":
        backend: Backend = RayBackend(args.address, args.max_parallel, threads)
    else:
        backend = LocalBackend(args.max_parallel or max(1, (os.cpu_count() or 1) // threads))
    outcome = run_sweep(sweep, study, backend)
    if sweep.evaluate and (outcome.trained or not (study / "transfer.csv").exists()):
        paths = evaluate_transfer(sweep, study, workers=backend.capacity)
        if paths:
            print(f"wrote {paths[0]} and {paths[1]}", file=sys.stderr)
    print(f"wrote {study / 'summary.csv'} ({outcome.done} done, {outcome.failed} failed); "
          f"ncap-report {study} draws it", file=sys.stderr)
    return 1 if outcome.failed else 0


def ncap_sweep() -> None:
    """The `ncap-sweep` command."""
    sys.exit(run_cli(sweep_main))
