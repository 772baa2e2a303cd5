"""The likely cause a failing check names: a lighting term only where the spec's colors (or its
cases) tell the terms apart, what the shader did where that is the cause (discarded every
fragment, never wrote the output), and nothing where no cause is certain.

Real GPU runs of one-mistake copies of a flat-uniform shader (tests/feedback_cases/: one light
color and one object color for every term) and of the lecture's shaders (tests/student_shaders/).
"""
from __future__ import annotations

from pathlib import Path

import moderngl
import numpy as np
import pytest

from shaderlab.check.run import CheckOptions, check_spec
from shaderlab.compare.results import SpecResult
from shaderlab.compare.tolerance import explain_terms, separable_cases
from shaderlab.glsl.stages import Stage

ROOT = Path(__file__).resolve().parent.parent
CASES = ROOT / "tests" / "feedback_cases"
WRONG = ROOT / "tests" / "student_shaders" / "wrong"
IN_PROCESS = CheckOptions(isolate=False, examples=0)


def _check(spec: Path, fragment: Path) -> SpecResult:
    return check_spec(spec, {Stage.FRAGMENT: fragment}, IN_PROCESS)


def _cause(result: SpecResult) -> str | None:
    failing = [s for s in result.outputs if s.failed]
    assert len(failing) == 1, result.outputs
    # Every failing case shown carries the summary's words: the two never disagree.
    assert {f.explanation for f in result.failures} == {failing[0].explanation}
    return failing[0].explanation


# One color for every term: a difference that varies from case to case is no term's for sure.
# A slip the model can make itself (L reversed, N.H for R.V) is named when the shader's output is
# the model's with that slip (shaderlab.compare.variants).
FLAT_CAUSES = {
    "no_normalize": None,
    "reversed_light": ("the light vector points the wrong way: it must go from the surface to the light "
                       "(light position - surface point)"),
    "fixed_view": None,  # a constant view direction is no slip the model makes
    "blinn": "the specular term uses Blinn-Phong's N.H where the spec expects Phong's R.V",
    "no_specular": "the specular term is missing",
}


@pytest.mark.gl
@pytest.mark.parametrize("mistake", sorted(FLAT_CAUSES))
def test_one_color_terms_name_a_term_only_when_certain(mistake: str, gl_context: moderngl.Context) -> None:
    result = _check(CASES / "flat_phong.yaml", CASES / f"flat_phong_{mistake}.frag")
    assert (result.status, result.reason) == ("failed", "wrong output")
    assert _cause(result) == FLAT_CAUSES[mistake]


# The lecture's spec gives every term its own color: the residual's color names the term.
TINTED_CAUSES = {
    "phong_no_global_ambient.frag": "the ambient term is about 0.3x too small",
    "phong_no_light_ambient.frag": "the ambient term is about 0.7x too small",
    "phong_no_normalize.frag": "the diffuse term differs by a factor that varies from case to case "
                               "(check its exponent and the vectors it is computed from)",
    "phong_view_sign.frag": "the specular term differs by a factor that varies from case to case "
                            "(check its exponent and the vectors it is computed from)",
}


@pytest.mark.gl
@pytest.mark.parametrize("shader", sorted(TINTED_CAUSES))
def test_tinted_terms_name_the_term(shader: str, gl_context: moderngl.Context) -> None:
    result = _check(ROOT / "shader_specs" / "phong_fragment.yaml", WRONG / shader)
    assert _cause(result) == TINTED_CAUSES[shader]


@pytest.mark.gl
def test_a_shader_that_discards_says_so(gl_context: moderngl.Context) -> None:
    result = _check(CASES / "flat_phong.yaml", CASES / "flat_phong_discard.frag")
    assert _cause(result) == "the shader discarded the fragment in 64 of these 64 cases"


@pytest.mark.gl
def test_an_unwritten_output_says_it_is_never_written(gl_context: moderngl.Context) -> None:
    result = _check(CASES / "flat_phong.yaml", CASES / "flat_phong_unwritten.frag")
    assert (result.reason, result.message) == (
        "output never written", "the shader declares 'FragColor' but never writes it")
    assert _cause(result) == "the shader never writes 'FragColor'"


# -- on hand-built arrays ----------------------------------------------------------------------

K = 30
RNG = np.random.default_rng(5)
COSINE = RNG.uniform(0.2, 1.0, K)
SPEC = RNG.uniform(0.0, 1.0, K) ** 8


def _terms(ambient: list[float], diffuse: list[float], specular: list[float]) -> dict[str, np.ndarray]:
    return {"ambient": np.tile(ambient, (K, 1)), "diffuse": np.outer(COSINE, diffuse),
            "specular": np.outer(SPEC, specular)}


