"""lint's children: plain-valued work forked all at once, None for a child that did not finish.

Each child is a copy-on-write fork of the caller (about a millisecond, nothing to import again);
it sends its result back through a pipe as marshal data (tuples, lists, strings, numbers, bools
and None), and leaves without running any Python clean-up. A child that crashes, or uses more
than its CPU time or data (glslang on a macro bomb), or hangs past the wall-clock backstop, is
ended and gives None; the caller redoes or reports that work (shaderlab.lint.shares).
"""
from __future__ import annotations

import marshal
import os
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from shaderlab.sandbox import fork

T = TypeVar("T")

# The limits of a child that compiles (and lints) untrusted files, and of the glslangValidator
# processes shaderlab.compile.process starts: far above what real shaders take (~0.1 s of CPU
# and ~100 MiB for a share of 100 files), far below what a pathological file costs (a 16-line
# macro bomb takes glslang past 5 GiB in three minutes).
CPU_SECONDS = 20.0
MEMORY_LIMIT = 1 << 30  # bytes of data (RLIMIT_DATA), beyond what a forked child starts with

_siblings = 0  # in a child: how many children were forked beside it, itself included; 0: not one


def siblings() -> int:
    return _siblings


def compile_limits() -> fork.Limits:
    return fork.Limits(CPU_SECONDS, MEMORY_LIMIT)


def isolated_each(computes: Sequence[Callable[[], T]], cpu_seconds: float | None = None,
                  memory_limit: int | None = None) -> list[T | None]:
    """Each ``compute()`` in a forked child of its own, all children at once (so their Python
    work runs on every core); None where a child died or was ended at a limit (by default
    compile_limits). The caller must have no other threads running (forking them is unsafe)."""
    memory = MEMORY_LIMIT if memory_limit is None else memory_limit
    if memory_limit is None:  # a fork starts with this process's data: the default is on top of it
        memory += fork.data_bytes(os.getpid())
    limits = fork.Limits(CPU_SECONDS if cpu_seconds is None else cpu_seconds, memory)
    children = [fork.start(_sending(compute, len(computes)), limits, own_group=False)
                for compute in computes]
    return [_result(fork.finish(child)) for child in children]


def _sending(compute: Callable[[], Any], count: int) -> Callable[[], bytes]:
    def work() -> bytes:
        global _siblings
        import gc

        _siblings = count
        # What the library prints when it fails (std::bad_alloc at the data limit on stderr;
        # "Unable to parse built-ins" and the built-ins' text on stdout, for a stage its version
        # lacks) is not the user's to read, and on stdout it would corrupt a JSON or SARIF
        # report: the parent reports what failed, in one line. (Reflection's dump captures fd 1
        # for itself while it runs.)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        os.close(null)
        # The child lives for one batch and ends with os._exit: collecting its cyclic garbage
        # only costs time (about 5% of lint's Python work) and copies pages shared with the parent.
        gc.disable()
        return marshal.dumps(compute())
    return work


def _result(ended: fork.Ended) -> Any:
    if not ended.succeeded:
        return None
    return marshal.loads(ended.data)
