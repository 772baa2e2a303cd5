"""check's compiles through the persistent store: a warm run gives the cold run's reports byte for
byte and compiles nothing, every part of the key misses when it changes, broken entries cost only
time, and a warm ``shaderlab check`` process loads no glslang."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_helpers import ONE_CASE_FRAGMENT, ONE_CASE_SPEC, check

import shaderlab.compile.check_cache as check_cache
from shaderlab.compile import memo, project
from shaderlab.compile.check_cache import NAMESPACE
from shaderlab.compile.messages import Program
from shaderlab.glsl.stages import Stage

ROOT = Path(__file__).parent.parent
SPECS = ROOT / "shader_specs"
PHONG = SPECS / "phong_fragment.yaml"
PROGRAM = SPECS / "gouraud_program.yaml"
VERTEX = SPECS / "gouraud_vertex.yaml"
WRONG = Path(__file__).parent / "student_shaders" / "wrong" / "phong_no_normalize.frag"

FRAGMENT, SPEC = ONE_CASE_FRAGMENT, ONE_CASE_SPEC
BROKEN = FRAGMENT.replace("fragColor = varyingColor;", "fragColor = varyingColour;")


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """The cache on, in a folder of its own."""
    folder = tmp_path / "cache"
    monkeypatch.delenv("SHADERLAB_NO_CACHE", raising=False)
    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(folder))
    monkeypatch.chdir(ROOT)
    yield folder


@pytest.fixture
def compiled(monkeypatch: pytest.MonkeyPatch) -> list[list[str]]:
    """The files each compile_for_check call of check compiled (the ones not found in the cache)."""
    calls: list[list[str]] = []
    real = check_cache.compile_for_check

    def spy(compiler: object, files: Program, *args: object) -> object:
        calls.append([str(path) for _, path in files])
        return real(compiler, files, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(check_cache, "compile_for_check", spy)
    return calls


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shaderlab check ARGS`` as a new process runs it: nothing remembered from a run before
    but what the cache folder holds."""
    memo.clear()
    project.pyprojects_above.cache_clear()
    project._options_in.cache_clear()
    return check(capsys, *args)


def without_times(report: str) -> str:
    return re.sub(r'"seconds": [0-9.e-]+', '"seconds": 0', report)


def entries(folder: Path) -> list[Path]:
    found = folder / NAMESPACE
    return sorted(p for p in found.iterdir() if not p.name.startswith(".")) if found.is_dir() else []


@pytest.mark.parametrize("arguments", [
    [str(PHONG)],
    [str(PHONG), "--shader", f"fragment={WRONG}"],
    [str(PROGRAM)],
    [str(VERTEX)],
], ids=["passing", "failing", "program", "vertex"])
def test_a_warm_run_gives_the_cold_runs_reports_and_compiles_nothing(
        cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str],
        arguments: list[str]) -> None:
    for form in ("text", "json"):
        uncached = run(capsys, *arguments, "--format", form, "--no-cache")
        cold = run(capsys, *arguments, "--format", form)
        compiles = len(compiled)
        warm = run(capsys, *arguments, "--format", form)
        assert len(compiled) == compiles, "the warm run compiled again"
        assert [without_times(r[1]) for r in (cold, warm)] == [without_times(uncached[1])] * 2
        assert (cold[0], cold[2]) == (warm[0], warm[2]) == (uncached[0], uncached[2])
    assert entries(cache)


def test_a_compile_error_is_kept_and_reported_alike(
        tmp_path: Path, cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "one.frag").write_text(BROKEN)
    (tmp_path / "one.yaml").write_text(SPEC)
    cold = run(capsys, str(tmp_path / "one.yaml"), "--format", "json")
    warm = run(capsys, str(tmp_path / "one.yaml"), "--format", "json")
    assert len(compiled) == 1
    assert without_times(cold[1]) == without_times(warm[1])
    result = json.loads(warm[1])["results"][0]
    assert (warm[0], result["reason"]) == (1, "compile error")
    assert "varyingColour" in result["message"]


def test_a_changed_shader_misses(
        tmp_path: Path, cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "one.frag").write_text(FRAGMENT)
    (tmp_path / "one.yaml").write_text(SPEC)
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    (tmp_path / "one.frag").write_text(BROKEN)
    code, out, _ = run(capsys, str(tmp_path / "one.yaml"))
    assert (code, len(compiled)) == (1, 2)
    assert "compile error" in out.splitlines()[0]
    (tmp_path / "one.frag").write_text(FRAGMENT)
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    assert len(compiled) == 2  # the first entry again
    assert len(entries(cache)) == 2


def test_the_project_options_are_part_of_the_key(
        tmp_path: Path, cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "one.frag").write_text(FRAGMENT.replace("= varyingColor;", "= varyingColor * SCALE;"))
    (tmp_path / "one.yaml").write_text(SPEC)
    (tmp_path / "pyproject.toml").write_text('[tool.shaderlab]\ndefines = {SCALE = "1.0"}\n')
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    (tmp_path / "pyproject.toml").write_text('[tool.shaderlab]\ndefines = {SCALE = "2.0"}\n')
    code, out, _ = run(capsys, str(tmp_path / "one.yaml"))
    assert (code, len(compiled)) == (1, 2)
    assert "wrong output" in out.splitlines()[0]


