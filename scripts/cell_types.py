"""Write src/ncap_graph/data/cell_types.csv: each C. elegans neuron's type (sensory, interneuron, motor, pharyngeal,
unknown), as Cook et al. (2019) group them in cect's `Cells` module, for `ncap-import --sharing type`.

cect keeps the grouping as list literals in Python code that imports pandas; this reads the literals with `ast`
(names, lists of names, sums of lists), so neither cect nor pandas is imported. Rerun after upgrading cect:

    python scripts/cell_types.py [--cells PATH_TO/cect/Cells.py]
"""

from __future__ import annotations

import argparse
import ast
import csv
import importlib.util
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "src" / "ncap_graph" / "data" / "cell_types.csv"
# type -> cect's lists (Cook 2019's grouping of the hermaphrodite's neurons, then the male's own)
GROUPS = {
    "pharyngeal": ["PHARYNGEAL_NEURONS"],
    "sensory": ["SENSORY_NEURONS_NONPHARYNGEAL_COOK", "MALE_HEAD_SENSORY_NEURONS", "MALE_NON_HEAD_SENSORY_NEURONS"],
    "interneuron": ["INTERNEURONS_NONPHARYNGEAL_COOK", "MALE_HEAD_INTERNEURONS", "MALE_NON_HEAD_INTERNEURONS"],
    "motor": ["MOTORNEURONS_NONPHARYNGEAL_COOK"],
    "unknown": ["UNKNOWN_FUNCTION_NEURONS"],
}


def literal_lists(source: str) -> dict[str, list[str]]:
    """The module's top-level lists of names: list literals, names of earlier ones and their sums."""
    lists: dict[str, list[str]] = {}

    def value(node: ast.expr) -> list[str] | None:
        if isinstance(node, ast.List) and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.elts):
            return [e.value for e in node.elts]
        if isinstance(node, ast.Name):
            return lists.get(node.id)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
            left, right = value(node.left), value(node.right)
            return None if left is None or right is None else left + right
        return None

    for statement in ast.parse(source).body:
        if isinstance(statement, ast.Assign) and len(statement.targets) == 1 and isinstance(statement.targets[0], ast.Name):
            found = value(statement.value)
            if found is not None:
                lists[statement.targets[0].id] = found
        elif isinstance(statement, ast.For) and isinstance(statement.target, ast.Name):  # a filtered copy of a list
            _filtered(statement, lists)
    return lists


def _filtered(loop: ast.For, lists: dict[str, list[str]]) -> None:
    """`for cell in A: if cell not in B: C.append(cell)`, as cect builds its non-pharyngeal sensory list."""
    body = loop.body[0] if len(loop.body) == 1 else None
    if not (isinstance(loop.iter, ast.Name) and isinstance(body, ast.If) and isinstance(body.test, ast.Compare)
            and isinstance(body.test.ops[0], ast.NotIn) and isinstance(body.test.comparators[0], ast.Name)):
        return
    call = body.body[0].value if len(body.body) == 1 and isinstance(body.body[0], ast.Expr) else None
    if isinstance(call, ast.Call) and isinstance(call.func, ast.Attribute) and isinstance(call.func.value, ast.Name):
        source, excluded = lists.get(loop.iter.id, []), set(lists.get(body.test.comparators[0].id, []))
        lists[call.func.value.id] = lists.get(call.func.value.id, []) + [c for c in source if c not in excluded]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    spec = importlib.util.find_spec("cect")
    default = Path(spec.submodule_search_locations[0]) / "Cells.py" if spec and spec.submodule_search_locations else None
    parser.add_argument("--cells", type=Path, default=default, help="cect's Cells.py")
    args = parser.parse_args()
    lists = literal_lists(args.cells.read_text())
    types: dict[str, str] = {}
    for cell_type, names in GROUPS.items():
        for name in names:
            for cell in lists[name]:
                types.setdefault(cell, cell_type)
    with open(OUT, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["cell", "type"])
        writer.writerows(sorted(types.items()))
    counts = {t: sum(1 for v in types.values() if v == t) for t in GROUPS}
    print(f"wrote {OUT}: {len(types)} neurons, " + ", ".join(f"{t} {n}" for t, n in counts.items()))


if __name__ == "__main__":
    main()
