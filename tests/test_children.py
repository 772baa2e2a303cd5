"""The CLI's children end with it and leave nothing behind: a killed ``shaderlab check`` takes its
runaway GPU child along, whatever signal ended it, and no command leaves files in $TMPDIR."""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
RUNAWAY_SPEC = ROOT / "tests" / "spec_cases" / "runaway" / "runaway.yaml"
PHONG_SPEC = ROOT / "shader_specs" / "phong_fragment.yaml"
WAIT_SECONDS = 60.0  # how long to wait for a state that normally comes in well under a second


def _environment(tmp: Path) -> dict[str, str]:
    tmp.mkdir(exist_ok=True)
    return {**os.environ, "TMPDIR": str(tmp), "PYTHONPATH": str(ROOT)}


def _session_members(session: int) -> list[int]:
    members = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_bytes().rpartition(b")")[2].split()
        except OSError:
            continue
        if int(fields[3]) == session and fields[0] != b"Z":  # field 6: the session id
            members.append(int(entry.name))
    return members


def _wait_for(condition: object, what: str) -> None:
    deadline = time.monotonic() + WAIT_SECONDS
    while not condition():  # type: ignore[operator]
        if time.monotonic() > deadline:
            pytest.fail(f"still waiting for {what}")
        time.sleep(0.05)


@pytest.mark.slow
@pytest.mark.parametrize("signal_number", [signal.SIGKILL, signal.SIGTERM])
def test_a_killed_check_leaves_no_process_of_its_session(tmp_path: Path, signal_number: int) -> None:
    check = subprocess.Popen([sys.executable, "-m", "shaderlab", "check", str(RUNAWAY_SPEC), "--timeout", "600"],
                             env=_environment(tmp_path / "tmp"), start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        # the GPU child is running once the session has a second process
        _wait_for(lambda: len(_session_members(check.pid)) > 1, "the GPU child to start")
        check.send_signal(signal_number)
        assert check.wait(WAIT_SECONDS) == -signal_number
        _wait_for(lambda: not _session_members(check.pid), "the session's processes to end")
    finally:
        for pid in _session_members(check.pid):
            os.kill(pid, signal.SIGKILL)
        if check.poll() is None:
            check.kill()
            check.wait()
    assert list((tmp_path / "tmp").iterdir()) == []


def _run(tmp_path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "shaderlab", *args], env=_environment(tmp_path / "tmp"),
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)


def test_check_leaves_nothing_in_tmpdir(tmp_path: Path) -> None:
    done = _run(tmp_path, "check", str(PHONG_SPEC))
    assert (done.returncode, done.stderr) == (0, "")
    assert list((tmp_path / "tmp").iterdir()) == []


def test_render_leaves_nothing_in_tmpdir(tmp_path: Path) -> None:
    done = _run(tmp_path, "render", str(PHONG_SPEC), "--out", str(tmp_path / "phong.png"), "--size", "32")
    assert (done.returncode, done.stderr) == (0, "")
    assert (tmp_path / "phong.png").is_file()
    assert list((tmp_path / "tmp").iterdir()) == []


def test_lint_with_the_driver_leaves_nothing_in_tmpdir(tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text("#version 330 core\nout vec4 color;\nvoid main() {\n    color = vec4(1.0);\n}\n")
    done = _run(tmp_path, "lint", "--driver", str(shader))
    assert (done.returncode, done.stdout, done.stderr) == (0, "1 file checked, no problems\n", "")
    assert list((tmp_path / "tmp").iterdir()) == []


@pytest.mark.slow
def test_grade_leaves_nothing_in_tmpdir(tmp_path: Path) -> None:
    submissions = tmp_path / "class"
    shutil.copytree(ROOT / "tests" / "class_example" / "ada_perfect", submissions / "ada_perfect")
    done = _run(tmp_path, "grade", str(ROOT / "shader_specs" / "assignment.yaml"), str(submissions),
                "--out", str(tmp_path / "grades"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "grades" / "ada_perfect" / "results.json").is_file()
    assert list((tmp_path / "tmp").iterdir()) == []


# The compile limits, lowered for the test (the defaults, 20 s of CPU and 1 GiB, take a minute
# here); the bomb outgrows either.
BOMB_RUN = """
import resource, sys
from shaderlab.sandbox import batch
batch.CPU_SECONDS, batch.MEMORY_LIMIT = 60.0, 300 << 20
from shaderlab.cli import main
code = main(sys.argv[1:])
peak = next(int(l.split()[1]) for l in open('/proc/self/status') if l.startswith('VmHWM:'))
children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
print(code, peak >> 10, children >> 10)
"""
BOMB = ROOT / "tests" / "spec_cases" / "macro_bomb"


@pytest.mark.slow
@pytest.mark.parametrize("command", ["check", "lint"])
def test_a_macro_bomb_ends_at_the_compile_limits_in_one_line(tmp_path: Path, command: str) -> None:
    target = BOMB / ("macro_bomb.yaml" if command == "check" else "macro_bomb.frag")
    done = subprocess.run([sys.executable, "-c", BOMB_RUN, command, str(target)], env=_environment(tmp_path / "tmp"),
                          capture_output=True, text=True, timeout=900)
    if command == "check":
        assert done.stderr == (f"shaderlab: error: glslangValidator ran out of memory (limit 0.3 GiB) on "
                               f"{BOMB / 'macro_bomb.frag'} (hint: look for macros that expand without bound "
                               "or a huge generated shader)\n")
    else:  # lint: the file's finding, as the other files get theirs (test_hostile_inputs)
        assert done.stdout.splitlines()[0] == (
            f"{BOMB / 'macro_bomb.frag'}: GL009 glslang exceeded its CPU-time or memory limit on this "
            "file (or crashed); look for macros that expand without bound or a huge generated shader")
    code, parent_peak_mib, child_peak_mib = map(int, done.stdout.split()[-3:])
    assert code == (2 if command == "check" else 1)
    assert parent_peak_mib < 200  # glslang never ran in the parent
    assert child_peak_mib < 400  # the limit (300 MiB of data) held in every child
