"""Command-line shells over the library: parse arguments, call one function, report errors cleanly."""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path

from .artifact import atomic_write_bytes, load_artifact, save_artifact
from .compiler import Compiled, compile_circuit
from .errors import CircuitError
from .export import graph_to_dot, graph_to_graphml, graph_to_json
from .summary import summary


def run_cli(
    main: Callable[[Sequence[str] | None], int],
    argv: Sequence[str] | None = None,
    failures: tuple[type[Exception], ...] = (),
) -> int:
    """Run a CLI body: located errors, bad options and files that cannot be read or written print one message and
    exit 2, never a traceback; `failures` (e.g. a training run that diverged) print one message and exit 1."""

    def show(message, category, filename, lineno, file=None, line=None):  # noqa: ARG001 (warnings API)
        print(f"warning: {message}", file=sys.stderr)

    with warnings.catch_warnings():
        warnings.showwarning = show
        try:
            return main(argv)
        except CircuitError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        except (ValueError, KeyError, OSError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        except failures as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            print("interrupted", file=sys.stderr)
            return 130


def _circuit_parser(prog: str, description: str, sources: str = "or a .ncap artifact") -> argparse.ArgumentParser:
    """The circuit argument and the compile options that ncap-compile and ncap-draw share."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("circuit", help=f"connectome YAML (e.g. connectomes/swimmer.yaml) {sources}")
    parser.add_argument("--joints", type=int, default=5, help="body joints (links - 1); default 5")
    parser.add_argument("--turn-joints", type=int, help="head joints taking turn commands (constant turn_joints)")
    parser.add_argument(
        "--modules", default="", help="modules to switch on, comma-separated (e.g. speed,turn; -name switches one off)"
    )
    parser.add_argument("--no-weight-sharing", action="store_true", help="one parameter per synapse instance")
    parser.add_argument("--unsigned", action="store_true", help="drop sign constraints (every group unsigned)")
    parser.add_argument("--init", choices=("constant", "uniform"), default="constant", help="initial weights (default constant)")
    parser.add_argument("--seed", type=int, default=0, help="seed for random initialisations")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=INT", help="override a circuit constant")
    parser.add_argument("--execution", choices=("auto", "dense", "sparse"), default="auto",
                        help="layers as masked dense or CSR matrices (default auto: CSR for large, sparse layers)")
    return parser


def _compile_parser() -> argparse.ArgumentParser:
    parser = _circuit_parser("ncap-compile", "Validate a connectome YAML, compile it into a torch network, print its summary.")
    parser.add_argument("-o", "--output", help="write the compiled artifact (.ncap)")
    parser.add_argument(
        "--format",
        choices=("table", "json", "dot", "graphml"),
        default="table",
        help="print the summary table (default) or the instanced graph as JSON, DOT or GraphML (Cytoscape, Gephi)",
    )
    return parser


def _compile_from(args: argparse.Namespace) -> Compiled:
    """The circuit a compile-style command line describes: a YAML compiled with its options, or an artifact."""
    if str(args.circuit).endswith(".ncap"):
        return load_artifact(args.circuit)
    constants = {}
    for item in args.set:
        name, sep, value = item.partition("=")
        if not sep or not value.strip().lstrip("-").isdigit():
            raise ValueError(f"--set expects NAME=INTEGER, got {item!r}")
        constants[name.strip()] = int(value)
    return compile_circuit(
        args.circuit,
        joints=args.joints,
        turn_joints=args.turn_joints,
        modules=[m.strip() for m in args.modules.split(",") if m.strip()],
        weight_sharing=not args.no_weight_sharing,
        sign_constraints=not args.unsigned,
        init=args.init,
        seed=args.seed,
        constants=constants,
        execution=args.execution,
    )


def compile_main(argv: Sequence[str] | None = None) -> int:
    args = _compile_parser().parse_args(argv)
    compiled = _compile_from(args)
    exports = {"json": graph_to_json, "dot": graph_to_dot, "graphml": graph_to_graphml}
    text = summary(compiled) if args.format == "table" else exports[args.format](compiled.graph)
    sys.stdout.write(text)
    if args.output:
        path = save_artifact(compiled, args.output)
        print(f"wrote {path}", file=sys.stderr)
    return 0


def ncap_compile() -> None:
    sys.exit(run_cli(compile_main))


def draw_main(argv: Sequence[str] | None = None) -> int:
    from .draw import FORMATS, check_format, circuit_diagram, render
    from .draw_mlp import embedded_diagram, mlp_diagram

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
    parser.add_argument(
        "--backend", choices=tuple(FORMATS), default="graphviz", help="graphviz (falls back to matplotlib where not installed)"
    )
    args = parser.parse_args(argv)
    fmt = Path(args.output).suffix.lstrip(".") or "svg"
    try:
        check_format(fmt, args.backend)
    except ValueError as exc:
        raise ValueError(f"cannot write '{args.output}': {exc}") from None
    if args.weights and (args.mlp or args.embedded):
        raise ValueError("--weights labels the circuit drawing; --mlp and --embedded draw the embedding's structure only")
    if Path(args.circuit).is_dir():
        args.circuit = str(Path(args.circuit) / "model.ncap")
    compiled = _compile_from(args)
    if args.mlp:
        diagram = mlp_diagram(compiled)
    elif args.embedded:
        diagram = embedded_diagram(compiled)
    else:
        diagram = circuit_diagram(compiled.graph, _drawn_weights(args, compiled))
    atomic_write_bytes(Path(args.output), render(diagram, fmt, args.backend))
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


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
    sys.exit(run_cli(draw_main))
