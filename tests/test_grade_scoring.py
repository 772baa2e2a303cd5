"""Scoring, submissions and outputs as values: rounding, deductions, untrusted folders, CSV."""
from __future__ import annotations

import io
import os
from dataclasses import replace
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

from shaderlab.commands.grade import ProgressBar
from shaderlab.compare.results import SpecResult
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage
from shaderlab.grade import load_rubric
from shaderlab.grade.outputs import class_csv
from shaderlab.grade.runner import PartResult, SubmissionResult
from shaderlab.grade.scoring import deductions, fraction, part_score, tally
from shaderlab.grade.submissions import MAX_SHADER_BYTES, find_submissions, part_files

ROOT = Path(__file__).resolve().parent.parent
RUBRIC = load_rubric(ROOT / "shader_specs" / "assignment.yaml")
GOURAUD, PHONG, BLINN = RUBRIC.parts


def _result(cases: int, failed: int, status: str | None = None) -> SpecResult:
    return SpecResult(spec="s.yaml", name="s", shaders={}, status=status or ("passed" if not failed else "failed"),
                      reason=None if not failed else "wrong output", message=None, cases=cases, failed_cases=failed)


def test_fraction_is_cases_passed_over_cases_rounded_down_to_a_hundredth() -> None:
    assert fraction(PHONG, [_result(262, 203)]) == Fraction(59, 262)
    assert part_score(PHONG, Fraction(59, 262), {}) == Decimal("2.25")  # 2.2519...
    assert part_score(PHONG, Fraction(2, 3), {}) == Decimal("6.66")  # never rounds up
    assert part_score(PHONG, Fraction(1), {}) == Decimal("10.00")


def test_a_spec_that_ran_no_cases_earns_nothing() -> None:
    compile_error = SpecResult(spec="s.yaml", name="s", shaders={}, status="failed", reason="compile error",
                               message="x", cases=0)
    assert tally(compile_error).fraction == 0
    assert tally("s.yaml:3: 'light' is not a uniform of the shader").fraction == 0


def test_all_or_nothing_and_several_specs() -> None:
    assert fraction(BLINN, [_result(261, 1)]) == 0
    assert fraction(BLINN, [_result(261, 0)]) == 1
    two = replace(PHONG, specs=PHONG.specs * 2)
    assert fraction(two, [_result(10, 5), _result(4, 0)]) == Fraction(3, 4)  # each spec weighs the same
    assert fraction(two, [_result(10, 0)]) == 0  # a spec without a result: nothing


def _finding(code: str) -> Diagnostic:
    return Diagnostic("a.vert", 3, None, code, Severity.ERROR, "m")


def test_lint_deducts_once_per_code_and_never_below_zero() -> None:
    part = replace(GOURAUD, lint={"SL101": 1.5, "SL102": 20.0})
    assert deductions(part, [_finding("SL101"), _finding("SL101"), _finding("GL002")]) == {"SL101": Decimal("1.5")}
    assert part_score(part, Fraction(1), {"SL101": Decimal("1.5")}) == Decimal("8.50")
    assert part_score(part, Fraction(1, 2), {"SL102": Decimal(20)}) == Decimal("0.00")


def _folder(tmp_path: Path, name: str, files: dict[str, bytes]) -> Path:
    folder = tmp_path / name
    folder.mkdir(parents=True)
    for file_name, data in files.items():
        (folder / file_name).write_bytes(data)
    return folder


def test_students_are_sorted_and_get_safe_unique_folder_names(tmp_path: Path) -> None:
    for name in ("zoe", "Ann", "ann", "=cmd|' -C calc'!A0", ".hidden"):
        (tmp_path / "class" / name).mkdir(parents=True)
    found = find_submissions(tmp_path / "class", RUBRIC)
    assert [(s.student, s.slug) for s in found] == [
        ("=cmd|' -C calc'!A0", "cmd_-C_calc_A0"), ("Ann", "Ann"), ("ann", "ann_2"), ("zoe", "zoe")]


def test_a_folder_name_that_is_not_utf8_is_printable(tmp_path: Path) -> None:
    os.makedirs(os.fsencode(tmp_path / "class") + b"/j\xf6rg")
    [submission] = find_submissions(tmp_path / "class", RUBRIC)
    assert (submission.student, submission.slug) == ("j\ufffdrg", "j_rg")


def test_a_folder_with_the_expected_files_is_one_submission(tmp_path: Path) -> None:
    folder = _folder(tmp_path, "mine", {"phong.frag": b"void main() {}\n"})
    (folder / "notes").mkdir()
    assert [s.student for s in find_submissions(folder, RUBRIC)] == ["mine"]


def test_a_link_out_of_the_submission_is_refused(tmp_path: Path) -> None:
    secret = _folder(tmp_path, "instructor", {"phong.frag": b"// the solution\n"})
    folder = _folder(tmp_path, "student", {})
    os.symlink(secret / "phong.frag", folder / "phong.frag")
    [submission] = find_submissions(folder, RUBRIC)
    assert part_files(submission, PHONG).problem == ("expected the fragment shader 'phong.frag': 'phong.frag' is a "
                                                     "link to a file outside the submission; submit the file itself")


