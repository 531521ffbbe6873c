"""Worker processes, one protocol for all: the vector environment's, the population rollout's, the critic's.

A `Worker` is a process and the caller's end of a pipe to it. The caller sends requests, `(method, arguments)`,
and reads the replies in order; a worker answers each with `getattr(server, method)(*arguments)` (`serve`,
`answer`). A worker that raises sends a `Failure` with its traceback text instead and exits: the caller's next
read raises a `WorkerError` carrying it, and so does a worker that died without one (killed, out of memory,
crashed in C), found by polling that it is alive rather than waiting forever. `stop` ends workers: `None` asks
each to return, then whichever is still running after a grace period is terminated.

Hot loops add their own fast path beside the pipe: `rl.envs.vector` steps its workers through shared memory
and semaphores, and uses the pipe only for what is rare (states at checkpoints, a failure, the stop); a
worker waiting on something other than its pipe is woken by the `wake` callable given to its `Worker`.
Processes start with 'forkserver' (its server imports dm_control and torch once, then forks workers in a
fraction of a second; plain fork is unsafe once torch is loaded), or 'spawn' where there is no forkserver.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing import forkserver
from multiprocessing.connection import Connection
from multiprocessing.context import BaseContext
from typing import Any, NoReturn

__all__ = ["POLL_S", "PRELOAD", "STOP", "Worker", "WorkerError", "answer", "collect_failures", "process_context", "serve",
           "stop"]

POLL_S = 1.0  # how often a waiting process checks that the other side is still alive
PRELOAD = ("rl.envs.vector",)  # what a forkserver imports before forking: the environments, dm_control and torch
STOP = None  # the request that ends a worker's `serve`
_GONE = object()  # what `Worker._receive` returns for a worker that exited without a message
_BROKEN = (BrokenPipeError, ConnectionResetError, EOFError, OSError)


@dataclass(frozen=True)
class Failure:
    """What a failed worker sends back: its exception's traceback."""

    traceback: str


class WorkerError(RuntimeError):
    """A worker failed (its traceback follows) or stopped without saying why (its exit code follows).

    Examples:
        >>> from rl.workers import Worker, WorkerError, process_context, serve, stop
        >>> worker = Worker(process_context("spawn"), serve, ({},), "dict-worker", "dict worker")
        >>> worker.request("__getitem__", "missing")
        >>> try:
        ...     worker.reply()
        ... except WorkerError as error:
        ...     lines = str(error).splitlines()
        >>> lines[0], lines[1], lines[-1]
        ('dict worker failed:', 'Traceback (most recent call last):', "KeyError: 'missing'")
        >>> stop([worker])
    """


def process_context(start_method: str = "forkserver", preload: Sequence[str] = PRELOAD,
                    start: bool = False) -> BaseContext:
    """The start context for worker processes.

    A forkserver (spawn where there is none) preloads the modules `preload`, so each worker forks with dm_control and torch
    already imported.

    The server is one per process and imports what the first start asks for. It starts with the first process
    it forks, which waits for its imports (~1.5 s); `start` starts it now instead, so that its imports overlap
    the caller's own work.

    Args:
        start_method: 'forkserver' (spawn where there is none), 'spawn' or 'fork'.
        preload: The modules a forkserver imports before forking.
        start: Start the forkserver now.

    Returns:
        The multiprocessing context to give `Worker`.

    Examples:
        >>> from rl.workers import process_context
        >>> process_context().get_start_method(), process_context("spawn").get_start_method()
        ('forkserver', 'spawn')
    """
    if start_method == "forkserver" and "forkserver" not in mp.get_all_start_methods():
        start_method = "spawn"
    context = mp.get_context(start_method)
    if start_method == "forkserver":
        context.set_forkserver_preload(list(preload))
        if start:
            forkserver.ensure_running()
    return context


def _main(conn: Connection, target: Callable[..., None], arguments: tuple[Any, ...]) -> None:
    """A worker process: `target(conn, *arguments)`, its exception sent back as a `Failure`."""
    try:
        target(conn, *arguments)
    except (EOFError, KeyboardInterrupt):
        pass  # the caller went away or is stopping: nothing to report
    except Exception:
        with contextlib.suppress(*_BROKEN):
            conn.send(Failure(traceback.format_exc()))
    finally:
        conn.close()


def answer(conn: Connection, server: object) -> bool:
    """Answer one request with `server`'s method; False when the request is `STOP`.

    For a worker's own loop, when it waits on something besides its pipe (as `rl.envs.vector`'s do).

    Args:
        conn: The worker's end of the pipe.
        server: The object whose methods answer.

    Returns:
        Whether to go on answering.

    Examples:
        >>> from multiprocessing import Pipe
        >>> from rl.workers import STOP, answer
        >>> caller, worker = Pipe()
        >>> caller.send(("upper", ()))
        >>> answer(worker, "swim"), caller.recv()
        (True, 'SWIM')
        >>> caller.send(STOP)
        >>> answer(worker, "swim")
        False
    """
    request = conn.recv()
    if request is STOP:
        return False
    method, arguments = request
    conn.send(getattr(server, method)(*arguments))
    return True


def serve(conn: Connection, server: object) -> None:
    """Answer requests with `server`'s methods, in order, until `STOP`.

    A `Worker`'s target: `Worker(context, serve, (server,), ...)` serves a picklable object's methods.

    Args:
        conn: The worker's end of the pipe.
        server: The object whose methods answer.

    Examples:
        >>> from multiprocessing import Pipe
        >>> from rl.workers import STOP, serve
        >>> caller, worker = Pipe()
        >>> for request in [("get", ("a",)), ("__len__", ()), STOP]:
        ...     caller.send(request)
        >>> serve(worker, {"a": 1, "b": 2})
        >>> caller.recv(), caller.recv()
        (1, 2)
    """
    while answer(conn, server):
        pass


