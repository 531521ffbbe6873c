"""Where an edge's label sits: a share of the way along its edge, chosen so that no two labels overlap.

Both backends centre a label on its edge's straight line, `DiagramEdge.label_at` of the way from the source
node's centre to the target's, on a white ground that interrupts the line (graphviz: a tail label that far
along the edge; matplotlib: a text box there). At the midpoint, the labels of two edges that cross at their
middles (the swimmer's two `muscle_contra` synapses of every joint) would lie on top of each other, so each
label, in the edges' order, takes the one of `SHARES` of its edge that costs least: overlapping a label placed
before it costs most (only where no share avoids it), then reaching into a node, then each inch of another edge
it hides, then its distance from the midpoint. A label's box is estimated from its characters (a little over
Helvetica's widths at `LABEL_POINTS`); tests/test_draw_labels.py measures graphviz's and matplotlib's own boxes.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from .diagram import NODE_INCHES, DiagramEdge, DiagramNode, label_runs

LABEL_POINTS = 8.0  # the labels' font size
SHARES = (0.5, 0.45, 0.55, 0.4, 0.6, 0.35, 0.65, 0.3, 0.7, 0.25, 0.75, 0.2, 0.8)  # where along its edge a label may sit
_CHAR_EM = 0.58  # a character's width in ems (Helvetica's lower case and digits: 0.5-0.56)
_LINE_EM = 1.2
_GAP = 2 / 72  # inches kept clear around a label
BOX_HEIGHT = 0.5  # inches: graphviz's default height, which a box node keeps (only its width is set)
_LABEL_COST = 1000.0  # a label on another label: only where no share avoids it
_NODE_COST = 10.0  # a label reaching into a node (drawn over it)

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


def place_labels(nodes: Sequence[DiagramNode], edges: Sequence[DiagramEdge]) -> list[DiagramEdge]:
    """The edges, each labelled one with the `label_at` where its label overlaps no label placed before it
    (where one of `SHARES` allows) and, at the least cost, covers no node and hides little of other edges."""
    pos = {node.id: (node.x, node.y) for node in nodes}
    segments = [(pos[edge.u], pos[edge.v]) for edge in edges]
    placed: list[Box] = []
    out = []
    for k, edge in enumerate(edges):
        if not edge.label:
            out.append(edge)
            continue
        width, height = label_size(edge.label)
        others = segments[:k] + segments[k + 1:]

        def cost(share: float, edge: DiagramEdge = edge, width: float = width, height: float = height,
                 others: list = others) -> float:
            box = _box(along(pos[edge.u], pos[edge.v], share), width, height)
            return (_LABEL_COST * sum(_overlap(box, b) for b in placed)
                    + _NODE_COST * sum(_covers(box, node) for node in nodes)
                    + sum(_hidden(a, b, box) for a, b in others) + abs(share - 0.5))

        share = min(SHARES, key=cost)
        placed.append(_box(along(pos[edge.u], pos[edge.v], share), width + _GAP, height + _GAP))
        out.append(dataclasses.replace(edge, label_at=share))
    return out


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
