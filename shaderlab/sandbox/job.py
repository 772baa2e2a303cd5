"""Run untrusted work (a student's shader on the GPU, glslang on a student's file) in a child.

A shader can loop for hours on llvmpipe (each loop is capped at 65,535 iterations, nested loops
are not), crash the driver or allocate without bound; a 31-line macro bomb takes glslang over
4 GB. The child is forked from this process (shaderlab.sandbox.fork: it dies with its parent),
gets its own process group, a CPU-time limit, an RLIMIT_DATA cap and a wall-clock backstop;
whatever happens, the parent gets a value back: the result, the child's ShaderlabError
re-raised, or a ChildFailure saying which limit was hit or why the child died.

A process that made a GL context itself (in-process runs: tests, benchmarks) cannot fork a
child that makes another: the copy holds the parent's context and its objects, without the
driver's threads. Such a process starts a fresh interpreter for each child instead (slower,
the same limits and messages); shaderlab.execute calls ``forbid_fork`` when it makes a context.

RLIMIT_DATA, not RLIMIT_AS: llvmpipe maps ~600 MiB of libraries and thread stacks before the
first draw (VmSize 1.0 GiB for a million fragment cases with only ~0.45 GiB of data), and more
on machines with more cores, so an address-space cap either breaks normal shaders or is loose.
RLIMIT_DATA counts the heap and private anonymous mappings: what a runaway allocation grows.
Python code hitting it raises MemoryError; Mesa often segfaults on the failed malloc instead, so
the parent samples the child's VmData while it waits and calls a crash near the limit "memory".
"""
from __future__ import annotations

import importlib
import os
import pickle
import signal
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from shaderlab.errors import ShaderlabError
from shaderlab.sandbox import fork

T = TypeVar("T")

DEFAULT_TIMEOUT = 10.0  # seconds of the child's CPU time (--timeout)
DEFAULT_MEMORY_LIMIT = 2 << 30  # bytes of RLIMIT_DATA; a million fragment cases need ~0.45 GiB
_NEAR_LIMIT = 0.8  # a crash after the child's data reached this share of the limit is "memory"
_PRELOAD = ("numpy", "shaderlab.execute")

_forbidden: str | None = None  # why this process must not fork a GPU child


@dataclass(frozen=True)
class ChildFailure:
    reason: str  # "timeout", "crashed", "memory", "error"
    message: str  # one line for the report


def _gib(size: int) -> str:
    return f"{size / (1 << 30):.1f} GiB"


def preload(*modules: str) -> None:
    """Import ``modules`` here, once, so that every forked child starts with them loaded (with
    no bytecode cache, importing the checker costs ~0.3 s per child otherwise)."""
    for name in (*_PRELOAD, *modules):
        try:
            importlib.import_module(name)
        except ImportError:
            continue  # an optional module: the child imports what it needs or reports it


def fork_forbidden() -> str | None:
    """Why this process must not fork a child that makes a GL context, None if it may."""
    return _forbidden


def forbid_fork(reason: str) -> None:
    """From now on each child is a fresh interpreter: this process holds ``reason``."""
    global _forbidden
    _forbidden = reason


