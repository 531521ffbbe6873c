"""Transfer and robustness: score runs' policies across bodies × media, as `transfer.csv` and a heatmap.

`ncap-eval RUN_DIR... --links 4,6,8 --viscosity 0,0.05,0.1 [--density ...] [--episodes 5]`: a shared
circuit is recompiled for each body with its trained weights; an unshared circuit, or an MLP whose
input size changes, is a not-transferable cell with the reason, never a crash. Cells are scored in a
process pool, one task per (run, body, medium); every cell uses the same episode seed, so bodies and
media are compared on the same initial states.
"""

from __future__ import annotations

import argparse
import csv
import functools
import math
import os
import sys
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from io import StringIO
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from ncap_graph.plumbing import Location, atomic_write_bytes, run_cli

from .checkpoints import NotTransferable, Policy, load_policy, read_checkpoint
from .envs import EnvSpec
from .episodes import TrainingError, evaluate
from .errors import ConfigError
from .plot import png_bytes
from .run import Run
from .trainer import RunConfig
from .workers import process_context  # forkserver (spawn where there is none), as the environment workers

if TYPE_CHECKING:  # matplotlib loads only to draw: the pool's workers never import it
    from matplotlib.figure import Figure

COLUMNS = ("run", "label", "links", "viscosity", "density", "episodes",
           "score_mean", "score_std", "score_min", "score_max", "transferable", "reason")
DEFAULT_SEED = 12345  # ncap-play's
NOT_TRANSFERABLE = "#BBBBBB"
COLOURMAP = "viridis"  # perceptually uniform, readable with colour-vision deficiencies, and never grey like n/t
PANELS_PER_ROW = 4

__all__ = ["COLUMNS", "DEFAULT_SEED", "heatmap", "heatmap_figure", "run_labels", "transfer_rows", "write_transfer"]


@dataclass(frozen=True)
class Cell:
    """One (run, body, medium) task; `medium` holds the EnvSpec overrides besides the body."""

    run: str
    label: str
    checkpoint: str
    links: int
    viscosity: float
    density: float | None  # the run's own when no density is swept (None: the stock model's)
    medium: dict[str, Any]
    episodes: int
    seed: int


def run_labels(runs: Sequence[str | Path]) -> list[str]:
    """Each run's directory name, with as many parent folders as it takes to tell the runs apart.

    Args:
        runs: Run directories (resolved: relative ones from the working directory).

    Returns:
        One label per run, in order.

    Examples:
        >>> from rl.transfer import run_labels
        >>> run_labels(["/studies/a/runs/0", "/studies/b/runs/0"]), run_labels(["/studies/a/runs/0"])
        (['a/runs/0', 'b/runs/0'], ['0'])
    """
    parts = [Path(run).resolve().parts for run in runs]
    for depth in range(1, max(len(p) for p in parts) + 1):
        labels = ["/".join(p[-depth:]) for p in parts]
        if len(set(labels)) == len(labels):
            return labels
    return labels


def _run_config(run_dir: str | Path, checkpoint: str) -> tuple[RunConfig, str]:
    """The run's config and the checkpoint its cells load.

    A missing run or an unknown or damaged checkpoint fails here, before any cell is scored, and 'last' becomes the newest
    readable step, said once, not by every worker.
    """
    run = Run(run_dir)
    if not run.config_path.exists():
        raise ConfigError(Location(str(run.path)), "not a run directory (config.yaml is missing)")
    checkpointed = read_checkpoint(run, checkpoint)
    return RunConfig.load(run.config_path, device="cpu"), "none" if checkpointed is None else str(checkpointed[0])


def _check_values(name: str, values: Sequence[Any]) -> None:
    """A non-empty list of distinct values that the environment accepts (links >= 3, media >= 0)."""
    if not values:
        raise ConfigError(Location(key=name), f"no {name} values given", "give a comma-separated list")
    repeated = sorted({v for v in values if list(values).count(v) > 1})
    if repeated:
        raise ConfigError(Location(key=name), f"{name} values repeat: {repeated}", "give each value once")
    for value in values:
        EnvSpec.from_dict({name: value})


