"""Command-line shells over the library: parse arguments, call one function, report errors cleanly."""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .compiler.artifact import load_artifact, save_artifact
from .compiler.pipeline import Compiled, compile_circuit
from .compiler.summary import summary
from .data.export import graph_to_dot, graph_to_graphml, graph_to_json
from .data.sharing import AUTO_MAX_PARAMETERS, RULES
from .language.errors import CircuitError
from .plumbing import Location, atomic_write_bytes, run_cli

if TYPE_CHECKING:
    from .draw.diagram import Diagram


__all__ = ["DEFAULT_JOINTS", "DeprecatedFlag", "compile_main", "draw_main", "import_main", "parse_constants"]

DEFAULT_JOINTS = 5  # the dm_control swimmer's 6 links


def _circuit_parser(prog: str, description: str, sources: str = " or a .ncap artifact") -> argparse.ArgumentParser:
    """The circuit argument and the compile options that ncap-compile and ncap-draw share."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("circuit", help=f"connectome YAML (e.g. connectomes/swimmer.yaml), a shipped circuit's name "
                                        f"(e.g. swimmer_fast){sources}")
    parser.add_argument("--links", type=int, help=f"the body's links, as ncap-train's (joints = links - 1); "
                        f"default {DEFAULT_JOINTS + 1}")
    parser.add_argument("--joints", type=int, help=argparse.SUPPRESS)  # deprecated: --links
    parser.add_argument("--turn-joints", type=int, help="head joints taking turn commands (constant turn_joints)")
    parser.add_argument(
        "--modules", default="", help="modules to switch on, comma-separated (e.g. speed,turn; -name switches one off)"
    )
    parser.add_argument("--no-weight-sharing", action="store_true", help="one parameter per synapse instance")
    parser.add_argument("--unsigned", action="store_true", help="drop sign constraints (every group unsigned)")
    parser.add_argument("--init", choices=("constant", "uniform"), default="constant", help="initial weights (default constant)")
    parser.add_argument("--seed", type=int, default=0, help="seed for random initialisations")
    parser.add_argument("--constant", action="append", default=[], metavar="NAME=INT",
                        help="override a circuit constant, e.g. oscillator_period=40 (as ncap-train's)")
    parser.add_argument("--set", action="append", default=[], help=argparse.SUPPRESS)  # deprecated: --constant
    parser.add_argument("--execution", choices=("auto", "dense", "sparse"), default="auto",
                        help="layers as masked dense or CSR matrices (default auto: CSR for large, sparse layers)")
    return parser


def _compile_parser() -> argparse.ArgumentParser:
    parser = _circuit_parser("ncap-compile", "Validate a connectome YAML, compile it into a torch network, print its summary.",
                             ", a .ncap artifact or a run directory (its trained model.ncap)")
    parser.add_argument("-o", "--output", help="write the compiled artifact (.ncap); with --format neuroml, the directory")
    parser.add_argument(
        "--format",
        choices=("table", "json", "dot", "graphml", "neuroml"),
        default="table",
        help="print the summary table (default) or the instanced graph as JSON, DOT or GraphML (Cytoscape, Gephi); "
        "neuroml: write a NeuroML 2 network and its LEMS simulation into the directory -o (docs/interchange.md)",
    )
    parser.add_argument("--steps", type=int, default=1000,
                        help="--format neuroml: control steps of the recorded episode its inputs replay (default 1000)")
    return parser


def parse_constants(items: Sequence[str], flag: str) -> dict[str, int]:
    """Circuit constants from command-line `NAME=INT` items (the option `flag`, for its error).

    Args:
        items: The items, as the option gave them.
        flag: The option's name, for the error (`--constant`).

    Returns:
        The values by name (a name given twice: the last).

    Raises:
        ValueError: An item is not NAME=INTEGER.

    Examples:
        >>> from ncap_graph.cli import parse_constants
        >>> parse_constants(["oscillator_period=40", "turn_joints=2"], "--constant")
        {'oscillator_period': 40, 'turn_joints': 2}
        >>> parse_constants(["oscillator_period"], "--constant")
        Traceback (most recent call last):
        ...
        ValueError: --constant expects NAME=INTEGER, got 'oscillator_period'
    """
    constants = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip() or not value.strip().lstrip("-").isdigit():
            raise ValueError(f"{flag} expects NAME=INTEGER, got {item!r}")
        constants[name.strip()] = int(value)
    return constants


def _compile_from(args: argparse.Namespace) -> Compiled:
    """The circuit a compile-style command line describes: a YAML compiled with its options, or an artifact."""
    if str(args.circuit).endswith(".ncap"):
        return load_artifact(args.circuit)
    joints = _joints(args)
    if args.set:
        warnings.warn(DeprecatedFlag("--set is deprecated here: use --constant NAME=INT, as ncap-train does (whose "
                                     "--set is an algorithm setting)"), stacklevel=2)
    constants = parse_constants([*args.constant, *args.set], "--constant")
    compiled = compile_circuit(
        args.circuit,
        joints=DEFAULT_JOINTS if joints is None else joints,
        turn_joints=args.turn_joints,
        modules=[m.strip() for m in args.modules.split(",") if m.strip()],
        weight_sharing=not args.no_weight_sharing,
        sign_constraints=not args.unsigned,
        init=args.init,
        seed=args.seed,
        constants=constants,
        execution=args.execution,
    )
    if joints is not None:
        check_joints(compiled, joints + 1)
    return compiled


class DeprecatedFlag(UserWarning):
    """A command-line spelling kept working for now: the message names the one to use.

    The commands print it as a `warning:` line; `warnings.simplefilter("error", DeprecatedFlag)` makes it an error.

    Examples:
        >>> import contextlib, io, warnings
        >>> from ncap_graph.cli import DeprecatedFlag, compile_main
        >>> with warnings.catch_warnings(record=True) as caught, contextlib.redirect_stdout(io.StringIO()):
        ...     warnings.simplefilter("always", DeprecatedFlag)
        ...     status = compile_main(["swimmer", "--joints", "5"])
        >>> print(status, caught[0].message)
        0 --joints is deprecated: use --links, as ncap-train does (a body of N links has N - 1 joints: --joints 5 is --links 6)
    """


def _joints(args: argparse.Namespace) -> int | None:
    """The body's joints from --links (or the deprecated --joints, saying so); None where neither is given."""
    if args.joints is not None:
        if args.links is not None:
            raise ValueError("give the body once: --links (--joints is its deprecated spelling)")
        warnings.warn(DeprecatedFlag(f"--joints is deprecated: use --links, as ncap-train does (a body of N links has "
                                     f"N - 1 joints: --joints {args.joints} is --links {args.joints + 1})"), stacklevel=3)
        return args.joints
    if args.links is not None and args.links < 2:
        raise ValueError(f"--links: a body has at least 2 links (1 joint), got {args.links}")
    return None if args.links is None else args.links - 1


