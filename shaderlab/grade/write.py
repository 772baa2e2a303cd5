"""Write a graded class to disk: per student results.json, feedback.txt, report.html and images;
for the class summary.csv, index.html and class.json (what ``grade merge`` joins)."""
from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from shaderlab.errors import UsageError
from shaderlab.grade.outputs import class_csv, instructor_text, write_results_json
from shaderlab.grade.pictures import PartPictures, part_pictures, wanted
from shaderlab.grade.rubric import Rubric
from shaderlab.grade.runner import SubmissionResult
from shaderlab.grade.submissions import CLASS_FILES
from shaderlab.sandbox.worker import Workers


def write_student(rubric: Rubric, result: SubmissionResult, folder: Path, pictures: bool,
                  timeout: float | None = None, workers: Workers | None = None) -> None:
    """A picture that cannot be drawn is the instructor's to fix: a warning on stderr, and the
    student's report simply has none. ``workers``: the warm workers that draw the pictures
    (None: a child per picture)."""
    from shaderlab.grade.html import student_report

    folder.mkdir(parents=True, exist_ok=True)
    write_results_json(folder / "results.json", rubric, result)
    (folder / "feedback.txt").write_text(instructor_text(rubric, result), encoding="utf-8")
    drawn: list[PartPictures] = []
    if pictures:
        for index, (part, graded) in enumerate(zip(rubric.parts, result.parts)):
            if wanted(part, graded):
                drawn.append(part_pictures(rubric, part, graded, folder, index, timeout, workers))
                if drawn[-1].problem:
                    print(f"shaderlab: warning: {result.student}: {part.name}: {drawn[-1].problem}", file=sys.stderr)
    (folder / "report.html").write_text(student_report(rubric, result, drawn), encoding="utf-8")


def prepare(out: Path) -> None:
    """The output folder, checked before any student is graded: the class files must be writable
    at the end."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(f"cannot create the output folder: {error.strerror}", path=str(out)) from None
    for name in CLASS_FILES:
        if (out / name).is_dir():
            raise UsageError(f"'{name}' in the output folder is a directory; the class {name} goes there",
                             path=str(out), hint="remove it, or give another --out")


def write_class(rubric: Rubric, results: Sequence[SubmissionResult], out: Path) -> None:
    """The class files, once every student's own files are written."""
    from shaderlab.grade.html import class_index
    from shaderlab.grade.merge import CLASS_JSON, class_json

    try:
        (out / "summary.csv").write_text(class_csv(rubric, results), encoding="utf-8")
        (out / "index.html").write_text(class_index(rubric, results), encoding="utf-8")
        (out / CLASS_JSON).write_text(class_json(rubric, results), encoding="utf-8")
    except OSError as error:
        raise UsageError(f"cannot write the class files: {error.strerror}", path=str(out)) from None
