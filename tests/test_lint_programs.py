"""Programs as real code bases have them: every stage, the tutorial naming conventions,
[tool.shaderlab.programs] with shared shaders and globs, and the note about unlinked files.
Real glslang throughout; the configuration's include and defines are tests/test_lint_config_compile.py."""
from __future__ import annotations

from pathlib import Path

import pytest
from cli_helpers import lint, write

from shaderlab.glsl.stages import Stage, detect_stage, name_parts
from shaderlab.lint.files import ShaderFile, group_programs

VERTEX_TO_TESS = """#version 410 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
out vec3 vPosition;
out vec3 vNormal;
void main() {
    vPosition = position;
    vNormal = normal;
}
"""
TESS_CONTROL = """#version 410 core
layout(vertices = 3) out;
in vec3 vPosition[];
in vec3 vNormal[];
out vec3 tcPosition[];
out vec3 tcNormal[];
uniform float level;
void main() {
    tcPosition[gl_InvocationID] = vPosition[gl_InvocationID];
    tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
    if (gl_InvocationID == 0) {
        gl_TessLevelInner[0] = level;
        gl_TessLevelOuter[0] = level;
        gl_TessLevelOuter[1] = level;
        gl_TessLevelOuter[2] = level;
    }
}
"""
TESS_EVALUATION = """#version 410 core
layout(triangles, equal_spacing, ccw) in;
in vec3 tcPosition[];
in vec3 tcNormal[];
out vec3 teNormal;
uniform mat4 mvp;
void main() {
    vec3 p = gl_TessCoord.x * tcPosition[0] + gl_TessCoord.y * tcPosition[1]
           + gl_TessCoord.z * tcPosition[2];
    teNormal = gl_TessCoord.x * tcNormal[0] + gl_TessCoord.y * tcNormal[1]
             + gl_TessCoord.z * tcNormal[2];
    gl_Position = mvp * vec4(p, 1.0);
}
"""
FRAGMENT = """#version 410 core
in vec3 teNormal;
out vec4 color;
uniform vec3 lightDir;
void main() {
    vec3 n = normalize(teNormal);
    color = vec4(vec3(max(dot(n, normalize(lightDir)), 0.0)), 1.0);
}
"""
GEOMETRY = """#version 410 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 vNormal[];
out vec3 gNormal;
void main() {
    for (int i = 0; i < 3; i++) {
        gNormal = vNormal[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
"""
# A vertex shader shared by several fragment shaders (a full-screen quad, a post-process chain).
QUAD = """#version 330 core
layout(location = 0) in vec2 corner;
out vec2 uv;
out vec2 spare;
uniform float scale;
void main() {
    uv = corner * 0.5 + 0.5;
    spare = corner;
    gl_Position = vec4(corner * scale, 0.0, 1.0);
}
"""
POST = """#version 330 core
in vec2 uv;
out vec4 color;
uniform sampler2D image;
void main() {
    color = texture(image, uv);
}
"""
POST_WITH_SPARE = POST.replace("in vec2 uv;", "in vec2 uv;\nin vec2 spare;").replace(
    "texture(image, uv)", "texture(image, uv + spare)")
# Uses the vertex shader's uniform 'scale': declared in both stages, used in one.
POST_SCALED = POST.replace("uniform sampler2D image;", "uniform sampler2D image;\nuniform float scale;")


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)


@pytest.mark.parametrize(("name", "stage"), [
    ("a.tesc", Stage.TESS_CONTROL), ("a.tcs", Stage.TESS_CONTROL), ("a.tese", Stage.TESS_EVALUATION),
    ("a.tes", Stage.TESS_EVALUATION), ("a.geom", Stage.GEOMETRY), ("a.gs", Stage.GEOMETRY),
    ("a.comp", Stage.COMPUTE), ("a.cs", Stage.COMPUTE), ("phong_vs.glsl", Stage.VERTEX),
    ("phong_FS.glsl", Stage.FRAGMENT), ("phong.vs.glsl", Stage.VERTEX),
    ("phong.vert.glsl", Stage.VERTEX), ("phong_frag.glsl", Stage.FRAGMENT),
    ("terrain_tcs.glsl", Stage.TESS_CONTROL), ("terrain_tes.glsl", Stage.TESS_EVALUATION),
    ("blur_cs.glsl", Stage.COMPUTE), ("shadow_gs.glsl", Stage.GEOMETRY),
    ("bbox.geo.glsl", Stage.GEOMETRY),
])
def test_every_stage_and_naming_convention_gives_the_stage(name: str, stage: Stage) -> None:
    assert detect_stage(Path(name), "") is stage


