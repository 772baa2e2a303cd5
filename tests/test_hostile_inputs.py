"""Files that are not shader sources or specs: each gets its one-line error and the other inputs
their results; nothing blocks on a FIFO, reads a device forever or loses a folder silently."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
GOOD = (ROOT / "shaders" / "phong.frag").read_text()
BOUND = 60  # seconds: far above a run's cost; a blocked read would never end


_PR_CAPBSET_DROP = 24  # linux/prctl.h
_CAP_DAC_OVERRIDE, _CAP_DAC_READ_SEARCH = 1, 2  # linux/capability.h


def _without_permission_override() -> None:
    """Root reads a folder whatever its mode: drop that power from what the child execs, so a
    chmod 0 folder is as unreadable to it as to any user."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    for capability in (_CAP_DAC_OVERRIDE, _CAP_DAC_READ_SEARCH):
        if libc.prctl(_PR_CAPBSET_DROP, capability, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_CAPBSET_DROP)")


def shaderlab(*args: str, cwd: Path, unprivileged: bool = False) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "shaderlab", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=BOUND, env={**os.environ, "PYTHONPATH": str(ROOT)},
                          preexec_fn=_without_permission_override if unprivileged and os.geteuid() == 0 else None)


@pytest.fixture()
def hostile(tmp_path: Path) -> Path:
    folder = tmp_path / "shaders"
    folder.mkdir()
    (folder / "good.frag").write_text(GOOD)
    os.mkfifo(folder / "pipe.frag")
    (folder / "zero.frag").symlink_to("/dev/zero")
    (folder / "loop1.frag").symlink_to("loop2.frag")
    (folder / "loop2.frag").symlink_to("loop1.frag")
    (folder / "binary.frag").write_bytes(b"#version 330\n\0\1\2")
    return folder


def test_lint_of_a_folder_reports_each_special_file_and_checks_the_rest(hostile: Path) -> None:
    run = shaderlab("lint", "shaders", cwd=hostile.parent)
    assert run.returncode == 2
    assert run.stdout == "1 file checked, no problems; 5 could not be checked\n"
    assert run.stderr.splitlines() == [
        "shaderlab: error: shaders/binary.frag: binary file, not GLSL source (hint: a shader is GLSL source text)",
        "shaderlab: error: shaders/loop1.frag: cannot read the file: Too many levels of symbolic links",
        "shaderlab: error: shaders/loop2.frag: cannot read the file: Too many levels of symbolic links",
        "shaderlab: error: shaders/pipe.frag: not a regular file (a device, FIFO or socket) "
        "(hint: name the shader's source file)",
        "shaderlab: error: shaders/zero.frag: not a regular file (a device, FIFO or socket) "
        "(hint: name the shader's source file)",
    ]


def test_lint_of_a_fifo_named_directly_does_not_block(hostile: Path) -> None:
    run = shaderlab("lint", "shaders/pipe.frag", "shaders/good.frag", cwd=hostile.parent)
    assert (run.returncode, run.stdout) == (2, "1 file checked, no problems; 1 could not be checked\n")
    assert "not a regular file" in run.stderr


def test_an_unreadable_folder_is_an_error_not_a_silent_skip(tmp_path: Path) -> None:
    folder = tmp_path / "shaders"
    (folder / "locked").mkdir(parents=True)
    (folder / "good.frag").write_text(GOOD)
    (folder / "locked" / "hidden.frag").write_text(GOOD)
    folder.chmod(0o755)
    (folder / "locked").chmod(0)
    try:
        run = shaderlab("lint", "shaders", cwd=tmp_path, unprivileged=True)
    finally:
        (folder / "locked").chmod(0o755)
    assert run.returncode == 2
    assert run.stderr == "shaderlab: error: shaders/locked: cannot read the directory: Permission denied\n"
    assert run.stdout == "1 file checked, no problems; 1 could not be checked\n"


