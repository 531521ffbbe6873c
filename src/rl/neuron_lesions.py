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
from typing import Any

import numpy as np
import torch

from ncap_graph.compiler.lesions import Factors, lesion_mask, lesion_targets, silencing
from ncap_graph.compiler.weights import Mask
from ncap_graph.plumbing import Location

from .checkpoints import load_policy
from .envs import EnvSpec
from .errors import ConfigError
from .plot import PALETTE
from .policies import CircuitActor
from .trainer import run_episodes

INTACT = "(intact)"
# Swimmers stepped at once: each batched swimmer owns a copy of the MuJoCo model (~12 MB at 6 links, textures
# included), so the whole connectome's 313 members x 5 episodes at once would hold ~19 GB; a slice of 100, ~1.2 GB.
ENVIRONMENTS = 100


def population_scores(actor: CircuitActor, spec: EnvSpec, mask: Mask, episodes: int, seed: int,
                      environments: int = ENVIRONMENTS) -> np.ndarray:
    """(members,) mean test scores of the actor's weights times each row of `mask`.

    In batched rollouts of at most `environments` swimmers (whole members each: at least one member's episodes).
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
    """One row per neuron, the intact circuit first: its class and the mean score with it silenced."""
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


def neuron_figure(rows: Sequence[dict[str, Any]], top: int = 10):
    """The drop in score per neuron, bars grouped and coloured by class, the `top` largest drops named.

    Classes in the circuit's order), the `top` largest drops named.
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
