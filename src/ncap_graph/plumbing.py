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


@dataclass(frozen=True)
class Location:
    """Where in a file something was written (line is 1-based; None when unknown)."""

    file: str | None = None
    line: int | None = None
    key: str | None = None

    def __str__(self) -> str:
        if self.file is None:  # plain data or command-line options: the key is the location
            return self.key or "<input>"
        place = self.file if self.line is None else f"{self.file}:{self.line}"
        return f"{place}: {self.key}" if self.key else place


class LocatedError(ValueError):
    """Bad input, with where and why: the base of the circuit language's and the training package's errors."""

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
    """A short hint naming the closest valid choice, or listing the valid ones."""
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
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def atomic_torch_save(payload: Any, path: Path) -> None:
    """`torch.save` to `path` atomically: a crash mid-write leaves the old file or none."""
    import torch  # the one writer that needs it

    _atomic_write(path, lambda tmp: torch.save(payload, tmp))


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write `data` to `path` atomically: a crash mid-write leaves the old file or none."""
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
    `failures` (e.g. a training run that diverged) print one message and exit 1.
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
