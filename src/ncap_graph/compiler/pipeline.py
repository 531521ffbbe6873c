"""compile_circuit: spec -> instanced graph -> layered plan -> torch module, in one call."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, field
from functools import cached_property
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
from .leak import TAU_FLOOR
from .module import CircuitModule
from .plan import Init, Plan, make_plan
from .sparse import Execution

__all__ = ["CompileOptions", "Compiled", "compile_circuit", "compile_with_options", "set_weights"]


@dataclass(frozen=True)
class CompileOptions:
    """Everything besides the circuit that decides the compiled network (ablations included).

    An artifact stores these with the circuit, so `compile_with_options` rebuilds exactly the same network.

    Attributes:
        joints: The body's joints: per-joint classes get one instance per joint.
        modules: The modules switched on, resolved against the circuit's defaults (all of them, in circuit order).
        constants: Every circuit constant as sorted (name, value) pairs, overrides applied.
        weight_sharing: One parameter per group (True) or one per synapse instance, neuron or gap junction (False).
        sign_constraints: Clamp each parameter to its group's sign in `forward`; off, every parameter is unsigned.
        init: 'constant' (each group's `init`, else +-1 by sign) or 'uniform' (a draw from its `init_range`).
        seed: The seed of a uniform init.
        execution: 'auto' picks dense or CSR per layer by size and density; 'dense' or 'sparse' forces one.

    Examples:
        >>> import ncap_graph as ng
        >>> options = ng.compile_circuit("swimmer", joints=5).options
        >>> options.joints, options.modules
        (5, ('proprioception', 'head_oscillators'))
        >>> ng.CompileOptions.from_dict(options.to_dict()) == options
        True
    """

    joints: int
    modules: tuple[str, ...] = ()  # modules switched on, resolved against the circuit's defaults
    constants: tuple[tuple[str, int], ...] = ()
    weight_sharing: bool = True
    sign_constraints: bool = True
    init: Init = "constant"
    seed: int = 0
    execution: Execution = "auto"

    def to_dict(self) -> dict[str, Any]:
        """Plain data for an artifact or JSON: modules as a list, constants as a mapping.

        Returns:
            Every field by name.
        """
        d = asdict(self)
        d["modules"] = list(self.modules)
        d["constants"] = dict(self.constants)
        return d

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CompileOptions:
        """The options `to_dict` wrote (missing modules or constants: none).

        Args:
            data: Plain data as `to_dict` writes it.

        Returns:
            The options.
        """
        d = dict(data)
        d["modules"] = tuple(d.get("modules", ()))
        d["constants"] = tuple(sorted(dict(d.get("constants", {})).items()))
        return cls(**d)


@dataclass
class Compiled:
    """A compiled circuit and every stage that made it.

    Attributes:
        circuit: The validated spec.
        options: The options it was compiled with.
        instance: The typed instance for the body (`ir`).
        graph: The instance's networkx view with each synapse's parameter, for drawing, export and graph algorithms.
        plan: The layered plan (layers, index maps, parameters), for embedding.
        module: The torch module, for running and training.
        warnings: The `CircuitWarning` messages compiling raised.

    Examples:
        >>> import ncap_graph as ng
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> compiled.n_parameters, compiled.module.n_joints, compiled.warnings
        (4, 5, [])
    """

    circuit: Circuit
    options: CompileOptions
    instance: Instance
    plan: Plan
    module: CircuitModule
    warnings: list[str] = field(default_factory=list)

    @cached_property
    def graph(self) -> nx.DiGraph:
        """The instance's networkx view with each synapse's parameter, built on first use.

        A large connectome's takes a while, and training never reads it.
        """
        return self.instance.to_networkx(self.plan.parameters)

    @property
    def n_parameters(self) -> int:
        """The number of learnable parameters (the length of `module.theta`)."""
        return len(self.plan.parameters)


@without_cycle_collection()  # loading and compiling in one pause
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
    """Compile a circuit for a body with `joints` joints: spec, instance, plan and torch module in one call.

    Args:
        circuit: A `Circuit`, a circuit YAML file, or a shipped circuit by name (`"swimmer"`).
        joints: The body's joints (at least 1).
        turn_joints: Shorthand for the circuit constant `turn_joints`.
        modules: Module names to switch on ('-name' off; a prefix will do) or a name -> on mapping (see `resolve_modules`).
        weight_sharing: One parameter per group; False gives every synapse instance its own (an ablation).
        sign_constraints: Clamp parameters to their group's sign; False leaves them unsigned (an ablation).
        init: 'constant' or 'uniform' initial values (see `CompileOptions`).
        seed: The seed of a uniform init.
        constants: Values for the circuit's constants, by name.
        execution: 'auto', 'dense' or 'sparse' layers.

    Returns:
        The compiled circuit; its `module` maps joint angles (..., joints) to outputs (..., n_outputs).

    Raises:
        CircuitError: The file is invalid, a module or constant is unknown, a step has a cycle, or no output is left.
        ValueError: `execution` is unknown.

    Examples:
        >>> import torch
        >>> import ncap_graph as ng
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> compiled.module.parameter_names
        ['bneuron_prop', 'bneuron_osc', 'muscle_ipsi', 'muscle_contra']
        >>> compiled.module(torch.zeros(1, 5)).shape
        torch.Size([1, 5])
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
    """Compile a circuit with the options it was compiled with before (an artifact's, a run's).

    Args:
        circuit: The validated spec.
        options: Fully resolved options: every constant and the exact modules on.

    Returns:
        The compiled circuit, with the warnings compiling raised in `warnings`.

    Raises:
        CircuitError: A step has a cycle, an output is unreachable in a way that is an error, or no output is left.

    Examples:
        >>> import ncap_graph as ng
        >>> first = ng.compile_circuit("swimmer", joints=5)
        >>> again = ng.compile_with_options(first.circuit, first.options)
        >>> again.module.parameter_names == first.module.parameter_names
        True
    """
    modules = {m.name: m.name in options.modules for m in circuit.modules}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CircuitWarning)
        instance = instantiate(circuit, options.joints, modules, dict(options.constants))
        check_graph(circuit, instance, unreachable="warn")
        if not any(n.role == "output" for n in instance.neurons):
            raise CircuitError(Location(circuit.file, None, "modules"), "no output neuron is left with these modules")
        plan = make_plan(circuit, instance, options.weight_sharing, options.sign_constraints, options.init, options.seed)
        module = CircuitModule(plan, execution=options.execution)
        if plan.dynamics is not None:
            _warn_unstable(circuit, instance, plan, module)
    messages = [str(w.message) for w in caught if issubclass(w.category, CircuitWarning)]
    return Compiled(circuit, options, instance, plan, module, messages)


