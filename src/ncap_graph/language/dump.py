"""A circuit as the plain data of its YAML file: what `Circuit.to_dict` writes, each field only where it is not its default."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .spec import Circuit, Group, NeuronClass, Synapse

__all__ = ["circuit_dict", "plain_number"]


def circuit_dict(circuit: Circuit) -> dict[str, Any]:
    """The circuit's mappings and lists, in the file format's order (see `Circuit.to_dict`).

    Args:
        circuit: The circuit.

    Returns:
        Its data; `load_circuit_data` of it gives back an equal circuit.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.language.dump import circuit_dict
        >>> data = circuit_dict(ng.load_circuit("swimmer"))
        >>> list(data)[:2], data["groups"]["muscle_ipsi"]["sign"]
        (['name', 'description'], 'excitatory')
    """
    out: dict[str, Any] = {"name": circuit.name}
    if circuit.description:
        out["description"] = circuit.description
    if circuit.reference:
        out["reference"] = circuit.reference
    if circuit.constants:
        out["constants"] = dict(circuit.constants)
    if circuit.integration != type(circuit.integration)():  # not the default integration
        out["integration"] = {"timestep": circuit.integration.timestep, "substeps": circuit.integration.substeps,
                              "method": circuit.integration.method}
    if circuit.modules:
        out["modules"] = {m.name: _compact({"default": m.default, "doc": m.doc}) for m in circuit.modules}
    out["neurons"] = {n.name: _neuron_dict(n) for n in circuit.neurons}
    if circuit.groups:
        out["groups"] = {g.name: _group_dict(g) for g in circuit.groups}
    out["synapses"] = [_synapse_dict(s) for s in circuit.synapses]
    return out


def _compact(d: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in d.items() if v not in (None, "", ())}


def _neuron_dict(n: NeuronClass) -> dict[str, Any]:
    d: dict[str, Any] = {"role": n.role}
    if n.per_joint:
        d["per"] = "joint"
    if n.role != "input":
        d["activation"] = n.activation
    if n.bias:
        d["bias"] = n.bias
    if n.source is not None:
        d["source"] = n.source.kind
        d.update(_compact({"signal": n.source.signal, "period": n.source.period, "phase": n.source.phase}))
    if n.stateful:
        d["tau"] = n.tau
        if n.rest:
            d["rest"] = n.rest
    d.update(_compact({"module": n.module, "side": n.side, "label": n.label, "doc": n.doc}))
    if n.cells:
        d["cells"] = {c: p for c, p in n.cells} if n.per_joint else [c for c, _ in n.cells]
    return d


def plain_number(x: float) -> float | int:
    """A count as written: 3, not 3.0.

    Args:
        x: The count.

    Returns:
        An int where it is a whole number, else `x`.

    Examples:
        >>> from ncap_graph.language.dump import plain_number
        >>> plain_number(3.0), plain_number(2.5)
        (3, 2.5)
    """
    return int(x) if float(x).is_integer() else x


def _group_dict(g: Group) -> dict[str, Any]:
    d: dict[str, Any] = {"sign": g.sign}
    if g.init is not None:
        d["init"] = g.init
    if g.init_range is not None:
        d["init_range"] = list(g.init_range)
    return d | _compact({"doc": g.doc, "rule": g.rule})


def _synapse_dict(s: Synapse) -> dict[str, Any]:
    d: dict[str, Any] = {"from": s.pre, "to": s.post}
    if s.kind != "chemical":
        d["kind"] = s.kind
    if s.map.kind == "first":
        d["map"] = {"first": s.map.count}
    elif s.map.kind == "pairs":
        d["map"] = {"pairs": [list(p) for p in s.map.pairs]}
    elif s.map.kind == "contacts":
        d["map"] = {"contacts": [[a, b, plain_number(n)] for a, b, n in s.map.contacts]}
        if s.map.normalize:
            d["map"]["normalize"] = True
    else:
        d["map"] = s.map.kind
    if s.group is not None:
        d["group"] = list(s.groups) if s.gains else s.group
    if s.weight is not None:
        d["weight"] = s.weight
    if s.delay:
        d["delay"] = s.delay
    if s.scale != 1.0:
        d["scale"] = s.scale
    return d | _compact({"sign": s.sign, "module": s.module, "note": s.note})
