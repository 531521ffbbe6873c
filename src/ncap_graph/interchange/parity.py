"""Parity of an exported circuit: record an episode, run the module and jNeuroML on it, compare every unit's trace.

The episode is deterministic: joint j's angle is 0.5 sin(2 pi t / 60 + j pi / 4) at control step t, every control
signal 0.5 + 0.5 sin(2 pi t / 90), and the oscillators follow the step counter as the module's do. The module runs
in float64. A unit's value in control step t is, for an input or memoryless unit, what it held in the step's last
substep; for a leaky unit, its output f(v) and its v at the end of the step: what jNeuroML records at the end of
the step's last phase.
"""

from __future__ import annotations

import contextlib
import copy
import importlib.util
import io
import math
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from ..compiler.pipeline import Compiled
from .neuroml import TICKS, Recording, network_id, population_ids, quantities, schedule_of

__all__ = ["Parity", "compare", "episode", "episode_inputs", "jnml_available", "lems_traces", "module_traces"]


@dataclass(frozen=True)
class Parity:
    """How closely jNeuroML's simulation of the exported files matches the module, and what it cost.

    `compare` returns one; `bench/neuroml_parity.py` prints it.

    Attributes:
        max_abs_difference: The largest absolute difference between a trace of the module and jNeuroML's.
        worst: The trace where it is largest (a unit's id, or 'id:v' for a leaky unit's v).
        steps: The control steps compared.
        lems_dt: The LEMS time step, in seconds.
        jnml_seconds: How long jNeuroML took.

    Examples:
        >>> from ncap_graph.interchange.parity import Parity
        >>> result = Parity(3.2e-7, "hco_d:v", steps=1000, lems_dt=0.0009375, jnml_seconds=17.0)
        >>> result.max_abs_difference < 1e-6, result.worst
        (True, 'hco_d:v')
    """

    max_abs_difference: float
    worst: str  # the trace where it is largest
    steps: int
    lems_dt: float
    jnml_seconds: float


def episode_inputs(compiled: Compiled, steps: int) -> np.ndarray:
    """The episode's input layer per control step, (steps, n_inputs) in `module.input_names` order.

    Args:
        compiled: The compiled circuit: its joints, control signals and input encoding.
        steps: The control steps of the episode.

    Returns:
        The module's input layer at every control step, float64.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.parity import episode_inputs
        >>> episode_inputs(ng.compile_circuit("swimmer", joints=2), 3).round(3)
        array([[0.   , 0.354, 1.   , 0.   ],
               [0.052, 0.389, 1.   , 0.   ],
               [0.104, 0.419, 1.   , 0.   ]])
    """
    module = compiled.module
    rows = []
    for t in range(steps):
        q = torch.tensor([[0.5 * math.sin(2 * math.pi * t / 60 + j * math.pi / 4) for j in range(module.n_joints)]],
                         dtype=torch.float64)
        controls = {s: torch.tensor([[0.5 + 0.5 * math.sin(2 * math.pi * t / 90)]], dtype=torch.float64)
                    for s in module.signals}
        rows.append(module.inputs.encode_torch(q, torch.tensor([[float(t)]]), controls, torch.float64)[0].numpy())
    return np.array(rows).reshape(steps, -1)


def episode(compiled: Compiled, steps: int) -> tuple[Recording, np.ndarray]:
    """The recording the export replays, and the input layer it comes from.

    Args:
        compiled: The compiled circuit.
        steps: The control steps of the episode.

    Returns:
        The `Recording` for `export_neuroml`, and its input layer per control step (`episode_inputs`).

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.parity import episode
        >>> recording, x0 = episode(ng.compile_circuit("swimmer", joints=2), 3)
        >>> recording.steps, list(recording.inputs), recording.inputs["osc_d"], x0.shape
        (3, ['q[0]', 'q[1]', 'osc_d', 'osc_v'], (1.0, 1.0, 1.0), (3, 4))
    """
    x0 = episode_inputs(compiled, steps)
    names = compiled.module.input_names
    return Recording(steps, {name: tuple(x0[:, k].tolist()) for k, name in enumerate(names)}), x0


