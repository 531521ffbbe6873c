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

__all__ = ["Executor", "FeedLayout", "Rows", "Segments", "StepLayout", "control_step"]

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
    """What every circuit's pass through its layers reads: each layer's activations and where the outputs are.

    Attributes:
        layer_segments: Per layer, its row ranges of one activation each, (start row, end row, activation).
        output_rows: Each output's row in the last layer.
        outputs_are_last_layer: The outputs are the last layer's rows in order, so no cut is needed.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.step import FeedLayout
        >>> layout = FeedLayout.from_plan(ng.compile_circuit("swimmer", joints=2).plan)
        >>> layout.layer_segments[0], layout.output_rows, layout.outputs_are_last_layer
        (((0, 4, 'graded'), (4, 6, 'identity')), (0, 1), True)
    """

    layer_segments: tuple[Segments, ...]
    output_rows: tuple[int, ...]
    outputs_are_last_layer: bool  # the outputs are the last layer's rows in order: no cut

    @classmethod
    def from_plan(cls, plan: Plan) -> FeedLayout:
        """The layout of the plan's layers and outputs.

        Args:
            plan: The layered plan (`make_plan`).

        Returns:
            Its layers' activation segments and its output rows.
        """
        rows = tuple(plan.output_rows)
        return cls(tuple(segments(layer.activation) for layer in plan.layers), rows,
                   rows == tuple(range(plan.layers[-1].shape[0])))


@dataclass(frozen=True)
class StepLayout:
    """A stateful circuit's step: `units` leaky neurons, then `depth` control steps of history of `taps` values.

    Attributes:
        units: The leaky neurons: the first rows of the state.
        taps: The neurons whose values delayed synapses read.
        depth: The longest delay in control steps: the history holds `depth` x `taps` values.
        substeps: Substeps per control step.
        dt: A substep's length, s (the timestep over the substeps).
        euler: Explicit Euler (True) or exponential Euler (False).
        segments: f(v)'s row ranges of one activation each.
        gap: How the gap junctions' product runs: 'none', 'dense' or 'sparse'.
        gap_entries: The gap junctions' share of the module's slot map, after the time constants.
        held_drive: No drive reads f(v): the layers run on the first and last substeps only.
        rest: Each leaky neuron's v at rest.
        drive_rows: The last layer's rows holding each leaky neuron's drive.
        output_rows: The last layer's rows of the outputs.
        tap_rows: The last layer's rows that the history takes.
        delay_sources: Per delayed layer-0 source: its place in the history.

    Examples:
        >>> import ncap_graph as ng
        >>> layout = ng.compile_circuit("swimmer_fast", joints=2).module.step_layout
        >>> layout.units, layout.substeps, layout.dt, layout.held_drive, layout.size
        (4, 10, 0.003, True, 4)
        >>> layout.cut("drive_rows"), layout.cut("output_rows")
        (slice(0, 4, None), slice(4, 6, None))
    """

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
        """The layout of the plan's dynamics, with the gap junctions run as `gap` with `gap_entries` entries.

        Args:
            plan: A stateful circuit's plan (its `dynamics` set).
            gap: How the gap junctions' product runs: 'none', 'dense' or 'sparse'.
            gap_entries: The gap junctions' entries in the module's slot map.

        Returns:
            The step's layout.
        """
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
        """`rows` of the last layer as a slice where they are one run (a view), else None (an index).

        Args:
            rows: Which rows: 'drive_rows', 'output_rows' or 'tap_rows'.

        Returns:
            The slice, or None where the rows are not one ascending run.
        """
        return as_slice(getattr(self, rows))


class Executor(Protocol, Generic[Array]):
    """How one executor runs a substep's pieces; it holds the step's inputs, delayed values and weights.

    `CircuitModule` (torch, feature-major) and `NumpyPopulation` (numpy, batch-major) each have one; any object with
    these four methods will do.

    Examples:
        One leaky neuron whose drive is always 0.5 and whose v keeps half of itself each substep:

        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.step import control_step
        >>> class Leaky:
        ...     def layers(self, v, substep, last):
        ...         return 0.5
        ...     def take(self, y, rows):
        ...         return y
        ...     def hold(self, drive):
        ...         return drive
        ...     def advance(self, drive, v, reuse):
        ...         return drive + 0.5 * v
        >>> layout = ng.compile_circuit("swimmer_fast", joints=2).module.step_layout  # 10 substeps
        >>> control_step(layout, Leaky(), 0.0)
        (0.5, 0.9990234375)
    """

    def layers(self, v: Array, substep: int, last: bool) -> Array:
        """The last layer y of the layers on [inputs, f(v), delayed values].

        Args:
            v: The leaky neurons' potentials.
            substep: The substep's index within the control step.
            last: Whether it is the control step's last substep (whose layer gives the outputs and taps).

        Returns:
            The last layer's values.
        """

    def take(self, y: Array, rows: Rows) -> Array:
        """Rows of the last layer.

        Args:
            y: The last layer, as `layers` returned it.
            rows: Which rows: 'drive_rows', 'output_rows' or 'tap_rows'.

        Returns:
            Those rows.
        """

    def hold(self, drive: Array) -> Array:
        """The first substep's drive, kept for the substeps that do not run the layers.

        Args:
            drive: The first substep's drive rows.

        Returns:
            The drive, safe from the in-place `advance` that follows.
        """

    def advance(self, drive: Array, v: Array, reuse: bool) -> Array:
        """`v` one substep on from its drive (see the equations); `reuse`: the drive's memory may take the result.

        Args:
            drive: The substep's drive (beta folded in).
            v: The leaky neurons' potentials.
            reuse: Whether the result may be written into `drive`'s memory.

        Returns:
            The new v.
        """


def control_step(layout: StepLayout, run: Executor[Array], v: Array) -> tuple[Array, Array]:
    """`v` one control step on: (the last substep's last layer, the new v).

    Args:
        layout: The step's layout (`StepLayout.from_plan`).
        run: The executor that runs the pieces on its arrays.
        v: The leaky neurons' potentials at the step's start.

    Returns:
        The last substep's last layer (outputs and taps are rows of it) and v after the step.

    Examples:
        With a held drive the layers run on the first and the last substep only:

        >>> import dataclasses
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.step import control_step
        >>> class Leaky:  # one neuron: drive 0.5, v keeps half of itself each substep
        ...     def __init__(self):
        ...         self.ran = []
        ...     def layers(self, v, substep, last):
        ...         self.ran.append(substep)
        ...         return 0.5
        ...     def take(self, y, rows):
        ...         return y
        ...     def hold(self, drive):
        ...         return drive
        ...     def advance(self, drive, v, reuse):
        ...         return drive + 0.5 * v
        >>> layout = ng.compile_circuit("swimmer_fast", joints=2).module.step_layout
        >>> held, every = Leaky(), Leaky()
        >>> control_step(layout, held, 0.0), held.ran
        ((0.5, 0.9990234375), [0, 9])
        >>> control_step(dataclasses.replace(layout, held_drive=False), every, 0.0), len(every.ran)
        ((0.5, 0.9990234375), 10)
    """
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
