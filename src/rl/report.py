"""`ncap-report STUDY`: a sweep's results as a page, STUDY/report.md and STUDY/report.html, with its plots.

Read from STUDY/summary.csv and the run directories (nothing is re-run): learning curves per group
with seed bands (one figure per value of `--split`, by default the algorithm), the test score of the
untrained and the trained policy per group (the mean and each seed), the paired effect of each axis, the
transfer heatmap when the sweep evaluated one, and the table of groups; the numbers are `rl.study`'s.
"""

from __future__ import annotations

import argparse
import html
import re
import statistics
import sys
import textwrap
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import matplotlib
import numpy as np

from ncap_graph.language.source import load_plain
from ncap_graph.plumbing import Location, atomic_write_bytes, did_you_mean, run_cli

from .errors import ConfigError
from .plot import PALETTE, plot_groups, png_bytes
from .study import Study, effects, group_table, numbers, transfer_table

__all__ = ["report", "score_chart"]


# -------------------------------------------------------------------------------------------------- figures


def score_chart(study: Study) -> bytes:
    """Horizontal bars per group: the untrained and the final test score, their mean over seeds and every seed.

    With a few seeds a t-interval is wider than the score's range (at 3 seeds it is 2.5 standard deviations each
    side), so the chart shows each seed's score as a dot over its bar: what the data is, not an extrapolation.

    Args:
        study: The study (its finished runs).

    Returns:
        The PNG file's bytes.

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
        >>> from rl.report import score_chart
        >>> from rl.study import Study
        >>> score_chart(Study.read(study))[1:4]
        b'PNG'
        >>> folder.cleanup()
    """
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = study.groups(study.done)
    fig, ax = plt.subplots(figsize=(7, 1.2 + 0.45 * len(groups)), dpi=110)
    y = np.arange(len(groups))
    for offset, column, name, colour in ((-0.2, "score_at_0", "untrained (step 0)", PALETTE[4]),
                                         (0.2, "final_score", "final", PALETTE[0])):
        seeds = [numbers(rows, column) for rows in groups.values()]
        ax.barh(y + offset, [statistics.fmean(v) if v else np.nan for v in seeds], height=0.38, color=colour,
                alpha=0.55, label=f"{name}: mean")
        points = np.array([(value, row + offset) for row, values in enumerate(seeds) for value in values])
        if len(points):
            ax.scatter(points[:, 0], points[:, 1], s=9, color=colour, edgecolors="black", linewidths=0.4, zorder=3)
    ax.set_yticks(y, [textwrap.fill(label, 34) for label in groups], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("test score: bars the mean over seeds, dots each seed")
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, frameon=False)
    fig.tight_layout()
    return png_bytes(fig)


# ------------------------------------------------------------------------------------------------ the page


Block = tuple  # ("h", text) | ("p", text) | ("img", file, caption) | ("table", rows)


def _markdown(blocks: Sequence[Block], title: str) -> str:
    lines = [f"# {title}", ""]
    for block in blocks:
        if block[0] == "h":
            lines += [f"## {block[1]}", ""]
        elif block[0] == "p":
            lines += [block[1], ""]
        elif block[0] == "img":
            lines += [f"![{block[2]}]({block[1]})", ""]
        elif block[1]:
            header = list(block[1][0])
            lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
            lines += ["| " + " | ".join(str(row[h]).replace("|", "\\|") for h in header) + " |" for row in block[1]]
            lines.append("")
    return "\n".join(lines)


