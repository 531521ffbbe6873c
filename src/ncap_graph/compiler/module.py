"""The compiled torch module: a few batched matrix products, no Python loop over joints or synapses.

Weights come from one gather of the parameter vector (`weights`). Activations are kept feature-major
(units x batch), which makes each activation a contiguous row range and lets CSR layers multiply without
transposes. A stateful circuit carries a state per sample, (batch, state_size): the leaky neurons' v, then
the history its delayed synapses read. `step` maps (inputs, state) to (outputs, state) for training code;
`forward` and `run` keep the state inside, as they keep the step counter, until `reset()`. A control step is
the one defined in `step` (`control_step`), executed here by `_TorchStep`.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torch import Tensor

from .activations import ACTIVATE_OUT, activate_segments
from .encoding import InputLayout
from .leak import Leak
from .plan import Plan
from .sparse import Execution, SparseWeight
from .step import FeedLayout, Rows, control_step
from .weights import CircuitWeights

__all__ = ["CircuitModule"]


class CircuitModule(CircuitWeights):
    """A compiled circuit as a torch module (`compile_circuit` builds it from a plan).

    Drop-in for the seed notebook's `SwimmerModule`: `forward(joint_pos, right_control,
    left_control, speed_control, timesteps)` maps joint positions in [-1, 1] of shape (..., N) to
    outputs of shape (..., n_outputs). Learnable weights live in one vector `theta`; `params`
    addresses them by name.

    `saturated_slope` is the share of the gradient a graded unit passes where it is clamped at 0 or
    1: 0 (the default) is torch.clamp's exact gradient, as the seed's. Outputs never change with it.
    A weight whose units are saturated wherever it acts gets no exact gradient at all (the swimmer's
    head oscillator weight, whose B-neuron the oscillator drives to 1 or beyond), so gradient
    learners cannot move it; a small slope lets them.

    Args:
        plan: The layered plan (`make_plan`).
        execution: 'auto' (dense or CSR per layer by size and density), 'dense' or 'sparse'.

    Raises:
        ValueError: `execution` is unknown.

    Examples:
        >>> import torch
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer", joints=5).module
        >>> module(torch.zeros(2, 5), speed_control=torch.ones(2, 1)).shape
        torch.Size([2, 5])
        >>> module.output_names[:2], module.stateful
        (['torque[0]', 'torque[1]'], False)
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
        self.inputs = InputLayout.from_plan(plan)
        self.n_joints, self.signals = self.inputs.n_joints, list(self.inputs.signals)
        self.timestep = 0  # used when forward() gets no timesteps, as in the seed
        self.state: Tensor | None = None  # a stateful circuit's state while forward() runs it, as in the seed
        self._scratch: dict[str, Tensor] = {}  # a stateful step's buffers, reused without autograd (`_kept`)
        self._register_weights(plan, execution)
        self.feed_layout = FeedLayout.from_plan(plan)
        self.register_buffer("output_rows", torch.tensor(self.feed_layout.output_rows, dtype=torch.long), persistent=False)
        self.state_names: list[str] = [] if plan.dynamics is None else list(plan.dynamics.units)  # in the state's order
        layout = self.step_layout
        if layout is not None:
            # the state at rest, one column: v = rest, then every delayed value 0
            initial = torch.cat([torch.tensor(layout.rest).reshape(-1, 1), torch.zeros(layout.depth * layout.taps, 1)])
            self.register_buffer("initial", initial, persistent=False)
            self.register_buffer("tap_rows", torch.tensor(layout.tap_rows, dtype=torch.long), persistent=False)
            self.register_buffer("delay_sources", torch.tensor(layout.delay_sources, dtype=torch.long), persistent=False)
            # the last layer's rows that step reads, as views where they are one run (the plan groups them by class)
            self._cuts = {rows: layout.cut(rows) for rows in ("drive_rows", "output_rows", "tap_rows")}

    @property
    def params(self) -> dict[str, Tensor]:
        """Each learnable parameter as a 1-element view of `theta`, keyed by its name."""
        return {name: self.theta[k : k + 1] for k, name in enumerate(self.parameter_names)}

    def named_weights(self) -> dict[str, float]:
        """Each learnable parameter's value after the sign clamp, by name.

        Returns:
            Parameter name -> its value as the circuit uses it.

        Examples:
            >>> import ncap_graph as ng
            >>> ng.compile_circuit("swimmer", joints=5).module.named_weights()
            {'bneuron_prop': 1.0, 'bneuron_osc': 1.0, 'muscle_ipsi': 1.0, 'muscle_contra': -1.0}
        """
        return dict(zip(self.parameter_names, self.weights().tolist(), strict=True))

    @property
    def execution(self) -> list[str]:
        """How each layer runs: 'dense' (masked) or 'sparse' (CSR)."""
        return ["sparse" if layer.sparse else "dense" for layer in self._layers]

    @property
    def gap_execution(self) -> str:
        """How the gap junctions' product runs: 'dense', 'sparse' (CSR) or 'none' (no gap junctions)."""
        return "none" if self.step_layout is None else self.step_layout.gap

    def reset(self) -> None:
        """Start again: the step counter at 0 and, for a stateful circuit, no state (the next call starts at rest)."""
        self.timestep = 0
        self.state = None

    @property
    def stateful(self) -> bool:
        """Whether outputs depend on the past: leaky neurons or delayed synapses."""
        return self.step_layout is not None

    @property
    def state_size(self) -> int:
        """The rows of a stateful circuit's state (v, then the delayed values' history); 0 when memoryless."""
        return 0 if self.step_layout is None else self.step_layout.size

    def restart(self, state: Tensor, starting: Tensor) -> Tensor:
        """`state` with the rows where `starting` (B, 1) is true back at the initial state: episodes that begin.

        Args:
            state: The state (B, state_size), as `step` returns it.
            starting: (B, 1) booleans: the rows whose episode begins.

        Returns:
            The state with those rows at rest (`state` itself for a memoryless circuit).
        """
        if self.step_layout is None:
            return state
        return torch.where(starting.T, self.initial.to(state.dtype), state.T).T  # feature-major, as `step` keeps it

    def initial_state(self, batch: int) -> Tensor:
        """(batch, state_size): every leaky neuron at its resting level, every delayed value 0.

        Stored feature-major (the transpose of a contiguous (state_size, batch)), as `step` returns it: each
        neuron's batch is contiguous, which `step` reads without copies.

        Args:
            batch: The samples.

        Returns:
            The state at rest; (batch, 0) for a memoryless circuit.
        """
        if self.step_layout is None:
            return self.theta.new_zeros(batch, 0)
        return self.initial.to(self.theta.dtype).expand(-1, batch).contiguous().T

    def step(self, x0: Tensor, state: Tensor, theta: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """One control step: (input layer (B, n_inputs), state (B, state_size)) -> (outputs (B, n_outputs), new state).

        Inputs are held over the step's substeps. `theta` (B, n_parameters) gives every sample its own
        parameters, as in `run`. Functional: nothing in the module changes, so gradients flow through time.

        Args:
            x0: The input layer (B, n_inputs), as `encode` gives it.
            state: The state (B, state_size) (`initial_state` at the start).
            theta: (B, n_parameters) weights per sample, or None for `theta` itself.

        Returns:
            The outputs (B, n_outputs) and the new state (B, state_size).

        Raises:
            ValueError: `state` does not have the shape (B, state_size).

        Examples:
            >>> import torch
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer_fast", joints=2).module  # leaky B-neurons
            >>> state = module.initial_state(1)
            >>> x0 = module.encode(torch.zeros(1, 2), timesteps=torch.zeros(1, 1))  # the dorsal oscillator on
            >>> with torch.no_grad():
            ...     outputs, state = module.step(x0, state)
            >>> outputs, state
            (tensor([[0.7408, 0.0000]]), tensor([[0.7769, 0.0000, 0.0000, 0.0000]]))
        """
        if self.step_layout is None:
            return self.run(x0, theta=theta), state
        return self._step(x0, state, theta)

    def _step(self, x0: Tensor, state: Tensor, theta: Tensor | None, trace: list[Tensor] | None = None) -> tuple[Tensor, Tensor]:
        """`step`; with `trace`, the last substep's layers (B, n_l) are appended to it."""
        layout = self.step_layout
        if state.shape != (x0.shape[0], layout.size):
            raise ValueError(f"state has shape {tuple(state.shape)}; expected ({x0.shape[0]}, {layout.size})")
        leak = (self._weights_for_run() if theta is None else self.population_weights(theta)).leak
        n, taps = layout.units, layout.taps
        v, history = (state[:, :n].T, state[:, n:].T) if taps else (state.T, None)
        pieces = [x0.T, None] + ([history.index_select(0, self.delay_sources)] if len(self.delay_sources) else [])
        y, v = control_step(layout, _TorchStep(self, pieces, leak, theta is not None, trace), v)
        outputs = self._take(y, "output_rows").T
        if not taps:  # v feature-major (n, B): its transpose is the state, batch-major, without a copy
            return outputs, v.T
        history = torch.cat([self._take(y, "tap_rows"), history[: (layout.depth - 1) * taps]])
        return outputs, torch.cat([v, history]).T

    def _kept(self, name: str, shape: tuple[int, int], like: Tensor) -> Tensor:
        """The buffer `name` of `shape`, kept between calls (no autograd).

        At connectome scale (10,000 x 4096) a fresh one costs more than writing it, the kernel zeroing each new page on its first
        touch.
        """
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
                for a, b, activation in self.step_layout.segments:
                    ACTIVATE_OUT[activation](v[a:b], layer0[start + a : start + b])
            else:
                layer0[start : start + size] = piece
            start += size
        return layer0

    def _take(self, y: Tensor, rows: Rows) -> Tensor:
        """The last layer's `rows`: a view where they are one run, else a copy."""
        cut = self._cuts[rows]
        return y[cut] if cut is not None else y.index_select(0, getattr(self, rows))

    def forward(
        self,
        joint_pos: Tensor,
        right_control: Tensor | None = None,
        left_control: Tensor | None = None,
        speed_control: Tensor | None = None,
        timesteps: Tensor | None = None,
        controls: Mapping[str, Tensor] | None = None,
    ) -> Tensor:
        """The seed's SwimmerModule signature; `controls` passes any other control signal by name.

        Args:
            joint_pos: Joint angles over their limits, in [-1, 1], shape (..., n_joints).
            right_control: The `right` control signal (..., 1), where the circuit reads it.
            left_control: The `left` control signal (..., 1).
            speed_control: The `speed` control signal (..., 1).
            timesteps: The control step per row (..., 1); None: the module's own counter, which each call advances.
            controls: Any other control signal, by name.

        Returns:
            The outputs (..., n_outputs); a stateful circuit's state moves one control step on inside the module.

        Raises:
            ValueError: `joint_pos` has another number of joints, or a control signal the circuit reads is missing.
        """
        seed_controls = {"right": right_control, "left": left_control, "speed": speed_control}
        named = {k: v for k, v in seed_controls.items() if v is not None} | dict(controls or {})
        x0 = self.encode(joint_pos, timesteps, named)
        return self.run(x0).reshape(*joint_pos.shape[:-1], -1)

    def encode(self, joint_pos: Tensor, timesteps: Tensor | None = None, controls: Mapping[str, Tensor] | None = None) -> Tensor:
        """The input layer, shape (B, n_inputs) in `input_names` order; advances the step counter.

        Args:
            joint_pos: Joint angles over their limits, shape (..., n_joints).
            timesteps: The control step per row (..., 1); None: the module's own counter.
            controls: Each control signal the circuit reads, by name, shape (..., 1).

        Returns:
            The input layer.

        Raises:
            ValueError: `joint_pos` has another number of joints, or a control signal the circuit reads is missing.

        Examples:
            >>> import torch
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer", joints=2).module
            >>> module.input_names, module.encode(torch.tensor([[0.5, -0.5]]))
            (['q[0]', 'q[1]', 'osc_d', 'osc_v'], tensor([[ 0.5000, -0.5000,  1.0000,  0.0000]]))
        """
        x0 = self.inputs.encode_torch(joint_pos, self.timestep if timesteps is None else timesteps, controls or {},
                                      self.theta.dtype)
        self.timestep += 1
        return x0

    def run(self, x0: Tensor, record: bool = False, theta: Tensor | None = None) -> Tensor | list[Tensor]:
        """Outputs (B, n_outputs) for an input layer; with `record`, every layer's units (B, n_l).

        `theta` of shape (B, n_parameters) gives every sample its own learnable weights (a whole
        evolution-strategies population in one call); dense layers only. A stateful circuit advances
        its own `state` (starting at rest), and `record` shows the last substep (a leaky neuron's drive row holding alpha
        times its drive, as `Leak` folds it in).

        Args:
            x0: The input layer (B, n_inputs), as `encode` gives it.
            record: Return every layer's units instead of the outputs.
            theta: (B, n_parameters) weights per sample, or None for `theta` itself.

        Returns:
            The outputs (B, n_outputs), or with `record` a list of each layer's units (B, n_l).

        Raises:
            ValueError: `theta` is given for CSR layers, or a stateful circuit holds a state for another batch size.

        Examples:
            >>> import torch
            >>> import ncap_graph as ng
            >>> module = ng.compile_circuit("swimmer", joints=2).module
            >>> x0 = module.encode(torch.zeros(1, 2))
            >>> with torch.no_grad():
            ...     module.run(x0), [layer.shape[1] for layer in module.run(x0, record=True)]
            (tensor([[1., 0.]]), [6, 4, 4, 2])
        """
        if self.step_layout is not None:
            return self._run_stateful(x0, record, theta)
        trace: list[Tensor] | None = [] if record else None
        weights = self._weights_for_run() if theta is None else self.population_weights(theta)
        x = self._feed(x0.T, weights.layers, self.layer_biases(), theta is not None, trace)
        if record:
            return trace
        if not self.feed_layout.outputs_are_last_layer:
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
        """The layers on a feature-major layer 0 (n_0, B).

        The last layer (n_L, B), written into `out` if given (no autograd, no population); with `trace`, each layer (B, n_l).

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
                    x = activate_segments(layer.segments, _blocks(x, blocks, bias, into), self.saturated_slope)
                    if trace is not None:
                        trace.append(x.T)
                    continue
            if layer.sparse:
                x = weight.mm(x, out=into) if bias is None else weight.addmm(bias, x, out=into)
            elif bias is not None:  # one pass writes the product onto the bias
                x = torch.addmm(bias, weight, x, out=into)
            else:
                x = torch.mm(weight, x, out=into)
            x = activate_segments(layer.segments, x, self.saturated_slope)
            if trace is not None:
                trace.append(x.T)
        return x

    def _feed_population(self, x: Tensor, weights: list[Tensor], biases: list[Tensor | None],
                         trace: list[Tensor] | None) -> Tensor:
        """`_feed` with a weight set per sample (B, n_l, n_{l-1}).

        The layers run batch-major, (B, n_l, 1), one `bmm` each and no transposes between them; returns the last layer
        feature-major (n_L, B), as `_feed` does.
        """
        x = x.T.unsqueeze(-1)
        for layer, weight, bias in zip(self._layers, weights, biases, strict=True):
            x = torch.bmm(weight, x)
            if bias is not None:  # (n_l, 1), or (n_l, B) where a stateful circuit scales it per sample
                x = x + (bias.T.unsqueeze(-1) if bias.shape[-1] > 1 else bias)
            x = activate_segments(layer.segments, x, self.saturated_slope, dim=1)
            if trace is not None:
                trace.append(x.squeeze(-1))
        return x.squeeze(-1).T

    def _apply(self, fn, recurse=True):  # .to(), .double(), .cuda(): drop weights built for the old tensors
        self._weights_cache = self._population_cache = None
        self._scratch.clear()
        if self.state is not None:
            self.state = fn(self.state)
        return super()._apply(fn, recurse)


def _blocks(pieces: list[Tensor], blocks: tuple[tuple[int, int, Tensor | None], ...], bias: Tensor | None,
            into: Tensor | None = None) -> Tensor:
    """`weight @ cat(pieces) + bias` (into `into` if given).

    The first piece's block of columns over every row, each later block (built with the weights, `_first_blocks`) added in place
    onto its rows with entries.
    """
    (_, _, block), *rest = blocks
    out = torch.mm(block, pieces[0], out=into) if bias is None else torch.addmm(bias, block, pieces[0], out=into)
    for piece, (first, end, block) in zip(pieces[1:], rest, strict=True):
        if block is not None:
            out[first:end].addmm_(block, piece)
    return out


class _TorchStep:
    """`control_step`'s executor in torch, for one call: feature-major tensors (units x batch).

    Layer 0 is one kept buffer with f(v) written straight into it where a single product reads it (a CSR first
    layer, a population) and no gradient is needed, else pieces that a dense first layer multiplies block by
    block. Without autograd or a trace, v moves on in the last layer's drive rows (rows no output or tap reads),
    and every substep but the last writes that layer into one of two kept buffers (the last one's is returned).
    """

    __slots__ = ("assemble", "inplace", "leak", "module", "pieces", "population", "spares", "take", "trace")

    def __init__(self, module: CircuitModule, pieces: list[Tensor | None], leak: Leak, population: bool,
                 trace: list[Tensor] | None):
        self.module, self.pieces, self.leak, self.population, self.trace = module, pieces, leak, population, trace
        self.take = module._take  # the last layer's rows, as `Executor.take`
        self.assemble = not torch.is_grad_enabled() and (population or module._layers[0].sparse)
        self.inplace = trace is None and not torch.is_grad_enabled()
        self.spares = self.inplace and not population

    def layers(self, v: Tensor, substep: int, last: bool) -> Tensor:
        module, leak = self.module, self.leak
        if self.assemble:
            layer0 = module._layer0(self.pieces, v)
        else:
            self.pieces[1] = activate_segments(module.step_layout.segments, v, module.saturated_slope, inplace=False)
            layer0 = self.pieces
        shape = (module._layers[-1].shape[0], v.shape[1])
        out = module._kept(f"substep{substep % 2}", shape, v) if self.spares and not last else None
        return module._feed(layer0, leak.weights, leak.biases, self.population, self.trace if last else None, leak.blocks,
                            out)

    def hold(self, drive: Tensor) -> Tensor:
        return drive.clone() if self.inplace else drive  # the advance in place would write over it

    def advance(self, drive: Tensor, v: Tensor, reuse: bool) -> Tensor:
        """`drive + update * v`, or `drive + update @ v` (see `Leak`)."""
        update = self.leak.update
        inplace = reuse and self.inplace
        if isinstance(update, SparseWeight):
            return update.addmm(drive, v, inplace=inplace)
        if update.dim() == 3:  # a population's gap junctions, one matrix per sample
            return drive + torch.bmm(update, v.T.unsqueeze(-1)).squeeze(-1).T
        if self.module.step_layout.gap == "none":
            return drive.addcmul_(update, v) if inplace else torch.addcmul(drive, update, v)
        return drive.addmm_(update, v) if inplace else torch.addmm(drive, update, v)