def test_a_link_inside_the_submission_is_fine(tmp_path: Path) -> None:
    folder = _folder(tmp_path, "student", {"mine.frag": b"void main() {}\n"})
    os.symlink(folder / "mine.frag", folder / "phong.frag")
    [submission] = find_submissions(folder, RUBRIC)
    located = part_files(submission, PHONG)
    assert located.problem is None and located.files == {Stage.FRAGMENT: (folder / "mine.frag").resolve()}


def test_huge_binary_and_missing_files_score_zero_with_the_expected_name(tmp_path: Path) -> None:
    cases = {
        "huge": ({"phong.frag": b"//" + b"x" * MAX_SHADER_BYTES}, "expected the fragment shader 'phong.frag': "
                 f"'phong.frag' is {MAX_SHADER_BYTES + 2} bytes, more than the {MAX_SHADER_BYTES} allowed"),
        "binary": ({"phong.frag": b"\x7fELF\0\0"}, "expected the fragment shader 'phong.frag': 'phong.frag' is a "
                   "binary file, not GLSL source"),
        "typo": ({"phong.frag.txt": b"x", "gouraud.vert": b"x"}, "expected the fragment shader 'phong.frag', but it "
                 "is not in the submission (found 'phong.frag.txt': rename it to 'phong.frag')"),
        "other": ({"gouraud.vert": b"x"}, "expected the fragment shader 'phong.frag', but it is not in the "
                  "submission (found: 'gouraud.vert')"),
    }
    for name, (files, message) in cases.items():
        [submission] = find_submissions(_folder(tmp_path, name, files), RUBRIC, single=True)
        assert part_files(submission, PHONG).problem == message, name


def _graded(student: str, scores: list[str]) -> SubmissionResult:
    parts = tuple(PartResult(p.name, Decimal(s), Decimal("10.00"), "passed", p.visibility, None, "", "")
                  for p, s in zip(RUBRIC.parts, scores))
    return SubmissionResult(student, student, "/x", parts, 1.0)


def test_csv_never_starts_a_cell_with_a_formula() -> None:
    text = class_csv(RUBRIC, [_graded("=HYPERLINK(1)", ["1.00", "2.50", "0.00"])])
    assert text.splitlines()[1] == "'=HYPERLINK(1),1.00,2.50,0.00,3.50"


def test_progress_bar_names_the_student() -> None:
    stream = io.StringIO()
    bar = ProgressBar(stream)
    bar(1, 4, "ada")
    assert stream.getvalue() == "\r\x1b[2K[######------------------] 1/4 ada"


def test_without_a_shrunk_case_the_first_named_failing_case_is_shown(tmp_path: Path) -> None:
    from shaderlab.compare.results import CaseFailure
    from shaderlab.grade.feedback import Paths, spec_lines

    failure = CaseFailure("light behind", 12, "fragColor", {"varyingNormal": [0.0, 0.0, 1.0]}, [0.5, 0.5, 0.5, 1.0],
                          [0.7, 0.5, 0.5, 1.0], 0.2, 1e-4, False, "the specular term is missing")
    spec = str(tmp_path / "specs" / "phong.yaml")
    result = replace(_result(10, 3), spec=spec, message="3 of 10 cases differ from the reference", failures=(failure,))
    lint = Diagnostic(str(tmp_path / "ann" / "phong.frag"), 7, 3, "SL101", Severity.ERROR, "unfed input")
    assert spec_lines(result, Paths(tmp_path / "ann", tmp_path / "specs"), [lint]) == [
        "FAIL phong.yaml: wrong output: 3 of 10 cases differ from the reference",
        "  smallest failing case 'light behind' (phong.yaml:12):",
        "    varyingNormal = [0, 0, 1]",
        "    expected fragColor = [0.5, 0.5, 0.5, 1]",
        "    actual   fragColor = [0.7, 0.5, 0.5, 1]",
        "    error 0.2 > allowed 0.0001",
        "    likely cause: the specular term is missing",
        "  lint findings in your files that may explain it:",
        "    phong.frag:7:3: SL101 unfed input",
    ]


def test_results_json_visibility_for_each_rubric_visibility() -> None:
    from shaderlab.grade.outputs import results_json

    parts = tuple(PartResult(f"part {v}", Decimal("1.50"), Decimal("10.00"), "failed", v, "wrong output",
                             "failed" if v == "hidden" else f"details {v}", f"details {v}")
                  for v in ("visible", "hidden", "after_due_date", "after_published"))
    tests = results_json(RUBRIC, SubmissionResult("ann", "ann", "/x", parts, 2.5))["tests"]
    # A Gradescope "hidden" test still counts in the total students see (the specification's
    # "Controlling Test Case Visibility"): a hidden part with points waits for publication instead.
    assert [(t["visibility"], t["output"]) for t in tests] == [
        ("visible", "details visible"), ("after_published", "failed"),
        ("after_due_date", "details after_due_date"), ("after_published", "details after_published")]
    assert [t["score"] for t in tests] == [1.5] * 4


