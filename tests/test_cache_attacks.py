"""The caches attacked as a user or a CI system would, with real ``python -m shaderlab`` processes
run from another folder: after each change the warm run (the run record, the per-file entries,
check's compiles) must give exactly what a ``--no-cache`` run gives, and the change must be one
that a no-cache run sees (else the test could not fail)."""
from __future__ import annotations

import marshal
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_helpers import ONE_CASE_FRAGMENT, ONE_CASE_SPEC

ROOT = Path(__file__).resolve().parent.parent
# A runner that trusts every stat at once (the record's RACY_SECONDS is 0): each edit below lands
# after the run that recorded, in another process. test_an_edit_of_the_same_size_in_the_same_second
# keeps the real window.
RUNNER = ("import sys\n"
          "import shaderlab.commands.lint_record as record\n"
          "record.RACY_SECONDS = 0.0\n"
          "from shaderlab.cli import main\n"
          "sys.exit(main(sys.argv[1:]))\n")
CLEAN = """#version 330 core
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
out vec4 c;
void main() { c = vec4(tint(), 1.0); }
"""
GOOD_COMMON = "vec3 tint() { return vec3(1.0); }\n"
BAD_COMMON = "vec3 tint() { return vec3(1.0) + undefinedThing; }\n"
PLAIN = """#version 330 core
out vec4 c;
void main() { c = vec4(1.0); }
"""
TYPO = PLAIN.replace("vec4(1.0)", "vec4(1.x)")  # the same size, a compile error
assert len(TYPO) == len(PLAIN)
Result = tuple[int, str, str]


