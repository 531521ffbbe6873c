"""Instantiate a circuit spec for a body: the typed instanced circuit of `ir`, and its checks."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping

import networkx as nx

from ..language.errors import CircuitError, CircuitWarning
from ..language.spec import Circuit, IndexMap, NeuronClass, Synapse
from ..plumbing import Location, did_you_mean
from .ir import ChemicalSynapse, GapJunction, Instance, Neuron, Unit

__all__ = ["check_graph", "instantiate", "joint_of", "resolve_constants", "resolve_modules"]


def node_id(cls: NeuronClass, unit: Unit) -> str:
    """A neuron instance's id as the graph and drawings write it: `cls`, or `cls[unit]`."""
    return cls.name if unit is None else f"{cls.name}[{unit}]"


def units(cls: NeuronClass, joints: int) -> list[Unit]:
    """A class's units: one per joint, one per cell (a single class with cells), or one."""
    if cls.per_joint:
        return list(range(joints))
    return [cell for cell, _ in cls.cells] or [None]


def joint_of(position: float, joints: int) -> int:
    """The joint whose stretch of the body (head 0, tail 1, in equal parts) holds a cell at `position`.

    How a per-joint class's cells from data are binned to its units.

    Args:
        position: The cell's place along the body, head 0 to tail 1.
        joints: The body's joints.

    Returns:
        The joint's index, 0 to `joints - 1` (the tail end, 1, is in the last).

    Examples:
        >>> from ncap_graph.compiler.instance import joint_of
        >>> [joint_of(position, 5) for position in (0.0, 0.199, 0.2, 0.99, 1.0)]
        [0, 0, 1, 4, 4]
    """
    return min(int(position * joints), joints - 1)


def resolve_modules(circuit: Circuit, modules: Iterable[str] | Mapping[str, bool] | None) -> frozenset[str]:
    """Modules switched on: the defaults, changed by `modules`.

    `modules` is a list of names to switch on (a leading '-' switches one off; an unambiguous
    prefix such as 'speed' for 'speed_control' is enough) or a mapping of name to on/off.

    Args:
        circuit: The spec whose modules these are.
        modules: Names to switch on ('-name' off), or a name -> on mapping; None: the defaults.

    Returns:
        The names of the modules on.

    Raises:
        CircuitError: A name (or prefix) is no module's, or is the prefix of several.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.instance import resolve_modules
        >>> swimmer = ng.load_circuit("swimmer")
        >>> sorted(resolve_modules(swimmer, ["speed", "-head_oscillators"]))
        ['proprioception', 'speed_control']
        >>> resolve_modules(swimmer, ["sped"])
        Traceback (most recent call last):
        ...
        ncap_graph.language.errors.CircuitError: ...swimmer.yaml: modules: unknown module 'sped' (did you mean 'speed_control'?)
    """
    enabled = {m.name for m in circuit.modules if m.default}
    names = [m.name for m in circuit.modules]
    items = modules.items() if isinstance(modules, Mapping) else ((m.lstrip("-"), not m.startswith("-")) for m in modules or ())
    for raw, on in items:
        matches = [n for n in names if n == raw] or [n for n in names if n.startswith(raw)]
        if len(matches) != 1:
            hint = f"ambiguous: {', '.join(matches)}" if matches else did_you_mean(raw, names)
            raise CircuitError(Location(circuit.file, None, "modules"), f"unknown module '{raw}'", hint)
        (enabled.add if on else enabled.discard)(matches[0])
    return frozenset(enabled)


def resolve_constants(circuit: Circuit, overrides: Mapping[str, int] | None = None) -> dict[str, int]:
    """The circuit's constants with `overrides` applied, each override a known name and a count >= 0.

    Args:
        circuit: The spec whose constants these are.
        overrides: New values by name; None: none.

    Returns:
        Every constant by name.

    Raises:
        CircuitError: An override names no constant, or is not an integer >= 0.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.instance import resolve_constants
        >>> resolve_constants(ng.load_circuit("swimmer"), {"turn_joints": 2})
        {'oscillator_period': 60, 'turn_joints': 2}
    """
    constants = dict(circuit.constants)
    for key, value in (overrides or {}).items():
        if key not in constants:
            raise CircuitError(
                Location(circuit.file, None, "constants"), f"unknown constant '{key}'", did_you_mean(key, constants)
            )
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise CircuitError(
                Location(circuit.file, None, f"constants.{key}"), f"expected a non-negative integer, got {value!r}"
            )
        constants[key] = value
    return constants


