"""Spec values without the GPU: expressions, domains, case tables and uniform grouping."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shaderlab.errors import SpecError
from shaderlab.execute.bind import group_uniforms
from shaderlab.spec import load_spec
from shaderlab.spec.cases import build_cases
from shaderlab.spec.expressions import ExpressionError, evaluate, parse_expression

VALUES = {
    "a": np.array([[1.0, 2.0, 3.0]]),
    "light.position": np.array([[5.0, 2.0, 2.0]]),
    "m": np.eye(4)[None] * 2.0,
    "lights[0].position": np.array([[0.0, 0.0, 1.0, 0.0]]),
}


def known(name: str) -> bool:
    return name in VALUES


def value(text: str) -> np.ndarray:
    return evaluate(parse_expression(text, known), VALUES.__getitem__, known)


@pytest.mark.parametrize(("text", "expected"), [
    ("light.position - a", [[4.0, 0.0, -1.0]]),
    ("-a * 2", [[-2.0, -4.0, -6.0]]),
    ("m @ [a, 1]", [[2.0, 4.0, 6.0, 2.0]]),
    ("lights[0].position.xyz", [[0.0, 0.0, 1.0]]),
    ("light.position.zx", [[2.0, 5.0]]),
    ("dot(a, a)", [[14.0]]),
    ("cross([1, 0, 0], [0, 1, 0])", [[0.0, 0.0, 1.0]]),
])
def test_expressions(text: str, expected: list[list[float]]) -> None:
    np.testing.assert_allclose(value(text), expected)


def test_matrix_builders_follow_the_math_convention() -> None:
    # translate then apply to a point: the translation is in the last COLUMN (p' = M @ p).
    moved = value("translate([1, 2, 3]) @ [0, 0, 0, 1]")
    np.testing.assert_allclose(moved, [[1.0, 2.0, 3.0, 1.0]])
    turned = value("rotate(90, [0, 0, 1]) @ [1, 0, 0, 0]")
    np.testing.assert_allclose(turned, [[0.0, 1.0, 0.0, 0.0]], atol=1e-12)
    np.testing.assert_allclose(value("inverse_transpose(m)"), np.eye(4)[None] * 0.5)


@pytest.mark.parametrize(("text", "message"), [
    ("foo(a)", "unknown function 'foo' in 'foo(a)'"),
    ("a ** 2", "unsupported syntax in expression 'a ** 2'"),
    ("__import__('os')", "unknown function '__import__' in '__import__('os')'"),
    ("a.b.c.d", None),  # parses; the spec loader reports the unknown name
])
def test_expressions_are_parsed_never_evaluated(text: str, message: str | None) -> None:
    if message is None:
        assert parse_expression(text, known).names == {"a.b.c.d"}
        return
    with pytest.raises(ExpressionError) as error:
        parse_expression(text, known)
    assert error.value.message == message


def _spec(tmp_path: Path, body: str) -> Path:
    shader = Path(__file__).parent.parent / "shaders" / "phong.frag"
    path = tmp_path / "spec.yaml"
    path.write_text(f"fragment: {shader}\n" + body, encoding="utf-8")
    return path


def test_cases_are_explicit_first_then_sampled_and_deterministic(tmp_path: Path) -> None:
    path = _spec(tmp_path, """
inputs:
  varyingNormal: {vector: {length: [0.5, 1.5]}}
  varyingVertPos: {in_front_of_camera: {distance: [2, 8], fov: 60}}
  varyingLightDir: "[5, 2, 2] - varyingVertPos"
samples: 50
seed: 4
cases:
  - name: fixed
    varyingNormal: [0, 0, 1]