def one_line(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    return f"{type(error).__name__}: {text[0]}" if text else type(error).__name__


def message(func: Callable[..., Any], args: tuple[Any, ...]) -> bytes:
    """In the child: ``func(*args)``'s result or error, pickled for the parent."""
    try:
        reply: tuple[str, Any] = ("ok", func(*args))
    except MemoryError:
        reply = ("memory", None)
    except ShaderlabError as error:
        reply = ("shaderlab", (type(error), error.args, dict(vars(error))))
    except BaseException as error:  # noqa: BLE001 - a bug or driver exception: one line, no traceback
        reply = ("error", one_line(error))
    try:
        return pickle.dumps(reply, pickle.HIGHEST_PROTOCOL)
    except MemoryError:
        return pickle.dumps(("memory", None))
    except Exception as error:  # noqa: BLE001 - the result or error would not pickle
        import traceback  # a failure's path only: a GPU worker's parent never needs it

        traceback.print_exc()
        return pickle.dumps(("error", f"cannot send the result back: {one_line(error)}"))


def _rebuild(payload: tuple[type[ShaderlabError], tuple[Any, ...], dict[str, Any]]) -> ShaderlabError:
    """The child's error as the same class with the same attributes, so str() matches exactly."""
    cls, args, attributes = payload
    error = cls.__new__(cls)
    error.args = args
    error.__dict__.update(attributes)
    return error


def _signal_name(number: int) -> str:
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


def _memory_failure(memory_limit: int | None) -> ChildFailure:
    limit = _gib(memory_limit) if memory_limit is not None else "none"
    return ChildFailure("memory", f"ran out of memory (limit {limit})")


def _timeout_failure(ended: fork.Ended, timeout: float) -> ChildFailure:
    if ended.killed == fork.WALL:
        return ChildFailure("timeout", f"still running after {ended.wall_seconds:.1f} s of wall-clock time "
                                       f"(the backstop for its {timeout:.1f} s of CPU time)")
    return ChildFailure("timeout", f"exceeded the CPU-time limit of {timeout:.1f} s")


def outcome(ended: fork.Ended, timeout: float, memory_limit: int | None) -> Any:  # T | ChildFailure
    if ended.killed is not None:
        return _timeout_failure(ended, timeout)
    if ended.succeeded and ended.data:
        kind, value = pickle.loads(ended.data)
        if kind == "ok":
            return value
        if kind == "memory":
            return _memory_failure(memory_limit)
        if kind == "shaderlab":
            raise _rebuild(value)
        return ChildFailure("error", str(value))
    # RLIMIT_CPU, the kernel's net behind the parent's own watch: SIGXCPU comes from nothing
    # else (a parent starved on a loaded machine may see the child's end before its CPU time),
    # SIGKILL at the hard limit only with the CPU time spent.
    if ended.signal == signal.SIGXCPU or (ended.signal == signal.SIGKILL and ended.cpu_seconds >= timeout):
        return _timeout_failure(ended, timeout)
    # Mesa does not check every malloc: at the limit it often dies of SIGSEGV instead.
    if memory_limit is not None and ended.peak_data >= _NEAR_LIMIT * memory_limit:
        return _memory_failure(memory_limit)
    if ended.signal is not None:
        return ChildFailure("crashed", f"the GL driver crashed (signal {ended.signal}: {_signal_name(ended.signal)})")
    code = os.WEXITSTATUS(ended.status) if os.WIFEXITED(ended.status) else ended.status
    return ChildFailure("crashed", f"the child process exited with status {code} without a result")


def run_isolated(func: Callable[..., T], args: tuple[Any, ...], *, timeout: float = DEFAULT_TIMEOUT,
                 memory_limit: int | None = DEFAULT_MEMORY_LIMIT) -> T | ChildFailure:
    """``func(*args)`` in a child limited to ``timeout`` seconds of CPU time and ``memory_limit``
    bytes of data; ``func`` must be a top-level importable function (a fresh interpreter may
    have to import it). A ShaderlabError raised in the child is raised here, the same class and
    message."""
    return start_isolated(func, args, timeout=timeout, memory_limit=memory_limit)()


def start_isolated(func: Callable[..., T], args: tuple[Any, ...], *, timeout: float = DEFAULT_TIMEOUT,
                   memory_limit: int | None = DEFAULT_MEMORY_LIMIT) -> Callable[[], T | ChildFailure]:
    """run_isolated in two steps: the child starts now (fork before starting threads that work
    meanwhile), the returned call waits for it (on any thread) and gives the outcome. Call it:
    until then the child runs on, up to its limits."""
    limits = fork.Limits(timeout, memory_limit)
    if _forbidden is None:
        child = fork.start(lambda: message(func, args), limits)
    else:
        child = _spawn(func, args, limits)

    def wait() -> T | ChildFailure:
        ended = fork.finish(child, watch_data=memory_limit is not None)
        result: T | ChildFailure = outcome(ended, timeout, memory_limit)
        return result
    return wait


def _spawn(func: Callable[..., Any], args: tuple[Any, ...], limits: fork.Limits) -> fork.Child:
    """A fresh interpreter running spawned_main, given the job on its standard input."""
    import subprocess  # only a process holding a GL context spawns: check's parent never does

    read_fd, write_fd = os.pipe()
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    command = [sys.executable, "-c", "from shaderlab.sandbox.job import spawned_main; spawned_main()",
               str(os.getpid()), str(write_fd)]
    with fork.FORK_LOCK:  # no fork on another thread may copy write_fd
        process = subprocess.Popen(command, stdin=subprocess.PIPE, env=env, pass_fds=(write_fd,))
        os.close(write_fd)
    assert process.stdin is not None
    with process.stdin:
        pickle.dump((func, args, limits.cpu_seconds, limits.memory), process.stdin)
    process.returncode = 0  # fork.finish reaps it: Popen must not wait for it again
    return fork.adopt(process.pid, read_fd, limits)


def spawned_main() -> None:
    """The fresh interpreter's side of _spawn: limit itself as a forked child does, then run."""
    parent, write_fd = int(sys.argv[1]), int(sys.argv[2])
    os.setpgid(0, 0)
    fork.die_with_parent(parent)
    func, args, cpu_seconds, memory = pickle.load(sys.stdin.buffer)
    fork.apply_limits(fork.Limits(cpu_seconds, memory))
    with os.fdopen(write_fd, "wb") as pipe:
        pipe.write(message(func, args))
    os._exit(0)
