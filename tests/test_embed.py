"""Embedding the circuit in a 3-hidden-layer MLP: exact with graded units, measured with ReLU."""

import pytest
import torch

from conftest import SWIMMER
from ncap_graph import compile_circuit, embed_mlp, load_circuit

CIRCUIT = load_circuit(SWIMMER)


def _inputs(module, batch=512, seed=0):
    g = torch.Generator().manual_seed(seed)
    n = module.n_joints
    kwargs = {"timesteps": torch.randint(0, 1000, (batch, 1), generator=g).float()}
    for signal in module.signals:
        kwargs[f"{signal}_control"] = torch.rand(batch, 1, generator=g)
    return torch.rand(batch, n, generator=g) * 2 - 1, kwargs


def _encode(module, joint_pos, kwargs):
    """The input layer for forward()'s keyword arguments."""
    controls = {k.removesuffix("_control"): v for k, v in kwargs.items() if k.endswith("_control")}
    return module.encode(joint_pos, kwargs["timesteps"], controls)


@pytest.mark.parametrize("modules", [[], ["speed", "turn"]])
@pytest.mark.parametrize("sharing", [True, False])
def test_graded_embedding_reproduces_the_circuit_exactly(modules, sharing):
    compiled = compile_circuit(CIRCUIT, joints=6, modules=modules, weight_sharing=sharing, init="uniform", seed=2)
    mlp = embed_mlp(compiled, hidden=(64, 64, 64), activation="graded")
    assert sum(isinstance(m, torch.nn.Linear) for m in mlp) == 4
    assert mlp[0].in_features == len(compiled.plan.inputs) and mlp[-1].out_features == 6
    joint_pos, kwargs = _inputs(compiled.module)
    x0 = _encode(compiled.module, joint_pos, kwargs)
    torch.testing.assert_close(mlp(x0), compiled.module(joint_pos, **kwargs), rtol=0, atol=1e-6)


def _relu_hidden_max(mlp, x0):
    """Largest hidden ReLU value per sample: above 1 is where clamp-to-[0, 1] would have cut."""
    peak = torch.zeros(x0.shape[0])
    x = x0
    for layer in mlp:
        x = layer(x)
        if isinstance(layer, torch.nn.ReLU):
            peak = torch.maximum(peak, x.max(dim=1).values)
    return peak


def test_relu_embedding_is_exact_until_a_graded_unit_saturates():
    compiled = compile_circuit(CIRCUIT, joints=6, modules=["turn"])
    joint_pos, kwargs = _inputs(compiled.module, batch=4096)
    scale = torch.linspace(0, 1, 4096).unsqueeze(1)  # from still to fully bent
    joint_pos = joint_pos * scale
    kwargs["right_control"] = kwargs["left_control"] = torch.zeros(4096, 1)  # b = oscillator + turn would reach 2
    x0 = _encode(compiled.module, joint_pos, kwargs)
    with torch.no_grad():
        compiled.module.params["bneuron_prop"].fill_(1.8)  # a trained-like weight: b can exceed 1
        mlp = embed_mlp(compiled, activation="relu")
        assert {u.split("[")[0] for u, _ in mlp.activation_changed} == {
            "q_d",
            "q_v",
            "turn_d",
            "turn_v",
            "b_d",
            "b_v",
            "m_d",
            "m_v",
        } | {"osc_d@1", "osc_v@1"}
        diff = (mlp(x0) - compiled.module(joint_pos, **kwargs)).abs().max(dim=1).values
        saturated = _relu_hidden_max(mlp, x0) > 1
    assert saturated.any() and not saturated.all()
    assert diff[~saturated].max() <= 1e-6  # ReLU = clamp wherever nothing exceeds 1
    assert (diff[saturated] > 1e-6).float().mean() > 0.5  # and mostly differs where something does
    assert diff.max() > 0.5


def test_relu_embedding_is_exact_at_the_constant_init_without_turn_control():
    compiled = compile_circuit(CIRCUIT, joints=6, modules=["speed"])
    joint_pos, kwargs = _inputs(compiled.module, batch=4096)
    x0 = _encode(compiled.module, joint_pos, kwargs)
    with torch.no_grad():
        assert _relu_hidden_max(embed_mlp(compiled, activation="relu"), x0).max() <= 1
        torch.testing.assert_close(
            embed_mlp(compiled, activation="relu")(x0), compiled.module(joint_pos, **kwargs), rtol=0, atol=1e-6
        )


def test_keep_mask_holds_zeros_while_training_and_release_does_not():
    compiled = compile_circuit(CIRCUIT, joints=4)
    joint_pos, kwargs = _inputs(compiled.module, batch=64)
    x0 = _encode(compiled.module, joint_pos, kwargs)
    for mask in ("keep", "release"):
        mlp = embed_mlp(compiled, hidden=(32, 32, 32), mask=mask)
        optimiser = torch.optim.SGD(mlp.parameters(), lr=0.1)
        before = [layer.weight.detach().clone() for layer in mlp if isinstance(layer, torch.nn.Linear)]
        for _ in range(3):
            optimiser.zero_grad()
            (mlp(x0) - 0.3).square().mean().backward()
            optimiser.step()
        after = [layer.weight.detach() for layer in mlp if isinstance(layer, torch.nn.Linear)]
        outside = [(b == 0) & (compiled_mask_pad(compiled, k, b.shape) == 0) for k, b in enumerate(before)]
        moved = sum(int((a[o] != 0).sum()) for a, o in zip(after, outside, strict=True))
        assert (moved == 0) if mask == "keep" else (moved > 0)


def compiled_mask_pad(compiled, k, shape):
    mask = torch.zeros(shape)
    m = compiled.module.layer_mask(k)
    if k == len(compiled.plan.layers) - 1:
        m = m[list(compiled.plan.output_rows)]
    mask[: m.shape[0], : m.shape[1]] = m
    return mask


def test_hidden_sizes_are_checked():
    compiled = compile_circuit(CIRCUIT, joints=5)
    with pytest.raises(ValueError, match="needs at least 12 units"):
        embed_mlp(compiled, hidden=(4, 64, 64))
    with pytest.raises(ValueError, match="3 hidden layers"):
        embed_mlp(compiled, hidden=(64, 64))
