"""A study's results: `STUDY/summary.csv`, one row per run with its figures, and the transfer evaluation."""

from __future__ import annotations

import csv
from collections.abc import Mapping, Sequence
from io import StringIO
from pathlib import Path
from typing import Any

import numpy as np

from ncap_graph.plumbing import Location, atomic_write_bytes

from ..errors import ConfigError
from ..trainer import Run
from .backends import read_result, run_directory
from .file import Sweep

TIMING = ("train_seconds", "wall_seconds", "steps_per_second")  # the columns that differ between two identical runs


def summary_columns(sweep: Sweep) -> list[str]:
    """summary.csv's columns for `sweep`."""
    budgets = [f"score_at_{b}" for b in sweep.budgets]
    return ["run", "group", *sweep.columns, "seed", "status", "score_at_0", *budgets, "final_score", "best_score", "auc",
            f"steps_to_{sweep.threshold:g}", "steps", "parameters", *TIMING, "error"]


def run_metrics(run: Run, result: Mapping[str, Any], budgets: Sequence[int], threshold: float) -> dict[str, Any]:
    """A finished run's figures.

    The test score at step 0 (untrained) and at each budget (the last test within it), the final and best scores, the area under
    the score curve over the steps trained divided by those steps (the mean test score during training), and the steps until the
    test score first reached `threshold`.
    """
    rows = run.read_log()
    points = [(0, float(result["initial_score"]))] + [(int(float(r["train/steps"])), float(r["test/episode_score/mean"]))
                                                      for r in rows]
    steps, scores = np.array([p[0] for p in points]), np.array([p[1] for p in points])
    reached = [s for s, score in points if score >= threshold]
    train_seconds = float(rows[-1]["train/seconds"])
    figures = {
        "score_at_0": scores[0],
        **{f"score_at_{b}": scores[steps <= b][-1] for b in budgets if b <= steps[-1]},
        "final_score": scores[-1],
        "best_score": scores.max(),
        "auc": np.trapezoid(scores, steps) / steps[-1],
        f"steps_to_{threshold:g}": reached[0] if reached else "",
        "steps": int(steps[-1]),
        "parameters": result["parameters"],
        "train_seconds": train_seconds,
        "steps_per_second": steps[-1] / train_seconds if train_seconds > 0 else "",
    }
    return {k: round(float(v), 2) if isinstance(v, float | np.floating) else v for k, v in figures.items()}


def summary_rows(sweep: Sweep, study: Path) -> list[dict[str, Any]]:
    """One row per run of the sweep, finished or not (status: done, failed, partial or pending)."""
    rows = []
    for planned in sweep.runs:
        run_dir = run_directory(study, planned)
        run, result = Run(run_dir), read_result(run_dir)
        status = result.get("status") or ("partial" if run.checkpoint_steps() else "pending")
        row: dict[str, Any] = {"run": planned.key, "group": planned.label, **planned.values, "seed": planned.config.seed,
                               "status": status, "error": result.get("error", "")}
        if status == "done":
            row.update(run_metrics(run, result, sweep.budgets, sweep.threshold))
        elif run.read_log():
            row["steps"] = int(float(run.read_log()[-1]["train/steps"]))
        if "wall_seconds" in result:
            row["wall_seconds"] = result["wall_seconds"]
        rows.append(row)
    return rows


def write_summary(sweep: Sweep, study: Path) -> Path:
    """Write the study's summary.csv, one row per planned run, atomically."""
    text = StringIO()
    writer = csv.DictWriter(text, fieldnames=summary_columns(sweep), lineterminator="\n")
    writer.writeheader()
    writer.writerows(summary_rows(sweep, study))
    path = study / "summary.csv"
    atomic_write_bytes(path, text.getvalue().encode())
    return path


def read_summary(study: str | Path) -> list[dict[str, str]]:
    """summary.csv's rows; a located `ConfigError` if `study` is not a study directory."""
    path = Path(study) / "summary.csv"
    if not path.exists():
        raise ConfigError(Location(str(study)), "not a study directory (summary.csv is missing)", "run ncap-sweep first")
    with path.open() as f:
        return list(csv.DictReader(f))


def evaluate_transfer(sweep: Sweep, study: Path, workers: int) -> tuple[Path, Path] | None:
    """Score every finished run across the sweep's bodies and media: STUDY/transfer.csv and transfer.png."""
    from ..transfer import transfer_rows, write_transfer

    finished = [r for r in sweep.runs if read_result(run_directory(study, r)).get("status") == "done"]
    if not finished or sweep.evaluate is None:
        return None
    labels = {str(run_directory(study, r)): f"{r.label}, seed {r.config.seed}" for r in finished}
    options = sweep.evaluate
    rows = transfer_rows(list(labels), options["links"], options["viscosity"], episodes=options["episodes"],
                         workers=workers, densities=options["density"])
    return write_transfer([{**row, "label": labels[row["run"]]} for row in rows], study)
