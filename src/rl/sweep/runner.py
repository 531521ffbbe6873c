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

__all__ = ["Outcome", "StatusLine", "run_sweep"]


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m" if seconds >= 3600 else f"{seconds // 60}m{seconds % 60:02d}s"


class StatusLine:
    """The sweep's one live line: runs done / running / failed / left, and the ETA from the runs finished so far.

    On a terminal the line is rewritten in place; elsewhere (a log file) a line is written whenever the counts change.

    Args:
        name: The sweep's name, at the start of the line.
        stream: Where to write; None: stderr.

    Attributes:
        name: The sweep's name.
        stream: Where the line goes.
        live: Whether `stream` is a terminal (the line is rewritten in place).
        last: The line shown last.

    Examples:
        >>> import io
        >>> from rl.sweep.runner import StatusLine
        >>> log = io.StringIO()  # no terminal: one line per change of the counts
        >>> status = StatusLine("demo", log)
        >>> status.show(StatusLine.text("demo", done=0, running=2, failed=0, left=4, eta=None))
        >>> status.show(StatusLine.text("demo", done=0, running=2, failed=0, left=4, eta=80.0))  # the same counts
        >>> status.message("failed: uniform, seed 0 (studies/demo/runs/...): TrainingError: ...")
        >>> status.show(StatusLine.text("demo", done=1, running=1, failed=0, left=4, eta=40.0), final=True)
        >>> print(log.getvalue(), end="")
        demo: 0 done · 2 running · 0 failed · 4 left · ETA ?
        failed: uniform, seed 0 (studies/demo/runs/...): TrainingError: ...
        demo: 1 done · 1 running · 0 failed · 4 left · ETA 0m40s
    """

    def __init__(self, name: str, stream: Any = None):
        self.name, self.stream = name, stream or sys.stderr
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.last = ""

    @staticmethod
    def text(name: str, done: int, running: int, failed: int, left: int, eta: float | None) -> str:
        """The status line's text.

        Args:
            name: The sweep's name.
            done: Runs finished.
            running: Runs running.
            failed: Runs that failed.
            left: Runs not started yet.
            eta: Seconds left; None: not known yet (no run has ended).

        Returns:
            The line, without a newline.
        """
        when = "?" if eta is None else _duration(eta)
        return f"{name}: {done} done · {running} running · {failed} failed · {left} left · ETA {when}"

    def show(self, line: str, final: bool = False) -> None:
        """Show `line`: rewritten in place on a terminal, else written when the counts change.

        Args:
            line: The line (`text`).
            final: The last one: ended with a newline on a terminal, always written elsewhere.
        """
        if self.live:
            self.stream.write(f"\r\033[K{line}" + ("\n" if final else ""))
        elif line.split(" · ETA")[0] != self.last.split(" · ETA")[0] or final:
            self.stream.write(line + "\n")  # in a log: one line per change of the counts
        self.stream.flush()
        self.last = line

    def message(self, text: str) -> None:
        """Print `text` above the status line.

        Args:
            text: One line.
        """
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

    Examples:
        >>> from rl.sweep.runner import Outcome
        >>> outcome = Outcome(done=3, failed=1, left=0, trained=2)  # 2 of the 3 done were done already
        >>> outcome.failed > 0  # ncap-sweep exits 1
        True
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

    Returns:
        The counts of runs done, failed, left and trained now.

    Examples:
        A one-run sweep, trained in this process by a backend of its own (see `Backend`):

        >>> import io, pathlib, tempfile, yaml
        >>> from rl.sweep import StatusLine, execute_run, load_sweep, read_summary, run_sweep
        >>> class InProcess:
        ...     capacity = 1
        ...     def __init__(self):
        ...         self.ended = []
        ...     def start(self, key, config, run_dir):
        ...         execute_run(config.to_dict(), str(run_dir))
        ...         self.ended.append((key, None))
        ...     def wait(self, timeout):
        ...         ended, self.ended = self.ended, []
        ...         return ended
        ...     def stop(self):
        ...         pass
        ...     def close(self):
        ...         pass
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "tiny.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "tiny", "base": {
        ...     "circuit": "swimmer", "env": {"links": 4, "time_limit": 0.3}, "steps": 40, "epoch_steps": 40,
        ...     "test_episodes": 1, "algo_config": {"population": 4, "episodes": 1}}}))
        >>> study, log = pathlib.Path(folder.name) / "study", io.StringIO()
        >>> run_sweep(load_sweep(path), study, InProcess(), StatusLine("tiny", log))
        Outcome(done=1, failed=0, left=0, trained=1)
        >>> print(log.getvalue(), end="")
        tiny: 0 done · 1 running · 0 failed · 0 left · ETA ?
        tiny: 1 done · 0 running · 0 failed · 0 left · ETA 0m00s
        >>> [(row["status"], row["steps"]) for row in read_summary(study)]
        [('done', '40')]
        >>> run_sweep(load_sweep(path), study, InProcess(), StatusLine("tiny", io.StringIO()))  # nothing left to run
        Outcome(done=1, failed=0, left=0, trained=0)
        >>> folder.cleanup()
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
