"""Lesions as masks: a cell's share of each synapse from its contacts, and a population of masked weight sets."""

import numpy as np
import pytest
import torch
import yaml

from conftest import ROOT
from ncap_graph import compile_circuit, load_circuit_data
from ncap_graph.compiler.lesions import Factors, lesion_mask, lesion_targets, silencing
from ncap_graph.compiler.population import NumpyPopulation
from ncap_graph.compiler.weights import Mask

MOTOR = ROOT / "connectomes" / "celegans_motor.yaml"


def _without_contacts_of(cell: str) -> dict:
    data = yaml.safe_load(MOTOR.read_text())
    for synapse in data["synapses"]:
        if isinstance(synapse.get("map"), dict) and "contacts" in synapse["map"]:
            synapse["map"]["contacts"] = [c for c in synapse["map"]["contacts"] if cell not in c[:2]]
    data["synapses"] = [s for s in data["synapses"] if not isinstance(s.get("map"), dict) or s["map"].get("contacts", 1)]
    return data


def test_a_cell_takes_its_contacts_out_of_each_synapse_and_a_unit_of_its_own_is_cut_whole():
    compiled = compile_circuit(MOTOR, joints=5, execution="dense")
    instance = compiled.instance
    targets = lesion_targets(compiled.circuit, instance)
    assert len(targets) == 73 + 10 and {t.cls for t in targets}.isdisjoint({"MD", "MV"})  # muscles are no target
    names = [t.name for t in targets]
    factors = silencing(compiled.circuit, instance, targets)
    avbl = instance.index["AVB[AVBL]"]
    for k, s in enumerate(instance.synapses):  # a unit of its own: every synapse out of it cut, in from data too
        assert factors.synapses[names.index("AVBL"), k] == (0 if s.pre == avbl or s.post == avbl else 1)
    for k, g in enumerate(instance.gap_junctions):
        assert factors.gap_junctions[names.index("AVBL"), k] == (0 if avbl in (g.a, g.b) else 1)
    # a cell merged in a joint's unit: each weight times the share the spec without its contacts gives it
    for cell in ("VB3", "AS5"):  # VB[1] holds VB3 and VB4, AS[1] AS4 and AS5
        without = compile_circuit(load_circuit_data(_without_contacts_of(cell), str(MOTOR)), joints=5).instance
        ids = [n.id for n in without.neurons]
        left = {(ids[s.pre], ids[s.post]): s.scale for s in without.synapses}
        left |= {frozenset((ids[g.a], ids[g.b])): g.scale for g in without.gap_junctions}
        ids = [n.id for n in instance.neurons]
        row = names.index(cell)
        shares = [(factors.synapses[row, k], s.scale, left.get((ids[s.pre], ids[s.post]), 0.0))
                  for k, s in enumerate(instance.synapses)]
        shares += [(factors.gap_junctions[row, k], g.scale, left.get(frozenset((ids[g.a], ids[g.b])), 0.0))
                   for k, g in enumerate(instance.gap_junctions)]
        assert any(0 < f < 1 for f, _, _ in shares)
        for factor, scale, scale_without in shares:
            assert factor * scale == pytest.approx(scale_without, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("name", ["swimmer", "celegans_motor"])
def test_a_members_episodes_step_as_one_product_and_a_mask_multiplies_the_weights(name):
    """Repeats: each weight set read by consecutive rows equals the rows given their own copies; a mask of ones is no
    mask; the mask of a lesion is the weights times it (a stateful circuit's leak rebuilt from the masked gaps)."""
    compiled = compile_circuit(ROOT / "connectomes" / f"{name}.yaml", joints=4, execution="dense")
    module, rng = compiled.module, np.random.default_rng(0)
    targets = lesion_targets(compiled.circuit, compiled.instance)[:3]
    lesions = silencing(compiled.circuit, compiled.instance, targets)
    mask = lesion_mask(compiled.plan, compiled.instance, lesions)
    ones = lesion_mask(compiled.plan, compiled.instance, Factors(np.ones_like(lesions.synapses),
                                                                 np.ones_like(lesions.gap_junctions)))
    theta = module.theta.detach() * torch.as_tensor(rng.uniform(0.5, 1.5, (3, len(module.theta))), dtype=torch.float32)
    repeated = Mask([m.repeat_interleave(2, 0) for m in mask.layers],
                    None if mask.gaps is None else mask.gaps.repeat_interleave(2, 0))
    pairs = NumpyPopulation(module, theta, mask, repeats=2)
    rows = NumpyPopulation(module, theta.repeat_interleave(2, 0), repeated)
    plain, unmasked = NumpyPopulation(module, theta, ones), NumpyPopulation(module, theta)
    for _ in range(20):
        x0 = rng.uniform(-1, 1, (6, len(module.input_names))).astype(np.float32)
        np.testing.assert_allclose(pairs.step(x0), rows.step(x0), rtol=1e-5, atol=1e-6)
        np.testing.assert_array_equal(plain.step(x0[::2]), unmasked.step(x0[::2]))
    with torch.no_grad():
        built, intact = module.population_weights(theta, mask), module.population_weights(theta)
    for k, (lesioned, weights) in enumerate(zip(built.layers, intact.layers, strict=True)):
        if compiled.plan.dynamics is None or k < len(built.layers) - 1:  # the last layer of a leaky one holds beta too
            torch.testing.assert_close(lesioned, weights * mask.layers[k])
