"""The circuit's MLP embedding drawn: the dense MLP of the same sizes, and the circuit's mask inside it.

Both read `embed_mlp(compiled)` (its layer sizes, unit names and the weight masks that training
with mask='keep' holds to), so the picture is the embedding itself, not a second description of
it. Columns are the MLP's layers, units top to bottom in the embedding's order.
"""

from __future__ import annotations

from collections.abc import Iterator

import networkx as nx
from torch import Tensor, nn

from ..compiler.embed import EmbeddedMLP, embed_mlp
from ..compiler.pipeline import Compiled
from .diagram import SIGN_LEGEND, Diagram, DiagramEdge, DiagramNode, LegendKey, Shape, node_label

__all__ = ["embedded_diagram", "mlp_diagram", "unit_id"]

_COLUMN_INCHES = 2.4
_ROW_INCHES = 0.75
_FONT_SIZE = 10.0


def unit_id(layer: int, index: int) -> str:
    """The node id of unit `index` in MLP layer `layer` (0: the inputs), as both diagrams name their nodes.

    Args:
        layer: The MLP layer: 0 the inputs, then each linear layer's outputs.
        index: The unit's row in that layer, in the embedding's order.

    Returns:
        The node's id.

    Examples:
        >>> from ncap_graph.draw.mlp import unit_id
        >>> unit_id(0, 1), unit_id(2, 0)
        ('L0/1', 'L2/0')
    """
    return f"L{layer}/{index}"


def mlp_diagram(compiled: Compiled) -> Diagram:
    """The fully connected MLP with the embedding's layer sizes, every weight a grey line (`ncap-draw --mlp`).

    Args:
        compiled: The compiled circuit, whose MLP embedding (`embed_mlp`) gives the sizes, inputs and outputs.

    Returns:
        What to draw: a column per layer, an edge per weight.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.mlp import mlp_diagram
        >>> diagram = mlp_diagram(ng.compile_circuit("swimmer", joints=1))
        >>> diagram.name, diagram.title
        ('swimmer-mlp', 'fully connected MLP 3 → 4 → 2 → 1: 22 weights')
    """
    mlp = embed_mlp(compiled)
    sizes = _sizes(mlp)
    edges = [DiagramEdge(unit_id(k, i), unit_id(k + 1, j), None, width=0.6) for k, i, j in _all_weights(sizes)]
    title = f"fully connected MLP {_arrows(sizes)}: {len(edges)} weights"
    legend: list[tuple[LegendKey, str]] = [
        ("mlp", f"weight ({len(edges)} in all)"),
        ("note", f"sizes, inputs and outputs: {_name(compiled)}'s MLP embedding"),
    ]
    nodes = _units(compiled, mlp, hidden_labels=False)
    return Diagram(f"{_name(compiled)}-mlp", nodes, edges, legend, title, curved=False, font_size=_FONT_SIZE)


def embedded_diagram(compiled: Compiled) -> Diagram:
    """The circuit inside that MLP: its masked-in weights coloured by sign, every other weight faint grey.

    `ncap-draw --embedded`; hidden units are labelled by the neuron instance they carry (a relay: the one it copies).

    Args:
        compiled: The compiled circuit, embedded by `embed_mlp`.

    Returns:
        What to draw: the MLP's units, its weights outside the circuit faint and underneath, the circuit's on top.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.mlp import embedded_diagram
        >>> diagram = embedded_diagram(ng.compile_circuit("swimmer", joints=1))
        >>> diagram.title
        'swimmer inside the MLP 3 → 4 → 2 → 1: 10 of its 22 weights carry the circuit'
        >>> [(e.u, e.v, e.sign) for e in diagram.edges if e.sign][:2], diagram.nodes[5].label.splitlines()
        ([('L0/0', 'L1/0', 'excitatory'), ('L0/0', 'L1/1', 'inhibitory')], ['b^d', '0'])
    """
    mlp = embed_mlp(compiled)
    sizes = _sizes(mlp)
    masks = [mask.tolist() for mask in _masks(mlp)]
    columns, carried = _columns(mlp), _carried(compiled)
    background: list[DiagramEdge] = []
    circuit: list[DiagramEdge] = []
    for k, i, j in _all_weights(sizes):
        u, v = unit_id(k, i), unit_id(k + 1, j)
        if masks[k][j][i]:
            circuit.append(_circuit_weight(compiled.graph, carried[columns[k][i]], carried[columns[k + 1][j]], u, v))
        else:
            background.append(DiagramEdge(u, v, None, width=0.5, faint=True))
    total = len(circuit) + len(background)
    title = f"{_name(compiled)} inside the MLP {_arrows(sizes)}: {len(circuit)} of its {total} weights carry the circuit"
    legend: list[tuple[LegendKey, str]] = [
        *SIGN_LEGEND,
        ("fixed", "fixed weight (relay: an identity copy)"),
        ("mlp", "MLP weight outside the circuit (masked to 0)"),
        ("note", "units: the neuron instance each carries"),
    ]
    nodes = _units(compiled, mlp, hidden_labels=True)
    return Diagram(f"{_name(compiled)}-embedded", nodes, background + circuit, legend, title, curved=False, font_size=_FONT_SIZE)