class Worker:
    """A process running `target(conn, *arguments)` in `context`, and this end of its pipe.

    `what` names the worker in errors ("population worker failed: ..."); `wake`, if given, runs after each
    message sent, for a worker that waits on something other than its pipe.

    Args:
        context: The start context (`process_context`).
        target: The worker's function, `target(conn, *arguments)`, importable by name (`serve`, or a module's own).
        arguments: Its further arguments, picklable.
        name: The process's name.
        what: The worker's name in errors.
        wake: Runs after each message sent.

    Examples:
        >>> from rl.workers import Worker, process_context, serve, stop
        >>> worker = Worker(process_context("spawn"), serve, ({"a": 1, "b": 2},), "dict-worker", "dict worker")
        >>> worker.request("get", "a")
        >>> worker.request("get", "b")
        >>> worker.reply(), worker.reply()
        (1, 2)
        >>> stop([worker])
        >>> worker.process.exitcode
        0
    """

    def __init__(self, context: BaseContext, target: Callable[..., None], arguments: tuple[Any, ...], name: str,
                 what: str, wake: Callable[[], None] | None = None):
        self.what, self._wake = what, wake
        self.conn, theirs = context.Pipe()
        self.process = context.Process(target=_main, args=(theirs, target, arguments), name=name, daemon=True)
        self.process.start()
        theirs.close()

    def request(self, method: str, *arguments: Any) -> None:
        """Send a request; its reply comes from `reply`, after those of the requests sent before it.

        Args:
            method: The server's method to call.
            *arguments: Its arguments, picklable.

        Raises:
            WorkerError: The worker has exited (its traceback or exit code).
        """
        self._send((method, arguments))

    def reply(self) -> Any:
        """The next reply; a `WorkerError` if the worker failed or stopped instead.

        Returns:
            The oldest unread request's answer.

        Raises:
            WorkerError: The worker failed (its traceback) or stopped (its exit code).
        """
        message = self._receive()
        if message is _GONE or isinstance(message, Failure):
            _raise_failures([self], [message])
        return message

    def _send(self, message: object) -> None:
        try:
            self.conn.send(message)
        except _BROKEN:  # it has exited: report why, skipping any replies still in the pipe
            while (reply := self._receive()) is not _GONE and not isinstance(reply, Failure):
                pass
            _raise_failures([self], [reply])
        if self._wake is not None:
            self._wake()

    def _receive(self) -> Any:
        """The next message (a reply or a `Failure`), or `_GONE` if the worker exited without one."""
        while not self.conn.poll(POLL_S):
            if not self.process.is_alive() and not self.conn.poll():
                return _GONE
        try:
            return self.conn.recv()
        except _BROKEN:
            return _GONE

    def _report(self, message: object) -> str:
        """What went wrong: the traceback in `message` if it is a `Failure`, else how the process ended."""
        if isinstance(message, Failure):
            return message.traceback
        self.process.join(POLL_S)
        return f"{self.process.name} exited with code {self.process.exitcode}"


def _raise_failures(workers: Sequence[Worker], messages: Sequence[object]) -> NoReturn:
    """Raise one `WorkerError` for `workers`, each with what it sent last (a `Failure`, or `_GONE`)."""
    verb = "failed" if any(isinstance(message, Failure) for message in messages) else "stopped"
    reports = [worker._report(message) for worker, message in zip(workers, messages, strict=True)]
    raise WorkerError(f"{workers[0].what} {verb}:\n" + "\n".join(reports))


def collect_failures(workers: Sequence[Worker]) -> NoReturn:
    """Raise one `WorkerError` for `workers`, which have failed or died: each one's traceback or exit.

    For a fast path beside the pipe that has learnt of a failure some other way (`rl.envs.vector`'s failure bytes).

    Args:
        workers: The failed workers.

    Returns:
        Never: it raises.

    Raises:
        WorkerError: Always, with each worker's report.

    Examples:
        >>> from rl.workers import Worker, WorkerError, collect_failures, process_context, serve, stop
        >>> worker = Worker(process_context("spawn"), serve, ({},), "dict-worker", "dict worker")
        >>> worker.request("pop", "missing")
        >>> worker.process.join()  # it failed and exited
        >>> try:
        ...     collect_failures([worker])
        ... except WorkerError as error:
        ...     lines = str(error).splitlines()
        >>> lines[0], lines[-1]
        ('dict worker failed:', "KeyError: 'missing'")
        >>> stop([worker])
    """
    _raise_failures(workers, [worker._receive() for worker in workers])


def stop(workers: Sequence[Worker], timeout: float = 5.0) -> None:
    """End the workers: ask them all to stop, wait up to `timeout` for each, terminate whichever still runs.

    Safe for workers that have already exited, and to call twice.

    Args:
        workers: The workers.
        timeout: Seconds to wait for each before terminating it.

    Examples:
        >>> from rl.workers import Worker, process_context, serve, stop
        >>> worker = Worker(process_context("spawn"), serve, ([],), "list-worker", "list worker")
        >>> stop([worker])
        >>> worker.process.exitcode  # it returned on the stop request
        0
        >>> stop([worker])  # a second time: nothing to do
    """
    for worker in workers:
        if worker.process.is_alive():
            with contextlib.suppress(WorkerError, *_BROKEN):
                worker._send(STOP)
    for worker in workers:
        worker.process.join(timeout)
        if worker.process.is_alive():
            worker.process.terminate()
            worker.process.join()
        worker.conn.close()
