"""Warm workers: a child forked once that makes its GL context, then serves job after job.

A child per job (shaderlab.sandbox.job) pays the driver's start and a first EGL context for
every spec or graded part (~0.1 s); a worker pays them once, and with ``start`` called early,
while the parent still loads the spec. Jobs and results travel as pickles over two pipes, each
message a length-prefixed frame.

Limits stay those of a child per job, counted from each job's start:

- CPU time: the parent reads the worker's CPU time (all its threads) from /proc when it hands a
  job over and kills the worker (its process group: its helpers too) at that plus the limit; in
  the worker, RLIMIT_CPU is re-armed for each job at the time used so far plus the limit plus a
  second, the kernel's net for a parent that cannot run.
- data: RLIMIT_DATA is set to the job's limit while it runs; a worker whose VmData grew more than
  RECYCLE_GROWTH past its warm start leaves after sending its result, and a fresh one serves the
  next job.
- the wall-clock backstop, death with the parent (PR_SET_PDEATHSIG, from the thread that forked
  it: a pool forks from the thread that outlives its jobs), and the same ChildFailure messages
  (shaderlab.sandbox.job's classification of how a child ended).

A worker that was killed at a limit, crashed, ran out of memory or raised outside the job's own
errors is not reused: the next job gets a fresh worker. Between jobs the worker calls its
``reset`` hook (the GL objects of one job must not reach the next).

Hooks are named ``"module:function"`` and imported in the worker, so that a parent which forks
its worker first (``shaderlab check`` of one spec) does not wait for those imports itself.
"""
from __future__ import annotations

import importlib
import math
import os
import pickle
import queue
import resource
import select
import time
from collections.abc import Callable
from typing import Any, TypeVar

from shaderlab.sandbox import fork, job

T = TypeVar("T")

RECYCLE_GROWTH = 256 << 20  # bytes of VmData a worker may gain over its warm start
_HEADER_BYTES = 9  # a frame: 8 bytes of length, 1 of flags, then the pickle
_RETIRING = 1  # flag of a result frame: the worker leaves after this job
_CHUNK = 1 << 20


def _call(hook: str | None) -> None:
    if hook:
        module, _, name = hook.partition(":")
        getattr(importlib.import_module(module), name)()


def _frame(payload: bytes, flags: int = 0) -> bytes:
    return len(payload).to_bytes(8, "little") + bytes([flags]) + payload


def _read_exactly(fd: int, size: int) -> bytes | None:
    chunks: list[bytes] = []
    while size:
        chunk = os.read(fd, min(size, _CHUNK))
        if not chunk:
            return None
        chunks.append(chunk)
        size -= len(chunk)
    return b"".join(chunks)


def _complete(received: bytearray) -> bool:
    return len(received) >= _HEADER_BYTES and len(received) >= _HEADER_BYTES + int.from_bytes(received[:8], "little")


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


# -- the worker's side -------------------------------------------------------------------------

def _serve(job_fd: int, result_fd: int, warm: str | None, reset: str | None) -> None:  # pragma: no cover
    try:
        _call(warm)
    except BaseException:  # noqa: BLE001 - the first job meets the same failure and reports it
        pass
    baseline = fork.data_bytes(os.getpid())
    while True:
        header = _read_exactly(job_fd, _HEADER_BYTES)
        if header is None:
            os._exit(0)
        request = _read_exactly(job_fd, int.from_bytes(header[:8], "little"))
        if request is None:
            os._exit(0)
        reply = _run_request(request)
        retiring = False
        try:
            _call(reset)
        except BaseException:  # noqa: BLE001 - a worker that cannot clean up is not reused
            retiring = True
        retiring = retiring or fork.data_bytes(os.getpid()) > baseline + RECYCLE_GROWTH
        _write_all(result_fd, _frame(reply, _RETIRING if retiring else 0))
        if retiring:
            os._exit(0)


def _run_request(request: bytes) -> bytes:  # pragma: no cover - runs in the worker
    try:
        func, args, cpu_seconds, memory = pickle.loads(request)
    except BaseException as error:  # noqa: BLE001 - a job that does not unpickle here
        return pickle.dumps(("error", f"cannot receive the job: {job.one_line(error)}"))
    _arm(cpu_seconds, memory)
    return job.message(func, args)


