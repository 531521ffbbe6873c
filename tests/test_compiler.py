"""Compiler behaviour: parameter counts, inits, the instanced graph, the layered plan, the module."""

import pytest
import torch
from torch.profiler import ProfilerActivity, profile

from conftest import SWIMMER
from ncap_graph import CircuitError, compile_circuit, load_circuit, load_circuit_data

CIRCUIT = load_circuit(SWIMMER)


@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_parameter_counts(n):
    def count(**kw):
        return compile_circuit(CIRCUIT, joints=n, **kw).n_parameters

    assert count() == 4
    assert count(weight_sharing=False) == 6 * n
    assert count(modules=["speed"]) == 5
    assert count(modules=["turn"]) == 5
    assert count(modules=["speed", "turn"], weight_sharing=False) == 6 * n + 2 * n + 2 * min(1, n)
    assert count(modules=["turn"], turn_joints=3, weight_sharing=False) == 6 * n + 2 * min(3, n)


def test_parameters_are_addressable_by_name():
    shared = compile_circuit(CIRCUIT, joints=5).module
    assert shared.parameter_names == ["bneuron_prop", "bneuron_osc", "muscle_ipsi", "muscle_contra"]
    with torch.no_grad():
        shared.params["muscle_contra"].fill_(-0.25)
    assert shared.named_weights()["muscle_contra"] == -0.25
    unshared = compile_circuit(CIRCUIT, joints=5, weight_sharing=False).module
    assert "bneuron_prop/q_d[2]->b_d[3]" in unshared.parameter_names
    assert "muscle_contra/b_v[4]->m_d[4]" in unshared.parameter_names


def test_initialisations_follow_the_seed():
    def values(**kw):
        return compile_circuit(CIRCUIT, joints=5, weight_sharing=False, **kw).module.theta.detach()

    signs = torch.tensor(
        [
            -1.0 if "contra" in name else 1.0
            for name in compile_circuit(CIRCUIT, joints=5, weight_sharing=False).module.parameter_names
        ]
    )
    assert torch.equal(values(), signs)  # excitatory +1, inhibitory -1
    unsigned = values(sign_constraints=False)
    assert set(unsigned.abs().tolist()) == {1.0} and (unsigned > 0).any() and (unsigned < 0).any()
    uniform = values(init="uniform", seed=3)
    assert ((uniform * signs >= 0) & (uniform.abs() <= 1)).all() and len(set(uniform.tolist())) == len(uniform)
    assert torch.equal(uniform, values(init="uniform", seed=3))
    assert not torch.equal(uniform, values(init="uniform", seed=4))
    free = values(init="uniform", sign_constraints=False, seed=3)
    assert (free.abs() <= 1).all() and (free > 0).any() and (free < 0).any()


def test_sign_constraints_clamp_wrong_signed_values():
    module = compile_circuit(CIRCUIT, joints=3).module
    with torch.no_grad():
        module.params["muscle_ipsi"].fill_(-2.0)
        module.params["muscle_contra"].fill_(3.0)
    weights = module.named_weights()
    assert weights["muscle_ipsi"] == 0.0 and weights["muscle_contra"] == 0.0
    # with both muscle weights clamped to zero no torque can be produced
    assert module(torch.rand(8, 3) * 2 - 1, timesteps=torch.zeros(8, 1)).abs().max() == 0