def _medium(trained_env: Mapping[str, Any], viscosity: float, density: float | None) -> dict[str, Any]:
    """EnvSpec overrides for a medium; a medium property the run randomized is fixed for the cell instead."""
    fixed = {"viscosity": viscosity} | ({} if density is None else {"density": density})
    randomize = {name: bounds for name, bounds in trained_env["randomize"].items() if name not in fixed}
    return {**fixed, "randomize": randomize}


def _cells(runs: Sequence[str | Path], links: Sequence[int], viscosities: Sequence[float], densities: Sequence[float] | None,
           episodes: int, seed: int, checkpoint: str) -> list[Cell]:
    if not runs:
        raise ValueError("no run directories given")
    if len({Path(run).resolve() for run in runs}) < len(runs):
        raise ValueError("a run directory is given twice")
    if not isinstance(episodes, int) or episodes < 1:
        raise ValueError(f"episodes must be a positive integer, got {episodes!r}")
    _check_values("links", links)
    _check_values("viscosity", viscosities)
    if densities is not None:
        _check_values("density", densities)
    cells = []
    for run, label in zip(runs, run_labels(runs), strict=True):
        config, step = _run_config(run, checkpoint)
        trained_env = config.env
        for body in links:
            for viscosity in viscosities:
                for density in densities or [None]:
                    cells.append(Cell(str(run), label, step, body, viscosity,
                                      trained_env["density"] if density is None else density,
                                      _medium(trained_env, viscosity, density), episodes, seed))
    return cells


@functools.cache
def _policy(run: str, checkpoint: str, links: int) -> Policy | NotTransferable:
    """A run's policy for a body (it does not depend on the medium), loaded once per process and body."""
    try:
        policy: Policy | NotTransferable = load_policy(run, checkpoint, {"links": links})
    except NotTransferable as reason:
        policy = reason
    torch.set_num_threads(1)  # building the policy set the run's own thread count
    return policy


def _score(cell: Cell) -> dict[str, Any]:
    """The CSV row of one cell."""
    row = {"run": cell.run, "label": cell.label, "links": cell.links, "viscosity": cell.viscosity, "density": cell.density,
           "episodes": cell.episodes}
    policy = _policy(cell.run, cell.checkpoint, cell.links)
    if isinstance(policy, NotTransferable):
        scores = dict.fromkeys(("score_mean", "score_std", "score_min", "score_max"), math.nan)
        return {**row, **scores, "transferable": False, "reason": policy.message}
    spec = EnvSpec.from_dict({**policy.spec.to_dict(), **cell.medium})
    episode_scores = evaluate(policy.act, spec, cell.episodes, cell.seed)
    return {**row, "score_mean": float(episode_scores.mean()), "score_std": float(episode_scores.std()),
            "score_min": float(episode_scores.min()), "score_max": float(episode_scores.max()),
            "transferable": True, "reason": ""}


def _start_worker() -> None:
    torch.set_num_threads(1)  # the pool's processes share the cores: more intra-op threads only spin


