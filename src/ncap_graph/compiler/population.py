"""A population of one compiled circuit's weight sets, stepped in numpy: what search methods evaluate on the CPU.

An evolution-strategies rollout calls the circuit once per environment step, one weight set per swimmer and no
gradient. At the swimmer's size (tens of units) such a call is ~35 small operations, and torch's dispatch
(2-3 µs each) costs more than their arithmetic; numpy's costs under 1 µs (the swimmer at 8 samples: ~33 µs a
call against torch's ~80, ~130 with leaky neurons). So the weights are built once per population by the module
itself (`CircuitModule.population_weights`: the same gather, sign clamp and folded time constants), and the
step is the one `step.control_step` defines, executed here batch-major: the products
`(B, n_l, n_{l-1}) @ (B, n_{l-1}, 1)`, the bias added after, activations in place, v' = drive + update v, in the
module's dtype. The input layer is the module's own encoding (`encoding.InputLayout`), in numpy.

A large, sparse matrix (where the module's `execution='auto'` would take CSR: the whole connectome's layers and
gap junctions, ~4% full) is kept as its entries instead, every weight set's on one shared pattern: its product is
a gather of the columns, a multiply and a sum per row (a CSR matrix of ones), ~E x B operations against the dense
product's n x m x B: a control step of the whole connectome, 8 weight sets x 2 episodes, 4x faster
(docs/whole-worm.md, "Speed and memory"). Where the gap junctions are such entries too, their product joins the
last layer's (which then reads [layer L-1, v]), so a substep of the whole connectome is two products, not three.

The inputs are the module's bit for bit. The outputs equal the module's to rounding, not always bit for bit:
numpy's products go through BLAS, which sums in another order than torch's `bmm`, and torch fuses the leaky
update's multiply and add. Tests: random circuits against the reference interpreter (`tests/test_dynamics.py`)
and the shipped circuits against the module (`tests/rl/test_policies.py`).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping
from typing import NamedTuple

import numpy as np
import torch

from .module import CircuitModule
from .sparse import use_sparse
from .step import Rows, Segments, StepLayout, as_slice, control_step
from .weights import Mask

__all__ = ["NumpyPopulation"]


def _sigmoid(x: np.ndarray) -> np.ndarray:
    np.negative(x, out=x)
    with np.errstate(over="ignore"):  # exp(-x) = inf for very negative x: its sigmoid is 0, as torch's
        np.exp(x, out=x)
    x += 1.0
    return np.reciprocal(x, out=x)


def clamp(x: np.ndarray, low: float, high: float, out: np.ndarray | None = None) -> np.ndarray:
    """torch.clamp's min(max(x, low), high) as two ufuncs: `np.clip` costs ~5 µs a call in its Python wrappers."""
    return np.minimum(np.maximum(x, low, out=out), high, out=out)


_ACTIVATE: dict[str, Callable[[np.ndarray], object]] = {  # in place; identity: nothing to do
    "graded": lambda x: clamp(x, 0.0, 1.0, out=x),
    "relu": lambda x: np.maximum(x, 0.0, out=x),
    "tanh": lambda x: np.tanh(x, out=x),
    "sigmoid": _sigmoid,
}


def _activate(segments: Segments, x: np.ndarray) -> np.ndarray:
    """Each row range's activation in place on units along axis 1."""
    for start, end, activation in segments:
        if activation != "identity":
            _ACTIVATE[activation](x[:, start:end])
    return x


def _product(weight: np.ndarray, x: np.ndarray, repeats: int) -> np.ndarray:
    """Each sample's weight @ x: (B, n) from weights (B / repeats, n, m), each set read by `repeats` consecutive rows of x (B, m).

    The rows that share a set are one matrix product: its weights are read once, not once a row.
    """
    if repeats == 1:
        return np.matmul(weight, x[:, :, None])[:, :, 0]
    sets, n = weight.shape[:2]
    return np.matmul(weight, x.reshape(sets, repeats, -1).transpose(0, 2, 1)).transpose(0, 2, 1).reshape(-1, n)


