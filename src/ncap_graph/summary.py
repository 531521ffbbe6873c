"""The human-readable summary that `ncap-compile` prints."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from itertools import pairwise

from .compiler import Compiled


def format_table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    cells = [[str(h) for h in headers]] + [[str(c) for c in row] for row in rows]
    widths = [max(len(row[k]) for row in cells) for k in range(len(headers))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip() for row in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def summary(compiled: Compiled) -> str:
    circuit, options, graph, plan, module = compiled.circuit, compiled.options, compiled.graph, compiled.plan, compiled.module
    on_off = {True: "on", False: "off"}
    constants = " · ".join(f"{k} {v}" for k, v in options.constants)
    parts = [
        f"circuit  {circuit.name}" + (f"  ({circuit.file})" if circuit.file else ""),
        f"options  joints {options.joints}"
        + (f" · {constants}" if constants else "")
        + f" · modules {', '.join(options.modules) or 'none'} · weight sharing {on_off[options.weight_sharing]}"
        + f" · sign constraints {on_off[options.sign_constraints]} · init {options.init} · seed {options.seed}",
        "",
    ]
    counts = Counter(d["cls"] for _, d in graph.nodes(data=True))
    neuron_rows = [
        (n.name, n.role, "joint" if n.per_joint else "single", n.activation, f"{n.bias:g}" if n.bias else "", counts[n.name])
        for n in circuit.neurons
        if counts[n.name]
    ]
    neuron_rows.append(("total", "", "", "", "", graph.number_of_nodes()))
    parts += [format_table(("neuron class", "role", "per", "activation", "bias", "instances"), neuron_rows), ""]
    fixed = sum(1 for *_, d in graph.edges(data=True) if d["group"] is None)
    parts += [f"synapses  {graph.number_of_edges()}  ({fixed} fixed, {graph.number_of_edges() - fixed} learnable)", ""]
    weights = module.named_weights()
    param_rows = [(p.name, p.group, p.sign, f"{weights[p.name]:+.4g}", p.synapses) for p in plan.parameters]
    parts += [format_table(("parameter", "group", "sign", "value", "synapses"), param_rows)]
    parts += [f"learnable parameters  {len(plan.parameters)}", ""]
    layer_rows = [
        (
            k + 1,
            layer.shape[0],
            layer.relays,
            layer.shape[1],
            len(layer.slots),
            f"{100 * layer.density:.1f}%",
            {"sparse": "sparse (CSR)", "dense": "dense (masked)"}[module.execution[k]],
        )
        for k, layer in enumerate(plan.layers)
    ]
    parts += [format_table(("layer", "units", "relays", "fan-in", "synapses", "density", "execution"), layer_rows), ""]
    sizes = [len(plan.inputs)] + [layer.shape[0] for layer in plan.layers[:-1]] + [len(plan.outputs)]
    dense = sum(a * b + b for a, b in pairwise(sizes))
    parts.append(
        f"MLP embedding  {' -> '.join(map(str, sizes))}  ({len(sizes) - 2} hidden layers; "
        f"{dense} dense weights and biases hold the circuit's {sum(len(layer.slots) for layer in plan.layers)} synapses)"
    )
    parts += [f"warning: {w}" for w in compiled.warnings]
    return "\n".join(parts) + "\n"