def _circuit_weight(graph: nx.DiGraph, pre_node: str, post_node: str, u: str, v: str) -> DiagramEdge:
    """A masked-in weight: the graph's synapse between the instances two units carry, or a relay (the same one)."""
    if pre_node == post_node:
        return DiagramEdge(u, v, "excitatory", dashed=True)
    data = graph.edges[pre_node, post_node]
    return DiagramEdge(u, v, data["sign"], dashed=data["group"] is None)


def _units(compiled: Compiled, mlp: EmbeddedMLP, hidden_labels: bool) -> list[DiagramNode]:
    """One column per layer, centred on y = 0; hidden units labelled by what they carry if asked."""
    columns, carried = _columns(mlp), _carried(compiled)
    nodes = []
    for k, column in enumerate(columns):
        shape: Shape = "box" if k == 0 else "doublecircle" if k == len(columns) - 1 else "circle"
        labelled = hidden_labels or shape != "circle"
        for i, unit in enumerate(column):
            y = ((len(column) - 1) / 2 - i) * _ROW_INCHES
            label = _unit_label(compiled.graph, unit, carried[unit]) if labelled and unit is not None else ""
            nodes.append(DiagramNode(unit_id(k, i), label, k * _COLUMN_INCHES, y, shape, unit or "unused unit"))
    return nodes


def _unit_label(graph: nx.DiGraph, unit: str, node: str) -> str:
    return node_label(graph, node) + ("\nrelay" if node != unit else "")


def _carried(compiled: Compiled) -> dict[str, str]:
    """The neuron instance each unit carries (the plan's record): itself, or the one a relay copies."""
    plan = compiled.plan
    return {i.node: i.node for i in plan.inputs} | {
        unit: node for layer in plan.layers for unit, node in zip(layer.units, layer.carries, strict=True)}


def _columns(mlp: EmbeddedMLP) -> list[list[str | None]]:
    return [list(mlp.input_names), *mlp.unit_names, list(mlp.output_names)]


def _linears(mlp: EmbeddedMLP) -> list[nn.Linear]:
    return [layer for layer in mlp if isinstance(layer, nn.Linear)]


def _sizes(mlp: EmbeddedMLP) -> list[int]:
    linears = _linears(mlp)
    return [linears[0].in_features, *(linear.out_features for linear in linears)]


def _masks(mlp: EmbeddedMLP) -> list[Tensor]:
    """Each layer's (out, in) weight mask, as the embedding registered it."""
    return [linear.parametrizations.weight[0].mask for linear in _linears(mlp)]


def _all_weights(sizes: list[int]) -> Iterator[tuple[int, int, int]]:
    """(layer, input unit, output unit) for every weight of the fully connected MLP."""
    for k in range(len(sizes) - 1):
        for j in range(sizes[k + 1]):
            for i in range(sizes[k]):
                yield k, i, j


def _arrows(sizes: list[int]) -> str:
    return " \u2192 ".join(map(str, sizes))


def _name(compiled: Compiled) -> str:
    return compiled.graph.graph.get("circuit", "circuit")