def instantiate(
    circuit: Circuit,
    joints: int,
    modules: Iterable[str] | Mapping[str, bool] | None = None,
    constants: Mapping[str, int] | None = None,
) -> Instance:
    """The instanced circuit for a body with `joints` joints (see `ir`): drawing and compiling read this.

    Args:
        circuit: The validated spec.
        joints: The body's joints (at least 1).
        modules: Modules to switch on or off, as for `compile_circuit`.
        constants: Values for the circuit's constants, by name.

    Returns:
        A neuron per instance of every class in force, a chemical synapse per directed pair that an index map connects, a gap
        junction per electrically coupled pair.

    Raises:
        CircuitError: `joints` is not a positive integer, or a module or constant is unknown or invalid.

    Examples:
        >>> import ncap_graph as ng
        >>> ng.instantiate(ng.load_circuit("swimmer"), joints=5).neuron("q[0]").role
        'input'
    """
    if not isinstance(joints, int) or joints < 1:
        raise CircuitError(Location(circuit.file, None, "joints"), f"joints must be a positive integer, got {joints!r}")
    enabled = resolve_modules(circuit, modules)
    values = resolve_constants(circuit, constants)
    live = {n.name: n for n in circuit.neurons if n.module is None or n.module in enabled}
    neurons = [neuron for cls in live.values() for neuron in _neurons(circuit, cls, joints, values)]
    index = {n.id: k for k, n in enumerate(neurons)}
    in_force = [(k, syn) for k, syn in enumerate(circuit.synapses)
                if syn.pre in live and syn.post in live and (syn.module is None or syn.module in enabled)]
    synapses: dict[tuple[int, int], ChemicalSynapse] = {}
    gaps: dict[frozenset[int], GapJunction] = {}
    pairs = {k: _index_pairs(circuit, syn, live[syn.pre], live[syn.post], joints, values) for k, syn in in_force}
    for k, syn in in_force:
        pre, post = live[syn.pre], live[syn.post]
        for a, b, count in pairs[k]:
            u, v = index[node_id(pre, a)], index[node_id(post, b)]
            scale = syn.scale * (count / max(len(neurons[v].cells), 1) if syn.map.normalize else count)
            module = syn.module or post.module or pre.module
            where = syn.located(circuit.file, f"synapses[{k}]")
            if syn.kind == "electrical":
                if u != v or syn.map.kind != "contacts":  # cells binned to one unit share its potential: no current
                    _add_gap_junction(gaps, where, neurons, GapJunction(u, v, k, syn.group, syn.weight, scale, syn.note,
                                                                        syn.module or neurons[u].module or neurons[v].module,
                                                                        syn.gains))
                continue
            if (u, v) in synapses:
                raise CircuitError(where, f"synapse {neurons[u].id} -> {neurons[v].id} is declared twice",
                                   f"also by synapses[{synapses[u, v].declaration}]")
            sign = circuit.group(syn.group).sign if syn.group else syn.resolved_sign
            synapses[u, v] = ChemicalSynapse(u, v, k, sign, syn.group, syn.weight, scale, syn.delay, syn.note, module,
                                             syn.gains)
    return Instance(circuit.name, joints, tuple(sorted(enabled)), tuple(sorted(values.items())), tuple(neurons),
                    tuple(synapses.values()), tuple(gaps.values()), tuple(k for k, _ in in_force))


def _neurons(circuit: Circuit, cls: NeuronClass, joints: int, constants: Mapping[str, int]) -> list[Neuron]:
    """A class's instances: one per joint, one per cell (a single class with cells), or one."""
    binned: dict[Unit, list[str]] = {}
    for cell, position in cls.cells:
        binned.setdefault(joint_of(position, joints) if cls.per_joint else cell, []).append(cell)
    source = cls.source
    period = None if source is None else source.period
    if isinstance(period, str):  # a constant, whose value is known only now (a literal was checked as the file loaded)
        period = constants[source.period]
        if period < 2:
            raise CircuitError(cls.located(circuit.file, f"neurons.{cls.name}", "period"),
                               f"an oscillator period must be at least 2 steps; the constant {source.period} is {period}",
                               f"set {source.period} to 2 or more")
    return [Neuron(cls=cls.name, unit=unit, role=cls.role, activation=cls.activation,
                   joint=unit if cls.per_joint else None, bias=cls.bias, side=cls.side, label=cls.label, module=cls.module,
                   cells=tuple(binned.get(unit, ())), source=None if source is None else source.kind,
                   signal=None if source is None else source.signal, period=period,
                   phase=None if source is None else source.phase, tau=cls.tau, rest=cls.rest)
            for unit in units(cls, joints)]


