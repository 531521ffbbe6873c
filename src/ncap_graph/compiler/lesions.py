"""Lesions as data.

What is left of each synapse and gap junction when a neuron is silenced, and the `Mask` that applies it to a compiled circuit's
weights, so that many lesions are evaluated as one population.

A lesion target is a neuron: a cell from data (AVBL, VB03) or, in a class without cells, a neuron instance
(b_d[3]). The body's effectors are not targets: the classes that synapse onto an output (the muscles MD/MV of an
imported connectome, m_d/m_v of the NCAP swimmer), nor are inputs.

Silencing cell X removes X's contacts, pre or post, from every synapse and gap junction made from contacts
(`map: {contacts: ...}`): an instance synapse's weight is `scale * sum(counts)` (with `normalize`, divided by the
post unit's number of cells), so under the same learnt parameters it is multiplied by (its contact sum without X)
/ (its contact sum); the normalising cell count is kept, the unit still standing for all its cells. A unit whose
only cell is X, and a neuron instance without cells, is silenced entirely: every synapse out of it and every gap
junction of it is cut (its weight times 0), whether from data or written by hand (proprioception, a drive). Its
own drive or resting level is left as it is: a unit none of whose synapses or junctions remains reaches nothing,
so what it would output changes no other unit and no output.

The factors come from the circuit spec's contacts directly, not by compiling the circuit once per lesion; a cut
gap junction also leaves its neurons' leak without its conductance (see `weights.Mask`).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from ..language.spec import Circuit, NeuronClass
from .depths import within_step_graph
from .instance import is_stateful, joint_of, node_id
from .ir import Instance, Unit
from .plan import Plan
from .weights import Mask

__all__ = ["Factors", "Target", "lesion_mask", "lesion_targets", "silencing"]


@dataclass(frozen=True)
class Target:
    """A neuron to silence: a cell (`unit` the id of the unit it is binned to) or a neuron instance (its own id).

    Attributes:
        name: The cell (`DA1`), or the neuron instance's id (`b_d[3]`) in a class without cells.
        cls: Its class.
        unit: The id of the neuron instance that holds it (`DA[0]`); for an instance, its own id.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.lesions import lesion_targets
        >>> compiled = ng.compile_circuit("celegans_motor", joints=5)
        >>> next(t for t in lesion_targets(compiled.circuit, compiled.instance) if t.name == "DA1")
        Target(name='DA1', cls='DA', unit='DA[0]')
    """

    name: str
    cls: str
    unit: str


@dataclass(frozen=True)
class Factors:
    """Per lesion (rows), the factor on each instance synapse's weight and on each gap junction's conductance.

    Attributes:
        synapses: (lesions, len(instance.synapses)): 1 untouched, 0 cut, between them the share of its contacts left.
        gap_junctions: (lesions, len(instance.gap_junctions)), the same for the gap junctions.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.lesions import lesion_targets, silencing
        >>> compiled = ng.compile_circuit("celegans_motor", joints=5)
        >>> factors = silencing(compiled.circuit, compiled.instance, lesion_targets(compiled.circuit, compiled.instance))
        >>> factors.synapses.shape, factors.gap_junctions.shape
        ((83, 330), (83, 119))
    """

    synapses: np.ndarray  # (lesions, len(instance.synapses))
    gap_junctions: np.ndarray  # (lesions, len(instance.gap_junctions))


def lesion_targets(circuit: Circuit, instance: Instance) -> list[Target]:
    """Every neuron of the instance's hidden classes but the effectors', in the instance's order.

    Its cells where its class has cells (a unit without any is idle, not a target), else the instance itself.

    Args:
        circuit: The spec (which classes have cells).
        instance: The instance the targets are neurons of.

    Returns:
        The targets, each named by its cell or its instance id.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.lesions import lesion_mask, lesion_targets, silencing
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> targets = lesion_targets(compiled.circuit, compiled.instance)
        >>> targets[0].name, len(targets)
        ('q_d[0]', 20)
        >>> mask = lesion_mask(compiled.plan, compiled.instance, silencing(compiled.circuit, compiled.instance, targets))
        >>> len(mask.layers) == len(compiled.plan.layers)
        True
    """
    neurons = instance.neurons
    effectors = {neurons[s.pre].cls for s in instance.synapses if neurons[s.post].role == "output"}
    targets = []
    for neuron in neurons:
        if neuron.role != "hidden" or neuron.cls in effectors:
            continue
        if circuit.neuron(neuron.cls).cells:
            targets += [Target(cell, neuron.cls, neuron.id) for cell in neuron.cells]
        else:
            targets.append(Target(neuron.id, neuron.cls, neuron.id))
    return targets


def _unit_of(cls: NeuronClass, joints: int) -> dict[str, Unit]:
    """Each cell's unit, as `instance.instantiate` bins it."""
    return {c: joint_of(p, joints) if cls.per_joint else c for c, p in cls.cells}


