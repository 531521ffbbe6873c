"""A stateful circuit's substep tensors: time constants and gap conductances folded into the last layer and v's update.

`CircuitWeights` (`weights.py`) builds every weight in one gather; this is its stateful part: the buffers of the
time constants and gap junctions, registered with the layers', and the fold of what the gather gives them into
`Leak`, the tensors one substep multiplies by (see `step` for the equations).
"""

from __future__ import annotations

import itertools
from typing import NamedTuple

import torch
from torch import Tensor, nn

from .plan import Plan
from .sparse import Execution, Pattern, SparseWeight, csr_layout, use_sparse
from .step import StepLayout

__all__ = ["TAU_FLOOR", "Leak", "LeakWeights"]

TAU_FLOOR = 1e-6  # seconds: a learnable tau clamped at 0 still gives a finite dt / tau


class Leak(NamedTuple):
    """A stateful circuit's substep tensors.

    With beta folded into the last layer's drive rows (weight and bias), v' = drive + (1 - alpha) v + beta G v is one pass: drive
    + update * v without gap junctions (update = 1 - alpha, per neuron), drive + update @ v with them (update = beta G - ... +
    diag(1 - alpha); CSR: G's entries and the diagonal). See `step` for the equations.

    Attributes:
        weights: Every layer's weights, as the layers take them, the last one's drive rows scaled by beta.
        biases: Every layer's bias, the last one's drive rows scaled by beta (None where a layer has none).
        update: v's factor in v' = drive + update v: 1 - alpha per neuron (n, 1) or per sample (n, B) without gap junctions,
            else a matrix (n, n), or one per sample (B, n, n).
        blocks: A dense first layer's column block per layer-0 piece (inputs, f(v), delayed values), with the rows where
            each has entries; empty for CSR or a population.

    Examples:
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer_fast", joints=2).module  # leaky B-neurons, tau 20 ms, dt 3 ms
        >>> leak = module.population_weights(module.theta.detach().repeat(2, 1)).leak
        >>> leak.update  # 1 - alpha = exp(-dt / tau), per neuron and sample
        tensor([[0.8607, 0.8607],
                [0.8607, 0.8607],
                [0.8607, 0.8607],
                [0.8607, 0.8607]])
    """

    weights: list[Tensor]  # every layer's, as `_feed` takes them (the last one scaled)
    biases: list[Tensor | None]
    update: Tensor | SparseWeight
    blocks: tuple[tuple[int, int, Tensor | None], ...]  # a dense first layer's block per layer-0 piece (see `_first_blocks`)


def step_fraction(rate: Tensor, euler: bool) -> Tensor:
    """alpha, the share of the way to its input a leaky neuron moves in one substep, for dt / tau = `rate`.

    Dt / tau (explicit Euler) or 1 - exp(-dt / tau) (exponential Euler).
    """
    return rate if euler else -torch.expm1(-rate)


def _row_range(rows: tuple[int, ...], cols: tuple[int, ...], start: int, end: int) -> tuple[int, int]:
    """The rows with an entry in columns start..end-1, as one range ((0, 0) if none)."""
    inside = [r for r, c in zip(rows, cols, strict=True) if start <= c < end]
    return (min(inside), max(inside) + 1) if inside else (0, 0)


