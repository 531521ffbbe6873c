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
from ..run import Run
from .backends import read_result, run_directory
from .file import Sweep

TIMING = ("train_seconds", "wall_seconds", "steps_per_second")  # the columns that differ between two identical runs

__all__ = ["TIMING", "evaluate_transfer", "read_summary", "run_metrics", "summary_columns", "summary_rows", "write_summary"]


def summary_columns(sweep: Sweep) -> list[str]:
    """summary.csv's columns for `sweep`.

    Args:
        sweep: The sweep.

    Returns:
        run, group, the axis columns, seed, status, the scores (at 0, at each budget, final, best), auc, the steps to the
        threshold, steps, parameters, the `TIMING` columns and error.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]},
        ...                                     "summary": {"budgets": [500], "threshold": 900}}))
        >>> sweep, study = load_sweep(path), pathlib.Path(folder.name) / "study"
        >>> from rl.sweep.results import summary_columns
        >>> summary_columns(sweep)
        ['run', 'group', 'compile.init', 'seed', 'status', 'score_at_0', 'score_at_500', 'final_score', 'best_score', 'auc',
         'steps_to_900', 'steps', 'parameters', 'train_seconds', 'wall_seconds', 'steps_per_second', 'error']
        >>> folder.cleanup()
    """
    budgets = [f"score_at_{b}" for b in sweep.budgets]
    return ["run", "group", *sweep.columns, "seed", "status", "score_at_0", *budgets, "final_score", "best_score", "auc",
            f"steps_to_{sweep.threshold:g}", "steps", "parameters", *TIMING, "error"]