def module_traces(compiled: Compiled, x0: np.ndarray) -> dict[str, np.ndarray]:
    """Every unit's value per control step (and a leaky unit's v, as 'id:v') as the float64 module computes it.

    The caller's module is left as it is (a copy runs).

    Args:
        compiled: The compiled circuit, with its current weights.
        x0: The input layer per control step (`episode`'s), (steps, n_inputs).

    Returns:
        Each trace by unit id ('id:v' for a leaky unit's v): its value at every control step.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange.parity import episode, module_traces
        >>> compiled = ng.compile_circuit("swimmer_cpg", joints=2)
        >>> traces = module_traces(compiled, episode(compiled, 3)[1])
        >>> list(traces)[-2:], traces["hco_d:v"].round(4)
        (['adapt_d:v', 'adapt_v:v'], array([0.5797, 0.4256, 0.373 ]))
    """
    module = copy.deepcopy(compiled.module).double()  # the caller's module left as it is
    module.reset()
    where = {u: (k, r) for k, units in enumerate(module.unit_names) for r, u in enumerate(units)}
    ids = [n.id for n in compiled.instance.neurons]
    leaky = {u: k for k, u in enumerate(module.state_names)}
    traces = {i: np.empty(len(x0)) for i in ids} | {f"{u}:v": np.empty(len(x0)) for u in leaky}
    inputs = {name: k for k, name in enumerate(module.input_names)}
    activation = {n.id: n.activation for n in compiled.instance.neurons}
    with torch.no_grad():
        for t, row in enumerate(x0):
            layers = module.run(torch.as_tensor(row).reshape(1, -1), record=True)
            v = module.state[0, : len(leaky)].numpy() if leaky else None
            for i in ids:
                if i in leaky:
                    traces[f"{i}:v"][t] = v[leaky[i]]
                    traces[i][t] = _activate(activation[i], v[leaky[i]])
                elif i in inputs:
                    traces[i][t] = row[inputs[i]]
                else:
                    k, r = where[i]
                    traces[i][t] = float(layers[k][0, r])
    return traces


def _activate(name: str, x: float) -> float:
    return {"graded": min(max(x, 0.0), 1.0), "relu": max(x, 0.0), "identity": x, "tanh": math.tanh(x),
            "sigmoid": 1 / (1 + math.exp(-x))}[name]


def jnml_available() -> bool:
    """`pyNeuroML` (which bundles jNeuroML) and a Java runtime, as the export's checks need them.

    Returns:
        Whether both are installed: the tests and `bench/neuroml_parity.py` run jNeuroML only then.

    Examples:
        >>> from ncap_graph.interchange.parity import jnml_available
        >>> isinstance(jnml_available(), bool)
        True
    """
    return importlib.util.find_spec("pyneuroml") is not None and shutil.which("java") is not None


def run_jnml(lems_file: Path, timeout: float = 3600) -> float:
    """Run a LEMS file in jNeuroML (no GUI), in its directory; the seconds it took."""
    from pyneuroml.utils.misc import get_path_to_jnml_jar

    start = time.perf_counter()
    command = ["java", "-Xmx2G", "-Djava.awt.headless=true", "-jar", get_path_to_jnml_jar(), lems_file.name, "-nogui"]
    done = subprocess.run(command, cwd=lems_file.parent, capture_output=True, text=True, timeout=timeout, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"jNeuroML failed on {lems_file}:\n{done.stdout[-3000:]}{done.stderr[-3000:]}")
    return time.perf_counter() - start


def validate(directory: Path, compiled: Compiled) -> None:
    """Validate the exported files: the network against the NeuroML 2 schema, the LEMS file in jNeuroML.

    The network file against the NeuroML 2 schema (libNeuroML's validator, which pyNeuroML's uses) and the LEMS file in jNeuroML's
    LEMS validator (every include, component, type and path resolved). `jnml -validate` on the network alone also asks for every
    cell component in NeuroML files: ours are LEMS components, as c302's W2D.
    """
    from neuroml.utils import validate_neuroml2
    from pyneuroml.pynml import validate_neuroml2_lems_file

    name = network_id(compiled)
    with contextlib.redirect_stdout(io.StringIO()):  # "It's valid!"
        validate_neuroml2(str(directory / f"{name}.net.nml"))  # raises where it does not validate
        valid = validate_neuroml2_lems_file(str(directory / f"LEMS_{name}.xml"), max_memory="2G")
    if not valid:
        raise RuntimeError(f"{directory / f'LEMS_{name}.xml'} does not validate in jNeuroML")


