"""The `.ncap` artifact: resolved circuit + compile options + learned state, loadable without code.

It is a `torch.save` of plain data (dicts, lists, strings, numbers and tensors) read back with
`torch.load(weights_only=True)`, so opening one never executes or unpickles arbitrary objects.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from ..language.errors import CircuitError
from ..language.loader import load_circuit_data
from ..plumbing import Location, atomic_torch_save
from .pipeline import Compiled, CompileOptions, compile_with_options

__all__ = ["FORMAT", "VERSION", "load_artifact", "save_artifact"]

FORMAT = "ncap-artifact"  # the payload's "format": what marks a file as an artifact
VERSION = 1  # the payload's "version": the one this code reads and writes


def save_artifact(compiled: Compiled, path: str | Path) -> Path:
    """Save a compiled circuit and its current weights as a `.ncap` artifact.

    The file is written atomically: a crash mid-write never leaves a half-written artifact behind.

    Args:
        compiled: The compiled circuit; its circuit, options and `theta` are stored.
        path: The file to write.

    Returns:
        The path written.

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> import ncap_graph as ng
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = ng.save_artifact(ng.compile_circuit("swimmer", joints=5), Path(folder) / "swimmer.ncap")
        ...     path.name, path.is_file()
        ('swimmer.ncap', True)
    """
    path = Path(path)
    payload: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "circuit": compiled.circuit.to_dict(),
        "source": compiled.circuit.file,
        "options": compiled.options.to_dict(),
        "parameter_names": list(compiled.module.parameter_names),
        "state": {"theta": compiled.module.theta.detach().cpu().clone()},
    }
    atomic_torch_save(payload, path)
    return path


def load_artifact(path: str | Path) -> Compiled:
    """Recompile the stored circuit with its stored options and load the stored weights.

    Args:
        path: A `.ncap` file written by `save_artifact` (or `ncap-compile -o FILE.ncap`).

    Returns:
        The compiled circuit, its `module.theta` the stored weights.

    Raises:
        CircuitError: The file is missing, unreadable, not an artifact, of another version, or its parameters no longer
            match the recompiled circuit.

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> import ncap_graph as ng
        >>> compiled = ng.compile_circuit("swimmer", joints=5)
        >>> ng.set_weights(compiled.module, {"muscle_ipsi": 2.0})
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = ng.save_artifact(compiled, Path(folder) / "swimmer.ncap")
        ...     loaded = ng.load_artifact(path)
        >>> loaded.module.named_weights()["muscle_ipsi"], loaded.options == compiled.options
        (2.0, True)
        >>> ng.load_artifact("no_such.ncap")
        Traceback (most recent call last):
        ...
        ncap_graph.language.errors.CircuitError: no_such.ncap: no such artifact file
    """
    path = Path(path)
    where = Location(str(path))
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CircuitError(where, "no such artifact file") from None
    except Exception as exc:  # torch raises many types for a corrupt or foreign file
        raise CircuitError(where, f"not a readable .ncap artifact ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise CircuitError(where, "not an ncap-graph artifact", "make one with ncap-compile -o FILE.ncap")
    if payload.get("version") != VERSION:
        raise CircuitError(where, f"artifact version {payload.get('version')} is not supported (expected {VERSION})")
    circuit = load_circuit_data(payload["circuit"], file=f"{path}#circuit")
    compiled = compile_with_options(circuit, CompileOptions.from_dict(payload["options"]))
    names = payload["parameter_names"]
    if names != compiled.module.parameter_names:
        raise CircuitError(where, "stored parameters do not match the recompiled circuit", f"stored {names}")
    with torch.no_grad():
        compiled.module.theta.copy_(payload["state"]["theta"])
    return compiled
