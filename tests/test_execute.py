"""shaderlab.execute on the real llvmpipe context: no mocks, exact or ulp-level expectations."""
from __future__ import annotations

import numpy as np
import pytest

from shaderlab.errors import GLUnavailableError
from shaderlab.execute import (
    DriverError,
    ExecutionError,
    ShaderSource,
    compile_with_driver,
    context,
    gl_info,
    render_program,
    run_fragment,
    run_vertex,
)
from shaderlab.execute.program import PROGRAMS
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Variable, type_from_name

pytestmark = pytest.mark.gl


def var(name: str, type_name: str, **extra: object) -> Variable:
    gl_type = type_from_name(type_name)
    assert gl_type is not None
    return Variable(name, gl_type, **extra)  # type: ignore[arg-type]


def vert(text: str, path: str = "test.vert") -> ShaderSource:
    return ShaderSource(Stage.VERTEX, text, path)


SCALE_OFFSET_VS = vert("""#version 330
in vec3 vertPos;
uniform vec3 offset;
uniform mat4 mv_matrix;
out vec3 x;
void main() {
    x = vertPos * 2.0 + offset;
    gl_Position = mv_matrix * vec4(vertPos, 1.0);
}
""")


def test_vertex_outputs_match_numpy_over_1000_cases(gl_context: object) -> None:
    rng = np.random.default_rng(1)
    positions = rng.uniform(-10, 10, (1000, 3)).astype(np.float32)
    offset = np.array([0.5, -1.0, 3.25], dtype=np.float32)
    result = run_vertex(SCALE_OFFSET_VS, {"vertPos": positions}, [var("vertPos", "vec3")],
                        [var("x", "vec3")], {"offset": offset, "mv_matrix": np.eye(4)})
    # x*2 is exact and one float32 add rounds the same way on both sides.
    np.testing.assert_array_equal(result.outputs["x"], positions * np.float32(2) + offset)
    np.testing.assert_array_equal(result.outputs["gl_Position"],
                                  np.hstack([positions, np.ones((1000, 1), np.float32)]))
    assert result.outputs["x"].dtype == np.float32
    assert (result.inactive_uniforms, result.unset_uniforms, result.inactive_inputs) == ((), (), ())


def test_matrix_uniform_is_math_convention(gl_context: object) -> None:
    translate = np.eye(4)
    translate[:3, 3] = [10.0, 20.0, 30.0]  # p' = M @ p moves by (10, 20, 30)
    points = np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]], dtype=np.float32)
    result = run_vertex(SCALE_OFFSET_VS, {"vertPos": points}, [], [var("x", "vec3")],
                        {"offset": np.zeros(3), "mv_matrix": translate})
    np.testing.assert_array_equal(result.outputs["gl_Position"], [[11, 22, 33, 1], [10, 20, 30, 1]])


def test_vertex_int_matrix_and_array_outputs(gl_context: object) -> None:
    shader = vert("""#version 330
in int k;
in mat2 m;
flat out int twice;
flat out uvec2 pair;
out mat2 mt;
out float arr[2];
void main() {
    twice = k * 2;
    pair = uvec2(k * k, 7);
    mt = transpose(m);
    arr[0] = float(k) + 0.5;
    arr[1] = -float(k);
    gl_Position = vec4(0.0);
}
""")
    m = np.array([[[1, 2], [3, 4]], [[5, 6], [7, 8]]], dtype=np.float32)
    result = run_vertex(shader, {"k": np.array([-3, 4]), "m": m}, [],
                        [var("twice", "int"), var("pair", "uvec2"), var("mt", "mat2"),
                         var("arr", "float", array_size=2)], {})
    np.testing.assert_array_equal(result.outputs["twice"], [[-6], [8]])
    np.testing.assert_array_equal(result.outputs["pair"], [[9, 7], [16, 7]])
    np.testing.assert_array_equal(result.outputs["mt"], np.swapaxes(m, 1, 2).reshape(2, 4))
    np.testing.assert_array_equal(result.outputs["arr"], [[-2.5, 3], [4.5, -4]])


