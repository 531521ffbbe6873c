"""A study's results as numbers: its summary rows grouped, seeds pooled into estimates, axes compared in pairs.

What `ncap-report` tabulates and draws (`rl.report`), read from STUDY/summary.csv and the run directories.
"""

from __future__ import annotations

import csv
import statistics
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import stats

from .run import Run
from .sweep import read_summary

Row = Mapping[str, str]
EFFECT_MEASURES = {  # what an effect is measured on; the gain is what training added to the untrained policy
    "Δ score at step 0": lambda r: float(r["score_at_0"]),
    "Δ final score": lambda r: float(r["final_score"]),
    "Δ gain (final − step 0)": lambda r: float(r["final_score"]) - float(r["score_at_0"]),
    "Δ AUC": lambda r: float(r["auc"]),
}

__all__ = ["EFFECT_MEASURES", "Estimate", "Study", "effects", "group_table", "transfer_table"]


@dataclass(frozen=True)
class Estimate:
    """A mean over seeds with the half-width of its 95% t-interval (0 for a single seed).

    Attributes:
        mean: The mean.
        half_width: The half-width of its 95% t-interval; 0 for a single value.
        n: The values.

    Examples:
        >>> from rl.study import Estimate
        >>> estimate = Estimate.of([900.0, 950.0])
        >>> estimate.n, round(estimate.half_width, 1), estimate.text()
        (2, 317.7, '925.0 ± 317.7')
        >>> Estimate.of([-300.0]).text(signed=True), Estimate.of([]).text()
        ('-300.0', '')
    """

    mean: float
    half_width: float
    n: int

    @classmethod
    def of(cls, values: Sequence[float]) -> Estimate:
        """The estimate of `values` (NaN and n = 0 for none).

        Args:
            values: One value per seed.

        Returns:
            Their mean, its interval's half-width and their count.
        """
        n = len(values)
        if n == 0:
            return cls(float("nan"), 0.0, 0)
        spread = stats.t.ppf(0.975, n - 1) * statistics.stdev(values) / np.sqrt(n) if n > 1 else 0.0
        return cls(statistics.fmean(values), float(spread), n)

    def text(self, signed: bool = False) -> str:
        """'mean ± half-width' (the mean alone for one seed; '' for none), signed if asked.

        Args:
            signed: Write the mean's sign, + too (for a difference).

        Returns:
            The text, one decimal each.
        """
        if self.n == 0:
            return ""
        mean = f"{self.mean:+.1f}" if signed else f"{self.mean:.1f}"
        return f"{mean} ± {self.half_width:.1f}" if self.n > 1 else mean


def numbers(rows: Sequence[Row], column: str) -> list[float]:
    """The column's values in the rows that have one, as floats (a run that never reached a threshold has none)."""
    return [float(r[column]) for r in rows if r.get(column, "") != ""]


