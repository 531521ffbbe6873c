"""The instanced circuit: typed records for one body, the compiler's intermediate representation.

A circuit spec says what a *class* of neurons is and how classes connect; instancing it for a body of
`joints` joints gives the tables here (as flyvis's node and edge tables, one dataclass per kind as NIR's):
a `Neuron` per neuron instance, a `ChemicalSynapse` per directed synapse, a `GapJunction` per electrically
coupled pair. Synapses name their neurons by position in `Instance.neurons`; a neuron's identity is its
class and unit (a joint, a cell, or none), and `Neuron.id` (`b_d[3]`) is only how it is written.

`Instance.to_dict` / `from_dict` round-trip through plain data; `to_networkx` is the view that graph
algorithms, exports (node-link JSON, GraphML, dot) and the drawings read, with each learnable synapse's
parameter written on it when the parameters are given. Nothing writes into an instance.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from functools import cached_property
from typing import Any, Protocol

import networkx as nx

__all__ = ["ChemicalSynapse", "GapJunction", "Instance", "Neuron", "Parameter", "Unit"]

Unit = int | str | None  # a joint, a cell of a single class with cells, or None for a single neuron


@dataclass(frozen=True)
class Neuron:
    """One neuron instance: its class's properties, where it sits, and (an input) where its value comes from.

    Attributes:
        cls: Its class's name.
        unit: The joint of a per-joint class, a cell of a single class with cells, else None.
        role: 'input', 'hidden' or 'output'.
        activation: Its class's activation.
        joint: The body joint it belongs to (per-joint classes).
        bias: Added to its summed input.
        side: 'dorsal' or 'ventral', or None.
        label: The name drawings show.
        module: The module it belongs to, or None.
        cells: The cells from data binned to this unit.
        source: An input's source: 'joint_angle', 'oscillator' or 'control'.
        signal: A control input's signal.
        period: An oscillator's period in control steps.
        phase: An oscillator's half: 'dorsal' or 'ventral'.
        tau: A leaky neuron's time constant (seconds) or the positive group that learns it; None: memoryless.
        rest: A leaky neuron's resting level.

    Examples:
        >>> import ncap_graph as ng
        >>> neuron = ng.instantiate(ng.load_circuit("swimmer"), joints=5).neuron("q[2]")
        >>> neuron.id, neuron.cls, neuron.joint, neuron.source
        ('q[2]', 'q', 2, 'joint_angle')
    """

    cls: str
    unit: Unit  # the joint of a per-joint class, a cell of a single class with cells, else None
    role: str  # input | hidden | output
    activation: str
    joint: int | None = None  # the body joint it belongs to (per-joint classes)
    bias: float = 0.0
    side: str | None = None  # dorsal | ventral
    label: str | None = None
    module: str | None = None
    cells: tuple[str, ...] = ()  # cells from data binned to this unit
    source: str | None = None  # an input's: joint_angle | oscillator | control
    signal: str | None = None  # a control input's signal
    period: int | None = None  # an oscillator's period in control steps
    phase: str | None = None  # an oscillator's half: dorsal | ventral
    tau: float | str | None = None  # a leaky neuron's time constant (seconds) or the positive group that learns it
    rest: float = 0.0  # a leaky neuron's resting level

    @property
    def id(self) -> str:
        """The neuron as the graph and drawings write it: `cls`, or `cls[unit]` (`b_d[3]`)."""
        return self.cls if self.unit is None else f"{self.cls}[{self.unit}]"

    @property
    def stateful(self) -> bool:
        """A leaky neuron with a time constant; the others are memoryless."""
        return self.tau is not None


@dataclass(frozen=True)
class ChemicalSynapse:
    """A directed synapse pre -> post; its weight is `scale` times a fixed `weight` or its group's parameter.

    Attributes:
        pre: The presynaptic neuron, an index into `Instance.neurons`.
        post: The postsynaptic neuron, an index into `Instance.neurons`.
        declaration: The index of the spec's synapse that made it.
        sign: The declared sign: 'excitatory', 'inhibitory' or 'unsigned'.
        group: The parameter group it learns in; None: fixed.
        weight: A fixed weight.
        scale: A fixed factor (synapse counts from data).
        delay: Control steps between the pre neuron's value and the post neuron reading it.
        note: Free text from the declaration.
        module: The module it belongs to, or None.
        gains: Positive groups whose parameters multiply `group`'s (factorised sharing).

    Examples:
        >>> import ncap_graph as ng
        >>> instance = ng.instantiate(ng.load_circuit("swimmer"), joints=5)
        >>> synapse = instance.synapses[0]
        >>> instance.neurons[synapse.pre].id, synapse.sign
        ('q[0]', 'excitatory')
    """

    pre: int  # index into Instance.neurons
    post: int
    declaration: int  # index of the spec's synapse that made it
    sign: str  # the declared sign: excitatory | inhibitory | unsigned
    group: str | None = None  # the parameter group it learns in; None: fixed
    weight: float | None = None  # a fixed weight
    scale: float = 1.0  # a fixed factor (synapse counts from data)
    delay: int = 0  # control steps between the pre neuron's value and the post neuron reading it
    note: str = ""
    module: str | None = None
    gains: tuple[str, ...] = ()  # positive groups whose parameters multiply `group`'s (factorised sharing)

    @property
    def groups(self) -> tuple[str, ...]:
        """The groups whose values' product the weight is (the signed one first); () for a fixed weight."""
        return () if self.group is None else (self.group, *self.gains)