def test_instanced_graph_has_a_node_per_instance_and_an_edge_per_synapse():
    compiled = compile_circuit(CIRCUIT, joints=4, modules=["speed", "turn"], turn_joints=2)
    graph = compiled.graph
    per_joint = ["q", "q_d", "q_v", "b_d", "b_v", "m_d", "m_v", "torque"]
    single = ["osc_d", "osc_v", "speed", "right", "left", "brake", "turn_d", "turn_v"]
    assert graph.number_of_nodes() == 4 * len(per_joint) + len(single)
    assert graph.nodes["b_v[2]"]["cls"] == "b_v" and graph.nodes["b_v[2]"]["joint"] == 2
    prop = graph.edges["q_d[1]", "b_d[2]"]
    assert prop["group"] == "bneuron_prop" and prop["sign"] == "excitatory" and prop["weight"] is None
    assert "Wen et al." in prop["note"] and prop["parameter"] == "bneuron_prop"
    assert graph.edges["m_v[0]", "torque[0]"]["weight"] == -1.0
    assert graph.edges["m_v[0]", "torque[0]"]["sign"] == "inhibitory"
    assert {v for _, v in graph.out_edges("turn_d")} == {"b_d[0]", "b_d[1]"}
    assert {v for _, v in graph.out_edges("brake")} == {f"b_{s}[{i}]" for s in "dv" for i in range(4)}
    assert not graph.has_edge("q_d[3]", "b_d[0]")  # previous joint only: no wrap-around
    edges = 2 * 4 + 2 * 3 + 2 + 1 + 2 * 4 + 2 + 2 * 2 + 4 * 4 + 2 * 4
    assert graph.number_of_edges() == edges


def test_layered_plan_puts_each_class_in_one_layer_with_relays_for_skips():
    plan = compile_circuit(CIRCUIT, joints=3).plan
    classes = [sorted({u.split("[")[0].split("@")[0] for u in layer.units}) for layer in plan.layers]
    assert classes == [["osc_d", "osc_v", "q_d", "q_v"], ["b_d", "b_v"], ["m_d", "m_v"], ["torque"]]
    assert plan.layers[0].relays == 2 and {"osc_d@1", "osc_v@1"} <= set(plan.layers[0].units)
    assert [layer.shape for layer in plan.layers] == [(8, 5), (6, 8), (6, 6), (3, 6)]


def test_forward_batches_over_leading_dimensions_and_follows_dtype():
    module = compile_circuit(CIRCUIT, joints=5, modules=["speed"]).module
    joint_pos = torch.rand(4, 3, 5) * 2 - 1
    timesteps = torch.randint(0, 100, (4, 3, 1)).float()
    speed = torch.rand(4, 3, 1)
    batched = module(joint_pos, speed_control=speed, timesteps=timesteps)
    assert batched.shape == (4, 3, 5)
    flat = module(joint_pos.reshape(12, 5), speed_control=speed.reshape(12, 1), timesteps=timesteps.reshape(12, 1))
    torch.testing.assert_close(batched.reshape(12, 5), flat, rtol=0, atol=0)
    module64 = module.double()
    out64 = module64(joint_pos.double(), speed_control=speed.double(), timesteps=timesteps.double())
    assert out64.dtype == torch.float64
    torch.testing.assert_close(out64.float(), batched, rtol=0, atol=1e-6)


def test_missing_control_signal_is_a_clear_error():
    module = compile_circuit(CIRCUIT, joints=3, modules=["speed"]).module
    with pytest.raises(ValueError, match="speed"):
        module(torch.zeros(1, 3), timesteps=torch.zeros(1, 1))
    with pytest.raises(ValueError, match="compiled for 3"):
        module(torch.zeros(1, 4), speed_control=torch.zeros(1, 1))


def _op_count(n):
    module = compile_circuit(CIRCUIT, joints=n, modules=["speed", "turn"]).module
    args = (torch.rand(2, n), torch.rand(2, 1), torch.rand(2, 1), torch.rand(2, 1), torch.zeros(2, 1))
    with profile(activities=[ProfilerActivity.CPU]) as prof, torch.no_grad():
        module(*args)
    return len(prof.events())


def test_forward_has_no_python_loop_over_joints_or_synapses():
    assert _op_count(2) == _op_count(12)


