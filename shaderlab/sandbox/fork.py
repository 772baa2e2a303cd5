"""The one way shaderlab starts a child: fork this process, limit the child, and wait for its bytes.

Both strategies (shaderlab.sandbox.job and shaderlab.sandbox.batch) stand on this. Forking the
process that already imported everything costs about a millisecond (copy-on-write), where a
forkserver or a fresh interpreter costs an import of numpy and the checker per child; it also
leaves nothing behind: no server process, no resource tracker, no socket folder in $TMPDIR.

Every child dies with its parent, whatever ends the parent (SIGTERM, SIGKILL, a crash): right
after the fork it asks the kernel for SIGKILL when the thread that forked it ends
(PR_SET_PDEATHSIG), then checks that this parent is still the one that forked it (it could have
died in between, and the request would then wait for the wrong process).

Limits: CPU time, not the wall clock, is what a child is allowed, so contention (``grade -j 40``
on 2 cores, or other work on the machine) cannot turn a correct shader into a timeout. The
parent reads the child's CPU time (all its threads: llvmpipe shades on several) from /proc while
it waits and kills it at the limit; RLIMIT_CPU, a second later, is the kernel's own net for a
parent that cannot run. A wall-clock backstop, generous and scaled by the work sharing the
cores, ends a child that uses no CPU at all (a sleep, a deadlock). RLIMIT_DATA caps the heap.

This module is on lint's path: it imports nothing heavy (no multiprocessing, no dataclasses).
"""
from __future__ import annotations

import ctypes
import math
import os
import resource
import select
import signal
import threading
import time
from collections.abc import Callable

_PR_SET_PDEATHSIG = 1  # linux/prctl.h
TICK_SECONDS = 0.02  # how often the parent looks at a waiting child's CPU time and data size
_REAP_SECONDS = 5.0  # after SIGKILL, how long to wait for the kernel to end the child
_CLOCK_TICKS = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
# The wall-clock backstop: this many times the CPU limit, times the runnable work per core, plus
# a start-up grace (a fresh interpreter, a first GL context). Only a child that hardly runs
# (a sleep, a deadlock) reaches it; a busy one meets its CPU limit first.
BACKSTOP_FACTOR = 4.0
BACKSTOP_GRACE_SECONDS = 10.0
MAX_CPU_SECONDS = 86400.0  # a limit past a day is a typo (and inf would overflow RLIMIT_CPU)


def cpu_seconds(text: str) -> float:
    """A CPU-time limit as given on a command line; ValueError with the user's message if it is
    not a positive number of seconds, at most MAX_CPU_SECONDS."""
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"'{text}' is not a number of seconds") from None
    if not 0 < value <= MAX_CPU_SECONDS:
        raise ValueError(f"'{text}' is not a number of seconds in (0, {MAX_CPU_SECONDS:.0f}]")
    return value
EXIT_FAILED = 70  # the child's own work raised: the strategy decides what that means

CPU = "cpu"  # why a child was ended: its CPU time reached the limit
WALL = "wall"  # ... it was still running at the wall-clock backstop

# pipe() and fork() under one lock: a child forked on another thread in between would hold the
# write end of this child's pipe, and the parent would not see this child's end until that one's.
FORK_LOCK = threading.Lock()
_running = 0  # children started and not yet waited for (the load that scales the backstop)


class Limits:
    """What one child may use: CPU seconds, bytes of data (RLIMIT_DATA), both None for none."""

    __slots__ = ("cpu_seconds", "memory")

    def __init__(self, cpu_seconds: float | None, memory: int | None) -> None:
        self.cpu_seconds = cpu_seconds
        self.memory = memory


class Ended:
    """A child's end: the bytes it wrote, its wait status, its CPU seconds, the peak data size
    seen, and ``killed`` (CPU or WALL) when the parent ended it at a limit."""

    __slots__ = ("data", "status", "cpu_seconds", "wall_seconds", "peak_data", "killed")

    def __init__(self, data: bytes, status: int, cpu_seconds: float, wall_seconds: float,
                 peak_data: int, killed: str | None) -> None:
        self.data, self.status, self.cpu_seconds = data, status, cpu_seconds
        self.wall_seconds, self.peak_data, self.killed = wall_seconds, peak_data, killed

    @property
    def succeeded(self) -> bool:
        return self.killed is None and os.WIFEXITED(self.status) and os.WEXITSTATUS(self.status) == 0

    @property
    def signal(self) -> int | None:
        return os.WTERMSIG(self.status) if os.WIFSIGNALED(self.status) else None


class Child:
    __slots__ = ("pid", "read_fd", "limits", "started", "own_group")

    def __init__(self, pid: int, read_fd: int, limits: Limits, own_group: bool) -> None:
        self.pid, self.read_fd, self.limits, self.own_group = pid, read_fd, limits, own_group
        self.started = time.monotonic()


def cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def die_with_parent(parent: int) -> None:
    """In a new child: SIGKILL when the forking thread ends; exit now if it already has."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        pass  # not Linux: the limits still apply while the parent lives
    if os.getppid() != parent:
        os._exit(EXIT_FAILED)


def apply_limits(limits: Limits) -> None:
    """Lower this process's limits to ``limits``; never raise one (a child of a limited child
    keeps the tighter limit it inherited)."""
    if limits.cpu_seconds is not None:
        # whole seconds, a second past the parent's own kill: the kernel's net, not the limit
        soft = math.ceil(limits.cpu_seconds) + 1
        _lower(resource.RLIMIT_CPU, soft, soft + 1)
    if limits.memory is not None:
        _lower(resource.RLIMIT_DATA, limits.memory, limits.memory)


def _lower(which: int, soft: int, hard: int) -> None:
    hard = lowered_limit(which, hard)
    resource.setrlimit(which, (min(lowered_limit(which, soft, soft=True), hard), hard))


def lowered_limit(which: int, wanted: int, soft: bool = False) -> int:
    """``wanted``, or this process's own limit (hard, or ``soft``) where that is lower."""
    current = resource.getrlimit(which)[0 if soft else 1]
    return wanted if current == resource.RLIM_INFINITY else min(wanted, current)


