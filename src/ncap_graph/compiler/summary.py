"""The human-readable summary that `ncap-compile` prints."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from itertools import pairwise

from .pipeline import Compiled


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
    stateful = plan.dynamics is not None
    neuron_rows = [
        (n.name, n.role, "joint" if n.per_joint else "single", n.activation, f"{n.bias:g}" if n.bias else "",
         *([_tau(n.tau), f"{n.rest:g}" if n.stateful else ""] if stateful else []), counts[n.name])
        for n in circuit.neurons
        if counts[n.name]
    ]
    timed = ("tau", "rest") if stateful else ()
    neuron_rows.append(("total", "", "", "", "", *("" for _ in timed), graph.number_of_nodes()))
    parts += [format_table(("neuron class", "role", "per", "activation", "bias", *timed, "instances"), neuron_rows), ""]
    fixed = sum(1 for *_, d in graph.edges(data=True) if d["group"] is None)
    delayed = sum(1 for *_, d in graph.edges(data=True) if d["delay"])
    gaps = len(graph.graph.get("gap_junctions", []))
    parts += [f"synapses  {graph.number_of_edges()}  ({fixed} fixed, {graph.number_of_edges() - fixed} learnable"
              + (f"; {delayed} delayed" if delayed else "") + ")"
              + (f"  ·  gap junctions  {gaps}" if gaps else ""), ""]
    if stateful:
        dyn, integration = plan.dynamics, plan.dynamics.integration
        parts += [f"state  {len(dyn.units)} leaky neurons + {dyn.depth} x {len(dyn.taps)} delayed values = "
                  f"{module.state_size} per sample  ·  integration {integration.method} Euler, {integration.substeps} "
                  f"substep{'s' if integration.substeps > 1 else ''} of {integration.timestep / integration.substeps:g} s "
                  f"per {integration.timestep:g} s control step", ""]
    weights = module.named_weights()
    param_rows = [(p.name, p.group, p.sign, f"{weights[p.name]:+.4g}", p.readers) for p in plan.parameters]
    # a time constant is used by neurons and a conductance by gap junctions: 'uses' counts them all
    parts += [format_table(("parameter", "group", "sign", "value", "uses" if stateful else "synapses"), param_rows)]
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
    if stateful:
        parts.append("MLP embedding  none: an MLP holds no state (the layers above are one substep's)")
    else:
        sizes = [len(plan.inputs)] + [layer.shape[0] for layer in plan.layers[:-1]] + [len(plan.outputs)]
        dense = sum(a * b + b for a, b in pairwise(sizes))
        parts.append(
            f"MLP embedding  {' -> '.join(map(str, sizes))}  ({len(sizes) - 2} hidden layers; "
            f"{dense} dense weights and biases hold the circuit's {sum(len(layer.slots) for layer in plan.layers)} synapses)"
        )
    parts += [f"warning: {w}" for w in compiled.warnings]
    return "\n".join(parts) + "\n"


def _tau(tau: float | str | None) -> str:
    if tau is None:
        return ""
    return tau if isinstance(tau, str) else f"{tau:g} s"
