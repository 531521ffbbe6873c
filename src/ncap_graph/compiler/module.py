"""The compiled torch module: a few batched matrix products, no Python loop over joints or synapses.

Weights: every layer's matrix is `values[index_map]` with `values = [0, w, fixed, scaled]`, where
`w` is the learnable vector `theta` after the sign clamp and `scaled` the parameters that a fixed factor
multiplies (a synapse count from data). Index 0 (a constant zero) is the mask:
entries with no synapse point at it, so sign constraints, weight sharing and sparsity are all
one gather (of all layers' index maps at once). Activations are kept feature-major (units x
batch), which makes each activation a contiguous row range and lets CSR layers multiply without
transposes.

A stateful circuit carries a state per sample, (batch, state_size): the leaky neurons' v, then the
history its delayed synapses read. `step` maps (inputs, state) to (outputs, state) for training code;
`forward` and `run` keep the state inside, as they keep the step counter, until `reset()`. Each substep
is one pass through the layers with layer 0 = [inputs, f(v), delayed values], then one update
v += alpha ((drive + G v) / (1 + g) - v) for every leaky neuron of total gap conductance g (alpha =
1 - exp(-dt (1 + g) / tau), exponential Euler; or dt (1 + g) / tau, explicit Euler): with the drive's factor
folded into the last layer's drive rows, one pass (`_Leak`), which is also the gap junctions' product.
Where no drive reads a leaky neuron's output (`held_drive`), every substep's drives are the first one's: the
layers run on the first and the last substep only, v alone moving on between them.
Time constants and conductances are read through the same gather as the weights.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Literal, NamedTuple

import torch
from torch import Tensor, nn

from .plan import Plan

Execution = Literal["auto", "dense", "sparse"]
_SIGN_BOUNDS = {"excitatory": (0.0, math.inf), "inhibitory": (-math.inf, 0.0), "unsigned": (-math.inf, math.inf),
                "positive": (0.0, math.inf)}
TAU_FLOOR = 1e-6  # seconds: a learnable tau clamped at 0 still gives a finite dt / tau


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
_ACTIVATE_INPLACE = {  # identity: nothing to do (`_activate_segments` skips it)
    "graded": lambda x: x.clamp_(0.0, 1.0),
    "relu": torch.relu_,
    "tanh": torch.tanh_,
    "sigmoid": torch.sigmoid_,
}
_ACTIVATE_OUT = {  # activation(x) written into `out`, for buffers built without autograd
    "graded": lambda x, out: torch.clamp(x, 0.0, 1.0, out=out),
    "relu": lambda x, out: torch.clamp(x, min=0.0, out=out),
    "identity": lambda x, out: out.copy_(x),
    "tanh": lambda x, out: torch.tanh(x, out=out),
    "sigmoid": lambda x, out: torch.sigmoid(x, out=out),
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


@dataclass(frozen=True)
class _State:
    """A stateful circuit's layout: `units` leaky neurons, then `depth` steps of history of `taps` values."""

    units: int
    taps: int
    depth: int
    substeps: int
    dt: float
    euler: bool
    segments: tuple[tuple[int, int, str], ...]  # f(v): row ranges of one activation
    gap: Literal["none", "dense", "sparse"]
    gap_entries: int  # its share of `slots`, after the time constants
    held_drive: bool  # the drives read only inputs and delayed values: the layers run on the first and last substep

    @property
    def size(self) -> int:
        return self.units + self.depth * self.taps


class _Leak(NamedTuple):
    """A stateful circuit's substep tensors. With alpha folded into the last layer's drive rows (weight and bias),
    v' = v + alpha (drive + gap current - v) is one pass: drive + update * v without gap junctions (update = 1 - alpha,
    per neuron), drive + update @ v with them (update = alpha (G - diag(G 1)) + diag(1 - alpha); CSR: G's entries
    and the diagonal)."""

    weights: list[Tensor]  # every layer's, as `_feed` takes them (the last one scaled)
    biases: list[Tensor | None]
    update: Tensor
    blocks: tuple[tuple[int, int, Tensor | None], ...]  # a dense first layer's block per layer-0 piece (see `_blocks`)