def test_inactive_and_unset_uniforms_and_inputs_are_reported(gl_context: object) -> None:
    shader = vert("""#version 330
in vec3 vertPos;
in vec3 vertNormal;
uniform float used;
uniform float declared_but_unused;
uniform vec3 never_given;
out vec3 x;
void main() {
    x = vertPos * used + never_given;
    gl_Position = vec4(0.0);
}
""")
    cases = {"vertPos": np.ones((3, 3)), "vertNormal": np.ones((3, 3))}
    result = run_vertex(shader, cases, [], [var("x", "vec3")],
                        {"used": np.array(2.0), "declared_but_unused": np.array(1.0)})
    assert result.inactive_uniforms == ("declared_but_unused",)
    assert result.unset_uniforms == ("never_given",)
    assert result.inactive_inputs == ("vertNormal",)
    np.testing.assert_array_equal(result.outputs["x"], np.full((3, 3), 2.0))


def test_struct_and_array_uniform_elements(gl_context: object) -> None:
    shader = vert("""#version 330
struct Light { vec3 position; float power; };
uniform Light lights[2];
uniform float weights[3];
in float t;
out vec3 x;
void main() {
    x = lights[1].position * lights[0].power + vec3(weights[2] * t);
    gl_Position = vec4(0.0);
}
""")
    uniforms = {"lights[0].power": np.array(2.0), "lights[1].position": np.array([1.0, 2.0, 3.0]),
                "lights[0].position": np.zeros(3), "lights[1].power": np.array(0.0),
                "weights[2]": np.array(10.0), "weights[0]": np.array(1.0)}
    result = run_vertex(shader, {"t": np.array([1.0])}, [], [var("x", "vec3")], uniforms)
    np.testing.assert_array_equal(result.outputs["x"], [[12.0, 14.0, 16.0]])
    assert result.unset_uniforms == ()


def test_uniform_values_do_not_leak_between_calls(gl_context: object) -> None:
    points = {"vertPos": np.ones((1, 3))}
    first = run_vertex(SCALE_OFFSET_VS, points, [], [var("x", "vec3")],
                       {"offset": np.array([5.0, 5.0, 5.0]), "mv_matrix": np.eye(4)})
    second = run_vertex(SCALE_OFFSET_VS, points, [], [var("x", "vec3")], {"mv_matrix": np.eye(4)})
    np.testing.assert_array_equal(first.outputs["x"], [[7, 7, 7]])
    np.testing.assert_array_equal(second.outputs["x"], [[2, 2, 2]])
    assert second.unset_uniforms == ("offset",)


def test_wrong_uniform_shape_is_a_clear_error(gl_context: object) -> None:
    with pytest.raises(ExecutionError) as caught:
        run_vertex(SCALE_OFFSET_VS, {"vertPos": np.ones((1, 3))}, [], [var("x", "vec3")],
                   {"offset": np.zeros(3), "mv_matrix": np.eye(3)})
    assert str(caught.value) == ("uniform 'mv_matrix' is mat4: expected shape (4, 4) "
                                 "(rows, cols in math convention), got (3, 3)")


def test_missing_input_is_a_clear_error(gl_context: object) -> None:
    with pytest.raises(ExecutionError) as caught:
        run_vertex(SCALE_OFFSET_VS, {"other": np.ones((2, 3))}, [], [var("x", "vec3")], {})
    assert str(caught.value) == ("no values for the shader's input(s): vertPos "
                                 "(hint: give every active input a value per case)")


def test_driver_compile_error_carries_mesa_line(gl_context: object) -> None:
    broken = vert("\n#version 330\nout vec3 x;\nvoid main() {\n    x = y;\n}\n", path="broken.vert")
    with pytest.raises(DriverError) as caught:
        run_vertex(broken, {"a": np.ones((1, 1))}, [], [var("x", "vec3")], {})
    error = caught.value
    assert str(error) == "broken.vert:5: driver compile error: `y' undeclared"
    assert error.exit_code == 1
    assert "0:5(6): error: `y' undeclared" in error.log


def frag(text: str, path: str = "test.frag") -> ShaderSource:
    return ShaderSource(Stage.FRAGMENT, text, path)