def test_a_broken_entry_is_a_miss(
        cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    cold = run(capsys, str(PHONG))
    [entry] = entries(cache)
    entry.write_bytes(entry.read_bytes()[:40])
    again = run(capsys, str(PHONG))
    assert len(compiled) == 2 and again == cold
    data = entry.read_bytes()
    entry.write_bytes(data[:16] + bytes(len(data) - 16))  # the checksum no longer matches
    assert run(capsys, str(PHONG)) == cold and len(compiled) == 3


def test_an_entry_of_another_layout_is_a_miss(tmp_path: Path) -> None:
    import marshal

    files = [(Stage.FRAGMENT, tmp_path / "one.frag")]
    assert check_cache._decode(marshal.dumps(("not", "an", "entry")), files) is None
    assert check_cache._decode(marshal.dumps(((), None)), files) is None
    assert check_cache._decode(b"garbage", files) is None


def test_no_cache_and_the_variable_write_nothing(
        cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    assert run(capsys, str(PHONG), "--no-cache")[0] == 0
    monkeypatch.setenv("SHADERLAB_NO_CACHE", "1")
    assert run(capsys, str(PHONG))[0] == 0
    assert run(capsys, str(PHONG))[0] == 0
    assert len(compiled) == 3 and not cache.exists()


def test_a_project_that_turns_the_cache_off(
        tmp_path: Path, cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SHADERLAB_CACHE_DIR")
    (tmp_path / "one.frag").write_text(FRAGMENT)
    (tmp_path / "one.yaml").write_text(SPEC)
    (tmp_path / "pyproject.toml").write_text("[tool.shaderlab]\ncache = false\n")
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    assert len(compiled) == 2 and not (tmp_path / ".shaderlab_cache").exists()
    (tmp_path / "pyproject.toml").write_text('[tool.shaderlab]\ncache-dir = "build/cache"\n')
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    assert len(compiled) == 3 and entries(tmp_path / "build" / "cache")


def test_a_cache_that_cannot_be_written_warns_once_and_checks(
        tmp_path: Path, cache: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "a-file").write_text("")
    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(tmp_path / "a-file" / "cache"))
    code, out, err = run(capsys, str(PHONG), str(VERTEX))
    assert code == 0 and out.splitlines()[-1] == "2 specs: 2 passed, 0 failed"
    [warning] = err.splitlines()
    assert warning.startswith(f"shaderlab: warning: cannot write the cache in {tmp_path / 'a-file' / 'cache'}: ")
    assert warning.endswith("running uncached (hint: --no-cache or SHADERLAB_NO_CACHE=1 skips it)")


def test_a_file_with_an_include_is_not_cached(
        tmp_path: Path, cache: Path, compiled: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "color.glsl").write_text("vec4 shown(vec4 c) { return c; }\n")
    (tmp_path / "one.frag").write_text(FRAGMENT.replace(
        "out vec4 fragColor;", '#extension GL_GOOGLE_include_directive : require\n#include "color.glsl"\n'
        "out vec4 fragColor;").replace("= varyingColor;", "= shown(varyingColor);"))
    (tmp_path / "one.yaml").write_text(SPEC)
    assert run(capsys, str(tmp_path / "one.yaml"))[0] == 0
    (tmp_path / "color.glsl").write_text("vec4 shown(vec4 c) { return c * 2.0; }\n")
    code, out, _ = run(capsys, str(tmp_path / "one.yaml"))
    assert (code, len(compiled)) == (1, 2)
    assert "wrong output" in out.splitlines()[0]
    assert not entries(cache)


def test_a_warm_check_process_loads_no_glslang_nor_yaml(tmp_path: Path) -> None:
    (tmp_path / "one.frag").write_text(FRAGMENT)
    (tmp_path / "one.yaml").write_text(SPEC)
    program = ("import sys\nfrom shaderlab.cli import main\ncode = main(['check', sys.argv[1]])\n"
               "print(code, 'shaderlab.compile.libglslang' in sys.modules, 'shaderlab.compile.process' in sys.modules,"
               " 'yaml' in sys.modules)\n")
    env = {**os.environ, "SHADERLAB_CACHE_DIR": str(tmp_path / "cache"), "PYTHONPATH": str(ROOT)}
    env.pop("SHADERLAB_NO_CACHE", None)
    runs = [subprocess.run([sys.executable, "-c", program, str(tmp_path / "one.yaml")], env=env, cwd=tmp_path,
                           capture_output=True, text=True, timeout=120) for _ in range(2)]
    assert [r.stdout.splitlines()[-1] for r in runs] == ["0 True False True", "0 False False False"]
    assert [r.stderr for r in runs] == ["", ""]


def test_a_wrong_cache_setting_is_one_line_naming_the_file(
        tmp_path: Path, cache: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SHADERLAB_CACHE_DIR")
    (tmp_path / "one.frag").write_text(FRAGMENT)
    (tmp_path / "one.yaml").write_text(SPEC)
    (tmp_path / "pyproject.toml").write_text('[tool.shaderlab]\ncache = "yes"\n')
    code, out, err = run(capsys, str(tmp_path / "one.yaml"))
    assert (code, out) == (2, "")
    assert err == (f"shaderlab: error: {tmp_path}/pyproject.toml:2: [tool.shaderlab] cache: expected true or "
                   "false, got 'yes'\n")