def _segments(activations: list[str]) -> tuple[tuple[int, int, str], ...]:
    """Row ranges of one activation each, in order."""
    segments: list[list] = []
    for row, activation in enumerate(activations):
        if segments and segments[-1][2] == activation:
            segments[-1][1] = row + 1
        else:
            segments.append([row, row + 1, activation])
    return tuple(map(tuple, segments))


def step_fraction(rate: Tensor, euler: bool) -> Tensor:
    """alpha, the share of the way to its input a leaky neuron moves in one substep, for dt / tau = `rate`:
    dt / tau (explicit Euler) or 1 - exp(-dt / tau) (exponential Euler)."""
    return rate if euler else -torch.expm1(-rate)


def _as_slice(rows: Sequence[int]) -> slice | None:
    """Rows that are one ascending run, as a slice (a view instead of a copy), else None."""
    if rows and tuple(rows) == tuple(range(rows[0], rows[0] + len(rows))):
        return slice(rows[0], rows[0] + len(rows))
    return None


def _row_range(rows: list[int], cols: list[int], start: int, end: int) -> tuple[int, int]:
    """The rows with an entry in columns start..end-1, as one range ((0, 0) if none)."""
    inside = [r for r, c in zip(rows, cols, strict=True) if start <= c < end]
    return (min(inside), max(inside) + 1) if inside else (0, 0)


def _as_rows(x: Tensor, width: int, dtype: torch.dtype) -> Tensor:
    """x as (rows, width) of `dtype`; x itself where it already is (a rollout's every step: no dispatch)."""
    if x.dim() != 2 or x.shape[1] != width:
        x = x.reshape(-1, width)
    return x if x.dtype == dtype else x.to(dtype)


def _use_sparse(execution: str, n: int, m: int, density: float) -> bool:
    return execution == "sparse" or (execution == "auto" and n * m >= SPARSE_MIN_ENTRIES and density <= SPARSE_MAX_DENSITY)


