"""One run of a sweep, anywhere, and the backends that run many at once.

A run is trained to its end (or resumed) in its own run directory, `STUDY/runs/HASH`, and records its
outcome there (`result.json`, and `error.txt` when it failed), the same in a local process as in a Ray task.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import sys
import time
import traceback
from collections.abc import Iterator, Mapping
from multiprocessing.connection import wait as wait_for
from multiprocessing.process import BaseProcess
from pathlib import Path
from typing import Any, Protocol

import torch

from ncap_graph.plumbing import atomic_write_bytes

from ..checkpoints import load_policy
from ..episodes import TEST_SEED_OFFSET, evaluate
from ..run import Run
from ..trainer import RunConfig, train
from ..workers import process_context
from .file import PlannedRun

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
RESULT, ERROR = "result.json", "error.txt"

__all__ = ["ERROR", "RESULT", "Backend", "LocalBackend", "RayBackend", "execute_run", "read_result", "run_directory",
           "write_result"]


def run_directory(study: Path, run: PlannedRun) -> Path:
    """Where a planned run of the study trains.

    Args:
        study: The study directory.
        run: A run of its sweep.

    Returns:
        `study/runs/KEY`, KEY the hash of the run's config.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.backends import run_directory
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer"}, "seeds": 2}))
        >>> [run_directory(pathlib.Path("studies/demo"), run) == pathlib.Path("studies/demo/runs", run.key)
        ...  for run in load_sweep(path).runs]
        [True, True]
        >>> folder.cleanup()
    """
    return study / "runs" / run.key


def read_result(run_dir: Path) -> dict[str, Any]:
    """The run's outcome as the sweep recorded it; {} for a run that never ended (pending or interrupted).

    Args:
        run_dir: The run's directory.

    Returns:
        RUN/result.json's content: 'status' ('done' or 'failed'), and the figures or the error.

    Examples:
        >>> import pathlib, tempfile
        >>> from rl.sweep.backends import read_result, write_result
        >>> folder = tempfile.TemporaryDirectory()
        >>> run_dir = pathlib.Path(folder.name)
        >>> read_result(run_dir)
        {}
        >>> write_result(run_dir, {"status": "failed", "error": "TrainingError: the policy produced a NaN"})
        >>> read_result(run_dir)["status"]
        'failed'
        >>> folder.cleanup()
    """
    try:
        return json.loads((run_dir / RESULT).read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def write_result(run_dir: Path, result: Mapping[str, Any]) -> None:
    """Write a run's outcome to RUN/result.json, atomically.

    Args:
        run_dir: The run's directory.
        result: Plain JSON data: 'status' and what the run came to.

    Examples:
        >>> import pathlib, tempfile
        >>> from rl.sweep.backends import RESULT, write_result
        >>> folder = tempfile.TemporaryDirectory()
        >>> write_result(pathlib.Path(folder.name), {"status": "done", "initial_score": 2.4, "parameters": 4})
        >>> print((pathlib.Path(folder.name) / RESULT).read_text())
        {
         "status": "done",
         "initial_score": 2.4,
         "parameters": 4
        }
        >>> folder.cleanup()
    """
    atomic_write_bytes(run_dir / RESULT, json.dumps(result, indent=1).encode())


def _trained(run: Run, steps: int) -> bool:
    rows = run.read_log()
    finished = bool(rows) and int(float(rows[-1]["train/steps"])) >= steps
    return finished and any((run.path / name).exists() for name in ("model.ncap", "model.pt"))


@contextlib.contextmanager
def _pinned_environment(threads: int) -> Iterator[None]:
    """OpenMP/MKL/OpenBLAS thread counts for processes started inside (they read them when they load)."""
    saved = {name: os.environ.get(name) for name in THREAD_VARIABLES}
    os.environ.update(dict.fromkeys(THREAD_VARIABLES, str(threads)))
    try:
        yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


def execute_run(config_data: Mapping[str, Any], run_dir: str, workdir: str | None = None) -> str:
    """Train one run of a sweep to its end (resuming it), then score its untrained policy.

    On the same test episodes (the curve's step 0); the outcome goes to RUN/result.json, a failure's traceback to RUN/error.txt.

    What a backend runs, in a process of its own or a Ray task: it sets the thread counts (torch's and OpenMP's
    environment variables) to the run's `threads`.

    Args:
        config_data: The run's config as plain data (`RunConfig.to_dict`).
        run_dir: The run's directory (made, or resumed).
        workdir: A directory to change to first, where relative circuit paths lead (a Ray worker starts elsewhere).

    Returns:
        'done' or 'failed' (any exception is recorded, not raised).

    Examples:
        >>> import pathlib, tempfile
        >>> from rl.sweep.backends import execute_run, read_result
        >>> from rl.trainer import RunConfig
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> folder = tempfile.TemporaryDirectory()
        >>> execute_run(config.to_dict(), f"{folder.name}/run")
        'done'
        >>> result = read_result(pathlib.Path(folder.name, "run"))
        >>> result["status"], round(result["initial_score"], 2), result["parameters"]
        ('done', 2.41, 4)
        >>> execute_run({**config.to_dict(), "steps": 0}, f"{folder.name}/bad")
        'failed'
        >>> read_result(pathlib.Path(folder.name, "bad"))["error"]
        'ConfigError: steps: steps must be >= 1, got 0'
        >>> folder.cleanup()
    """
    if workdir and Path(workdir).is_dir():
        os.chdir(workdir)  # a Ray worker starts elsewhere; relative circuit paths are the sweep's
    run, start, cpu_start = Run(run_dir), time.perf_counter(), time.process_time()
    previous = read_result(run.path).get("wall_seconds", 0.0)
    try:
        config = RunConfig.from_dict(config_data)
        os.environ.update(dict.fromkeys(THREAD_VARIABLES, str(config.threads)))  # for any process the run starts
        torch.set_num_threads(config.threads)
        if not _trained(run, config.steps):
            train(config, run.path, resume=run.config_path.exists(), progress=False)
        policy = load_policy(run.path, "none")
        initial = evaluate(policy.act, policy.spec, config.test_episodes, seed=config.seed + TEST_SEED_OFFSET)
        result = {"status": "done", "initial_score": float(initial.mean()),
                  "parameters": sum(p.numel() for p in policy.module.parameters())}
        (run.path / ERROR).unlink(missing_ok=True)
    except Exception as exc:  # any failure of one run is recorded, and the sweep goes on
        run.path.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(run.path / ERROR, traceback.format_exc().encode())
        result = {"status": "failed", "error": f"{type(exc).__name__}: {exc}".splitlines()[0]}
    write_result(run.path, {**result, "wall_seconds": round(previous + time.perf_counter() - start, 2),
                             "cpu_seconds": round(time.process_time() - cpu_start, 2)})  # this attempt's; < wall: starved
    return result["status"]


def _process_main(config_data: Mapping[str, Any], run_dir: str) -> None:
    """A local run's process: Ctrl-C is the sweep's to handle; SIGTERM (the sweep stopping) unwinds cleanly."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    execute_run(config_data, run_dir)


class Backend(Protocol):
    """Where a sweep's runs train: start them, wait for them to end, stop them.

    Any class with these methods and `capacity` is one (`run_sweep` calls nothing else); `LocalBackend` and
    `RayBackend` are the two the command offers.

    Attributes:
        capacity: Runs at a time.

    Examples:
        A backend that trains each run in this process as it starts:

        >>> import io, pathlib, tempfile, yaml
        >>> from rl.sweep import StatusLine, execute_run, load_sweep, run_sweep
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
        >>> run_sweep(load_sweep(path), pathlib.Path(folder.name, "study"), InProcess(), StatusLine("tiny", io.StringIO()))
        Outcome(done=1, failed=0, left=0, trained=1)
        >>> folder.cleanup()
    """

    capacity: int  # runs at a time

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        """Start training `config` into `run_dir`, known as `key`.

        Args:
            key: The run's name (its hash), which `wait` reports.
            config: The run's config.
            run_dir: Its directory.
        """

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs that ended within `timeout` seconds, each with why it crashed (None if it ended by itself).

        Args:
            timeout: The most seconds to wait for one to end.

        Returns:
            (key, crash) per run that ended: crash None where it ended by itself (its result.json says how).
        """
        ...

    def stop(self) -> None:
        """Stop every run still going."""

    def close(self) -> None:
        """Stop, and release what the backend holds."""


class LocalBackend:
    """Each run in its own process, forked from a server that has imported the trainer (start-up ~0.1 s), `capacity` at a time.

    A run's crash (even in C) ends only its process.

    Args:
        capacity: Runs at a time.

    Attributes:
        capacity: Runs at a time.
        context: The forkserver context the runs' processes start from (it has imported the trainer).
        processes: The running runs' processes, by key.

    Examples:
        Nothing starts until the first run does (`run_sweep` starts them):

        >>> from rl.sweep.backends import LocalBackend
        >>> backend = LocalBackend(capacity=2)
        >>> backend.capacity, backend.wait(0.0)
        (2, [])
        >>> backend.close()
    """

    def __init__(self, capacity: int):
        self.capacity = capacity
        self.context = process_context(preload=(__name__,))
        self.processes: dict[str, BaseProcess] = {}

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        """Start the run in a process of its own.

        Args:
            key: The run's name, which `wait` reports.
            config: The run's config.
            run_dir: Its directory.
        """
        process = self.context.Process(target=_process_main, args=(config.to_dict(), str(run_dir.resolve())),
                                       name=f"ncap-sweep-{key}")
        with _pinned_environment(config.threads):  # the server (and spawned runs) load their libraries with these
            process.start()
        self.processes[key] = process

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs whose process ended within `timeout` seconds, each with why it crashed (None if it ended by itself).

        Args:
            timeout: The most seconds to wait for one to end.

        Returns:
            (key, crash) per run that ended: crash names the exit code of a process that did not exit cleanly.
        """
        wait_for([p.sentinel for p in self.processes.values()], timeout)
        ended = []
        for key, process in list(self.processes.items()):
            if process.exitcode is not None:
                process.join()
                del self.processes[key]
                ended.append((key, None if process.exitcode == 0 else f"the run's process exited with code {process.exitcode}"))
        return ended

    def stop(self) -> None:
        """Terminate every run's process (killing any that do not exit in 10 s)."""
        for process in self.processes.values():
            process.terminate()
        for process in self.processes.values():
            process.join(10)
            if process.exitcode is None:
                process.kill()
                process.join()
        self.processes.clear()

    def close(self) -> None:
        """Stop every run."""
        self.stop()


def _ray():
    try:
        import ray
    except ImportError:
        raise ValueError("the ray backend needs Ray: pip install '.[ray]'") from None
    return ray


class RayBackend:
    """Each run a Ray task declaring its CPUs, on a cluster (`address`) or on a Ray started for the sweep.

    The study directory must be one path on every node (a shared file system). Constructing one starts a local Ray
    (`address` None) or joins a running cluster (`RayBackend("auto", None, threads=1)` after `ray start --head`).

    Args:
        address: A Ray cluster to join ('auto' or HOST:PORT); None: start a local Ray for the sweep.
        capacity: Runs at a time; None: the cluster's CPUs over `threads`.
        threads: CPUs per run.

    Attributes:
        ray: The `ray` module.
        owned: Whether this backend started Ray (and shuts it down on `close`).
        capacity: Runs at a time.
        task: `execute_run` as a Ray remote function.
        refs: The running runs' task references, each with its key.

    Raises:
        ValueError: Ray is not installed, or the cluster cannot be reached.

    Examples:
        Starting Ray takes seconds, so this shows only what `run_sweep` calls on one:

        >>> from rl.sweep.backends import RayBackend
        >>> [name for name in ("start", "wait", "stop", "close") if callable(getattr(RayBackend, name))]
        ['start', 'wait', 'stop', 'close']
    """

    def __init__(self, address: str | None, capacity: int | None, threads: int):
        self.ray = _ray()
        self.owned = not self.ray.is_initialized()
        if self.owned:
            cpus = None if address else capacity or os.cpu_count()
            try:
                self.ray.init(address=address, num_cpus=cpus, include_dashboard=False, configure_logging=False)
            except ConnectionError as exc:
                raise ValueError(f"cannot reach a Ray cluster at --address {address}: {exc}") from None
        cluster_cpus = int(self.ray.cluster_resources().get("CPU", 1))
        self.capacity = capacity or max(1, cluster_cpus // threads)
        self.task = self.ray.remote(execute_run)
        self.refs: dict[Any, str] = {}

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        """Start the run as a Ray task with `config.threads` CPUs.

        Args:
            key: The run's name, which `wait` reports.
            config: The run's config.
            run_dir: Its directory (on the shared file system).
        """
        env = {"env_vars": dict.fromkeys(THREAD_VARIABLES, str(config.threads))}
        ref = self.task.options(num_cpus=config.threads, max_retries=0, runtime_env=env, name=f"ncap-sweep-{key}") \
            .remote(config.to_dict(), str(run_dir.resolve()), os.getcwd())
        self.refs[ref] = key

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs whose task ended within `timeout` seconds, each with why it failed (None if it did not).

        Args:
            timeout: The most seconds to wait for one to end.

        Returns:
            (key, crash) per run that ended: crash is Ray's reason where the task itself failed.
        """
        if not self.refs:
            return []
        ready, _ = self.ray.wait(list(self.refs), num_returns=1, timeout=timeout)
        ended = []
        for ref in ready:
            key = self.refs.pop(ref)
            try:
                self.ray.get(ref)
                ended.append((key, None))
            except Exception as exc:  # the worker died: Ray says why
                ended.append((key, f"the run's Ray task failed: {type(exc).__name__}: {exc}".splitlines()[0]))
        return ended

    def stop(self) -> None:
        """Cancel every run's task."""
        for ref in self.refs:
            self.ray.cancel(ref, force=True)
        self.refs.clear()

    def close(self) -> None:
        """Stop every run, and shut down a Ray this backend started."""
        self.stop()
        if self.owned:
            self.ray.shutdown()