def test_sparse_and_dense_execution_agree():
    def module(execution):
        return compile_circuit(
            CIRCUIT, joints=7, modules=["speed"], weight_sharing=False, init="uniform", execution=execution
        ).module

    dense, sparse = module("dense"), module("sparse")
    assert set(sparse.execution) == {"sparse"} and set(dense.execution) == {"dense"}
    joint_pos, speed, t = torch.rand(16, 7) * 2 - 1, torch.rand(16, 1), torch.randint(0, 99, (16, 1)).float()
    out_d, out_s = dense(joint_pos, speed_control=speed, timesteps=t), sparse(joint_pos, speed_control=speed, timesteps=t)
    torch.testing.assert_close(out_d, out_s, rtol=0, atol=1e-6)
    out_d.sum().backward()
    out_s.sum().backward()
    torch.testing.assert_close(dense.theta.grad, sparse.theta.grad, rtol=1e-5, atol=1e-6)
    for w_d, w_s in zip(dense.layer_weights(), sparse.layer_weights(), strict=True):
        torch.testing.assert_close(w_d, w_s)
    for k in range(4):
        assert torch.equal(dense.layer_mask(k), sparse.layer_mask(k))
        assert dense.layer_mask(k).sum() == len(compile_circuit(CIRCUIT, joints=7, modules=["speed"]).plan.layers[k].slots)


def _tiny(synapses, neurons=None):
    neurons = neurons or {
        "x": {"role": "input", "per": "joint", "source": "joint_angle"},
        "h": {"role": "hidden", "per": "joint", "activation": "relu"},
        "y": {"role": "output", "per": "joint"},
    }
    groups = {"w": {"sign": "unsigned"}} if any("group" in s for s in synapses) else {}
    return load_circuit_data({"name": "tiny", "neurons": neurons, "groups": groups, "synapses": synapses})


def test_index_maps_next_pairs_and_all():
    circuit = _tiny(
        [
            {"from": "x", "to": "h", "map": "next", "weight": 1},
            {"from": "x", "to": "h", "map": {"pairs": [[0, -1]]}, "weight": 2},
            {"from": "h", "to": "y", "map": "all", "group": "w"},
        ]
    )
    graph = compile_circuit(circuit, joints=4).graph
    assert {(u, v) for u, v in graph.edges if v.startswith("h")} == {
        ("x[1]", "h[0]"),
        ("x[2]", "h[1]"),
        ("x[3]", "h[2]"),
        ("x[0]", "h[3]"),
    }
    assert sum(1 for u, v in graph.edges if v.startswith("y")) == 16
    module = compile_circuit(circuit, joints=4).module
    out = module(torch.tensor([[1.0, 2.0, 3.0, -4.0]]))
    # h = relu([2, 3, -4, 2]) = [2, 3, 0, 2]; every y sums all h with w = 1
    torch.testing.assert_close(out, torch.full((1, 4), 7.0))


def test_map_first_converges_the_first_joints_onto_a_single_neuron_on_any_body():
    neurons = {
        "x": {"role": "input", "per": "joint", "source": "joint_angle"},
        "s": {"role": "hidden", "activation": "relu"},
        "y": {"role": "output", "per": "joint"},
    }
    circuit = _tiny([{"from": "x", "to": "s", "map": {"first": 3}, "weight": 1}, {"from": "s", "to": "y", "weight": 1}], neurons)
    graph = compile_circuit(circuit, joints=5).graph
    assert {u for u, v in graph.edges if v == "s"} == {"x[0]", "x[1]", "x[2]"}
    out = compile_circuit(circuit, joints=5).module(torch.tensor([[1.0, 2.0, 4.0, 8.0, 16.0]]))
    torch.testing.assert_close(out, torch.full((1, 5), 7.0))
    assert {u for u, v in compile_circuit(circuit, joints=2).graph.edges if v == "s"} == {"x[0]", "x[1]"}


def test_map_first_between_two_per_joint_classes_is_a_located_error(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "name: bad\nneurons:\n  x: {role: input, per: joint, source: joint_angle}\n  y: {role: output, per: joint}\n"
        "synapses:\n  - {from: x, to: y, map: {first: 2}, weight: 1}\n"
    )
    expected = r"bad.yaml:6: synapses\[0\].map: map 'first' links a single neuron .* both per joint; use 'pairs'"
    with pytest.raises(CircuitError, match=expected):
        load_circuit(path)


