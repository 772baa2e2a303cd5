"""shaderlab.sandbox.worker with real children: one worker serves job after job; a runaway, a
crash, an allocation or an error ends that worker with a child per job's exact message, and a
fresh worker serves the next job; the limits are armed per job; nothing outlives the parent.

The helpers are top-level so that the worker can unpickle them by name. These tests use a bare
Worker (no GL warm-up): the test process may hold a GL context already (the gl_context fixture
of other modules), and a Workers pool would then run each job as a child of its own.
"""
from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from shaderlab.errors import SpecError
from shaderlab.sandbox import worker as worker_module
from shaderlab.sandbox.job import ChildFailure, run_isolated
from shaderlab.sandbox.worker import Worker

ROOT = Path(__file__).resolve().parent.parent
WAIT_SECONDS = 60.0  # how long to wait for a state that normally comes in well under a second
_held: list[bytearray] = []  # in the worker: data a job keeps after it returns


def pid() -> int:
    return os.getpid()


def spin() -> None:
    while True:
        pass


def segfault() -> None:
    os.kill(os.getpid(), signal.SIGSEGV)


def allocate() -> None:
    chunks = []
    while True:
        chunks.append(bytearray(64 << 20))


def fail() -> None:
    raise ValueError("a bug\nwith a second line")


def spec_error() -> None:
    raise SpecError("the spec is wrong", path="a.yaml", line=3, hint="fix it")


def hold(size: int) -> int:
    _held.append(bytearray(size))
    return os.getpid()


def limits() -> tuple[int, int, float]:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return (resource.getrlimit(resource.RLIMIT_CPU)[0], resource.getrlimit(resource.RLIMIT_DATA)[0],
            usage.ru_utime + usage.ru_stime)


@pytest.fixture
def worker() -> Iterator[Worker]:
    one = Worker()
    one.start()
    try:
        yield one
    finally:
        one.stop()


def run(worker: Worker, func: Callable[..., Any], *args: Any, timeout: float = 10.0,
        memory_limit: int | None = 2 << 30) -> Any:
    return worker.submit(func, args, timeout, memory_limit)()


def test_one_worker_serves_job_after_job(worker: Worker) -> None:
    first = run(worker, pid)
    assert first == worker.pid
    assert [run(worker, pid) for _ in range(3)] == [first] * 3


# Only the spinning job may reach its CPU limit: filling 512 MiB costs the kernel a CPU time of
# its own, which must not race the memory limit.
@pytest.mark.parametrize(("func", "timeout", "memory_limit"), [
    (spin, 0.5, None), (segfault, 10.0, None), (allocate, 10.0, 512 << 20), (fail, 10.0, None)])
def test_a_failed_job_gets_the_message_of_a_child_per_job_and_a_fresh_worker_serves_the_next(
        worker: Worker, func: Callable[[], None], timeout: float, memory_limit: int | None) -> None:
    before = run(worker, pid)
    failure = run(worker, func, timeout=timeout, memory_limit=memory_limit)
    alone = run_isolated(func, (), timeout=timeout, memory_limit=memory_limit)
    assert isinstance(failure, ChildFailure)
    assert failure == alone
    after = run(worker, pid)
    assert after == worker.pid and after != before


def test_the_failures_are_the_expected_ones(worker: Worker) -> None:
    assert run(worker, spin, timeout=0.5) == ChildFailure("timeout", "exceeded the CPU-time limit of 0.5 s")
    assert run(worker, segfault) == ChildFailure("crashed", "the GL driver crashed (signal 11: SIGSEGV)")
    assert run(worker, allocate, memory_limit=512 << 20) == ChildFailure("memory",
                                                                         "ran out of memory (limit 0.5 GiB)")
    assert run(worker, fail) == ChildFailure("error", "ValueError: a bug")


def test_a_shaderlab_error_is_raised_here_and_the_worker_serves_on(worker: Worker) -> None:
    before = run(worker, pid)
    with pytest.raises(SpecError) as raised:
        run(worker, spec_error)
    assert str(raised.value) == "a.yaml:3: the spec is wrong (hint: fix it)"
    assert run(worker, pid) == before


def test_the_limits_are_armed_for_each_job_from_its_start(worker: Worker) -> None:
    run(worker, pid)
    for timeout, memory in ((3.0, 1 << 30), (7.5, 3 << 30)):
        cpu_soft, data_soft, used = run(worker, limits, timeout=timeout, memory_limit=memory)
        assert used + timeout + 1 <= cpu_soft <= used + timeout + 2
        assert data_soft == memory
    cpu_soft, data_soft, _ = run(worker, limits, timeout=2.0, memory_limit=None)
    assert data_soft == resource.getrlimit(resource.RLIMIT_DATA)[1]