def test_check_refuses_a_binary_shader_before_glslang(hostile: Path) -> None:
    spec = hostile.parent / "spec.yaml"
    spec.write_text("fragment: shaders/binary.frag\n")
    run = shaderlab("check", "spec.yaml", cwd=hostile.parent)
    assert run.returncode == 2
    assert run.stderr == (f"shaderlab: error: {hostile / 'binary.frag'}: binary file, not GLSL source "
                          "(hint: a shader is GLSL source text)\n")


def test_check_of_a_folder_with_an_unreadable_spec_checks_the_others(tmp_path: Path) -> None:
    specs = tmp_path / "specs"
    specs.mkdir()
    shutil.copy(ROOT / "shader_specs" / "flat_fragment.yaml", specs / "flat_fragment.yaml")
    text = (specs / "flat_fragment.yaml").read_text().replace("../shaders/", f"{ROOT / 'shaders'}/")
    (specs / "flat_fragment.yaml").write_text(text)
    (specs / "locked.yaml").write_text("fragment: x.frag\n")
    (specs / "locked.yaml").chmod(0)
    os.chmod(specs, 0o755)
    os.mkfifo(specs / "pipe.yaml")
    try:
        run = shaderlab("check", "specs", "--examples", "0", cwd=tmp_path, unprivileged=True)
    finally:
        (specs / "locked.yaml").chmod(0o644)
    assert run.returncode == 2
    assert run.stderr == ("shaderlab: error: specs/locked.yaml: cannot read: Permission denied\n"
                          "shaderlab: error: specs/pipe.yaml: not a regular file\n")
    assert "1 spec: 1 passed, 0 failed, 2 errors" in run.stdout


def test_check_of_a_folder_reports_a_spec_broken_by_a_tab_and_checks_the_others(tmp_path: Path) -> None:
    specs = tmp_path / "specs"
    specs.mkdir()
    text = (ROOT / "shader_specs" / "flat_fragment.yaml").read_text().replace("../shaders/", f"{ROOT / 'shaders'}/")
    (specs / "a_good.yaml").write_text(text)
    (specs / "b_tab.yaml").write_text("name: tabbed\n\tfragment: ../s.frag\n")
    (specs / "c_rubric.yaml").write_text("parts:\n\t- spec: a_good.yaml\n")  # not a spec: skipped
    run = shaderlab("check", "specs", "--examples", "0", cwd=tmp_path)
    assert run.returncode == 2
    assert run.stderr == ("shaderlab: error: specs/b_tab.yaml:2: invalid YAML: found character '\\t' that "
                          "cannot start any token (hint: check indentation and quoting)\n")
    assert "1 spec: 1 passed, 0 failed, 1 error" in run.stdout


def test_generated_code_too_deep_for_the_rules_gets_a_finding_not_a_crash(tmp_path: Path) -> None:
    """An else-if chain of 350 and a sum of 400 terms: ordinary generated code, far deeper than
    hand-written shaders; glslang still checks it and the other files keep their findings."""
    chain = "\n".join(f"  else if (v > {i}.0) c = vec4({i % 7}.0);" for i in range(350))
    (tmp_path / "chain.frag").write_text("#version 330 core\nin float v;\nout vec4 c;\nvoid main() {\n"
                                         f"  if (v < 0.0) c = vec4(0.0);\n{chain}\n  else c = vec4(1.0);\n}}\n")
    terms = " + ".join(f"v * {i}.0" for i in range(400))
    (tmp_path / "sum.frag").write_text("#version 330 core\nin float v;\nout vec4 c;\n"
                                       f"void main() {{ c = vec4({terms}); }}\n")
    (tmp_path / "other.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(x); }\n")
    run = shaderlab("lint", ".", cwd=tmp_path)
    too_deep = ("SL901 the code nests too deeply for shaderlab's analysis; SL401, SL402, SL403, SL404, SL405 "
                "did not run on this file (glslang's own checks did)")
    assert run.stdout.splitlines() == [
        f"chain.frag: {too_deep}",
        "other.frag:3:24: GL003 'x': undeclared identifier",
        f"sum.frag: {too_deep}",
        "1 error, 2 warnings in 3 files (3 files checked)",
    ]
    assert (run.returncode, run.stderr) == (1, "")