def transfer_rows(runs: Sequence[str | Path], links: Sequence[int], viscosities: Sequence[float], episodes: int = 5,
                  seed: int = DEFAULT_SEED, checkpoint: str = "last", workers: int | None = None, *,
                  densities: Sequence[float] | None = None) -> list[dict[str, Any]]:
    """One row per (run, links, viscosity[, density]), in that order.

    The scores of `episodes` episodes, or why the run's policy cannot act in that body.

    Args:
        runs: Run directories.
        links: Body lengths.
        viscosities: Fluid viscosities.
        episodes: Episodes per cell.
        seed: The episodes' seed, the same in every cell.
        checkpoint: 'last', 'first', a step, or 'none' (untrained).
        workers: Processes scoring the cells; None: one per core; 0: in this process.
        densities: Fluid densities; None: each run keeps its own.

    Returns:
        The rows, as transfer.csv holds them (`COLUMNS`): a cell a policy cannot act in has NaN scores,
        'transferable' False and the reason.

    Raises:
        ValueError: No runs, a run given twice, fewer than one episode, or `workers` negative.
        ConfigError: Not a run directory, a missing checkpoint, or a value the environment rejects (links < 3, ...).

    Examples:
        A tiny run on 4 links, scored on its own body and a longer one, in viscous water:

        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> from rl.transfer import transfer_rows
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> out = tempfile.TemporaryDirectory()
        >>> run = train(config, f"{out.name}/cmaes", progress=False)  # one tiny generation
        >>> rows = transfer_rows([run.path], links=[4, 6], viscosities=[0.1], episodes=1, workers=0)
        >>> for row in rows:
        ...     print(row["label"], row["links"], row["viscosity"], round(row["score_mean"], 2), row["transferable"])
        cmaes 4 0.1 0.98 True
        cmaes 6 0.1 0.25 True
        >>> out.cleanup()
    """
    cells = _cells(runs, links, viscosities, densities, episodes, seed, checkpoint)
    workers = (os.cpu_count() or 1) if workers is None else workers
    if workers < 0:
        raise ValueError(f"workers must be 0 (in this process) or more, got {workers}")
    if workers == 0:
        threads = torch.get_num_threads()
        try:
            return [_score(cell) for cell in cells]
        finally:
            _policy.cache_clear()  # a run may go on training: the next call loads its checkpoints afresh
            torch.set_num_threads(threads)
    workers = min(workers, len(cells))
    media = len(cells) // (len(runs) * len(links))
    chunk = max(1, min(media, math.ceil(len(cells) / workers)))  # a body's media together: one policy load per body
    with ProcessPoolExecutor(workers, mp_context=process_context(), initializer=_start_worker) as pool:
        return list(pool.map(_score, cells, chunksize=chunk))


def _media(rows: Sequence[Mapping[str, Any]]) -> tuple[list[tuple[float, float | None]], list[str], str]:
    """The medium columns in order of appearance, their tick labels and the axis label."""
    media = list(dict.fromkeys((row["viscosity"], row["density"]) for row in rows))
    if len({density for _, density in media}) == 1:
        return media, [f"{viscosity:g}" for viscosity, _ in media], "viscosity"
    ticks = [f"{viscosity:g}\n{'stock' if density is None else f'{density:g}'}" for viscosity, density in media]
    return media, ticks, "viscosity / density"