def test_a_worker_whose_data_grew_is_replaced_after_its_job(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(worker_module, "RECYCLE_GROWTH", 64 << 20)
    one = Worker()  # forked after the patch: it sees the lower threshold
    try:
        small = run(one, hold, 1 << 20)
        assert run(one, hold, 1 << 20) == small
        assert run(one, hold, 128 << 20) == small  # the job's result arrives, then the worker leaves
        assert not one.alive
        assert run(one, pid) != small
    finally:
        one.stop()


def test_a_pool_runs_a_job_that_does_not_pickle_as_a_child_of_its_own() -> None:
    # In a process of its own: one that made a GL context (other tests here) spawns its children
    # instead of forking them, and a spawned child can only get a job that pickles.
    script = ("from shaderlab.sandbox.worker import Workers\n"
              "with Workers(1) as pool:\n"
              "    pool.start()\n"
              "    print(pool.run(lambda: 6 * 7, ()))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=WAIT_SECONDS,
                          check=False, cwd=ROOT)
    assert done.stdout.strip() == "42", done.stderr


def test_an_interrupted_wait_ends_the_job(worker: Worker) -> None:
    running = worker.pid
    wait = worker.submit(spin, (), 60.0, None)

    def interrupt(*_: object) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, 0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            wait()
    finally:
        signal.signal(signal.SIGALRM, previous)
    assert not worker.alive
    assert not _alive(running)


PARENT = """
import sys, time
from shaderlab.sandbox.worker import Worker
worker = Worker()
worker.start()
print(worker.pid, flush=True)
time.sleep(600)
"""


def _alive(process: int) -> bool:
    try:
        state = Path(f"/proc/{process}/stat").read_bytes().rpartition(b")")[2].split()[0]
    except OSError:
        return False
    return state != b"Z"


def test_a_killed_parent_leaves_no_worker(tmp_path: Path) -> None:
    parent = subprocess.Popen([sys.executable, "-c", PARENT], stdout=subprocess.PIPE, text=True,
                              env={**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp_path)})
    assert parent.stdout is not None
    worker_pid = int(parent.stdout.readline())
    assert _alive(worker_pid)
    parent.send_signal(signal.SIGKILL)
    parent.wait(WAIT_SECONDS)
    deadline = time.monotonic() + WAIT_SECONDS
    while _alive(worker_pid):
        if time.monotonic() > deadline:
            os.kill(worker_pid, signal.SIGKILL)
            pytest.fail("the worker outlived its parent")
        time.sleep(0.05)
    assert list(tmp_path.iterdir()) == []


# Spec A sets the uniform; spec B, the same shader, relies on GL's default of zero for it.
TINTED = """#version 430
flat in vec4 varyingColor;
uniform vec4 tint;
out vec4 fragColor;
void main() { fragColor = varyingColor + tint; }
"""
SETS_TINT = """name: sets the tint
fragment: tinted.frag
uniforms:
  tint: [0.25, 0.25, 0.25, 0.0]
cases:
  - name: grey
    varyingColor: [0.5, 0.5, 0.5, 1.0]
    expect: {fragColor: [0.75, 0.75, 0.75, 1.0]}
"""
DEFAULT_TINT = """name: relies on the default tint
fragment: tinted.frag
cases:
  - name: grey
    varyingColor: [0.5, 0.5, 0.5, 1.0]
    expect: {fragColor: [0.5, 0.5, 0.5, 1.0]}
"""


def _check(tmp_path: Path, *specs: str) -> subprocess.CompletedProcess[str]:
    (tmp_path / "tmp").mkdir(exist_ok=True)
    return subprocess.run([sys.executable, "-m", "shaderlab", "check", *specs], cwd=tmp_path, capture_output=True,
                          text=True, timeout=600,
                          env={**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp_path / "tmp")})


def test_one_worker_runs_two_specs_as_fresh_children_would(tmp_path: Path) -> None:
    (tmp_path / "tinted.frag").write_text(TINTED)
    (tmp_path / "a.yaml").write_text(SETS_TINT)
    (tmp_path / "b.yaml").write_text(DEFAULT_TINT)
    alone = _check(tmp_path, "b.yaml")
    both = _check(tmp_path, "a.yaml", "b.yaml")
    assert alone.returncode == 0, alone.stdout + alone.stderr
    assert both.returncode == 0, both.stdout + both.stderr
    line_of_b = [line for line in alone.stdout.splitlines() if line.startswith("PASS b.yaml")]
    assert len(line_of_b) == 1 and line_of_b[0] in both.stdout.splitlines()
    assert list((tmp_path / "tmp").iterdir()) == []


def test_reset_worker_leaves_the_context_as_a_fresh_one(gl_context: Any) -> None:
    import moderngl
    import numpy as np

    from shaderlab.execute import ShaderSource, run_fragment
    from shaderlab.execute.program import PROGRAMS
    from shaderlab.execute.warm import reset_worker
    from shaderlab.glsl.stages import Stage
    from shaderlab.glsl.types import Variable, type_from_name

    vec4 = type_from_name("vec4")
    assert vec4 is not None
    shader = ShaderSource(Stage.FRAGMENT, TINTED, "tinted.frag")
    reset_worker()  # the programs earlier tests in this process left
    run_fragment(shader, {"varyingColor": np.ones((2, 4), np.float32)}, [Variable("varyingColor", vec4)],
                 [Variable("fragColor", vec4)], [{"tint": np.zeros(4, np.float32)}])
    assert len(PROGRAMS) == 1
    gl_context.enable(moderngl.BLEND)
    gl_context.depth_func = ">"
    reset_worker()
    assert len(PROGRAMS) == 0  # moderngl reads back neither the enabled flags nor the depth function
    assert gl_context.error == "GL_NO_ERROR"
