"""`shaderlab grade` end to end on the example class (tests/class_example), with the real glslang
and llvmpipe: scores, Gradescope results.json, hidden parts, feedback, CSV, determinism, -j."""
from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from shaderlab.cli import main

ROOT = Path(__file__).resolve().parent.parent
RUBRIC = ROOT / "shader_specs" / "assignment.yaml"
CLASS = ROOT / "tests" / "class_example"
# Normal parts take ~1 s here; the runaway one would take minutes. Long enough never to cut a
# normal part short on a loaded 2-core machine, short enough to keep the suite fast.
TIMEOUT = "6"
SCORES = {
    "ada_perfect": [10, 10, 10],
    # 59 of 262 cases and 4 of 6 properties pass: 10 x 63/268 = 2.3507 rounded down, -0.5 for SL401
    "ben_wrong_phong": [10, 1.85, 10],
    "cleo_missing_file": [10, 10, 0],
    "dan_runaway": [10, 0, 10],
    "eve_compile_error": [0, 10, 10],
    "fay_wrong_hidden": [10, 10, 0],
}
GRADESCOPE_TEST_KEYS = {"name", "score", "max_score", "status", "output", "visibility"}


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("grades")
    assert main(["grade", str(RUBRIC), str(CLASS), "--out", str(out), "-j", "2", "--timeout", TIMEOUT]) == 0
    return out


def _results(out: Path, student: str) -> dict:
    return json.loads((out / student / "results.json").read_text())


def _part(out: Path, student: str, name: str) -> dict:
    return next(t for t in _results(out, student)["tests"] if t["name"] == name)


def test_every_student_gets_the_expected_scores(graded: Path) -> None:
    for student, scores in SCORES.items():
        results = _results(graded, student)
        assert [t["score"] for t in results["tests"]] == scores, student
        assert results["score"] == sum(scores)


def test_results_json_has_gradescope_fields(graded: Path) -> None:
    results = _results(graded, "ben_wrong_phong")
    assert {"score", "execution_time", "output", "tests"} <= set(results)
    assert isinstance(results["execution_time"], float) and results["execution_time"] > 0
    assert results["stdout_visibility"] == "hidden"
    for test in results["tests"]:
        assert set(test) == GRADESCOPE_TEST_KEYS
        assert test["status"] in ("passed", "failed")
        assert test["visibility"] in ("visible", "hidden", "after_due_date", "after_published")
        assert test["max_score"] == 10
    assert [t["status"] for t in results["tests"]] == ["passed", "failed", "passed"]


def test_a_failing_visible_part_shows_the_case_expected_actual_and_where(graded: Path) -> None:
    output = _part(graded, "ben_wrong_phong", "Phong fragment shader")["output"]
    varying = ("the diffuse term differs by a factor that varies from case to case "
               "(check its exponent and the vectors it is computed from)")
    assert output.splitlines()[:3] == [
        "Phong fragment shader: 1.85/10.00",
        "FAIL phong_fragment.yaml: wrong output: 203 of 262 cases differ from the reference",
        f"  fragColor: 203 of 262 cases fail; {varying}",
    ]
    # The spec's named case comes before Hypothesis' shrunk one, with the summary's cause and the
    # scene's uniforms to reproduce it
    lines = output.splitlines()
    assert lines[3:28] == [
        "  smallest failing case 'interpolated normal of length 0.5' (phong_fragment.yaml:43):",
        "    varyingVertPos = [1, -0.5, -5]",
        "    to_eye = [-1, 0.5, 5]",
        "    varyingNormal = [0, 0.2, 0.458258]",
        "    varyingLightDir = [4, 2.5, 7]",
        "    expected fragColor = [0.77283, 0.560813, 0.166575, 1]",
        "    actual   fragColor = [0.441435, 0.319572, 0.09572, 1]",
        "    error 0.331 > allowed 0.000103",
        f"    likely cause: {varying}",
        "    with the spec's uniforms:",
        "      globalAmbient = [0.3, 0.3, 0.3, 1]",
        "      light.ambient = [0.15, 0.1, 0.05, 1]",
        "      light.diffuse = [1, 0.9, 0.7, 1]",
        "      light.specular = [0.6, 0.8, 1, 1]",
        "      light.position = [5, 2, 2]",
        "      material.ambient = [0.2473, 0.1995, 0.0745, 1]",
        "      material.diffuse = [0.7516, 0.6065, 0.2265, 1]",
        "      material.specular = [0.6283, 0.5559, 0.3661, 1]",
        "      material.shininess = 51.2",
        "      material.emission = [0, 0, 0, 0]",
        "  properties: 4 of 6 hold (failing: reference, normal_length)",
        "    normal_length expects: normalizing the normal input does not change the output",
        "  lint findings in your files that may explain it:",
        lines[26],
        "lint deduction: -0.5 for SL401",
    ]
    # the rule's wording belongs to the lint rules; the place and the code are what explain it
    assert lines[26].startswith("    phong.frag:35: SL401 'varyingNormal' is interpolated")
    assert lines[28].startswith("  phong.frag:35: SL401 'varyingNormal' is interpolated")