def environment(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHADERLAB_")}
    env["PYTHONPATH"] = str(ROOT)
    env.update(extra)
    return env


def run(cwd: Path, *args: str, env: dict[str, str] | None = None, real: bool = False) -> Result:
    command = [sys.executable, "-m", "shaderlab"] if real else [sys.executable, "-c", RUNNER]
    done = subprocess.run([*command, *args], cwd=cwd, env=env or environment(), capture_output=True,
                          text=True, timeout=120, check=False)
    assert "Traceback" not in done.stdout + done.stderr, done.stderr
    return done.returncode, done.stdout, done.stderr


def records(cache: Path) -> list[Path]:
    folder = cache / "runs"
    return sorted(p for p in folder.iterdir() if not p.name.startswith(".")) if folder.is_dir() else []


@pytest.fixture
def project(tmp_path: Path) -> Iterator[Path]:
    """A git project with shaders (one with an #include), linted from a folder outside it."""
    root = tmp_path / "project"
    for folder in ("s", "a", "b", "inc"):
        (root / folder).mkdir(parents=True)
    (root / ".git").mkdir()
    (root / "pyproject.toml").write_text("[tool.shaderlab]\n")
    (root / "a" / "common.glsl").write_text(GOOD_COMMON)
    (root / "b" / "common.glsl").write_text(BAD_COMMON)
    for folder in ("a", "b"):
        (root / folder / "lit.frag").write_text(CLEAN)
    (root / "s" / "plain.frag").write_text(PLAIN)
    (root / "elsewhere").mkdir()
    yield root


def primed(project: Path, *args: str, env: dict[str, str] | None = None) -> Result:
    """Lint ARGS twice from ``elsewhere``: the first run records, the second replays it."""
    first = run(project / "elsewhere", "lint", *args, env=env)
    assert records(project / ".shaderlab_cache"), "the run left no record"
    assert run(project / "elsewhere", "lint", *args, env=env) == first
    return first


def warm_equals_cold(project: Path, before: Result, *args: str,
                     env: dict[str, str] | None = None) -> None:
    warm = run(project / "elsewhere", "lint", *args, env=env)
    cold = run(project / "elsewhere", "lint", "--no-cache", *args, env=env)
    assert warm == cold
    assert cold != before, "the change is not one a no-cache run sees"
    assert run(project / "elsewhere", "lint", *args, env=env) == cold  # and what it recorded


def test_a_symlink_retargeted_to_the_same_text_in_another_folder(project: Path) -> None:
    link = project / "s" / "lit.frag"
    link.symlink_to(project / "a" / "lit.frag")
    before = primed(project, "../s/lit.frag")
    link.unlink()
    link.symlink_to(project / "b" / "lit.frag")  # the same bytes, another folder's include
    warm_equals_cold(project, before, "../s/lit.frag")


def test_a_folder_symlink_retargeted(project: Path) -> None:
    (project / "s" / "plain.frag").unlink()
    (project / "s").rmdir()
    (project / "s").symlink_to(project / "a")
    before = primed(project, "../s/lit.frag")
    (project / "s").unlink()
    (project / "s").symlink_to(project / "b")
    warm_equals_cold(project, before, "../s/lit.frag")


def test_a_file_replaced_by_a_symlink(project: Path) -> None:
    (project / "s" / "lit.frag").write_text(CLEAN)
    before = primed(project, "../s/lit.frag", "../s/plain.frag")  # its include is not found
    (project / "s" / "lit.frag").unlink()
    (project / "s" / "lit.frag").symlink_to(project / "a" / "lit.frag")  # the same bytes
    warm_equals_cold(project, before, "../s/lit.frag", "../s/plain.frag")


def test_an_edit_of_the_same_size_and_times(project: Path) -> None:
    target = project / "s" / "plain.frag"
    before = primed(project, "../s")
    seen = target.stat()
    target.write_text(TYPO)
    os.utime(target, ns=(seen.st_atime_ns, seen.st_mtime_ns))  # as cp -p or a checkout might
    warm_equals_cold(project, before, "../s")


def test_an_older_version_checked_out(project: Path) -> None:
    target = project / "s" / "plain.frag"
    before = primed(project, "../s")
    target.write_text(TYPO)
    os.utime(target, (time.time() - 30 * 86400,) * 2)  # a modification time older than the record
    warm_equals_cold(project, before, "../s")


def test_copied_over_with_its_times(project: Path) -> None:
    (project / "b" / "plain.frag").write_text(TYPO)
    before = primed(project, "../s")
    subprocess.run(["cp", "-p", str(project / "b" / "plain.frag"), str(project / "s" / "plain.frag")],
                   check=True)
    warm_equals_cold(project, before, "../s")


def test_a_file_added_and_a_file_deleted(project: Path) -> None:
    before = primed(project, "../s")
    (project / "s" / "new.frag").write_text(TYPO)
    warm_equals_cold(project, before, "../s")
    after = run(project / "elsewhere", "lint", "../s")
    (project / "s" / "new.frag").unlink()
    warm_equals_cold(project, after, "../s")


def test_a_named_file_deleted(project: Path) -> None:
    before = primed(project, "../s/plain.frag")
    (project / "s" / "plain.frag").unlink()
    warm_equals_cold(project, before, "../s/plain.frag")


def test_an_include_edited_and_one_appearing_earlier_on_the_path(project: Path) -> None:
    before = primed(project, "../a/lit.frag")
    (project / "a" / "common.glsl").write_text(BAD_COMMON)
    warm_equals_cold(project, before, "../a/lit.frag")
    (project / "a" / "common.glsl").unlink()
    (project / "pyproject.toml").write_text('[tool.shaderlab]\ninclude = ["inc", "b"]\n')
    after = run(project / "elsewhere", "lint", "../a/lit.frag")
    (project / "inc" / "common.glsl").write_text(GOOD_COMMON)
    warm_equals_cold(project, after, "../a/lit.frag")


@pytest.mark.parametrize("table", [
    'ignore = ["GL"]',
    '[tool.shaderlab.severity]\nGL003 = "warning"',
    '[tool.shaderlab.defines]\nundefinedThing = "vec3(0.0)"',
])
def test_the_configuration_changed(project: Path, table: str) -> None:
    (project / "a" / "common.glsl").write_text(BAD_COMMON)
    before = primed(project, "../a/lit.frag")
    (project / "pyproject.toml").write_text(f"[tool.shaderlab]\n{table}\n")
    warm_equals_cold(project, before, "../a/lit.frag")


def test_a_new_pyproject_in_a_parent_folder(project: Path) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    before = primed(project, "../s/plain.frag")
    (project / "s" / "pyproject.toml").write_text('[tool.shaderlab]\nignore = ["GL"]\n')
    warm_equals_cold(project, before, "../s/plain.frag")


def test_a_file_a_programs_glob_comes_to_match(project: Path) -> None:
    (project / "s" / "plain.frag").write_text(
        "#version 330 core\nin vec3 vColor;\nout vec4 c;\nvoid main() { c = vec4(vColor, 1.0); }\n")
    (project / "pyproject.toml").write_text(
        '[tool.shaderlab]\n[tool.shaderlab.programs]\np = ["inc/*.vert", "s/plain.frag"]\n')
    (project / "inc" / "feed.vert").write_text(
        "#version 330 core\nout vec3 vColor;\nvoid main() { vColor = vec3(0.0); gl_Position = vec4(0.0); }\n")
    before = primed(project, "../s/plain.frag")
    (project / "inc" / "other.vert").write_text(
        "#version 330 core\nout vec3 vOther;\nvoid main() { vOther = vec3(0.0); gl_Position = vec4(0.0); }\n")
    warm_equals_cold(project, before, "../s/plain.frag")


def test_another_working_folder_and_absolute_paths(project: Path) -> None:
    (project / "b" / "s").mkdir()
    (project / "b" / "s" / "plain.frag").write_text(TYPO)
    before = primed(project, "s/plain.frag".replace("s/", "../s/"))
    cold = run(project / "b", "lint", "--no-cache", "s/plain.frag")
    assert run(project / "b", "lint", "s/plain.frag") == cold != before
    absolute = str(project / "s" / "plain.frag")
    assert run(project / "elsewhere", "lint", absolute) == \
        run(project / "elsewhere", "lint", "--no-cache", absolute)


@pytest.mark.parametrize("options", [
    ("--format", "json"), ("--format=sarif",), ("--strict",), ("--select", "GL"),
    ("--format", "github", "-v"),
])
def test_the_options_of_the_command_line(project: Path, options: tuple[str, ...]) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    before = primed(project, "../s")
    warm = run(project / "elsewhere", "lint", *options, "../s")
    assert warm == run(project / "elsewhere", "lint", "--no-cache", *options, "../s")
    if options != ("--strict",):
        assert warm != before


def test_environment_variables(project: Path) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    before = primed(project, "../s")
    process = environment(SHADERLAB_GLSLANG_BACKEND="process")
    assert run(project / "elsewhere", "lint", "../s", env=process) == before
    elsewhere = project / "other-cache"
    moved = environment(SHADERLAB_CACHE_DIR=str(elsewhere))
    assert run(project / "elsewhere", "lint", "../s", env=moved) == before
    assert records(elsewhere)
    off = environment(SHADERLAB_NO_CACHE="1")
    (project / "s" / "plain.frag").write_text(PLAIN)
    assert run(project / "elsewhere", "lint", "../s", env=off) == \
        run(project / "elsewhere", "lint", "--no-cache", "../s") != before


def test_a_glslang_on_path_retargeted(project: Path, tmp_path: Path) -> None:
    """A glslangValidator found first on PATH, a symlink moved from one build to another: the run
    must not be replayed for the new one (it lints again, and the new binary runs)."""
    real = subprocess.run([sys.executable, "-c", "from shaderlab.compile import find_compiler;"
                           "print(find_compiler().path)"], env=environment(), capture_output=True,
                          text=True, check=True).stdout.strip()
    library = Path(real).resolve().parent.parent / "lib"
    builds = tmp_path / "builds"
    builds.mkdir()
    # the real binary's path is not in the wrapper's head: it would read as the wheel's launcher
    (builds / "env.sh").write_text(f"export LD_LIBRARY_PATH={library}\nREAL={real}\n")
    for name in ("one", "two"):
        wrapper = builds / name
        wrapper.write_text(f"#!/bin/sh\necho ran > {builds}/{name}.ran\n. {builds}/env.sh\n"
                           'exec "$REAL" "$@"\n')
        wrapper.chmod(0o755)
    (tmp_path / "bin").mkdir()
    link = tmp_path / "bin" / "glslangValidator"
    link.symlink_to(builds / "one")
    env = environment(PATH=f"{tmp_path / 'bin'}{os.pathsep}{os.environ['PATH']}")
    (project / "s" / "plain.frag").write_text(TYPO)
    primed(project, "../s", env=env)
    assert (builds / "one.ran").exists() and not (builds / "two.ran").exists()
    link.unlink()
    link.symlink_to(builds / "two")
    warm = run(project / "elsewhere", "lint", "../s", env=env)
    assert (builds / "two.ran").exists(), "the run was replayed for another glslang"
    assert warm == run(project / "elsewhere", "lint", "--no-cache", "../s", env=env)


UNUSED = "#version 330 core\nuniform float unused;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"


@pytest.mark.parametrize("module", ["report/lint_formats.py", "lint/rules/dead_interface.py"])
def test_a_shaderlab_upgrade(project: Path, tmp_path: Path, module: str) -> None:
    """A package file rewritten in place with its size and times kept: a report's words, or a
    rule's message (what the per-file entries hold), change."""
    copy = tmp_path / "install"
    shutil.copytree(ROOT / "shaderlab", copy / "shaderlab",
                    ignore=shutil.ignore_patterns("__pycache__"))
    env = environment(PYTHONPATH=str(copy), PYTHONDONTWRITEBYTECODE="1")
    (project / "s" / "plain.frag").write_text(UNUSED)
    before = primed(project, "../s", env=env)
    edited = copy / "shaderlab" / module
    source = edited.read_text()
    old = '+ " checked"' if module.startswith("report") else '"never used"'
    assert old in source
    seen = edited.stat()
    with open(edited, "r+") as handle:  # the same inode, size and times
        handle.write(source.replace(old, old.upper(), 1))
    os.utime(edited, ns=(seen.st_atime_ns, seen.st_mtime_ns))
    for path in records(project / ".shaderlab_cache"):
        path.unlink()  # the per-file entries alone
    warm_equals_cold(project, before, "../s", env=env)


def test_runs_in_parallel(project: Path) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    cold = run(project / "elsewhere", "lint", "--no-cache", "../s")
    command = [sys.executable, "-c", RUNNER, "lint", "../s"]
    for _ in range(2):
        running = [subprocess.Popen(command, cwd=project / "elsewhere", env=environment(),
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                   for _ in range(4)]
        for process in running:
            out, err = process.communicate(timeout=120)
            assert (process.returncode, out, err) == cold
    assert not list((project / ".shaderlab_cache").rglob("*.tmp"))


@pytest.mark.parametrize("damage", ["truncated", "garbled", "other user", "wrong shape"])
def test_a_damaged_or_planted_record(project: Path, damage: str) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    before = primed(project, "../s")
    (project / "s" / "plain.frag").write_text(PLAIN)
    after = run(project / "elsewhere", "lint", "--no-cache", "../s")
    assert run(project / "elsewhere", "lint", "../s") == after  # recorded: the inputs as they are
    from shaderlab.commands.lint_record import _digest

    for path in records(project / ".shaderlab_cache"):
        data = path.read_bytes()
        if damage == "truncated":
            path.write_bytes(data[:len(data) // 2])
        elif damage == "garbled":
            path.write_bytes(data[:20] + bytes([data[20] ^ 1]) + data[21:])
        else:  # a record that says the run is clean and its inputs as they are now, checksummed
            inputs, _, _, _ = marshal.loads(data[16:])
            if damage == "wrong shape":
                inputs = ({0: "f", 1: "x", 2: None},)
            payload = marshal.dumps((inputs, "planted\n", "", 0))
            path.write_bytes(_digest(payload) + payload)
            if damage == "other user":
                os.chown(path, 65534, 65534)
    assert before != after
    assert run(project / "elsewhere", "lint", "../s") == after


def test_a_planted_entry_of_another_user(project: Path) -> None:
    """A lint entry with the right checksum, written by another user, is not read."""
    (project / "s" / "plain.frag").write_text(TYPO)
    before = run(project / "elsewhere", "lint", "../s")
    from shaderlab.compile.cache import digest

    for path in (project / ".shaderlab_cache" / "lint").iterdir():
        if path.name.startswith("."):
            continue
        payload = marshal.dumps(())
        path.write_bytes(digest(payload) + payload)
        os.chown(path, 65534, 65534)
    for path in records(project / ".shaderlab_cache"):
        path.unlink()
    assert run(project / "elsewhere", "lint", "../s") == before


def test_a_cache_folder_that_is_a_file(project: Path) -> None:
    (project / "s" / "plain.frag").write_text(TYPO)
    (project / ".shaderlab_cache").write_text("not a folder\n")
    cold = run(project / "elsewhere", "lint", "--no-cache", "../s")
    code, out, err = run(project / "elsewhere", "lint", "../s")
    assert (code, out) == cold[:2]
    assert err == cold[2] + (f"shaderlab: warning: cannot write the cache in {project / '.shaderlab_cache'}: "
                             "File exists; running uncached (hint: --no-cache or SHADERLAB_NO_CACHE=1 "
                             "skips it)\n")


needs_mount = pytest.mark.skipif(os.geteuid() != 0 or shutil.which("mount") is None,
                                 reason="mounting a tmpfs needs root")


@pytest.fixture
def mounted(tmp_path: Path) -> Iterator[Path]:
    folder = tmp_path / "mount"
    folder.mkdir()
    yield folder
    subprocess.run(["umount", str(folder)], check=False, capture_output=True)


@needs_mount
@pytest.mark.parametrize("options", ["ro", "size=12k"])
def test_a_read_only_or_full_cache_folder(project: Path, mounted: Path, options: str) -> None:
    if subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(mounted)],
                      capture_output=True, check=False).returncode != 0:
        pytest.skip("no tmpfs mount here")
    if options != "ro":  # leave the folder room for its first files only
        (mounted / "filler").write_bytes(b"x" * 4096)
    for index in range(20):
        (project / "s" / f"f{index}.frag").write_text(TYPO if index % 2 else PLAIN)
    env = environment(SHADERLAB_CACHE_DIR=str(mounted / "cache"))
    cold = run(project / "elsewhere", "lint", "--no-cache", "../s", env=env)
    for _ in range(3):
        code, out, err = run(project / "elsewhere", "lint", "../s", env=env)
        assert (code, out) == cold[:2]
        lines = err.splitlines()
        assert lines[:-1] == cold[2].splitlines() and "cannot write the cache" in lines[-1] or \
            lines == cold[2].splitlines()


def test_the_options_that_bypass_the_replay(project: Path, tmp_path: Path) -> None:
    fixable = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); ; }\n"
    (project / "s" / "plain.frag").write_text(fixable)
    primed(project, "../s")
    for options in (("--diff",), ("--driver",), ("--stage", "frag")):
        assert run(project / "elsewhere", "lint", *options, "../s") == \
            run(project / "elsewhere", "lint", "--no-cache", *options, "../s")
    report = tmp_path / "out.json"
    warm = run(project / "elsewhere", "lint", "--format", "json", "--output", str(report), "../s")
    text = report.read_text()
    assert warm == run(project / "elsewhere", "lint", "--no-cache", "--format", "json", "--output",
                       str(report), "../s")
    assert report.read_text() == text and '"results"' in text or text.startswith("{")
    fixed = run(project / "elsewhere", "lint", "--fix", "../s")
    assert "fixed" in fixed[2]
    assert run(project / "elsewhere", "lint", "../s") == run(project / "elsewhere", "lint", "--no-cache", "../s")