@dataclass(frozen=True)
class GapJunction:
    """An electrical coupling of two neurons: undirected, of conductance `scale` times `weight` or its group's parameter.

    Attributes:
        a: One neuron, an index into `Instance.neurons`.
        b: The other neuron.
        declaration: The index of the spec's synapse that made it.
        group: The positive group of its conductance; None: fixed.
        weight: A fixed conductance.
        scale: A fixed factor (synapse counts from data).
        note: Free text from the declaration.
        module: The module it belongs to, or None.
        gains: Positive groups whose parameters multiply `group`'s.

    Examples:
        >>> import ncap_graph as ng
        >>> instance = ng.instantiate(ng.load_circuit("celegans_motor"), joints=5)
        >>> junction = instance.gap_junctions[0]
        >>> instance.neurons[junction.a].id, instance.neurons[junction.b].id, junction.group
        ('AVB[AVBL]', 'AVB[AVBR]', 'AVB_AVB_gap')
    """

    a: int  # indices into Instance.neurons
    b: int
    declaration: int
    group: str | None = None
    weight: float | None = None
    scale: float = 1.0
    note: str = ""
    module: str | None = None
    gains: tuple[str, ...] = ()

    @property
    def groups(self) -> tuple[str, ...]:
        """The groups whose values' product the weight is (the signed one first); () for a fixed weight."""
        return () if self.group is None else (self.group, *self.gains)


@dataclass(frozen=True)
class Parameter:
    """A learnable value by name, and everything it drives.

    The synapses and gap junctions whose weight is it (times their own `scale`) and the leaky neurons whose time constant it is.

    Attributes:
        name: The parameter's name: its group's, or with sharing off the group's and the instance's.
        group: The group it belongs to.
        sign: The bound on its value (the sign clamp): 'unsigned' when sign constraints are off.
        init: Its raw initial value.
        synapses: Indices into `Instance.synapses`.
        gap_junctions: Indices into `Instance.gap_junctions`.
        neurons: Indices into `Instance.neurons` (time constants).

    Examples:
        >>> import ncap_graph as ng
        >>> parameter = ng.compile_circuit("swimmer", joints=5).plan.parameters[0]
        >>> parameter.name, parameter.sign, parameter.init
        ('bneuron_prop', 'excitatory', 1.0)
    """

    name: str
    group: str
    sign: str
    init: float
    synapses: tuple[int, ...] = ()  # indices into Instance.synapses
    gap_junctions: tuple[int, ...] = ()  # indices into Instance.gap_junctions
    neurons: tuple[int, ...] = ()  # indices into Instance.neurons (time constants)

    @property
    def readers(self) -> int:
        """How many values read it."""
        return len(self.synapses) + len(self.gap_junctions) + len(self.neurons)


class _Raises(Protocol):
    def __call__(self, message: str) -> Exception: ...


