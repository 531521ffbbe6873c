"""Activations of the compiled network's units, applied to row ranges of one activation each.

Graded units clamp to [0, 1]; their backward can pass a share of the gradient where they are clamped (a surrogate
gradient, `CircuitModule.saturated_slope`). Without autograd, rollouts activate in place or into kept buffers.
"""

from __future__ import annotations

import torch
from torch import Tensor

from .step import Segments

__all__ = ["GRADED_FUNCTION_MIN_ENTRIES", "activate_segments", "activation"]

# Units x batch from which a graded layer's backward goes through `_Graded`: the swimmer's forward and
# backward costs the same both ways at batch 1024 (10 units a layer), 430 against 355 us at batch 100,
# 1.2 against 1.4 ms at batch 4096.
GRADED_FUNCTION_MIN_ENTRIES = 10_000


class _Graded(torch.autograd.Function):
    """A clamp to [0, 1] with a surrogate gradient where it clamps.

    Clamp(x, 0, 1) whose gradient passes where 0 <= x <= 1 (bounds included, as torch.clamp's) and, where x is clamped, `slope`
    times the gradient instead of none: a surrogate gradient. Its backward is one product with a mask saved in the forward,
    cheaper than clamp's own on large batches.
    """

    @staticmethod
    def forward(ctx, x: Tensor, slope: float) -> Tensor:
        y = x.clamp(0.0, 1.0)
        inside = (y == x).to(x.dtype)
        ctx.save_for_backward(inside if slope == 0.0 else inside * (1.0 - slope) + slope)
        return y

    @staticmethod
    @torch.autograd.function.once_differentiable
    def backward(ctx, grad: Tensor) -> tuple[Tensor, None]:
        (passed,) = ctx.saved_tensors
        return grad * passed, None


def _graded(x: Tensor, slope: float) -> Tensor:
    """With slope 0 torch.clamp's own autograd gives the same gradient, and below `GRADED_FUNCTION_MIN_ENTRIES` it is the cheaper.

    A Python Function's overhead outweighs clamp's longer backward.
    """
    if x.requires_grad and (slope or x.numel() >= GRADED_FUNCTION_MIN_ENTRIES):
        return _Graded.apply(x, slope)
    return x.clamp(0.0, 1.0)


_ACTIVATE = {  # graded: `_graded`, with the module's saturated slope
    "relu": torch.relu,
    "identity": lambda x: x,
    "tanh": torch.tanh,
    "sigmoid": torch.sigmoid,
}
_ACTIVATE_INPLACE = {  # identity: nothing to do (`activate_segments` skips it)
    "graded": lambda x: x.clamp_(0.0, 1.0),
    "relu": torch.relu_,
    "tanh": torch.tanh_,
    "sigmoid": torch.sigmoid_,
}
ACTIVATE_OUT = {  # activation(x) written into `out`, for buffers built without autograd
    "graded": lambda x, out: torch.clamp(x, 0.0, 1.0, out=out),
    "relu": lambda x, out: torch.clamp(x, min=0.0, out=out),
    "identity": lambda x, out: out.copy_(x),
    "tanh": lambda x, out: torch.tanh(x, out=out),
    "sigmoid": lambda x, out: torch.sigmoid(x, out=out),
}


def activation(name: str, x: Tensor, slope: float) -> Tensor:
    """`name`'s activation of `x`; `slope` is a graded unit's surrogate gradient where it clamps.

    Args:
        name: 'graded' (a clamp to [0, 1]), 'relu', 'identity', 'tanh' or 'sigmoid'.
        x: The units' inputs.
        slope: The share of the gradient a graded unit passes where it is clamped (0: torch.clamp's exact gradient).

    Returns:
        The activated units, a new tensor (`x` itself for identity).

    Examples:
        >>> import torch
        >>> from ncap_graph.compiler.activations import activation
        >>> x = torch.tensor([-0.5, 0.5, 1.5], requires_grad=True)
        >>> y = activation("graded", x, slope=0.1)
        >>> y.detach()
        tensor([0.0000, 0.5000, 1.0000])
        >>> y.sum().backward()
        >>> x.grad  # a tenth of the gradient where it clamps
        tensor([0.1000, 1.0000, 0.1000])
    """
    return _graded(x, slope) if name == "graded" else _ACTIVATE[name](x)


def activate_segments(segments: Segments, x: Tensor, slope: float, inplace: bool = True, dim: int = 0) -> Tensor:
    """Each row range's activation along `dim` (units: 0 feature-major, 1 in a population's (B, n, 1)).

    Args:
        segments: Row ranges of one activation each, (start, end, activation), covering `x` along `dim`.
        x: The layer's inputs.
        slope: A graded unit's surrogate gradient where it clamps (see `activation`).
        inplace: Without autograd, activate `x` itself, range by range, instead of building a new tensor.
        dim: The units' dimension of `x`.

    Returns:
        The activated layer: `x` itself where it was activated in place.

    Examples:
        >>> import torch
        >>> from ncap_graph.compiler.activations import activate_segments
        >>> x = torch.tensor([[-0.5], [0.5], [1.5], [-2.0]])  # four units, feature-major, a batch of one
        >>> activate_segments(((0, 3, "graded"), (3, 4, "identity")), x, slope=0.0).T
        tensor([[ 0.0000,  0.5000,  1.0000, -2.0000]])
    """
    if len(segments) <= 1:  # none: a circuit whose only state is its delayed values
        return activation(segments[0][2], x, slope) if segments else x
    if inplace and not torch.is_grad_enabled():  # rollouts: activate each row range in place
        for start, end, name in segments:
            if name != "identity":
                _ACTIVATE_INPLACE[name](x.narrow(dim, start, end - start))
        return x
    return torch.cat([activation(name, x.narrow(dim, start, end - start), slope) for start, end, name in segments], dim)