def test_other_activations_run_on_their_own_rows():
    neurons = {
        "x": {"role": "input", "per": "joint", "source": "joint_angle"},
        "a": {"role": "hidden", "per": "joint", "activation": "tanh"},
        "b": {"role": "hidden", "per": "joint", "activation": "sigmoid"},
        "y": {"role": "output", "per": "joint"},
    }
    circuit = _tiny(
        [
            {"from": "x", "to": "a", "weight": 1},
            {"from": "x", "to": "b", "weight": 1},
            {"from": "a", "to": "y", "weight": 1},
            {"from": "b", "to": "y", "weight": 1},
        ],
        neurons,
    )
    x = torch.linspace(-2, 2, 6).reshape(2, 3)
    module = compile_circuit(circuit, joints=3).module
    torch.testing.assert_close(module(x), torch.tanh(x) + torch.sigmoid(x))
    with torch.no_grad():
        torch.testing.assert_close(module(x), torch.tanh(x) + torch.sigmoid(x))


def test_unsigned_ablation_marks_learnable_edges_unsigned_in_the_graph():
    graph = compile_circuit(CIRCUIT, joints=3, sign_constraints=False).graph
    assert graph.edges["b_v[1]", "m_d[1]"]["sign"] == "unsigned"
    assert graph.edges["m_v[1]", "torque[1]"]["sign"] == "inhibitory"  # fixed weights keep theirs


def test_per_sample_weights_evaluate_a_population_in_one_call():
    compiled = compile_circuit(CIRCUIT, joints=5, modules=["speed"], weight_sharing=False, init="uniform")
    module = compiled.module
    population = torch.randn(6, module.theta.numel())
    joint_pos, speed, t = torch.rand(6, 5) * 2 - 1, torch.rand(6, 1), torch.randint(0, 99, (6, 1)).float()
    x0 = module.encode(joint_pos, t, {"speed": speed})
    together = module.run(x0, theta=population)
    for k in range(6):
        with torch.no_grad():
            module.theta.copy_(population[k])
        torch.testing.assert_close(together[k], module.run(x0[k : k + 1])[0], rtol=0, atol=1e-6)


def test_graded_units_give_the_same_gradient_through_clamp_and_through_the_function(monkeypatch):
    """Small batches use torch.clamp's own backward, large ones `_Graded`'s: the gradients must be identical."""
    import ncap_graph.compiler.activations as module_code

    module = compile_circuit(SWIMMER, joints=5).module
    x0 = module.encode(torch.rand(300, 5) * 2 - 1, torch.randint(0, 1000, (300, 1)).float())

    def gradient() -> torch.Tensor:
        module.theta.grad = None
        module.run(x0).square().sum().backward()
        return module.theta.grad.clone()

    through_clamp = gradient()
    monkeypatch.setattr(module_code, "GRADED_FUNCTION_MIN_ENTRIES", 0)
    assert torch.equal(gradient(), through_clamp) and through_clamp.abs().sum() > 0


def test_saturated_slope_passes_gradient_through_clamped_units_and_leaves_outputs_alone():
    compiled = compile_circuit(SWIMMER, joints=5)
    module = compiled.module
    joint_pos = torch.rand(64, 5) * 2 - 1
    timesteps = torch.randint(0, 1000, (64, 1)).float()
    x0 = module.encode(joint_pos, timesteps)
    contra = module.parameter_names.index("muscle_contra")

    def outputs_and_gradient(slope: float) -> tuple[torch.Tensor, torch.Tensor]:
        module.saturated_slope = slope
        module.theta.grad = None
        out = module.run(x0)
        out.sum().backward()
        return out.detach(), module.theta.grad.clone()

    exact_out, exact = outputs_and_gradient(0.0)
    leaky_out, leaky = outputs_and_gradient(0.1)
    assert torch.equal(exact_out, leaky_out)
    # at the constant init a muscle's contralateral input only ever pushes it below 0: no exact gradient
    assert exact[contra] == 0 and leaky[contra] != 0
    assert torch.equal(exact != 0, (leaky != 0) & (exact != 0))  # the slope adds gradient, never removes it