def test_a_hidden_part_stays_hidden(graded: Path) -> None:
    hidden = _part(graded, "fay_wrong_hidden", "Blinn-Phong fragment shader")
    assert (hidden["visibility"], hidden["output"], hidden["status"], hidden["score"]) == (
        "after_published", "failed", "failed", 0)
    assert _part(graded, "ada_perfect", "Blinn-Phong fragment shader")["output"] == "passed"
    # The line students read sums the visible parts; Gradescope hides the total while a test waits
    # for publication (a Gradescope "hidden" test with points would show in the total).
    line = ("Lighting assignment (Gouraud, Phong, Blinn-Phong): 20.00/20.00 points in the visible parts "
            "(1 more part not shown here)")
    assert _results(graded, "fay_wrong_hidden")["output"] == line
    page = (graded / "fay_wrong_hidden" / "report.html").read_text()
    assert f"<strong>{line}</strong>" in page
    assert "<tr><td>Blinn-Phong fragment shader</td><td>not shown</td><td>hidden</td></tr>" in page
    assert "<h2>Blinn-Phong fragment shader</h2>\n<p>This part's result is hidden.</p>" in page
    assert "30.00" not in page and "<td>0.00 / 10.00</td>" not in page  # neither the total nor its score
    student_visible = (graded / "fay_wrong_hidden" / "results.json").read_text() + page
    for secret in ("blinn_phong_fragment.yaml", "translucent material", "shininess", "fragColor = ["):
        assert secret not in student_visible
    # ... while the instructor's feedback has all of it
    instructor = (graded / "fay_wrong_hidden" / "feedback.txt").read_text()
    assert "FAIL blinn_phong_fragment.yaml: wrong output: 34 of 261 cases differ from the reference" in instructor
    assert "the specular term differs (fits a shininess of ~51.2 instead of 154)" in instructor


def test_a_misnamed_file_scores_zero_and_says_which_file_was_expected(graded: Path) -> None:
    results = _results(graded, "cleo_missing_file")
    message = ("expected the fragment shader 'blinn_phong.frag', but it is not in the submission "
               "(found 'Blinn_Phong.frag': rename it to 'blinn_phong.frag')")
    assert results["output"].splitlines()[1] == message  # told although the part is hidden
    assert _part(graded, "cleo_missing_file", "Blinn-Phong fragment shader")["output"] == "failed"
    assert f"FAIL Blinn-Phong fragment shader: {message}" in (graded / "cleo_missing_file" / "feedback.txt").read_text()


def test_a_runaway_shader_fails_its_part_with_a_timeout_and_the_rest_scores(graded: Path) -> None:
    part = _part(graded, "dan_runaway", "Phong fragment shader")
    assert part["output"] == ("FAIL Phong fragment shader: exceeded the CPU-time limit of 6.0 s (the part's limit); "
                              "look for a loop that does not end")
    assert _results(graded, "dan_runaway")["score"] == 20


def test_a_compile_error_shows_glslangs_message(graded: Path) -> None:
    output = _part(graded, "eve_compile_error", "Gouraud vertex shader")["output"]
    assert output.splitlines()[1] == ("FAIL gouraud_vertex.yaml: compile error: gouraud.vert:57: syntax error, "
                                      "unexpected RIGHT_BRACE, expecting COMMA or SEMICOLON")


def test_class_csv_lists_part_scores_and_total(graded: Path) -> None:
    rows = list(csv.reader((graded / "summary.csv").open()))
    assert rows[0] == ["student", "Gouraud vertex shader", "Phong fragment shader", "Blinn-Phong fragment shader",
                       "total"]
    assert rows[1:] == [[s, *(f"{v:.2f}" for v in scores), f"{sum(scores):.2f}"] for s, scores in SCORES.items()]


