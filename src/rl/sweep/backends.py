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
from ..trainer import TEST_SEED_OFFSET, Run, RunConfig, evaluate, train
from ..workers import process_context
from .file import PlannedRun

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
RESULT, ERROR = "result.json", "error.txt"


def run_directory(study: Path, run: PlannedRun) -> Path:
    """Where a planned run of the study trains."""
    return study / "runs" / run.key


def read_result(run_dir: Path) -> dict[str, Any]:
    """The run's outcome as the sweep recorded it; {} for a run that never ended (pending or interrupted)."""
    try:
        return json.loads((run_dir / RESULT).read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def write_result(run_dir: Path, result: Mapping[str, Any]) -> None:
    """Write a run's outcome to RUN/result.json, atomically."""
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

    Attributes:
        capacity: Runs at a time.
    """

    capacity: int  # runs at a time

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        """Start training `config` into `run_dir`, known as `key`."""

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs that ended within `timeout` seconds, each with why it crashed (None if it ended by itself)."""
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
    """

    def __init__(self, capacity: int):
        self.capacity = capacity
        self.context = process_context(preload=(__name__,))
        self.processes: dict[str, BaseProcess] = {}

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        """Start the run in a process of its own."""
        process = self.context.Process(target=_process_main, args=(config.to_dict(), str(run_dir.resolve())),
                                       name=f"ncap-sweep-{key}")
        with _pinned_environment(config.threads):  # the server (and spawned runs) load their libraries with these
            process.start()
        self.processes[key] = process

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs whose process ended within `timeout` seconds, each with why it crashed (None if it ended by itself)."""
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

    The study directory must be one path on every node (a shared file system).

    Args:
        address: A Ray cluster to join ('auto' or HOST:PORT); None: start a local Ray for the sweep.
        capacity: Runs at a time; None: the cluster's CPUs over `threads`.
        threads: CPUs per run.

    Raises:
        ValueError: The cluster cannot be reached.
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
        """Start the run as a Ray task with `config.threads` CPUs."""
        env = {"env_vars": dict.fromkeys(THREAD_VARIABLES, str(config.threads))}
        ref = self.task.options(num_cpus=config.threads, max_retries=0, runtime_env=env, name=f"ncap-sweep-{key}") \
            .remote(config.to_dict(), str(run_dir.resolve()), os.getcwd())
        self.refs[ref] = key

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs whose task ended within `timeout` seconds, each with why it failed (None if it did not)."""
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