def test_fragment_one_pixel_per_case_with_two_uniform_groups(gl_context: object) -> None:
    shader = frag("""#version 330
in vec3 normal;
in vec4 tint;
in float weight;
uniform float scale;
out vec4 color;
void main() {
    color = vec4(normal * scale, weight) + tint;
}
""")
    rng = np.random.default_rng(2)
    n = 2500  # more than one 1024-pixel row, last row partial
    normal = rng.uniform(-1, 1, (n, 3)).astype(np.float32)
    tint = rng.uniform(0, 1, (n, 4)).astype(np.float32)
    weight = rng.uniform(0, 1, n).astype(np.float32)
    groups = rng.integers(0, 2, n)
    result = run_fragment(shader, {"normal": normal, "tint": tint, "weight": weight},
                          [var("normal", "vec3"), var("tint", "vec4"), var("weight", "float")],
                          [var("color", "vec4")], [{"scale": np.array(2.0)}, {"scale": np.array(-0.5)}],
                          groups)
    scale = np.where(groups == 0, np.float32(2.0), np.float32(-0.5)).astype(np.float32)[:, None]
    expected = np.hstack([normal * scale, weight[:, None]]) + tint
    np.testing.assert_array_equal(result.outputs["color"], expected)
    assert not result.discarded.any()


def test_fragment_mrt_two_outputs_by_location(gl_context: object) -> None:
    shader = frag("""#version 330
in vec2 uv;
layout(location = 1) out vec4 second;
layout(location = 0) out float first;
void main() {
    first = uv.x + uv.y;
    second = vec4(uv, -uv);
}
""")
    uv = np.array([[1.0, 2.0], [0.25, -4.0]], dtype=np.float32)
    result = run_fragment(shader, {"uv": uv}, [var("uv", "vec2")],
                          [var("second", "vec4", location=1), var("first", "float", location=0)], [{}])
    np.testing.assert_array_equal(result.outputs["first"], [[3.0], [-3.75]])
    np.testing.assert_array_equal(result.outputs["second"], np.hstack([uv, -uv]))


def test_fragment_outputs_without_layout_get_free_locations(gl_context: object) -> None:
    shader = frag("""#version 330
in float v;
out vec4 a;
out vec4 b;
flat in int k;
out ivec2 c;
void main() {
    a = vec4(v);
    b = vec4(-v);
    c = ivec2(k, -k);
}
""")
    result = run_fragment(shader, {"v": np.array([1.5]), "k": np.array([7])},
                          [var("v", "float"), var("k", "int", interpolation="flat")],
                          [var("a", "vec4"), var("b", "vec4"), var("c", "ivec2")], [{}])
    np.testing.assert_array_equal(result.outputs["a"], [[1.5] * 4])
    np.testing.assert_array_equal(result.outputs["b"], [[-1.5] * 4])
    np.testing.assert_array_equal(result.outputs["c"], [[7, -7]])


def test_fragment_version_120_gl_fragcolor(gl_context: object) -> None:
    shader = frag("""#version 120
varying vec3 n;
uniform vec3 base;
void main() {
    gl_FragColor = vec4(n + base, 1.0);
}
""")
    n = np.array([[0.0, 0.5, 1.0], [2.0, 3.0, 4.0]], dtype=np.float32)
    result = run_fragment(shader, {"n": n}, [var("n", "vec3")], [], [{"base": np.array([1.0, 1.0, 1.0])}])
    np.testing.assert_array_equal(result.outputs["gl_FragColor"], np.hstack([n + 1, np.ones((2, 1))]))


def test_fragment_without_version_is_glsl_110(gl_context: object) -> None:
    shader = frag("varying float t;\nvoid main() { gl_FragColor = vec4(t, 2.0 * t, 0.0, 1.0); }\n")
    result = run_fragment(shader, {"t": np.array([0.25])}, [var("t", "float")], [], [{}])
    np.testing.assert_array_equal(result.outputs["gl_FragColor"], [[0.25, 0.5, 0.0, 1.0]])


def test_fragment_version_300_es(gl_context: object) -> None:
    shader = frag("""#version 300 es
precision highp float;
in vec3 n;
flat in int k;
out vec4 color;
void main() {
    color = vec4(normalize(n), float(k));
}
""")
    n = np.array([[3.0, 0.0, 4.0]], dtype=np.float32)
    result = run_fragment(shader, {"n": n, "k": np.array([5])}, [var("n", "vec3"), var("k", "int")],
                          [var("color", "vec4")], [{}])
    np.testing.assert_allclose(result.outputs["color"], [[0.6, 0.0, 0.8, 5.0]], rtol=3e-7)