""")
    spec = load_spec(path)
    first, again, other = build_cases(spec), build_cases(spec), build_cases(spec, seed=5)
    assert first.count == 51 and first.names[0] == "fixed" and first.names[1] == "sample 1"
    assert first.lines[0] == 10 and first.lines[1] is None
    np.testing.assert_array_equal(first.values["varyingNormal"][0], [0, 0, 1])
    for name in first.values:
        np.testing.assert_array_equal(first.values[name], again.values[name])
    assert not np.array_equal(first.values["varyingNormal"], other.values["varyingNormal"])
    lengths = np.linalg.norm(first.values["varyingNormal"][1:], axis=1)
    assert lengths.min() >= 0.5 and lengths.max() <= 1.5
    assert (first.values["varyingVertPos"][:, 2] < 0).all()  # in front of the camera
    np.testing.assert_allclose(first.values["varyingLightDir"], [5, 2, 2] - first.values["varyingVertPos"])


def test_hemisphere_around_another_value(tmp_path: Path) -> None:
    path = _spec(tmp_path, """
inputs:
  axis: {unit_vector: 3}
  varyingNormal: {hemisphere: {around: axis}}
samples: 200
""")
    table = build_cases(load_spec(path))
    dots = np.sum(table.values["axis"] * table.values["varyingNormal"], axis=1)
    assert (dots >= 0).all()


def test_a_value_that_depends_on_itself_is_an_error(tmp_path: Path) -> None:
    path = _spec(tmp_path, """
inputs:
  a: "b + 1"
  b: "a - 1"
cases:
  - name: one
""")
    with pytest.raises(SpecError) as error:
        build_cases(load_spec(path))
    assert str(error.value) == f"{path}:4: a: its value depends on itself (hint: break the cycle between the expressions)"


def test_uniform_grouping_makes_as_few_draws_as_the_values_allow() -> None:
    count = 6
    light = np.array([[1.0, 2, 3]] * 3 + [[4.0, 5, 6]] * 3)
    color = np.array([[1.0, 0, 0, 1]] * count)
    sets, groups = group_uniforms({"light.position": light, "color": color})
    assert len(sets) == 2 and groups is not None
    assert [sets[g]["light.position"].tolist() for g in groups] == light.tolist()
    assert all(np.array_equal(s["color"], [1.0, 0, 0, 1]) for s in sets)
    single, none = group_uniforms({"color": color})
    assert len(single) == 1 and none is None


def test_yaml_floats_without_a_dot_are_numbers(tmp_path: Path) -> None:
    """YAML 1.1 reads 1e-4 as a string; specs use YAML 1.2's floats."""
    from shaderlab.spec.yaml_lines import load_yaml

    path = tmp_path / "t.yaml"
    path.write_text("a: 1e-4\nb: -2E+3\nc: 1.5\nd: 3\ne: .5e1\nf: '1e-4'\ng: e5\n")
    assert dict(load_yaml(path)) == {"a": 1e-4, "b": -2000.0, "c": 1.5, "d": 3, "e": 5.0, "f": "1e-4", "g": "e5"}


def test_the_float_resolver_leaves_pyyaml_itself_alone() -> None:
    import yaml

    import shaderlab.spec.yaml_lines  # noqa: F401 - its resolver must not leak into SafeLoader

    assert yaml.safe_load("a: 1e-4") == {"a": "1e-4"}


BOOL_SPEC = """fragment: {shader}
model: phong
uniforms:
  light: {{position: [5, 2, 2]}}
  useTexture: true
inputs:
  varyingNormal: [0.0, 0.0, 1.0]
  varyingLightDir: [0.0, 0.0, 1.0]
  varyingVertPos: [0.0, 0.0, -4.0]
"""


def test_a_bool_uniform_the_model_does_not_read_takes_true(tmp_path: Path) -> None:
    path = tmp_path / "spec.yaml"
    path.write_text(BOOL_SPEC.format(shader=Path(__file__).parent.parent / "shaders" / "phong.frag"))
    spec = load_spec(path)
    assert spec.uniforms["useTexture"].boolean
    assert float(spec.uniforms["useTexture"].constant) == 1.0  # type: ignore[arg-type]
    assert not spec.uniforms["light.position"].boolean


def test_a_texture_color_refuses_true_false() -> None:
    from shaderlab.spec.textures import parse_texture

    with pytest.raises(ValueError, match="true/false where a number is expected in a color"):
        parse_texture({"color": [True, 0.0, 0.0]})
    assert parse_texture({"color": [1, 0, 0]}).tolist() == [[[1.0, 0.0, 0.0, 1.0]]]