class _Entries(NamedTuple):
    """A population's matrices (sets, n, m) as their entries on one shared pattern, in row order."""

    cols: np.ndarray  # (E,) each entry's column
    sums: torch.Tensor  # (n, E) CSR of ones: row r sums its entries (a segment sum, ~2x np.add.reduceat's speed)
    values: np.ndarray  # (E, B): each sample's entries (its set's, repeated for the set's samples)

    def product(self, x: np.ndarray) -> np.ndarray:
        """Each sample's matrix @ its row of x (B, m), as (B, n): feature-major inside (contiguous gathers and sums)."""
        gathered = np.take(x.T, self.cols, axis=0)
        gathered *= self.values
        return (self.sums @ torch.from_numpy(gathered)).numpy().T


def _sparse_pattern(weight: np.ndarray) -> np.ndarray | None:
    """The entries every set of `weight` (sets, n, m) may have, where it is large and sparse (as `use_sparse` decides)."""
    pattern = np.any(weight != 0, axis=0)
    return pattern if pattern.any() and use_sparse("auto", *pattern.shape, float(pattern.mean())) else None


def _entries(weight: np.ndarray, repeats: int) -> np.ndarray | _Entries:
    """`weight` (sets, n, m) as its entries where it is large and sparse, else itself."""
    n = weight.shape[1]
    pattern = _sparse_pattern(weight)
    if pattern is None:
        return weight
    rows, cols = np.nonzero(pattern)
    crow = torch.from_numpy(np.searchsorted(rows, np.arange(n + 1)))
    with warnings.catch_warnings():  # "sparse CSR support is in beta"
        warnings.simplefilter("ignore", UserWarning)
        sums = torch.sparse_csr_tensor(crow, torch.arange(len(rows)), torch.ones(len(rows), dtype=torch.from_numpy(weight).dtype),
                                       (n, len(rows)), check_invariants=False)
    return _Entries(cols, sums, np.ascontiguousarray(np.repeat(weight[:, rows, cols], repeats, axis=0).T))


def _times(weight: np.ndarray | _Entries, x: np.ndarray, repeats: int) -> np.ndarray:
    """Each sample's weight @ x, dense or from entries."""
    return weight.product(x) if isinstance(weight, _Entries) else _product(weight, x, repeats)


def _rows(per_set: np.ndarray, repeats: int) -> np.ndarray:
    """A (1 or sets, n) array as one row per sample: each set's row `repeats` times."""
    return per_set if len(per_set) == 1 else np.repeat(per_set, repeats, axis=0)


def _array(t: torch.Tensor | None) -> np.ndarray | None:
    return None if t is None else t.detach().cpu().numpy()


def _index(rows: tuple[int, ...]) -> slice | np.ndarray:
    """Rows of the last layer as a numpy index: a slice where they are one run."""
    cut = as_slice(rows)
    return cut if cut is not None else np.asarray(rows, dtype=np.int64)


