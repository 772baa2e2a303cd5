"""Plain lint: a glslang 13.1.1 error the file itself shows wrong becomes a warning, and only
then; end to end on the real glslang, which also compiles the corrected file."""
from __future__ import annotations

from pathlib import Path

import pytest

from shaderlab.commands.lint import exit_code
from shaderlab.diagnostics import Severity
from shaderlab.glsl.stages import Stage
from shaderlab.lint.api import lint_paths
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.spec_allows import SUFFIX, _hoist_structs, correction_for

LOD_VERTEX = ("{version}uniform sampler2D t;\nvoid main() {{\n"
              "    gl_Position = texture2DLod(t, vec2(0.5), 0.0){tail};\n}}\n")
NESTED = ("{version}struct Outer {{\n    struct Inner {{\n        float x;\n    }} inner;\n    float y;\n}};\n"
          "void main() {{\n    Outer o = Outer(Inner(1.0), 2.0);\n    gl_FragColor = vec4(o.inner.x{tail}, o.y, 0.0, 1.0);\n}}\n")
INVERSE = ("#version {version}\nuniform {matrix} m;\nout vec4 color;\n"
           "void main() {{\n    color = vec4(inverse(m)[0]{tail}, 1.0);\n}}\n")


@pytest.mark.parametrize(("name", "text", "valid"), [
    ("lod.vert", LOD_VERTEX.format(version="#version 110\n", tail=""), True),
    ("lod.vert", LOD_VERTEX.format(version="#version 120\n", tail=""), True),
    ("lod.vert", LOD_VERTEX.format(version="", tail=""), True),  # no #version: GLSL 1.10
    # A later error of the code's own stays one, though glslang stopped at the first.
    ("lod.vert", LOD_VERTEX.format(version="#version 110\n", tail=" * undeclared"), False),
    # Only the vertex shader has the Lod lookups without the extension.
    ("lod.frag", LOD_VERTEX.format(version="#version 110\n", tail="").replace("gl_Position", "gl_FragColor"),
     False),
    # What only the extension adds is no GLSL 1.10.
    ("lod.vert", LOD_VERTEX.format(version="#version 110\n", tail=" + texture2DGradARB(t, vec2(0.5), "
                                   "vec2(0.0), vec2(0.0))"), False),
    ("nested.frag", NESTED.format(version="#version 110\n", tail=""), True),
    ("nested.frag", NESTED.format(version="", tail=""), True),
    # GLSL 1.20 removed embedded structure definitions.
    ("nested.frag", NESTED.format(version="#version 120\n", tail=""), False),
    ("nested.frag", NESTED.format(version="#version 110\n", tail=" + missing"), False),
    ("inverse.frag", INVERSE.format(version="140", matrix="mat3", tail=""), True),
    # inverse() takes square float matrices only.
    ("inverse.frag", INVERSE.format(version="140", matrix="mat2x3", tail=""), False),
    ("inverse.frag", INVERSE.format(version="130", matrix="mat3", tail=""), False),
    ("inverse.frag", INVERSE.format(version="140", matrix="mat3", tail=" + undeclared"), False),
])
def test_plain_lint_verdict(tmp_path: Path, name: str, text: str, valid: bool) -> None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    result = lint_paths([str(path)])
    assert not result.problems
    assert (exit_code(result, strict=False) == 0) is valid
    corrected = [d for d in result.diagnostics if d.message.endswith(SUFFIX)]
    assert bool(corrected) is valid
    assert all(d.severity is Severity.WARNING for d in corrected)


def test_the_driver_decides_with_driver(tmp_path: Path) -> None:
    """With --driver the correction does not run: the driver's verdict decides."""
    path = tmp_path / "lod.vert"
    path.write_text(LOD_VERTEX.format(version="#version 110\n", tail=""), encoding="utf-8")
    result = lint_paths([str(path)], driver=True)
    assert not any(d.message.endswith(SUFFIX) for d in result.diagnostics)
    assert exit_code(result, strict=False) == 0  # Mesa accepts it: glslang's limit yields


def test_hoisting_keeps_lines_and_moves_every_embedded_definition() -> None:
    text = ("#version 110\nstruct O {\n    struct A { float x; } a;\n    struct B {\n        vec2 v;\n    } b;\n};\n"
            "void main() { O o; gl_FragColor = vec4(o.a.x); }\n")
    file = ShaderFile(Path("h.frag"), Stage.FRAGMENT, text)
    hoisted = _hoist_structs(text, file.tokens)
    assert hoisted is not None
    assert hoisted.count("\n") == text.count("\n")
    assert hoisted.index("struct A") < hoisted.index("struct B") < hoisted.index("struct O")
    assert "    A a;" in hoisted and "    B" in hoisted


def test_hoisting_two_deep() -> None:
    text = "#version 110\nstruct O { struct A { struct B { float x; } b; } a; };\n"
    file = ShaderFile(Path("h.frag"), Stage.FRAGMENT, text)
    assert _hoist_structs(text, file.tokens) == (
        "#version 110\nstruct B { float x; }; struct A { B b; }; struct O { A a; };\n")


@pytest.mark.parametrize("text", [
    "#version 110\nstruct O { struct { float x; } a; };\n",  # unnamed: no name to leave behind
    "#version 110\nuniform struct O { struct A { float x; } a; } u;\n",  # qualifiers first
])
def test_hoisting_declines_what_it_cannot_undo(text: str) -> None:
    file = ShaderFile(Path("h.frag"), Stage.FRAGMENT, text)
    assert _hoist_structs(text, file.tokens) is None


def test_other_messages_are_not_corrected() -> None:
    file = ShaderFile(Path("a.vert"), Stage.VERTEX, "#version 110\nvoid main() {}\n")
    assert correction_for(file, "'texture2DGradARB' : required extension not requested: "
                                "GL_ARB_shader_texture_lod") is None
    assert correction_for(file, "'x' : undeclared identifier") is None
    es = ShaderFile(Path("a.vert"), Stage.VERTEX, "precision mediump float;\nvoid main() {}\n")
    assert correction_for(es, "'texture2DLod' : required extension not requested: GL_ARB_shader_texture_lod") is None