def start(work: Callable[[], bytes], limits: Limits, *, own_group: bool = True) -> Child:
    """Fork a child that runs ``work()`` under ``limits`` and writes what it returns to a pipe;
    it leaves with os._exit (no Python clean-up of the parent's state), EXIT_FAILED if ``work``
    raised. ``own_group``: its own process group, so that a kill takes its helpers along."""
    global _running
    parent = os.getpid()
    with FORK_LOCK:
        read_fd, write_fd = os.pipe()
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child's coverage is not collected
            os.close(read_fd)
            _run_child(work, limits, own_group, parent, write_fd)
        os.close(write_fd)  # before the next fork: only this child may hold the write end
        _running += 1
    return Child(pid, read_fd, limits, own_group)


def count_running(change: int) -> None:
    """A child that is not started and finished here (a worker between jobs is not running)."""
    global _running
    with FORK_LOCK:
        _running += change


def adopt(pid: int, read_fd: int, limits: Limits) -> Child:
    """A child started otherwise (a fresh interpreter that limits itself as _run_child does),
    to wait for with finish."""
    global _running
    with FORK_LOCK:
        _running += 1
    return Child(pid, read_fd, limits, own_group=True)


def become_child(parent: int, own_group: bool) -> None:
    """In a child just forked under FORK_LOCK: free the lock (copied held: the child's own
    forks need it), its own process group if ``own_group``, and death with ``parent``."""
    global FORK_LOCK, _running
    FORK_LOCK, _running = threading.Lock(), 0
    if own_group:
        os.setpgid(0, 0)
    die_with_parent(parent)


def _run_child(work: Callable[[], bytes], limits: Limits, own_group: bool, parent: int,
               write_fd: int) -> None:
    code = 0
    try:
        become_child(parent, own_group)
        apply_limits(limits)
        data = work()
        with os.fdopen(write_fd, "wb") as pipe:
            pipe.write(data)
    except BaseException:  # noqa: BLE001 - whatever failed, the parent sees the status
        code = EXIT_FAILED
    os._exit(code)


def backstop_seconds(cpu_seconds: float) -> float:
    """The wall-clock backstop for a CPU limit: longer the more runnable work shares the cores,
    our own children or anyone's (the load average)."""
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = 0.0
    share = max(1.0, _running / cores(), load / cores())
    return BACKSTOP_GRACE_SECONDS + BACKSTOP_FACTOR * cpu_seconds * share


def finish(child: Child, watch_data: bool = False) -> Ended:
    """Read the child's bytes to the end, enforcing its limits, and reap it."""
    global _running
    chunks: list[bytes] = []
    peak = 0
    killed: str | None = None
    done = False
    try:
        poller = select.poll()
        poller.register(child.read_fd, select.POLLIN | select.POLLHUP)
        while True:
            if poller.poll(TICK_SECONDS * 1000):
                chunk = os.read(child.read_fd, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
                continue
            if watch_data:
                peak = max(peak, data_bytes(child.pid))
            killed = _over_limit(child)
            if killed is not None:
                kill(child.pid, child.own_group)
                break
        done = True
    finally:
        if not done:  # interrupted here (Ctrl-C): the child must not run on
            kill(child.pid, child.own_group)
        os.close(child.read_fd)
        status, cpu = reap(child.pid, child.own_group)
        with FORK_LOCK:
            _running -= 1
    return Ended(b"".join(chunks), status, cpu, time.monotonic() - child.started, peak, killed)


def _over_limit(child: Child) -> str | None:
    cpu_limit = child.limits.cpu_seconds
    if cpu_limit is None:
        return None
    if process_cpu_seconds(child.pid) >= cpu_limit:
        return CPU
    if time.monotonic() - child.started >= backstop_seconds(cpu_limit):
        return WALL
    return None


def kill(pid: int, own_group: bool = True) -> None:
    """SIGKILL a child (its process group with ``own_group``: its helpers too)."""
    try:
        if own_group:
            os.killpg(pid, signal.SIGKILL)
        else:
            os.kill(pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        try:
            os.kill(pid, signal.SIGKILL)  # it had not made its group yet
        except ProcessLookupError:
            pass


def reap(pid: int, own_group: bool = True) -> tuple[int, float]:
    """Wait for a child (SIGKILL it if it outlives its pipe for long): (status, CPU seconds)."""
    deadline = time.monotonic() + _REAP_SECONDS
    while True:
        found, status, usage = os.wait4(pid, os.WNOHANG)
        if found:
            return status, usage.ru_utime + usage.ru_stime
        if time.monotonic() > deadline:
            kill(pid, own_group)
            _, status, usage = os.wait4(pid, 0)
            return status, usage.ru_utime + usage.ru_stime
        time.sleep(0.001)


def process_cpu_seconds(pid: int) -> float:
    """User + system time of all the child's threads so far (/proc/PID/stat fields 14 and 15)."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            fields = stat.read().rpartition(b")")[2].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / _CLOCK_TICKS


def data_bytes(pid: int) -> int:
    """The child's VmData (what RLIMIT_DATA caps), 0 once it is gone."""
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmData:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0