@dataclass(frozen=True)
class Study:
    """A study's summary rows and what their columns mean.

    Attributes:
        path: The study directory.
        rows: summary.csv's rows.
        axes: The axis columns: those between 'group' and 'seed'.
        budgets: The score_at_N columns (N > 0).
        threshold: The steps_to_T column.

    Examples:
        A study as `ncap-sweep` leaves it, written by hand (two inits × two seeds, each run's log and result):

        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep import load_sweep, run_directory, write_summary
        >>> from rl.sweep.backends import write_result
        >>> from rl.run import Run
        >>> folder = tempfile.TemporaryDirectory()
        >>> study = pathlib.Path(folder.name)
        >>> _ = (study / "sweep.yaml").write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 2000},
        ...     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2, "summary": {"budgets": [1000], "threshold": 900}}))
        >>> sweep = load_sweep(study / "sweep.yaml")
        >>> for planned in sweep.runs:
        ...     run = Run(run_directory(study, planned))
        ...     run.path.mkdir(parents=True)
        ...     seed = planned.config.seed
        ...     final = 600.0 + 100 * seed if planned.config.compile["init"] == "uniform" else 900.0 + 50 * seed
        ...     run.write_log([{"train/steps": steps, "train/seconds": steps / 100,
        ...                     "test/episode_score/mean": final * steps / 2000} for steps in (1000, 2000)])
        ...     write_result(run.path, {"status": "done", "initial_score": 100.0 + 10 * seed, "parameters": 4})
        >>> _ = write_summary(sweep, study)
        >>> from rl.study import Study
        >>> demo = Study.read(study)
        >>> demo.axes, demo.budgets, demo.threshold, len(demo.done)
        (['compile.init'], ['score_at_1000'], 'steps_to_900', 4)
        >>> {group: [row["final_score"] for row in rows] for group, rows in demo.groups().items()}
        {'constant': ['900.0', '950.0'], 'uniform': ['600.0', '700.0']}
        >>> demo.run(demo.rows[0]).path == run_directory(study, sweep.runs[0])
        True
        >>> folder.cleanup()
    """

    path: Path
    rows: list[dict[str, str]]
    axes: list[str]  # the axis columns: between 'group' and 'seed'
    budgets: list[str]  # score_at_N columns (N > 0)
    threshold: str  # the steps_to_T column

    @classmethod
    def read(cls, path: str | Path) -> Study:
        """The study in directory `path`, from its summary.csv.

        Args:
            path: A study directory made by `ncap-sweep`.

        Returns:
            The study.

        Raises:
            ConfigError: There is no summary.csv.
        """
        rows = read_summary(path)
        with (Path(path) / "summary.csv").open() as f:
            header = next(csv.reader(f))
        axes = header[header.index("group") + 1 : header.index("seed")]
        budgets = [c for c in header if c.startswith("score_at_") and c != "score_at_0"]
        return cls(Path(path), rows, axes, budgets, next(c for c in header if c.startswith("steps_to_")))

    @property
    def done(self) -> list[dict[str, str]]:
        """The rows of the runs that finished."""
        return [r for r in self.rows if r["status"] == "done"]

    def groups(self, rows: Sequence[Row] | None = None) -> dict[str, list[Row]]:
        """Rows by group, in the sweep's order.

        Args:
            rows: The rows to group; None: all of the study's.

        Returns:
            Group label -> its rows.
        """
        out: dict[str, list[Row]] = {}
        for row in self.rows if rows is None else rows:
            out.setdefault(row["group"], []).append(row)
        return out

    def run(self, row: Row) -> Run:
        """The run directory of a row.

        Args:
            row: A row of summary.csv.

        Returns:
            Its run, `STUDY/runs/RUN`.
        """
        return Run(self.path / "runs" / row["run"])


