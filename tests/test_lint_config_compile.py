"""[tool.shaderlab] include and defines reach every compile (lint's glslang pass, its ASTs, and
`shaderlab check` on the GPU), and each file gets the configuration of its own pyproject.toml.
Real glslang, both backends; real llvmpipe for check."""
from __future__ import annotations

from pathlib import Path

import pytest
from cli_helpers import lint, write

from shaderlab.cli import main
from shaderlab.compile import BACKEND_VAR
from shaderlab.compile.project import gl_source

# Compiles only where QUALITY is defined.
NEEDS_DEFINE = """#version 330 core
in vec4 varyingColor;
out vec4 fragColor;
void main() {
    fragColor = varyingColor * float(QUALITY) * 0.5;
}
"""
# Compiles only where include/ is searched; the unused uniform proves the AST rules saw the file.
NEEDS_INCLUDE = """#version 330 core
#extension GL_GOOGLE_include_directive : require
#include "tint.glsl"
in vec4 varyingColor;
out vec4 fragColor;
uniform float unused;
void main() {
    fragColor = tint(varyingColor);
}
"""
TINT = "vec4 tint(vec4 c) { return c * float(QUALITY) * 0.5; }\n"
PROJECT = '[tool.shaderlab]\ninclude = ["include"]\ndefines = {QUALITY = "2"}\n'


@pytest.fixture(params=["library", "process"])
def backend(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> str:
    if request.param == "process":
        monkeypatch.setenv(BACKEND_VAR, "process")
    else:
        monkeypatch.delenv(BACKEND_VAR, raising=False)
    return str(request.param)


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)


def test_defines_reach_lint_compiles(tmp_path: Path, backend: str,
                                     capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"bare/color.frag": NEEDS_DEFINE, "project/color.frag": NEEDS_DEFINE,
                     "project/pyproject.toml": PROJECT})
    assert lint(capsys, "bare/color.frag") == (
        1, "bare/color.frag:5:38: GL003 'QUALITY': undeclared identifier\n"
           "1 error, 0 warnings in 1 file (1 file checked)\n", "")
    assert lint(capsys, "project/color.frag") == (0, "1 file checked, no problems\n", "")


def test_includes_reach_lint_compiles_and_its_asts(tmp_path: Path, backend: str,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"pyproject.toml": PROJECT, "include/tint.glsl": TINT,
                     "shaders/color.frag": NEEDS_INCLUDE})
    assert lint(capsys, "shaders/color.frag") == (
        0, "shaders/color.frag:6:15: SL301 uniform 'unused' is declared but never used\n"
           "0 errors, 1 warning in 1 file (1 file checked)\n", "")


def test_a_linked_program_gets_the_options_too(tmp_path: Path, backend: str,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    vertex = ("#version 330 core\nin vec4 p;\nout vec4 varyingColor;\n"
              "void main() {\n    varyingColor = p * float(QUALITY);\n    gl_Position = p;\n}\n")
    write(tmp_path, {"pyproject.toml": PROJECT, "color.vert": vertex, "color.frag": NEEDS_DEFINE})
    assert lint(capsys, "color.vert", "color.frag") == (0, "2 files checked, no problems\n", "")


def test_each_file_gets_the_configuration_of_its_own_pyproject(
        tmp_path: Path, backend: str, capsys: pytest.CaptureFixture[str]) -> None:
    # The outer project defines QUALITY; the inner one LEVEL and ignores SL301. Each file
    # compiles only with its own project's define.
    inner = NEEDS_DEFINE.replace("QUALITY", "LEVEL").replace("out vec4 fragColor;",
                                                           "out vec4 fragColor;\nuniform float spare;")
    write(tmp_path, {
        "pyproject.toml": '[tool.shaderlab]\ndefines = ["QUALITY=2"]\n',
        "outer.frag": NEEDS_DEFINE.replace("out vec4 fragColor;", "out vec4 fragColor;\nuniform float spare;"),
        "inner/pyproject.toml": '[tool.shaderlab]\ndefines = ["LEVEL=3"]\nignore = ["SL301"]\n',
        "inner/inner.frag": inner,
    })
    assert lint(capsys, ".") == (
        0, "outer.frag:4:15: SL301 uniform 'spare' is declared but never used\n"
           "0 errors, 1 warning in 1 file (2 files checked)\n", "")


def test_gl_source_puts_the_defines_after_version_and_keeps_line_numbers(tmp_path: Path) -> None:
    write(tmp_path, {"include/tint.glsl": TINT, "color.frag": NEEDS_INCLUDE})
    path = tmp_path / "color.frag"
    text = gl_source(path, {path: (f"-I{tmp_path / 'include'}", "-DQUALITY=2", "-DFAST")})
    # '#line N' numbers the next line N: 'in vec4 varyingColor;' is line 4 again.
    assert text.splitlines() == [
        "#version 330 core", "#define QUALITY 2", "#define FAST ", "#line 2", "",
        "#line 1", TINT.rstrip("\n"), "", "#line 4", *NEEDS_INCLUDE.splitlines()[3:]]
    assert gl_source(tmp_path / "include" / "tint.glsl") == TINT  # nothing to apply: the text


SPEC = """name: color scaled by QUALITY / 2
fragment: shaders/color.frag
model: passthrough
inputs:
  varyingColor: {box: {min: [0.0, 0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0, 1.0]}}
samples: 16
seed: 3
"""


def test_check_compiles_and_runs_with_the_projects_include_and_defines(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for folder in ("bare", "project"):
        write(tmp_path / folder, {"include/tint.glsl": TINT, "shaders/color.frag": NEEDS_INCLUDE,
                                  "color.yaml": SPEC})
    write(tmp_path, {"project/pyproject.toml": PROJECT})
    code = main(["check", "bare/color.yaml"])
    out, err = capsys.readouterr()
    assert (code, out.splitlines()[0]) == (
        1, "FAIL bare/color.yaml (bare/shaders/color.frag, model passthrough): compile error: "
           "color.frag:3: '#include': Could not process include directive for header name: tint.glsl")
    code = main(["check", "project/color.yaml"])
    out, err = capsys.readouterr()
    assert (code, err) == (0, "")
    assert out.splitlines()[0].startswith("PASS project/color.yaml")
