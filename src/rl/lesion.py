"""`ncap-lesion`: which connections a trained circuit needs. Each learnable parameter (a class pair's gain, a
conductance, a time constant) is set to zero in turn, the others kept, and the policy scored on the same test
episodes; the drop in score from the intact circuit says how much the circuit relies on that connection.

`--neurons` silences each neuron instead (`rl.neuron_lesions`), all of them in one batched rollout.

A lesion is not retraining: a connection whose loss the rest could make up for still shows its drop here.
"""  # noqa: D205 - the first paragraph is ncap-lesion's --help description (lesion_main), whole

from __future__ import annotations

import argparse
import csv
import sys
from collections.abc import Sequence
from io import StringIO
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from ncap_graph.plumbing import Location, atomic_write_bytes, run_cli

from .checkpoints import load_policy
from .episodes import evaluate
from .errors import ConfigError
from .neuron_lesions import neuron_figure, neuron_rows
from .plot import png_bytes
from .policies import CircuitActor

if TYPE_CHECKING:  # matplotlib loads only to draw
    from matplotlib.figure import Figure

__all__ = ["lesion_figure", "lesion_rows"]


def lesion_rows(run: str | Path, episodes: int = 5, seed: int = 12345, checkpoint: str = "last") -> list[dict[str, Any]]:
    """One row per parameter, the intact circuit first: its value and the mean score with it set to zero.

    Every lesion is scored on the same test episodes as the intact circuit (episode e seeded `seed + e`).

    Args:
        run: A run directory of a circuit (made by `train` or `ncap-train`).
        episodes: Test episodes per lesion.
        seed: The test episodes' seed.
        checkpoint: 'last', 'first', a step, or 'none' (the untrained circuit).

    Returns:
        Rows with 'parameter', 'value' (NaN for the intact circuit), 'score' (the mean) and 'drop' (the intact score
        less this one), as lesions.csv holds them.

    Raises:
        ConfigError: Not a run, a missing checkpoint, or an MLP's run.

    Examples:
        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> out = tempfile.TemporaryDirectory()
        >>> run = train(config, out.name, progress=False)  # one tiny generation
        >>> from rl.lesion import lesion_rows
        >>> for row in lesion_rows(run.path, episodes=1):
        ...     print(f"{row['parameter']:<14} {row['score']:5.2f} {row['drop']:+.2f}")
        (intact)        1.05 +0.00
        bneuron_prop    0.64 +0.41
        bneuron_osc     0.82 +0.23
        muscle_ipsi     0.00 +1.05
        muscle_contra   1.05 +0.00
        >>> out.cleanup()
    """
    policy = load_policy(run, checkpoint)
    if not isinstance(policy.module, CircuitActor):
        raise ConfigError(Location(str(run)), "an MLP has no connections to lesion", "lesion a circuit's run")
    torch.set_num_threads(1)
    theta = policy.module.circuit.theta

    def score() -> float:
        return float(np.mean(evaluate(policy.act, policy.spec, episodes, seed)))

    intact = score()
    rows = [{"parameter": "(intact)", "value": float("nan"), "score": intact, "drop": 0.0}]
    for k, name in enumerate(policy.module.circuit.parameter_names):
        value = float(theta[k].detach())
        with torch.no_grad():
            theta[k] = 0.0
        lesioned = score()
        with torch.no_grad():
            theta[k] = value
        rows.append({"parameter": name, "value": value, "score": lesioned, "drop": intact - lesioned})
    return rows


def lesion_figure(rows: Sequence[dict[str, Any]], top: int = 30) -> Figure:
    """Horizontal bars: the `top` largest drops in score, largest first.

    Args:
        rows: `lesion_rows`' rows, the intact circuit first.
        top: The bars drawn.

    Returns:
        The matplotlib figure (pyplot's: close it, or save it with `rl.plot.png_bytes`, which does).

    Examples:
        >>> from rl.lesion import lesion_figure
        >>> from rl.plot import png_bytes
        >>> rows = [{"parameter": "(intact)", "value": float("nan"), "score": 900.0, "drop": 0.0},
        ...         {"parameter": "muscle_ipsi", "value": 1.1, "score": 40.0, "drop": 860.0},
        ...         {"parameter": "bneuron_osc", "value": 1.0, "score": 700.0, "drop": 200.0}]
        >>> fig = lesion_figure(rows, top=2)
        >>> [label.get_text() for label in fig.axes[0].get_yticklabels()], fig.axes[0].get_xlabel()
        (['bneuron_osc', 'muscle_ipsi'], 'score lost when set to 0 (intact: 900.0)')
        >>> png_bytes(fig)[1:4]
        b'PNG'
    """
    import matplotlib.pyplot as plt

    lesions = sorted(rows[1:], key=lambda r: -r["drop"])[:top]
    fig, ax = plt.subplots(figsize=(7, 0.28 * len(lesions) + 1.2), layout="constrained")
    ax.barh([r["parameter"] for r in lesions][::-1], [r["drop"] for r in lesions][::-1], color="#0072B2")
    ax.set_xlabel(f"score lost when set to 0 (intact: {rows[0]['score']:.1f})")
    ax.set_title("Which connections the trained circuit needs")
    ax.tick_params(axis="y", labelsize=8)
    return fig


def _csv(rows: Sequence[dict[str, Any]]) -> bytes:
    text = StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    return text.getvalue().encode()


def lesion_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-lesion`: score a trained circuit with each connection (or neuron) silenced; exit status."""
    summary = " ".join(__doc__.split("\n\n")[0].split())  # the docstring's first paragraph, unwrapped
    parser = argparse.ArgumentParser(prog="ncap-lesion", description=summary.split(": ", 1)[1])
    parser.add_argument("run", help="a run directory (made by ncap-train) of a circuit")
    parser.add_argument("--neurons", action="store_true",
                        help="silence each neuron in turn (all its synapses and gap junctions), all in one batched "
                             "rollout: neurons.csv and neurons.png")
    parser.add_argument("--episodes", type=int, default=5, help="test episodes per lesion (default 5)")
    parser.add_argument("--seed", type=int, default=12345, help="seed of the test episodes, the same for every lesion")
    parser.add_argument("--checkpoint", default="last", help="last (default), first or a step")
    parser.add_argument("--top", type=int, default=None,
                        help="bars in the figure (default 30); with --neurons, the neurons named (default 10)")
    parser.add_argument("--out", default=".", help="directory for the table and the figure (default .)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or (args.top is not None and args.top < 1):
        raise ValueError("--episodes and --top must be at least 1")
    if args.neurons:
        name, key = "neurons", "neuron"
        rows = neuron_rows(args.run, args.episodes, args.seed, args.checkpoint)
        fig = neuron_figure(rows, 10 if args.top is None else args.top)
    else:
        name, key = "lesions", "parameter"
        rows = lesion_rows(args.run, args.episodes, args.seed, args.checkpoint)
        fig = lesion_figure(rows, 30 if args.top is None else args.top)
    out = Path(args.out)
    atomic_write_bytes(out / f"{name}.csv", _csv(rows))
    atomic_write_bytes(out / f"{name}.png", png_bytes(fig))
    worst = sorted(rows[1:], key=lambda r: -r["drop"])[:5]
    print(f"intact {rows[0]['score']:.1f}; largest drops: " + ", ".join(f"{r[key]} {r['drop']:+.1f}" for r in worst))
    print(f"wrote {out / f'{name}.csv'} and {out / f'{name}.png'}", file=sys.stderr)
    return 0


def ncap_lesion() -> None:
    """The `ncap-lesion` command."""
    sys.exit(run_cli(lesion_main))