def test_an_edit_of_the_same_size_in_the_same_second(project: Path) -> None:
    """The record's real trust window: files written just before a run, then edited at once."""
    target = project / "s" / "plain.frag"
    time.sleep(2.2)  # the project's files are now old enough to be trusted
    target.write_text(PLAIN)
    first = run(project / "elsewhere", "lint", "../s", real=True)
    target.write_text(TYPO)
    os.utime(target, ns=(target.stat().st_atime_ns, target.stat().st_mtime_ns))
    assert run(project / "elsewhere", "lint", "../s", real=True) == \
        run(project / "elsewhere", "lint", "--no-cache", "../s", real=True) != first


# -- check's cache of compiles ----------------------------------------------------------------

FLAT, SPEC = ONE_CASE_FRAGMENT, ONE_CASE_SPEC


def checked(cwd: Path, *args: str) -> Result:
    code, out, err = run(cwd, "check", "--examples", "0", *args, real=True)
    return code, out, err


def check_warm_equals_cold(cwd: Path, before: Result, *args: str) -> None:
    warm, cold = checked(cwd, *args), checked(cwd, "--no-cache", *args)
    assert warm == cold and cold != before


@pytest.fixture
def spec(tmp_path: Path) -> Path:
    root = tmp_path / "checked"
    root.mkdir()
    (root / "pyproject.toml").write_text("[tool.shaderlab]\n")
    (root / "one.frag").write_text(FLAT)
    (root / "one.yaml").write_text(SPEC)
    return root


