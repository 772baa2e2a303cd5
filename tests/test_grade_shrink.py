"""Grading shrinks only the property failure its feedback shows (none when a named case fails,
else the first failing property's); every student's score and feedback are those of shrinking
every failure, as `shaderlab check` does. Real glslang and llvmpipe, on every correct and wrong
variant in tests/student_shaders and the example class's files (the runaway aside), one part at a
time."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from shaderlab.grade import load_rubric
from shaderlab.grade.rubric import Part, Rubric
from shaderlab.grade.runner import GradeOptions, PartResult, grade_submission
from shaderlab.grade.submissions import Submission

ROOT = Path(__file__).resolve().parent.parent
RUBRIC = load_rubric(ROOT / "shader_specs" / "assignment.yaml")
SHADERS = ROOT / "tests" / "student_shaders"
CLASS = ROOT / "tests" / "class_example"
RUNAWAY = "dan_runaway"  # in this process nothing would stop it
GOURAUD, PHONG, BLINN = RUBRIC.parts
# The part's file name, and the prefix of its variants' names in tests/student_shaders
PREFIXES = {"gouraud.vert": "gouraud_", "phong.frag": "phong_", "blinn_phong.frag": "blinn_phong_"}


def _variants(part: Part) -> list[Path]:
    file_name = next(iter(part.files.values()))
    prefix = PREFIXES[file_name]
    others = [p for p in PREFIXES.values() if p != prefix and p.startswith(prefix)]
    found = sorted(p for kind in ("correct", "wrong") for p in (SHADERS / kind).glob(prefix + "*")
                   if p.suffix == Path(file_name).suffix and not any(p.name.startswith(o) for o in others))
    return found + sorted(p for p in CLASS.glob(f"*/{file_name}") if p.parent.name != RUNAWAY)


def _graded(rubric: Rubric, folder: Path, every: bool) -> PartResult:
    submission = Submission(folder.name, folder, folder.name)
    options = GradeOptions(isolate=False, shrink_every_failure=every)
    return grade_submission(rubric, submission, options).parts[0]


# Whether some variant's feedback shows a shrunk case: a failing named case is shown before one.
@pytest.mark.parametrize(("part", "shows_a_shrunk_case"), [(GOURAUD, True), (PHONG, False), (BLINN, False)],
                         ids=[p.name for p in RUBRIC.parts])
def test_shrinking_only_the_shown_failure_gives_the_same_scores_and_feedback(part: Part, shows_a_shrunk_case: bool,
                                                                            tmp_path: Path) -> None:
    rubric = replace(RUBRIC, parts=(part,))
    file_name = next(iter(part.files.values()))
    shown = skipped = 0
    for variant in _variants(part):
        folder = tmp_path / f"{variant.parent.name}_{variant.stem}"
        folder.mkdir()
        (folder / file_name).write_bytes(variant.read_bytes())
        every, shrunk_shown = _graded(rubric, folder, True), _graded(rubric, folder, False)
        assert shrunk_shown == every, variant.name  # score, status, reason, student text, instructor text
        shown += "found by property" in every.detail
        examples = [[p.examples for p in r.properties] for r in every.results]
        skipped += examples != [[p.examples for p in r.properties] for r in shrunk_shown.results]
    # Not vacuous: some shrinking was left out, and where a shrunk case is shown it is the same.
    assert skipped >= 1
    assert (shown >= 1) is shows_a_shrunk_case, shown