def heatmap_figure(rows: Sequence[Mapping[str, Any]]) -> Figure:
    """Mean score per body (rows) × medium (columns), one panel per run, on one colour scale.

    Cells a policy cannot act in are grey and marked n/t.

    Args:
        rows: `transfer_rows`' rows (or transfer.csv's, with their types).

    Returns:
        The figure (a plain matplotlib `Figure`, no pyplot state to close).

    Raises:
        ValueError: No rows.

    Examples:
        >>> from rl.transfer import heatmap_figure
        >>> nan, cell = float("nan"), {"run": "runs/mlp", "label": "mlp", "viscosity": 0.0, "density": None, "episodes": 5}
        >>> rows = [{**cell, "links": 4, "score_mean": 700.0, "score_std": 10.0, "score_min": 690.0, "score_max": 710.0,
        ...          "transferable": True, "reason": ""},
        ...         {**cell, "links": 6, "score_mean": nan, "score_std": nan, "score_min": nan, "score_max": nan,
        ...          "transferable": False, "reason": "an MLP trained on 4 links cannot read a 6-link body"}]
        >>> fig = heatmap_figure(rows)
        >>> fig.axes[0].get_title(), [text.get_text() for text in fig.axes[0].texts]
        ('mlp', ['700', 'n/t'])
    """
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize, to_rgba
    from matplotlib.figure import Figure

    if not rows:
        raise ValueError("no rows to draw")
    runs = list(dict.fromkeys(row["run"] for row in rows))
    scores = [row["score_mean"] for row in rows if row["transferable"]]
    norm = Normalize(min(scores, default=0.0), max(scores, default=1.0))
    cmap = colormaps[COLOURMAP]
    media, ticks, medium_label = _media(rows)
    bodies = list(dict.fromkeys(row["links"] for row in rows))
    columns = min(PANELS_PER_ROW, len(runs))
    lines = math.ceil(len(runs) / columns)
    fig = Figure(figsize=(columns * (1.2 + 0.75 * len(media)) + 1.0, lines * (1.3 + 0.42 * len(bodies))), dpi=110,
                 layout="constrained")
    axes = fig.subplots(lines, columns, squeeze=False)
    for ax in axes.flat[len(runs):]:
        fig.delaxes(ax)
    for ax, run in zip(axes.flat, runs, strict=False):
        image = np.ones((len(bodies), len(media), 4))  # a cell the rows do not mention stays white
        for row in (r for r in rows if r["run"] == run):
            i, j = bodies.index(row["links"]), media.index((row["viscosity"], row["density"]))
            if row["transferable"]:
                image[i, j] = cmap(norm(row["score_mean"]))
                dark = np.dot(image[i, j, :3], (0.299, 0.587, 0.114)) < 0.5
                ax.text(j, i, f"{row['score_mean']:.3g}", ha="center", va="center", fontsize=8,
                        color="white" if dark else "black")
            else:
                image[i, j] = to_rgba(NOT_TRANSFERABLE)
                ax.text(j, i, "n/t", ha="center", va="center", fontsize=8, color="#333333")
        ax.imshow(image, aspect="auto")
        ax.set_title(next(r["label"] for r in rows if r["run"] == run), fontsize=10)
        ax.set_xticks(range(len(media)), ticks, fontsize=8)
        ax.set_yticks(range(len(bodies)), [str(b) for b in bodies], fontsize=8)
        ax.set_xlabel(medium_label, fontsize=9)
        ax.set_ylabel("links", fontsize=9)
        ax.tick_params(length=0)
    episodes = "/".join(str(e) for e in sorted({row["episodes"] for row in rows}))
    fig.colorbar(ScalarMappable(norm, cmap), ax=axes, shrink=0.9, label="mean episode score")
    fig.suptitle(f"score per body × medium, mean of {episodes} episodes · n/t: not transferable", fontsize=9)
    return fig


def heatmap(rows: Sequence[Mapping[str, Any]]) -> bytes:
    """PNG bytes of `heatmap_figure(rows)`.

    Args:
        rows: `transfer_rows`' rows.

    Returns:
        The PNG file's bytes.

    Raises:
        ValueError: No rows.

    Examples:
        >>> from rl.transfer import heatmap
        >>> nan, cell = float("nan"), {"run": "runs/mlp", "label": "mlp", "viscosity": 0.0, "density": None, "episodes": 5}
        >>> rows = [{**cell, "links": 4, "score_mean": 700.0, "score_std": 10.0, "score_min": 690.0, "score_max": 710.0,
        ...          "transferable": True, "reason": ""},
        ...         {**cell, "links": 6, "score_mean": nan, "score_std": nan, "score_min": nan, "score_max": nan,
        ...          "transferable": False, "reason": "an MLP trained on 4 links cannot read a 6-link body"}]
        >>> heatmap(rows)[1:4]
        b'PNG'
    """
    return png_bytes(heatmap_figure(rows))


def _csv(rows: Sequence[Mapping[str, Any]]) -> bytes:
    """The rows as CSV; a missing score or density is an empty field."""
    text = StringIO()
    writer = csv.DictWriter(text, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if row[k] is None or (isinstance(row[k], float) and math.isnan(row[k])) else row[k]
                         for k in COLUMNS})
    return text.getvalue().encode()