def check_primed(spec: Path, *args: str) -> Result:
    first = checked(spec.parent, *args)
    assert list((spec / ".shaderlab_cache" / "check").glob("[0-9a-f]*")), "no entry written"
    assert checked(spec.parent, *args) == first
    return first


def test_check_a_shader_edited_with_its_size_and_times_kept(spec: Path) -> None:
    before = check_primed(spec, "checked/one.yaml")
    shader = spec / "one.frag"
    seen = shader.stat()
    shader.write_text(FLAT.replace("= varyingColor;", "= varyingColoX;"))
    os.utime(shader, ns=(seen.st_atime_ns, seen.st_mtime_ns))
    check_warm_equals_cold(spec.parent, before, "checked/one.yaml")


def test_check_the_projects_defines_changed(spec: Path) -> None:
    (spec / "one.frag").write_text(FLAT.replace("= varyingColor;", "= TINT * varyingColor;"))
    (spec / "pyproject.toml").write_text('[tool.shaderlab.defines]\nTINT = "1.0"\n')
    before = check_primed(spec, "checked/one.yaml")
    (spec / "pyproject.toml").write_text('[tool.shaderlab.defines]\nTINT = "0.5"\n')
    check_warm_equals_cold(spec.parent, before, "checked/one.yaml")


def test_check_a_spec_moved_to_another_folder(spec: Path) -> None:
    before = check_primed(spec, "checked/one.yaml")
    (spec / "moved").mkdir()
    (spec / "one.yaml").rename(spec / "moved" / "one.yaml")
    (spec / "moved" / "one.frag").write_text(FLAT.replace("= varyingColor;", "= varyingColor.bgra;"))
    check_warm_equals_cold(spec.parent, before, "checked/moved/one.yaml")


