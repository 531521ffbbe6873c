"""The instanced circuit's typed records: round trips, structural checks, and parameters that name what they drive."""

import dataclasses
import json
from pathlib import Path

import pytest

from ncap_graph import compile_circuit, load_artifact, save_artifact
from ncap_graph.compiler.ir import ChemicalSynapse, Instance

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "connectomes").glob("*.yaml"))
ABLATIONS = [{}, {"weight_sharing": False}, {"sign_constraints": False}]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_instance_round_trips_through_plain_data_and_json(path):
    instance = compile_circuit(path, joints=5).instance
    instance.validate()
    data = json.loads(json.dumps(instance.to_dict()))  # plain data: survives JSON
    again = Instance.from_dict(data)
    assert again == instance and again.to_dict() == instance.to_dict()
    assert [n.id for n in again.neurons] == [n.id for n in instance.neurons]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_artifact_recompiles_to_the_same_instance(path, tmp_path):
    compiled = compile_circuit(path, joints=4, weight_sharing=False)
    loaded = load_artifact(save_artifact(compiled, tmp_path / "c.ncap"))
    assert loaded.instance == compiled.instance
    assert loaded.plan.parameters == compiled.plan.parameters


@pytest.mark.parametrize("options", ABLATIONS, ids=["shared", "unshared", "unsigned"])
@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_each_learnable_value_is_driven_by_exactly_one_named_parameter(path, options):
    compiled = compile_circuit(path, joints=5, **options)
    instance, parameters = compiled.instance, compiled.plan.parameters
    for kind, records in (("synapses", instance.synapses), ("gap_junctions", instance.gap_junctions)):
        drivers: dict[int, list[str]] = {}
        for p in parameters:
            for k in getattr(p, kind):
                drivers.setdefault(k, []).append(p.group)
        # a weight is driven by one parameter per group of its product (one, or a factorised pre x post gain)
        expected = {k: sorted(r.groups) for k, r in enumerate(records) if r.groups}
        assert {k: sorted(groups) for k, groups in drivers.items()} == expected
    learnt_tau = [k for k, n in enumerate(instance.neurons) if isinstance(n.tau, str)]
    assert sorted(k for p in parameters for k in p.neurons) == learnt_tau
    for p in parameters:
        assert {instance.neurons[k].tau for k in p.neurons} <= {p.group}
    if options.get("weight_sharing", True):
        assert len({p.group for p in parameters}) == len(parameters)
    else:  # one per synapse instance, neuron or gap junction
        assert all(p.readers == 1 for p in parameters)


def test_the_graph_view_carries_the_parameters_and_compiling_writes_nothing_back():
    compiled = compile_circuit(ROOT / "connectomes" / "swimmer.yaml", joints=3, sign_constraints=False)
    bare = compiled.instance.to_networkx()
    assert not any("parameter" in d for _, _, d in bare.edges(data=True))
    learnable = [(u, v, d) for u, v, d in compiled.graph.edges(data=True) if d["group"] is not None]
    assert learnable and all(d["parameter"] == d["group"] and d["sign"] == "unsigned" for _, _, d in learnable)
    declared = {(u, v): d["sign"] for u, v, d in bare.edges(data=True)}
    assert {declared[u, v] for u, v, _ in learnable} == {"excitatory", "inhibitory"}  # the declared signs stay


def test_validate_rejects_a_broken_structure():
    instance = compile_circuit(ROOT / "connectomes" / "celegans_motor.yaml", joints=3).instance
    first = instance.synapses[0]
    cases = {
        "appears twice": dataclasses.replace(instance, synapses=(*instance.synapses, first)),
        "out of range": dataclasses.replace(instance, synapses=(dataclasses.replace(first, post=len(instance.neurons)),)),
        "exactly one of a group": dataclasses.replace(instance, synapses=(
            ChemicalSynapse(first.pre, first.post, 0, "excitatory", group="g", weight=1.0),)),
        "couples no two": dataclasses.replace(instance, gap_junctions=(
            dataclasses.replace(instance.gap_junctions[0], b=instance.gap_junctions[0].a),)),
        "share an id": dataclasses.replace(instance, neurons=(*instance.neurons, instance.neurons[0])),
    }
    for message, broken in cases.items():
        with pytest.raises(ValueError, match=message):
            broken.validate()