def lems_traces(compiled: Compiled, directory: Path, steps: int) -> dict[str, np.ndarray]:
    """What jNeuroML recorded at the end of every control step (the last LEMS step of its last phase).

    The other rows are skipped unparsed (a connectome's file holds every LEMS step: tens of millions of numbers).

    Args:
        compiled: The compiled circuit that was exported.
        directory: The export's directory, where jNeuroML wrote `{name}.units.dat`.
        steps: The control steps simulated.

    Returns:
        Each trace by its column name (`neuroml.quantities`): its value at the end of every control step.

    Examples:
        >>> import pathlib, tempfile
        >>> import numpy as np
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange import parity
        >>> from ncap_graph.interchange.neuroml import population_ids, quantities
        >>> compiled = ng.compile_circuit("swimmer_cpg", joints=2)
        >>> recording, x0 = parity.episode(compiled, 3)
        >>> ours = parity.module_traces(compiled, x0)
        >>> columns = [name for name, _ in quantities(compiled, population_ids(compiled))]
        >>> rows = np.repeat(np.column_stack([ours[name] for name in columns]), 32, axis=0)  # 32 LEMS steps a control step
        >>> rows[:, columns.index("hco_d:v")] += 1e-7  # a stand-in for jNeuroML's file, one trace off by 1e-7
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     np.savetxt(pathlib.Path(tmp) / "swimmer_cpg.units.dat", np.column_stack([np.arange(96.0), rows]))
        ...     traces = parity.lems_traces(compiled, pathlib.Path(tmp), 3)
        >>> len(traces), np.array_equal(traces["torque[1]"], ours["torque[1]"])
        (24, True)
    """
    schedule = schedule_of(compiled)
    stride = schedule.phases * TICKS
    wanted = {(t + 1) * stride - 1 for t in range(steps)}
    with open(directory / f"{network_id(compiled)}.units.dat") as lines:
        rows = [line.split() for k, line in enumerate(lines) if k in wanted]
    data = np.array(rows, dtype=float)
    columns = quantities(compiled, population_ids(compiled))
    return {name: data[:, 1 + k] for k, (name, _) in enumerate(columns)}


def compare(compiled: Compiled, directory: Path, x0: np.ndarray, jnml_seconds: float) -> Parity:
    """The module's traces against jNeuroML's for the inputs `x0`, and the worst trace's difference.

    Args:
        compiled: The compiled circuit that was exported.
        directory: The export's directory, where jNeuroML wrote its output file.
        x0: The input layer per control step that the recording replayed (`episode`'s).
        jnml_seconds: How long jNeuroML took (reported, not measured here).

    Returns:
        The largest difference, its trace, and the run's steps, LEMS dt and time.

    Examples:
        >>> import pathlib, tempfile
        >>> import numpy as np
        >>> import ncap_graph as ng
        >>> from ncap_graph.interchange import parity
        >>> from ncap_graph.interchange.neuroml import population_ids, quantities
        >>> compiled = ng.compile_circuit("swimmer_cpg", joints=2)
        >>> recording, x0 = parity.episode(compiled, 3)
        >>> ours = parity.module_traces(compiled, x0)
        >>> columns = [name for name, _ in quantities(compiled, population_ids(compiled))]
        >>> rows = np.repeat(np.column_stack([ours[name] for name in columns]), 32, axis=0)  # 32 LEMS steps a control step
        >>> rows[:, columns.index("hco_d:v")] += 1e-7  # a stand-in for jNeuroML's file, one trace off by 1e-7
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     np.savetxt(pathlib.Path(tmp) / "swimmer_cpg.units.dat", np.column_stack([np.arange(96.0), rows]))
        ...     result = parity.compare(compiled, pathlib.Path(tmp), x0, jnml_seconds=0.0)
        >>> result.worst, round(result.max_abs_difference, 12), result.steps, result.lems_dt
        ('hco_d:v', 1e-07, 3, 0.0009375)
    """
    ours, theirs = module_traces(compiled, x0), lems_traces(compiled, directory, len(x0))
    gaps = {name: float(np.max(np.abs(ours[name] - theirs[name]))) for name in ours}
    worst = max(gaps, key=gaps.get)
    return Parity(gaps[worst], worst, len(x0), schedule_of(compiled).tick, jnml_seconds)