def write_transfer(rows: Sequence[Mapping[str, Any]], out_dir: str | Path) -> tuple[Path, Path]:
    """Write DIR/transfer.csv and DIR/transfer.png atomically (both are made before either is written).

    Args:
        rows: `transfer_rows`' rows.
        out_dir: The directory to write to.

    Returns:
        The paths of transfer.csv and transfer.png.

    Raises:
        ValueError: No rows.

    Examples:
        >>> import tempfile
        >>> from rl.transfer import write_transfer
        >>> nan, cell = float("nan"), {"run": "runs/mlp", "label": "mlp", "viscosity": 0.0, "density": None, "episodes": 5}
        >>> rows = [{**cell, "links": 4, "score_mean": 700.0, "score_std": 10.0, "score_min": 690.0, "score_max": 710.0,
        ...          "transferable": True, "reason": ""},
        ...         {**cell, "links": 6, "score_mean": nan, "score_std": nan, "score_min": nan, "score_max": nan,
        ...          "transferable": False, "reason": "an MLP trained on 4 links cannot read a 6-link body"}]
        >>> out = tempfile.TemporaryDirectory()
        >>> table, picture = write_transfer(rows, out.name)
        >>> print(table.read_text())
        run,label,links,viscosity,density,episodes,score_mean,score_std,score_min,score_max,transferable,reason
        runs/mlp,mlp,4,0.0,,5,700.0,10.0,690.0,710.0,True,
        runs/mlp,mlp,6,0.0,,5,,,,,False,an MLP trained on 4 links cannot read a 6-link body
        >>> picture.name
        'transfer.png'
        >>> out.cleanup()
    """
    table, picture = _csv(rows), heatmap(rows)
    csv_path, png_path = Path(out_dir) / "transfer.csv", Path(out_dir) / "transfer.png"
    atomic_write_bytes(csv_path, table)
    atomic_write_bytes(png_path, picture)
    return csv_path, png_path


def _summary(rows: Sequence[Mapping[str, Any]]) -> str:
    """Mean scores as text: one line per (run, body), one column per medium."""
    media, ticks, medium_label = _media(rows)
    cells = {(row["label"], row["links"], (row["viscosity"], row["density"])): row for row in rows}
    header = "  ".join(f"{tick:>8}" for tick in ticks).replace("\n", "/")
    lines = [f"{'run':<16} {'links':>5}  {header}   ({medium_label})"]
    for label, body in dict.fromkeys((row["label"], row["links"]) for row in rows):
        values = [cells.get((label, body, medium)) for medium in media]
        text = ["" if r is None else f"{r['score_mean']:.1f}" if r["transferable"] else "n/t" for r in values]
        lines.append(f"{label:<16} {body:>5}  " + "  ".join(f"{t:>8}" for t in text))
    return "\n".join(lines)


def _list(text: str, kind: type, option: str) -> list:
    try:
        return [kind(item) for item in text.split(",")] if text.strip() else []
    except ValueError:
        raise ValueError(f"{option} expects comma-separated {kind.__name__} values, got {text!r}") from None


def eval_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-eval`: score runs' policies across body lengths and media; exit status."""
    description = "Score runs' policies across body lengths and media: transfer.csv and transfer.png."
    parser = argparse.ArgumentParser(prog="ncap-eval", description=description)
    parser.add_argument("runs", nargs="+", help="run directories (made by ncap-train)")
    parser.add_argument("--links", required=True, help="body lengths, comma-separated, e.g. 4,6,8,10,12,14")
    parser.add_argument("--viscosity", required=True, help="fluid viscosities, comma-separated, e.g. 0,0.05,0.1")
    parser.add_argument("--density", help="fluid densities, comma-separated (default: each run's own)")
    parser.add_argument("--episodes", type=int, default=5, help="episodes per cell (default 5)")
    parser.add_argument("--checkpoint", default="last", help="last (default), first, a step, or none (untrained)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED,
                        help=f"seed of the episodes' initial states, the same in every cell (default {DEFAULT_SEED})")
    parser.add_argument("--workers", type=int, help="processes scoring cells (default: one per core; 0: in this process)")
    parser.add_argument("--out", default=".", help="directory for transfer.csv and transfer.png (default .)")
    args = parser.parse_args(argv)
    densities = None if args.density is None else _list(args.density, float, "--density")
    rows = transfer_rows(args.runs, _list(args.links, int, "--links"), _list(args.viscosity, float, "--viscosity"),
                         args.episodes, args.seed, args.checkpoint, args.workers, densities=densities)
    print(_summary(rows))
    csv_path, png_path = write_transfer(rows, args.out)
    print(f"wrote {csv_path} and {png_path}", file=sys.stderr)
    return 0


def ncap_eval() -> None:
    """The `ncap-eval` command (a diverged policy exits 1)."""
    sys.exit(run_cli(eval_main, failures=(TrainingError,)))
