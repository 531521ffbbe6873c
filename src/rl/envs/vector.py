"""Many swimmers stepped together, so the policy runs once per step on the whole batch.

Worker processes (`rl.workers`) each own a contiguous slice of the environments. Actions, observations,
rewards and flags live in one `multiprocessing.shared_memory` block seen as numpy arrays by every process.
A step writes the command byte into the block's header and wakes each worker through its semaphore; each
posts one shared `done` semaphore when its slice has stepped, or sets its failure byte in the header first
if it raised. Nothing is pickled per step, and a semaphore round trip took ~3x less than a one-byte pipe
message and reply (~20 µs against ~65 µs on the 2-CPU VM this was written on). The worker's pipe carries
only what is rare, as `rl.workers` requests and replies: the environments' states at checkpoints (`state`,
`load_state`), a failure's traceback, the stop.

Environment k is exactly `make_env(spec, seed + k)`, so any one environment of a batch can be replayed
on its own, and results do not depend on how many workers share the work (`workers=0`: in-process).
Each process steps its slice with the spec's backend: `spec.backend: mujoco` as one `SwimmerBatch`
(`rl.envs.batched`), `dm_control` as one `control.Environment` per swimmer; the episodes are the same.
"""

from __future__ import annotations

import contextlib
import functools
import itertools
import math
import multiprocessing as mp
import os
import weakref
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, fields
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from multiprocessing.shared_memory import SharedMemory
from multiprocessing.synchronize import Semaphore

import numpy as np
import torch

from ..workers import POLL_S, Worker, WorkerError, answer, collect_failures, process_context, stop
from .slices import REQUEST, RESET, STEP, Slice, make_slice
from .spec import EnvSpec

__all__ = ["StepResult", "VectorEnv"]

# Header of the shared block: byte 0 holds the command (`slices`' RESET, STEP or REQUEST), byte 1 + w is set when worker w
# failed.
_WHAT = "environment worker"  # as errors name the workers


@dataclass(frozen=True)
class StepResult:
    """One batched step; row k belongs to environment k. The arrays are copies, safe to keep.

    Attributes:
        observations: (n, obs) float32: what the policy sees next (a new episode's first where resets).
        next_observations: (n, obs) float32: reached by this step, before any reset (bootstrap at time limits).
        rewards: (n,) float32.
        resets: (n,) bool: an episode ended with this step and the environment was reset.
        terminations: (n,) bool: a true terminal state (dm_control discount 0); the swimmer only times out.
        episode_scores: (n,) float64: return of the episode that ended here, NaN where none did.
        episode_lengths: (n,) int64: length of the episode that ended here, 0 where none did.
        episode_metrics: (n, len(spec.metric_names)) float64: the task's metrics of that episode, NaN where none.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.vector import VectorEnv
        >>> spec = EnvSpec(env="navigate", links=4, time_limit=0.06)  # episodes of 2 steps
        >>> with VectorEnv(spec, n_envs=2, seed=0, workers=0) as env:
        ...     _ = env.reset()
        ...     first = env.step(np.full((2, 3), 0.5))
        ...     last = env.step(np.full((2, 3), 0.5))
        >>> first.resets, first.episode_scores
        (array([False, False]), array([nan, nan]))
        >>> last.resets, last.episode_scores, last.episode_lengths
        (array([ True,  True]), array([0.19169491, 0.96890847]), array([2, 2]))
        >>> last.next_observations[:, -1], last.observations[:, -1]  # time features: the end, a new start
        (array([1., 1.], dtype=float32), array([-1., -1.], dtype=float32))
        >>> spec.metric_names, last.episode_metrics[0]
        (('targets_reached', 'time_to_reach', 'final_distance'), array([0.       ,       nan, 0.6124732]))
    """

    observations: np.ndarray  # (n, obs) float32: what the policy sees next (a new episode's first where resets)
    next_observations: np.ndarray  # (n, obs) float32: reached by this step, before any reset (bootstrap at time limits)
    rewards: np.ndarray  # (n,) float32
    resets: np.ndarray  # (n,) bool: an episode ended with this step and the environment was reset
    terminations: np.ndarray  # (n,) bool: a true terminal state (dm_control discount 0); the swimmer only times out
    episode_scores: np.ndarray  # (n,) float64: return of the episode that ended here, NaN where none did
    episode_lengths: np.ndarray  # (n,) int64: length of the episode that ended here, 0 where none did
    episode_metrics: np.ndarray  # (n, len(spec.metric_names)) float64: the task's metrics of that episode, NaN where none