def _add_gap_junction(gaps: dict[frozenset[int], GapJunction], where: Location, neurons: list[Neuron],
                      junction: GapJunction) -> None:
    a, b = neurons[junction.a].id, neurons[junction.b].id
    if a == b:
        raise CircuitError(where, f"the gap junction couples {a} to itself", "use another index map, such as 'previous'")
    pair = frozenset((junction.a, junction.b))
    if pair in gaps:
        raise CircuitError(where, f"gap junction {a} -- {b} is declared twice", f"also by synapses[{gaps[pair].declaration}]")
    gaps[pair] = junction


def is_stateful(graph: nx.DiGraph) -> bool:
    """Whether compiling this graph needs a state: a leaky neuron or a delayed synapse."""
    return any(d["tau"] is not None for _, d in graph.nodes(data=True)) or any(
        d["delay"] for _, _, d in graph.edges(data=True))


def within_step(graph: nx.DiGraph) -> nx.DiGraph:
    """The synapses that act within a substep.

    Not delayed, and not out of a stateful neuron (whose output is read from the previous substep). A cycle of these is what no
    order of evaluation can satisfy.
    """
    if not is_stateful(graph):
        return graph
    step = nx.DiGraph()
    step.add_nodes_from(graph)
    step.add_edges_from((u, v) for u, v, d in graph.edges(data=True) if not d["delay"] and graph.nodes[u]["tau"] is None)
    return step


def _index_pairs(
    circuit: Circuit, syn: Synapse, pre: NeuronClass, post: NeuronClass, joints: int, constants: Mapping[str, int]
) -> list[tuple[Unit, Unit, float]]:
    """(pre unit, post unit, scale) of a synapse's instances; the scale is 1 but for contacts, whose counts it sums."""
    m: IndexMap = syn.map
    pre_idx, post_idx = units(pre, joints), units(post, joints)
    if m.kind == "contacts":
        return _contact_pairs(m, pre, post, joints, undirected=syn.kind == "electrical")
    if m.kind == "same":
        pairs = [(i, i) for i in post_idx]
    elif m.kind == "previous":
        pairs = [(i - 1, i) for i in range(1, joints)]
    elif m.kind == "next":
        pairs = [(i + 1, i) for i in range(joints - 1)]
    elif m.kind == "head":
        pairs = [(a, 0) for a in ([0] if pre.per_joint else pre_idx)]
    elif m.kind == "first":
        count = constants[m.count] if isinstance(m.count, str) else m.count
        first = range(min(count, joints))  # a shorter body has fewer: one file serves any length
        pairs = [(i, b) for i in first for b in post_idx] if pre.per_joint else [(a, i) for a in pre_idx for i in first]
    elif m.kind == "all":
        pairs = [(a, b) for a in pre_idx for b in post_idx]
    else:
        pairs = []
        for a, b in m.pairs:
            for value, per in ((a, pre.per_joint), (b, post.per_joint)):
                if per and not -joints <= value < joints:
                    raise CircuitError(
                        syn.located(circuit.file, f"synapses[{circuit.synapses.index(syn)}]", "map.pairs"),
                        f"joint index {value} is out of range for a body with {joints} joints",
                    )
            pairs.append((a % joints if pre.per_joint else pre_idx[0], b % joints if post.per_joint else post_idx[0]))
    return [(a, b, 1.0) for a, b in pairs]


