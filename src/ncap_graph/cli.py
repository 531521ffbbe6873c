"""`ncap-compile` and `ncap-draw`: shells over the library that parse arguments, call one function, report errors cleanly.

`ncap-import` is `import_cli`.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from .compiler.artifact import load_artifact, save_artifact
from .compiler.pipeline import Compiled, compile_circuit
from .compiler.summary import summary
from .data.export import graph_to_dot, graph_to_graphml, graph_to_json
from .language.errors import CircuitError
from .plumbing import Location, atomic_write_bytes, run_cli

if TYPE_CHECKING:
    from .draw.diagram import Diagram


__all__ = ["DEFAULT_JOINTS", "DeprecatedFlag", "compile_main", "draw_main", "parse_constants"]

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