def _html(blocks: Sequence[Block], title: str) -> str:
    e = html.escape
    body = [f"<h1>{e(title)}</h1>"]
    for block in blocks:
        if block[0] == "h":
            body.append(f"<h2>{e(block[1])}</h2>")
        elif block[0] == "p":
            body.append(f"<p>{e(block[1])}</p>")
        elif block[0] == "img":
            body.append(f'<figure><img src="{e(block[1])}" alt="{e(block[2])}"><figcaption>{e(block[2])}</figcaption></figure>')
        elif block[1]:
            header = list(block[1][0])
            head = "".join(f"<th>{e(h)}</th>" for h in header)
            rows = "".join("<tr>" + "".join(f"<td>{e(str(row[h]))}</td>" for h in header) + "</tr>" for row in block[1])
            body.append(f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>")
    style = ("body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}"
             "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left}"
             "img{max-width:100%}figcaption{font-size:85%;color:#555}")
    return (f"<!doctype html>\n<html><head><meta charset='utf-8'><title>{e(title)}</title><style>{style}</style></head>"
            f"<body>\n" + "\n".join(body) + "\n</body></html>\n")


def _file_name(value: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", value).strip("-") or "all"


def report(study_dir: str | Path, split: str | None = "algo") -> list[Path]:
    """Write the study's figures and its page.

    Args:
        study_dir: A study directory made by `ncap-sweep`.
        split: One curve figure and effect table per value of this axis; None: one of each ('algo' splits only where
            the sweep varies the algorithm).

    Returns:
        The paths written.

    Raises:
        ConfigError: Not a study, no such axis, or no run finished yet.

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
        >>> from rl.report import report
        >>> [path.name for path in report(study)]
        ['curves.png', 'scores.png', 'report.md', 'report.html']
        >>> print((study / "report.md").read_text()[:200])
        # Study: demo
        <BLANKLINE>
        4 runs (4 done), 2000 environment steps each, seeds per group: 2.
        <BLANKLINE>
        ## Learning curves
        <BLANKLINE>
        ![test score vs environment steps: mean ± s.e. over seeds](curves.png)
        ...
        >>> folder.cleanup()
    """
    study = Study.read(study_dir)
    if split is not None and split not in study.axes:
        if split != "algo":
            raise ConfigError(Location(str(study.path / "summary.csv"), None, split), f"no axis column '{split}'",
                               did_you_mean(split, study.axes))
        split = None  # the default: split by algorithm only where the sweep varies it
    done = study.done
    if not done:
        raise ConfigError(Location(str(study.path)), "no finished run to report yet", "let ncap-sweep finish some runs")
    sweep_file = study.path / "sweep.yaml"
    sweep = load_plain(sweep_file.read_text()) if sweep_file.exists() else {}
    written, blocks = [], []
    counts = ", ".join(f"{n} {status}" for status, n in Counter(r["status"] for r in study.rows).items())
    steps = "/".join(dict.fromkeys(r["steps"] for r in done))
    seeds = len({r["seed"] for r in study.rows})
    if sweep.get("description"):
        blocks.append(("p", str(sweep["description"]).strip()))
    blocks.append(("p", f"{len(study.rows)} runs ({counts}), {steps} environment steps each, seeds per group: {seeds}."))

    blocks += _curves_and_scores(study, split, written)

    effect_rows = effects(study, split)
    if effect_rows:
        blocks.append(("h", "Effects"))
        blocks.append(("p", "Paired over seeds: each run against the run that differs only in this axis (mean ± 95% CI); "
                            "the gain is what training added to the untrained policy's score."))
        blocks.append(("table", effect_rows))

    if (study.path / "transfer.png").exists() and (study.path / "transfer.csv").exists():
        blocks.append(("h", "Transfer"))
        blocks.append(("img", "transfer.png", "trained policies scored on other bodies and media (transfer.csv)"))
        blocks.append(("p", "Mean over seeds of each cell's episode mean; n/t: not transferable."))
        blocks.append(("table", transfer_table(study)))

    failed = [r for r in study.rows if r["status"] == "failed"]
    if failed:
        blocks.append(("h", "Failed runs"))
        blocks.append(("table", [{"run": f"runs/{r['run']}", "group": r["group"], "seed": r["seed"], "error": r["error"]}
                                 for r in failed]))
    title = f"Study: {sweep.get('name') or study.path.name}"
    for name, text in (("report.md", _markdown(blocks, title)), ("report.html", _html(blocks, title))):
        atomic_write_bytes(study.path / name, text.encode())
        written.append(study.path / name)
    return written


def _curves_and_scores(study: Study, split: str | None, written: list[Path]) -> list[tuple]:
    """The learning-curve figures (one per value of `split`) and the score chart and table; figures join `written`."""
    done, blocks = study.done, [("h", "Learning curves")]
    parts = dict.fromkeys(r[split] for r in done) if split else [None]
    for part in parts:
        members = [r for r in done if split is None or r[split] == part]
        groups = {label: [study.run(r) for r in rows] for label, rows in study.groups(members).items()}
        path = study.path / (f"curves-{_file_name(part)}.png" if part else "curves.png")
        atomic_write_bytes(path, plot_groups(groups))
        written.append(path)
        caption = f"test score vs environment steps{f', {split} = {part}' if part else ''}: mean ± s.e. over seeds"
        blocks.append(("img", path.name, caption))

    blocks.append(("h", "Scores"))
    path = study.path / "scores.png"
    atomic_write_bytes(path, score_chart(study))
    written.append(path)
    blocks.append(("img", path.name, "test score of the untrained policy (step 0) and the final one: mean and each seed"))
    budgets = ", ".join(c.removeprefix("score_at_") for c in study.budgets)
    blocks.append(("p", f"Test score: the mean over each run's test episodes; at N steps: the last test within N steps "
                        f"(budgets {budgets}); AUC: the area under the score curve from step 0, divided by the steps; "
                        f"steps to {study.threshold.removeprefix('steps_to_')}: median over the runs that reached it. "
                        "± is the half-width of the 95% t-interval over seeds."))
    blocks.append(("table", group_table(study)))
    return blocks


def report_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-report`: a study's plots and tables; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-report", description="Plots and tables of a study made by ncap-sweep.")
    parser.add_argument("study", help="study directory (made by ncap-sweep)")
    parser.add_argument("--split", default="algo", help="one curve figure and effect table per value of this axis "
                        "(default algo, where the sweep varies it; 'none' for one figure)")
    args = parser.parse_args(argv)
    for path in report(args.study, None if args.split == "none" else args.split):
        print(f"wrote {path}", file=sys.stderr)
    return 0


def ncap_report() -> None:
    """The `ncap-report` command."""
    sys.exit(run_cli(report_main))
