"""shaderlab.sandbox's limits with real children: CPU time, not the wall clock, is the limit; a
child that uses no CPU ends at the wall-clock backstop; the other children's results are kept.

The job strategy is run in a fresh interpreter: this process may hold a GL context (the
gl_context fixture), and then its children are started as fresh interpreters instead of forks;
both ways are tested here, each in a process of its own.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

from shaderlab.sandbox import batch, fork
from shaderlab.sandbox.job import ChildFailure, run_isolated

ROOT = Path(__file__).resolve().parent.parent


def spin() -> None:
    while True:
        pass


def sleep_forever() -> None:
    while True:
        time.sleep(60)


def allocate(mib: int) -> int:
    block = bytearray(mib << 20)
    return block[-1]


def burn(cpu_seconds: float) -> str:
    started = time.process_time()
    while time.process_time() - started < cpu_seconds:
        pass
    return "done"


def test_contention_slows_a_child_down_without_using_up_its_limit() -> None:
    # twice as many busy processes as cores: the child gets a fraction of a core, so its 0.5 s
    # of work takes seconds of wall-clock time, but only 0.5 s of its 2 s of CPU time
    spinners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2 * fork.cores())]
    try:
        assert run_isolated(burn, (0.5,), timeout=2.0, memory_limit=None) == "done"
    finally:
        for spinner in spinners:
            spinner.kill()
            spinner.wait()


def test_a_sleeping_child_ends_at_the_backstop_and_the_others_results_are_kept() -> None:
    results = batch.isolated_each([lambda: ("a", 1), sleep_forever, lambda: [3, None]], cpu_seconds=0.2)
    assert results == [("a", 1), None, [3, None]]


def test_a_spinning_child_ends_at_its_cpu_limit() -> None:
    assert batch.isolated_each([spin, lambda: "done"], cpu_seconds=0.5) == [None, "done"]


def _data_bytes() -> int:
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) << 10 for line in status if line.startswith("VmData:"))


def test_a_child_over_its_data_limit_gives_none() -> None:
    # a forked child starts with this process's data (a test process's can be large)
    limit = _data_bytes() + (256 << 20)
    assert batch.isolated_each([lambda: allocate(512), lambda: allocate(16)], memory_limit=limit) == [None, 0]


def _job_outcomes(forked: bool) -> list[str]:
    """run_isolated on spin, sleep_forever and allocate in a fresh process: forked children,
    or (after forbid_fork) fresh interpreters."""
    forbid = "" if forked else "forbid_fork('a test')"
    script = (
        "from shaderlab.sandbox.job import forbid_fork, run_isolated\n"
        "from test_sandbox import allocate, sleep_forever, spin\n"
        f"{forbid}\n"
        "print(run_isolated(spin, (), timeout=0.5, memory_limit=None))\n"
        "print(run_isolated(sleep_forever, (), timeout=0.2, memory_limit=None))\n"
        "print(run_isolated(allocate, (1024,), timeout=20.0, memory_limit=512 << 20))\n"
        "print(run_isolated(allocate, (16,), timeout=20.0, memory_limit=512 << 20))\n"
    )
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "tests")])}
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def _check_job_outcomes(lines: list[str]) -> None:
    assert lines[0] == "ChildFailure(reason='timeout', message='exceeded the CPU-time limit of 0.5 s')"
    assert re.fullmatch(r"ChildFailure\(reason='timeout', message='still running after \d+\.\d s of "
                        r"wall-clock time \(the backstop for its 0\.2 s of CPU time\)'\)", lines[1]), lines[1]
    assert lines[2] == "ChildFailure(reason='memory', message='ran out of memory (limit 0.5 GiB)')"
    assert lines[3] == "0"


def test_forked_jobs_end_at_their_limits_with_a_message_naming_the_limit() -> None:
    _check_job_outcomes(_job_outcomes(forked=True))


def test_jobs_of_a_process_that_must_not_fork_end_at_the_same_limits() -> None:
    _check_job_outcomes(_job_outcomes(forked=False))


def _spin_under_own_cpu_limit() -> None:
    """Lower RLIMIT_CPU below the job's limit, then spin: the kernel's SIGXCPU ends the child
    before the parent's watch sees its CPU time reach the job's limit."""
    import resource

    resource.setrlimit(resource.RLIMIT_CPU, (1, 2))
    while True:
        pass


def test_the_kernels_cpu_signal_is_a_timeout_even_before_the_limit_is_reached() -> None:
    outcome = run_isolated(_spin_under_own_cpu_limit, (), timeout=30)
    assert outcome == ChildFailure("timeout", "exceeded the CPU-time limit of 30.0 s")
