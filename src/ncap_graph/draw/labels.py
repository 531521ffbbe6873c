"""Where an edge's label sits: on or beside its edge, chosen so that no two labels overlap.

Both backends centre a label at its edge's `DiagramEdge.label_xy`, on a white ground (graphviz: a label node
pinned there; matplotlib: a text box there). At the midpoint, the labels of two edges that cross at their
middles (the swimmer's two `muscle_contra` synapses of every joint) would lie on top of each other, so each
label, in the edges' order, takes the place that costs least of a few: at each of `SHARES` of the way along its
straight line, on the line (interrupting it) or beside it on either side. Overlapping a label placed before it
costs most (only where no place avoids it), then reaching into a node, then covering where two edges cross, then
each inch of another edge it hides, then its distance from the middle of its edge; a label "group value" too
wide for any place may go on two lines. A label's box is estimated from its characters (0.6 em each at
`LABEL_POINTS`: a little over what either backend draws); tests/test_draw_labels.py measures the boxes they draw.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Sequence

from .diagram import NODE_INCHES, DiagramEdge, DiagramNode, label_runs

LABEL_POINTS = 8.0  # the labels' font size
SHARES = (0.5, 0.45, 0.55, 0.4, 0.6, 0.35, 0.65, 0.3, 0.7, 0.25, 0.75, 0.2, 0.8)  # where along its edge a label may sit
_CHAR_EM = 0.6  # a character's width in ems: over what graphviz measures (0.55-0.58 on average) and matplotlib's DejaVu Sans
_LINE_EM = 1.2
_GAP = 2 / 72  # inches kept clear around a label
BOX_HEIGHT = 0.5  # inches: graphviz's default height, which a box node keeps (only its width is set)
_LABEL_COST = 1000.0  # a label on another label: only where no share avoids it
_NODE_COST = 10.0  # a label reaching into a node (drawn over it)
_CROSSING_COST = 5.0  # a label over where two edges cross: which line is which is lost
_SIDE_COST = 0.05  # a label beside its line rather than on it
_BREAK_COST = 0.2  # a label on two lines rather than one

Box = tuple[float, float, float, float]  # left, bottom, right, top, in inches
Point = tuple[float, float]


def label_size(text: str) -> tuple[float, float]:
    """A label's estimated width and height in inches; a raised run counts at 0.7 of a character."""
    lines = label_runs(text)
    chars = max((sum(len(t) * (0.7 if raised else 1.0) for t, raised in runs) for runs in lines), default=0.0)
    return chars * _CHAR_EM * LABEL_POINTS / 72, len(lines) * _LINE_EM * LABEL_POINTS / 72


def along(source: Point, target: Point, share: float) -> Point:
    """The point `share` of the way from `source` to `target`."""
    return source[0] + share * (target[0] - source[0]), source[1] + share * (target[1] - source[1])


def label_centre(edge: DiagramEdge, source: Point, target: Point) -> Point:
    """Where the edge's label is centred, in inches: its `label_xy`, or the edge's midpoint."""
    return edge.label_xy if edge.label_xy is not None else along(source, target, 0.5)


