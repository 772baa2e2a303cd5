"""Lint after a check of the same files (as grading does): the check's compile is taken, not
made again, and the findings are those of a lint on its own. Real glslang."""
from __future__ import annotations

from pathlib import Path

import pytest

from shaderlab.compile import compile_for_check, find_compiler, libglslang, memo
from shaderlab.glsl.stages import Stage
from shaderlab.lint.api import lint_paths
from shaderlab.lint.config import config_for

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "shader_specs"
SHADERS = sorted(p.resolve() for folder in ("tests/student_shaders", "tests/class_example")
                 for p in (ROOT / folder).rglob("*") if p.suffix in (".vert", ".frag"))


def _lint(path: Path) -> list[object]:
    course = config_for(SPECS)._replace(programs=(), declares_programs=False)
    return list(lint_paths([str(path)], compiler=find_compiler(), config=course, suppressions=False).diagnostics)


def test_the_shaders_include_one_that_does_not_compile() -> None:
    assert ROOT / "tests" / "class_example" / "eve_compile_error" / "gouraud.vert" in SHADERS


@pytest.mark.parametrize("path", SHADERS, ids=[f"{p.parent.name}/{p.name}" for p in SHADERS])
def test_lint_after_a_check_finds_the_same_without_compiling_again(path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    memo.clear()
    alone = _lint(path)
    stage = Stage.VERTEX if path.suffix == ".vert" else Stage.FRAGMENT
    compile_for_check(find_compiler(), [(stage, path)], {})
    forked: list[int] = []
    isolated_each = libglslang.isolated_each

    def counting(computes):  # type: ignore[no-untyped-def]
        forked.append(len(computes))
        return isolated_each(computes)

    monkeypatch.setattr(libglslang, "isolated_each", counting)
    assert _lint(path) == alone
    assert forked == []  # no glslang compile, and no child for the rules
    memo.clear()
    assert _lint(path) == alone
    assert forked != []  # without the check's compile, lint compiles in a child as before