def check_joints(compiled: Compiled, links: int) -> None:
    """A body asked for (`--links`) must be read by the compiled circuit.

    One that reads no joint angles would compile for 0 joints without a word, its body's joints coming from nowhere.
    """
    if compiled.module.n_joints:
        return
    circuit = compiled.circuit
    if not any(n.per_joint for n in circuit.neurons):
        message = f"--links {links}: the circuit has no per-joint neuron class, so it has no joints"
        hint = "leave out --links, or declare classes with per: joint and a joint-angle input"
    elif any(n.source is not None and n.source.kind == "joint_angle" for n in circuit.neurons):
        message = f"--links {links}: every joint-angle input of the circuit is switched off with these modules"
        hint = "switch on the module of an input with source: joint_angle"
    else:
        message = f"--links {links}: the circuit has no joint-angle input, so its joints come from nowhere"
        hint = "add an input with source: joint_angle, per: joint"
    raise CircuitError(Location(circuit.file), message, hint)


def compile_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-compile`: compile a circuit and print a summary or an export (or write a .ncap artifact); exit status.

    The command's body: `ncap-compile` runs it under `run_cli`, which turns its errors into one message and exit 2.

    Args:
        argv: The command-line arguments (`ncap-compile --help` lists them); None: the process's own.

    Returns:
        The exit status, 0.

    Raises:
        CircuitError: The circuit is invalid or does not compile with these options.
        ValueError: An option is invalid.

    Examples:
        >>> import contextlib, io
        >>> from ncap_graph.cli import compile_main
        >>> out = io.StringIO()
        >>> with contextlib.redirect_stdout(out):
        ...     status = compile_main(["swimmer", "--links", "6", "--modules", "speed"])
        >>> status
        0
        >>> for line in out.getvalue().splitlines():
        ...     if line.startswith(("learnable", "MLP")):
        ...         print(line)
        learnable parameters  5
        MLP embedding  8 -> 13 -> 10 -> 10 -> 5  (3 hidden layers; 422 dense weights and biases hold the circuit's 63 synapses)
    """
    args = _compile_parser().parse_args(argv)
    if args.format == "neuroml" and not args.output:
        raise ValueError("--format neuroml writes a directory: give it with -o DIR")
    if args.steps < 1:
        raise ValueError(f"--steps: expected a positive number of control steps, got {args.steps}")
    if Path(args.circuit).is_dir():  # a run directory: its trained circuit
        args.circuit = str(Path(args.circuit) / "model.ncap")
    compiled = _compile_from(args)
    if args.format == "neuroml":
        return _export_neuroml(compiled, args.output, args.steps)
    exports = {"json": graph_to_json, "dot": graph_to_dot, "graphml": graph_to_graphml}
    text = summary(compiled) if args.format == "table" else exports[args.format](compiled.graph)
    sys.stdout.write(text)
    if args.output:
        path = save_artifact(compiled, args.output)
        print(f"wrote {path}", file=sys.stderr)
    return 0


def _export_neuroml(compiled: Compiled, output: str, steps: int) -> int:
    from .interchange.neuroml import export_neuroml
    from .interchange.parity import episode

    recording, _ = episode(compiled, steps)
    files = export_neuroml(compiled, recording, output)
    print(f"wrote {output}: {', '.join(f.name for f in files)}", file=sys.stderr)
    return 0


def ncap_compile() -> None:
    """The `ncap-compile` command."""
    sys.exit(run_cli(compile_main))


def draw_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-draw`: draw a circuit, its MLP embedding, or its classes and adjacency; exit status.

    The command's body: `ncap-draw` runs it under `run_cli`, which turns its errors into one message and exit 2.

    Args:
        argv: The command-line arguments (`ncap-draw --help` lists them); None: the process's own.

    Returns:
        The exit status, 0.

    Raises:
        CircuitError: The circuit is invalid or does not compile with these options.
        ValueError: An option is invalid, or the format cannot be written by the backend.

    Examples:
        >>> import contextlib, sys, tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.cli import draw_main
        >>> with tempfile.TemporaryDirectory() as folder, contextlib.redirect_stderr(sys.stdout):
        ...     status = draw_main(["swimmer", "-o", f"{folder}/swimmer.dot"])
        ...     print(Path(folder, "swimmer.dot").read_text().splitlines()[0])
        wrote .../swimmer.dot
        digraph swimmer {
    """
    from .draw.render import FORMATS, check_format, render

    parser = _circuit_parser(
        "ncap-draw",
        "Draw a circuit (YAML, .ncap artifact or run directory), the MLP of its embedding, or the circuit inside it.",
        ", a .ncap artifact or a run directory (its trained model.ncap)",
    )
    parser.add_argument("-o", "--output", default="circuit.svg", help="output file: .svg, .png, .pdf or .dot (graphviz only)")
    parser.add_argument("--weights", help="label edges with trained values from a .ncap artifact or a run directory")
    picture = parser.add_mutually_exclusive_group()
    picture.add_argument("--mlp", action="store_true", help="the fully connected MLP of the circuit's embedding sizes")
    picture.add_argument("--embedded", action="store_true", help="the circuit's mask inside that MLP")
    picture.add_argument("--adjacency", action="store_true",
                         help="the unit-by-unit adjacency matrix sorted by class, chemical and electrical (matplotlib)")
    parser.add_argument("--level", choices=("cell", "class"), default="cell",
                        help="cell: a node per neuron instance (default); class: a node per class, edges summing the "
                        "synapse counts (graphviz)")
    parser.add_argument(
        "--backend", choices=tuple(FORMATS), default="graphviz", help="graphviz (falls back to matplotlib where not installed)"
    )
    args = parser.parse_args(argv)
    fmt = Path(args.output).suffix.lstrip(".") or "svg"
    if args.level == "class" and (args.mlp or args.embedded or args.adjacency):
        raise ValueError("--level class draws the circuit; --mlp, --embedded and --adjacency draw other pictures")
    if args.level == "class" and args.backend == "matplotlib":
        raise ValueError("--level class is laid out by graphviz; --backend matplotlib draws the per-cell drawing")
    try:
        check_format(fmt, "matplotlib" if args.adjacency else args.backend)
    except ValueError as exc:
        raise ValueError(f"cannot write '{args.output}': {exc}") from None
    if args.weights and (args.mlp or args.embedded or args.adjacency or args.level == "class"):
        raise ValueError("--weights labels the circuit drawing; --mlp, --embedded, --adjacency and --level class draw "
                         "the structure only")
    if Path(args.circuit).is_dir():
        args.circuit = str(Path(args.circuit) / "model.ncap")
    compiled = _compile_from(args)
    if args.adjacency:
        from .draw.connectome import adjacency_bytes  # matplotlib's figures: imported only for the pictures that need them

        data = adjacency_bytes(compiled.graph, fmt)
    elif args.level == "class":
        from .draw.connectome import class_circuit, render_classes

        data = render_classes(class_circuit(compiled.graph), fmt)
    else:
        data = render(_picture(args, compiled), fmt, args.backend)
    atomic_write_bytes(Path(args.output), data)
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


def _picture(args: argparse.Namespace, compiled: Compiled) -> Diagram:
    """The per-cell drawings' diagram: the circuit, its MLP or the circuit inside that MLP."""
    from .draw.diagram import circuit_diagram
    from .draw.mlp import embedded_diagram, mlp_diagram

    if args.mlp:
        return mlp_diagram(compiled)
    if args.embedded:
        return embedded_diagram(compiled)
    return circuit_diagram(compiled.graph, _drawn_weights(args, compiled))


def _drawn_weights(args: argparse.Namespace, compiled: Compiled) -> dict[str, float] | None:
    """The values a circuit drawing labels its edges with: from --weights, else an artifact's own, else none."""
    if not args.weights:
        return compiled.module.named_weights() if str(args.circuit).endswith(".ncap") else None
    source = Path(args.weights)
    trained = load_artifact(source / "model.ncap" if source.is_dir() else source).module.named_weights()
    missing = sorted(set(compiled.module.parameter_names) - set(trained))
    if missing:
        raise ValueError(f"{source} has no value for {', '.join(missing)}; it was trained with other compile options")
    return trained


def ncap_draw() -> None:
    """The `ncap-draw` command."""
    sys.exit(run_cli(draw_main))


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
        >>> from ncap_graph.cli import import_main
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