def _contact_shares(circuit: Circuit, instance: Instance) -> tuple[dict[int, dict[str, float]], dict[int, dict[str, float]]]:
    """Per instance synapse and per gap junction made from contacts.

    Each cell's synapse count in it (a contact counts for both its cells) and, under the key '', the total.
    """
    index = instance.index
    synapse_of = {(s.pre, s.post): k for k, s in enumerate(instance.synapses)}
    gap_of = {frozenset((g.a, g.b)): k for k, g in enumerate(instance.gap_junctions)}
    synapses: dict[int, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    gaps: dict[int, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for declaration in instance.declarations:
        syn = circuit.synapses[declaration]
        if syn.map.kind != "contacts":
            continue
        pre, post = circuit.neuron(syn.pre), circuit.neuron(syn.post)
        pre_unit, post_unit = _unit_of(pre, instance.joints), _unit_of(post, instance.joints)
        for a, b, count in syn.map.contacts:
            # a contact onto the post class's name lands on the pre cell's own joint
            u, v = index[node_id(pre, pre_unit[a])], index[node_id(post, post_unit.get(b, pre_unit[a]))]
            if syn.kind == "electrical":
                if u == v:  # cells of one unit: no junction
                    continue
                shares = gaps[gap_of[frozenset((u, v))]]
            else:
                shares = synapses[synapse_of[u, v]]
            shares[""] += count
            for cell in {a} | ({b} if b in post_unit else set()):
                shares[cell] += count
    return synapses, gaps


def silencing(circuit: Circuit, instance: Instance, targets: Sequence[Target]) -> Factors:
    """The factors that silence each target in turn (one row per target; see the module docstring).

    Args:
        circuit: The spec, whose contacts give a cell's share of each synapse.
        instance: The instance the factors apply to.
        targets: The neurons to silence, one lesion each (`lesion_targets`).

    Returns:
        Per lesion, a factor on every synapse and gap junction.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.lesions import lesion_targets, silencing
        >>> compiled = ng.compile_circuit("celegans_motor", joints=5)
        >>> circuit, instance = compiled.circuit, compiled.instance
        >>> da1 = [t for t in lesion_targets(circuit, instance) if t.name == "DA1"]
        >>> factors = silencing(circuit, instance, da1)
        >>> ids = [n.id for n in instance.neurons]
        >>> kept = zip(instance.synapses, factors.synapses[0])  # the share of each synapse's contacts DA1 leaves
        >>> [(ids[s.pre], ids[s.post], round(float(f), 3)) for s, f in kept if 0 < f < 1][:2]
        [('AVA[AVAL]', 'DA[0]', 0.625), ('AVA[AVAR]', 'DA[0]', 0.818)]
    """
    row = {t.name: k for k, t in enumerate(targets)}
    synapses = np.ones((len(targets), len(instance.synapses)))
    gaps = np.ones((len(targets), len(instance.gap_junctions)))
    for factors, shares in zip((synapses, gaps), _contact_shares(circuit, instance), strict=True):
        for column, counts in shares.items():
            total = counts[""]
            for cell, count in counts.items():
                if cell in row:
                    factors[row[cell], column] = (total - count) / total
    silent: dict[int, list[int]] = defaultdict(list)  # unit -> the rows that silence it whole
    for k, target in enumerate(targets):
        unit = instance.index[target.unit]
        if instance.neurons[unit].cells in ((), (target.name,)):
            silent[unit].append(k)
    for column, s in enumerate(instance.synapses):
        synapses[silent.get(s.pre, []), column] = 0.0
    for column, g in enumerate(instance.gap_junctions):
        gaps[silent.get(g.a, []) + silent.get(g.b, []), column] = 0.0
    return Factors(synapses, gaps)


def _entry_synapses(plan: Plan, instance: Instance) -> list[tuple[list[int], list[int], list[int]]]:
    """Per layer, the (rows, cols, instance synapse) of each entry that stands for a synapse (not a relay)."""
    graph = instance.graph
    step = within_step_graph(graph)[0] if is_stateful(graph) else graph
    synapse_of = {(s.pre, s.post): k for k, s in enumerate(instance.synapses)}
    index = instance.index
    previous = [i.node for i in plan.inputs]
    out = []
    for layer in plan.layers:
        synapse_rows = len(layer.units) - layer.relays
        entries: tuple[list[int], list[int], list[int]] = ([], [], [])
        for r, c in zip(layer.rows, layer.cols, strict=True):
            if r < synapse_rows:
                u, v = step.edges[previous[c], layer.carries[r]].get("origin", (previous[c], layer.carries[r]))
                for part, value in zip(entries, (r, c, synapse_of[index[u], index[v]]), strict=True):
                    part.append(value)
        out.append(entries)
        previous = list(layer.carries)
    return out


def lesion_mask(plan: Plan, instance: Instance, factors: Factors) -> Mask:
    """The factors as a `Mask` on the compiled circuit's weights, one row per lesion.

    Args:
        plan: The compiled circuit's plan.
        instance: Its instance.
        factors: The lesions' factors (`silencing`).

    Returns:
        The mask, for `CircuitModule.population_weights` or `NumpyPopulation`: per layer (lesions, rows, columns), and for a
        circuit with gap junctions (lesions, n, n) over the state's units.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.lesions import lesion_mask, lesion_targets, silencing
        >>> compiled = ng.compile_circuit("celegans_motor", joints=5)
        >>> circuit, instance = compiled.circuit, compiled.instance
        >>> mask = lesion_mask(compiled.plan, instance, silencing(circuit, instance, lesion_targets(circuit, instance)[:4]))
        >>> [tuple(layer.shape) for layer in mask.layers], tuple(mask.gaps.shape)
        ([(4, 60, 46), (4, 44, 60)], (4, 39, 39))
    """
    lesions = len(factors.synapses)
    synapses = torch.from_numpy(factors.synapses).float()
    layers = []
    for layer, (rows, cols, columns) in zip(plan.layers, _entry_synapses(plan, instance), strict=True):
        mask = torch.ones(lesions, *layer.shape)
        mask[:, rows, cols] = synapses[:, columns]
        layers.append(mask)
    dynamics = plan.dynamics
    if dynamics is None or not dynamics.gap_slots:
        return Mask(layers)
    n = len(dynamics.units)
    gaps = torch.ones(lesions, n, n)
    junction = np.arange(len(dynamics.gap_rows)) // 2  # each junction's two directions, in `instance` order
    gaps[:, list(dynamics.gap_rows), list(dynamics.gap_cols)] = torch.from_numpy(factors.gap_junctions).float()[:, junction]
    return Mask(layers, gaps)