def place_labels(nodes: Sequence[DiagramNode], edges: Sequence[DiagramEdge]) -> list[DiagramEdge]:
    """The edges, each labelled one with the `label_xy` its label is drawn at.

    There its label overlaps no label placed before it (where a place allows) and, at the least cost, covers no
    node and hides little of other edges.
    """
    pos = {node.id: (node.x, node.y) for node in nodes}
    segments = [(pos[edge.u], pos[edge.v]) for edge in edges]
    crossings = [point for a, b in itertools.combinations(segments, 2) if (point := _crossing(*a, *b))]
    placed: list[Box] = []
    out = []
    for k, edge in enumerate(edges):
        if not edge.label:
            out.append(edge)
            continue
        others = segments[:k] + segments[k + 1:]

        def cost(place: tuple[str, Point, float], others: list = others) -> float:
            box = _box(place[1], *label_size(place[0]))
            return (_LABEL_COST * sum(_overlap(box, b) for b in placed)
                    + _NODE_COST * sum(_covers(box, node) for node in nodes)
                    + _CROSSING_COST * sum(_inside(point, box) for point in crossings)
                    + sum(_hidden(a, b, box) for a, b in others) + place[2])

        places = [(text, centre, away + extra) for text, extra in _texts(edge.label)
                  for centre, away in _places(pos[edge.u], pos[edge.v], *label_size(text))]
        text, centre, _ = min(places, key=cost)
        width, height = label_size(text)
        placed.append(_box(centre, width + _GAP, height + _GAP))
        out.append(dataclasses.replace(edge, label=text, label_xy=centre))
    return out


def _texts(label: str) -> list[tuple[str, float]]:
    """A label as written, and a one-line label of a group and its value also on two lines (at `_BREAK_COST`)."""
    if "\n" in label or " " not in label:
        return [(label, 0.0)]
    return [(label, 0.0), ("\n".join(label.rsplit(" ", 1)), _BREAK_COST)]


def _places(source: Point, target: Point, width: float, height: float) -> list[tuple[Point, float]]:
    """Where a label may sit, each with its cost of being away from the edge's middle.

    At each of `SHARES`, on the line or beside it on either side, clear of it by `_GAP`.
    """
    length = math.hypot(target[0] - source[0], target[1] - source[1]) or 1.0
    nx, ny = (source[1] - target[1]) / length, (target[0] - source[0]) / length  # the unit normal, to the left
    clear = abs(nx) * width / 2 + abs(ny) * height / 2 + _GAP
    places = []
    for share in SHARES:
        x, y = along(source, target, share)
        places += [((x + side * clear * nx, y + side * clear * ny), abs(share - 0.5) + _SIDE_COST * abs(side))
                   for side in (0, 1, -1)]
    return places


def _crossing(p: Point, q: Point, r: Point, s: Point) -> Point | None:
    """Where segments p-q and r-s cross, strictly inside both (not at a shared node)."""
    d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0])
    if d == 0:
        return None
    t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d
    u = ((r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])) / d
    return along(p, q, t) if 0 < t < 1 and 0 < u < 1 else None


def _inside(point: Point, box: Box) -> bool:
    return box[0] < point[0] < box[2] and box[1] < point[1] < box[3]


def _box(centre: Point, width: float, height: float) -> Box:
    (x, y) = centre
    return x - width / 2, y - height / 2, x + width / 2, y + height / 2


def _overlap(a: Box, b: Box) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _covers(box: Box, node: DiagramNode) -> bool:
    """Whether the box reaches into the node's outline (a box node: `BOX_HEIGHT` high; any other: a circle)."""
    half = NODE_INCHES / 2
    if node.shape == "box":
        return _overlap(box, (node.x - half, node.y - BOX_HEIGHT / 2, node.x + half, node.y + BOX_HEIGHT / 2))
    nearest_x, nearest_y = min(max(node.x, box[0]), box[2]), min(max(node.y, box[1]), box[3])
    return math.hypot(nearest_x - node.x, nearest_y - node.y) < half


def _hidden(p: Point, q: Point, box: Box) -> float:
    """How much of the segment p-q, in inches, lies under the box (Liang-Barsky clipping)."""
    low, high = 0.0, 1.0
    for delta, start, lo, hi in ((q[0] - p[0], p[0], box[0], box[2]), (q[1] - p[1], p[1], box[1], box[3])):
        if delta == 0:
            if not lo < start < hi:
                return 0.0
            continue
        t1, t2 = sorted(((lo - start) / delta, (hi - start) / delta))
        low, high = max(low, t1), min(high, t2)
        if low >= high:
            return 0.0
    return (high - low) * math.hypot(q[0] - p[0], q[1] - p[1])
