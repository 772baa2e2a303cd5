"""lint --driver's policy: a rejection decides unless it is the rejecting compiler's own limit.

The message classes are tested on the two compilers' own wording, then the exit status end to
end on the real glslang and the real llvmpipe driver, one shader per class.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from shaderlab.commands.lint import exit_code
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.api import lint_paths
from shaderlab.lint.limits import driver_limit, glslang_gap, glslang_limit

CASES = Path(__file__).parent / "rule_cases"


def glslang(*messages: tuple[Severity, str]) -> list[Diagnostic]:
    return [Diagnostic("a.frag", 3, None, "GL001" if s is Severity.ERROR else "GL020", s, m)
            for s, m in messages]


def mesa(*messages: tuple[str, str]) -> list[tuple[str, int | None, int | None, str, str]]:
    return [("a.frag", 3, 1, kind, text) for kind, text in messages]


E, W = Severity.ERROR, Severity.WARNING


@pytest.mark.parametrize(("found", "limit"), [
    (glslang((E, "'#extension' : extension not supported: GL_EXT_draw_instanced")), True),
    (glslang((W, "'#extension' : extension not supported: GL_NV_gpu_shader5"),
             (E, "'variable indexing sampler array' : not supported for this version or the "
                 "enabled extensions")), True),
    (glslang((W, "'#extension' : extension is only partially supported: GL_ARB_gpu_shader5"),
             (E, "'textureGatherOffsets' : no matching overloaded function found")), True),
    # A feature the #version lacks, with no extension missing: the code's fault.
    (glslang((E, "'\"offset\" on block member' : not supported for this version or the enabled "
                 "extensions")), False),
    # The first error is no cascade of the missing extension: a verdict on the code.
    (glslang((W, "'#extension' : extension not supported: GL_EXT_texture_array"),
             (E, "'[' : array index out of range '3'"),
             (E, "'texture2DArray' : no matching overloaded function found")), False),
    (glslang((E, "'x' : undeclared identifier")), False),
    (glslang(), False),
    # glslang's gating of GLSL 1.10 features: the vertex shader's Lod lookups, embedded structs.
    (glslang((E, "'texture2DLod' : required extension not requested: GL_ARB_shader_texture_lod")), True),
    (glslang((E, "'textureCubeLod': required extension not requested: GL_ARB_shader_texture_lod")), True),
    # Any other feature glslang says needs an extension the file did not ask for: the code's fault.
    (glslang((E, "'attribute' : required extension not requested: GL_EXT_control_flow_attributes")), False),
    (glslang((E, "'' : cannot nest a structure definition inside a structure or block")), True),
])
def test_glslang_limits(found: list[Diagnostic], limit: bool) -> None:
    assert (glslang_limit(found) is not None) is limit


UBO_130 = "#version 130\n#extension GL_ARB_uniform_buffer_object : require\n"


@pytest.mark.parametrize(("found", "source", "gap"), [
    # glslang knows the extension (no warning) but lacks what it adds at this version.
    (glslang((E, "'' : syntax error, unexpected IDENTIFIER")), UBO_130, True),
    (glslang((E, "'gl_InstanceIDARB' : undeclared identifier")),
     "#version 130\n#extension GL_ARB_draw_instanced : enable\n", True),
    # No extension turned on: a syntax error is the code's.
    (glslang((E, "'' : syntax error, unexpected IDENTIFIER")), "#version 130\n", False),
    (glslang((E, "'' : syntax error, unexpected IDENTIFIER")),
     "#version 130\n#extension GL_ARB_uniform_buffer_object : disable\n", False),
    # glslang said the extension is missing: that is glslang_limit's case, not a silent gap.
    (glslang((W, "'#extension' : extension not supported: GL_NV_gpu_shader5"),
             (E, "'' : syntax error, unexpected IDENTIFIER")), "#extension GL_NV_gpu_shader5 : enable\n", False),
    # The first error is of no kind a missing extension causes.
    (glslang((E, "'[' : array index out of range '3'")), UBO_130, False),
    # A built-in glslang declares from a later version than the specification does.
    (glslang((E, "'inverse': no matching overloaded function found")), "#version 140\n", True),
    (glslang((E, "'determinant': no matching overloaded function found")), "#version 140\n", False),
    (glslang(), UBO_130, False),
])
def test_glslang_gaps(found: list[Diagnostic], source: str, gap: bool) -> None:
    assert (glslang_gap(found, source) is not None) is gap


@pytest.mark.parametrize(("found", "limit"), [
    (mesa(("error", "extension `GL_EXT_debug_printf' unsupported in fragment shader")), True),
    (mesa(("error", "GLSL 4.60 is not supported. Supported versions are: 1.10, 1.20")), True),
    (mesa(("error", "the compatibility profile is not supported")), True),
    (mesa(("error", "unrecognized layout identifier `set'")), True),
    (mesa(("error", "include </color.glsl> not found")), True),
    (mesa(("warning", "extension `GL_KHR_shader_subgroup_vote' unsupported in compute shader"),
          ("error", "`gl_SubgroupInvocationID' undeclared"),
          ("error", "cannot construct `uvec4' from a non-numeric data type")), True),
    (mesa(("warning", "extension `GL_3DL_array_objects' unsupported in fragment shader"),
          ("error", "literal value `5000000000' out of range"),
          ("error", "`x' undeclared")), False),
    # The shader's own #error on a macro Mesa does not define (an extension it lacks).
    (mesa(("error", "#error GL_ARB_bindless_texture is not defined")), True),
    (mesa(("error", "initializer of const variable `x' must be a constant expression")), False),
    (mesa(("warning", "`v2' used uninitialized")), False),
])
def test_driver_limits(found: list[tuple[str, int | None, int | None, str, str]], limit: bool) -> None:
    assert (driver_limit(found) is not None) is limit


@pytest.mark.parametrize(("case", "plain", "driven"), [
    # glslang accepts, the driver rejects for a reason of the code: the driver's verdict fails it
    # (and plain lint's SL513, a GLSL 1.10 const initialized by a built-in call).
    ("SL801/bad_const_builtin_110.frag", 1, 1),
    # The same without #version: GLSL 1.10 for both compilers, the same verdict.
    ("SL801/bad_no_version.vert", 1, 1),
    # Without #version and speaking ES: glslang reads ES 1.00, the driver 1.10, so a warning.
    ("SL801/bad_no_version_es.vert", 0, 0),
    # The driver rejects for its own limits (an extension, a profile): glslang's acceptance wins.
    ("SL801/bad_driver_lacks_extension.frag", 0, 0),
    ("SL801/bad_compatibility.frag", 0, 0),
    # glslang rejects for its own limit, the driver accepts: the driver's acceptance wins.
    ("SL802/bad_glslang_lacks_extension.frag", 1, 0),
    ("SL802/bad_arrays_of_arrays.frag", 1, 0),
    # Both reject for reasons of the code.
    ("SL802/good_both_reject.frag", 1, 1),
    ("SL801/good_core.frag", 0, 0),
])
def test_which_compiler_decides_the_exit_status(case: str, plain: int, driven: int,
                                                tmp_path: Path) -> None:
    shader = tmp_path / Path(case).name  # alone: no same-stem partner
    shader.write_text((CASES / case).read_text())
    assert exit_code(lint_paths([str(shader)]), strict=False) == plain
    assert exit_code(lint_paths([str(shader)], driver=True), strict=False) == driven


def test_a_limit_of_glslang_is_a_warning_that_says_why(tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text((CASES / "SL802/bad_glslang_lacks_extension.frag").read_text())
    found = lint_paths([str(shader)], driver=True).diagnostics
    first = next(d for d in found if d.code == "GL001")
    assert (first.severity, first.message) == (
        Severity.WARNING, "'#extension': extension not supported: GL_ARB_arrays_of_arrays "
        "(glslang's own limit: with --driver the GL driver's verdict decides)")


def test_a_trusted_driver_rejection_is_an_error_and_a_limit_a_warning(tmp_path: Path) -> None:
    trusted, limited = tmp_path / "t.frag", tmp_path / "l.frag"
    trusted.write_text((CASES / "SL801/bad_const_builtin_110.frag").read_text())
    limited.write_text((CASES / "SL801/bad_driver_lacks_extension.frag").read_text())
    found = {Path(d.path).name: d for d in lint_paths([str(trusted), str(limited)], driver=True).diagnostics
             if d.code == "SL801"}
    assert found["t.frag"].severity is Severity.ERROR
    assert found["l.frag"].severity is Severity.WARNING
    assert found["l.frag"].message.endswith("(the driver's own limit, not a verdict on the GLSL)")


UBO_130_BLOCK = UBO_130 + "layout(std140) uniform Params { float k; };\nout vec4 color;\n"


@pytest.mark.parametrize(("source", "plain", "driven"), [
    # glslang lacks GL_ARB_uniform_buffer_object's layout in 1.30 without saying so; the driver
    # accepts the file: its acceptance wins.
    (UBO_130_BLOCK + "void main() { color = vec4(k); }\n", 1, 0),
    # The same gap, but the driver rejects the file too: glslang's error stands.
    (UBO_130_BLOCK + "void main() { color = vec4(k) + ; }\n", 1, 1),
    # inverse() is GLSL 1.40; glslang declares it from 1.50. Plain lint shows it from the code
    # alone (shaderlab.lint.spec_allows): a mat3 argument.
    ("#version 140\nuniform mat3 m;\nout vec4 color;\nvoid main() { color = vec4(inverse(m)[0], 1.0); }\n", 0, 0),
    ("#version 140\nuniform mat3 m;\nout vec4 color;\nvoid main() { color = vec4(inverse(m)[0], 1.0) + ; }\n",
     1, 1),
    # determinant() is GLSL 1.50: glslang is right, and Mesa's acceptance does not overrule it.
    ("#version 140\nuniform mat3 m;\nout vec4 color;\nvoid main() { color = vec4(determinant(m)); }\n", 1, 1),
])
def test_a_gap_of_glslang_yields_only_to_the_drivers_acceptance(source: str, plain: int, driven: int,
                                                                 tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text(source)
    assert exit_code(lint_paths([str(shader)]), strict=False) == plain
    assert exit_code(lint_paths([str(shader)], driver=True), strict=False) == driven
