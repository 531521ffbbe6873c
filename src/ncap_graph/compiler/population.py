"""A population of one compiled circuit's weight sets, stepped in numpy: what search methods evaluate on the CPU.

An evolution-strategies rollout calls the circuit once per environment step, one weight set per swimmer and no
gradient. At the swimmer's size (tens of units) such a call is ~35 small operations, and torch's dispatch
(2-3 µs each) costs more than their arithmetic; numpy's costs under 1 µs (the swimmer at 8 samples: ~33 µs a
call against torch's ~80, ~130 with leaky neurons). So the weights are built once per population by the module
itself (`CircuitModule._population_weights`: the same gather, sign clamp and folded time constants), and only
what every step repeats is written here, as the module's population path runs it: the products
`(B, n_l, n_{l-1}) @ (B, n_{l-1}, 1)`, the bias added after, activations in place, v' = drive + update v, in the
module's dtype and batch-major throughout.

The inputs are the module's bit for bit. The outputs equal the module's to rounding, not always bit for bit:
numpy's products go through BLAS, which sums in another order than torch's `bmm`, and torch fuses the leaky
update's multiply and add. Tests: random circuits against the reference interpreter (`tests/test_dynamics.py`)
and the shipped circuits against the module (`tests/rl/test_policies.py`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np
import torch

from .module import CircuitModule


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


def _activate(segments: tuple[tuple[int, int, str], ...], x: np.ndarray) -> np.ndarray:
    """Each row range's activation in place on units along axis 1."""
    for start, end, activation in segments:
        if activation != "identity":
            _ACTIVATE[activation](x[:, start:end])
    return x


def _product(weight: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Each sample's weight @ x: (B, n) from weights (B, n, m) and x (B, m)."""
    return np.matmul(weight, x[:, :, None])[:, :, 0]


def _array(t: torch.Tensor | None) -> np.ndarray | None:
    return None if t is None else t.detach().cpu().numpy()


def _rows(index: slice | None, rows: torch.Tensor) -> slice | np.ndarray:
    """The module's cut of the last layer as a numpy index: its slice where the rows are one run."""
    return index if index is not None else rows.cpu().numpy()


class NumpyPopulation:
    """`module` with the weight set `theta[i]` for sample i, B samples: `encode`, then `step` once per control
    step. A stateful circuit's state lives here, one row per sample; `step` starts the rows flagged as an
    episode's first at rest, as `CircuitModule.restart` does."""

    def __init__(self, module: CircuitModule, theta: torch.Tensor):
        self.module, self.batch = module, len(theta)
        self.dtype = _array(module.theta).dtype  # float32, or float64 for a module made `.double()`
        with torch.no_grad():
            built = module._population_weights(theta.to(module.theta))
        self._segments = [layer.segments for layer in module._layers]
        self.state: np.ndarray | None = None  # a stateful circuit's (B, state_size): v, then the delayed values' history
        layout = self._layout = module._state_layout
        if layout is None:
            self._weights = [_array(w) for w in built]
            self._biases = [None if b is None else _array(b).T for b in module._biases()]
            self._outputs = None if module._output_identity else module.output_rows.cpu().numpy()
            return
        leak = built[-1]
        self._weights = [_array(w) for w in leak.weights]
        # (n_l, 1) shared, or (n_l, B) where the time constants scale a sample's drive rows: batch-major, (1 or B, n_l)
        self._biases = [None if b is None else _array(b).T for b in leak.biases]
        update = leak.update  # (n, B) decay without gap junctions, else (B, n, n)
        self._update = _array(update).T if update.dim() == 2 else _array(update)
        self._initial = _array(module.initial)[:, 0]
        cuts = module._cuts
        self._drive = _rows(cuts["drive_rows"], module.drive_rows)
        self._outputs = _rows(cuts["output_rows"], module.output_rows)
        self._taps = _rows(cuts["tap_rows"], module.tap_rows)
        self._delay_sources = module.delay_sources.cpu().numpy()

    def reset(self) -> None:
        """Every sample back at rest on the next step."""
        self.state = None

    def encode(self, joint_pos: np.ndarray, timesteps: np.ndarray, controls: Mapping[str, np.ndarray]) -> np.ndarray:
        """`CircuitModule.encode` in numpy: (B, n_inputs) from joint angles (B, n_joints) in [-1, 1], step indices
        (B, 1) and each control signal the circuit reads (B, 1), all of the module's dtype."""
        module = self.module
        pieces = [joint_pos] * module._joint_classes
        if module._oscillators:
            t = np.round(timesteps)
            first_half: dict[float, np.ndarray] = {}
            for period, half, dorsal in module._oscillators:
                if period not in first_half:
                    first_half[period] = (np.remainder(t, self.dtype.type(period)) < half).astype(self.dtype)
                pieces.append(first_half[period] if dorsal else 1.0 - first_half[period])
        pieces += [np.asarray(controls[signal], dtype=self.dtype).reshape(-1, 1) for signal in module.signals]
        return np.concatenate(pieces, axis=1, dtype=self.dtype)

    def _feed(self, x: np.ndarray) -> np.ndarray:
        """The layers on layer 0 (B, n_0): the last layer (B, n_L)."""
        for weight, bias, segments in zip(self._weights, self._biases, self._segments, strict=True):
            x = _product(weight, x)
            if bias is not None:
                x += bias
            _activate(segments, x)
        return x

    def step(self, x0: np.ndarray, starting: np.ndarray | None = None) -> np.ndarray:
        """Outputs (B, n_outputs) for the input layer (B, n_inputs); a stateful circuit moves its state one
        control step on, from rest for the rows where `starting` (B,) is true (and for every row at first)."""
        layout = self._layout
        if layout is None:
            y = self._feed(x0)
            return y if self._outputs is None else y[:, self._outputs]
        if self.state is None:
            self.state = np.tile(self._initial, (self.batch, 1))
        elif starting is not None and starting.any():
            self.state[starting] = self._initial
        n = layout.units
        v, history = self.state[:, :n], self.state[:, n:]
        delayed = [history[:, self._delay_sources]] if len(self._delay_sources) else []
        gaps = self._update.ndim == 3  # gap junctions: one update matrix per sample
        for substep in range(layout.substeps):  # held drives: the layers on the first and last substep (as the module)
            if not layout.held_drive or substep in (0, layout.substeps - 1):
                y = self._feed(np.concatenate([x0, _activate(layout.segments, v.copy()), *delayed], axis=1))
                drive = y[:, self._drive]
            v = drive + (_product(self._update, v) if gaps else self._update * v)
        if layout.taps:
            history = np.concatenate([y[:, self._taps], history[:, : (layout.depth - 1) * layout.taps]], axis=1)
        self.state = np.concatenate([v, history], axis=1)
        return y[:, self._outputs]