def test_fragment_texture_sample_nearest_repeat(gl_context: object) -> None:
    shader = frag("""#version 330
in vec2 uv;
uniform sampler2D albedo;
out vec4 color;
void main() {
    color = texture(albedo, uv);
}
""")
    image = np.arange(2 * 4 * 4, dtype=np.float32).reshape(2, 4, 4)  # H=2, W=4
    # texel centers: s = (i + 0.5) / 4, t = (j + 0.5) / 2; s = 1.125 wraps to texel 0 (REPEAT).
    uv = np.array([[0.125, 0.25], [0.875, 0.75], [1.125, 0.25]], dtype=np.float32)
    result = run_fragment(shader, {"uv": uv}, [var("uv", "vec2")], [var("color", "vec4")], [{}],
                          textures={"albedo": image})
    np.testing.assert_array_equal(result.outputs["color"], [image[0, 0], image[1, 3], image[0, 0]])
    assert result.unset_uniforms == ()


def test_two_samplers_without_binding_get_distinct_units(gl_context: object) -> None:
    shader = frag("""#version 330
in vec2 uv;
uniform sampler2D first;
uniform sampler2D second;
out vec4 color;
void main() {
    color = texture(first, uv) - texture(second, uv);
}
""")
    ones, twos = np.ones((1, 1, 4), np.float32), np.full((1, 1, 4), 2.0, np.float32)
    result = run_fragment(shader, {"uv": np.array([[0.5, 0.5]])}, [var("uv", "vec2")], [var("color", "vec4")],
                          [{}], textures={"first": ones, "second": twos})
    np.testing.assert_array_equal(result.outputs["color"], [[-1.0] * 4])


def test_fragment_nan_and_large_values_are_not_clamped(gl_context: object) -> None:
    shader = frag("""#version 330
in float x;
out vec4 color;
void main() {
    color = vec4(sqrt(x), x * 1000.0, -x, 0.0);
}
""")
    result = run_fragment(shader, {"x": np.array([-1.0, 4.0])}, [var("x", "float")], [var("color", "vec4")], [{}])
    color = result.outputs["color"]
    assert np.isnan(color[0, 0])
    np.testing.assert_array_equal(color[1], [2.0, 4000.0, -4.0, 0.0])


def test_fragment_inactive_uniform_and_discard_reported(gl_context: object) -> None:
    shader = frag("""#version 330
in float x;
uniform float unused_gain;
uniform float cutoff;
out vec4 color;
void main() {
    if (x < cutoff) discard;
    color = vec4(x);
}
""")
    result = run_fragment(shader, {"x": np.array([0.0, 1.0, -1.0])}, [var("x", "float")], [var("color", "vec4")],
                          [{"unused_gain": np.array(3.0), "cutoff": np.array(0.5), "not_declared": np.array(1.0)}])
    assert result.inactive_uniforms == ("unused_gain", "not_declared")
    assert result.unset_uniforms == ()
    assert result.discarded.tolist() == [True, False, True]
    np.testing.assert_array_equal(result.outputs["color"][1], [1.0] * 4)


def test_fragment_unset_uniform_and_inactive_input_reported(gl_context: object) -> None:
    shader = frag("""#version 330
in float x;
in float y;
uniform float gain;
out vec4 color;
void main() {
    color = vec4(x * gain);
}
""")
    result = run_fragment(shader, {"x": np.array([2.0]), "y": np.array([1.0])},
                          [var("x", "float"), var("y", "float")], [var("color", "vec4")], [{}])
    assert result.unset_uniforms == ("gain",)
    assert result.inactive_inputs == ("y",)
    np.testing.assert_array_equal(result.outputs["color"], [[0.0] * 4])


def test_fragment_driver_error_names_fragment_file(gl_context: object) -> None:
    broken = frag("#version 330\nout vec4 color;\nvoid main() { color = vec3(1.0); }\n", path="student.frag")
    with pytest.raises(DriverError) as caught:
        run_fragment(broken, {"x": np.array([1.0])}, [], [var("color", "vec4")], [{}])
    assert str(caught.value) == ("student.frag:3: driver compile error: "
                                 "value of type vec3 cannot be assigned to variable of type vec4")