@dataclass(frozen=True)
class Instance:
    """A circuit instanced for a body of `joints` joints, with `modules` on and `constants` resolved.

    Attributes:
        circuit: The circuit's name.
        joints: The body's joints.
        modules: The modules on.
        constants: Every constant as sorted (name, value) pairs.
        neurons: The neuron instances; synapses name them by position here.
        synapses: The chemical synapses.
        gap_junctions: The gap junctions.
        declarations: The spec's synapses in force (their module on).
        index: Each neuron's position in `neurons` by id (made from `neurons`, not passed).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.ir import Instance
        >>> instance = ng.instantiate(ng.load_circuit("swimmer"), joints=5)
        >>> Instance.from_dict(instance.to_dict()) == instance
        True
        >>> instance.graph.number_of_nodes() == len(instance.neurons)
        True
    """

    circuit: str
    joints: int
    modules: tuple[str, ...]
    constants: tuple[tuple[str, int], ...]
    neurons: tuple[Neuron, ...]
    synapses: tuple[ChemicalSynapse, ...] = ()
    gap_junctions: tuple[GapJunction, ...] = ()
    declarations: tuple[int, ...] = ()  # the spec's synapses in force (their module on)
    index: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "index", {n.id: k for k, n in enumerate(self.neurons)})

    def neuron(self, id: str) -> Neuron:  # noqa: A002 - a neuron's id
        """The neuron with this id (`b_d[3]`).

        Args:
            id: The neuron's id: `cls`, or `cls[unit]`.

        Returns:
            The neuron instance.

        Raises:
            KeyError: No neuron has that id.
        """
        return self.neurons[self.index[id]]

    @cached_property
    def graph(self) -> nx.DiGraph:
        """The bare networkx view (`to_networkx()`), built once for the checks and the plan that read it: read it only."""
        return self.to_networkx()

    def validate(self, error: _Raises = ValueError) -> None:
        """Structural checks: ids unique, every index in range, no synapse declared twice, no self-coupling.

        Args:
            error: Makes the error to raise from a message (ValueError; a caller's located error).

        Raises:
            ValueError: A check fails (or whatever `error` makes).

        Examples:
            >>> import dataclasses
            >>> import ncap_graph as ng
            >>> instance = ng.instantiate(ng.load_circuit("swimmer"), joints=5)
            >>> instance.validate()
            >>> dataclasses.replace(instance, synapses=instance.synapses * 2).validate()
            Traceback (most recent call last):
            ...
            ValueError: synapses[50]: q[0] -> q_d[0] appears twice
        """
        if len(self.index) != len(self.neurons):
            raise error("two neurons share an id")
        n = len(self.neurons)
        seen: set[tuple[int, int]] = set()
        for k, s in enumerate(self.synapses):
            if not (0 <= s.pre < n and 0 <= s.post < n):
                raise error(f"synapses[{k}] names a neuron out of range")
            if (s.pre, s.post) in seen:
                raise error(f"synapses[{k}]: {self.neurons[s.pre].id} -> {self.neurons[s.post].id} appears twice")
            seen.add((s.pre, s.post))
            if (s.group is None) == (s.weight is None):
                raise error(f"synapses[{k}] needs exactly one of a group and a fixed weight")
        pairs: set[frozenset[int]] = set()
        for k, g in enumerate(self.gap_junctions):
            if not (0 <= g.a < n and 0 <= g.b < n) or g.a == g.b:
                raise error(f"gap_junctions[{k}] couples no two neurons")
            if frozenset((g.a, g.b)) in pairs:
                raise error(f"gap_junctions[{k}] couples a pair twice")
            pairs.add(frozenset((g.a, g.b)))

    def to_dict(self) -> dict[str, Any]:
        """Plain data (lists, dicts, strings, numbers); `Instance.from_dict` gives back an equal instance.

        Returns:
            Every field by name, each record as a dict of its fields.
        """
        return {
            "circuit": self.circuit,
            "joints": self.joints,
            "modules": list(self.modules),
            "constants": dict(self.constants),
            "neurons": [_record(n) for n in self.neurons],
            "synapses": [_record(s) for s in self.synapses],
            "gap_junctions": [_record(g) for g in self.gap_junctions],
            "declarations": list(self.declarations),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Instance:
        """The instance `to_dict` wrote.

        Args:
            data: Plain data as `to_dict` writes it.

        Returns:
            The instance.
        """
        return cls(
            circuit=data["circuit"],
            joints=data["joints"],
            modules=tuple(data["modules"]),
            constants=tuple(sorted(data["constants"].items())),
            neurons=tuple(Neuron(**{**n, "cells": tuple(n.get("cells", ()))}) for n in data["neurons"]),
            synapses=tuple(ChemicalSynapse(**{**s, "gains": tuple(s.get("gains", ()))}) for s in data["synapses"]),
            gap_junctions=tuple(GapJunction(**{**g, "gains": tuple(g.get("gains", ()))}) for g in data["gap_junctions"]),
            declarations=tuple(data["declarations"]),
        )

    def to_networkx(self, parameters: Sequence[Parameter] = ()) -> nx.DiGraph:
        """The instance as a networkx graph for algorithms and export.

        A node per neuron (keyed by id, its fields as attributes, the class as `cls`), an edge per chemical synapse (`synapse` =
        its declaration), and the gap junctions (undirected) as dicts in `graph["gap_junctions"]`. With `parameters`, every
        learnable synapse and gap junction names its `parameter`, every learnt time constant its `tau_parameter`, and a synapse's
        `sign` is its parameter's (unsigned when sign constraints are off).

        Args:
            parameters: The compiled plan's parameters (`Compiled.plan.parameters`); none: the bare structure.

        Returns:
            A new graph (`Compiled.graph` is this with the compiled parameters).

        Examples:
            >>> import ncap_graph as ng
            >>> compiled = ng.compile_circuit("swimmer", joints=5)
            >>> graph = compiled.instance.to_networkx(compiled.plan.parameters)
            >>> edge = graph.edges["b_d[0]", "m_d[0]"]
            >>> edge["parameter"], edge["sign"], graph.nodes["b_d[0]"]["activation"]
            ('muscle_ipsi', 'excitatory', 'graded')
        """
        by_synapse: dict[int, list[Parameter]] = {}
        by_gap: dict[int, list[Parameter]] = {}
        by_neuron = {}
        for p in parameters:
            for k in p.synapses:
                by_synapse.setdefault(k, []).append(p)
            for k in p.gap_junctions:
                by_gap.setdefault(k, []).append(p)
            by_neuron |= dict.fromkeys(p.neurons, p)
        ids = [n.id for n in self.neurons]
        graph = nx.DiGraph(circuit=self.circuit, joints=self.joints, modules=sorted(self.modules),
                           constants=dict(self.constants), synapses=list(self.declarations), gap_junctions=[])
        for k, n in enumerate(self.neurons):
            attrs = {key: getattr(n, key) for key in _NODE_KEYS}
            if k in by_neuron:
                attrs["tau_parameter"] = by_neuron[k].name
            graph.add_node(ids[k], **attrs)
        for k, s in enumerate(self.synapses):
            attrs = {"synapse": s.declaration, "group": _product(s.groups), "weight": s.weight, "scale": s.scale,
                     "sign": s.sign, "note": s.note, "delay": s.delay, "module": s.module}
            if k in by_synapse:
                ordered = _ordered(by_synapse[k], s.groups)
                attrs.update(parameter=_product([p.name for p in ordered]), sign=ordered[0].sign)
            graph.add_edge(ids[s.pre], ids[s.post], **attrs)
        for k, g in enumerate(self.gap_junctions):
            junction = {"a": ids[g.a], "b": ids[g.b], "synapse": g.declaration, "group": _product(g.groups),
                        "weight": g.weight, "scale": g.scale, "note": g.note, "module": g.module}
            if k in by_gap:
                junction["parameter"] = _product([p.name for p in _ordered(by_gap[k], g.groups)])
            graph.graph["gap_junctions"].append(junction)
        return graph


# a node's attributes in the order exports write them
_NODE_KEYS = ("cls", "joint", "cells", "role", "activation", "bias", "side", "label", "module", "source", "signal", "period",
              "phase", "tau", "rest")


def _record(record: Any) -> dict[str, Any]:
    d = asdict(record)
    for key in ("cells", "gains"):
        if key in d:
            d[key] = list(d[key])
    return d


def _product(names: Sequence[str]) -> str | None:
    """A weight's groups or parameters as the graph views write them: `a`, or `a*b` for a product; None: fixed."""
    return "*".join(names) or None


def _ordered(parameters: list[Parameter], groups: Sequence[str]) -> list[Parameter]:
    """The parameters of one weight in the order of its groups (the signed group's first)."""
    order = {name: k for k, name in enumerate(groups)}
    return sorted(parameters, key=lambda p: order.get(p.group, len(order)))
