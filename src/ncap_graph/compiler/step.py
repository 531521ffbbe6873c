"""One control step of a compiled circuit, defined once: what the torch module and the numpy population execute.

A leaky neuron i has a potential v_i and an output f_i(v_i) (its activation); with gap junctions of
conductance g_ik to its neighbours,

    tau_i dv_i/dt = rest_i + sum_j W_ij x_j - v_i + sum_k g_ik (v_k - v_i),

where x is layer 0 of a substep, [inputs, f(v), delayed values], and W the layers' weights. A control step
holds its inputs (joint angles, oscillators, controls) and its delayed values, and moves v on `substeps`
substeps of dt = timestep / substeps. With s_i = sum_k g_ik, alpha_i the step fraction of dt (1 + s_i) / tau_i
(exponential Euler: 1 - exp(-dt (1 + s_i) / tau_i), exact for the leak with its inputs held and stable for any
dt; explicit Euler: dt (1 + s_i) / tau_i) and beta_i = alpha_i / (1 + s_i), one substep is

    y = layers(x);  drive_i = beta_i (rest_i + sum_j W_ij x_j)  (beta folded into the last layer's drive rows)
    v_i' = drive_i + (1 - alpha_i) v_i + beta_i sum_k g_ik v_k  (one product with the update matrix; no gap
           junctions: drive + (1 - alpha) v)

After the last substep the outputs are y[output_rows] and the history of delayed values takes y[tap_rows],
shifting the older ones back one control step. A memoryless circuit's step is one pass of the layers.

Held drive: where no drive reads f(v), directly or through memoryless units, every substep's drive is the first
one's, so the layers run on the first substep (for the drive) and on the last (for the outputs and taps) only,
v alone moving on between them: the same numbers, fewer products.

`control_step` is that schedule; an `Executor` (`CircuitModule`'s, feature-major torch with kept buffers, or
`NumpyPopulation`'s, batch-major numpy) supplies the arrays. `StepLayout` is what both read of the plan.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Generic, Literal, Protocol, TypeVar

from .plan import Plan

Array = TypeVar("Array")
Segments = tuple[tuple[int, int, str], ...]  # (start row, end row, activation): row ranges of one activation
Rows = Literal["drive_rows", "output_rows", "tap_rows"]


def segments(activations: tuple[str, ...] | list[str]) -> Segments:
    """Row ranges of one activation each, in order."""
    found: list[list] = []
    for row, activation in enumerate(activations):
        if found and found[-1][2] == activation:
            found[-1][1] = row + 1
        else:
            found.append([row, row + 1, activation])
    return tuple(map(tuple, found))


def as_slice(rows: tuple[int, ...]) -> slice | None:
    """Rows that are one ascending run, as a slice (a view instead of a copy), else None."""
    if rows and rows == tuple(range(rows[0], rows[0] + len(rows))):
        return slice(rows[0], rows[0] + len(rows))
    return None


@dataclass(frozen=True)
class FeedLayout:
    """What every circuit's pass through its layers reads: each layer's activations and where the outputs are."""

    layer_segments: tuple[Segments, ...]
    output_rows: tuple[int, ...]
    outputs_are_last_layer: bool  # the outputs are the last layer's rows in order: no cut

    @classmethod
    def from_plan(cls, plan: Plan) -> FeedLayout:
        """The layout of the plan's layers and outputs."""
        rows = tuple(plan.output_rows)
        return cls(tuple(segments(layer.activation) for layer in plan.layers), rows,
                   rows == tuple(range(plan.layers[-1].shape[0])))


@dataclass(frozen=True)
class StepLayout:
    """A stateful circuit's step: `units` leaky neurons, then `depth` control steps of history of `taps` values."""

    units: int
    taps: int
    depth: int
    substeps: int
    dt: float
    euler: bool
    segments: Segments  # f(v)'s activations
    gap: Literal["none", "dense", "sparse"]  # how the gap junctions' product runs
    gap_entries: int  # the gap junctions' share of the module's slot map, after the time constants
    held_drive: bool
    rest: tuple[float, ...]  # v at rest
    drive_rows: tuple[int, ...]  # last-layer rows: each leaky neuron's drive
    output_rows: tuple[int, ...]
    tap_rows: tuple[int, ...]  # last-layer rows that the history takes
    delay_sources: tuple[int, ...]  # per delayed layer-0 source: its place in the history

    @classmethod
    def from_plan(cls, plan: Plan, gap: Literal["none", "dense", "sparse"], gap_entries: int) -> StepLayout:
        """The layout of the plan's dynamics, with the gap junctions run as `gap` with `gap_entries` entries."""
        dyn = plan.dynamics
        integration = dyn.integration
        return cls(len(dyn.units), len(dyn.taps), dyn.depth, integration.substeps,
                   integration.timestep / integration.substeps, integration.method == "euler", segments(dyn.activation),
                   gap, gap_entries, dyn.held_drive, tuple(dyn.rest), tuple(dyn.drive_rows), tuple(plan.output_rows),
                   tuple(dyn.tap_rows), tuple(dyn.delay_sources))

    @property
    def size(self) -> int:
        """The state's width: v, then the history."""
        return self.units + self.depth * self.taps

    def cut(self, rows: Rows) -> slice | None:
        """`rows` of the last layer as a slice where they are one run (a view), else None (an index)."""
        return as_slice(getattr(self, rows))


class Executor(Protocol, Generic[Array]):
    """How one executor runs a substep's pieces; it holds the step's inputs, delayed values and weights."""

    def layers(self, v: Array, substep: int, last: bool) -> Array:
        """The last layer y of the layers on [inputs, f(v), delayed values]."""

    def take(self, y: Array, rows: Rows) -> Array:
        """Rows of the last layer."""

    def hold(self, drive: Array) -> Array:
        """The first substep's drive, kept for the substeps that do not run the layers."""

    def advance(self, drive: Array, v: Array, reuse: bool) -> Array:
        """`v` one substep on from its drive (see the equations); `reuse`: the drive's memory may take the result."""


def control_step(layout: StepLayout, run: Executor[Array], v: Array) -> tuple[Array, Array]:
    """`v` one control step on: (the last substep's last layer, the new v)."""
    held = None
    for substep in range(layout.substeps):
        last = substep == layout.substeps - 1
        if held is not None and not last:  # a held drive: between the first substep and the last, v alone moves on
            v = run.advance(held, v, False)
            continue
        y = run.layers(v, substep, last)
        drive = run.take(y, "drive_rows")
        if layout.held_drive and not last:
            held = run.hold(drive)
        v = run.advance(drive, v, True)
    return y, v
