"""The compiled torch module: a few batched matrix products, no Python loop over joints or synapses.

Weights: every layer's matrix is `values[index_map]` with `values = [0, w, fixed]`, where
`w` is the learnable vector `theta` after the sign clamp. Index 0 (a constant zero) is the mask:
entries with no synapse point at it, so sign constraints, weight sharing and sparsity are all
one gather (of all layers' index maps at once). Activations are kept feature-major (units x
batch), which makes each activation a contiguous row range and lets CSR layers multiply without
transposes.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import torch
from torch import Tensor, nn

from .plan import Plan

Execution = Literal["auto", "dense", "sparse"]
_SIGN_BOUNDS = {"excitatory": (0.0, math.inf), "inhibitory": (-math.inf, 0.0), "unsigned": (-math.inf, math.inf)}


# Units x batch from which a graded layer's backward goes through `_Graded`: the swimmer's forward and
# backward costs the same both ways at batch 1024 (10 units a layer), 430 against 355 us at batch 100,
# 1.2 against 1.4 ms at batch 4096.
GRADED_FUNCTION_MIN_ENTRIES = 10_000


class _Graded(torch.autograd.Function):
    """clamp(x, 0, 1) whose gradient passes where 0 <= x <= 1 (bounds included, as torch.clamp's) and,
    where x is clamped, `slope` times the gradient instead of none: a surrogate gradient. Its backward
    is one product with a mask saved in the forward, cheaper than clamp's own on large batches."""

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
    """With slope 0 torch.clamp's own autograd gives the same gradient, and below `GRADED_FUNCTION_MIN_ENTRIES`
    it is the cheaper: a Python Function's overhead outweighs clamp's longer backward."""
    if x.requires_grad and (slope or x.numel() >= GRADED_FUNCTION_MIN_ENTRIES):
        return _Graded.apply(x, slope)
    return x.clamp(0.0, 1.0)


_ACTIVATE = {  # graded: `_graded`, with the module's saturated slope
    "relu": torch.relu,
    "identity": lambda x: x,
    "tanh": torch.tanh,
    "sigmoid": torch.sigmoid,
}
_ACTIVATE_INPLACE = {
    "graded": lambda x: x.clamp_(0.0, 1.0),
    "relu": torch.relu_,
    "identity": lambda x: x,
    "tanh": torch.tanh_,
    "sigmoid": torch.sigmoid_,
}
# Above this many matrix entries and below this density a layer runs as CSR (see bench/scale.py).
SPARSE_MIN_ENTRIES = 65_536
SPARSE_MAX_DENSITY = 0.05


@dataclass(frozen=True)
class _Layer:
    index: int
    shape: tuple[int, int]
    sparse: bool
    segments: tuple[tuple[int, int, str], ...]  # (start row, end row, activation)
    has_bias: bool
    entries: int  # its share of `CircuitModule.slots`: n_l * n_{l-1} (dense) or its synapses (CSR)


class CircuitModule(nn.Module):
    """A compiled circuit.

    Drop-in for the seed notebook's `SwimmerModule`: `forward(joint_pos, right_control,
    left_control, speed_control, timesteps)` maps joint positions in [-1, 1] of shape (..., N) to
    outputs of shape (..., n_outputs). Learnable weights live in one vector `theta`; `params`
    addresses them by name.

    `saturated_slope` is the share of the gradient a graded unit passes where it is clamped at 0 or
    1: 0 (the default) is torch.clamp's exact gradient, as the seed's. Outputs never change with it.
    A weight whose units are saturated wherever it acts gets no exact gradient at all (the swimmer's
    head oscillator weight, whose B-neuron the oscillator drives to 1 or beyond), so gradient
    learners cannot move it; a small slope lets them.
    """

    saturated_slope: float = 0.0

    def __init__(self, plan: Plan, execution: Execution = "auto"):
        super().__init__()
        if execution not in ("auto", "dense", "sparse"):
            raise ValueError(f"execution must be 'auto', 'dense' or 'sparse', not {execution!r}")
        self.parameter_names = [p.name for p in plan.parameters]
        self.input_names = [i.node for i in plan.inputs]
        self.output_names = list(plan.outputs)
        self.unit_names = [list(layer.units) for layer in plan.layers]
        self.theta = nn.Parameter(torch.tensor([p.init for p in plan.parameters], dtype=torch.float32))
        bounds = torch.tensor([_SIGN_BOUNDS[p.sign] for p in plan.parameters], dtype=torch.float32).reshape(-1, 2)
        self.register_buffer("lower", bounds[:, 0].contiguous())
        self.register_buffer("upper", bounds[:, 1].contiguous())
        self._constrained = any(p.sign != "unsigned" for p in plan.parameters)
        self.register_buffer("zero", torch.zeros(1))
        self.register_buffer("fixed", torch.tensor(plan.fixed, dtype=torch.float32))
        self._weights_cache: tuple[Tensor, list[Tensor]] | None = None
        self._population_cache: tuple[Tensor, int, list[Tensor]] | None = None

        # Inputs: joint angles, then oscillators, then control signals (the plan's order).
        joint_inputs = [i for i in plan.inputs if i.kind == "joint_angle"]
        self.n_joints = 1 + max((i.joint for i in joint_inputs), default=-1)
        self._joint_classes = len(joint_inputs) // max(self.n_joints, 1)
        # (period, half, dorsal) per oscillator input; one remainder per distinct period.
        self._oscillators = [
            (float(o.period), float(o.period // 2), o.phase == "dorsal") for o in plan.inputs if o.kind == "oscillator"
        ]
        self.signals = [i.signal for i in plan.inputs if i.kind == "control"]
        self.timestep = 0  # used when forward() gets no timesteps, as in the seed

        self._layers: list[_Layer] = []
        slot_maps: list[Tensor] = []  # every layer's entries, flat, gathered from `values` in one go
        for k, lp in enumerate(plan.layers):
            n, m = lp.shape
            rows, cols, slots = (torch.tensor(x, dtype=torch.long) for x in (lp.rows, lp.cols, lp.slots))
            sparse = execution == "sparse" or (
                execution == "auto" and n * m >= SPARSE_MIN_ENTRIES and lp.density <= SPARSE_MAX_DENSITY
            )
            if sparse:
                order = torch.argsort(rows * m + cols)
                crow = torch.zeros(n + 1, dtype=torch.long)
                crow[1:] = torch.bincount(rows, minlength=n).cumsum(0)
                self.register_buffer(f"crow{k}", crow, persistent=False)
                self.register_buffer(f"col{k}", cols[order].contiguous(), persistent=False)
                slot_maps.append(slots[order])
            else:
                index = torch.zeros(n, m, dtype=torch.long)
                index[rows, cols] = slots
                slot_maps.append(index.flatten())
            segments: list[list] = []  # row ranges of one activation: the plan groups units by activation
            for row, activation in enumerate(lp.activation):
                if segments and segments[-1][2] == activation:
                    segments[-1][1] = row + 1
                else:
                    segments.append([row, row + 1, activation])
            self.register_buffer(f"bias{k}", torch.tensor(lp.bias).reshape(n, 1), persistent=False)
            self._layers.append(_Layer(k, (n, m), sparse, tuple(map(tuple, segments)), any(lp.bias),
                                       len(slot_maps[-1])))
        self.register_buffer("slots", torch.cat(slot_maps), persistent=False)
        rows = list(plan.output_rows)
        self._output_identity = rows == list(range(plan.layers[-1].shape[0]))
        self.register_buffer("output_rows", torch.tensor(rows, dtype=torch.long), persistent=False)

    # ----------------------------------------------------------------------------------------
    # parameters by name

    @property
    def params(self) -> dict[str, Tensor]:
        """Each learnable parameter as a 1-element view of `theta`, keyed by its name."""
        return {name: self.theta[k : k + 1] for k, name in enumerate(self.parameter_names)}

    def weights(self) -> Tensor:
        """The learnable weights as the circuit uses them (sign constraints applied)."""
        if not self._constrained:
            return self.theta
        return torch.clamp(self.theta, self.lower, self.upper)

    def named_weights(self) -> dict[str, float]:
        return dict(zip(self.parameter_names, self.weights().tolist(), strict=True))

    @property
    def execution(self) -> list[str]:
        """How each layer runs: 'dense' (masked) or 'sparse' (CSR)."""
        return ["sparse" if layer.sparse else "dense" for layer in self._layers]

    def reset(self) -> None:
        self.timestep = 0

    # ----------------------------------------------------------------------------------------
    # forward

    def forward(
        self,
        joint_pos: Tensor,
        right_control: Tensor | None = None,
        left_control: Tensor | None = None,
        speed_control: Tensor | None = None,
        timesteps: Tensor | None = None,
        controls: Mapping[str, Tensor] | None = None,
    ) -> Tensor:
        """The seed's SwimmerModule signature; `controls` passes any other control signal by name."""
        seed_controls = {"right": right_control, "left": left_control, "speed": speed_control}
        named = {k: v for k, v in seed_controls.items() if v is not None} | dict(controls or {})
        x0 = self.encode(joint_pos, timesteps, named)
        return self.run(x0).reshape(*joint_pos.shape[:-1], -1)

    def encode(self, joint_pos: Tensor, timesteps: Tensor | None = None, controls: Mapping[str, Tensor] | None = None) -> Tensor:
        """The input layer, shape (B, n_inputs) in `input_names` order; advances the step counter."""
        dtype = self.theta.dtype
        if joint_pos.shape[-1] != self.n_joints:
            raise ValueError(f"joint_pos has {joint_pos.shape[-1]} joints; this circuit was compiled for {self.n_joints}")
        q = joint_pos.reshape(-1, self.n_joints).to(dtype)
        pieces = [q] * self._joint_classes
        if self._oscillators:
            if timesteps is None:
                t = torch.full((q.shape[0], 1), float(self.timestep), dtype=dtype, device=q.device)
            else:
                t = timesteps.reshape(-1, 1).to(dtype).round()
            first_half: dict[float, Tensor] = {}
            for period, half, dorsal in self._oscillators:
                if period not in first_half:
                    first_half[period] = (torch.remainder(t, period) < half).to(dtype)
                pieces.append(first_half[period] if dorsal else 1.0 - first_half[period])
        if self.signals:
            for signal in self.signals:
                value = (controls or {}).get(signal)
                if value is None:
                    raise ValueError(f"this circuit reads the control signal '{signal}'; pass it (shape (..., 1))")
                pieces.append(value.reshape(-1, 1).to(dtype))
        self.timestep += 1
        return torch.cat(pieces, dim=-1) if len(pieces) > 1 else pieces[0]

    def run(self, x0: Tensor, record: bool = False, theta: Tensor | None = None) -> Tensor | list[Tensor]:
        """Outputs (B, n_outputs) for an input layer; with `record`, every layer's units (B, n_l).

        `theta` of shape (B, n_parameters) gives every sample its own learnable weights (a whole
        evolution-strategies population in one call); dense layers only.
        """
        x = x0.T
        trace = []
        weights = self._weights_for_run() if theta is None else self._population_weights(theta)
        for layer, weight in zip(self._layers, weights, strict=True):
            k = layer.index
            if theta is not None:
                x = torch.bmm(weight, x.T.unsqueeze(-1)).squeeze(-1).T + getattr(self, f"bias{k}")
            elif not layer.has_bias:
                x = weight @ x
            elif layer.sparse:
                x = weight @ x + getattr(self, f"bias{k}")
            else:
                x = torch.addmm(getattr(self, f"bias{k}"), weight, x)
            x = self._activate(layer, x)
            if record:
                trace.append(x.T)
        if record:
            return trace
        if not self._output_identity:
            x = x[self.output_rows]
        return x.T

    def layer_mask(self, k: int) -> Tensor:
        """Layer k's 0/1 synapse mask (n_l, n_{l-1}): 1 where a synapse or relay connects."""
        layer, slots = self._layers[k], self._per_layer(self.slots)[k]
        if not layer.sparse:
            return (slots != 0).to(self.theta.dtype)
        mask = torch.zeros(layer.shape, dtype=self.theta.dtype, device=slots.device)
        rows = torch.repeat_interleave(torch.arange(layer.shape[0], device=slots.device), torch.diff(getattr(self, f"crow{k}")))
        mask[rows, getattr(self, f"col{k}")] = 1.0
        return mask

    def _per_layer(self, entries: Tensor) -> list[Tensor]:
        """Split (..., total entries), laid out as `slots`, into each layer's: (..., n_l, n_{l-1}) if dense, flat if CSR."""
        chunks = entries.split([layer.entries for layer in self._layers], dim=-1)
        return [c if layer.sparse else c.unflatten(-1, layer.shape) for layer, c in zip(self._layers, chunks, strict=True)]

    def layer_weights(self) -> list[Tensor]:
        """Each layer's weight matrix (n_l, n_{l-1}) as a dense tensor, as forward uses it."""
        return [w.to_dense() if layer.sparse else w for layer, w in zip(self._layers, self._build_weights(), strict=True)]

    def _weights_for_run(self) -> list[Tensor]:
        """Layer weights; without autograd on the CPU they are reused while `theta` is unchanged.

        A rollout calls forward once per environment step with the same weights; comparing `theta`
        to a snapshot costs one small op, rebuilding costs a clamp, a concat and a gather.
        """
        theta = self.theta
        if torch.is_grad_enabled() or theta.device.type != "cpu":
            return self._build_weights()
        cache = self._weights_cache
        if cache is not None and cache[0].dtype == theta.dtype and torch.equal(cache[0], theta):
            return cache[1]
        built = self._build_weights()
        self._weights_cache = (theta.detach().clone(), built)
        return built

    def _build_weights(self) -> list[Tensor]:
        values = torch.cat([self.zero, self.weights(), self.fixed])
        out = []
        for layer, entries in zip(self._layers, self._per_layer(values.index_select(0, self.slots)), strict=True):
            if layer.sparse:
                with warnings.catch_warnings():  # "sparse CSR support is in beta"
                    warnings.simplefilter("ignore", UserWarning)
                    crow, col = getattr(self, f"crow{layer.index}"), getattr(self, f"col{layer.index}")
                    entries = torch.sparse_csr_tensor(crow, col, entries, layer.shape, check_invariants=False)
            out.append(entries)
        return out

    def _population_weights(self, theta: Tensor) -> list[Tensor]:
        """(B, n_l, n_{l-1}) weights per layer, one set per row of `theta`.

        Without autograd they are reused while the same, unmodified `theta` tensor comes back: an
        evolution-strategies rollout passes one population's weights for a whole episode.
        """
        if any(layer.sparse for layer in self._layers):
            raise ValueError("per-sample weights need dense layers: compile with execution='dense'")
        cache = self._population_cache
        if not torch.is_grad_enabled() and cache is not None and cache[0] is theta and cache[1] == theta._version:
            return cache[2]
        w = torch.clamp(theta, self.lower, self.upper) if self._constrained else theta
        values = torch.cat([self.zero.expand(len(theta), 1), w, self.fixed.expand(len(theta), -1)], dim=1)
        built = self._per_layer(values[:, self.slots])
        self._population_cache = None if torch.is_grad_enabled() else (theta, theta._version, built)
        return built

    def _apply(self, fn, recurse=True):  # .to(), .double(), .cuda(): drop weights built for the old tensors
        self._weights_cache = self._population_cache = None
        return super()._apply(fn, recurse)

    def _activate(self, layer: _Layer, x: Tensor) -> Tensor:
        if len(layer.segments) == 1:
            return self._activation(layer.segments[0][2], x)
        if not torch.is_grad_enabled():  # rollouts: activate each row range in place
            for start, end, activation in layer.segments:
                _ACTIVATE_INPLACE[activation](x[start:end])
            return x
        return torch.cat([self._activation(a, x[start:end]) for start, end, a in layer.segments])

    def _activation(self, name: str, x: Tensor) -> Tensor:
        return _graded(x, self.saturated_slope) if name == "graded" else _ACTIVATE[name](x)