def test_groups_out_of_range_is_a_clear_error(gl_context: object) -> None:
    shader = frag("#version 330\nin float x;\nout vec4 c;\nvoid main() { c = vec4(x); }\n")
    with pytest.raises(ExecutionError) as caught:
        run_fragment(shader, {"x": np.zeros(3)}, [var("x", "float")], [var("c", "vec4")], [{}], np.array([0, 1, 0]))
    assert str(caught.value) == "groups index uniform sets 0..0, got 0..1"


GRADIENT_VS = vert("""#version 330
in vec2 corner;
in vec3 shade;
uniform float depth;
out vec3 color;
void main() {
    color = shade;
    gl_Position = vec4(corner, depth, 1.0);
}
""", path="gradient.vert")
GRADIENT_FS = frag("""#version 330
in vec3 color;
out vec4 fragColor;
void main() {
    fragColor = vec4(color, 1.0);
}
""", path="gradient.frag")
# One triangle covering the whole viewport; the color is 4*barycentric, so at NDC (x, y) it is
# (x + 1, y + 1, 0): red grows to the right, green upwards.
BIG_TRIANGLE = {"corner": np.array([[-1, -1], [3, -1], [-1, 3]], np.float32),
                "shade": np.array([[0, 0, 0], [4, 0, 0], [0, 4, 0]], np.float32)}


def test_render_program_gradient_pixels_and_clip_positions(gl_context: object) -> None:
    images = render_program(GRADIENT_VS, GRADIENT_FS, BIG_TRIANGLE, np.array([[0, 1, 2]]),
                            {"depth": np.array(0.0)}, (8, 4), output_vars=[var("fragColor", "vec4")])
    image = images["fragColor"]
    assert image.shape == (4, 8, 4) and image.dtype == np.float32
    # pixel (col 0, row 0) has its center at NDC (-0.875, -0.75): row 0 is the bottom row.
    np.testing.assert_allclose(image[0, 0], [0.125, 0.25, 0.0, 1.0], rtol=1e-6)
    np.testing.assert_allclose(image[3, 7], [1.875, 1.75, 0.0, 1.0], rtol=1e-6)
    np.testing.assert_array_equal(images["gl_Position"], [[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]])


