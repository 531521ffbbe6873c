"""The instanced graph as JSON (node-link), GraphML (Cytoscape, Gephi) or Graphviz DOT text, for other tools to read."""

from __future__ import annotations

import io
import json
from collections.abc import Mapping
from typing import Any

import networkx as nx

__all__ = ["graph_to_dot", "graph_to_graphml", "graph_to_json"]


def graph_to_json(graph: nx.DiGraph) -> str:
    """The graph as node-link JSON (networkx's), values it cannot write as text.

    Args:
        graph: The instanced graph (`Compiled.graph`, or `Instance.to_networkx`).

    Returns:
        The JSON text (`networkx.node_link_graph` reads it back, with `edges="edges"`).

    Examples:
        >>> import json
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.export import graph_to_json
        >>> data = json.loads(graph_to_json(ng.compile_circuit("swimmer", joints=5).graph))
        >>> sorted(data), data["nodes"][0]["id"]
        (['directed', 'edges', 'graph', 'multigraph', 'nodes'], 'q[0]')
    """
    data = nx.node_link_data(graph, edges="edges")
    return json.dumps(data, indent=1, default=str)


def graph_to_dot(graph: nx.DiGraph) -> str:
    """Plain DOT.

    One node per neuron instance, edges coloured by sign and labelled by parameter; gap junctions as green lines without
    arrowheads.

    Args:
        graph: The instanced graph (`Compiled.graph`, or `Instance.to_networkx`).

    Returns:
        The DOT text, for `dot -Tsvg` and other Graphviz tools.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.export import graph_to_dot
        >>> lines = graph_to_dot(ng.compile_circuit("swimmer", joints=2).graph).splitlines()
        >>> lines[0], lines[2]
        ('digraph "swimmer" {', '  "q[0]" [shape=box, class="q"];')
        >>> [line for line in lines if line.startswith('  "osc_d" ->')]
        ['  "osc_d" -> "b_d[0]" [color="#0072B2", arrowhead=normal, label="bneuron_osc"];']
    """
    colour = {"excitatory": "#0072B2", "inhibitory": "#D55E00", "unsigned": "#555555"}
    head = {"excitatory": "normal", "inhibitory": "tee", "unsigned": "dot"}
    lines = [f"digraph {_quote(graph.graph.get('circuit', 'circuit'))} {{", "  rankdir=LR;"]
    for node, data in graph.nodes(data=True):
        shape = {"input": "box", "output": "doublecircle"}.get(data["role"], "circle")
        lines.append(f"  {_quote(node)} [shape={shape}, class={_quote(data['cls'])}];")
    for u, v, data in graph.edges(data=True):
        label = _scaled(data, data.get("parameter") or (f"{data['weight']:+g}" if data["weight"] is not None else data["group"]))
        style = ", style=dashed" if data["group"] is None else ""
        lines.append(
            f"  {_quote(u)} -> {_quote(v)} [color={_quote(colour[data['sign']])}, "
            f"arrowhead={head[data['sign']]}, label={_quote(label)}{style}];"
        )
    for gap in graph.graph.get("gap_junctions", []):  # undirected: one line, no arrowheads
        label = _scaled(gap, gap.get("parameter") or (f"{gap['weight']:g}" if gap["weight"] is not None else gap["group"]))
        lines.append(f"  {_quote(gap['a'])} -> {_quote(gap['b'])} [dir=none, color=\"#009E73\", label={_quote(label)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def graph_to_graphml(graph: nx.DiGraph) -> str:
    """GraphML with one edge per chemical synapse and one per gap junction.

    Chemical edges have `kind: chemical`, gap junctions `kind: electrical` and `directed: false`; attributes that GraphML
    cannot hold (lists, nothing) become text or are left out.

    Args:
        graph: The instanced graph (`Compiled.graph`, or `Instance.to_networkx`).

    Returns:
        The GraphML text, UTF-8 XML.

    Examples:
        >>> import io
        >>> import networkx as nx
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.export import graph_to_graphml
        >>> text = graph_to_graphml(ng.compile_circuit("swimmer", joints=2).graph)
        >>> read = nx.read_graphml(io.StringIO(text))
        >>> read.number_of_nodes(), read.number_of_edges(), read.edges["osc_d", "b_d[0]"]["kind"]
        (18, 20, 'chemical')
    """
    out = nx.MultiDiGraph(**_plain(graph.graph, skip=("gap_junctions", "synapses")))
    for node, data in graph.nodes(data=True):
        out.add_node(node, **_plain(data))
    for u, v, data in graph.edges(data=True):
        out.add_edge(u, v, kind="chemical", directed=True, **_plain(data))
    for gap in graph.graph.get("gap_junctions", []):
        out.add_edge(gap["a"], gap["b"], kind="electrical", directed=False, sign="electrical",
                     **_plain(gap, skip=("a", "b")))
    buffer = io.BytesIO()
    nx.write_graphml(out, buffer, encoding="utf-8")
    return buffer.getvalue().decode("utf-8")


def _plain(data: Mapping[str, Any], skip: tuple[str, ...] = ()) -> dict[str, Any]:
    plain: dict[str, Any] = {}
    for key, value in data.items():
        if key in skip or value is None:
            continue
        if isinstance(value, list | tuple | set | frozenset):
            value = ",".join(map(str, value))
        plain[key] = value if isinstance(value, bool | int | float | str) else str(value)
    return plain


def _scaled(data: Mapping[str, Any], label: object) -> str:
    """A weight from data reads 'count x strength'."""
    scale = data.get("scale", 1.0)
    return str(label) if scale == 1.0 else f"{scale:g}×{label}"


def _quote(text: object) -> str:
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'
