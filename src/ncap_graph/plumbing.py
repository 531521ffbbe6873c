"""Plumbing that the compiler and the training package share: located errors, atomic writes, the CLI runner.

Every complaint about a file names where (file, line, key) and why; every file is written whole or not at all;
every command-line body runs under `run_cli`, which turns errors into one message and an exit status.
"""

from __future__ import annotations

import difflib
import gc
import os
import sys
import tempfile
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = [
    "LocatedError",
    "Location",
    "atomic_torch_save",
    "atomic_write_bytes",
    "did_you_mean",
    "run_cli",
    "without_cycle_collection",
]


@dataclass(frozen=True)
class Location:
    """Where in a file something was written (line is 1-based; None when unknown).

    Written as a message starts: `file:line: key`, or the key alone for input from no file (plain data, command-line options).

    Attributes:
        file: The file, or None for input from no file.
        line: The 1-based line, or None when unknown.
        key: The dotted key (`neurons.q.role`, `synapses[3]`), or None.

    Examples:
        >>> from ncap_graph.plumbing import Location
        >>> str(Location("c.yaml", 3, "neurons.q")), str(Location("c.yaml")), str(Location(None, None, "--steps"))
        ('c.yaml:3: neurons.q', 'c.yaml', '--steps')
    """

    file: str | None = None
    line: int | None = None
    key: str | None = None

    def __str__(self) -> str:
        if self.file is None:  # plain data or command-line options: the key is the location
            return self.key or "<input>"
        place = self.file if self.line is None else f"{self.file}:{self.line}"
        return f"{place}: {self.key}" if self.key else place


class LocatedError(ValueError):
    """Bad input, with where and why: the base of the circuit language's and the training package's errors.

    A `ValueError`, so a caller that catches those catches it; it pickles by its fields, so it crosses process pools whole.

    Args:
        location: Where the bad input was written.
        message: What is wrong.
        hint: How to fix it, or None; the text shows it in parentheses.

    Attributes:
        location: Where the bad input was written.
        message: What is wrong.
        hint: How to fix it, or None.

    Examples:
        >>> from ncap_graph.plumbing import LocatedError, Location
        >>> error = LocatedError(Location("c.yaml", 3, "neurons.q.role"), "unknown role 'inptu'", "did you mean 'input'?")
        >>> str(error)
        "c.yaml:3: neurons.q.role: unknown role 'inptu' (did you mean 'input'?)"
        >>> error.location.line, error.hint
        (3, "did you mean 'input'?")
    """

    def __init__(self, location: Location, message: str, hint: str | None = None):
        self.location = location
        self.message = message
        self.hint = hint
        text = f"{location}: {message}"
        if hint:
            text += f" ({hint})"
        super().__init__(text)

    def __reduce__(self):
        """Pickle by fields (the default passes only the text back to __init__), so errors cross process pools."""
        return type(self), (self.location, self.message, self.hint)


def did_you_mean(name: object, choices: Iterable[str]) -> str | None:
    """A short hint naming the closest valid choice, or listing the valid ones.

    Args:
        name: What was written.
        choices: The valid choices.

    Returns:
        "did you mean 'X'?" for a close choice (a shortened name counts), else the valid choices listed; None for no choices.

    Examples:
        >>> from ncap_graph.plumbing import did_you_mean
        >>> did_you_mean("sped", ["speed_control", "turn_control"])
        "did you mean 'speed_control'?"
        >>> did_you_mean("x", ["speed", "turn"])
        'expected one of: speed, turn'
    """
    options = sorted(set(choices))
    if not options:
        return None
    close = difflib.get_close_matches(str(name), options, n=1, cutoff=0.5)
    if not close:  # a shortened name: 'sped' for 'speed_control'
        close = difflib.get_close_matches(str(name), [o[: len(str(name)) + 1] for o in options], n=1, cutoff=0.6)
        close = [next(o for o in options if o.startswith(close[0]))] if close else []
    if close:
        return f"did you mean '{close[0]}'?"
    return "expected one of: " + ", ".join(options)


@contextmanager
def without_cycle_collection() -> Iterator[None]:
    """Pause Python's cyclic garbage collector while building many small objects that all stay alive.

    On a large connectome's hundreds of thousands of records its repeated passes took over half of a load's or compile's time.
    A context manager, or a decorator (`@without_cycle_collection()`); the collector is switched back on after, if it was on.

    Yields:
        Nothing: the body runs with the collector paused.

    Examples:
        >>> import gc
        >>> from ncap_graph.plumbing import without_cycle_collection
        >>> with without_cycle_collection():
        ...     paused = not gc.isenabled()
        >>> paused, gc.isenabled()
        (True, True)
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def atomic_torch_save(payload: Any, path: Path) -> None:
    """`torch.save` to `path` atomically: a crash mid-write leaves the old file or none.

    Args:
        payload: What to save.
        path: The file to write; its folders are made.

    Examples:
        >>> import tempfile, torch
        >>> from pathlib import Path
        >>> from ncap_graph.plumbing import atomic_torch_save
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     atomic_torch_save({"theta": torch.ones(2)}, Path(folder) / "state.pt")
        ...     torch.load(Path(folder) / "state.pt")
        {'theta': tensor([1., 1.])}
    """
    import torch  # the one writer that needs it

    _atomic_write(path, lambda tmp: torch.save(payload, tmp))


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write `data` to `path` atomically: a crash mid-write leaves the old file or none.

    Args:
        path: The file to write; its folders are made.
        data: Its contents.

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.plumbing import atomic_write_bytes
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     atomic_write_bytes(Path(folder) / "out" / "circuit.svg", b"<svg/>")
        ...     sorted(p.name for p in Path(folder, "out").iterdir())
        ['circuit.svg']
    """
    _atomic_write(path, lambda tmp: Path(tmp).write_bytes(data))


def _atomic_write(path: Path, write: Callable[[str], object]) -> None:
    """Write through a temporary file and rename: readers see the old file or the whole new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; these are ordinary files
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def run_cli(
    main: Callable[[Sequence[str] | None], int],
    argv: Sequence[str] | None = None,
    failures: tuple[type[Exception], ...] = (),
) -> int:
    """Run a CLI body.

    Located errors, bad options and files that cannot be read or written print one message and exit 2, never a traceback;
    `failures` (e.g. a training run that diverged) print one message and exit 1. Warnings print as `warning: ...` lines.

    Args:
        main: The command's body: it takes the arguments and returns the exit status.
        argv: The arguments; None: the command line's.
        failures: Further errors that mean the command failed (exit 1), not that its input was wrong.

    Returns:
        The exit status: `main`'s, 2 for bad input, 1 for a failure, 130 when interrupted.

    Examples:
        >>> import contextlib, sys
        >>> from ncap_graph.plumbing import run_cli
        >>> def main(argv):
        ...     raise ValueError(f"--steps must be >= 1, got {argv[1]}")
        >>> with contextlib.redirect_stderr(sys.stdout):
        ...     run_cli(main, ["--steps", "0"])
        error: --steps must be >= 1, got 0
        2
    """

    def show(message, category, filename, lineno, file=None, line=None):  # noqa: ARG001 (warnings API)
        print(f"warning: {message}", file=sys.stderr)

    with warnings.catch_warnings():
        warnings.showwarning = show
        try:
            return main(argv)
        except (ValueError, KeyError, OSError) as exc:  # LocatedError is a ValueError
            print(f"error: {exc}", file=sys.stderr)
            return 2
        except failures as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            print("interrupted", file=sys.stderr)
            return 130