def effects(study: Study, split: str | None) -> list[dict[str, str]]:
    """The paired effect of each axis.

    For every run at another level than the axis's first, the difference to the run with the first level and everything else equal
    (case, other axes, seed); mean ± 95% CI per level.

    Args:
        study: The study.
        split: An axis to report per value of (each value its own rows), or None.

    Returns:
        One row per axis and level (and `split` value): the change, the pairs and each `EFFECT_MEASURES` difference.

    Examples:
        A study as `ncap-sweep` leaves it, written by hand (two inits × two seeds, each run's log and result):

        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep import load_sweep, run_directory, write_summary
        >>> from rl.sweep.backends import write_result
        >>> from rl.run import Run
        >>> folder = tempfile.TemporaryDirectory()
        >>> study = pathlib.Path(folder.name)
        >>> _ = (study / "sweep.yaml").write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 2000},
        ...     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2, "summary": {"budgets": [1000], "threshold": 900}}))
        >>> sweep = load_sweep(study / "sweep.yaml")
        >>> for planned in sweep.runs:
        ...     run = Run(run_directory(study, planned))
        ...     run.path.mkdir(parents=True)
        ...     seed = planned.config.seed
        ...     final = 600.0 + 100 * seed if planned.config.compile["init"] == "uniform" else 900.0 + 50 * seed
        ...     run.write_log([{"train/steps": steps, "train/seconds": steps / 100,
        ...                     "test/episode_score/mean": final * steps / 2000} for steps in (1000, 2000)])
        ...     write_result(run.path, {"status": "done", "initial_score": 100.0 + 10 * seed, "parameters": 4})
        >>> _ = write_summary(sweep, study)
        >>> from rl.study import Study, effects
        >>> [effect] = effects(Study.read(study), split=None)
        >>> effect["change"], effect["pairs"], effect["Δ final score"], effect["Δ score at step 0"]
        ('constant → uniform', '2', '-275.0 ± 317.7', '+0.0 ± 0.0')
        >>> folder.cleanup()
    """
    rows, table = study.done, []
    for axis in (a for a in study.axes if a not in ("case", split)):
        levels = list(dict.fromkeys(r[axis] for r in rows if r[axis] != ""))
        if len(levels) < 2:
            continue
        others = [a for a in study.axes if a != axis]
        partner = {(*(r[a] for a in others), r["seed"]): r for r in rows if r[axis] == levels[0]}
        for level in levels[1:]:
            pairs = [(r, partner[key]) for r in rows if r[axis] == level
                     and (key := (*(r[a] for a in others), r["seed"])) in partner]
            for part in dict.fromkeys(r[split] for r, _ in pairs) if split else [None]:
                chosen = [(r, p) for r, p in pairs if split is None or r[split] == part]
                difference = {name: Estimate.of([measure(r) - measure(p) for r, p in chosen]).text(signed=True)
                              for name, measure in EFFECT_MEASURES.items()}
                table.append({**({split: part} if split else {}), "axis": axis, "change": f"{levels[0]} → {level}",
                              "pairs": str(len(chosen)), **difference})
    return table


def group_table(study: Study) -> list[dict[str, str]]:
    """One row per group: runs done, parameters, scores at each budget with 95% intervals, AUC, steps to threshold.

    Args:
        study: The study.

    Returns:
        One row per group, in the sweep's order, its values as text (the report's table).

    Examples:
        A study as `ncap-sweep` leaves it, written by hand (two inits × two seeds, each run's log and result):

        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep import load_sweep, run_directory, write_summary
        >>> from rl.sweep.backends import write_result
        >>> from rl.run import Run
        >>> folder = tempfile.TemporaryDirectory()
        >>> study = pathlib.Path(folder.name)
        >>> _ = (study / "sweep.yaml").write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 2000},
        ...     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2, "summary": {"budgets": [1000], "threshold": 900}}))
        >>> sweep = load_sweep(study / "sweep.yaml")
        >>> for planned in sweep.runs:
        ...     run = Run(run_directory(study, planned))
        ...     run.path.mkdir(parents=True)
        ...     seed = planned.config.seed
        ...     final = 600.0 + 100 * seed if planned.config.compile["init"] == "uniform" else 900.0 + 50 * seed
        ...     run.write_log([{"train/steps": steps, "train/seconds": steps / 100,
        ...                     "test/episode_score/mean": final * steps / 2000} for steps in (1000, 2000)])
        ...     write_result(run.path, {"status": "done", "initial_score": 100.0 + 10 * seed, "parameters": 4})
        >>> _ = write_summary(sweep, study)
        >>> from rl.study import Study, group_table
        >>> for row in group_table(Study.read(study)):
        ...     print(row["group"], row["runs"], row["final score"], row["steps to 900"])
        constant 2/2 925.0 ± 317.7 2000 (2/2)
        uniform 2/2 650.0 ± 635.3 – (0/2)
        >>> folder.cleanup()
    """
    table = []
    for label, members in study.groups().items():
        done = [r for r in members if r["status"] == "done"]
        reached = numbers(done, study.threshold)
        table.append({
            "group": label,
            "runs": f"{len(done)}/{len(members)}",
            "parameters": "/".join(dict.fromkeys(r["parameters"] for r in done)),
            "score at step 0": Estimate.of(numbers(done, "score_at_0")).text(),
            **{f"at {c.removeprefix('score_at_')} steps": Estimate.of(numbers(done, c)).text() for c in study.budgets},
            "final score": Estimate.of(numbers(done, "final_score")).text(),
            "AUC": Estimate.of(numbers(done, "auc")).text(),
            f"steps to {study.threshold.removeprefix('steps_to_')}":
                f"{statistics.median(reached):.0f} ({len(reached)}/{len(done)})" if reached else f"– (0/{len(done)})",
            "steps/s": f"{statistics.fmean(numbers(done, 'steps_per_second')):.0f}" if done else "",
        })
    return table