def test_html_reports_and_index_exist_with_pictures(graded: Path) -> None:
    index = (graded / "index.html").read_text()
    for student in SCORES:
        assert f'href="{student}/report.html"' in index
    report = (graded / "ben_wrong_phong" / "report.html").read_text()
    assert report.count("<img ") == 12  # 2 visible parts x (sphere, torus) x (student, reference, difference)
    assert (graded / "ben_wrong_phong" / "images" / "part2-torus-difference.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # no pictures where they would only repeat a failure: the timed-out and the uncompilable part
    assert (graded / "dan_runaway" / "report.html").read_text().count("<img ") == 6
    assert (graded / "eve_compile_error" / "report.html").read_text().count("<img ") == 6


def _comparable(out: Path) -> dict[str, dict]:
    found = {}
    for path in sorted(out.glob("*/results.json")):
        results = json.loads(path.read_text())
        del results["execution_time"]  # measured: the one field allowed to vary
        found[path.parent.name] = results
    return found


def test_same_scores_and_feedback_on_every_run_and_folder(graded: Path, tmp_path: Path) -> None:
    """Sequential (-j 1), from another folder, without pictures: the same results.json, execution
    time aside, for the students whose feedback says most (a shrunk case, a hidden failure)."""
    copy = tmp_path / "elsewhere"
    again_students = ("ben_wrong_phong", "fay_wrong_hidden")
    for student in again_students:
        shutil.copytree(CLASS / student, copy / student)
    again = tmp_path / "again"
    assert main(["grade", str(RUBRIC), str(copy), "--out", str(again), "--no-pictures", "--timeout", TIMEOUT]) == 0
    first = {k: v for k, v in _comparable(graded).items() if k in again_students}
    assert _comparable(again) == first


def test_json_format_prints_the_class_summary(graded: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    solo = tmp_path / "ada"
    shutil.copytree(CLASS / "ada_perfect", solo)  # a single submission folder
    rubric = tmp_path / "one_part.yaml"  # one part keeps this fast
    rubric.write_text(f"name: one part\nparts:\n  - {{name: Phong, spec: {RUBRIC.parent / 'phong_fragment.yaml'}, "
                      "files: {fragment: phong.frag}, points: 5}\n")
    assert main(["grade", str(rubric), str(solo), "--out", str(tmp_path / "out"), "--format", "json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out) == {"rubric": "one part", "max_score": 5, "students": [
        {"student": "ada", "folder": "ada", "score": 5,
         "parts": {"Phong": {"score": 5, "status": "passed", "reason": None}}}]}
    assert captured.err == ""  # quiet: no progress bar


def test_gradescope_mode_reads_and_writes_the_autograder_locations(graded: Path, tmp_path: Path) -> None:
    """As Gradescope runs it: a process of its own per submission, here with CI set (which picks
    another Hypothesis profile for `shaderlab check`; grading keeps its own): the same results."""
    root = tmp_path / "autograder"
    shutil.copytree(CLASS / "fay_wrong_hidden", root / "submission")
    env = {**os.environ, "SHADERLAB_GRADESCOPE_ROOT": str(root), "CI": "true"}
    done = subprocess.run([sys.executable, "-m", "shaderlab", "grade", str(RUBRIC), "--gradescope", "--timeout",
                           TIMEOUT], capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["tests"] == _results(graded, "fay_wrong_hidden")["tests"]
    assert results["score"] == 20
    # Gradescope shows run_autograder's stdout to instructors only: the hidden part's details go there
    assert done.stdout.splitlines()[0] == "submission: 20.00/30.00 (Lighting assignment (Gouraud, Phong, Blinn-Phong))"
    assert "FAIL blinn_phong_fragment.yaml: wrong output" in done.stdout


def test_parts_shaderlab_could_not_grade_make_the_run_fail(capsys: pytest.CaptureFixture[str]) -> None:
    from decimal import Decimal

    from shaderlab.commands.grade import _internal_errors
    from shaderlab.grade.runner import INTERNAL_ERROR, PartResult, SubmissionResult

    broken = PartResult("Phong", Decimal(0), Decimal(10), "failed", "visible", INTERNAL_ERROR, "",
                        "FAIL Phong: shaderlab could not grade this part (not a fault of the shader): ImportError: x")
    assert _internal_errors([SubmissionResult("ann", "ann", "/x", (broken,), 1.0)]) == 2
    assert capsys.readouterr().err == ("shaderlab: error: ann: Phong: shaderlab could not grade this part "
                                       "(not a fault of the shader): ImportError: x\n")


def test_grade_without_out_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["grade", str(RUBRIC), str(CLASS)]) == 2
    assert capsys.readouterr().err == ("shaderlab: error: give SUBMISSIONS and --out DIR (or --gradescope) "
                                       "(hint: shaderlab grade rubric.yaml submissions/ --out grades/)\n")


def test_missing_submissions_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["grade", str(RUBRIC), str(tmp_path / "nope"), "--out", str(tmp_path / "o")]) == 2
    assert capsys.readouterr().err == (
        f"shaderlab: error: {tmp_path / 'nope'}: submissions folder not found (hint: give a folder with one "
        "sub-folder per student, or one submission folder)\n")
