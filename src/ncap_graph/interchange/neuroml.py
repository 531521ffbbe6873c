"""Export a compiled circuit to NeuroML 2 and LEMS: a network file, its cells' LEMS components, a simulation file.

A unit is a population of one cell of its own component (the ComponentTypes of `lems_types`), a chemical synapse a
continuous (graded) projection carrying its signed effective weight, a gap junction an electrical projection of a
standard `gapJunction` weighted by its conductance, and every input a cell that replays a recording from its
tapes (`ncapTape`: a hundred control steps' values each, in turn). What the directory holds:

    {name}.net.nml      the NeuroML 2 network (validates against the NeuroML 2 schema)
    ncap_types.xml      the LEMS ComponentTypes of the units and synapses
    {name}.cells.xml    the LEMS components: one cell per unit, the synapses
    LEMS_{name}.xml     the simulation: every unit's output (and a leaky unit's v) at every LEMS step

Effective values are the ones the module computes with (`effective_values`): a synapse's weight is its scale times
its fixed weight or the product of the constrained values of every parameter that drives it.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from ..compiler.ir import Instance, Parameter
from ..compiler.leak import TAU_FLOOR
from ..compiler.pipeline import Compiled
from ..language.errors import CircuitError
from ..plumbing import Location
from . import lems_types as lt

__all__ = ["TAPE", "TICKS", "Recording", "Schedule", "Values", "compiled_values", "effective_values", "export_neuroml",
           "network_id", "population_ids", "quantities", "schedule_of"]

TICKS = 4  # LEMS steps per phase: a published value reaches every reader within 3 (see `lems_types`)
TAPE = 100  # recorded values per tape component
NML_HEADER = ('<neuroml xmlns="http://www.neuroml.org/schema/neuroml2" '
              'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.neuroml.org/schema/'
              'neuroml2 https://raw.github.com/NeuroML/NeuroML2/development/Schemas/NeuroML2/NeuroML_v2.3.1.xsd" id={id}>')


@dataclass(frozen=True)
class Recording:
    """The values every input unit takes, one per control step, keyed by the unit's id: what the simulation replays.

    Attributes:
        steps: The control steps recorded (the simulation's length).
        inputs: Each input unit's id (`module.input_names`) -> its `steps` values, one per control step.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import Recording
        >>> names = ng.compile_circuit("swimmer", joints=2).module.input_names
        >>> Recording(2, {name: [0.0, 0.5] for name in names}).inputs["q[1]"]
        [0.0, 0.5]
    """

    steps: int
    inputs: Mapping[str, Sequence[float]]


@dataclass(frozen=True)
class Values:
    """What the module computes with: per synapse, gap junction and leaky neuron (None: not leaky).

    Attributes:
        weights: Each synapse's effective (signed) weight, in `instance.synapses` order.
        conductances: Each gap junction's effective conductance, in `instance.gap_junctions` order.
        taus: Each neuron's time constant in seconds (at least `TAU_FLOOR`), None where it is not leaky.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import compiled_values
        >>> values = compiled_values(ng.compile_circuit("swimmer_cpg", joints=2))
        >>> len(values.weights), values.conductances, [round(tau, 3) for tau in values.taus[-4:]]
        (30, (), [0.12, 0.12, 0.72, 0.72])
    """

    weights: tuple[float, ...]
    conductances: tuple[float, ...]
    taus: tuple[float | None, ...]


@dataclass(frozen=True)
class Schedule:
    """The clock of the exported network (see `lems_types`): phases per control step, LEMS dt.

    Attributes:
        substeps: The module's substeps per control step (1 without dynamics).
        layers: The plan's within-step layers: a memoryless unit latches at its layer's phase.
        timestep: The control step, in seconds.

    Examples:
        >>> from ncap_graph.interchange.neuroml import Schedule
        >>> schedule = Schedule(substeps=1, layers=4, timestep=0.03)
        >>> schedule.stride, schedule.phases, schedule.tick
        (6, 8, 0.0009375)
    """

    substeps: int
    layers: int
    timestep: float  # seconds per control step

    @property
    def stride(self) -> int:
        """Phases per substep: one per layer, and two to compute and commit the leaky units."""
        return self.layers + 2

    @property
    def phases(self) -> int:
        """Phases per control step: the inputs' two, then every substep's."""
        return 2 + self.substeps * self.stride

    @property
    def tick(self) -> float:
        """The LEMS time step, in seconds: `TICKS` ticks per phase."""
        return self.timestep / (self.phases * TICKS)

    def clock(self, phase: int) -> dict[str, object]:
        """The clock parameters of a component that acts at `phase`.

        Args:
            phase: The phase (of a control step, or of its first substep) the component acts at.

        Returns:
            The LEMS parameters of its clock, by name (`lems_types.CLOCK_PARAMETERS` and the `tick`).

        Examples:
            >>> from ncap_graph.interchange.neuroml import Schedule
            >>> Schedule(substeps=1, layers=4, timestep=0.03).clock(3)
            {'phase': 3, 'substeps': 1, 'stride': 6, 'phases': 8, 'ticks': 4, 'tick': '0.0009375s'}
        """
        return {"phase": phase, "substeps": self.substeps, "stride": self.stride, "phases": self.phases,
                "ticks": TICKS, "tick": f"{self.tick!r}s"}


def effective_values(instance: Instance, parameters: Sequence[Parameter], value: Mapping[str, float]) -> Values:
    """Each synapse's weight, gap junction's conductance and leaky neuron's time constant as the module uses them.

    Its scale times its fixed value or the product of the (constrained) `value` of every parameter driving it.

    Args:
        instance: The instanced circuit (`compiled.instance`).
        parameters: Its parameters (`compiled.plan.parameters`): which synapses, gap junctions and neurons each drives.
        value: Each parameter's constrained value, by name.

    Returns:
        The weights, conductances and time constants, in the instance's order.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import effective_values
        >>> compiled = ng.compile_circuit("swimmer", joints=2)
        >>> parameters = compiled.plan.parameters
        >>> [p.name for p in parameters]
        ['bneuron_prop', 'bneuron_osc', 'muscle_ipsi', 'muscle_contra']
        >>> effective_values(compiled.instance, parameters, {p.name: 2.0 for p in parameters}).weights[:6]
        (1.0, 1.0, -1.0, -1.0, 2.0, 2.0)
    """
    synapse_factor = [1.0] * len(instance.synapses)
    gap_factor = [1.0] * len(instance.gap_junctions)
    tau_factor = [1.0] * len(instance.neurons)
    for p in parameters:
        for k in p.synapses:
            synapse_factor[k] *= value[p.name]
        for k in p.gap_junctions:
            gap_factor[k] *= value[p.name]
        for k in p.neurons:
            tau_factor[k] *= value[p.name]
    weights = tuple(s.scale * (s.weight if s.weight is not None else synapse_factor[k])
                    for k, s in enumerate(instance.synapses))
    conductances = tuple(g.scale * (g.weight if g.weight is not None else gap_factor[k])
                         for k, g in enumerate(instance.gap_junctions))
    taus = tuple(None if n.tau is None else max(float(n.tau) if not isinstance(n.tau, str) else tau_factor[k], TAU_FLOOR)
                 for k, n in enumerate(instance.neurons))
    return Values(weights, conductances, taus)


def compiled_values(compiled: Compiled) -> Values:
    """`effective_values` of a compiled circuit, with its module's constrained parameters in float64.

    Args:
        compiled: The compiled circuit, with its current (initial or trained) weights.

    Returns:
        The values its module computes with.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import compiled_values
        >>> compiled_values(ng.compile_circuit("swimmer", joints=2)).weights[:6]
        (1.0, 1.0, -1.0, -1.0, 1.0, 1.0)
    """
    parameters = compiled.plan.parameters
    value = dict(zip((p.name for p in parameters), compiled.module.weights().double().tolist(), strict=True))
    return effective_values(compiled.instance, parameters, value)


def population_ids(compiled: Compiled) -> list[str]:
    """A NeuroML id per unit.

    The one data cell binned to it where there is one (as c302 names populations), else its id with the brackets written as `_`
    (`b_d[3]` -> `b_d_3`).

    Args:
        compiled: The compiled circuit.

    Returns:
        The population id of every neuron instance, in `instance.neurons` order.

    Raises:
        CircuitError: Two units would be written with the same id.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import population_ids
        >>> population_ids(ng.compile_circuit("swimmer", joints=2))[:6]
        ['q_0', 'q_1', 'osc_d', 'osc_v', 'q_d_0', 'q_d_1']
    """
    ids = []
    for n in compiled.instance.neurons:
        name = n.cells[0] if len(n.cells) == 1 else n.id
        name = re.sub(r"[^A-Za-z0-9_]", "_", name.replace("[", "_").replace("]", ""))
        ids.append(name if re.match(r"[A-Za-z_]", name) else f"n_{name}")
    seen: dict[str, str] = {}
    for name, n in zip(ids, compiled.instance.neurons, strict=True):
        if name in seen:
            raise CircuitError(Location(compiled.circuit.file, None, "neurons"),
                               f"{seen[name]} and {n.id} are both written '{name}' in NeuroML", "rename one of them")
        seen[name] = n.id
    return ids


def layer_of(compiled: Compiled) -> dict[str, int]:
    """The within-step layer (1-based) of every memoryless unit: the phase of a substep it latches at."""
    return {u: d for d, layer in enumerate(compiled.plan.layers, 1) for u in layer.units
            if "@" not in u and not u.endswith(":drive")}


def check_exportable(compiled: Compiled, values: Values) -> None:
    """What NeuroML cannot carry, as a located error: an activation with no LEMS definition, a value not finite."""
    circuit = compiled.circuit
    for n in compiled.instance.neurons:
        if n.role != "input" and n.activation not in lt.ACTIVATION_CASES:
            raise CircuitError(circuit.neuron(n.cls).located(circuit.file, f"neurons.{n.cls}", "activation"),
                               f"activation '{n.activation}' has no LEMS definition in the NeuroML export",
                               f"exported: {', '.join(lt.ACTIVATION_CASES)}")
    for kind, numbers in (("synapse weight", values.weights), ("gap junction conductance", values.conductances),
                          ("time constant", [t for t in values.taus if t is not None])):
        bad = next((x for x in numbers if not math.isfinite(x)), None)
        if bad is not None:
            raise CircuitError(Location(circuit.file, None, "weights"), f"a {kind} is {bad}: NeuroML needs finite values")


def export_neuroml(compiled: Compiled, recording: Recording, directory: str | Path) -> list[Path]:
    """Write the NeuroML network and LEMS simulation of `compiled` replaying `recording` into `directory`.

    Whole or not at all (a temporary directory, then a rename). The command line's `ncap-compile --format neuroml`.

    Args:
        compiled: The compiled circuit, with its current weights.
        recording: The inputs' values per control step, replayed by the simulation.
        directory: The directory to write (replaced if it exists).

    Returns:
        The files written: the network, the LEMS types, the cells and the simulation.

    Raises:
        CircuitError: The circuit has what NeuroML cannot carry (an activation without a LEMS definition, a value not finite).
        ValueError: `directory` is a file.

    Examples:
        >>> import pathlib, tempfile
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import Recording, export_neuroml
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> recording = Recording(3, {name: [0.0, 0.5, 1.0] for name in compiled.module.input_names})
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     files = export_neuroml(compiled, recording, pathlib.Path(tmp) / "swimmer")
        ...     print([f.name for f in files])
        ...     print(files[0].read_text().splitlines()[3])
        ['swimmer.net.nml', 'ncap_types.xml', 'swimmer.cells.xml', 'LEMS_swimmer.xml']
          <network id="swimmer">
    """
    values = compiled_values(compiled)
    check_exportable(compiled, values)
    files = _files(compiled, recording, values)
    target = Path(directory)
    if target.exists() and not target.is_dir():
        raise ValueError(f"{target} is a file; the NeuroML export writes a directory")
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"))
    old = target.with_name(f".{target.name}.old.{os.getpid()}") if target.exists() else None
    try:
        for name, text in files.items():
            (staging / name).write_text(text, encoding="utf-8")
        os.chmod(staging, 0o777 & ~_umask())
        if old is not None:
            os.replace(target, old)
        os.replace(staging, target)
    except BaseException:
        if old is not None and old.exists() and not target.exists():  # the old export back
            os.replace(old, target)
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old)
    return [target / name for name in files]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def network_id(compiled: Compiled) -> str:
    """The circuit's name as a NeuroML id (letters, digits and _, not starting with a digit): the files' names.

    Args:
        compiled: The compiled circuit.

    Returns:
        The id of its network (and the `{id}.net.nml`, `LEMS_{id}.xml` files' stem).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import network_id
        >>> network_id(ng.compile_circuit("swimmer_cpg", joints=2))
        'swimmer_cpg'
    """
    name = re.sub(r"[^A-Za-z0-9_]", "_", compiled.instance.circuit)
    return name if re.match(r"[A-Za-z_]", name) else f"c_{name}"


def schedule_of(compiled: Compiled) -> Schedule:
    """The phase schedule of `compiled`: its substeps, layers and control step.

    Args:
        compiled: The compiled circuit.

    Returns:
        The clock its export runs on.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import schedule_of
        >>> schedule = schedule_of(ng.compile_circuit("swimmer", joints=2))
        >>> schedule, schedule.tick
        (Schedule(substeps=1, layers=4, timestep=0.03), 0.0009375)
    """
    dynamics = compiled.plan.dynamics
    integration = compiled.circuit.integration if dynamics is None else dynamics.integration
    return Schedule(1 if dynamics is None else integration.substeps, len(compiled.plan.layers), integration.timestep)


def _files(compiled: Compiled, recording: Recording, values: Values) -> dict[str, str]:
    name = network_id(compiled)
    schedule = schedule_of(compiled)
    pops = population_ids(compiled)
    types, cells = _types_and_cells(compiled, recording, values, schedule, pops)
    return {
        f"{name}.net.nml": _network(compiled, recording, values, schedule, pops, name),
        "ncap_types.xml": lt.lems_document(types, "ComponentTypes of ncap-graph's units (see ncap_graph.interchange)"),
        f"{name}.cells.xml": lt.lems_document(cells, f"the units and synapses of {compiled.instance.circuit}"),
        f"LEMS_{name}.xml": _simulation(compiled, recording, schedule, pops, name),
    }


def tapes(compiled: Compiled, recording: Recording, pops: list[str]) -> list[tuple[str, str, int, list[float]]]:
    """(tape id, population, first control step, values padded with 0 to `TAPE`) for every input's recording."""
    out = []
    for n, pop in zip(compiled.instance.neurons, pops, strict=True):
        if n.role != "input":
            continue
        if n.id not in recording.inputs:
            raise ValueError(f"the recording has no values for the input {n.id}")
        trace = [float(x) for x in recording.inputs[n.id]]
        if len(trace) != recording.steps:
            raise ValueError(f"the recording of {n.id} has {len(trace)} values for {recording.steps} control steps")
        for start in range(0, recording.steps, TAPE):
            piece = trace[start : start + TAPE]
            out.append((f"tape_{pop}_{start // TAPE}", pop, start, piece + [0.0] * (TAPE - len(piece))))
    return out


def _types_and_cells(compiled: Compiled, recording: Recording, values: Values, schedule: Schedule,
                     pops: list[str]) -> tuple[str, str]:
    """The ComponentTypes the circuit uses and its components: a cell per unit, the synapse kinds."""
    dynamics = compiled.plan.dynamics
    layers, euler = layer_of(compiled), dynamics is not None and dynamics.integration.method == "euler"
    conductance = [0.0] * len(compiled.instance.neurons)
    for g, c in zip(compiled.instance.gap_junctions, values.conductances, strict=True):
        conductance[g.a] += c
        conductance[g.b] += c
    types: dict[str, str] = {"ncapInput": lt.input_type(), "synapses": lt.SYNAPSE_TYPES}
    cells = []
    dt = schedule.timestep / schedule.substeps
    for k, (n, pop) in enumerate(zip(compiled.instance.neurons, pops, strict=True)):
        if n.role == "input":
            cells.append(lt.component("ncapInput", f"cell_{pop}", **schedule.clock(1) | {"substeps": 1, "stride": 0}))
        elif values.taus[k] is not None:
            type_ = lt.type_name("leaky", n.activation)
            types.setdefault(type_, lt.leaky_type(n.activation, euler))
            cells.append(lt.component(type_, f"cell_{pop}", tau=f"{values.taus[k]!r}s", dt=f"{dt!r}s", rest=repr(n.rest),
                                      conductance=repr(conductance[k]), **schedule.clock(2 + schedule.layers)))
        else:
            type_ = lt.type_name("memoryless", n.activation)
            types.setdefault(type_, lt.memoryless_type(n.activation))
            cells.append(lt.component(type_, f"cell_{pop}", bias=repr(float(n.bias)), **schedule.clock(1 + layers[n.id])))
    cells += [lt.component("ncapSilentSynapse", "ncap_silent"), lt.component("ncapSynapse", "ncap_synapse")]
    if any(n.role == "input" for n in compiled.instance.neurons):
        types["tape"] = lt.tape_type(TAPE)
        cells += [lt.component(f"ncapTape{TAPE}", tape, start=start, phases=schedule.phases, ticks=TICKS,
                               tick=f"{schedule.tick!r}s", **{f"v{k}": repr(float(x)) for k, x in enumerate(values)})
                  for tape, _, start, values in tapes(compiled, recording, pops)]
    for delay in sorted({s.delay for s in compiled.instance.synapses if s.delay}):
        types.setdefault(f"delay{delay}", lt.delayed_synapse_type(delay))
        cells.append(lt.component(f"ncapDelayedSynapse{delay}", f"ncap_synapse_delay{delay}", phases=schedule.phases,
                                  ticks=TICKS, tick=f"{schedule.tick!r}s"))
    return "".join(types.values()), "\n".join(cells)


def _network(compiled: Compiled, recording: Recording, values: Values, schedule: Schedule, pops: list[str],
             name: str) -> str:
    instance = compiled.instance
    lines = [NML_HEADER.format(id=quoteattr(name)),
             f"  <notes>{instance.circuit} compiled by ncap-graph for {instance.joints} joints, replaying "
             f"{recording.steps} control steps of {schedule.timestep!r} s</notes>",
             '  <gapJunction id="ncap_gap" conductance="1S"/>']
    lines.append(f'  <network id={quoteattr(name)}>')
    for n, pop in zip(instance.neurons, pops, strict=True):
        lines.append(f'    <population id="{pop}" component="cell_{pop}" size="1" type="populationList">'
                     f'<property tag="ncap_id" value={quoteattr(n.id)}/><property tag="ncap_class" value={quoteattr(n.cls)}/>'
                     '<instance id="0"><location x="0" y="0" z="0"/></instance></population>')
    for k, (s, w) in enumerate(zip(instance.synapses, values.weights, strict=True)):
        pre, post = pops[s.pre], pops[s.post]
        synapse = f"ncap_synapse_delay{s.delay}" if s.delay else "ncap_synapse"
        lines.append(f'    <continuousProjection id="syn{k}" presynapticPopulation="{pre}" postsynapticPopulation="{post}">'
                     f'<continuousConnectionInstanceW id="0" preCell="../{pre}/0/cell_{pre}" postCell="../{post}/0/cell_{post}"'
                     f' preComponent="ncap_silent" postComponent="{synapse}" weight="{w!r}"/></continuousProjection>')
    for k, (g, c) in enumerate(zip(instance.gap_junctions, values.conductances, strict=True)):
        a, b = pops[g.a], pops[g.b]
        lines.append(f'    <electricalProjection id="gap{k}" presynapticPopulation="{a}" postsynapticPopulation="{b}">'
                     f'<electricalConnectionInstanceW id="0" preCell="../{a}/0/cell_{a}" postCell="../{b}/0/cell_{b}"'
                     f' synapse="ncap_gap" weight="{c!r}"/></electricalProjection>')
    for tape, pop, _, _ in tapes(compiled, recording, pops):
        lines.append(f'    <inputList id="in_{tape}" population="{pop}" component="{tape}"><input id="0" '
                     f'target="../{pop}/0/cell_{pop}" destination="synapses"/></inputList>')
    lines += ["  </network>", "</neuroml>", ""]
    return "\n".join(lines)


def quantities(compiled: Compiled, pops: list[str]) -> list[tuple[str, str]]:
    """(column, LEMS quantity) of what the simulation records: every unit's output, then every leaky unit's v.

    The output file's columns after the time, in this order.

    Args:
        compiled: The compiled circuit.
        pops: Its population ids (`population_ids`).

    Returns:
        (column name: the unit's id, or 'id:v' for a leaky unit's v; its LEMS path) per recorded quantity.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.neuroml import population_ids, quantities
        >>> compiled = ng.compile_circuit("swimmer_cpg", joints=2)
        >>> columns = quantities(compiled, population_ids(compiled))
        >>> columns[0], columns[-1]
        (('q[0]', 'q_0/0/cell_q_0/output'), ('adapt_v:v', 'adapt_v/0/cell_adapt_v/v'))
    """
    out = [(f"{n.id}", f"{pop}/0/cell_{pop}/output") for n, pop in zip(compiled.instance.neurons, pops, strict=True)]
    return out + [(f"{n.id}:v", f"{pop}/0/cell_{pop}/v") for n, pop in zip(compiled.instance.neurons, pops, strict=True)
                  if n.tau is not None]


def _simulation(compiled: Compiled, recording: Recording, schedule: Schedule, pops: list[str], name: str) -> str:
    columns = "".join(f'\n      <OutputColumn id="c{k}" quantity="{q}"/>'
                      for k, (_, q) in enumerate(quantities(compiled, pops)))
    length = recording.steps * schedule.timestep
    body = f"""  <Target component="sim_{name}"/>
  <Include file="Cells.xml"/>
  <Include file="Networks.xml"/>
  <Include file="Simulation.xml"/>
  <Include file="Inputs.xml"/>
  <Include file="ncap_types.xml"/>
  <Include file="{name}.cells.xml"/>
  <Include file="{name}.net.nml"/>
  <Simulation id="sim_{name}" length="{length!r}s" step="{schedule.tick!r}s" target="{name}">
    <OutputFile id="units" fileName="{name}.units.dat">{columns}
    </OutputFile>
  </Simulation>"""
    return lt.lems_document(body, f"{recording.steps} control steps of {compiled.instance.circuit}: {schedule.phases} "
                            f"phases of {TICKS} LEMS steps each (see ncap_graph.interchange.lems_types)")
