"""Learning curves from run directories: `ncap-plot RUN_DIR... [-o curves.png] [--x steps|seconds]`.

Runs whose configs differ only in the seed form one group, drawn as the mean with a band of ± one
standard error; a group's label is what distinguishes its config from the others.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping, Sequence
from io import BytesIO
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib
import numpy as np

from ncap_graph.plumbing import Location, atomic_write_bytes, did_you_mean, run_cli

from .errors import ConfigError
from .run import Run
from .trainer import RunConfig

if TYPE_CHECKING:
    from matplotlib.figure import Figure

# Okabe-Ito: distinguishable with the common colour-vision deficiencies.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]
LINE_STYLES = ["-", "--", ":", "-."]  # past 8 groups the colours repeat with another line style
X_COLUMNS = {"steps": "train/steps", "seconds": "train/seconds"}
SEED_KEYS = ("seed", "compile.seed")  # replicates: a sweep seeds a circuit's random init with the run's seed

__all__ = ["PALETTE", "figure", "group_runs", "plot", "plot_groups", "png_bytes"]


def _flat(config: dict, prefix: str = "") -> dict[str, str]:
    out = {}
    for key, value in config.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = str(value)
    return out


def group_runs(paths: Sequence[str | Path]) -> dict[str, list[Run]]:
    """Runs grouped by config without the seed, labelled by the settings that tell groups apart.

    Only settings all the runs have are compared (one algorithm's settings are not another's); a label is the
    algorithm's name where nothing else differs.

    Args:
        paths: Run directories.

    Returns:
        Label -> the group's runs, in order of appearance.

    Raises:
        ConfigError: A directory has no log.csv (or no readable config.yaml).

    Examples:
        Three run directories as `train` leaves them (config.yaml, log.csv), written by hand: two seeds on 4 links, one
        on 6.

        >>> import tempfile, yaml
        >>> from pathlib import Path
        >>> from rl.run import Run
        >>> from rl.trainer import RunConfig
        >>> out = tempfile.TemporaryDirectory()
        >>> def fake_run(name, **settings):
        ...     run = Run(Path(out.name) / name)
        ...     run.path.mkdir()
        ...     config = RunConfig(circuit="swimmer", **settings)
        ...     _ = run.config_path.write_text(yaml.safe_dump(config.to_dict()))
        ...     run.write_log([{"train/steps": step, "train/seconds": step / 1e3,
        ...                     "test/episode_score/mean": step / 10 + config.seed} for step in (1000, 2000)])
        ...     return run.path
        >>> runs = [fake_run("a", env={"links": 4}), fake_run("b", env={"links": 4}, seed=1), fake_run("c", env={"links": 6})]
        >>> from rl.plot import group_runs
        >>> {label: [run.path.name for run in group] for label, group in group_runs(runs).items()}
        {'links=4': ['a', 'b'], 'links=6': ['c']}
        >>> out.cleanup()
    """
    runs, configs = [], []
    for path in paths:
        run = Run(path)
        if not run.log_path.exists():
            raise ConfigError(Location(str(run.path)), "not a run directory with a log (log.csv is missing)")
        runs.append(run)
        flat = _flat(RunConfig.load(run.config_path, device="cpu").to_dict())
        configs.append({k: v for k, v in flat.items() if k not in SEED_KEYS})
    shared = set.intersection(*(set(c) for c in configs))  # settings of one algorithm are not compared with another's
    varying = sorted((k for k in shared if len({c[k] for c in configs}) > 1), key=lambda k: (k != "algo", k))
    groups: dict[str, list[Run]] = {}
    for run, config in zip(runs, configs, strict=True):
        parts = [config[k] if k in ("algo", "model") else f"{k.split('.')[-1]}={config[k]}" for k in varying]
        groups.setdefault(", ".join(parts) or config["algo"], []).append(run)
    return groups


def plot(paths: Sequence[str | Path], metric: str = "test/episode_score/mean", x: str = "steps", log_x: bool = False,
         references: Sequence[tuple[float, str]] = ()) -> bytes:
    """PNG bytes of `metric` against steps or seconds, one mean ± s.e. band per group.

    Each (value, label) of `references` a dashed horizontal line (a baseline's score, a goal).

    Args:
        paths: Run directories, grouped by `group_runs`.
        metric: A column of log.csv.
        x: 'steps' (environment steps) or 'seconds' (training time).
        log_x: A logarithmic x axis.
        references: (value, label) horizontal lines.

    Returns:
        The PNG file's bytes.

    Raises:
        ConfigError: A directory is not a run with a log, or its log has no column `metric`.

    Examples:
        Three run directories as `train` leaves them (config.yaml, log.csv), written by hand: two seeds on 4 links, one
        on 6.

        >>> import tempfile, yaml
        >>> from pathlib import Path
        >>> from rl.run import Run
        >>> from rl.trainer import RunConfig
        >>> out = tempfile.TemporaryDirectory()
        >>> def fake_run(name, **settings):
        ...     run = Run(Path(out.name) / name)
        ...     run.path.mkdir()
        ...     config = RunConfig(circuit="swimmer", **settings)
        ...     _ = run.config_path.write_text(yaml.safe_dump(config.to_dict()))
        ...     run.write_log([{"train/steps": step, "train/seconds": step / 1e3,
        ...                     "test/episode_score/mean": step / 10 + config.seed} for step in (1000, 2000)])
        ...     return run.path
        >>> runs = [fake_run("a", env={"links": 4}), fake_run("b", env={"links": 4}, seed=1), fake_run("c", env={"links": 6})]
        >>> from rl.plot import plot
        >>> plot(runs, references=[(150.0, "a goal")])[1:4]
        b'PNG'
        >>> out.cleanup()
    """
    return plot_groups(group_runs(paths), metric, x, log_x, references)


def plot_groups(groups: Mapping[str, Sequence[Run]], metric: str = "test/episode_score/mean", x: str = "steps",
                log_x: bool = False, references: Sequence[tuple[float, str]] = ()) -> bytes:
    """`plot` for groups the caller has formed and labelled (a sweep knows its own).

    Args:
        groups: Label -> runs, one mean ± s.e. band each.
        metric: A column of log.csv.
        x: 'steps' or 'seconds'.
        log_x: A logarithmic x axis.
        references: (value, label) horizontal lines.

    Returns:
        The PNG file's bytes.

    Raises:
        ConfigError: A log has no column `metric`.

    Examples:
        Three run directories as `train` leaves them (config.yaml, log.csv), written by hand: two seeds on 4 links, one
        on 6.

        >>> import tempfile, yaml
        >>> from pathlib import Path
        >>> from rl.run import Run
        >>> from rl.trainer import RunConfig
        >>> out = tempfile.TemporaryDirectory()
        >>> def fake_run(name, **settings):
        ...     run = Run(Path(out.name) / name)
        ...     run.path.mkdir()
        ...     config = RunConfig(circuit="swimmer", **settings)
        ...     _ = run.config_path.write_text(yaml.safe_dump(config.to_dict()))
        ...     run.write_log([{"train/steps": step, "train/seconds": step / 1e3,
        ...                     "test/episode_score/mean": step / 10 + config.seed} for step in (1000, 2000)])
        ...     return run.path
        >>> runs = [fake_run("a", env={"links": 4}), fake_run("b", env={"links": 4}, seed=1), fake_run("c", env={"links": 6})]
        >>> from rl.plot import plot_groups
        >>> plot_groups({"every run": [Run(path) for path in runs]}, x="seconds")[1:4]
        b'PNG'
        >>> out.cleanup()
    """
    return png_bytes(figure(groups, metric, x, log_x, references))


def figure(groups: Mapping[str, Sequence[Run]], metric: str = "test/episode_score/mean", x: str = "steps",
           log_x: bool = False, references: Sequence[tuple[float, str]] = ()) -> Figure:
    """The matplotlib figure `plot_groups` renders.

    Each group's curves are cut to its shortest log; the band is one standard error over the group's runs.

    Args:
        groups: Label -> runs.
        metric: A column of log.csv.
        x: 'steps' or 'seconds'.
        log_x: A logarithmic x axis.
        references: (value, label) horizontal lines.

    Returns:
        The figure (pyplot's: close it, or render it with `png_bytes`, which does).

    Raises:
        ConfigError: A log has no column `metric`.

    Examples:
        Three run directories as `train` leaves them (config.yaml, log.csv), written by hand: two seeds on 4 links, one
        on 6.

        >>> import tempfile, yaml
        >>> from pathlib import Path
        >>> from rl.run import Run
        >>> from rl.trainer import RunConfig
        >>> out = tempfile.TemporaryDirectory()
        >>> def fake_run(name, **settings):
        ...     run = Run(Path(out.name) / name)
        ...     run.path.mkdir()
        ...     config = RunConfig(circuit="swimmer", **settings)
        ...     _ = run.config_path.write_text(yaml.safe_dump(config.to_dict()))
        ...     run.write_log([{"train/steps": step, "train/seconds": step / 1e3,
        ...                     "test/episode_score/mean": step / 10 + config.seed} for step in (1000, 2000)])
        ...     return run.path
        >>> runs = [fake_run("a", env={"links": 4}), fake_run("b", env={"links": 4}, seed=1), fake_run("c", env={"links": 6})]
        >>> from rl.plot import figure, group_runs, png_bytes
        >>> fig = figure(group_runs(runs))
        >>> [text.get_text() for text in fig.axes[0].get_legend().get_texts()], fig.axes[0].get_xlabel()
        (['links=4 (n=2)', 'links=6 (n=1)'], 'environment steps')
        >>> png_bytes(fig)[1:4]
        b'PNG'
        >>> out.cleanup()
    """
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    for index, (label, runs) in enumerate(groups.items()):
        colour, style = PALETTE[index % len(PALETTE)], LINE_STYLES[index // len(PALETTE) % len(LINE_STYLES)]
        curves = []
        for run in runs:
            rows = run.read_log()
            if rows and metric not in rows[0]:
                where = Location(str(run.log_path), None, metric)
                raise ConfigError(where, f"no column '{metric}'", did_you_mean(metric, rows[0]))
            curves.append((np.array([float(r[X_COLUMNS[x]]) for r in rows]), np.array([float(r[metric]) for r in rows])))
        length = min(len(c[1]) for c in curves)
        xs = np.mean([c[0][:length] for c in curves], axis=0)
        ys = np.array([c[1][:length] for c in curves])
        mean = ys.mean(axis=0)
        error = ys.std(axis=0, ddof=1) / np.sqrt(len(ys)) if len(ys) > 1 else np.zeros_like(mean)
        ax.plot(xs, mean, color=colour, linestyle=style, label=f"{label} (n={len(ys)})")
        ax.fill_between(xs, mean - error, mean + error, color=colour, alpha=0.25, linewidth=0)
    for index, (value, label) in enumerate(references):
        ax.axhline(value, color="0.35", linestyle=LINE_STYLES[1 + index % (len(LINE_STYLES) - 1)], linewidth=1, label=label)
    ax.set_xlabel({"steps": "environment steps", "seconds": "training seconds"}[x])
    ax.set_ylabel(metric)
    if log_x:
        ax.set_xscale("log")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


def png_bytes(fig: Figure) -> bytes:
    """A finished figure as PNG bytes, the figure closed (pyplot keeps every open one alive).

    Args:
        fig: A matplotlib figure.

    Returns:
        The PNG file's bytes.

    Examples:
        >>> import matplotlib.pyplot as plt
        >>> from rl.plot import PALETTE, png_bytes
        >>> fig, ax = plt.subplots(figsize=(2, 2))
        >>> _ = ax.plot([0, 1], [1, 0], color=PALETTE[0])
        >>> png_bytes(fig)[1:4], plt.fignum_exists(fig.number)
        (b'PNG', False)
    """
    import matplotlib.pyplot as plt

    buffer = BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()


def plot_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-plot`: plot learning curves of run directories; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-plot", description="Plot learning curves of run directories.")
    parser.add_argument("runs", nargs="+", help="run directories (made by ncap-train)")
    parser.add_argument("-o", "--output", default="curves.png", help="PNG to write (default curves.png)")
    parser.add_argument("--x", choices=sorted(X_COLUMNS), default="steps",
                        help="x axis: environment steps (default) or training seconds")
    parser.add_argument("--log-x", action="store_true", help="logarithmic x axis")
    parser.add_argument("--metric", default="test/episode_score/mean",
                        help="any column of log.csv (default test/episode_score/mean)")
    parser.add_argument("--reference", action="append", default=[], metavar="VALUE=LABEL",
                        help="a dashed horizontal line at VALUE, labelled (e.g. '985=the MLP'); repeatable")
    args = parser.parse_args(argv)
    if not args.output.endswith(".png"):
        raise ValueError(f"cannot write '{args.output}': ncap-plot writes .png")
    references = [_reference(text) for text in args.reference]
    atomic_write_bytes(Path(args.output), plot(args.runs, args.metric, args.x, args.log_x, references))
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


def _reference(text: str) -> tuple[float, str]:
    value, _, label = text.partition("=")
    try:
        number = float(value)
    except ValueError:
        number = float("nan")
    if not np.isfinite(number) or not label.strip():
        raise ValueError(f"--reference '{text}': expected VALUE=LABEL, a number and a label (e.g. '985=the MLP')")
    return number, label.strip()


def ncap_plot() -> None:
    """The `ncap-plot` command."""
    sys.exit(run_cli(plot_main))