def test_a_name_without_a_stage_suffix_still_needs_one() -> None:
    assert name_parts("common.glsl") == ("common", None)
    assert name_parts("_vs.glsl") == ("_vs", None)  # nothing before the suffix: not a stage name
    assert name_parts("phong_vs.glsl") == ("phong", Stage.VERTEX)


BOX_VERTEX = """#version 430
in vec3 corner;
out vec3 vCenter;
void main() { vCenter = corner; }
"""
BOX_GEOMETRY = """#version 430
layout(points) in;
layout(points, max_vertices = 1) out;
in vec3 vCenter[];
flat out int boxId;
void main() {
    boxId = gl_PrimitiveIDIn;
    gl_Position = vec4(vCenter[0], 1.0);
    EmitVertex();
}
"""
BOX_FRAGMENT = """#version 430
flat in int boxId;
out vec4 color;
void main() { color = vec4(float(boxId)); }
"""


def test_a_geometry_stage_named_geo_glsl_is_linked_between_its_neighbours(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """With the geometry stage unknown, the vertex shader was linked straight to the fragment
    shader: an input fed only by the geometry stage (SL101) and no gl_Position (SL304)."""
    write(tmp_path, {"box.vert.glsl": BOX_VERTEX, "box.geo.glsl": BOX_GEOMETRY,
                     "box.frag.glsl": BOX_FRAGMENT})
    assert lint(capsys, ".") == (0, "3 files checked, no problems\n", "")


def test_a_tessellated_program_lints_clean(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"terrain.vert": VERTEX_TO_TESS, "terrain.tcs": TESS_CONTROL,
                     "terrain.tes": TESS_EVALUATION, "terrain.frag": FRAGMENT})
    assert lint(capsys, ".") == (0, "4 files checked, no problems\n", "")


def test_the_same_vertex_shader_without_its_tessellation_stages_is_wrong(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"terrain.vert": VERTEX_TO_TESS, "terrain.frag": FRAGMENT})
    code, out, err = lint(capsys, ".")
    assert (code, err) == (1, "")
    assert out.splitlines() == [
        "terrain.frag:2:9: SL101 fragment input 'teNormal' is not written by the vertex stage "
        "(terrain.vert)",
        "terrain.vert:4:10: SL104 vertex output 'vPosition' is written but no fragment input of "
        "terrain.frag receives it",
        "terrain.vert:5:10: SL104 vertex output 'vNormal' is written but no fragment input of "
        "terrain.frag receives it",
        "terrain.vert:6:6: SL304 the vertex shader never writes gl_Position: nothing is "
        "rasterized where it should be",
        "2 errors, 2 warnings in 2 files (2 files checked)",
    ]


def test_each_stage_is_checked_against_the_one_before_it(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    broken = TESS_EVALUATION.replace("in vec3 tcNormal[];", "in vec3 tcNormals[];").replace(
        "tcNormal[0]", "tcNormals[0]").replace("tcNormal[1]", "tcNormals[1]").replace(
        "tcNormal[2]", "tcNormals[2]")
    write(tmp_path, {"t.vert": VERTEX_TO_TESS, "t.tesc": TESS_CONTROL, "t.tese": broken,
                     "t.frag": FRAGMENT})
    code, out, _ = lint(capsys, ".")
    assert code == 1
    assert out.splitlines() == [
        "t.tesc:6:10: SL104 tessellation control output 'tcNormal' is written but no "
        "tessellation evaluation input of t.tese receives it",
        "t.tese:4:9: SL101 tessellation evaluation input 'tcNormals' is not written by the "
        "tessellation control stage (t.tesc)",
        "1 error, 1 warning in 2 files (4 files checked)",
    ]


def test_a_vertex_shader_feeding_tessellation_needs_no_gl_position(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"t.vert": VERTEX_TO_TESS, "t.tesc": TESS_CONTROL, "t.tese": TESS_EVALUATION})
    assert lint(capsys, "t.vert") == (0, "1 file checked, no problems\n", "")