def test_lint_output_never_overwrites_an_input_and_makes_its_folder(hostile: Path) -> None:
    folder = hostile.parent
    before = (hostile / "good.frag").read_text()
    run = shaderlab("lint", "shaders/good.frag", "-o", "shaders/good.frag", cwd=folder)
    assert (run.returncode, run.stdout) == (2, "")
    assert run.stderr == ("shaderlab: error: shaders/good.frag: is one of the inputs; the report would "
                          "overwrite it (hint: give -o another file name)\n")
    assert (hostile / "good.frag").read_text() == before
    run = shaderlab("lint", "shaders/good.frag", "-o", "shaders", cwd=folder)
    assert run.stderr == ("shaderlab: error: shaders: is a directory; -o takes a file name "
                          "(hint: e.g. -o shaders/report.txt)\n")
    run = shaderlab("lint", "shaders/good.frag", "-o", "reports/lint/out.txt", cwd=folder)
    assert run.returncode == 0
    assert (folder / "reports" / "lint" / "out.txt").read_text() == "1 file checked, no problems\n"


def test_check_output_never_overwrites_the_spec_or_its_shader(tmp_path: Path) -> None:
    shader = tmp_path / "flat.frag"
    shutil.copy(ROOT / "shaders" / "flat.frag", shader)
    spec = tmp_path / "spec.yaml"
    spec.write_text((ROOT / "shader_specs" / "flat_fragment.yaml").read_text().replace("../shaders/flat.frag",
                                                                                        "flat.frag"))
    before = spec.read_text(), shader.read_text()
    for target in ("spec.yaml", "flat.frag"):
        run = shaderlab("check", "spec.yaml", "--examples", "0", "-o", target, cwd=tmp_path)
        assert run.returncode == 2
        assert run.stderr == (f"shaderlab: error: {target}: is one of the inputs; the report would overwrite it "
                              "(hint: give -o another file name)\n")
    assert (spec.read_text(), shader.read_text()) == before


# Lowered compile limits (the defaults, 20 s of CPU and 1 GiB, take long here; the bomb outgrows
# either), and a count of the children that did not finish: each is a compile at full limits.
LINT_BOMB_RUN = """
import sys
from shaderlab.sandbox import batch, fork
batch.CPU_SECONDS, batch.MEMORY_LIMIT = 60.0, 300 << 20
failed = []
finish = fork.finish
def counting(child, watch_data=False):
    ended = finish(child, watch_data)
    failed.extend([] if ended.succeeded else [child.pid])
    return ended
fork.finish = counting
from shaderlab.cli import main
code = main(sys.argv[1:])
print(code, len(failed))
"""
LINT_ERROR = "#version 430\nout vec4 fragColor;\nvoid main() { fragColor = vec4(undeclaredThing, 1.0); }\n"


@pytest.mark.slow
@pytest.mark.parametrize("files", [2, 40])  # one share of files, and two (one per core)
def test_a_macro_bomb_gets_its_finding_and_the_other_files_theirs(tmp_path: Path, files: int) -> None:
    bomb = (ROOT / "tests" / "spec_cases" / "macro_bomb" / "macro_bomb.frag").read_text()
    (tmp_path / "a_bomb.frag").write_text(bomb)
    names = ["a_bomb.frag", "b_error.frag", *(f"c{i:02d}.frag" for i in range(files - 2))]
    (tmp_path / "b_error.frag").write_text(LINT_ERROR)
    for name in names[2:]:
        (tmp_path / name).write_text(GOOD)
    run = subprocess.run([sys.executable, "-c", LINT_BOMB_RUN, "lint", *names], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert run.stderr == ""
    *findings, summary, outcome = run.stdout.splitlines()
    assert findings == [
        "a_bomb.frag: GL009 glslang exceeded its CPU-time or memory limit on this file (or crashed); "
        "look for macros that expand without bound or a huge generated shader",
        "b_error.frag:3:32: GL003 'undeclaredThing': undeclared identifier"]
    assert summary == f"2 errors, 0 warnings in 2 files ({files} files checked)"
    code, failed_children = map(int, outcome.split())
    assert code == 1
    assert failed_children == 2  # its share's child, then its own: never once per file of the share
