"""The instanced graph as JSON (node-link) or Graphviz DOT text, for other tools to read."""

from __future__ import annotations

import json

import networkx as nx


def graph_to_json(graph: nx.DiGraph) -> str:
    data = nx.node_link_data(graph, edges="edges")
    return json.dumps(data, indent=1, default=str)


def graph_to_dot(graph: nx.DiGraph) -> str:
    """Plain DOT: one node per neuron instance, edges coloured by sign and labelled by parameter; gap junctions as
    green lines without arrowheads."""
    colour = {"excitatory": "#0072B2", "inhibitory": "#D55E00", "unsigned": "#555555"}
    head = {"excitatory": "normal", "inhibitory": "tee", "unsigned": "dot"}
    lines = [f"digraph {_quote(graph.graph.get('circuit', 'circuit'))} {{", "  rankdir=LR;"]
    for node, data in graph.nodes(data=True):
        shape = {"input": "box", "output": "doublecircle"}.get(data["role"], "circle")
        lines.append(f"  {_quote(node)} [shape={shape}, class={_quote(data['cls'])}];")
    for u, v, data in graph.edges(data=True):
        label = data.get("parameter") or (f"{data['weight']:+g}" if data["weight"] is not None else data["group"])
        style = ", style=dashed" if data["group"] is None else ""
        lines.append(
            f"  {_quote(u)} -> {_quote(v)} [color={_quote(colour[data['sign']])}, "
            f"arrowhead={head[data['sign']]}, label={_quote(label)}{style}];"
        )
    for gap in graph.graph.get("gap_junctions", []):  # undirected: one line, no arrowheads
        label = gap.get("parameter") or (f"{gap['weight']:g}" if gap["weight"] is not None else gap["group"])
        lines.append(f"  {_quote(gap['a'])} -> {_quote(gap['b'])} [dir=none, color=\"#009E73\", label={_quote(label)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _quote(text: object) -> str:
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'
