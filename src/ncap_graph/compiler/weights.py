"""Building a compiled circuit's weights: one gather of every layer's index map from the parameter vector.

Every layer's matrix is `values[index_map]` with `values = [0, w, fixed, scaled]`, where `w` is the learnable
vector `theta` after the sign clamp and `scaled` the parameters (or products of them: factorised sharing) that a
fixed factor multiplies (a synapse count from data). Index 0 (a constant zero) is the mask: entries with no
synapse point at it, so sign constraints, weight sharing and sparsity are all one gather (of all layers' index
maps at once). A stateful circuit's time constants and gap conductances are read through the same gather and
folded into the step's tensors (`Leak`, `leak.py`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import NamedTuple

import torch
from torch import Tensor, nn

from .leak import Leak, LeakWeights
from .plan import Plan
from .sparse import Execution, Pattern, SparseWeight, csr_layout, use_sparse
from .step import StepLayout, segments

__all__ = ["SIGN_BOUNDS", "CircuitWeights", "Mask", "Weights"]

SIGN_BOUNDS = {"excitatory": (0.0, math.inf), "inhibitory": (-math.inf, 0.0), "unsigned": (-math.inf, math.inf),
               "positive": (0.0, math.inf)}


@dataclass(frozen=True)
class Layer:
    """One layer's weights as the module holds them: dense or CSR, its activation segments and its share of the slots."""

    index: int
    shape: tuple[int, int]
    sparse: bool
    segments: tuple[tuple[int, int, str], ...]  # (start row, end row, activation)
    has_bias: bool
    entries: int  # its share of `CircuitModule.slots`: n_l * n_{l-1} (dense) or its synapses (CSR)


class Mask(NamedTuple):
    """Per-sample factors on a population's weights, in the layouts `population_weights` builds them in.

    A lesion (a synapse's weight times 0, or times the share of its contacts left) as data. `layers[k]` (B, n_l, n_{l-1})
    multiplies layer k's matrix before a stateful circuit's time constants are folded into it; `gaps` (B, n, n), over the state's
    units (`Dynamics.units`), multiplies the gap conductances, so that a lesioned junction also leaves its neurons' leak (the
    total conductance) without it. None for a circuit without gap junctions.

    Attributes:
        layers: Per layer, the factors on its weights, (B, n_l, n_{l-1}).
        gaps: The factors on the gap conductances (B, n, n); None for a circuit without gap junctions.

    Examples:
        Member 0 without its torque synapses, member 1 intact:

        >>> import torch
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.weights import Mask
        >>> module = ng.compile_circuit("swimmer", joints=2).module
        >>> mask = Mask([torch.ones(2, *w.shape) for w in module.layer_weights()])
        >>> mask.layers[-1][0] = 0.0
        >>> weights = module.population_weights(module.theta.detach().repeat(2, 1), mask)
        >>> weights.layers[-1].abs().sum(dim=(1, 2))
        tensor([0., 4.])
    """

    layers: list[Tensor]
    gaps: Tensor | None = None


class Weights(NamedTuple):
    """Every layer's weights as built from `theta` (dense, or CSR), and a stateful circuit's `Leak`.

    Attributes:
        layers: Every layer's weight matrix (n_l, n_{l-1}), or a population's (B, n_l, n_{l-1}).
        leak: A stateful circuit's substep tensors; None for a memoryless circuit.

    Examples:
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer", joints=2).module
        >>> weights = module.population_weights(module.theta.detach().repeat(3, 1))  # three weight sets
        >>> [tuple(w.shape) for w in weights.layers], weights.leak
        ([(3, 6, 4), (3, 4, 6), (3, 4, 4), (3, 2, 4)], None)
    """

    layers: list[Tensor]
    leak: Leak | None


