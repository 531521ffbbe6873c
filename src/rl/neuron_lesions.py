"""`ncap-lesion RUN --neurons`: which neurons a trained circuit needs.

Each neuron (a cell from data, or a neuron instance of a class without cells) is silenced in turn, all its chemical and electrical
synapses cut, and the policy scored on the same test episodes as the intact circuit.

What silencing a cell does to the weights is `ncap_graph.compiler.lesions`' (its docstring gives the semantics).
All lesions and the intact circuit are evaluated as one population, batched: member m is the trained weights times
lesion m's mask, and its episode e is environment `seed + e`, as `evaluate`'s, so every member plays the same
episodes and the intact score is `evaluate`'s to rounding (numpy's float32 sums against torch's). The members are
stepped side by side in slices of at most `ENVIRONMENTS` swimmers, whose memory (not the circuit's) bounds a slice.
A lesion is not retraining: a neuron whose loss the rest could make up for still shows its drop here.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from ncap_graph.compiler.lesions import Factors, lesion_mask, lesion_targets, silencing
from ncap_graph.compiler.weights import Mask
from ncap_graph.plumbing import Location

from .checkpoints import load_policy
from .envs import EnvSpec
from .episodes import run_episodes
from .errors import ConfigError
from .plot import PALETTE
from .policies import CircuitActor

if TYPE_CHECKING:  # matplotlib loads only to draw
    from matplotlib.figure import Figure

INTACT = "(intact)"
# Swimmers stepped at once: each batched swimmer owns a copy of the MuJoCo model (~12 MB at 6 links, textures
# included), so the whole connectome's 313 members x 5 episodes at once would hold ~19 GB; a slice of 100, ~1.2 GB.
ENVIRONMENTS = 100

__all__ = ["ENVIRONMENTS", "INTACT", "neuron_figure", "neuron_rows", "population_scores"]


def population_scores(actor: CircuitActor, spec: EnvSpec, mask: Mask, episodes: int, seed: int,
                      environments: int = ENVIRONMENTS) -> np.ndarray:
    """(members,) mean test scores of the actor's weights times each row of `mask`.

    In batched rollouts of at most `environments` swimmers (whole members each: at least one member's episodes).

    Args:
        actor: The circuit policy; its trained weights are each member's, masked.
        spec: The environment.
        mask: One row per member: factors on the circuit's weights (`ncap_graph.compiler.lesions.lesion_mask`).
        episodes: Episodes per member; member m's episode e is seeded `seed + e`, the same for every member.
        seed: The episodes' seed.
        environments: The most swimmers stepped at once.

    Returns:
        (members,) each member's mean score.

    Examples:
        The untrained swimmer circuit with each of its first two neurons silenced:

        >>> from ncap_graph.compiler.lesions import lesion_mask, lesion_targets, silencing
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.neuron_lesions import population_scores
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> compiled = actor.compiled
        >>> targets = lesion_targets(compiled.circuit, compiled.instance)[:2]
        >>> mask = lesion_mask(compiled.plan, compiled.instance, silencing(compiled.circuit, compiled.instance, targets))
        >>> [target.name for target in targets], population_scores(actor, spec, mask, episodes=2, seed=0).round(2)
        (['q_d[0]', 'q_d[1]'], array([0.  , 0.18]))
    """
    members = len(mask.layers[0])
    per_slice = max(1, environments // episodes)
    scores = []
    for lo in range(0, members, per_slice):
        rows = slice(lo, min(lo + per_slice, members))
        part = Mask([m[rows] for m in mask.layers], None if mask.gaps is None else mask.gaps[rows])
        n = rows.stop - rows.start
        act = actor.population(actor.circuit.theta.detach().expand(n, -1).contiguous(), part, repeats=episodes)
        seeds = [seed + e for _ in range(n) for e in range(episodes)]
        scores.append(run_episodes(act, spec, n * episodes, seeds).scores.reshape(n, episodes).mean(axis=1))
    return np.concatenate(scores)


def neuron_rows(run: str | Path, episodes: int = 5, seed: int = 12345, checkpoint: str = "last") -> list[dict[str, Any]]:
    """One row per neuron, the intact circuit first: its class and the mean score with it silenced.

    Args:
        run: A run directory of a circuit (made by `train` or `ncap-train`).
        episodes: Test episodes per lesion.
        seed: The test episodes' seed.
        checkpoint: 'last', 'first', a step, or 'none' (the untrained circuit).

    Returns:
        Rows with 'neuron' (`INTACT` first), 'class', 'score' (the mean) and 'drop' (the intact score less this one), as
        neurons.csv holds them.

    Raises:
        ConfigError: Not a run, a missing checkpoint, an MLP's run, or a circuit with no neuron to silence.

    Examples:
        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> out = tempfile.TemporaryDirectory()
        >>> run = train(config, out.name, progress=False)  # one tiny generation
        >>> from rl.neuron_lesions import neuron_rows
        >>> rows = neuron_rows(run.path, episodes=1)
        >>> len(rows), [f"{row['neuron']} {row['drop']:+.2f}" for row in rows[:3]]
        (13, ['(intact) +0.00', 'q_d[0] +0.02', 'q_d[1] +0.00'])
        >>> out.cleanup()
    """
    policy = load_policy(run, checkpoint)
    actor = policy.module
    if not isinstance(actor, CircuitActor):
        raise ConfigError(Location(str(run)), "an MLP has no neurons to lesion", "lesion a circuit's run")
    compiled = actor.compiled
    targets = lesion_targets(compiled.circuit, compiled.instance)
    if not targets:
        raise ConfigError(Location(compiled.circuit.file, None, "neurons"),
                          "the circuit has no neuron to silence: no hidden class but the muscles (those onto an output)",
                          "lesion its connections instead: ncap-lesion RUN without --neurons")
    torch.set_num_threads(1)
    lesions = silencing(compiled.circuit, compiled.instance, targets)
    factors = Factors(np.vstack([np.ones(lesions.synapses.shape[1]), lesions.synapses]),
                      np.vstack([np.ones(lesions.gap_junctions.shape[1]), lesions.gap_junctions]))
    scores = population_scores(actor, policy.spec, lesion_mask(compiled.plan, compiled.instance, factors), episodes, seed)
    intact = float(scores[0])
    rows = [{"neuron": INTACT, "class": "", "score": intact, "drop": 0.0}]
    rows += [{"neuron": t.name, "class": t.cls, "score": float(s), "drop": intact - float(s)}
             for t, s in zip(targets, scores[1:], strict=True)]
    return rows


def neuron_figure(rows: Sequence[dict[str, Any]], top: int = 10) -> Figure:
    """The drop in score per neuron, bars grouped and coloured by class, the `top` largest drops named.

    Classes in the circuit's order (the rows').

    Args:
        rows: `neuron_rows`' rows, the intact circuit first.
        top: The neurons named above their bars.

    Returns:
        The matplotlib figure (pyplot's: close it, or save it with `rl.plot.png_bytes`, which does).

    Examples:
        >>> from rl.neuron_lesions import neuron_figure
        >>> from rl.plot import png_bytes
        >>> rows = [{"neuron": "(intact)", "class": "", "score": 900.0, "drop": 0.0},
        ...         {"neuron": "b_d[0]", "class": "b_d", "score": 600.0, "drop": 300.0},
        ...         {"neuron": "b_d[1]", "class": "b_d", "score": 890.0, "drop": 10.0},
        ...         {"neuron": "b_v[0]", "class": "b_v", "score": 700.0, "drop": 200.0}]
        >>> fig = neuron_figure(rows, top=2)
        >>> [text.get_text() for text in fig.axes[0].texts], [label.get_text() for label in fig.axes[0].get_xticklabels()]
        (['b_d[0]', 'b_v[0]'], ['b_d', 'b_v'])
        >>> png_bytes(fig)[1:4]
        b'PNG'
    """
    import matplotlib.pyplot as plt

    lesions = list(rows[1:])
    classes = list(dict.fromkeys(r["class"] for r in lesions))
    colour = {c: PALETTE[k % len(PALETTE)] for k, c in enumerate(classes)}
    x = np.arange(len(lesions))
    drops = np.array([r["drop"] for r in lesions])
    fig, ax = plt.subplots(figsize=(min(4 + 0.06 * len(lesions), 24), 4.2), layout="constrained")
    ax.bar(x, drops, width=0.85, color=[colour[r["class"]] for r in lesions])
    ax.axhline(0, color="#444444", linewidth=0.6)
    for k in np.argsort(-drops)[:top]:
        ax.annotate(lesions[k]["neuron"], (x[k], drops[k]), xytext=(0, 2), textcoords="offset points", ha="center",
                    va="bottom", fontsize=7, rotation=90)
    centres = [np.mean([k for k, r in enumerate(lesions) if r["class"] == c]) for c in classes]
    ax.set_xticks(centres, classes, rotation=90, fontsize=6 if len(classes) > 30 else 8)
    ax.set_xlim(-1, len(lesions))
    ax.margins(y=0.2)  # room for the names above the bars
    ax.set_ylabel(f"score lost when silenced (intact: {rows[0]['score']:.1f})")
    ax.set_title("Which neurons the trained circuit needs")
    return fig