def test_separable_cases_need_independent_colors() -> None:
    one_hue = np.array([[[1.0, 0.5, 0.3], [0.1, 0.05, 0.03], [0.0, 0.0, 0.0]]])
    tinted = np.array([[[0.2, 0.1, 0.0], [0.0, 0.8, 0.1], [0.3, 0.3, 1.0]]])
    alone = np.array([[[0.2, 0.1, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]])  # only ambient is lit
    assert separable_cases(np.concatenate([one_hue, tinted, alone])).tolist() == [False, True, True]


def test_a_per_case_error_of_one_color_terms_is_no_terms() -> None:
    # The residual of a missing normalize: the diffuse term scaled by a length per case.
    terms = _terms([0.1, 0.05, 0.03], [1.0, 0.5, 0.3], [0.5, 0.25, 0.15])
    expected = sum(terms.values())
    actual = expected + terms["diffuse"] * (RNG.uniform(0.4, 1.6, K)[:, None] - 1.0)
    assert explain_terms(actual, expected, terms) is None
    # The same residual with every term its own color is the diffuse term's.
    tinted = _terms([0.1, 0.05, 0.0], [0.2, 0.9, 0.3], [0.3, 0.3, 1.0])
    expected = sum(tinted.values())
    actual = expected + tinted["diffuse"] * (RNG.uniform(0.4, 1.6, K)[:, None] - 1.0)
    assert explain_terms(actual, expected, tinted) == (
        "the diffuse term differs by a factor that varies from case to case "
        "(check its exponent and the vectors it is computed from)")


def test_colors_given_apart_from_the_terms_decide() -> None:
    # A light behind the surface zeroes diffuse and specular, yet they keep their colors: a
    # diffuse residual there is not read as the (one-hued) ambient term's.
    terms = {"ambient": np.tile([0.1, 0.05, 0.0], (K, 1)), "diffuse": np.zeros((K, 3)),
             "specular": np.zeros((K, 3))}
    colors = {"ambient": terms["ambient"], "diffuse": np.tile([0.9, 0.45, 0.0], (K, 1)),
              "specular": np.tile([0.5, 0.5, 0.5], (K, 1))}
    expected = terms["ambient"]
    actual = expected + np.outer(COSINE, [0.9, 0.45, 0.0])
    # From the term values alone only ambient is lit, so the residual looks like the ambient's.
    assert explain_terms(actual, expected, terms) == (
        "the ambient term differs by a factor that varies from case to case "
        "(check its exponent and the vectors it is computed from)")
    assert explain_terms(actual, expected, terms, colors=colors) is None


def test_a_highlight_the_gate_removes_is_named_a_missing_gate_only_when_it_is_exactly_that() -> None:
    from shaderlab.compare.tolerance import explain_gate

    gate = np.array([[0.0, 0.0, 0.0], [0.12, 0.06, 0.03], [0.2, 0.1, 0.05]])
    assert explain_gate(gate * 1.001, gate) == (
        "the specular term is not gated: the shader adds a highlight where the light is behind the "
        "surface (N.L < 0), where the spec's model has none")
    assert explain_gate(gate * 2.0, gate) is None  # twice the highlight: some other mistake
    assert explain_gate(gate + [[0.1, 0.0, 0.0]] * 3, gate) is None
    assert explain_gate(gate, np.zeros_like(gate)) is None  # the gate removes nothing here


def test_a_term_off_by_a_factor_is_not_named_when_the_cases_that_pass_would_have_failed_too() -> None:
    ambient = np.tile([[0.06, 0.03, 0.015]], (4, 1))
    terms = {"ambient": ambient[:1], "diffuse": np.zeros((1, 3)), "specular": np.zeros((1, 3))}
    expected = ambient[:1]
    actual = expected * 3.0  # one failing case: three times its ambient, or anything of its hue
    assert explain_terms(actual, expected, terms) == "the ambient term is about 3x too large"
    assert explain_terms(actual, expected, terms, plausible=lambda term, c: False) is None


def test_the_cases_that_pass_veto_a_factor_they_would_have_shown() -> None:
    from shaderlab.compare.tolerance import Tolerance, compare_output
    from shaderlab.compare.verdict import _passing_agree

    ambient = np.tile([[0.06, 0.03, 0.015]], (4, 1))
    actual = ambient.copy()
    actual[0] *= 3.0  # only case 0 is off: its ambient is no more wrong than the others'
    check = compare_output("color", actual, ambient, Tolerance(atol=1e-4, rtol=1e-4))
    plausible = _passing_agree({"ambient": ambient}, check, np.arange(4))
    assert not plausible("ambient", 2.0)  # 3x ambient everywhere would fail cases 1-3 too
    assert plausible("ambient", 1e-5)


def test_a_slip_is_named_only_when_the_outputs_are_the_models_with_that_slip() -> None:
    from shaderlab.compare.variants import (
        REVERSED_LIGHT,
        VIEW_FROM_ORIGIN,
        matching_variant,
        variants,
    )

    q = {"position": np.array([[0.0, 0.0, 0.0]]), "light_position": np.array([[1.0, 2.0, 3.0]]),
         "eye_position": np.array([[0.0, 0.0, 4.0]])}
    slips = variants(q, {"specular": "blinn", "half_vector": "normalized", "specular_gate": False,
                         "space": "world", "light": "point"})
    assert [words for words, _, _ in slips][:2] == [REVERSED_LIGHT, VIEW_FROM_ORIGIN]
    assert np.array_equal(slips[0][1]["light_position"], [[-1.0, -2.0, -3.0]])  # L = P - light
    assert not any(words == VIEW_FROM_ORIGIN for words, _, _ in variants(q, {"space": "eye"}))

    expected = np.zeros((10, 4))
    slipped = np.full((10, 4), 0.5)
    allowed = np.full((10, 4), 1e-4)
    actual = slipped.copy()
    assert matching_variant(actual, expected, allowed, lambda: [("the slip", slipped)]) == "the slip"
    actual[:2] += 0.1  # 8 of 10 failing cases match: too few to be sure
    assert matching_variant(actual, expected, allowed, lambda: [("the slip", slipped)]) is None
    # A variant that changes nothing explains nothing.
    assert matching_variant(expected + 1.0, expected, allowed, lambda: [("none", expected)]) is None