class LeakWeights(nn.Module):
    """The stateful part of `CircuitWeights`, its subclass: the dynamics' buffers and the fold into `Leak`.

    It reads what `CircuitWeights` registers and builds: the layers (`_layers`), their CSR patterns (`_pattern`,
    `_index_map`, `_csr`) and biases (`layer_biases`).

    Examples:
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer_fast", joints=2).module  # a CircuitModule is a LeakWeights
        >>> module.step_layout.units, module.gap_execution, module.population_weights(module.theta[None]).leak.update.shape
        (4, 'none', torch.Size([4, 1]))
    """

    step_layout: StepLayout | None

    def _register_dynamics(self, plan: Plan, execution: Execution) -> list[Tensor]:
        """Buffers of the stateful part; returns its slot maps (time constants, then gap junctions)."""
        dyn = plan.dynamics
        n, long = len(dyn.units), torch.long
        # a dense first layer multiplies layer 0's pieces (inputs, f(v), delayed values) by their blocks of columns,
        # each only over the rows where its block has entries (f(v) feeds only the neurons that the leaky ones drive)
        n_inputs = sum(i.kind not in ("state", "delay") for i in plan.inputs)
        sizes = [n_inputs, n] + ([len(dyn.delay_sources)] if dyn.delay_sources else [])
        bounds = list(itertools.accumulate([0, *sizes]))
        first = plan.layers[0]
        self._pieces = tuple((*_row_range(first.rows, first.cols, a, b), a, b) for a, b in itertools.pairwise(bounds))
        maps = [torch.tensor(dyn.tau_slots, dtype=long)]
        gap = "none"
        if dyn.gap_slots:
            rows, cols = torch.tensor(dyn.gap_rows, dtype=long), torch.tensor(dyn.gap_cols, dtype=long)
            gap = "sparse" if use_sparse(execution, n, n, len(dyn.gap_slots) / (n * n)) else "dense"
            if gap == "sparse":  # G's entries and then its diagonal, in the order of their CSR layout
                self.register_buffer("gap_rows", rows, persistent=False)
                diagonal = torch.arange(n)
                crow, col, order = csr_layout(torch.cat([rows, diagonal]), torch.cat([cols, diagonal]), n, n)
                self._register_pattern("_gap", Pattern.of(crow, col, (n, n)))
                self.register_buffer("order_gap", order, persistent=False)
                maps.append(torch.tensor(dyn.gap_slots, dtype=long))
            else:
                maps.append(self._index_map("_gap", rows, cols, torch.tensor(dyn.gap_slots, dtype=long), n, n, False))
        self.register_buffer("drive_rows", torch.tensor(dyn.drive_rows, dtype=long), persistent=False)
        self.step_layout = StepLayout.from_plan(plan, gap, len(maps[1]) if len(maps) > 1 else 0)
        return maps

    def _leak(self, layers: list[Tensor], last: Tensor, entries: list[Tensor]) -> Leak:
        """The substep's tensors for a stateful circuit (see `Leak`).

        The substep's tensors from the layers' weights, the last layer's entries and the time constants' and conductances' (per
        sample for a population, whose last layer is dense).

        With gap junctions of total conductance s into a neuron, tau dv/dt = drive + G v - (1 + s) v: a leak of rate
        (1 + s) / tau towards (drive + G v) / (1 + s). With alpha the step fraction of dt (1 + s) / tau,
        v' = (1 - alpha) v + beta (drive + G v), beta = alpha / (1 + s): explicit Euler exactly, and for exponential
        Euler exact in the neuron's own leak and conductance with its inputs and neighbours held, which keeps it
        stable for any conductance. beta is folded into the drive rows.
        """
        layout, layer = self.step_layout, self._layers[-1]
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
        weight = (self._csr(layer, last * scale[getattr(self, f"rows{layer.index}")]) if layer.sparse else
                  last * scale.unsqueeze(-1))
        rows_first = scale.T if scale.dim() == 2 else scale.unsqueeze(-1)  # (n_L, B) or (n_L, 1)
        bias = getattr(self, f"bias{layer.index}") * rows_first if layer.has_bias else None
        decay = 1 - alpha
        if layout.gap == "none":
            update = decay.T if decay.dim() == 2 else decay.unsqueeze(-1)
        elif layout.gap == "sparse":
            values = torch.cat([g * beta[self.gap_rows], decay])[self.order_gap]
            update = SparseWeight(values, self._pattern("_gap", (n, n)))
        else:
            update = beta.unsqueeze(-1) * g + torch.diag_embed(decay)
        weights = [*layers[:-1], weight]
        return Leak(weights, [*self.layer_biases()[:-1], bias], update, self._first_blocks(weights[0]))

    def _first_blocks(self, weight: Tensor) -> tuple[tuple[int, int, Tensor | None], ...]:
        """A dense first layer's column block per layer-0 piece.

        Over the rows where it has entries (the first piece's over every row); none for CSR or a population's (which concatenate
        the pieces).
        """
        if self._layers[0].sparse or weight.dim() != 2:
            return ()
        (_, _, start, end), *rest = self._pieces
        return ((0, len(weight), weight[:, start:end]),
                *((first, last, weight[first:last, a:b] if last > first else None) for first, last, a, b in rest))
