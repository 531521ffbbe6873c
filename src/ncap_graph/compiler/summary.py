"""The human-readable summary that `ncap-compile` prints."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from itertools import pairwise

from .pipeline import Compiled

__all__ = ["summary"]


def format_table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A plain-text table, each column as wide as its widest cell, a rule under the headers."""
    cells = [[str(h) for h in headers]] + [[str(c) for c in row] for row in rows]
    widths = [max(len(row[k]) for row in cells) for k in range(len(headers))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip() for row in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def summary(compiled: Compiled) -> str:
    """What `ncap-compile` prints: the options, the neuron classes, synapses, state, parameters, layers and the MLP.

    Args:
        compiled: The compiled circuit.

    Returns:
        Plain-text tables, one block per part, then any warnings.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.summary import summary
        >>> print(summary(ng.compile_circuit("swimmer", joints=5)))
        circuit  swimmer  (...swimmer.yaml)
        options  joints 5 · oscillator_period 60 · turn_joints 1 · modules proprioception, head_oscillators · ...
        ...
        learnable parameters  4
        ...
        MLP embedding  7 -> 12 -> 10 -> 10 -> 5  (3 hidden layers; 391 dense weights and biases hold the circuit's 52 synapses)
    """
    parts = [*_header(compiled), *_neurons(compiled), *_synapses(compiled), *_parameters(compiled), *_layers(compiled)]
    parts += [f"warning: {w}" for w in compiled.warnings]
    return "\n".join(parts) + "\n"


def _header(compiled: Compiled) -> list[str]:
    circuit, options = compiled.circuit, compiled.options
    on_off = {True: "on", False: "off"}
    constants = " · ".join(f"{k} {v}" for k, v in options.constants)
    return [
        f"circuit  {circuit.name}" + (f"  ({circuit.file})" if circuit.file else ""),
        f"options  joints {options.joints}"
        + (f" · {constants}" if constants else "")
        + f" · modules {', '.join(options.modules) or 'none'} · weight sharing {on_off[options.weight_sharing]}"
        + f" · sign constraints {on_off[options.sign_constraints]} · init {options.init} · seed {options.seed}",
        "",
    ]


def _neurons(compiled: Compiled) -> list[str]:
    instance, stateful = compiled.instance, compiled.plan.dynamics is not None
    counts = Counter(n.cls for n in instance.neurons)
    rows = [
        (n.name, n.role, "joint" if n.per_joint else "single", n.activation, f"{n.bias:g}" if n.bias else "",
         *([_tau(n.tau), f"{n.rest:g}" if n.stateful else ""] if stateful else []), counts[n.name])
        for n in compiled.circuit.neurons
        if counts[n.name]
    ]
    timed = ("tau", "rest") if stateful else ()
    rows.append(("total", "", "", "", "", *("" for _ in timed), len(instance.neurons)))
    return [format_table(("neuron class", "role", "per", "activation", "bias", *timed, "instances"), rows), ""]


def _synapses(compiled: Compiled) -> list[str]:
    """The synapse counts and, for a stateful circuit, its state and integration."""
    instance, dyn = compiled.instance, compiled.plan.dynamics
    total = len(instance.synapses)
    fixed = sum(s.group is None for s in instance.synapses)
    delayed = sum(bool(s.delay) for s in instance.synapses)
    gaps = len(instance.gap_junctions)
    parts = [f"synapses  {total}  ({fixed} fixed, {total - fixed} learnable" + (f"; {delayed} delayed" if delayed else "")
             + ")" + (f"  ·  gap junctions  {gaps}" if gaps else ""), ""]
    if dyn is not None:
        integration = dyn.integration
        parts += [f"state  {len(dyn.units)} leaky neurons + {dyn.depth} x {len(dyn.taps)} delayed values = "
                  f"{compiled.module.state_size} per sample  ·  integration {integration.method} Euler, "
                  f"{integration.substeps} substep{'s' if integration.substeps > 1 else ''} of "
                  f"{integration.timestep / integration.substeps:g} s per {integration.timestep:g} s control step", ""]
    return parts


def _parameters(compiled: Compiled) -> list[str]:
    plan, weights = compiled.plan, compiled.module.named_weights()
    rows = [(p.name, p.group, p.sign, f"{weights[p.name]:+.4g}", p.readers) for p in plan.parameters]
    # a time constant is used by neurons and a conductance by gap junctions: 'uses' counts them all
    header = ("parameter", "group", "sign", "value", "uses" if plan.dynamics is not None else "synapses")
    return [format_table(header, rows), f"learnable parameters  {len(plan.parameters)}{_by_rule(compiled)}", ""]


def _by_rule(compiled: Compiled) -> str:
    """How many parameters each sharing rule made (an imported circuit's groups say their rule), in order of count."""
    rules = Counter(compiled.circuit.group(p.group).rule or "declared" for p in compiled.plan.parameters)
    if set(rules) <= {"declared"}:
        return ""
    return "  (" + ", ".join(f"{rule} {n}" for rule, n in rules.most_common()) + ")"


def _layers(compiled: Compiled) -> list[str]:
    """The layer table, then the MLP embedding's sizes."""
    plan, module = compiled.plan, compiled.module
    execution = {"sparse": "sparse (CSR)", "dense": "dense (masked)"}
    rows = [(k + 1, layer.shape[0], layer.relays, layer.shape[1], len(layer.slots), f"{100 * layer.density:.1f}%",
             execution[module.execution[k]]) for k, layer in enumerate(plan.layers)]
    parts = [format_table(("layer", "units", "relays", "fan-in", "synapses", "density", "execution"), rows), ""]
    if plan.dynamics is not None:
        return [*parts, "MLP embedding  none: an MLP holds no state (the layers above are one substep's)"]
    sizes = [len(plan.inputs)] + [layer.shape[0] for layer in plan.layers[:-1]] + [len(plan.outputs)]
    dense = sum(a * b + b for a, b in pairwise(sizes))
    return [*parts, f"MLP embedding  {' -> '.join(map(str, sizes))}  ({len(sizes) - 2} hidden layers; "
            f"{dense} dense weights and biases hold the circuit's {sum(len(layer.slots) for layer in plan.layers)} synapses)"]


def _tau(tau: float | str | None) -> str:
    if tau is None:
        return ""
    return tau if isinstance(tau, str) else f"{tau:g} s"
