"""compile_for_check: one compile per spec's shaders, giving exactly what the separate calls
(compile_shaders, reflect, ast_texts) give, remembered per process (shaderlab.compile.memo)."""
from __future__ import annotations

import shutil
import threading
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest
from test_glslang_lib import CORPORA, TRICKY, shader_files

from shaderlab.check.run import CheckOptions, check_spec
from shaderlab.compare.results import SpecResult
from shaderlab.compile import (
    Compiled,
    CompileFailed,
    Compiler,
    Program,
    compile_for_check,
    compile_shaders,
    libglslang,
    memo,
    reflect,
)
from shaderlab.compile import inprocess as glslang_batch
from shaderlab.compile.api import compiles_as_alone
from shaderlab.compile.process import ast_texts_with_processes
from shaderlab.diagnostics import Severity
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Reflection
from shaderlab.lint.files import group_programs
from shaderlab.sandbox import fork

ROOT = Path(__file__).parent.parent
SPECS = ROOT / "shader_specs"
PHONG_SPEC = SPECS / "phong_fragment.yaml"
PROGRAM_SPEC = SPECS / "phong_program.yaml"
NO_PROPERTIES = CheckOptions(examples=0)


@pytest.fixture(scope="module")
def compiler(library_compiler: Compiler) -> Compiler:
    return library_compiler


@pytest.fixture(autouse=True)
def _empty_memo() -> Iterator[None]:
    memo.clear()
    yield
    memo.clear()


