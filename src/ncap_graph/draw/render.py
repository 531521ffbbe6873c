"""A diagram as a file's bytes, by either backend: graphviz where its binary is installed, matplotlib otherwise."""

from __future__ import annotations

import dataclasses
import shutil
import warnings

import graphviz

from .diagram import Diagram
from .graphviz_backend import ENGINE, palette_png, to_graphviz

__all__ = ["FORMATS", "check_format", "render"]

FORMATS = {"graphviz": ("svg", "png", "pdf", "dot"), "matplotlib": ("svg", "png", "pdf")}


def render(diagram: Diagram, fmt: str, backend: str = "graphviz") -> bytes:
    r"""The diagram as a file's bytes.

    Where graphviz's binary is missing, graphviz falls back to matplotlib with a warning (a .dot file needs no binary);
    a PNG is written with a 256-colour palette (about 4x smaller, no visible change).

    Args:
        diagram: What to draw (`circuit_diagram`, `mlp_diagram`).
        fmt: 'svg', 'png', 'pdf' or (graphviz only) 'dot'.
        backend: 'graphviz' or 'matplotlib'.

    Returns:
        The file's bytes.

    Raises:
        ValueError: The backend is unknown or cannot write `fmt`.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.draw.diagram import circuit_diagram
        >>> from ncap_graph.draw.render import render
        >>> diagram = circuit_diagram(ng.compile_circuit("swimmer", joints=1).graph)
        >>> render(diagram, "dot")[:15], render(diagram, "png")[:8]
        (b'digraph swimmer', b'\x89PNG\r\n\x1a\n')
        >>> render(diagram, "jpg")
        Traceback (most recent call last):
        ...
        ValueError: graphviz writes .svg, .png, .pdf or .dot, not '.jpg'
    """
    check_format(fmt, backend)
    if backend == "graphviz" and fmt != "dot" and shutil.which(ENGINE) is None:
        warnings.warn(
            f"graphviz's '{ENGINE}' program is not installed (apt-get install graphviz): drawing with matplotlib instead",
            stacklevel=2,
        )
        backend = "matplotlib"
    if backend == "graphviz":
        dot = to_graphviz(diagram)
        try:
            data = dot.source.encode() if fmt == "dot" else dot.pipe(format=fmt, quiet=True)  # quiet: layout notes read as errors
        except graphviz.CalledProcessError as exc:
            if diagram.curved:  # neato's spline router crashes on some layouts (cycles between stacked nodes)
                return render(dataclasses.replace(diagram, curved=False), fmt, backend)
            warnings.warn(f"graphviz's '{ENGINE}' failed ({exc.returncode}): drawing with matplotlib instead", stacklevel=2)
            return render(diagram, fmt, "matplotlib")
    else:
        from .matplotlib_backend import figure_bytes  # matplotlib loads only when it draws

        data = figure_bytes(diagram, fmt)
    return palette_png(data) if fmt == "png" else data


def check_format(fmt: str, backend: str) -> None:
    """Raise ValueError unless `backend` exists and writes `fmt` (a suffix without its dot): before drawing, not after.

    Args:
        fmt: The file's format: its suffix without the dot ('svg', 'png', 'pdf', 'dot').
        backend: 'graphviz' or 'matplotlib' (see `FORMATS`).

    Raises:
        ValueError: The backend is unknown or cannot write `fmt`.

    Examples:
        >>> from ncap_graph.draw.render import check_format
        >>> check_format("dot", "graphviz")
        >>> check_format("dot", "matplotlib")
        Traceback (most recent call last):
        ...
        ValueError: matplotlib writes .svg, .png or .pdf, not '.dot'
    """
    if backend not in FORMATS:
        raise ValueError(f"unknown backend '{backend}': expected {' or '.join(FORMATS)}")
    if fmt not in FORMATS[backend]:
        dotted = [f".{f}" for f in FORMATS[backend]]
        raise ValueError(f"{backend} writes {', '.join(dotted[:-1])} or {dotted[-1]}, not '.{fmt}'")