def _csr_layout(rows: Tensor, cols: Tensor, n: int, m: int) -> tuple[Tensor, Tensor, Tensor]:
    """CSR row pointers, columns in row order, and the order that sorts entries so."""
    order = torch.argsort(rows * m + cols)
    crow = torch.zeros(n + 1, dtype=torch.long)
    crow[1:] = torch.bincount(rows, minlength=n).cumsum(0)
    return crow, cols[order].contiguous(), order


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
        self.input_names = [i.node for i in plan.inputs if i.kind not in ("state", "delay")]
        self.output_names = list(plan.outputs)
        self.unit_names = [list(layer.units) for layer in plan.layers]
        self.theta = nn.Parameter(torch.tensor([p.init for p in plan.parameters], dtype=torch.float32))
        bounds = torch.tensor([_SIGN_BOUNDS[p.sign] for p in plan.parameters], dtype=torch.float32).reshape(-1, 2)
        self.register_buffer("lower", bounds[:, 0].contiguous())
        self.register_buffer("upper", bounds[:, 1].contiguous())
        self._constrained = any(p.sign != "unsigned" for p in plan.parameters)
        self.register_buffer("zero", torch.zeros(1))
        self.register_buffer("fixed", torch.tensor(plan.fixed, dtype=torch.float32))
        # Scaled parameters (a weight from data: synapse count x a learnable strength) come after the fixed values.
        self._scaled = bool(plan.scaled)
        self.register_buffer("scaled_index", torch.tensor([k for k, _ in plan.scaled], dtype=torch.long), persistent=False)
        self.register_buffer("scaled_factor", torch.tensor([f for _, f in plan.scaled], dtype=torch.float32), persistent=False)
        self._weights_cache: tuple[Tensor, list[Tensor]] | None = None
        self._shared_weights: list[Tensor] | None = None  # inside `shared_weights()`
        self._population_cache: tuple[Tensor, int, list[Tensor]] | None = None
        self._scratch: dict[str, Tensor] = {}  # a stateful step's buffers, reused without autograd (`_kept`)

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
        self.state: Tensor | None = None  # a stateful circuit's state while forward() runs it, as in the seed

        self._layers: list[_Layer] = []
        slot_maps: list[Tensor] = []  # every layer's entries, flat, gathered from `values` in one go
        for k, lp in enumerate(plan.layers):
            n, m = lp.shape
            rows, cols, slots = (torch.tensor(x, dtype=torch.long) for x in (lp.rows, lp.cols, lp.slots))
            sparse = _use_sparse(execution, n, m, lp.density)
            slot_maps.append(self._index_map(f"{k}", rows, cols, slots, n, m, sparse))
            # row ranges of one activation: the plan groups units by activation
            self.register_buffer(f"bias{k}", torch.tensor(lp.bias).reshape(n, 1), persistent=False)
            self._layers.append(_Layer(k, (n, m), sparse, _segments(lp.activation), any(lp.bias), len(slot_maps[-1])))
        self._state_layout: _State | None = None
        self.state_names: list[str] = []  # the leaky neurons, in the state's order
        if plan.dynamics is not None:
            slot_maps += self._init_dynamics(plan, execution)
        self.register_buffer("slots", torch.cat(slot_maps), persistent=False)
        rows = list(plan.output_rows)
        self._output_identity = rows == list(range(plan.layers[-1].shape[0]))
        self.register_buffer("output_rows", torch.tensor(rows, dtype=torch.long), persistent=False)

    def _index_map(self, name: str, rows: Tensor, cols: Tensor, slots: Tensor, n: int, m: int, sparse: bool) -> Tensor:
        """A matrix's slots: flat n x m (dense, 0 = no entry) or in CSR order with its `crow{name}`, `col{name}`."""
        if sparse:
            crow, col, order = _csr_layout(rows, cols, n, m)
            self.register_buffer(f"crow{name}", crow, persistent=False)
            self.register_buffer(f"col{name}", col, persistent=False)
            return slots[order]
        index = torch.zeros(n, m, dtype=torch.long)
        index[rows, cols] = slots
        return index.flatten()

    def _init_dynamics(self, plan: Plan, execution: Execution) -> list[Tensor]:
        """Buffers of the stateful part; returns its slot maps (time constants, then gap junctions)."""
        dyn = plan.dynamics
        n, taps = len(dyn.units), len(dyn.taps)
        long = torch.long
        self.state_names = list(dyn.units)
        # the state at rest, one column: v = rest, then every delayed value 0
        initial = torch.cat([torch.tensor(dyn.rest).reshape(n, 1), torch.zeros(dyn.depth * taps, 1)])
        self.register_buffer("initial", initial, persistent=False)
        self.register_buffer("drive_rows", torch.tensor(dyn.drive_rows, dtype=long), persistent=False)
        self.register_buffer("tap_rows", torch.tensor(dyn.tap_rows, dtype=long), persistent=False)
        self.register_buffer("delay_sources", torch.tensor(dyn.delay_sources, dtype=long), persistent=False)
        # a dense first layer multiplies layer 0's pieces (inputs, f(v), delayed values) by their blocks of columns,
        # each only over the rows where its block has entries (f(v) feeds only the neurons that the leaky ones drive)
        sizes = [len(self.input_names), n] + ([len(dyn.delay_sources)] if dyn.delay_sources else [])
        bounds = list(itertools.accumulate([0, *sizes]))
        first = plan.layers[0]
        self._pieces = tuple((*_row_range(first.rows, first.cols, a, b), a, b) for a, b in itertools.pairwise(bounds))
        # the last layer's rows that step reads, as views where they are one run (the plan groups them by class)
        self._cuts = {name: _as_slice(rows) for name, rows in
                      (("drive_rows", dyn.drive_rows), ("output_rows", plan.output_rows), ("tap_rows", dyn.tap_rows))}
        maps = [torch.tensor(dyn.tau_slots, dtype=long)]
        gap = "none"
        if dyn.gap_slots:
            rows, cols = torch.tensor(dyn.gap_rows, dtype=long), torch.tensor(dyn.gap_cols, dtype=long)
            gap = "sparse" if _use_sparse(execution, n, n, len(dyn.gap_slots) / (n * n)) else "dense"
            if gap == "sparse":  # G's entries and then its diagonal, in the order of their CSR layout
                self.register_buffer("gap_rows", rows, persistent=False)
                diagonal = torch.arange(n)
                crow, col, order = _csr_layout(torch.cat([rows, diagonal]), torch.cat([cols, diagonal]), n, n)
                for name, buffer in (("crow_gap", crow), ("col_gap", col), ("order_gap", order)):
                    self.register_buffer(name, buffer, persistent=False)
                maps.append(torch.tensor(dyn.gap_slots, dtype=long))
            else:
                maps.append(self._index_map("_gap", rows, cols, torch.tensor(dyn.gap_slots, dtype=long), n, n, False))
        last = self._layers[-1]
        if last.sparse:  # each CSR entry's row, to scale the drive rows by alpha
            entry_rows = torch.repeat_interleave(torch.arange(last.shape[0]), torch.diff(getattr(self, f"crow{last.index}")))
            self.register_buffer("last_entry_rows", entry_rows, persistent=False)
        integration = dyn.integration
        self._state_layout = _State(n, taps, dyn.depth, integration.substeps, integration.timestep / integration.substeps,
                                    integration.method == "euler", _segments(dyn.activation), gap,
                                    len(maps[1]) if len(maps) > 1 else 0, dyn.held_drive)
        return maps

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

    @property
    def gap_execution(self) -> str:
        """How the gap junctions' product runs: 'dense', 'sparse' (CSR) or 'none' (no gap junctions)."""
        return "none" if self._state_layout is None else self._state_layout.gap

    def reset(self) -> None:
        """Start again: the step counter at 0 and, for a stateful circuit, no state (the next call starts at rest)."""
        self.timestep = 0
        self.state = None

    # ----------------------------------------------------------------------------------------
    # state

    @property
    def stateful(self) -> bool:
        """Whether outputs depend on the past: leaky neurons or delayed synapses."""
        return self._state_layout is not None

    @property
    def state_size(self) -> int:
        return 0 if self._state_layout is None else self._state_layout.size

    def restart(self, state: Tensor, starting: Tensor) -> Tensor:
        """`state` with the rows where `starting` (B, 1) is true back at the initial state: episodes that begin."""
        if self._state_layout is None:
            return state
        return torch.where(starting.T, self.initial.to(state.dtype), state.T).T  # feature-major, as `step` keeps it

    def initial_state(self, batch: int) -> Tensor:
        """(batch, state_size): every leaky neuron at its resting level, every delayed value 0.

        Stored feature-major (the transpose of a contiguous (state_size, batch)), as `step` returns it: each
        neuron's batch is contiguous, which `step` reads without copies.
        """
        if self._state_layout is None:
            return self.theta.new_zeros(batch, 0)
        return self.initial.to(self.theta.dtype).expand(-1, batch).contiguous().T

    def step(self, x0: Tensor, state: Tensor, theta: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """One control step: (input layer (B, n_inputs), state (B, state_size)) -> (outputs (B, n_outputs), new state).

        Inputs are held over the step's substeps. `theta` (B, n_parameters) gives every sample its own
        parameters, as in `run`. Functional: nothing in the module changes, so gradients flow through time.
        """
        if self._state_layout is None:
            return self.run(x0, theta=theta), state
        return self._step(x0, state, theta)

    def _step(self, x0: Tensor, state: Tensor, theta: Tensor | None, trace: list[Tensor] | None = None) -> tuple[Tensor, Tensor]:
        """`step`; with `trace`, the last substep's layers (B, n_l) are appended to it."""
        layout = self._state_layout
        if state.shape != (x0.shape[0], layout.size):
            raise ValueError(f"state has shape {tuple(state.shape)}; expected ({x0.shape[0]}, {layout.size})")
        leak = (self._weights_for_run() if theta is None else self._population_weights(theta))[-1]
        n, taps = layout.units, layout.taps
        v, history = (state[:, :n].T, state[:, n:].T) if taps else (state.T, None)
        pieces = [x0.T, None] + ([history.index_select(0, self.delay_sources)] if len(self.delay_sources) else [])
        # Layer 0 in one buffer, f(v) written straight into it, where a single product reads it (a CSR first
        # layer, a population) and no gradient is needed; else in pieces (see `_feed`).
        assemble = not torch.is_grad_enabled() and (theta is not None or self._layers[0].sparse)
        # without autograd or a trace, v moves on in the last layer's drive rows (rows no output or tap reads), and
        # every substep but the last writes that layer into one of two kept buffers (the last one's is returned)
        inplace = trace is None and not torch.is_grad_enabled()
        spares = inplace and theta is None
        held = None  # the first substep's drives, where every substep's are the same (`held_drive`)
        for substep in range(layout.substeps):
            last = substep == layout.substeps - 1
            if held is not None and not last:  # between the first substep and the last, v alone moves on
                v = self._advance(held, v, leak.update, inplace=False)
                continue
            if assemble:
                layer0 = self._layer0(pieces, v)
            else:
                pieces[1] = self._activate_segments(layout.segments, v, inplace=False)
                layer0 = pieces
            out = self._kept(f"substep{substep % 2}", (self._layers[-1].shape[0], v.shape[1]), v) if spares and not last else None
            y = self._feed(layer0, leak.weights, leak.biases, theta is not None, trace if last else None, leak.blocks, out)
            drive = self._take(y, "drive_rows")
            if layout.held_drive and not last:
                held = drive.clone() if inplace else drive  # the advance in place would write over it
            v = self._advance(drive, v, leak.update, inplace)
        outputs = self._take(y, "output_rows").T
        if not taps:  # v feature-major (n, B): its transpose is the state, batch-major, without a copy
            return outputs, v.T
        history = torch.cat([self._take(y, "tap_rows"), history[: (layout.depth - 1) * taps]])
        return outputs, torch.cat([v, history]).T

    def _kept(self, name: str, shape: tuple[int, int], like: Tensor) -> Tensor:
        """The buffer `name` of `shape`, kept between calls (no autograd): at connectome scale (10,000 x 4096) a fresh
        one costs more than writing it, the kernel zeroing each new page on its first touch."""
        buffer = self._scratch.get(name)
        if buffer is None or buffer.shape != shape or buffer.dtype != like.dtype or buffer.device != like.device:
            buffer = self._scratch[name] = like.new_empty(shape)
        return buffer

    def _layer0(self, pieces: list[Tensor | None], v: Tensor) -> Tensor:
        """[inputs, f(v), delayed] (n_0, B) in one kept buffer, f(v) written into it segment by segment (no autograd)."""
        sizes = [len(v) if p is None else len(p) for p in pieces]
        layer0 = self._kept("layer0", (sum(sizes), v.shape[1]), v)
        start = 0
        for piece, size in zip(pieces, sizes, strict=True):
            if piece is None:
                for a, b, activation in self._state_layout.segments:
                    _ACTIVATE_OUT[activation](v[a:b], layer0[start + a : start + b])
            else:
                layer0[start : start + size] = piece
            start += size
        return layer0

    def _take(self, y: Tensor, rows: str) -> Tensor:
        """The last layer's `rows` (a buffer's name): a view where they are one run, else a copy."""
        cut = self._cuts[rows]
        return y[cut] if cut is not None else y.index_select(0, getattr(self, rows))

    def _advance(self, drive: Tensor, v: Tensor, update: Tensor, inplace: bool) -> Tensor:
        """v one substep on, from the drive rows (alpha folded in): drive + update * v, or + update @ v (see `_Leak`)."""
        if update.dim() == 3:  # a population's gap junctions, one matrix per sample
            return drive + torch.bmm(update, v.T.unsqueeze(-1)).squeeze(-1).T
        if self._state_layout.gap == "none":
            return drive.addcmul_(update, v) if inplace else torch.addcmul(drive, update, v)
        return drive.addmm_(update, v) if inplace else torch.addmm(drive, update, v)

    def _leak(self, layers: list[Tensor], last: Tensor, entries: list[Tensor]) -> _Leak:
        """The substep's tensors from the layers' weights, the last layer's entries and the time constants' and
        conductances' (per sample for a population, whose last layer is dense).

        With gap junctions of total conductance s into a neuron, tau dv/dt = drive + G v - (1 + s) v: a leak of rate
        (1 + s) / tau towards (drive + G v) / (1 + s). With alpha the step fraction of dt (1 + s) / tau,
        v' = (1 - alpha) v + beta (drive + G v), beta = alpha / (1 + s): explicit Euler exactly, and for exponential
        Euler exact in the neuron's own leak and conductance with its inputs and neighbours held, which keeps it
        stable for any conductance. beta is folded into the drive rows."""
        layout, layer = self._state_layout, self._layers[-1]
        n = layout.units
        rate = layout.dt / entries[0].clamp_min(TAU_FLOOR)  # (n,) or (B, n)
        g = entries[1] if layout.gap != "none" else None
        if g is None:
            row_sum = None
        elif layout.gap == "sparse":
            row_sum = torch.zeros(n, dtype=g.dtype, device=g.device).index_add(0, self.gap_rows, g)
        else:
            g = g.unflatten(-1, (n, n))
            row_sum = g.sum(-1)
        alpha = step_fraction(rate if row_sum is None else rate * (1 + row_sum), layout.euler)
        beta = alpha if row_sum is None else alpha / (1 + row_sum)
        scale = beta.new_ones(*beta.shape[:-1], layer.shape[0]).index_copy(-1, self.drive_rows, beta)
        weight = self._csr(layer, last * scale[self.last_entry_rows]) if layer.sparse else last * scale.unsqueeze(-1)
        rows_first = scale.T if scale.dim() == 2 else scale.unsqueeze(-1)  # (n_L, B) or (n_L, 1)
        bias = getattr(self, f"bias{layer.index}") * rows_first if layer.has_bias else None
        decay = 1 - alpha
        if layout.gap == "none":
            update = decay.T if decay.dim() == 2 else decay.unsqueeze(-1)
        elif layout.gap == "sparse":
            values = torch.cat([g * beta[self.gap_rows], decay])[self.order_gap]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                update = torch.sparse_csr_tensor(self.crow_gap, self.col_gap, values, (n, n), check_invariants=False)
        else:
            update = beta.unsqueeze(-1) * g + torch.diag_embed(decay)
        weights = [*layers[:-1], weight]
        return _Leak(weights, [*self._biases()[:-1], bias], update, self._first_blocks(weights[0]))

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
        q = _as_rows(joint_pos, self.n_joints, dtype)
        pieces = [q] * self._joint_classes
        if self._oscillators:
            if timesteps is None:
                t = torch.full((q.shape[0], 1), float(self.timestep), dtype=dtype, device=q.device)
            else:
                t = _as_rows(timesteps, 1, dtype).round()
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
        evolution-strategies population in one call); dense layers only. A stateful circuit advances
        its own `state` (starting at rest), and `record` shows the last substep (a leaky neuron's drive row holding alpha
        times its drive, as `_Leak` folds it in).
        """
        if self._state_layout is not None:
            return self._run_stateful(x0, record, theta)
        trace: list[Tensor] | None = [] if record else None
        weights = self._weights_for_run() if theta is None else self._population_weights(theta)
        x = self._feed(x0.T, weights, self._biases(), theta is not None, trace)
        if record:
            return trace
        if not self._output_identity:
            x = x[self.output_rows]
        return x.T

    def _run_stateful(self, x0: Tensor, record: bool, theta: Tensor | None) -> Tensor | list[Tensor]:
        if self.state is None:
            self.state = self.initial_state(x0.shape[0])
        elif self.state.shape[0] != x0.shape[0]:
            raise ValueError(f"the circuit holds a state for a batch of {self.state.shape[0]}, not {x0.shape[0]}: "
                             "call reset() to start another batch")
        trace: list[Tensor] | None = [] if record else None
        outputs, self.state = self._step(x0, self.state, theta, trace)
        return trace if record else outputs

    def _feed(self, x: Tensor | list[Tensor], weights: list[Tensor], biases: list[Tensor | None], population: bool,
              trace: list[Tensor] | None = None, blocks: tuple[tuple[int, int, Tensor | None], ...] = (),
              out: Tensor | None = None) -> Tensor:
        """The layers on a feature-major layer 0 (n_0, B): the last layer (n_L, B), written into `out` if given (no
        autograd, no population); with `trace`, each layer (B, n_l).

        Layer 0 may come in pieces (a stateful circuit's inputs, f(v) and delayed values): a dense first layer then
        multiplies each piece by its block of columns, instead of copying the pieces together.
        """
        if population:
            return self._feed_population(torch.cat(x) if isinstance(x, list) else x, weights, biases, trace)
        last = len(self._layers) - 1
        for k, (layer, weight, bias) in enumerate(zip(self._layers, weights, biases, strict=True)):
            into = out if out is not None and k == last else None
            if isinstance(x, list):
                if layer.sparse:
                    x = torch.cat(x)
                else:
                    x = self._blocks(x, blocks, bias, into)
                    x = self._activate_segments(layer.segments, x)
                    if trace is not None:
                        trace.append(x.T)
                    continue
            if bias is not None:  # dense or CSR: one pass writes the product onto the bias
                x = torch.addmm(bias, weight, x, out=into)
            elif layer.sparse:  # in place onto uninitialised memory (beta 0: not read): `@` fills zeros, then copies
                x = (x.new_empty(layer.shape[0], x.shape[1]) if into is None else into).addmm_(weight, x, beta=0)
            else:
                x = torch.mm(weight, x, out=into)
            x = self._activate_segments(layer.segments, x)
            if trace is not None:
                trace.append(x.T)
        return x

    def _feed_population(self, x: Tensor, weights: list[Tensor], biases: list[Tensor | None],
                         trace: list[Tensor] | None) -> Tensor:
        """`_feed` with a weight set per sample (B, n_l, n_{l-1}): the layers run batch-major, (B, n_l, 1), one `bmm`
        each and no transposes between them; returns the last layer feature-major (n_L, B), as `_feed` does."""
        x = x.T.unsqueeze(-1)
        for layer, weight, bias in zip(self._layers, weights, biases, strict=True):
            x = torch.bmm(weight, x)
            if bias is not None:  # (n_l, 1), or (n_l, B) where a stateful circuit scales it per sample
                x = x + (bias.T.unsqueeze(-1) if bias.shape[-1] > 1 else bias)
            x = self._activate_segments(layer.segments, x, dim=1)
            if trace is not None:
                trace.append(x.squeeze(-1))
        return x.squeeze(-1).T

    @staticmethod
    def _blocks(pieces: list[Tensor], blocks: tuple[tuple[int, int, Tensor | None], ...], bias: Tensor | None,
                into: Tensor | None = None) -> Tensor:
        """weight @ cat(pieces) + bias (into `into` if given): the first piece's block of columns over every row, each
        later block (built with the weights, `_first_blocks`) added in place onto its rows with entries."""
        (_, _, block), *rest = blocks
        out = torch.mm(block, pieces[0], out=into) if bias is None else torch.addmm(bias, block, pieces[0], out=into)
        for piece, (first, end, block) in zip(pieces[1:], rest, strict=True):
            if block is not None:
                out[first:end].addmm_(block, piece)
        return out

    def _first_blocks(self, weight: Tensor) -> tuple[tuple[int, int, Tensor | None], ...]:
        """A dense first layer's column block per layer-0 piece, over the rows where it has entries (the first piece's
        over every row); none for CSR or a population's (which concatenate the pieces)."""
        if self._layers[0].sparse or weight.dim() != 2:
            return ()
        (_, _, start, end), *rest = self._pieces
        return ((0, len(weight), weight[:, start:end]),
                *((first, last, weight[first:last, a:b] if last > first else None) for first, last, a, b in rest))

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
        """Split (..., total entries), laid out as `slots`, into each layer's: (..., n_l, n_{l-1}) if dense, flat if CSR;
        a stateful circuit's time constants and gap conductances follow, flat."""
        sizes = [layer.entries for layer in self._layers]
        layout = self._state_layout
        if layout is not None:
            sizes += [layout.units, layout.gap_entries]
        chunks = entries.split(sizes, dim=-1)
        layers = [c if layer.sparse else c.unflatten(-1, layer.shape) for layer, c in zip(self._layers, chunks, strict=False)]
        return layers + list(chunks[len(layers):])

    def layer_weights(self) -> list[Tensor]:
        """Each layer's weight matrix (n_l, n_{l-1}) as a dense tensor, as forward uses it."""
        return [w.to_dense() if layer.sparse else w for layer, w in zip(self._layers, self._build_weights(), strict=False)]

    def _weights_for_run(self) -> list[Tensor]:
        """Layer weights (then a stateful circuit's `_Leak`); without autograd on the CPU
        they are reused while `theta` is unchanged.

        A rollout calls forward once per environment step with the same weights; comparing `theta`
        to a snapshot costs one small op, rebuilding costs a clamp, a concat and a gather.
        """
        if self._shared_weights is not None:
            return self._shared_weights
        theta = self.theta
        if torch.is_grad_enabled() or theta.device.type != "cpu":
            return self._build_weights()
        cache = self._weights_cache
        if cache is not None and cache[0].dtype == theta.dtype and torch.equal(cache[0], theta):
            return cache[1]
        built = self._build_weights()
        self._weights_cache = (theta.detach().clone(), built)
        return built

    @contextmanager
    def shared_weights(self) -> Iterator[None]:
        """Build the weights once for every call inside: an unrolled sequence under autograd builds them once, not
        per step, and its gradient still reaches `theta` through each use. `theta` must not change inside."""
        self._shared_weights = self._build_weights()
        try:
            yield
        finally:
            self._shared_weights = None

    def values(self, w: Tensor) -> Tensor:
        """What the slots index: [0, w, fixed values, scaled parameters], along the last axis of `w`
        (the constrained weights, or a population of them)."""
        lead = w.shape[:-1]
        pieces = [self.zero.expand(*lead, 1), w, self.fixed.expand(*lead, -1)]
        if self._scaled:
            pieces.append(w.index_select(-1, self.scaled_index) * self.scaled_factor)
        return torch.cat(pieces, dim=-1)

    def _build_weights(self) -> list[Tensor]:
        values = self.values(self.weights())
        parts = self._per_layer(values.index_select(0, self.slots))
        out = [self._csr(layer, part) if layer.sparse else part for layer, part in zip(self._layers, parts, strict=False)]
        if self._state_layout is not None:
            out.append(self._leak(out, parts[len(out) - 1], parts[len(out):]))
        return out

    def _csr(self, layer: _Layer, entries: Tensor) -> Tensor:
        """A CSR layer's matrix from its entries in CSR order."""
        with warnings.catch_warnings():  # "sparse CSR support is in beta"
            warnings.simplefilter("ignore", UserWarning)
            crow, col = getattr(self, f"crow{layer.index}"), getattr(self, f"col{layer.index}")
            return torch.sparse_csr_tensor(crow, col, entries, layer.shape, check_invariants=False)

    def _biases(self) -> list[Tensor | None]:
        return [getattr(self, f"bias{layer.index}") if layer.has_bias else None for layer in self._layers]

    def _population_weights(self, theta: Tensor) -> list[Tensor]:
        """(B, n_l, n_{l-1}) weights per layer, one set per row of `theta` (then a stateful circuit's `_Leak`).

        Without autograd they are reused while the same, unmodified `theta` tensor comes back: an
        evolution-strategies rollout passes one population's weights for a whole episode.
        """
        if any(layer.sparse for layer in self._layers) or (self._state_layout and self._state_layout.gap == "sparse"):
            raise ValueError("per-sample weights need dense layers: compile with execution='dense'")
        cache = self._population_cache
        if not torch.is_grad_enabled() and cache is not None and cache[0] is theta and cache[1] == theta._version:
            return cache[2]
        w = torch.clamp(theta, self.lower, self.upper) if self._constrained else theta
        values = self.values(w)
        built = self._per_layer(values[:, self.slots])
        if self._state_layout is not None:
            layers = len(self._layers)
            built = [*built[:layers], self._leak(built[:layers], built[layers - 1], built[layers:])]
        self._population_cache = None if torch.is_grad_enabled() else (theta, theta._version, built)
        return built

    def _apply(self, fn, recurse=True):  # .to(), .double(), .cuda(): drop weights built for the old tensors
        self._weights_cache = self._population_cache = None
        self._scratch.clear()
        if self.state is not None:
            self.state = fn(self.state)
        return super()._apply(fn, recurse)

    def _activate_segments(self, segments: tuple[tuple[int, int, str], ...], x: Tensor, inplace: bool = True,
                           dim: int = 0) -> Tensor:
        """Each row range's activation along `dim` (units: 0 feature-major, 1 in a population's (B, n, 1))."""
        if len(segments) <= 1:  # none: a circuit whose only state is its delayed values
            return self._activation(segments[0][2], x) if segments else x
        if inplace and not torch.is_grad_enabled():  # rollouts: activate each row range in place
            for start, end, activation in segments:
                if activation != "identity":
                    _ACTIVATE_INPLACE[activation](x.narrow(dim, start, end - start))
            return x
        return torch.cat([self._activation(a, x.narrow(dim, start, end - start)) for start, end, a in segments], dim)

    def _activation(self, name: str, x: Tensor) -> Tensor:
        return _graded(x, self.saturated_slope) if name == "graded" else _ACTIVATE[name](x)