def _arm(cpu_seconds: float | None, memory: int | None) -> None:  # pragma: no cover
    """This job's limits: RLIMIT_CPU a second past the parent's kill, counted from now, and
    RLIMIT_DATA at the job's limit (soft limits only: the next job may need them raised)."""
    hard_cpu = resource.getrlimit(resource.RLIMIT_CPU)[1]
    if cpu_seconds is None:
        resource.setrlimit(resource.RLIMIT_CPU, (hard_cpu, hard_cpu))
    else:
        usage = resource.getrusage(resource.RUSAGE_SELF)
        soft = math.ceil(usage.ru_utime + usage.ru_stime + cpu_seconds) + 1
        resource.setrlimit(resource.RLIMIT_CPU, (_below(soft, hard_cpu), hard_cpu))
    hard_data = resource.getrlimit(resource.RLIMIT_DATA)[1]
    soft_data = hard_data if memory is None else _below(memory, hard_data)
    resource.setrlimit(resource.RLIMIT_DATA, (soft_data, hard_data))


def _below(wanted: int, hard: int) -> int:
    return wanted if hard == resource.RLIM_INFINITY else min(wanted, hard)


# -- the parent's side -------------------------------------------------------------------------

_unreaped: list[int] = []  # workers killed and not waited for (Worker.stop(wait=False))


def reap_stopped() -> None:
    """Reap the stopped workers that have ended since."""
    for pid in list(_unreaped):
        try:
            found, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            found = pid
        if found:
            _unreaped.remove(pid)


class Worker:
    """One warm child and the pipes to it; not thread-safe (a Workers pool hands it out)."""

    def __init__(self, warm: str | None = None, reset: str | None = None) -> None:
        self.warm, self.reset = warm, reset
        self.pid = 0  # 0: no worker running
        self._job_fd = self._result_fd = -1

    @property
    def alive(self) -> bool:
        return self.pid != 0

    def start(self) -> None:
        """Fork the worker now (it warms up while this process goes on)."""
        if self.alive:
            return
        reap_stopped()
        parent = os.getpid()
        with fork.FORK_LOCK:
            job_read, job_write = os.pipe()
            result_read, result_write = os.pipe()
            pid = os.fork()
            if pid == 0:  # pragma: no cover - the child's coverage is not collected
                os.close(job_write)
                os.close(result_read)
                self._child(parent, job_read, result_write)
            os.close(job_read)
            os.close(result_write)
        os.set_blocking(job_write, False)
        self.pid, self._job_fd, self._result_fd = pid, job_write, result_read

    def _child(self, parent: int, job_fd: int, result_fd: int) -> None:  # pragma: no cover
        try:
            fork.become_child(parent, own_group=True)
            _serve(job_fd, result_fd, self.warm, self.reset)
        except BaseException:  # noqa: BLE001 - the parent sees the worker end
            pass
        os._exit(fork.EXIT_FAILED)

    def stop(self, wait: bool = True) -> None:
        """End the worker (and its helpers) and reap it; with ``wait`` False, reap it later
        (the kernel takes ~0.1 s to tear down a process that holds a GL context)."""
        if not self.alive:
            return
        fork.kill(self.pid)
        if wait:
            self._forget()
            return
        os.close(self._job_fd)
        os.close(self._result_fd)
        _unreaped.append(self.pid)
        self.pid = 0

    def _forget(self) -> tuple[int, float]:
        os.close(self._job_fd)
        os.close(self._result_fd)
        status = fork.reap(self.pid)
        self.pid = 0
        return status

    def submit(self, func: Callable[..., T], args: tuple[Any, ...], timeout: float,
               memory_limit: int | None) -> Callable[[], T | job.ChildFailure]:
        """Hand ``func(*args)`` over now; the returned call waits (on any thread) for the outcome,
        exactly as job.start_isolated's does. ``func`` and ``args`` must pickle."""
        payload = _frame(pickle.dumps((func, args, timeout, memory_limit), pickle.HIGHEST_PROTOCOL))
        self.start()
        started_cpu = fork.process_cpu_seconds(self.pid)
        started = time.monotonic()
        fork.count_running(1)
        sent = self._send(payload)

        def wait() -> T | job.ChildFailure:
            try:
                ended = self._wait(payload[sent:], fork.Limits(timeout, memory_limit), started_cpu, started)
            finally:
                fork.count_running(-1)
            outcome: T | job.ChildFailure = job.outcome(ended, timeout, memory_limit)
            if isinstance(outcome, job.ChildFailure) and self.alive:
                self.stop()  # a Python error or a MemoryError in the job: a fresh worker next
            return outcome
        return wait

    def _send(self, data: bytes) -> int:
        """Write what the pipe takes now; a dead worker takes everything (its end shows next)."""
        try:
            return os.write(self._job_fd, data)
        except BlockingIOError:
            return 0
        except BrokenPipeError:
            return len(data)

    def _wait(self, unsent: bytes, limits: fork.Limits, started_cpu: float, started: float) -> fork.Ended:
        received = bytearray()
        peak = 0
        done = False
        try:
            while True:
                moved = self._poll(unsent, received)
                if moved is None:
                    if limits.memory is not None:
                        peak = max(peak, fork.data_bytes(self.pid))
                    killed = self._over_limit(limits, started_cpu, started)
                    if killed is not None:
                        fork.kill(self.pid)
                        done = True
                        return self._ended(killed, started_cpu, started, peak)
                    continue
                unsent, closed = moved
                if _complete(received):
                    done = True
                    return self._answered(bytes(received), started_cpu, started, peak)
                if closed:  # the worker died
                    done = True
                    return self._ended(None, started_cpu, started, peak)
        finally:
            if not done and self.alive:  # interrupted here (Ctrl-C): the job must not run on
                self.stop()

    def _poll(self, unsent: bytes, received: bytearray) -> tuple[bytes, bool] | None:
        """One tick: write what fits of the job, read what came; None if nothing moved, else
        (what is still unsent, whether the worker's end of the pipe closed)."""
        poller = select.poll()
        poller.register(self._result_fd, select.POLLIN | select.POLLHUP)
        if unsent:
            poller.register(self._job_fd, select.POLLOUT)
        events = poller.poll(fork.TICK_SECONDS * 1000)
        if not events:
            return None
        closed = False
        for fd, _ in events:
            if fd == self._job_fd:
                unsent = unsent[self._send(unsent):]
                continue
            chunk = os.read(self._result_fd, _CHUNK)
            if chunk:
                received += chunk
            else:
                closed = True
        return unsent, closed

    def _over_limit(self, limits: fork.Limits, started_cpu: float, started: float) -> str | None:
        if limits.cpu_seconds is None:
            return None
        if fork.process_cpu_seconds(self.pid) - started_cpu >= limits.cpu_seconds:
            return fork.CPU
        if time.monotonic() - started >= fork.backstop_seconds(limits.cpu_seconds):
            return fork.WALL
        return None

    def _answered(self, received: bytes, started_cpu: float, started: float, peak: int) -> fork.Ended:
        cpu = fork.process_cpu_seconds(self.pid) - started_cpu
        if received[8] & _RETIRING:
            self._forget()
        return fork.Ended(received[_HEADER_BYTES:], 0, cpu, time.monotonic() - started, peak, None)

    def _ended(self, killed: str | None, started_cpu: float, started: float, peak: int) -> fork.Ended:
        status, cpu = self._forget()
        return fork.Ended(b"", status, cpu - started_cpu, time.monotonic() - started, peak, killed)


