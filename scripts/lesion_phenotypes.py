"""The trained worm's lesion map beside the published ablation phenotypes: a Markdown table from `neurons.csv`.

    ncap-lesion RUN --neurons --episodes 5 --out out/
    python scripts/lesion_phenotypes.py out/neurons.csv > out/phenotypes.md

The published phenotypes (laser ablation, Chalfie et al. 1985 and later; /work/shared/CONNECTOMES.md): forward
locomotion needs the B-type motor neurons (VB, DB) and the command interneurons AVB and PVC; backward needs the
A-type (VA, DA) and AVA, AVD, AVE; without the GABAergic D-type (DD, VD) the body shrinks and undulation is
impaired. The swim task scores forward undulation, so the prediction for each group is fixed here, before any
result: the forward and D-type groups' lesions should cost the most, the backward group's little.

The verdict rule is fixed too: a group "needed" agrees when its neurons' mean drop is above the 75th percentile
of every neuron's drop, a group "not needed" when it is at or below it. Groups none of whose classes the circuit
has are listed as absent. Nothing here is tuned to the result.
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

# (published phenotype, classes, prediction for forward swimming: needed or not)
PHENOTYPES = (
    ("forward locomotion needs the B-type motor neurons", ("VB", "DB"), True),
    ("forward locomotion needs the command interneurons AVB, PVC", ("AVB", "PVC"), True),
    ("D-type GABA neurons: shrinker, undulation impaired", ("DD", "VD"), True),
    ("backward locomotion needs the A-type motor neurons", ("VA", "DA"), False),
    ("backward locomotion needs AVA, AVD, AVE", ("AVA", "AVD", "AVE"), False),
)
PERCENTILE = 75


def read_rows(path: Path) -> tuple[float, list[dict[str, str]]]:
    """The intact score and the lesion rows of a neurons.csv."""
    with path.open() as f:
        rows = list(csv.DictReader(f))
    if not rows or rows[0]["neuron"] != "(intact)":
        raise SystemExit(f"{path}: not a neurons.csv of ncap-lesion --neurons (no intact row first)")
    return float(rows[0]["score"]), rows[1:]


def table(intact: float, rows: Sequence[dict[str, str]]) -> str:
    drops = np.array([float(r["drop"]) for r in rows])
    threshold = float(np.percentile(drops, PERCENTILE))
    lines = [f"Intact score {intact:.1f}; {len(rows)} neurons silenced; median drop {np.median(drops):.1f}, "
             f"{PERCENTILE}th percentile {threshold:.1f}, largest {drops.max():.1f}.", "",
             "| published phenotype | classes | neurons | prediction (forward swim) | mean drop | mean rank percentile "
             "| largest drop | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    ranks = 100.0 * (np.argsort(np.argsort(drops)) + 0.5) / len(drops)
    for phenotype, classes, needed in PHENOTYPES:
        members = [k for k, r in enumerate(rows) if r["class"] in classes]
        prediction = "needed" if needed else "not needed"
        if not members:
            lines.append(f"| {phenotype} | {', '.join(classes)} | 0 | {prediction} | | | | absent |")
            continue
        mean = float(drops[members].mean())
        worst = max(members, key=lambda k: drops[k])
        verdict = "agrees" if (mean > threshold) == needed else "disagrees"
        lines.append(f"| {phenotype} | {', '.join(classes)} | {len(members)} | {prediction} | {mean:.1f} | "
                     f"{ranks[members].mean():.0f} | {rows[worst]['neuron']} {drops[worst]:.1f} | {verdict} |")
    top = np.argsort(-drops)[:10]
    lines += ["", "Largest drops: " + ", ".join(f"{rows[k]['neuron']} ({rows[k]['class']}) {drops[k]:.1f}" for k in top)
              + "."]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("neurons", type=Path, help="a neurons.csv written by ncap-lesion RUN --neurons")
    args = parser.parse_args(argv)
    sys.stdout.write(table(*read_rows(args.neurons)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