class CircuitWeights(LeakWeights):
    """The weights part of `CircuitModule`.

    Parameters, index maps and their buffers, and the builds (one weight set, a population's, with caches for rollouts).
    `step_layout` is None for a memoryless circuit.

    Examples:
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer", joints=2).module  # a CircuitModule is a CircuitWeights
        >>> module.weights().tolist()
        [1.0, 1.0, 1.0, -1.0]
        >>> [tuple(w.shape) for w in module.layer_weights()]
        [(6, 4), (4, 6), (4, 4), (2, 4)]
        >>> module.layer_weights()[-1]  # torque = m_d - m_v per joint
        tensor([[ 1.,  0., -1.,  0.],
                [ 0.,  1.,  0., -1.]], grad_fn=<ViewBackward0>)
    """

    def _register_weights(self, plan: Plan, execution: Execution) -> None:
        self.theta = nn.Parameter(torch.tensor([p.init for p in plan.parameters], dtype=torch.float32))
        bounds = torch.tensor([SIGN_BOUNDS[p.sign] for p in plan.parameters], dtype=torch.float32).reshape(-1, 2)
        self.register_buffer("lower", bounds[:, 0].contiguous())
        self.register_buffer("upper", bounds[:, 1].contiguous())
        self._constrained = any(p.sign != "unsigned" for p in plan.parameters)
        self.register_buffer("zero", torch.zeros(1))
        self.register_buffer("fixed", torch.tensor(plan.fixed, dtype=torch.float32))
        # Scaled parameters (a weight from data: synapse count x a learnable strength) come after the fixed values.
        self._scaled = bool(plan.scaled)
        # a product's factors, one row per factor, padded with the index of a constant 1 after the parameters
        arity = max((len(k) for k, _ in plan.scaled), default=1)
        pad = len(plan.parameters)
        rows = [[k[i] if i < len(k) else pad for k, _ in plan.scaled] for i in range(arity)]
        self.register_buffer("scaled_index", torch.tensor(rows, dtype=torch.long).reshape(arity, -1), persistent=False)
        self.register_buffer("scaled_factor", torch.tensor([f for _, f in plan.scaled], dtype=torch.float32), persistent=False)
        self._weights_cache: tuple[Tensor, Weights] | None = None
        self._shared_weights: Weights | None = None  # inside `shared_weights()`
        self._population_cache: tuple[Tensor, int, Mask | None, Weights] | None = None
        self._layers: list[Layer] = []
        slot_maps: list[Tensor] = []  # every layer's entries, flat, gathered from `values` in one go
        for k, lp in enumerate(plan.layers):
            n, m = lp.shape
            rows, cols, slots = (torch.tensor(x, dtype=torch.long) for x in (lp.rows, lp.cols, lp.slots))
            sparse = use_sparse(execution, n, m, lp.density)
            slot_maps.append(self._index_map(f"{k}", rows, cols, slots, n, m, sparse))
            self.register_buffer(f"bias{k}", torch.tensor(lp.bias).reshape(n, 1), persistent=False)
            self._layers.append(Layer(k, (n, m), sparse, segments(lp.activation), any(lp.bias), len(slot_maps[-1])))
        self.step_layout: StepLayout | None = None
        if plan.dynamics is not None:
            slot_maps += self._register_dynamics(plan, execution)
        self.register_buffer("slots", torch.cat(slot_maps), persistent=False)

    def _index_map(self, name: str, rows: Tensor, cols: Tensor, slots: Tensor, n: int, m: int, sparse: bool) -> Tensor:
        """A matrix's slots: flat n x m (dense, 0 = no entry) or in CSR order with its `crow{name}`, `col{name}`."""
        if sparse:
            crow, col, order = csr_layout(rows, cols, n, m)
            self._register_pattern(name, Pattern.of(crow, col, (n, m)))
            return slots[order]
        index = torch.zeros(n, m, dtype=torch.long)
        index[rows, cols] = slots
        return index.flatten()

    def _register_pattern(self, name: str, pattern: Pattern) -> None:
        """A CSR matrix's layout as buffers (they follow the module's device): `crow{name}`, `col{name}` and the rest."""
        for field in Pattern._fields[1:]:
            self.register_buffer(f"{field.replace('_', '')}{name}", getattr(pattern, field), persistent=False)

    def _pattern(self, name: str, shape: tuple[int, int]) -> Pattern:
        return Pattern(shape, *(getattr(self, f"{field.replace('_', '')}{name}") for field in Pattern._fields[1:]))

    def weights(self) -> Tensor:
        """The learnable weights as the circuit uses them (sign constraints applied).

        Returns:
            `theta` clamped to each parameter's sign, (n_parameters,).
        """
        if not self._constrained:
            return self.theta
        return torch.clamp(self.theta, self.lower, self.upper)

    def values(self, w: Tensor) -> Tensor:
        """What the slots index.

        [0, w, fixed values, scaled parameters], along the last axis of `w` (the constrained weights, or a population of them).

        Args:
            w: The constrained weights (n_parameters,), or a population's (B, n_parameters).

        Returns:
            The value vector (..., 1 + n_parameters + fixed + scaled) that every slot indexes.

        Examples:
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer", joints=2).module
            >>> module.values(module.weights()).tolist()  # 0, the 4 parameters, 9 fixed values (the relays' 1 last)
            [0.0, 1.0, 1.0, 1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0]
        """
        lead = w.shape[:-1]
        pieces = [self.zero.expand(*lead, 1), w, self.fixed.expand(*lead, -1)]
        if self._scaled:
            factors = w if len(self.scaled_index) == 1 else torch.cat([w, torch.ones_like(w[..., :1])], dim=-1)
            product = factors.index_select(-1, self.scaled_index[0])
            for index in self.scaled_index[1:]:
                product = product * factors.index_select(-1, index)
            pieces.append(product * self.scaled_factor)
        return torch.cat(pieces, dim=-1)

    def layer_biases(self) -> list[Tensor | None]:
        """Each layer's bias (n_l, 1), None where it has none.

        Returns:
            One entry per layer.
        """
        return [getattr(self, f"bias{layer.index}") if layer.has_bias else None for layer in self._layers]

    def layer_weights(self) -> list[Tensor]:
        """Each layer's weight matrix (n_l, n_{l-1}) as a dense tensor, as forward uses it.

        Returns:
            One matrix per layer (CSR layers made dense), with their gradient to `theta`.
        """
        return [w.to_dense() if layer.sparse else w for layer, w in zip(self._layers, self._build_weights().layers, strict=True)]

    def layer_mask(self, k: int) -> Tensor:
        """Layer k's 0/1 synapse mask (n_l, n_{l-1}): 1 where a synapse or relay connects.

        Args:
            k: The layer's index (0 is the first layer of weights).

        Returns:
            The mask, of `theta`'s dtype.

        Examples:
            >>> import ncap_graph as ng
            >>> ng.compile_circuit("swimmer", joints=2).module.layer_mask(3)
            tensor([[1., 0., 1., 0.],
                    [0., 1., 0., 1.]])
        """
        layer, slots = self._layers[k], self._per_layer(self.slots)[k]
        if not layer.sparse:
            return (slots != 0).to(self.theta.dtype)
        mask = torch.zeros(layer.shape, dtype=self.theta.dtype, device=slots.device)
        mask[getattr(self, f"rows{k}"), getattr(self, f"col{k}")] = 1.0
        return mask

    def _per_layer(self, entries: Tensor) -> list[Tensor]:
        """Split (..., total entries), laid out as `slots`, into each layer's.

        (..., n_l, n_{l-1}) if dense, flat if CSR; a stateful circuit's time constants and gap conductances follow, flat.
        """
        sizes = [layer.entries for layer in self._layers]
        layout = self.step_layout
        if layout is not None:
            sizes += [layout.units, layout.gap_entries]
        chunks = entries.split(sizes, dim=-1)
        layers = [c if layer.sparse else c.unflatten(-1, layer.shape) for layer, c in zip(self._layers, chunks, strict=False)]
        return layers + list(chunks[len(layers):])

    def _weights_for_run(self) -> Weights:
        """The weights; without autograd on the CPU they are reused while `theta` is unchanged.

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
        """Build the weights once for every call inside.

        An unrolled sequence under autograd builds them once, not per step, and its gradient still reaches `theta` through each
        use. `theta` must not change inside.

        Yields:
            Nothing: the module's calls inside use the weights built on entry.

        Examples:
            >>> import torch
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer", joints=2).module
            >>> with module.shared_weights():
            ...     loss = sum(module(torch.zeros(1, 2)).sum() for _ in range(3))  # three steps, one build
            >>> loss.backward()
            >>> module.theta.grad
            tensor([0., 3., 3., 0.])
        """
        self._shared_weights = self._build_weights()
        try:
            yield
        finally:
            self._shared_weights = None

    def _build_weights(self) -> Weights:
        values = self.values(self.weights())
        parts = self._per_layer(values.index_select(0, self.slots))
        out = [self._csr(layer, part) if layer.sparse else part for layer, part in zip(self._layers, parts, strict=False)]
        leak = None if self.step_layout is None else self._leak(out, parts[len(out) - 1], parts[len(out):])
        return Weights(out, leak)

    def population_weights(self, theta: Tensor, mask: Mask | None = None) -> Weights:
        """The weights of a population: one set per row of `theta`.

        (B, n_l, n_{l-1}) weights per layer, one set per row of `theta` (and a stateful circuit's `Leak`), each multiplied by its
        row of `mask` if given.

        Without autograd they are reused while the same, unmodified `theta` tensor (and the same mask) comes back: an
        evolution-strategies rollout passes one population's weights for a whole episode.

        Args:
            theta: (B, n_parameters) raw weight sets, one per sample (clamped to their signs here).
            mask: Per-sample factors on the weights (a lesion), or None.

        Returns:
            The population's weights, (B, n_l, n_{l-1}) per layer.

        Raises:
            ValueError: A layer or the gap junctions run as CSR, or `mask` does not match the layers and gap junctions.

        Examples:
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer", joints=2).module
            >>> theta = module.theta.detach().repeat(2, 1)
            >>> theta[1] *= 2.0
            >>> weights = module.population_weights(theta)
            >>> weights.layers[2][:, 0].tolist()  # each member's weights onto m_d[0], from b_d[0] and b_v[0]
            [[1.0, 0.0, -1.0, 0.0], [2.0, 0.0, -2.0, 0.0]]
        """
        if any(layer.sparse for layer in self._layers) or (self.step_layout and self.step_layout.gap == "sparse"):
            raise ValueError("per-sample weights need dense layers: compile with execution='dense'")
        cache = self._population_cache
        if (not torch.is_grad_enabled() and cache is not None and cache[0] is theta and cache[1] == theta._version
                and cache[2] is mask):
            return cache[3]
        w = torch.clamp(theta, self.lower, self.upper) if self._constrained else theta
        parts = self._per_layer(self.values(w)[:, self.slots])
        n = len(self._layers)
        if mask is not None:
            parts = self._masked(parts, mask)
        layers = parts[:n]
        built = Weights(layers, None if self.step_layout is None else self._leak(layers, layers[-1], parts[n:]))
        self._population_cache = None if torch.is_grad_enabled() else (theta, theta._version, mask, built)
        return built

    def _masked(self, parts: list[Tensor], mask: Mask) -> list[Tensor]:
        """`_per_layer`'s parts of a population times `mask`: the layers', and the dense gap matrix's if any."""
        n = len(self._layers)
        if len(mask.layers) != n or (mask.gaps is not None) != (self.step_layout is not None and self.step_layout.gap == "dense"):
            raise ValueError("the mask needs a factor per layer, and one for the gap junctions exactly where there are some")
        layers = [part * factor.to(part) for part, factor in zip(parts[:n], mask.layers, strict=True)]
        rest = parts[n:]
        if mask.gaps is not None:
            rest = [rest[0], rest[1] * mask.gaps.to(rest[1]).flatten(-2)]
        return layers + rest

    def _csr(self, layer: Layer, entries: Tensor) -> SparseWeight:
        """A CSR layer's matrix from its entries in CSR order."""
        return SparseWeight(entries, self._pattern(f"{layer.index}", layer.shape))
