"""An assignment written for an interface of its own, graded as a class: tests/data/own_interface/
(a rubric of three parts over specs that rename every uniform, attribute, varying and output of
the models through `map:` and `outputs:`, a gated Blinn-Phong, distance attenuation, emission, a
hidden part) and 25 submissions: correct ones written differently and one typical mistake each.
Real children, real GPU. Each score is asserted, and each feedback names the actual cause."""
from __future__ import annotations

import json
import shutil
import warnings
from pathlib import Path

import pytest

from shaderlab.check.run import CheckOptions, check_spec
from shaderlab.cli import main
from shaderlab.glsl.stages import Stage

COURSE = Path(__file__).resolve().parent / "data" / "own_interface"
CLASS = COURSE / "class"
# (vertex-lit part, attenuated fragment part, hidden vertex + program part); fractional scores
# are the share of cases and properties passed, rounded down, minus the rubric's SL401 point.
SCORES = {
    "attenuation_linear": (10, 0.11, 0),
    "diffuse_only_spec_in_gouraud": (5.07, 10, 10),
    "half_unnormalized": (10, 8.66, 0),
    "infinite_loop": (0, 10, 10),
    "light_sign": (10, 0.11, 0),
    "link_mismatch": (10, 10, 0),
    "missing_file": (10, 0, 0),
    "missing_uniform": (10, 7.82, 0),
    "nan": (10, 4.88, 0),
    "no_ambient": (0.09, 10, 10),
    "no_attenuation": (10, 0.11, 0),
    "no_clamp": (10, 5.11, 0),
    "no_emission": (0.09, 10, 10),
    "no_gate": (10, 9.96, 10),
    "no_normalize": (10, 3.92, 0),
    "perfect": (10, 10, 10),
    "renamed_attribute": (10, 10, 0),
    "renamed_uniform": (0.09, 10, 10),
    "rewritten": (10, 10, 10),
    "syntax_error": (10, 0, 0),
    "version_450_extra": (10, 10, 10),
    "view_from_origin": (10, 7.82, 0),
    "wrong_exponent": (7.26, 10, 10),
    "wrong_normal_matrix": (4.09, 10, 10),
    "wrong_stage_name": (10, 0, 0),
}
# student -> (part index, words the student reads in that part's feedback)
CAUSES = {
    "no_gate": (1, "likely cause: the specular term is not gated: the shader adds a highlight where the "
                   "light is behind the surface (N.L < 0), where the spec's model has none"),
    "no_ambient": (0, "likely cause: the ambient term is missing"),
    "no_emission": (0, "likely cause: the emission term is missing"),
    "wrong_exponent": (0, "the specular term differs (fits a shininess of ~60 instead of 20)"),
    "no_normalize": (1, "normal_length expects: normalizing the normal input does not change the output"),
    "nan": (1, "finite expects: every output is a finite number (no NaN, no Inf)"),
    "renamed_uniform": (0, "SPEC004 the spec sets 'uLamp' (uLamp.ambient, uLamp.diffuse, uLamp.specular, "
                           "uLamp.position) for the reference model, but gouraud.vert does not declare it: "
                           "the reference computes with it and the shader cannot (the shader declares "
                           "'uLight': renamed?)"),
    "missing_uniform": (1, "SPEC004 the spec sets 'uEye' for the reference model, but lit.frag does not "
                           "declare it: the reference computes with it and the shader cannot (a missing uniform?)"),
    "infinite_loop": (0, "FAIL gouraud_vertex.yaml: nondeterministic output: 'gl_Position', 'vColor' changed "
                         "between two runs of the same 202 cases: the shader does not finish, most likely a loop "
                         "that never ends"),
    "missing_file": (1, "FAIL Attenuated fragment part: expected the fragment shader 'lit.frag', but it is not "
                        "in the submission (found: 'gouraud.vert', 'lit.vert')"),
    "wrong_stage_name": (1, "(found 'lit.fs': rename it to 'lit.frag')"),
    "no_clamp": (1, "SL403 the dot product at line 19 scales a colour without a clamp"),
    "light_sign": (1, "likely cause: the light vector points the wrong way: it must go from the surface "
                      "to the light (light position - surface point)"),
    "view_from_origin": (1, "likely cause: the view vector is taken from the origin, not from the eye "
                            "position: V = normalize(eye position - surface point)"),
    "wrong_normal_matrix": (0, "likely cause: the normals are transformed with the model-view matrix, not "
                               "the normal matrix (its inverse transpose)"),
    "half_unnormalized": (1, "likely cause: the half vector is built from the unnormalized light and view "
                             "vectors: normalize L and V before adding them"),
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("grades")
    assert main(["grade", str(COURSE / "rubric.yaml"), str(CLASS), "--out", str(out), "-j", "2",
                 "--no-pictures"]) == 0
    return out


def _tests(out: Path, student: str) -> list[dict]:  # type: ignore[type-arg]
    return json.loads((out / student / "results.json").read_text())["tests"]


@pytest.mark.gl
def test_every_score_is_the_one_its_mistake_earns(graded: Path) -> None:
    out = graded
    assert set(SCORES) == {p.name for p in CLASS.iterdir() if p.is_dir()}
    for student, scores in SCORES.items():
        assert tuple(t["score"] for t in _tests(out, student)) == scores, student
        assert (sum(scores) == 30) == (student in ("perfect", "rewritten", "version_450_extra")), student


@pytest.mark.gl
def test_the_feedback_names_the_cause(graded: Path) -> None:
    out = graded
    for student, (part, words) in CAUSES.items():
        assert words in _tests(out, student)[part]["output"], student


@pytest.mark.gl
def test_the_feedback_says_each_thing_once_and_names_no_folder_of_this_machine(graded: Path) -> None:
    out = graded
    syntax = _tests(out, "syntax_error")[1]["output"]
    assert syntax.count("syntax error, unexpected VEC3, expecting COMMA or SEMICOLON") == 1
    assert "lit.frag:16" in syntax  # the token after the missing ';' of line 15
    assert "a ';' is likely missing just before it, often at the end of the line above" in syntax
    for student in SCORES:
        text = (out / student / "feedback.txt").read_text()
        assert str(CLASS) not in text and "Traceback" not in text, student
    # The other stage's file, in a finding about the interface, is named as the student knows it.
    link = (out / "link_mismatch" / "feedback.txt").read_text()
    assert "SL101 fragment input 'vWorldNormal' is not written by the vertex stage (lit.vert)" in link


@pytest.mark.gl
def test_a_renamed_attribute_is_named_in_the_instructors_feedback(graded: Path) -> None:
    out = graded
    hidden = _tests(out, "renamed_attribute")[2]
    assert (hidden["output"], hidden["visibility"]) == ("failed", "after_published")
    text = (out / "renamed_attribute" / "feedback.txt").read_text()
    assert ("input 'aPosition' of lit.vert has no value: the spec feeds 'inPosition', which lit.vert does "
            "not declare (renamed?)") in text
    assert ("lit_program.yaml:7: the mesh's positions go to the vertex input 'inPosition' (the model's "
            "'vertex'), which the vertex shader does not declare; it declares 'aPosition', 'inNormal'") in text


@pytest.mark.gl
def test_the_specs_pass_with_the_solution_and_their_properties_find_the_mapped_names() -> None:
    # gouraud_vertex.yaml runs light_behind with no properties.names: the model's map names the roles.
    assert main(["check", str(COURSE)]) == 0


@pytest.mark.gl
def test_gradescope_grades_one_submission(tmp_path: Path) -> None:
    shutil.copytree(CLASS / "renamed_uniform", tmp_path / "submission")
    assert main(["grade", str(COURSE / "rubric.yaml"), "--gradescope", "--gradescope-root", str(tmp_path)]) == 0
    results = json.loads((tmp_path / "results" / "results.json").read_text())
    assert results["score"] == 20.09
    assert results["output"] == ("Lights of our own: 10.09/20.00 points in the visible parts "
                                 "(1 more part not shown here)")
    assert "the shader declares 'uLight': renamed?" in results["tests"][0]["output"]


@pytest.mark.gl
def test_a_loop_that_never_ends_fails_the_same_way_on_every_run_and_warns_nothing() -> None:
    loop = {Stage.VERTEX: CLASS / "infinite_loop" / "gouraud.vert"}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # its garbage holds signalling NaNs: widening them is no error
        results = [check_spec(COURSE / "gouraud_vertex.yaml", loop, CheckOptions(isolate=False)) for _ in range(2)]
    assert [(r.reason, r.failed_cases, r.cases, r.properties, r.failures) for r in results] == [
        ("nondeterministic output", 202, 202, (), ())] * 2
    assert results[0].outputs == results[1].outputs  # no garbage value is shown
    assert {(o.failed, o.explanation) for o in results[0].outputs} == {(202, None)}
