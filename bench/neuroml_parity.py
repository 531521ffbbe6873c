"""NeuroML 2 / LEMS parity at connectome scale: export, run in jNeuroML, compare every unit with the module.

For each circuit (a YAML compiled for 5 joints, a .ncap artifact or a run directory, whose learnt weights are
exported), the recorded episode of `ncap_graph.interchange.parity` (sine joint angles, the circuit's oscillators)
is replayed for `--steps` control steps; prints one JSON object per circuit: the largest absolute difference
between jNeuroML's trace and the float64 module's over every unit's output (and every leaky unit's v), where it
is, the LEMS time step and phases, and jNeuroML's wall time.

    python bench/neuroml_parity.py [CIRCUIT ...] [--steps 1000] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import torch

from ncap_graph.compiler.artifact import load_artifact
from ncap_graph.compiler.pipeline import Compiled, compile_circuit
from ncap_graph.interchange import parity
from ncap_graph.interchange.neuroml import TICKS, export_neuroml, network_id, schedule_of

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = [ROOT / "connectomes" / f"{name}.yaml" for name in ("swimmer_cpg", "celegans_motor", "celegans_cook2019")]


def load(source: Path) -> Compiled:
    if source.is_dir():
        source = source / "model.ncap"
    return load_artifact(source) if source.suffix == ".ncap" else compile_circuit(source, joints=5)


def measure(source: Path, steps: int, directory: Path) -> dict:
    compiled = load(source)
    start = time.perf_counter()
    recording, x0 = parity.episode(compiled, steps)
    export_neuroml(compiled, recording, directory)
    exported = time.perf_counter() - start
    parity.validate(directory, compiled)
    seconds = parity.run_jnml(directory / f"LEMS_{network_id(compiled)}.xml")
    result = parity.compare(compiled, directory, x0, seconds)
    instance, schedule = compiled.instance, schedule_of(compiled)
    return {"circuit": instance.circuit, "source": str(source), "trained": source.suffix == ".ncap" or source.is_dir(),
            "units": len(instance.neurons), "synapses": len(instance.synapses), "gap_junctions": len(instance.gap_junctions),
            "steps": steps, "max_abs_difference": result.max_abs_difference, "worst": result.worst,
            "lems_dt_s": result.lems_dt, "phases_per_step": schedule.phases,
            "lems_steps_per_control_step": schedule.phases * TICKS,
            "jnml_seconds": round(seconds, 1), "export_seconds": round(exported, 2)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("circuits", nargs="*", type=Path, default=DEFAULT)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--keep", type=Path, help="write the exports here (default: a temporary directory)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as scratch:
        for source in args.circuits:
            out = (args.keep or Path(scratch)) / source.stem
            print(json.dumps(measure(source, args.steps, out)), flush=True)


if __name__ == "__main__":
    main()