def test_what_a_student_sees_of_a_class_with_a_hidden_part() -> None:
    from shaderlab.grade.html import student_report
    from shaderlab.grade.outputs import results_json

    outputs = ["Gouraud vertex shader: 10.00/10.00", "Phong fragment shader: 7.25/10.00", "failed"]
    parts = tuple(PartResult(p.name, Decimal(s), Decimal("10.00"), "passed" if s == "10.00" else "failed",
                             p.visibility, None, text, f"all of {p.name}")
                  for p, s, text in zip(RUBRIC.parts, ["10.00", "7.25", "4.50"], outputs))
    result = SubmissionResult("fay", "fay", "/x", parts, 2.0)
    document = results_json(RUBRIC, result)
    assert document["output"] == ("Lighting assignment (Gouraud, Phong, Blinn-Phong): 17.25/20.00 points in the "
                                  "visible parts (1 more part not shown here)")
    assert [(t["name"], t["visibility"], t["output"]) for t in document["tests"]] == [
        ("Gouraud vertex shader", "visible", outputs[0]), ("Phong fragment shader", "visible", outputs[1]),
        ("Blinn-Phong fragment shader", "after_published", "failed")]
    # Gradescope keeps the total from students while a test waits for publication (not for a
    # "hidden" one, whose points would then show as total - visible tests); it needs it to grade.
    assert document["score"] == 21.75
    assert all(t["visibility"] != "hidden" for t in document["tests"] if t["max_score"] > 0)
    page = student_report(RUBRIC, result, [])
    assert "4.50" not in page and "21.75" not in page and "all of" not in page
    assert ("<tr><td>Blinn-Phong fragment shader</td><td>not shown</td><td>hidden</td></tr>") in page
    assert "<h2>Blinn-Phong fragment shader</h2>\n<p>This part's result is hidden.</p>" in page
    assert ("<strong>Lighting assignment (Gouraud, Phong, Blinn-Phong): 17.25/20.00 points in the visible parts "
            "(1 more part not shown here)</strong>") in page


def test_a_named_case_comes_before_a_shrunk_one_with_the_scene_and_the_summary_cause(tmp_path: Path) -> None:
    from shaderlab.compare.results import (
        CaseFailure,
        OutputSummary,
        PropertyFailure,
        PropertyResult,
    )
    from shaderlab.grade.feedback import Paths, spec_lines

    named = CaseFailure("light behind", 12, "fragColor", {"varyingNormal": [0.0, 0.0, 1.0]}, [0.5, 0.5, 0.5, 1.0],
                        [0.7, 0.5, 0.5, 1.0], 0.2, 1e-4, False, None)
    sampled = replace(named, case="sample 3", line=None)
    shrunk = PropertyFailure(replace(named, case="case 1", line=None, explanation="the diffuse term is missing"),
                             1, '  - name: "found"\n')
    prop = PropertyResult("reference", "failed", "doc", 3, 3, None, "shaderlab-ci", shrunk)
    spec = str(tmp_path / "specs" / "phong.yaml")
    result = replace(_result(10, 3), spec=spec, message="3 of 10 cases differ from the reference",
                     outputs=(OutputSummary("fragColor", 10, 3, 2000.0, None),), properties=(prop,),
                     uniforms={"light.position": [5.0, 2.0, 2.0], "varyingNormal": [0.0, 0.0, 1.0]})
    paths = Paths(tmp_path / "ann", tmp_path / "specs")
    lines = spec_lines(replace(result, failures=(sampled, named)), paths, [])
    assert lines[2:10] == [
        "  smallest failing case 'light behind' (phong.yaml:12):",
        "    varyingNormal = [0, 0, 1]",
        "    expected fragColor = [0.5, 0.5, 0.5, 1]",
        "    actual   fragColor = [0.7, 0.5, 0.5, 1]",
        "    error 0.2 > allowed 0.0001",
        "    with the spec's uniforms:",  # the case's own values are not repeated
        "      light.position = [5, 2, 2]",
        "  properties: 0 of 1 hold (failing: reference)",
    ]
    # Without a named case, the shrunk one: its cause is the summary's (none here), not its own.
    shown = spec_lines(replace(result, failures=(sampled,)), paths, [])
    assert shown[2] == "  smallest failing case, found by property 'reference':"
    assert not any("likely cause" in line for line in shown)


def test_the_finite_property_expects_finite_numbers_not_a_value() -> None:
    from shaderlab.compare.results import CaseFailure
    from shaderlab.report.check_formats import format_failure

    case = CaseFailure("case 1", None, "fragColor", {}, [], [float("nan"), 0.0, 0.0, 1.0], float("inf"), 0.0, True,
                       None)
    assert format_failure("s.yaml", case) == [
        "    case 'case 1':", "      expected fragColor: finite numbers", "      actual   fragColor = [nan, 0, 0, 1]",
        "      the output is not a finite number (NaN or Inf)"]