def run_metrics(run: Run, result: Mapping[str, Any], budgets: Sequence[int], threshold: float) -> dict[str, Any]:
    """A finished run's figures.

    The test score at step 0 (untrained) and at each budget (the last test within it), the final and best scores, the area under
    the score curve over the steps trained divided by those steps (the mean test score during training), and the steps until the
    test score first reached `threshold`.

    Args:
        run: The run directory (its log.csv).
        result: Its result.json ('initial_score', 'parameters').
        budgets: The steps to report the score at (those beyond the run's last step are left out).
        threshold: The test score whose first reach is reported.

    Returns:
        Column -> value, floats rounded to 2 places; the steps to the threshold are '' if never reached.

    Examples:
        >>> import tempfile
        >>> from rl.sweep.results import run_metrics
        >>> from rl.run import Run
        >>> folder = tempfile.TemporaryDirectory()
        >>> run = Run(folder.name)
        >>> run.write_log([{"train/steps": steps, "train/seconds": steps / 100, "test/episode_score/mean": score}
        ...                for steps, score in ((500, 400.0), (1000, 950.0))])
        >>> run_metrics(run, {"initial_score": 100.0, "parameters": 4}, budgets=[500], threshold=900)
        {'score_at_0': 100.0, 'score_at_500': 400.0, 'final_score': 950.0, 'best_score': 950.0, 'auc': 462.5,
         'steps_to_900': 1000, 'steps': 1000, 'parameters': 4, 'train_seconds': 10.0, 'steps_per_second': 100.0}
        >>> folder.cleanup()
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
    """One row per run of the sweep, finished or not (status: done, failed, partial or pending).

    Args:
        sweep: The sweep.
        study: Its study directory.

    Returns:
        One row per planned run, in the sweep's order: a finished run's with its `run_metrics`.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]},
        ...                                     "summary": {"budgets": [500], "threshold": 900}}))
        >>> sweep, study = load_sweep(path), pathlib.Path(folder.name) / "study"
        >>> from rl.sweep.results import summary_rows
        >>> [(row["group"], row["seed"], row["status"]) for row in summary_rows(sweep, study)]  # nothing has run
        [('constant', 0, 'pending'), ('uniform', 0, 'pending')]
        >>> folder.cleanup()
    """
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
    """Write the study's summary.csv, one row per planned run, atomically.

    Args:
        sweep: The sweep.
        study: Its study directory (it must exist).

    Returns:
        The path of summary.csv.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]},
        ...                                     "summary": {"budgets": [500], "threshold": 900}}))
        >>> sweep, study = load_sweep(path), pathlib.Path(folder.name) / "study"
        >>> from rl.sweep.results import write_summary
        >>> study.mkdir()
        >>> print(write_summary(sweep, study).read_text())
        run,group,compile.init,seed,status,score_at_0,score_at_500,final_score,best_score,auc,steps_to_900,steps,parameters,...
        ...,constant,constant,0,pending,,,,,,,,,,,,
        ...,uniform,uniform,0,pending,,,,,,,,,,,,
        >>> folder.cleanup()
    """
    text = StringIO()
    writer = csv.DictWriter(text, fieldnames=summary_columns(sweep), lineterminator="\n")
    writer.writeheader()
    writer.writerows(summary_rows(sweep, study))
    path = study / "summary.csv"
    atomic_write_bytes(path, text.getvalue().encode())
    return path


def read_summary(study: str | Path) -> list[dict[str, str]]:
    """summary.csv's rows; a located `ConfigError` if `study` is not a study directory.

    Args:
        study: A study directory made by `ncap-sweep`.

    Returns:
        One mapping per run, column -> text.

    Raises:
        ConfigError: There is no summary.csv.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]},
        ...                                     "summary": {"budgets": [500], "threshold": 900}}))
        >>> sweep, study = load_sweep(path), pathlib.Path(folder.name) / "study"
        >>> from rl.sweep.results import read_summary, write_summary
        >>> read_summary(study)
        Traceback (most recent call last):
        rl.errors.ConfigError: .../study: not a study directory (summary.csv is missing) (run ncap-sweep first)
        >>> study.mkdir()
        >>> _ = write_summary(sweep, study)
        >>> [(row["group"], row["status"], row["final_score"]) for row in read_summary(study)]
        [('constant', 'pending', ''), ('uniform', 'pending', '')]
        >>> folder.cleanup()
    """
    path = Path(study) / "summary.csv"
    if not path.exists():
        raise ConfigError(Location(str(study)), "not a study directory (summary.csv is missing)", "run ncap-sweep first")
    with path.open() as f:
        return list(csv.DictReader(f))


def evaluate_transfer(sweep: Sweep, study: Path, workers: int) -> tuple[Path, Path] | None:
    """Score every finished run across the sweep's bodies and media: STUDY/transfer.csv and transfer.png.

    Each run is labelled by its group and seed (see `rl.transfer.transfer_rows`).

    Args:
        sweep: A sweep with an `evaluate:` section.
        study: Its study directory.
        workers: Processes scoring the cells; 0: in this process.

    Returns:
        The paths of transfer.csv and transfer.png; None where no run has finished or the sweep evaluates nothing.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.backends import execute_run, run_directory
        >>> from rl.sweep.file import load_sweep
        >>> from rl.sweep.results import evaluate_transfer
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "tiny.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "tiny", "base": {
        ...     "circuit": "swimmer", "env": {"links": 4, "time_limit": 0.3}, "steps": 40, "epoch_steps": 40,
        ...     "test_episodes": 1, "algo_config": {"population": 4, "episodes": 1}},
        ...     "evaluate": {"links": [4, 6], "viscosity": [0.0], "episodes": 1}}))
        >>> sweep, study = load_sweep(path), pathlib.Path(folder.name) / "study"
        >>> evaluate_transfer(sweep, study, workers=0) is None  # no run has finished
        True
        >>> [run] = sweep.runs
        >>> execute_run(run.config.to_dict(), str(run_directory(study, run)))
        'done'
        >>> table, picture = evaluate_transfer(sweep, study, workers=0)
        >>> import csv
        >>> rows = csv.DictReader(table.read_text().splitlines())
        >>> [(row["label"], row["links"], round(float(row["score_mean"]), 2)) for row in rows]
        [('cmaes, seed 0', '4', 1.05), ('cmaes, seed 0', '6', 0.26)]
        >>> folder.cleanup()
    """
    from ..transfer import transfer_rows, write_transfer

    finished = [r for r in sweep.runs if read_result(run_directory(study, r)).get("status") == "done"]
    if not finished or sweep.evaluate is None:
        return None
    labels = {str(run_directory(study, r)): f"{r.label}, seed {r.config.seed}" for r in finished}
    options = sweep.evaluate
    rows = transfer_rows(list(labels), options["links"], options["viscosity"], episodes=options["episodes"],
                         workers=workers, densities=options["density"])
    return write_transfer([{**row, "label": labels[row["run"]]} for row in rows], study)