_RESULTS = tuple(f.name for f in fields(StepResult))


def _layout(spec: EnvSpec, n_envs: int) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Shape and dtype of each shared array: the step results plus the actions."""
    obs, row = (n_envs, spec.obs_size), (n_envs,)
    dtypes = {"observations": np.float32, "next_observations": np.float32, "rewards": np.float32, "resets": np.bool_,
              "terminations": np.bool_, "episode_scores": np.float64, "episode_lengths": np.int64,
              "episode_metrics": np.float64}
    shapes = {"observations": obs, "next_observations": obs, "episode_metrics": (n_envs, len(spec.metric_names))}
    layout = {name: (shapes.get(name, row), np.dtype(dtypes[name])) for name in _RESULTS}
    layout["actions"] = ((n_envs, spec.action_size), np.dtype(np.float64))  # float64: MuJoCo's ctrl type, no rounding
    return layout


def _nbytes(shape: tuple[int, ...], dtype: np.dtype) -> int:
    return -(-math.prod(shape) * dtype.itemsize // 8) * 8  # rounded up to 8 bytes, keeping every array aligned


def _header_size(workers: int) -> int:
    return _nbytes((1 + workers,), np.dtype(np.uint8))


def _views(buffer: memoryview, spec: EnvSpec, n_envs: int, offset: int, rows: slice = slice(None)) -> dict[str, np.ndarray]:
    """Numpy arrays over the shared block after its header, laid out identically in every process; `rows` of each."""
    arrays = {}
    for name, (shape, dtype) in _layout(spec, n_envs).items():
        arrays[name] = np.ndarray(shape, dtype, buffer=buffer, offset=offset)[rows]
        offset += _nbytes(shape, dtype)
    return arrays


def _worker(conn: Connection, spec: EnvSpec, shm_name: str, n_envs: int, header: int, index: int, lo: int, hi: int,
            seeds: list[int], go: Semaphore, done: Semaphore) -> None:
    """Serve commands for environments [lo, hi) until told to stop.

    Wait on `go`, run the command in the header, post `done`; on `REQUEST`, answer the request on `conn` (states, at checkpoints)
    instead. A failure sets this worker's byte and posts `done` before `rl.workers` sends its traceback, so that a long one cannot
    block both sides.
    """
    shm, parent = SharedMemory(name=shm_name), mp.parent_process()
    envs = None
    try:  # the slice holds the only views of the block, and drops them in close(), before shm.close()
        envs = make_slice(spec, seeds, _views(shm.buf, spec, n_envs, header, slice(lo, hi)))
        done.release()
        while True:
            if not go.acquire(timeout=POLL_S):
                if parent is not None and not parent.is_alive():
                    break  # the main process died without closing us
                continue
            command = shm.buf[0]
            if command != REQUEST:
                envs.run(command)
                done.release()
            elif not answer(conn, envs):
                break
    except Exception:
        shm.buf[1 + index] = 1
        done.release()
        raise
    finally:
        if envs is not None:
            envs.close()
        shm.close()


def _wake(shm: SharedMemory, go: Semaphore) -> None:
    """Have a worker read its pipe: what `Worker` runs after sending it a message."""
    shm.buf[0] = REQUEST
    go.release()


def _release(workers: list[Worker], shm: SharedMemory) -> None:
    """Stop the workers and remove the shared block; also runs at exit if `close` was never called."""
    stop(workers)
    shm.unlink()


class VectorEnv:
    """`n_envs` swimmers for `spec`, stepped together; finished episodes restart by themselves.

    Environment k is seeded `seed + k` (or `seed[k]`, given one seed per environment, as for episodes shared by a population),
    whatever the number of workers.

    `workers=None` uses min(n_envs, cpu count) processes, none for a single environment (a lone worker only
    adds a round trip per step: 213 against 86 µs); `workers=0` steps all environments in this process. With
    `main_share`, this process steps a share too (the first rows, as much as a worker's) while the workers step
    theirs, instead of waiting for them: PPO on 2 cores steps half its swimmers here and half in one worker.
    Start-up: the first forkserver VectorEnv of a process waits ~1.5 s for the server's imports, later ones
    ~0.1 s; on dm_control, compiling each MuJoCo model adds ~60 ms per environment, spread over the workers
    (the batched backend compiles once per process and copies the model). Workers exit by themselves if this
    process dies.

    Args:
        spec: The environment.
        n_envs: How many swimmers.
        seed: The first environment's seed, or one seed per environment.
        workers: Environment processes (see above).
        start_method: The multiprocessing start method of the workers.
        main_share: Step a share in this process too.

    Raises:
        ValueError: `n_envs` or `workers` is out of range, or the seeds do not match `n_envs`.

    Examples:
        >>> import numpy as np
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.envs.vector import VectorEnv
        >>> spec = EnvSpec(links=4, time_limit=0.3)
        >>> with VectorEnv(spec, n_envs=2, seed=0, workers=0) as env:
        ...     observations = env.reset()
        ...     result = env.step(np.zeros((2, spec.action_size)))
        >>> observations.shape, result.rewards.shape
        ((2, 16), (2,))
    """

    def __init__(self, spec: EnvSpec, n_envs: int, seed: int | Sequence[int] = 0, workers: int | None = None,
                 start_method: str = "forkserver", main_share: bool = False):
        if n_envs < 1:
            raise ValueError(f"n_envs must be >= 1, got {n_envs}")
        seeds = list(range(seed, seed + n_envs)) if isinstance(seed, int) else [int(s) for s in seed]
        if len(seeds) != n_envs:
            raise ValueError(f"{len(seeds)} seeds for {n_envs} environments")
        workers = (min(n_envs, os.cpu_count() or 1) if n_envs > 1 else 0) if workers is None else min(workers, n_envs)
        if main_share:  # every share holds at least one environment
            workers = min(workers, n_envs - 1)
        if workers < 0:
            raise ValueError(f"workers must be >= 0, got {workers}")
        self.spec, self.n_envs, self.workers = spec, n_envs, workers
        header = _header_size(workers)
        self._shm = SharedMemory(create=True, size=header + sum(_nbytes(*entry) for entry in _layout(spec, n_envs).values()))
        self._arrays = _views(self._shm.buf, spec, n_envs, header)
        shares = workers + (main_share or workers == 0)
        bounds = np.linspace(0, n_envs, shares + 1).round().astype(int).tolist()
        self._local: Slice | None = None
        self._local_rows = slice(0, 0)
        if shares > workers:  # the first share is this process's
            self._local_rows = slice(0, bounds[1])
            self._local = make_slice(spec, seeds[self._local_rows], _views(self._shm.buf, spec, n_envs, header, self._local_rows))
            bounds = bounds[1:]
        context = process_context(start_method)
        self._done = context.Semaphore(0)
        self._gos: list[Semaphore] = []
        self._workers: list[Worker] = []
        self._finalizer = weakref.finalize(self, _release, self._workers, self._shm)
        self._slices = [slice(lo, hi) for lo, hi in itertools.pairwise(bounds)]
        for index, (lo, hi) in enumerate(itertools.pairwise(bounds)):
            go = context.Semaphore(0)
            arguments = (spec, self._shm.name, n_envs, header, index, lo, hi, seeds[lo:hi], go, self._done)
            self._gos.append(go)
            self._workers.append(Worker(context, _worker, arguments, f"swim-envs-{lo}-{hi}", _WHAT,
                                        wake=functools.partial(_wake, self._shm, go)))
        self._wait()
        self._started = False

    def _command(self, command: int) -> None:
        if not self._workers:
            self._local.run(command)
            return
        self._shm.buf[0] = command
        for go in self._gos:
            go.release()
        try:
            if self._local is not None:
                self._local.run(command)
        finally:  # the workers finish their part either way, so that the next command finds them waiting
            self._wait()

    @property
    def _processes(self) -> list[BaseProcess]:
        """The worker processes, in row order."""
        return [worker.process for worker in self._workers]

    def _wait(self) -> None:
        """Block until every worker has posted `done`; a failure anywhere surfaces here, with its traceback."""
        pending = len(self._workers)
        while pending:
            if self._done.acquire(timeout=POLL_S):
                pending -= 1
            elif not all(process.is_alive() for process in self._processes):
                break  # a worker died without posting (killed, out of memory, crashed in C)
        flags = self._shm.buf[1 : 1 + len(self._workers)].tobytes()
        if pending or any(flags):
            failed = [worker for worker, flag in zip(self._workers, flags, strict=True)
                      if flag or not worker.process.is_alive()]
            with self._closing_on_failure():
                collect_failures(failed)

    @contextlib.contextmanager
    def _closing_on_failure(self) -> Iterator[None]:
        """Close this VectorEnv when a worker has failed (a `WorkerError`), then let the error through."""
        try:
            yield
        except WorkerError:
            self.close()
            raise

    def state(self) -> dict:
        """The episodes in flight, as checkpointable data.

        `load_state` on a VectorEnv of the same spec, size and seed continues them bit for bit, whatever the number of workers on
        either side.

        Returns:
            `envs`: each environment's state (`rl.envs.state`) with its episode's steps and score so far;
            `observations`: the current observations, a tensor.

        Raises:
            RuntimeError: No episode has started (`reset` was not called).
            WorkerError: A worker failed; this VectorEnv is closed.
        """
        if not self._started:
            raise RuntimeError("call reset() before state()")
        envs = [] if self._local is None else self._local.state()
        with self._closing_on_failure():
            for worker in self._workers:
                worker.request("state")
            envs += [state for worker in self._workers for state in worker.reply()]
        return {"envs": envs, "observations": torch.from_numpy(self._arrays["observations"].copy())}

    def load_state(self, state: dict) -> np.ndarray:
        """Continue the episodes `state` holds; returns their current observations.

        Args:
            state: `state`'s data from a VectorEnv of the same spec, size and seed.

        Returns:
            The current observations, (n_envs, obs_size) float32.

        Raises:
            ValueError: The state holds another number of environments.
            WorkerError: A worker failed; this VectorEnv is closed.

        Examples:
            >>> import numpy as np
            >>> from rl.envs.spec import EnvSpec
            >>> from rl.envs.vector import VectorEnv
            >>> spec = EnvSpec(links=4)
            >>> with VectorEnv(spec, n_envs=2, seed=0, workers=0) as env:
            ...     _ = env.reset()
            ...     _ = env.step(np.full((2, 3), 0.5))
            ...     state = env.state()
            ...     after = env.step(np.zeros((2, 3)))
            >>> with VectorEnv(spec, n_envs=2, seed=0, workers=0) as resumed:
            ...     _ = resumed.load_state(state)
            ...     again = resumed.step(np.zeros((2, 3)))
            >>> np.array_equal(again.observations, after.observations)
            True
        """
        if len(state["envs"]) != self.n_envs:
            raise ValueError(f"the state holds {len(state['envs'])} environments, this VectorEnv has {self.n_envs}")
        if self._local is not None:
            self._local.load_state(state["envs"][self._local_rows])
        with self._closing_on_failure():
            for worker, rows in zip(self._workers, self._slices, strict=True):
                worker.request("load_state", state["envs"][rows])
            for worker in self._workers:
                worker.reply()
        self._arrays["observations"][:] = state["observations"].numpy()
        self._started = True
        return self._arrays["observations"].copy()

    def reset(self) -> np.ndarray:
        """Start an episode in every environment; returns the first observations, (n_envs, obs_size) float32.

        Returns:
            A copy of the first observations.

        Raises:
            WorkerError: A worker failed; this VectorEnv is closed.
        """
        self._command(RESET)
        self._started = True
        return self._arrays["observations"].copy()

    def step(self, actions: np.ndarray) -> StepResult:
        """Apply (n_envs, action_size) actions, clipped to [-1, 1]; finished episodes restart automatically.

        Args:
            actions: One row of controls per environment.

        Returns:
            The step's observations, rewards, ends and finished episodes' scores.

        Raises:
            RuntimeError: No episode has started (`reset` was not called).
            ValueError: `actions` has the wrong shape.
            WorkerError: A worker failed; this VectorEnv is closed.
        """
        if not self._started:
            raise RuntimeError("call reset() before step()")
        actions = np.asarray(actions)
        if actions.shape != (self.n_envs, self.spec.action_size):
            raise ValueError(f"actions must have shape {(self.n_envs, self.spec.action_size)}, got {actions.shape}")
        np.clip(actions, -1.0, 1.0, out=self._arrays["actions"])
        self._command(STEP)
        return StepResult(*[self._arrays[name].copy() for name in _RESULTS])

    def close(self) -> None:
        """Stop the workers, free the physics and the shared memory; safe to call twice."""
        if not self._finalizer.alive:
            return
        if self._local is not None:
            self._local.close()
        self._arrays = {}
        self._finalizer()
        self._shm.close()

    def __enter__(self) -> VectorEnv:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
