"""Running a sweep on a backend: its unfinished runs, the summary rewritten as they end, one live status line."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ncap_graph.plumbing import atomic_write_bytes

from .backends import Backend, read_result, run_directory, write_result
from .file import Sweep
from .results import write_summary


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m" if seconds >= 3600 else f"{seconds // 60}m{seconds % 60:02d}s"


class StatusLine:
    """The sweep's one live line: runs done / running / failed / left, and the ETA from the runs finished so far."""

    def __init__(self, name: str, stream: Any = None):
        self.name, self.stream = name, stream or sys.stderr
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.last = ""

    @staticmethod
    def text(name: str, done: int, running: int, failed: int, left: int, eta: float | None) -> str:
        """The status line's text."""
        when = "?" if eta is None else _duration(eta)
        return f"{name}: {done} done · {running} running · {failed} failed · {left} left · ETA {when}"

    def show(self, line: str, final: bool = False) -> None:
        """Show `line`: rewritten in place on a terminal, else written when the counts change."""
        if self.live:
            self.stream.write(f"\r\033[K{line}" + ("\n" if final else ""))
        elif line.split(" · ETA")[0] != self.last.split(" · ETA")[0] or final:
            self.stream.write(line + "\n")  # in a log: one line per change of the counts
        self.stream.flush()
        self.last = line

    def message(self, text: str) -> None:
        """Print `text` above the status line."""
        self.stream.write(("\r\033[K" if self.live else "") + text + "\n")
        if self.live and self.last:
            self.stream.write(self.last)
        self.stream.flush()


@dataclass
class Outcome:
    """What running a sweep came to.

    Attributes:
        done: Runs finished.
        failed: Runs that failed.
        left: Runs not run (stopped early).
        trained: Runs that ran in this invocation (finished or failed).
    """

    done: int
    failed: int
    left: int
    trained: int  # runs that ran in this invocation (finished or failed)


def run_sweep(sweep: Sweep, study: Path, backend: Backend, status: StatusLine | None = None) -> Outcome:
    """Run every unfinished run of the sweep (failed ones again) and count the outcomes; summary.csv follows as runs end.

    Ctrl-C stops the running runs (they resume from their last checkpoint next time) and keeps every result.

    Args:
        sweep: The sweep (`load_sweep`).
        study: The study directory: runs/, summary.csv.
        backend: Where the runs train (`LocalBackend`, `RayBackend`).
        status: The live status line; None: one on stderr.
    """
    status = status or StatusLine(sweep.name)
    study.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(study / "sweep.yaml", Path(sweep.file).read_bytes())
    by_key = {run.key: run for run in sweep.runs}
    todo = [r for r in sweep.runs if read_result(run_directory(study, r)).get("status") != "done"]
    done, failed, durations, started = len(sweep.runs) - len(todo), 0, [], {}
    write_summary(sweep, study)

    def show(final: bool = False) -> None:
        mean = sum(durations) / len(durations) if durations else None
        if not todo and not started:
            eta: float | None = 0.0
        elif mean is None:
            eta = None  # no run has ended yet
        else:
            eta = (len(todo) * mean + sum(max(0.0, mean - (time.time() - t)) for t in started.values())) / backend.capacity
        status.show(StatusLine.text(sweep.name, done, len(started), failed, len(todo), eta), final)

    try:
        while todo or started:
            while todo and len(started) < backend.capacity:
                run = todo.pop(0)
                backend.start(run.key, run.config, run_directory(study, run))
                started[run.key] = time.time()
            show()
            for key, crash in backend.wait(1.0):
                durations.append(time.time() - started.pop(key))
                run_dir = run_directory(study, by_key[key])
                if crash and read_result(run_dir).get("status") != "done":
                    write_result(run_dir, {"status": "failed", "error": crash, "wall_seconds": round(durations[-1], 2)})
                result = read_result(run_dir)
                if result.get("status") == "done":
                    done += 1
                else:
                    failed += 1
                    status.message(f"failed: {by_key[key].label}, seed {by_key[key].config.seed} ({run_dir}): "
                                   f"{result.get('error', 'no result recorded')}")
                write_summary(sweep, study)
        show(final=True)
    except KeyboardInterrupt:
        backend.stop()
        write_summary(sweep, study)
        status.message(f"stopped: {done} done, {failed} failed, {len(started) + len(todo)} left "
                       f"({len(started)} interrupted resume from their checkpoints); {study / 'summary.csv'} is up to date")
        raise
    finally:
        backend.close()
    return Outcome(done, failed, len(todo), len(durations))
