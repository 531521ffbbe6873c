"""`ncap-import`: published wiring (a cect dataset, an edge-list CSV, a NeuroML network) to a circuit file.

A thin shell over `ncap_graph.data.importer`: the options as `ImportOptions`, each bad value a located error,
the file written whole or not at all.
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .data.sharing import AUTO_MAX_PARAMETERS, RULES
from .plumbing import atomic_write_bytes, run_cli

__all__ = ["import_main"]


def _pairs(option: str, items: Sequence[str], split: str = "=", key: Callable[[str], Any] = str.strip) -> dict[Any, str]:
    """KEY=VALUE items as a mapping, each key read by `key`; a key given twice is an error, since the last would silently win."""
    out: dict[Any, str] = {}
    for item in items:
        text, sep, value = item.partition(split)
        if not sep or not text.strip() or not value.strip():
            raise ValueError(f"{option} expects KEY{split}VALUE, got {item!r}")
        name = key(text)
        if name in out:
            shown = ":".join(name) if isinstance(name, tuple) else name
            raise ValueError(f"{option}: {shown} is given twice ({out[name]!r}, then {value.strip()!r})")
        out[name] = value.strip()
    return out


def _class_pair(text: str) -> tuple[str, str]:
    """A --pair-sign key, PRE:POST, spaces around either name dropped."""
    pre, sep, post = (x.strip() for x in text.partition(":"))
    if not (pre and sep and post):
        raise ValueError(f"--pair-sign expects PRE:POST=SIGN, got {text.strip()!r}")
    return pre, post


def _list(text: str) -> list[str]:
    return [x.strip() for x in text.split(",") if x.strip()]


def _command(prog: str, argv: Sequence[str] | None, output: Path) -> str:
    """The command line, its output named by file name alone (the file's header records it)."""
    args = list(sys.argv[1:] if argv is None else argv)
    kept = [a for k, a in enumerate(args) if a not in ("-o", "--output") and (k == 0 or args[k - 1] not in ("-o", "--output"))
            and not a.startswith("--output=")]
    return shlex.join([prog, *kept, "-o", output.name])


def import_main(argv: Sequence[str] | None = None) -> int:
    r"""`ncap-import`: write a circuit file from published wiring; exit status.

    The command's body: `ncap-import` runs it under `run_cli`, which turns its errors into one message and exit 2. What it
    writes is checked to load first.

    Args:
        argv: The command-line arguments (`ncap-import --help` lists them); None: the process's own.

    Returns:
        The exit status, 0.

    Raises:
        CircuitError: The wiring cannot be read, or makes no circuit for the body (no muscles, say).
        ValueError: An option is invalid, or the output cannot be written.

    Examples:
        >>> import contextlib, sys, tempfile
        >>> from pathlib import Path
        >>> import ncap_graph as ng
        >>> from ncap_graph.import_cli import import_main
        >>> edges = "pre,post,kind,count,sign\nDB1,MDL07,chemical,3,excitatory\nVB1,MVL07,chemical,2,excitatory\n"
        >>> with tempfile.TemporaryDirectory() as folder, contextlib.redirect_stderr(sys.stdout):
        ...     _ = Path(folder, "wiring.csv").write_text(edges)
        ...     status = import_main([f"{folder}/wiring.csv", "-o", f"{folder}/tiny.yaml"])
        ...     circuit = ng.load_circuit(f"{folder}/tiny.yaml")
        wrote .../tiny.yaml
        >>> status, [n.name for n in circuit.neurons]
        (0, ['q', 'osc_d', 'osc_v', 'q_d', 'q_v', 'DB', 'VB', 'MD', 'MV', 'torque'])
    """
    from .data.datasets import load_connectome
    from .data.importer import imported
    from .language.loader import load_circuit_data

    args = _import_parser().parse_args(argv)
    output = _output_file(args.output)
    options = _import_options(args, argv, output)
    data, text = imported(load_connectome(args.source), options)
    load_circuit_data(data, str(output))  # what is written compiles (the data, as its text reads back)
    try:
        atomic_write_bytes(output, text.encode("utf-8"))
    except OSError as exc:  # else the message names the temporary file
        raise ValueError(f"-o: cannot write {output}: {exc.strerror}") from None
    print(f"wrote {output}", file=sys.stderr)
    return 0


def _output_file(name: str) -> Path:
    """The -o path, checked before any work: a directory, or a file where a folder should be, cannot be written."""
    output = Path(name)
    if output.is_dir():
        raise ValueError(f"-o: {output} is a directory (name the circuit YAML to write, e.g. {output / 'circuit.yaml'})")
    folder = next((p for p in output.parents if p.exists()), None)
    if folder is not None and not folder.is_dir():
        raise ValueError(f"-o: cannot write {output}: {folder} is a file, not a directory")
    return output


def _import_parser() -> argparse.ArgumentParser:
    from .data.body import MOTOR_CIRCUIT
    from .data.datasets import DATASETS
    from .data.options import DEFAULT_SIGNS, TABLE_ABOVE

    parser = argparse.ArgumentParser(
        prog="ncap-import", description="Import published wiring (a cect dataset, an edge-list CSV or a NeuroML 2 "
        "network) as a circuit YAML for the swimmer body.",
        epilog="datasets: " + "; ".join(f"{k} ({v.doc})" for k, v in DATASETS.items() if not v.hidden))
    parser.add_argument("source", help="a dataset name, a cect-style .json file, a .csv edge list "
                        "(columns pre, post, kind, count[, transmitter | sign]), or a NeuroML 2 network of graded cells "
                        "(.nml, as c302 writes)")
    parser.add_argument("-o", "--output", required=True, help="the circuit YAML to write")
    parser.add_argument("--name", help="the circuit's name (default: the output file's stem)")
    parser.add_argument("--cells", help="cells or classes to import, comma-separated glob patterns (default: the "
                        f"ventral-cord motor circuit, {','.join(MOTOR_CIRCUIT)}, where its motor neurons drive the "
                        "muscles; else every cell); body-wall muscles are added for the body")
    parser.add_argument("--exclude", default="", help="cells or classes to leave out, comma-separated glob patterns")
    parser.add_argument("--dorsal-muscles", default="", metavar="PATTERNS",
                        help="cells that are the body's dorsal muscles, comma-separated glob patterns, for wiring "
                        "without C. elegans muscle names (MDL/MDR); each at the number its name ends in")
    parser.add_argument("--ventral-muscles", default="", metavar="PATTERNS",
                        help="the same for the ventral muscles (MVL/MVR)")
    parser.add_argument("--class-rule", action="append", default=[], metavar="REGEX",
                        help="a rule from cell names to classes, tried before the defaults: a regular expression with a "
                        "(?P<class>...) group and, for cells repeating along the body, an (?P<index>...) group")
    _sharing_arguments(parser)
    parser.add_argument("--sign", action="append", default=[], metavar="TRANSMITTER=SIGN",
                        help="the sign of a transmitter (defaults: " + ", ".join(f"{k}={v}" for k, v in DEFAULT_SIGNS.items())
                        + ")")
    parser.add_argument("--pair-sign", action="append", default=[], metavar="PRE:POST=SIGN",
                        help="the sign of one class pair's synapses, overriding the transmitter's")
    parser.add_argument("--learn-signs", action="store_true", help="every chemical group unsigned: signs learnt, not from data")
    parser.add_argument("--no-gap-junctions", action="store_true", help="leave out the electrical synapses")
    parser.add_argument("--muscles", choices=("joint", "cell"), default="joint",
                        help="joint: a motor neuron drives its own joint's muscles (default); cell: each synapse the "
                        "joint of its muscle")
    parser.add_argument("--synapses", choices=("auto", "list", "table"), default="auto",
                        help="how the synapses from data are written: list (a synapses entry per class pair), table (a "
                        "synapse_table row per contact, read ~10x faster) or auto (default: the table above "
                        f"{TABLE_ABOVE:,} contacts)")
    parser.add_argument("--drive", help="classes tonically active (rest 1), comma-separated (default: AVB if selected)")
    parser.add_argument("--proprioception",
                        help="per-joint classes sensing the previous joint's stretch, CLASS:SIDE comma-separated "
                        "(default: DB:dorsal,VB:ventral, NCAP's B-neurons, where selected; '' for none)")
    parser.add_argument("--no-oscillators", action="store_true", help="the head oscillators' module off by default")
    parser.add_argument("--tau", type=float, default=0.003,
                        help="time constant of every neuron class, s (default 0.003: a tenth of a control step)")
    parser.add_argument("--substeps", type=int, default=10,
                        help="integration substeps per 0.03 s control step (default 10: each neuron follows its "
                        "input within the step)")
    parser.add_argument("--learn-tau", action="store_true", help="a learnable time constant per class (starting at --tau)")
    parser.add_argument("--strength", type=float, default=0.1,
                        help="a typical synapse's initial weight between neurons, over the mean count (default 0.1: the "
                        "data's interneuronal wiring starts weak and learning sets its gains)")
    parser.add_argument("--gap-strength", type=float, default=0.01,
                        help="a typical gap junction's initial conductance, over the mean count (default 0.01)")
    parser.add_argument("--nmj-strength", type=float, default=3.0,
                        help="a typical neuromuscular synapse's initial weight, over the mean count (default 3)")
    return parser



def _sharing_arguments(parser: argparse.ArgumentParser) -> None:
    """ncap-import's sharing rule, folds and prior (see `data.sharing`)."""
    parser.add_argument("--sharing", choices=RULES, default="auto",
                        help="the gains a weight (count x scale) is made of. class: one per (pre class, post class, kind); "
                        "factorised: a presynaptic class's signed gain x a postsynaptic class's, one gap-junction gain; "
                        "transmitter: one per (presynaptic transmitter, post class); type: one per (pre cell type, "
                        "post cell type, sign), see --cell-types; fixed: +-1, only time constants "
                        f"learnable; auto (default): class up to {AUTO_MAX_PARAMETERS} parameters, else factorised")
    parser.add_argument("--fold", action="append", metavar="dv|NAME=A,B",
                        help="classes that share gains: dv (every dorsal/ventral pair, e.g. SMDD+SMDV, DA+VA; the default "
                        "with factorised sharing), or NAME=CLASS,CLASS; repeat for more; --fold none for no folds")
    parser.add_argument("--cell-types", metavar="FILE.csv",
                        help="the type rule's table, CSV with columns cell,type (default: Cook 2019's neuron types, "
                        "sensory, interneuron, motor, pharyngeal, unknown, as cect groups them)")
    parser.add_argument("--active", metavar="CLASSES",
                        help="classes whose gains start at +-1, comma-separated (default: the forward-locomotion circuit "
                        "AVB, DB, VB where selected, else every class); the others' start at --inactive-gain")
    parser.add_argument("--inactive-gain", type=float, default=0.25,
                        help="initial gain magnitude of synapses from classes not --active (default 0.25: a resting nerve ring)")

def _import_options(args: argparse.Namespace, argv: Sequence[str] | None, output: Path):
    """The import options the command line gives, checked."""
    from .data.classes import DEFAULT_RULES
    from .data.options import DEFAULT_SIGNS, ImportOptions
    from .data.sharing import CELL_TYPES

    signs = {**DEFAULT_SIGNS, **_pairs("--sign", args.sign)}
    pair_signs = _pairs("--pair-sign", args.pair_sign, key=_class_pair)
    for where, value in [*(("--sign", s) for s in signs.values()), *(("--pair-sign", s) for s in pair_signs.values())]:
        if value not in ("excitatory", "inhibitory", "unsigned"):
            raise ValueError(f"{where}: expected excitatory, inhibitory or unsigned, got {value!r}")
    proprioception = None if args.proprioception is None else _pairs("--proprioception", _list(args.proprioception),
                                                                      split=":")
    if any(side not in ("dorsal", "ventral") for side in (proprioception or {}).values()):
        raise ValueError(f"--proprioception: a side is dorsal or ventral, got {args.proprioception!r}")
    for flag in ("--tau", "--strength", "--gap-strength", "--nmj-strength", "--inactive-gain"):
        value = getattr(args, flag[2:].replace("-", "_"))
        if not 0 < value < math.inf:  # NaN fails too
            raise ValueError(f"{flag}: expected a finite positive number, got {value}")
    if args.substeps < 1:
        raise ValueError(f"--substeps: expected a whole number of at least 1, got {args.substeps}")
    folds = None if args.fold is None else [f for f in args.fold if f != "none"]
    return ImportOptions(
        cells=None if args.cells is None else _list(args.cells), exclude=_list(args.exclude),
        dorsal_muscles=_list(args.dorsal_muscles), ventral_muscles=_list(args.ventral_muscles),
        rules=(*args.class_rule, *DEFAULT_RULES),
        sharing=args.sharing, folds=folds, active=None if args.active is None else _list(args.active),
        inactive_gain=args.inactive_gain, cell_types=args.cell_types or CELL_TYPES, signs=signs, pair_signs=pair_signs,
        learn_signs=args.learn_signs,
        gap_junctions=not args.no_gap_junctions, drive=None if args.drive is None else _list(args.drive),
        proprioception=proprioception,
        oscillators=not args.no_oscillators, muscles=args.muscles, synapses=args.synapses, tau=args.tau,
        substeps=args.substeps,
        learn_tau=args.learn_tau, strength=args.strength,
        gap_strength=args.gap_strength, nmj_strength=args.nmj_strength,
        name=args.name or output.stem, command=_command("ncap-import", argv, output))


def ncap_import() -> None:
    """The `ncap-import` command."""
    sys.exit(run_cli(import_main))