class Workers:
    """A pool of ``count`` warm workers; ``submit`` waits for an idle one. With this process
    holding a GL context (job.forbid_fork), or a job that does not pickle, the job runs as
    job.start_isolated runs it."""

    def __init__(self, count: int = 1, warm: str | None = None, reset: str | None = None) -> None:
        self._all = [Worker(warm, reset) for _ in range(max(1, count))]
        self._idle: queue.SimpleQueue[Worker] = queue.SimpleQueue()
        for worker in self._all:
            self._idle.put(worker)

    def start(self) -> None:
        """Fork every worker now, from this thread (they die when it ends)."""
        if job.fork_forbidden() is None:
            for worker in self._all:
                worker.start()

    def submit(self, func: Callable[..., T], args: tuple[Any, ...], *, timeout: float = job.DEFAULT_TIMEOUT,
               memory_limit: int | None = job.DEFAULT_MEMORY_LIMIT) -> Callable[[], T | job.ChildFailure]:
        if job.fork_forbidden() is not None:
            return job.start_isolated(func, args, timeout=timeout, memory_limit=memory_limit)
        worker = self._idle.get()
        try:
            wait = worker.submit(func, args, timeout, memory_limit)
        except (pickle.PicklingError, TypeError, AttributeError):
            self._idle.put(worker)
            return job.start_isolated(func, args, timeout=timeout, memory_limit=memory_limit)
        except BaseException:
            self._idle.put(worker)
            raise

        def result() -> T | job.ChildFailure:
            try:
                return wait()
            finally:
                self._idle.put(worker)
        return result

    def run(self, func: Callable[..., T], args: tuple[Any, ...], *, timeout: float = job.DEFAULT_TIMEOUT,
            memory_limit: int | None = job.DEFAULT_MEMORY_LIMIT) -> T | job.ChildFailure:
        """job.run_isolated on a worker of this pool."""
        return self.submit(func, args, timeout=timeout, memory_limit=memory_limit)()

    @property
    def pids(self) -> list[int]:
        return [worker.pid for worker in self._all if worker.alive]

    def close(self, wait: bool = True) -> None:
        """End every worker; ``wait`` False: without waiting for the kernel to tear them down
        (a command about to exit: init reaps them), reaped by the next pool's start otherwise."""
        for worker in self._all:
            worker.stop(wait)

    def __enter__(self) -> Workers:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()