def _medium(cell: Row) -> str:
    return cell["viscosity"] if not cell["density"] else f"{cell['viscosity']}/{cell['density']}"


def transfer_table(study: Study) -> list[dict[str, str]]:
    """transfer.csv averaged over each group's seeds: one row per group and body, one column per medium.

    Args:
        study: The study; it has a transfer.csv (`ncap-sweep` with `evaluate:`).

    Returns:
        One row per group and body: 'viscosity V' (or 'viscosity V/D' with densities) -> 'mean ± half-width', or 'n/t'.

    Examples:
        A study as `ncap-sweep` leaves it, written by hand (two inits × two seeds, each run's log and result):

        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep import load_sweep, run_directory, write_summary
        >>> from rl.sweep.backends import write_result
        >>> from rl.run import Run
        >>> folder = tempfile.TemporaryDirectory()
        >>> study = pathlib.Path(folder.name)
        >>> _ = (study / "sweep.yaml").write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 2000},
        ...     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2, "summary": {"budgets": [1000], "threshold": 900}}))
        >>> sweep = load_sweep(study / "sweep.yaml")
        >>> for planned in sweep.runs:
        ...     run = Run(run_directory(study, planned))
        ...     run.path.mkdir(parents=True)
        ...     seed = planned.config.seed
        ...     final = 600.0 + 100 * seed if planned.config.compile["init"] == "uniform" else 900.0 + 50 * seed
        ...     run.write_log([{"train/steps": steps, "train/seconds": steps / 100,
        ...                     "test/episode_score/mean": final * steps / 2000} for steps in (1000, 2000)])
        ...     write_result(run.path, {"status": "done", "initial_score": 100.0 + 10 * seed, "parameters": 4})
        >>> _ = write_summary(sweep, study)
        >>> from rl.transfer import write_transfer
        >>> cells = [{"run": str(run_directory(study, planned)), "label": planned.label, "links": links, "viscosity": 0.0,
        ...           "density": None, "episodes": 5, "score_mean": score, "score_std": 0.0, "score_min": score,
        ...           "score_max": score, "transferable": True, "reason": ""}
        ...          for planned in sweep.runs for links in (4, 6)
        ...          for score in [800.0 + 10 * planned.config.seed - 100 * (links - 4)]]
        >>> _ = write_transfer(cells, study)
        >>> from rl.study import Study, transfer_table
        >>> transfer_table(Study.read(study))[:2]
        [{'group': 'constant', 'links': '4', 'viscosity 0.0': '805.0 ± 63.5'},
         {'group': 'constant', 'links': '6', 'viscosity 0.0': '605.0 ± 63.5'}]
        >>> folder.cleanup()
    """
    with (study.path / "transfer.csv").open() as f:
        cells = list(csv.DictReader(f))
    group_of = {r["run"]: r["group"] for r in study.rows}
    media = list(dict.fromkeys(_medium(c) for c in cells))
    scores: dict[tuple[str, str], dict[str, list[float]]] = {}
    for cell in cells:
        entry = scores.setdefault((group_of.get(Path(cell["run"]).name, cell["label"]), cell["links"]), {})
        entry.setdefault(_medium(cell), []).extend([float(cell["score_mean"])] if cell["score_mean"] else [])
    return [{"group": group, "links": links,
             **{f"viscosity {m}": Estimate.of(entry.get(m, [])).text() or "n/t" for m in media}}
            for (group, links), entry in scores.items()]