def test_render_program_depth_test_keeps_nearest_and_clears_to_zero(gl_context: object) -> None:
    # Two triangles over the left half, the far one (z=0.5) drawn last: LESS keeps the near one.
    corners = np.array([[-1, -1], [0, -1], [-1, 1], [-1, -1], [0, -1], [-1, 1]], np.float32)
    shader = vert("""#version 330
in vec2 corner;
in float z;
out vec3 color;
void main() { color = vec3(z); gl_Position = vec4(corner, z, 1.0); }
""")
    images = render_program(shader, GRADIENT_FS, {"corner": corners, "z": np.array([0.0] * 3 + [0.5] * 3)},
                            np.array([[0, 1, 2], [3, 4, 5]]), {}, (4, 4), output_vars=[var("fragColor", "vec4")],
                            clip_positions=False)
    np.testing.assert_array_equal(images["fragColor"][0, 0], [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(images["fragColor"][0, 3], [0.0, 0.0, 0.0, 0.0])
    assert set(images) == {"fragColor"}


def test_compile_with_driver_reports_warnings_errors_and_link_messages(gl_context: object) -> None:
    warned = frag("#version 330\nout vec4 o;\nvoid main() { float x; o = vec4(x); }\n", path="w.frag")
    expected = [("w.frag", 3, 33, "warning", "`x' used uninitialized")]
    # Twice: Mesa's shader cache would skip the second compile and drop its warnings.
    assert compile_with_driver([warned]) == expected
    assert compile_with_driver([warned]) == expected
    broken = frag("#version 330\nout vec4 o;\nvoid main() { o = vec4(y); }\n", path="e.frag")
    assert compile_with_driver([broken])[0] == ("e.frag", 3, 24, "error", "`y' undeclared")
    unfed = frag("#version 330\nin vec3 nope;\nout vec4 o;\nvoid main() { o = vec4(nope, 1.0); }\n",
                 path="l.frag")
    assert compile_with_driver([GRADIENT_VS, unfed]) == [
        ("l.frag", None, None, "warning", "fragment shader varying nope not written by vertex shader")]
    assert compile_with_driver([GRADIENT_VS, GRADIENT_FS]) == []


def test_compile_with_driver_reports_preprocessor_errors(gl_context: object) -> None:
    # Mesa's preprocessor says "0:2(6): preprocessor error: ...": a rejection like any other.
    unterminated = frag("#version 110\n#if 1\nvoid main() { gl_FragColor = vec4(1.0); }\n", path="u.frag")
    assert compile_with_driver([unterminated]) == [("u.frag", 2, 6, "error", "Unterminated #if")]
    stopped = frag("#version 110\n#error not finished\nvoid main() { gl_FragColor = vec4(1.0); }\n",
                   path="s.frag")
    assert compile_with_driver([stopped]) == [("s.frag", 2, 1, "error", "#error not finished")]


def test_compile_with_driver_links_only_programs(gl_context: object) -> None:
    part = frag("#version 330\nvec3 tonemap(vec3 c) { return c / (c + vec3(1.0)); }\n", path="p.frag")
    assert compile_with_driver([part]) == []  # alone: compiled, not linked (no "lacks main")
    assert compile_with_driver([GRADIENT_VS, part]) == [
        ("p.frag", None, None, "error", "fragment shader lacks `main'")]


def test_gl_info_names_the_driver(gl_context: object) -> None:
    info = gl_info()
    assert set(info) == {"renderer", "version", "vendor", "glsl_version"}
    assert info["glsl_version"][0].isdigit()


def test_many_distinct_programs_stay_within_the_cache(gl_context: object) -> None:
    # Each shader text is new: the LRU must release old programs rather than keep them all.
    for index in range(3 * PROGRAMS.size):
        shader = frag(f"#version 330\nin float x;\nout vec4 c;\nvoid main() {{ c = vec4(x + {index}.0); }}\n")
        result = run_fragment(shader, {"x": np.array([1.0])}, [var("x", "float")], [var("c", "vec4")], [{}])
        assert result.outputs["c"][0, 0] == index + 1
    assert len(PROGRAMS) == PROGRAMS.size


def test_link_error_names_the_fragment_file(gl_context: object) -> None:
    mismatched = frag("#version 330\nin vec2 color;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(color, 0.0, 1.0); }\n",
                      path="mismatch.frag")
    with pytest.raises(DriverError) as caught:
        render_program(GRADIENT_VS, mismatched, BIG_TRIANGLE, np.array([[0, 1, 2]]), {}, (4, 4),
                       output_vars=[var("fragColor", "vec4")])
    assert str(caught.value) == ("mismatch.frag: driver link error: vertex shader output `color' declared as "
                                 "type `vec3', but fragment shader input declared as type `vec2'")


def test_vertex_version_120_varying_is_captured(gl_context: object) -> None:
    shader = vert("#version 120\nattribute vec3 p;\nvarying vec3 q;\n"
                  "void main() { q = p * 3.0; gl_Position = vec4(p, 1.0); }\n")
    result = run_vertex(shader, {"p": np.array([[1.0, 2.0, 3.0]])}, [], [var("q", "vec3")], {})
    np.testing.assert_array_equal(result.outputs["q"], [[3.0, 6.0, 9.0]])


def _resident_mib() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096 / (1 << 20)


def test_repeated_calls_do_not_leak_gl_objects(gl_context: object) -> None:
    # Each call allocates ~0.7 MiB of GL buffers and targets; 150 leaked calls would be ~100 MiB.
    shader = frag("#version 330\nin vec3 a;\nuniform float s;\nout vec4 c;\nvoid main() { c = vec4(a * s, 1.0); }\n")
    cases = {"a": np.ones((20_000, 3), np.float32)}
    groups = np.arange(20_000) % 2

    def call() -> None:
        run_fragment(shader, cases, [var("a", "vec3")], [var("c", "vec4")],
                     [{"s": np.array(1.0)}, {"s": np.array(2.0)}], groups)
        run_vertex(SCALE_OFFSET_VS, {"vertPos": cases["a"]}, [], [var("x", "vec3")],
                   {"offset": np.zeros(3), "mv_matrix": np.eye(4)})

    for _ in range(20):  # warm up allocator pools and Mesa's caches
        call()
    before = _resident_mib()
    for _ in range(150):
        call()
    assert _resident_mib() - before < 30.0


def test_missing_egl_library_says_what_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    # The real loader failing on a library name that does not exist: no context is faked.
    monkeypatch.setattr(context, "_LIBRARY_CHOICES", ({"libgl": "libnope.so.1", "libegl": "libnope.so.1"},))
    with pytest.raises(GLUnavailableError) as caught:
        context._create()
    assert str(caught.value) == ("no OpenGL context: libnope.so.1 not loaded (hint: install Mesa's EGL and DRI "
                                 "drivers: apt-get install libegl1 libgl1-mesa-dri (Debian/Ubuntu))")


def test_int_bool_and_whole_array_uniforms(gl_context: object) -> None:
    shader = vert("""#version 330
uniform int count;
uniform bool flip;
uniform vec2 offsets[3];
in float t;
out vec2 x;
void main() {
    x = offsets[count] * t;
    if (flip) x = -x;
    gl_Position = vec4(0.0);
}
""")
    offsets = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])
    result = run_vertex(shader, {"t": np.array([2.0])}, [], [var("x", "vec2")],
                        {"count": np.array(2), "flip": np.array(True), "offsets": offsets})
    np.testing.assert_array_equal(result.outputs["x"], [[-10.0, -12.0]])
    with pytest.raises(ExecutionError) as caught:
        run_vertex(shader, {"t": np.array([2.0])}, [], [var("x", "vec2")], {"count": np.array(1.5)})
    assert str(caught.value) == "uniform 'count' is int: expected whole numbers, got [1.5]"


