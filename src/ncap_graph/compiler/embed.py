"""Place a compiled circuit inside a dense MLP: the sparse prior as an initialisation or a mask.

The seed notes that NCAP "can be completely embedded within a fully connected MLP of 3 hidden
layers and ReLU nonlinearities". With clamp-to-[0, 1] ('graded') hidden units the embedding is
exact for the swimmer; with ReLU it differs wherever a graded unit's input exceeds 1 (B-neurons
and muscles, whose inputs sum to up to 2 or more): `relu_difference` in the tests measures it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import torch
from torch import Tensor, nn
from torch.nn.utils import parametrize

from .module import CircuitModule
from .pipeline import Compiled
from .plan import Plan

__all__ = ["EmbeddedMLP", "embed_mlp"]

_MLP_ACTIVATION = {"graded": lambda: nn.Hardtanh(0.0, 1.0), "relu": nn.ReLU}


class _Masked(nn.Module):
    """Weight parametrization that keeps entries outside the circuit at zero."""

    def __init__(self, mask: Tensor):
        super().__init__()
        self.register_buffer("mask", mask)

    def forward(self, weight: Tensor) -> Tensor:
        return weight * self.mask


class EmbeddedMLP(nn.Sequential):
    """Linear, act, Linear, act, ..., Linear: input = the circuit's input layer (`encode`); made by `embed_mlp`.

    Attributes:
        input_names: The input units, in the circuit's input-layer order.
        unit_names: Per hidden layer, the circuit unit each row holds (None for a row the circuit does not use).
        output_names: The output units.
        activation_changed: (unit, its circuit activation) wherever the MLP's activation differs from the circuit's.

    Examples:
        >>> import torch
        >>> import ncap_graph as ng
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> mlp = ng.embed_mlp(compiled, hidden=[32, 32, 32])
        >>> [layer.out_features for layer in mlp if isinstance(layer, torch.nn.Linear)]
        [32, 32, 32, 5]
        >>> x0 = compiled.module.encode(torch.rand(4, 5) * 2 - 1)
        >>> bool(torch.allclose(mlp(x0), compiled.module.run(x0)))
        True
    """

    input_names: list[str]
    unit_names: list[list[str | None]]
    output_names: list[str]
    activation_changed: list[tuple[str, str]]  # (unit, its circuit activation) where the MLP's differs


def embed_mlp(
    compiled: Compiled,
    hidden: Sequence[int] | None = None,
    activation: Literal["graded", "relu"] = "relu",
    mask: Literal["keep", "release"] = "keep",
) -> EmbeddedMLP:
    """A dense MLP that computes what the circuit does: its current weights, every other weight zero (see `EmbeddedMLP`).

    Args:
        compiled: A memoryless compiled circuit.
        hidden: The hidden widths, one per hidden layer of the circuit, each at least its own (the default).
        activation: The MLP's activation in every hidden layer (the circuit's outputs stay identity).
        mask: 'keep' holds the non-circuit weights at zero in training (a sparse prior in a dense net); 'release' trains all.

    Returns:
        The MLP: `Linear` layers with the circuit's weights in their top-left corners, its activation between them.

    Raises:
        ValueError: The circuit is stateful, `hidden` does not fit its layers, or an option is unknown.

    Examples:
        >>> import torch
        >>> import ncap_graph as ng
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> mlp = ng.embed_mlp(compiled, activation="graded")
        >>> [layer.out_features for layer in mlp if isinstance(layer, torch.nn.Linear)], mlp.activation_changed
        ([12, 10, 10, 5], [('osc_d@1', 'identity'), ('osc_v@1', 'identity')])
        >>> ng.embed_mlp(compiled, hidden=[8, 8, 8])
        Traceback (most recent call last):
        ...
        ValueError: hidden layer 1 needs at least 12 units for the circuit; got 8
    """
    plan, module = compiled.plan, compiled.module
    hidden = _check(compiled, hidden, activation, mask)
    with torch.no_grad():
        weights = [w.detach() for w in module.layer_weights()]
    weights[-1] = weights[-1][list(plan.output_rows)]
    biases = [torch.tensor(layer.bias, dtype=weights[0].dtype) for layer in plan.layers]
    biases[-1] = biases[-1][list(plan.output_rows)]
    sizes = [len(plan.inputs), *hidden, len(plan.outputs)]
    layers: list[nn.Module] = []
    for k, (w, b) in enumerate(zip(weights, biases, strict=True)):
        linear = nn.Linear(sizes[k], sizes[k + 1], dtype=w.dtype)
        with torch.no_grad():
            linear.weight.zero_()
            linear.bias.zero_()
            linear.weight[: w.shape[0], : w.shape[1]] = w
            linear.bias[: b.shape[0]] = b
        if mask == "keep":
            weight_mask = torch.zeros_like(linear.weight)
            weight_mask[: w.shape[0], : w.shape[1]] = _circuit_mask(module, plan, k)
            bias_mask = torch.zeros_like(linear.bias)
            bias_mask[: b.shape[0]] = 1.0
            parametrize.register_parametrization(linear, "weight", _Masked(weight_mask))
            parametrize.register_parametrization(linear, "bias", _Masked(bias_mask))
        layers.append(linear)
        if k < len(weights) - 1:
            layers.append(_MLP_ACTIVATION[activation]())
    mlp = EmbeddedMLP(*layers)
    mlp.input_names = [i.node for i in plan.inputs]
    mlp.unit_names = [
        list(layer.units) + [None] * (h - len(layer.units)) for layer, h in zip(plan.layers[:-1], hidden, strict=True)
    ]
    mlp.output_names = list(plan.outputs)
    mlp.activation_changed = [
        (unit, act)
        for layer in plan.layers[:-1]
        for unit, act in zip(layer.units, layer.activation, strict=True)
        if act != activation
    ] + [
        (o, plan.layers[-1].activation[r])
        for o, r in zip(plan.outputs, plan.output_rows, strict=True)
        if plan.layers[-1].activation[r] != "identity"
    ]
    return mlp


def _check(compiled: Compiled, hidden: Sequence[int] | None, activation: str, mask: str) -> list[int]:
    """The hidden widths, checked against the circuit's layers, after the options."""
    if compiled.plan.dynamics is not None:
        raise ValueError(f"{compiled.circuit.name} is stateful (leaky neurons or delayed synapses): an MLP has no state to "
                         "hold them; embed a memoryless circuit")
    if activation not in _MLP_ACTIVATION:
        raise ValueError(f"activation must be 'graded' or 'relu', not {activation!r}")
    if mask not in ("keep", "release"):
        raise ValueError(f"mask must be 'keep' or 'release', not {mask!r}")
    widths = [layer.shape[0] for layer in compiled.plan.layers[:-1]]
    hidden = list(widths if hidden is None else hidden)
    if len(hidden) != len(widths):
        raise ValueError(f"the circuit has {len(widths)} hidden layers (widths {widths}); got {len(hidden)} hidden sizes")
    small = [(k, h, w) for k, (h, w) in enumerate(zip(hidden, widths, strict=True)) if h < w]
    if small:
        k, h, w = small[0]
        raise ValueError(f"hidden layer {k + 1} needs at least {w} units for the circuit; got {h}")
    return hidden


def _circuit_mask(module: CircuitModule, plan: Plan, k: int) -> Tensor:
    """Layer k's synapse mask: a learnable weight sitting at zero still belongs to the circuit."""
    mask = module.layer_mask(k)
    return mask if k < len(plan.layers) - 1 else mask[list(plan.output_rows)]
