"""compile_circuit: spec -> instanced graph -> layered plan -> torch module, in one call."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import networkx as nx
import torch

from ..language.errors import CircuitError, CircuitWarning
from ..language.loader import load_circuit
from ..language.spec import Circuit
from ..plumbing import Location, without_cycle_collection
from .instance import check_graph, instantiate, resolve_constants, resolve_modules
from .ir import Instance
from .module import CircuitModule
from .plan import Init, Plan, make_plan
from .weights import TAU_FLOOR, Execution


@dataclass(frozen=True)
class CompileOptions:
    """Everything besides the circuit that decides the compiled network (ablations included)."""

    joints: int
    modules: tuple[str, ...] = ()  # modules switched on, resolved against the circuit's defaults
    constants: tuple[tuple[str, int], ...] = ()
    weight_sharing: bool = True
    sign_constraints: bool = True
    init: Init = "constant"
    seed: int = 0
    execution: Execution = "auto"

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["modules"] = list(self.modules)
        d["constants"] = dict(self.constants)
        return d

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CompileOptions:
        d = dict(data)
        d["modules"] = tuple(d.get("modules", ()))
        d["constants"] = tuple(sorted(dict(d.get("constants", {})).items()))
        return cls(**d)


@dataclass
class Compiled:
    """A compiled circuit: the typed instance, its networkx view with each synapse's parameter (for drawing, export and
    graph algorithms), the plan (for embedding), the module (for running)."""

    circuit: Circuit
    options: CompileOptions
    instance: Instance
    graph: nx.DiGraph
    plan: Plan
    module: CircuitModule
    warnings: list[str] = field(default_factory=list)

    @property
    def n_parameters(self) -> int:
        return len(self.plan.parameters)


def compile_circuit(
    circuit: Circuit | str | Path,
    joints: int,
    turn_joints: int | None = None,
    modules: Iterable[str] | Mapping[str, bool] | None = None,
    weight_sharing: bool = True,
    sign_constraints: bool = True,
    init: Init = "constant",
    seed: int = 0,
    constants: Mapping[str, int] | None = None,
    execution: Execution = "auto",
) -> Compiled:
    """Compile a circuit (a Circuit or a YAML path) for a body with `joints` joints.

    `turn_joints` is shorthand for the constant of that name; `modules` switches optional modules
    on (see `resolve_modules`); sharing, sign constraints and init are the ablations.
    """
    if not isinstance(circuit, Circuit):
        circuit = load_circuit(circuit)
    overrides = dict(constants or {})
    if turn_joints is not None:
        overrides["turn_joints"] = turn_joints
    values = resolve_constants(circuit, overrides)
    enabled = resolve_modules(circuit, modules)
    options = CompileOptions(
        joints=joints,
        modules=tuple(m.name for m in circuit.modules if m.name in enabled),
        constants=tuple(sorted(values.items())),
        weight_sharing=weight_sharing,
        sign_constraints=sign_constraints,
        init=init,
        seed=seed,
        execution=execution,
    )
    return compile_with_options(circuit, options)


@without_cycle_collection()
def compile_with_options(circuit: Circuit, options: CompileOptions) -> Compiled:
    modules = {m.name: m.name in options.modules for m in circuit.modules}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CircuitWarning)
        instance = instantiate(circuit, options.joints, modules, dict(options.constants))
        check_graph(circuit, instance, unreachable="warn")
        if not any(n.role == "output" for n in instance.neurons):
            raise CircuitError(Location(circuit.file, None, "modules"), "no output neuron is left with these modules")
        plan = make_plan(circuit, instance, options.weight_sharing, options.sign_constraints, options.init, options.seed)
        graph = instance.to_networkx(plan.parameters)
        module = CircuitModule(plan, execution=options.execution)
        if plan.dynamics is not None:
            _warn_unstable(circuit, graph, plan, module)
    messages = [str(w.message) for w in caught if issubclass(w.category, CircuitWarning)]
    return Compiled(circuit, options, instance, graph, plan, module, messages)


def _warn_unstable(circuit: Circuit, graph: nx.DiGraph, plan: Plan, module: CircuitModule) -> None:
    """Warn, per neuron class, where an explicit Euler substep may diverge at the initial values. With gap junctions
    of total conductance g into a neuron, the step is stable if dt / tau (1 + 2 g) < 2 (Gershgorin's bound); the
    exponential step is stable for any dt / tau and g (see `compiler.step`)."""
    dyn = plan.dynamics
    integration = dyn.integration
    if integration.method != "euler":
        return
    with torch.no_grad():
        values = module.values(module.weights()).double()
    dt = integration.timestep / integration.substeps
    rate = (dt / values[list(dyn.tau_slots)].clamp_min(TAU_FLOOR)).tolist()
    conductance = [0.0] * len(dyn.units)
    for row, slot in zip(dyn.gap_rows, dyn.gap_slots, strict=True):
        conductance[row] += float(values[slot])
    worst: dict[str, tuple[float, str]] = {}
    for k, unit in enumerate(dyn.units):
        factor = rate[k] * (1 + 2 * conductance[k])
        cls = graph.nodes[unit]["cls"]
        if factor >= 2 and factor > worst.get(cls, (0.0, ""))[0]:
            worst[cls] = (factor, f"{unit}: dt / tau = {rate[k]:.3g}, gap conductance {conductance[k]:.3g}")
    for cls, (factor, detail) in worst.items():
        warnings.warn(CircuitWarning(
            f"{circuit.neuron(cls).located(circuit.file, f'neurons.{cls}')}: the integration step may be unstable "
            f"({detail}; dt / tau (1 + 2 g) = {factor:.3g} >= 2 with dt = {dt:g} s, method euler) "
            "(raise integration.substeps, or use method: exponential)"), stacklevel=2)


def set_weights(module: CircuitModule, values: Mapping[str, float | torch.Tensor]) -> None:
    """Assign learnable parameters by name (raw values: a wrong sign is clamped in forward)."""
    unknown = [k for k in values if k not in module.parameter_names]
    if unknown:
        raise KeyError(f"unknown parameter(s) {unknown}; this circuit has {module.parameter_names}")
    params = module.params
    with torch.no_grad():
        for name, value in values.items():
            params[name].copy_(torch.as_tensor(value, dtype=module.theta.dtype).reshape(1))