class NumpyPopulation:
    """A compiled module run in numpy for a population: one weight set per row of `theta`, for `repeats` samples each.

    Samples i * repeats .. (i + 1) * repeats - 1 use `theta[i]` (times `mask`'s row i, if given): `encode`, then `step` once per
    control step. A stateful circuit's state lives here, one row per sample;
    `step` starts the rows flagged as an episode's first at rest, as `CircuitModule.restart` does. Samples that share a weight set
    (a member's episodes) are stepped as one matrix product each.

    Args:
        module: The compiled module whose layouts and weights it runs.
        theta: (members, n_parameters) weight sets.
        mask: Per-member factors on the weights (a lesion), or None.
        repeats: The samples (episodes) per weight set.

    Raises:
        ValueError: `repeats` is below 1.

    Examples:
        >>> import numpy as np
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.population import NumpyPopulation
        >>> module = ng.compile_circuit("swimmer", joints=5).module
        >>> population = NumpyPopulation(module, module.theta.detach().repeat(3, 1), repeats=2)
        >>> x0 = population.encode(np.zeros((6, 5), np.float32), np.zeros((6, 1), np.float32), {})
        >>> population.step(x0).shape
        (6, 5)
    """

    def __init__(self, module: CircuitModule, theta: torch.Tensor, mask: Mask | None = None, repeats: int = 1):
        if repeats < 1:
            raise ValueError(f"repeats must be at least 1, got {repeats}")
        self.module, self.batch, self.repeats = module, len(theta) * repeats, repeats
        self.dtype = _array(module.theta).dtype  # float32, or float64 for a module made `.double()`
        with torch.no_grad():
            built = module.population_weights(theta.to(module.theta), mask)
        self._segments = module.feed_layout.layer_segments
        self.state: np.ndarray | None = None  # a stateful circuit's (B, state_size): v, then the delayed values' history
        layout = self._layout = module.step_layout
        if layout is None:
            self._weights = [_entries(_array(w), repeats) for w in built.layers]
            self._biases = [None if b is None else _array(b).T for b in module.layer_biases()]
            feed = module.feed_layout
            self._rows = {"output_rows": None if feed.outputs_are_last_layer else np.asarray(feed.output_rows)}
            return
        leak = built.leak
        weights = [_array(w) for w in leak.weights]
        update = _array(leak.update)  # (n, B) decay without gap junctions, else (B, n, n)
        # Large sparse gap junctions join the last layer's product, which then reads [layer L-1, v]: the drive
        # rows come out as drive + update @ v, one product a substep fewer (see `_merges_update`).
        self._merged = update.ndim == 3 and self._merges_update(weights[-1], update, layout)
        if self._merged:
            last = weights[-1]
            merged = np.zeros((*last.shape[:2], last.shape[2] + update.shape[2]), last.dtype)
            merged[:, :, : last.shape[2]] = last
            merged[:, list(layout.drive_rows), last.shape[2]:] = update
            weights[-1] = merged
        self._weights = [_entries(w, repeats) for w in weights]
        # (n_l, 1) shared, or (n_l, B) where the time constants scale a sample's drive rows: batch-major, (1 or B, n_l)
        self._biases = [None if b is None else _rows(_array(b).T, repeats) for b in leak.biases]
        # v's factor where `advance` applies it: none when merged into the last layer
        self._update = None if self._merged else _rows(update.T, repeats) if update.ndim == 2 else _entries(update, repeats)
        self._initial = _array(module.initial)[:, 0]  # the state at rest
        self._rows = {rows: _index(getattr(layout, rows)) for rows in ("drive_rows", "output_rows", "tap_rows")}
        self._delay_sources = np.asarray(layout.delay_sources, dtype=np.int64)

    def _merges_update(self, last: np.ndarray, gaps: np.ndarray, layout: StepLayout) -> bool:
        """Whether the gap junctions' product can join the last layer's.

        Where both are large and sparse (entries), the drive is recomputed on every substep (no held drive), the
        drive rows are pre-activation (identity) and no output or tap reads them.
        """
        drive = set(layout.drive_rows)
        identity = all(activation == "identity" for start, end, activation in self._segments[-1]
                       if drive & set(range(start, end)))
        return (not layout.held_drive and identity and not drive & set(layout.output_rows + layout.tap_rows)
                and _sparse_pattern(last) is not None and _sparse_pattern(gaps) is not None)

    def reset(self) -> None:
        """Every sample back at rest on the next step."""
        self.state = None

    def encode(self, joint_pos: np.ndarray, timesteps: np.ndarray, controls: Mapping[str, np.ndarray]) -> np.ndarray:
        """`CircuitModule.encode` in numpy.

        (B, n_inputs) from joint angles (B, n_joints) in [-1, 1], step indices (B, 1) and each control signal the circuit reads
        (B, 1), all of the module's dtype.

        Args:
            joint_pos: Joint angles (B, n_joints).
            timesteps: Each row's control step (B, 1).
            controls: Each control signal the circuit reads, by name, (B, 1).

        Returns:
            The input layer (B, n_inputs), of the module's dtype.

        Raises:
            ValueError: A control signal the circuit reads is missing.
        """
        return self.module.inputs.encode_numpy(joint_pos, timesteps, controls, self.dtype)

    def _feed(self, x: np.ndarray, v: np.ndarray | None = None) -> np.ndarray:
        """The layers on layer 0 (B, n_0): the last layer (B, n_L); with `v`, the last layer reads [layer L-1, v]."""
        last = len(self._weights) - 1
        for k, (weight, bias, segments) in enumerate(zip(self._weights, self._biases, self._segments, strict=True)):
            if k == last and v is not None:
                x = np.concatenate([x, v], axis=1)
            x = _times(weight, x, self.repeats)
            if bias is not None:
                x += bias
            _activate(segments, x)
        return x

    def step(self, x0: np.ndarray, starting: np.ndarray | None = None) -> np.ndarray:
        """Outputs (B, n_outputs) for the input layer (B, n_inputs).

        A stateful circuit moves its state one control step on, from rest for the rows where `starting` (B,) is true (and for
        every row at first).

        Args:
            x0: The input layer (B, n_inputs), as `encode` gives it.
            starting: (B,) booleans: the rows whose episode begins at this step; None: none (but every row at first).

        Returns:
            The outputs (B, n_outputs).

        Examples:
            >>> import numpy as np
            >>> import ncap_graph as ng
            >>> from ncap_graph.compiler.population import NumpyPopulation
            >>> module = ng.compile_circuit("swimmer_fast", joints=2).module  # leaky: the state lives in the population
            >>> population = NumpyPopulation(module, module.theta.detach().repeat(2, 1))
            >>> x0 = population.encode(np.zeros((2, 2), np.float32), np.zeros((2, 1), np.float32), {})
            >>> population.step(x0).round(4), population.state.shape
            (array([[0.7408, 0.    ],
                   [0.7408, 0.    ]], dtype=float32), (2, 4))
        """
        layout = self._layout
        if layout is None:
            y, outputs = self._feed(x0), self._rows["output_rows"]
            return y if outputs is None else y[:, outputs]
        if self.state is None:
            self.state = np.tile(self._initial, (self.batch, 1))
        elif starting is not None and starting.any():
            self.state[starting] = self._initial
        n = layout.units
        v, history = self.state[:, :n], self.state[:, n:]
        delayed = [history[:, self._delay_sources]] if len(self._delay_sources) else []
        y, v = control_step(layout, _NumpyStep(self, x0, delayed), v)
        if layout.taps:
            history = np.concatenate([y[:, self._rows["tap_rows"]], history[:, : (layout.depth - 1) * layout.taps]], axis=1)
        self.state = np.concatenate([v, history], axis=1)
        return y[:, self._rows["output_rows"]]


