"""Reflection: the library's TProgram::dumpReflection gives glslangValidator -l -q's answer."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from test_glslang_lib import CORPORA, TRICKY, shader_files

from shaderlab.compile import CompileFailed, Compiler, reflect
from shaderlab.compile.inprocess import reflect_in_process
from shaderlab.compile.process import reflect_with_process
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Reflection
from shaderlab.lint.files import group_programs

Outcome = tuple[str, Reflection | list[object]]


@pytest.fixture(scope="module")
def compiler(library_compiler: Compiler) -> Compiler:
    return library_compiler


def _outcome(reflector: object, compiler: Compiler, program: list[tuple[Stage, Path]]) -> Outcome | None:
    try:
        result = reflector(compiler, program)  # type: ignore[operator]
    except CompileFailed as error:
        return "failed", [tuple(d) for d in error.diagnostics]
    return None if result is None else ("reflected", result)


def _programs(files: list) -> list[list[tuple[Stage, Path]]]:  # type: ignore[type-arg]
    singles, programs = group_programs(files)
    return ([[(f.stage, f.path)] for f in singles] + [[(f.stage, f.path) for f in p] for p in programs]
            + [[(f.stage, f.path)] for p in programs for f in p])


def _assert_same(compiler: Compiler, programs: list[list[tuple[Stage, Path]]]) -> int:
    """Both backends agree on every program; how many the library answered itself."""
    answered = 0
    process = compiler._replace(library=None)
    for program in programs:
        library = _outcome(reflect_in_process, compiler, program)
        expected = _outcome(reflect_with_process, process, program)
        if library is not None:
            answered += 1
            assert library == expected, program
        assert _outcome(lambda c, p: reflect(c, p), compiler, program) == expected, program
    return answered


@pytest.mark.parametrize("folder", CORPORA, ids=lambda p: p.name)
def test_identical_reflection_on_the_project_shaders(compiler: Compiler, folder: Path) -> None:
    programs = _programs(shader_files([folder]))
    assert _assert_same(compiler, programs) == len(programs)  # none was left to the processes


def test_identical_reflection_where_preprocessing_matters(compiler: Compiler, tmp_path: Path) -> None:
    for name, text in TRICKY.items():
        (tmp_path / name).write_text(text)
    programs = _programs(shader_files([tmp_path]))
    assert _assert_same(compiler, programs) > len(programs) // 2


def test_a_link_error_fails_in_process_as_it_does_in_a_process(compiler: Compiler, tmp_path: Path) -> None:
    (tmp_path / "a.vert").write_text(TRICKY["mismatch.vert"])
    (tmp_path / "a.frag").write_text(TRICKY["mismatch.frag"])
    program = [(Stage.VERTEX, tmp_path / "a.vert"), (Stage.FRAGMENT, tmp_path / "a.frag")]
    library = _outcome(reflect_in_process, compiler, program)
    assert library is not None and library[0] == "failed"
    assert library == _outcome(reflect_with_process, compiler._replace(library=None), program)


def test_reflection_in_process_starts_no_glslang_process(tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text(TRICKY["warn.frag"])
    script = (
        "import sys\nbefore = set(sys.modules)\nfrom pathlib import Path\n"
        "from shaderlab.compile import find_compiler, reflect\nfrom shaderlab.glsl.stages import Stage\n"
        f"reflection = reflect(find_compiler(), [(Stage.FRAGMENT, Path({str(shader)!r}))])\n"
        "print(sorted(reflection.outputs), 'subprocess' in set(sys.modules) - before)\n"
    )
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert run.stdout == "['fragColor'] False\n"


def test_reflection_keeps_the_checked_ast(compiler: Compiler) -> None:
    # Reflection compiles without -i: its logs must not replace the AST a check just made, or
    # the declarations read next (the outputs a fragment stage writes) come back empty.
    from shaderlab.compile import compile_shaders, declare

    path = (Path(__file__).parent.parent / "shaders" / "phong.frag").resolve()
    compile_shaders(compiler, [(Stage.FRAGMENT, path)])
    reflect(compiler, [(Stage.FRAGMENT, path)])
    assert list(declare(compiler, Stage.FRAGMENT, path).outputs) == ["fragColor"]