@pytest.fixture
def forks(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The children forked, by kind: the real work still runs in each of them."""
    started: list[str] = []
    real = fork.start

    def counting(work: object, limits: fork.Limits, **options: bool) -> fork.Child:
        # A compile child sends marshal'd results (sandbox.batch); the GPU child's own group.
        started.append("gpu" if options.get("own_group", True) else "compile")
        return real(work, limits, **options)  # type: ignore[arg-type]

    def spawned(pid: int, read_fd: int, limits: fork.Limits) -> fork.Child:
        # a process holding a GL context (an in-process test before) starts its GPU child fresh
        started.append("gpu")
        return real_adopt(pid, read_fd, limits)

    real_adopt = fork.adopt
    monkeypatch.setattr(fork, "start", counting)
    monkeypatch.setattr(fork, "adopt", spawned)
    return started


def _programs(files: list) -> list[Program]:  # type: ignore[type-arg]
    """Every single file, every linked program, and each program's files alone."""
    singles, programs = group_programs(files)
    return ([[(f.stage, f.path)] for f in singles] + [[(f.stage, f.path) for f in p] for p in programs]
            + [[(f.stage, f.path)] for p in programs for f in p])


def _reflected(compiler: Compiler, program: Program) -> tuple[str, object]:
    try:
        return "reflected", reflect(compiler, program)
    except CompileFailed as error:
        return "failed", list(error.diagnostics)


def _outcome(reflection: Reflection | CompileFailed | None) -> tuple[str, object] | None:
    if isinstance(reflection, CompileFailed):
        return "failed", list(reflection.diagnostics)
    return None if reflection is None else ("reflected", reflection)


def _assert_as_separate_calls(compiler: Compiler, program: Program, once: Compiled) -> None:
    separate = compile_shaders(compiler, program)
    assert {path: list(found) for path, found in once.diagnostics.items()} == separate, program
    failing = any(d.severity is Severity.ERROR for found in separate.values() for d in found)
    assert _outcome(once.reflection) == (None if failing else _reflected(compiler, program)), program


@pytest.mark.parametrize("folder", [*CORPORA, "tricky"], ids=lambda p: getattr(p, "name", p))
def test_one_compile_gives_what_the_separate_calls_give(
    compiler: Compiler, folder: Path | str, tmp_path: Path
) -> None:
    if folder == "tricky":
        for name, text in TRICKY.items():
            (tmp_path / name).write_text(text)
        folder = tmp_path
    assert isinstance(folder, Path)
    programs = _programs(shader_files([folder]))
    # A version-less vertex shader linked with an ES fragment shader is read as ES there, not as
    # alone: the separate calls answer for that program (and leave its ASTs to ast_texts).
    alone = [program for program in programs if compiles_as_alone(program)]
    assert len(programs) - len(alone) == (1 if folder == tmp_path else 0)
    for program in programs:
        once = compile_for_check(compiler, program)
        _assert_as_separate_calls(compiler, program, once)
        if program in alone:
            assert glslang_batch.compile_once_in_process(compiler, program) is not None
            # The -i texts a file gets compiled on its own, in this process, and through glslangValidator.
            assert once.asts == glslang_batch.ast_texts(compiler, program, isolate=False), program
        else:
            assert once.asts == {}
        memo.clear()
    assert len(alone) > 5


def test_the_asts_are_glslangvalidators(compiler: Compiler, tmp_path: Path) -> None:
    for name, text in TRICKY.items():
        (tmp_path / name).write_text(text)
    for program in _programs(shader_files([tmp_path])):
        if compiles_as_alone(program):
            assert compile_for_check(compiler, program).asts == \
                ast_texts_with_processes(compiler._replace(library=None), program), program


def test_the_process_backend_gives_the_same(compiler: Compiler, tmp_path: Path) -> None:
    for name, text in TRICKY.items():
        (tmp_path / name).write_text(text)
    process = compiler._replace(library=None)
    for program in _programs(shader_files([tmp_path])):
        once = compile_for_check(process, program)
        assert once.asts == {}  # left to ast_texts, as before: declare asks only where it links
        _assert_as_separate_calls(compiler, program, once)


def _quiet() -> None:
    """Let a finished check's waiting thread end: compiles fork only without other threads."""
    for thread in threading.enumerate():
        if thread is not threading.main_thread():
            thread.join(timeout=5)
    assert threading.active_count() == 1


def test_a_one_stage_check_forks_one_compile_child_and_one_gpu_child(forks: list[str]) -> None:
    _quiet()
    assert check_spec(PHONG_SPEC, options=NO_PROPERTIES).passed
    assert forks == ["compile", "gpu"]
    _quiet()
    forks.clear()
    assert check_spec(PHONG_SPEC, options=NO_PROPERTIES).passed
    assert forks == ["gpu"]  # the same shader again: compiled once per process


def test_a_program_check_forks_one_compile_child_and_one_gpu_child(forks: list[str]) -> None:
    _quiet()
    assert check_spec(PROGRAM_SPEC, options=NO_PROPERTIES).passed
    assert forks == ["compile", "gpu"]


def _spec_folder(tmp_path: Path) -> tuple[Path, Path, Path]:
    """Two specs of one shader: phong_fragment.yaml, and a copy with another seed."""
    (tmp_path / "shaders").mkdir()
    (tmp_path / "specs").mkdir()
    shader = tmp_path / "shaders" / "phong.frag"
    shutil.copy(ROOT / "shaders" / "phong.frag", shader)
    text = PHONG_SPEC.read_text()
    first, second = tmp_path / "specs" / "a.yaml", tmp_path / "specs" / "b.yaml"
    first.write_text(text)
    assert "\nseed: 1\n" in text
    second.write_text(text.replace("name: Phong fragment shader", "name: Phong again", 1)
                      .replace("\nseed: 1\n", "\nseed: 7\n"))
    return shader, first, second


def _checked(spec: Path) -> SpecResult:
    return replace(check_spec(spec, options=CheckOptions(isolate=False, examples=0)), seconds=0.0)


def test_results_are_identical_with_and_without_the_memo(forks: list[str], tmp_path: Path) -> None:
    shader, first, second = _spec_folder(tmp_path)
    remembered = [_checked(first), _checked(second)]
    assert forks == ["compile"]  # the second spec reuses the first one's compile
    assert len(memo.PROGRAMS) == 1
    forgotten = []
    for spec in (first, second):
        memo.clear()
        forgotten.append(_checked(spec))
    assert remembered == forgotten
    assert [r.passed for r in remembered] == [True, True]
    assert remembered[0].name != remembered[1].name


def test_a_shader_changed_on_disk_is_compiled_again(forks: list[str], tmp_path: Path) -> None:
    shader, first, _ = _spec_folder(tmp_path)
    assert _checked(first).passed
    shader.write_text(shader.read_text().replace("fragColor =", "fragColor = undefinedName +", 1))
    changed = _checked(first)
    assert forks == ["compile", "compile"]
    assert (changed.status, changed.reason) == ("failed", "compile error")
    assert "undeclared identifier" in (changed.message or "")
    memo.clear()
    assert _checked(first) == changed


def test_a_file_with_an_include_is_not_remembered(compiler: Compiler, tmp_path: Path) -> None:
    (tmp_path / "common.glsl").write_text("vec4 tint() { return vec4(1.0); }\n")
    shader = tmp_path / "a.frag"
    shader.write_text('#version 330 core\n#extension GL_GOOGLE_include_directive : require\n'
                      '#include "common.glsl"\nout vec4 color;\nvoid main() { color = tint(); }\n')
    assert memo.program_key(compiler, [(Stage.FRAGMENT, shader)], None) is None
    compile_for_check(compiler, [(Stage.FRAGMENT, shader)])
    assert len(memo.PROGRAMS) == 0


def test_the_memo_keeps_only_the_latest_entries() -> None:
    lru: memo.LRU[str, int] = memo.LRU(2)
    lru.put("a", 1)
    lru.put("b", 2)
    assert lru.get("a") == 1  # now the most recent
    lru.put("c", 3)
    assert (lru.get("a"), lru.get("b"), lru.get("c"), len(lru)) == (1, None, 3, 2)
    assert memo.PROGRAMS.size == memo.ASTS.size == memo.MEMO_ENTRIES == 256


def test_a_compile_child_that_dies_leaves_the_answer_to_glslangvalidator(
    compiler: Compiler, monkeypatch: pytest.MonkeyPatch
) -> None:
    program = [(Stage.VERTEX, ROOT / "shaders" / "phong.vert"), (Stage.FRAGMENT, ROOT / "shaders" / "phong.frag")]
    expected = compile_for_check(compiler, program)
    memo.clear()
    monkeypatch.setattr(libglslang, "isolated_each", lambda computes: [None] * len(computes))
    answered = compile_for_check(compiler, program)
    assert (answered.diagnostics, answered.reflection) == (expected.diagnostics, expected.reflection)
    assert isinstance(answered.reflection, Reflection) and answered.reflection.uniforms
    assert answered.asts == {}  # the processes make them when declare asks


def test_with_another_thread_running_the_separate_calls_answer(compiler: Compiler) -> None:
    program = [(Stage.FRAGMENT, ROOT / "shaders" / "phong.frag")]
    expected = compile_for_check(compiler, program)
    memo.clear()
    release = threading.Event()
    waiting = threading.Thread(target=release.wait)
    waiting.start()
    try:
        assert not libglslang.can_fork()
        answered = compile_for_check(compiler, program)
    finally:
        release.set()
        waiting.join()
    assert (answered.diagnostics, answered.reflection) == (expected.diagnostics, expected.reflection)