def _contact_pairs(m: IndexMap, pre: NeuronClass, post: NeuronClass, joints: int,
                   undirected: bool) -> list[tuple[Unit, Unit, float]]:
    """Contacts binned to units, the synapse counts of those that fall in the same pair summed (in the order first seen).

    An undirected pair within one class is one pair either way round; between two classes (per joint, DA[0] -- VA[1] and DA[1] --
    VA[0]) the units' order is the classes', so reversing it would name another pair.
    """
    def unit_of(cls: NeuronClass) -> dict[str, Unit]:
        return {c: joint_of(p, joints) if cls.per_joint else c for c, p in cls.cells}

    pre_unit, post_unit = unit_of(pre), unit_of(post)
    counts: dict[tuple[Unit, Unit], float] = {}
    for a, b, count in m.contacts:
        pair = (pre_unit[a], post_unit[b] if b in post_unit else pre_unit[a])  # onto the class: the cell's own joint
        if undirected and pre.name == post.name and pair[::-1] in counts:
            pair = pair[::-1]
        counts[pair] = counts.get(pair, 0.0) + count
    return [(a, b, n) for (a, b), n in counts.items()]


def check_graph(circuit: Circuit, instance: Instance, unreachable: str = "warn") -> None:
    """A cycle within a step is always an error.

    Outputs that no input or stateful neuron reaches are an error or a warning, or with `unreachable="class"` an error where no
    instance of the output class is reached. Loading a circuit checks a small body; compiling checks the body compiled for.

    Args:
        circuit: The spec, whose synapses and classes the complaints name.
        instance: The instance to check.
        unreachable: What an unreached output is: 'warn' (a `CircuitWarning`), 'error', or 'class' (see above).

    Raises:
        CircuitError: The memoryless synapses form a cycle, or an output is unreached where that is an error.

    Examples:
        >>> import dataclasses
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.instance import check_graph
        >>> from ncap_graph.language.spec import IndexMap, Synapse
        >>> swimmer = ng.load_circuit("swimmer")
        >>> check_graph(swimmer, ng.instantiate(swimmer, joints=5))
        >>> back = Synapse("m_d", "b_d", IndexMap("same"), weight=1.0)  # muscle back onto the B-neuron: a loop
        >>> looped = dataclasses.replace(swimmer, synapses=(*swimmer.synapses, back))
        >>> try:
        ...     check_graph(looped, ng.instantiate(looped, joints=5))
        ... except ng.CircuitError as error:
        ...     print(error.message)
        the synapses form a cycle of memoryless neurons: b_d[1] -> m_d[1] -> b_d[1]
    """
    graph = instance.graph
    step = within_step(graph)
    cycle = None if nx.is_directed_acyclic_graph(step) else nx.find_cycle(step)  # find_cycle alone is slow at scale
    if cycle:
        involved = sorted({graph.edges[u, v]["synapse"] for u, v in cycle})
        path = " -> ".join([u for u, _ in cycle] + [cycle[0][0]])
        where = [circuit.synapses[k].located(circuit.file, f"synapses[{k}]") for k in involved]
        others = ", ".join(_also(at, where[-1].file) for at in where[:-1])
        hint = "a cycle must pass through a stateful neuron (one with a time constant tau) or a delayed synapse (delay: 1)"
        raise CircuitError(
            where[-1],
            f"the synapses form a cycle of memoryless neurons: {path}",
            hint + ("; the cycle also runs through " + others if others else ""),
        )
    sources = [n for n, d in graph.nodes(data=True) if d["role"] == "input" or d["tau"] is not None]
    reached = _reachable(graph, sources)
    reached_classes = {graph.nodes[n]["cls"] for n in reached}
    for node, data in graph.nodes(data=True):
        if data["role"] == "output" and node not in reached:
            if unreachable == "class" and data["cls"] in reached_classes:
                continue  # a joint without cells from data: its instance is idle in this body, not the class
            cls = circuit.neuron(data["cls"])
            location = cls.located(circuit.file, f"neurons.{cls.name}")
            message = f"output {node} is reached by no input"
            if unreachable in ("error", "class"):
                raise CircuitError(location, message, "add a synapse path from an input to it")
            warnings.warn(CircuitWarning(f"{location}: {message}"), stacklevel=3)


def _also(at: Location, file: str | None) -> str:
    """Another place a message names: by key and line in the message's own file, in full in another (a base's)."""
    if at.file != file:
        return str(at)
    return f"{at.key} (line {at.line})" if at.line is not None else str(at.key)


def _reachable(graph: nx.DiGraph, sources: list[str]) -> set[str]:
    """Nodes reachable from any source: one search from all sources at once."""
    reached, frontier = set(sources), list(sources)
    while frontier:
        for succ in graph.successors(frontier.pop()):
            if succ not in reached:
                reached.add(succ)
                frontier.append(succ)
    return reached