def test_fragment_input_locations_and_qualifiers_come_from_the_source(gl_context: object) -> None:
    # The variables carry no location or interpolation: the generated vertex outputs must still
    # match them, or (locations) the inputs silently read 0 or (qualifiers, GLSL < 4.40) the link fails.
    shader = frag("""#version 410
layout(location = 2) in vec3 near;
layout(location = 0) noperspective in vec3 far;
layout(location = 0) out vec4 color;
void main() {
    color = vec4(near + 10.0 * far, 1.0);
}
""")
    result = run_fragment(shader, {"near": np.array([[1.0, 2.0, 3.0]]), "far": np.array([[0.0, 0.0, 1.0]])},
                          [var("near", "vec3"), var("far", "vec3")], [var("color", "vec4")], [{}])
    np.testing.assert_array_equal(result.outputs["color"], [[1.0, 2.0, 13.0, 1.0]])


def test_fragment_input_used_but_not_given_is_an_error_not_zeros(gl_context: object) -> None:
    shader = frag("#version 330\nin vec3 q;\nin vec3 spare;\nout vec4 color;\nvoid main() { color = vec4(q, 1.0); }\n")
    with pytest.raises(ExecutionError) as caught:
        run_fragment(shader, {"x": np.array([1.0])}, [], [var("color", "vec4")], [{}])
    assert str(caught.value) == ("no values for the shader's input(s): q "
                                 "(hint: give every active input a value per case)")


def test_shaders_without_inputs_take_the_case_count_from_groups_or_count(gl_context: object) -> None:
    flat = frag("#version 330\nuniform vec4 color;\nout vec4 fragColor;\nvoid main() { fragColor = color; }\n")
    sets = [{"color": np.array([0.2, 0.6, 0.3, 1.0])}, {"color": np.array([1.25, 0.125, 2.0, 1.0])}]
    by_group = run_fragment(flat, {}, [], [var("fragColor", "vec4")], sets, np.array([1, 0, 1]))
    np.testing.assert_array_equal(by_group.outputs["fragColor"], np.array([sets[i]["color"] for i in (1, 0, 1)],
                                                                          np.float32))
    by_count = run_fragment(flat, {}, [], [var("fragColor", "vec4")], sets[:1], count=2)
    assert by_count.outputs["fragColor"].shape == (2, 4)
    counter = vert("#version 330\nout float id;\nvoid main() { id = float(gl_VertexID); gl_Position = vec4(0.0); }\n")
    np.testing.assert_array_equal(run_vertex(counter, {}, [], [var("id", "float")], {}, count=3).outputs["id"],
                                  [[0.0], [1.0], [2.0]])
    with pytest.raises(ExecutionError) as caught:
        run_fragment(flat, {}, [], [var("fragColor", "vec4")], sets[:1])
    assert str(caught.value) == ("no inputs given: cannot tell how many cases to run "
                                 "(hint: pass count= for a shader without inputs)")