def test_the_last_stage_before_the_fragment_stage_must_write_gl_position(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    silent = TESS_EVALUATION.replace("    gl_Position = mvp * vec4(p, 1.0);\n", "")
    write(tmp_path, {"t.vert": VERTEX_TO_TESS, "t.tesc": TESS_CONTROL, "t.tese": silent,
                     "t.frag": FRAGMENT})
    code, out, _ = lint(capsys, "t.tese")
    assert code == 1
    assert "t.tese:7:6: SL304 the tessellation evaluation shader never writes gl_Position: " \
           "nothing is rasterized where it should be" in out.splitlines()


def test_a_lone_vertex_shader_without_gl_position_is_not_judged(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # Linked with nothing, it may feed tessellation, a geometry stage or transform feedback.
    write(tmp_path, {"alone.vert": VERTEX_TO_TESS})
    assert lint(capsys, "alone.vert") == (0, "1 file checked, no problems\n", "")


def test_a_geometry_stage_takes_arrays_and_feeds_the_fragment_stage(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    vertex = ("#version 410 core\nin vec3 p;\nout vec3 vNormal;\n"
              "void main() {\n    vNormal = p;\n    gl_Position = vec4(p, 1.0);\n}\n")
    fragment = FRAGMENT.replace("teNormal", "gNormal")
    write(tmp_path, {"g_vs.glsl": vertex, "g_gs.glsl": GEOMETRY, "g_fs.glsl": fragment})
    assert lint(capsys, ".") == (0, "3 files checked, no problems\n", "")
    write(tmp_path, {"g_fs.glsl": FRAGMENT})
    code, out, _ = lint(capsys, ".")
    assert (code, out.splitlines()[0]) == (1, "g_fs.glsl:2:9: SL101 fragment input 'teNormal' is "
                                              "not written by the geometry stage (g_gs.glsl)")


def test_vs_and_fs_glsl_names_pair_and_link(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"shaders/lit_vs.glsl": QUAD, "shaders/lit_fs.glsl": POST_WITH_SPARE.replace(
        "in vec2 spare;", "in vec2 spared;").replace("uv + spare", "uv + spared")})
    code, out, err = lint(capsys, "shaders/lit_fs.glsl")  # its partner is found on disk
    assert (code, err) == (1, "")
    assert out.splitlines() == [
        "shaders/lit_fs.glsl:3:9: SL101 fragment input 'spared' is not written by the vertex "
        "stage (shaders/lit_vs.glsl)",
        "1 error, 0 warnings in 1 file (1 file checked)",
    ]


def test_two_files_of_one_stage_for_a_stem_each_make_a_program(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"a.vert": QUAD, "a.frag": POST_WITH_SPARE, "a.fs": POST.replace("uv", "st")})
    code, out, _ = lint(capsys, ".")
    assert code == 1
    assert out.splitlines() == [
        "a.fs:2:9: SL101 fragment input 'st' is not written by the vertex stage (a.vert)",
        "1 error, 0 warnings in 1 file (3 files checked)",
    ]


def test_group_programs_expands_a_stage_with_several_files() -> None:
    files = [ShaderFile(Path(n), s, "") for n, s in (
        ("a.vert", Stage.VERTEX), ("a.frag", Stage.FRAGMENT), ("a.fs", Stage.FRAGMENT))]
    singles, programs = group_programs(files)
    assert singles == []
    assert [[str(f.path) for f in p] for p in programs] == [["a.vert", "a.frag"], ["a.vert", "a.fs"]]


PROGRAMS_TOML = """[tool.shaderlab.programs]
blur = ["shaders/quad.vert", "shaders/blur.frag"]
post = ["shaders/quad.vert", "shaders/post/*.frag"]
"""


def test_a_shared_vertex_shader_is_judged_against_every_program(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"pyproject.toml": PROGRAMS_TOML, "shaders/quad.vert": QUAD,
                     "shaders/blur.frag": POST, "shaders/post/tone.frag": POST_SCALED,
                     "shaders/post/grain.frag": POST})
    # 'spare' is read by no program: SL104; 'scale' is used, so no SL301 in tone.frag.
    code, out, err = lint(capsys, "shaders")
    assert (code, err) == (0, "")
    assert out.splitlines() == [
        "shaders/quad.vert:4:10: SL104 vertex output 'spare' is written but no input of "
        "shaders/blur.frag, shaders/post/grain.frag, shaders/post/tone.frag (its programs' next "
        "stages) receives it",
        "0 errors, 1 warning in 1 file (4 files checked)",
    ]
    write(tmp_path, {"shaders/post/grain.frag": POST_WITH_SPARE})
    assert lint(capsys, "shaders") == (0, "4 files checked, no problems\n", "")