def _warn_unstable(circuit: Circuit, instance: Instance, plan: Plan, module: CircuitModule) -> None:
    """Warn, per neuron class, where an explicit Euler substep may diverge at the initial values.

    With gap junctions of total conductance g into a neuron, the step is stable if dt / tau (1 + 2 g) < 2 (Gershgorin's bound);
    the exponential step is stable for any dt / tau and g (see `compiler.step`).
    """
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
        cls = instance.neuron(unit).cls
        if factor >= 2 and factor > worst.get(cls, (0.0, ""))[0]:
            worst[cls] = (factor, f"{unit}: dt / tau = {rate[k]:.3g}, gap conductance {conductance[k]:.3g}")
    for cls, (factor, detail) in worst.items():
        warnings.warn(CircuitWarning(
            f"{circuit.neuron(cls).located(circuit.file, f'neurons.{cls}')}: the integration step may be unstable "
            f"({detail}; dt / tau (1 + 2 g) = {factor:.3g} >= 2 with dt = {dt:g} s, method euler) "
            "(raise integration.substeps, or use method: exponential)"), stacklevel=2)


def set_weights(module: CircuitModule, values: Mapping[str, float | torch.Tensor]) -> None:
    """Assign learnable parameters by name (raw values: a wrong sign is clamped in forward).

    Args:
        module: The compiled module whose `theta` changes in place.
        values: Raw values by parameter name; the others keep theirs.

    Raises:
        KeyError: A name is not one of `module.parameter_names`.

    Examples:
        >>> import ncap_graph as ng
        >>> module = ng.compile_circuit("swimmer", joints=5).module
        >>> ng.set_weights(module, {"muscle_ipsi": 2.0})
        >>> module.named_weights()["muscle_ipsi"]
        2.0
    """
    unknown = [k for k in values if k not in module.parameter_names]
    if unknown:
        raise KeyError(f"unknown parameter(s) {unknown}; this circuit has {module.parameter_names}")
    params = module.params
    with torch.no_grad():
        for name, value in values.items():
            params[name].copy_(torch.as_tensor(value, dtype=module.theta.dtype).reshape(1))