def test_check_an_included_file_edited(spec: Path) -> None:
    (spec / "one.frag").write_text(FLAT.replace(
        "out vec4", '#extension GL_GOOGLE_include_directive : require\n#include "tint.glsl"\nout vec4'
    ).replace("= varyingColor;", "= tint(varyingColor);"))
    (spec / "tint.glsl").write_text("vec4 tint(vec4 c) { return c; }\n")
    before = checked(spec.parent, "checked/one.yaml")
    assert checked(spec.parent, "checked/one.yaml") == before
    (spec / "tint.glsl").write_text("vec4 tint(vec4 c) { return c.bgra; }\n")
    check_warm_equals_cold(spec.parent, before, "checked/one.yaml")


def test_check_an_entry_planted_by_another_user(spec: Path) -> None:
    before = check_primed(spec, "checked/one.yaml")
    (spec / "one.frag").write_text(FLAT.replace("= varyingColor;", "= varyingColoX;"))
    after = checked(spec.parent, "checked/one.yaml")
    assert after != before
    # every entry now (the new shader's too) replaced by the old shader's, as another user could
    entries = sorted((spec / ".shaderlab_cache" / "check").glob("[0-9a-f]*"), key=os.path.getmtime)
    planted = entries[0].read_bytes()
    for entry in entries:
        entry.write_bytes(planted)
        os.chown(entry, 65534, 65534)
    assert checked(spec.parent, "checked/one.yaml") == after


def test_an_include_edited_while_its_file_is_linted(project: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The include changes after the key is made and before glslang reads it: the findings of
    the new text must not be filed under the old text's key."""
    import shaderlab.lint.cache as lint_cache

    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(project / "cache"))
    monkeypatch.delenv("SHADERLAB_NO_CACHE", raising=False)
    common, shader = project / "a" / "common.glsl", str(project / "a" / "lit.frag")
    real = lint_cache.lint_planned

    def edited_meanwhile(*args: object, **kwargs: object) -> object:
        common.write_text(BAD_COMMON)
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(lint_cache, "lint_planned", edited_meanwhile)
    assert [d.code for d in lint_cache.lint_cached([shader]).result.diagnostics] == ["GL003", "GL001"]
    monkeypatch.setattr(lint_cache, "lint_planned", real)
    common.write_text(GOOD_COMMON)  # the text the key was made with, back
    assert lint_cache.lint_cached([shader]).result.diagnostics == \
        lint_cache.lint_cached([shader], cache=False).result.diagnostics == []