def test_pre_commit_with_one_changed_file_links_its_declared_programs(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"pyproject.toml": PROGRAMS_TOML, "shaders/quad.vert": QUAD,
                     "shaders/blur.frag": POST.replace("in vec2 uv;", "in vec2 coords;").replace(
                         "image, uv", "image, coords"), "shaders/post/tone.frag": POST_WITH_SPARE})
    code, out, _ = lint(capsys, "shaders/blur.frag")
    assert code == 1
    assert out.splitlines() == [
        "shaders/blur.frag:2:9: SL101 fragment input 'coords' is not written by the vertex stage "
        "(shaders/quad.vert)",
        "1 error, 0 warnings in 1 file (1 file checked)",
    ]


def test_a_declared_program_replaces_pairing_by_stem(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"pyproject.toml": "[tool.shaderlab.programs]\n",
                     "a.vert": QUAD, "a.frag": POST.replace("uv", "st")})
    # No program links them: no SL101; lone, the vertex shader's outputs are not judged.
    assert lint(capsys, ".") == (0, "2 files checked, no problems\n", "")
    code, _, err = lint(capsys, ".", "--verbose")
    assert (code, err) == (0, "shaderlab: note: 2 shaders are in no program of "
                              "[tool.shaderlab.programs]: a.frag, a.vert\n")


def test_a_program_glob_that_matches_nothing_is_a_config_error(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"pyproject.toml": '[tool.shaderlab.programs]\nphong = ["phong.vert", "phong.frg"]\n',
                     "phong.vert": QUAD, "phong.frag": POST})
    code, out, err = lint(capsys, "phong.vert")
    assert code == 2
    assert err == ("shaderlab: error: pyproject.toml:2: [tool.shaderlab] programs.phong: "
                   "'phong.frg' matches no file (hint: paths and globs are relative to the folder of "
                   "pyproject.toml)\n")


def test_a_program_with_a_compute_shader_is_a_config_error(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    compute = "#version 430\nlayout(local_size_x = 1) in;\nvoid main() {}\n"
    write(tmp_path, {"pyproject.toml": '[tool.shaderlab.programs]\nx = ["a.vert", "b.comp"]\n',
                     "a.vert": QUAD, "b.comp": compute})
    code, _, err = lint(capsys, "a.vert")
    assert code == 2
    assert err == ("shaderlab: error: pyproject.toml:2: [tool.shaderlab] programs.x: b.comp is a "
                   "compute shader, which links with no other stage (hint: lint compute shaders "
                   "on their own)\n")


def test_the_unlinked_note_says_which_files_and_how_to_fix_it(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"common.vert": QUAD, "a.frag": POST, "b.frag": POST})
    code, out, err = lint(capsys, ".")
    assert (code, out) == (0, "3 files checked, no problems\n")
    assert err == ("shaderlab: note: 1 vertex shader has no fragment stage: common.vert; "
                   "2 fragment shaders have no vertex stage: a.frag, b.frag "
                   "(declare programs in [tool.shaderlab.programs])\n")


def test_a_lone_fragment_shader_is_quiet_unless_asked(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"a.frag": POST})
    assert lint(capsys, "a.frag") == (0, "1 file checked, no problems\n", "")
    assert lint(capsys, "a.frag", "-v")[2] == (
        "shaderlab: note: 1 fragment shader has no vertex stage: a.frag "
        "(declare programs in [tool.shaderlab.programs])\n")


def test_a_folder_walk_takes_cs_files_only_when_they_are_glsl(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"Program.cs": "class Program { static void Main() {} }\n",
                     "blur.cs": "#version 430\nlayout(local_size_x = 8) in;\nvoid main() {}\n"})
    assert lint(capsys, ".") == (0, "1 file checked, no problems\n", "")


def test_a_cs_file_named_explicitly_that_is_not_glsl_is_passed_over(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write(tmp_path, {"Program.cs": "class Program { static void Main() {} }\n", "a.frag": POST})
    assert lint(capsys, "Program.cs", "a.frag") == (0, "1 file checked, no problems\n", "")