class _NumpyStep:
    """`control_step`'s executor in numpy, for one call: batch-major arrays (batch x units), nothing in place."""

    __slots__ = ("delayed", "population", "x0")

    def __init__(self, population: NumpyPopulation, x0: np.ndarray, delayed: list[np.ndarray]):
        self.population, self.x0, self.delayed = population, x0, delayed

    def layers(self, v: np.ndarray, substep: int, last: bool) -> np.ndarray:  # noqa: ARG002 - no kept buffers here
        population = self.population
        return population._feed(np.concatenate([self.x0, _activate(population._layout.segments, v.copy()), *self.delayed],
                                               axis=1), v if population._merged else None)

    def take(self, y: np.ndarray, rows: Rows) -> np.ndarray:
        return y[:, self.population._rows[rows]]

    def hold(self, drive: np.ndarray) -> np.ndarray:
        return drive  # `advance` makes a new array

    def advance(self, drive: np.ndarray, v: np.ndarray, reuse: bool) -> np.ndarray:  # noqa: ARG002
        population = self.population
        if population._merged:
            return drive  # the last layer's drive rows hold drive + update @ v already
        update = population._update
        return drive + (update * v if isinstance(update, np.ndarray) and update.ndim == 2 else
                        _times(update, v, population.repeats))
