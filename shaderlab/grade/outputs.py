"""What grading writes: Gradescope's results.json per student, the class CSV, a JSON summary.

results.json follows the Gradescope autograder specification: top level ``score``,
``execution_time`` (seconds), ``output``, ``stdout_visibility``, ``tests``; each test ``name``,
``score``, ``max_score``, ``status`` ("passed"/"failed"), ``output``, ``visibility``.

A part's rubric ``visibility`` becomes the test's Gradescope visibility. Gradescope's
specification (https://gradescope-autograders.readthedocs.io/en/latest/specs/, "Controlling Test
Case Visibility") says: "If test cases are hidden, students will not be able to see their total
score. Test cases with visibility set to `hidden` don't affect this, since they should only be used
for tests which don't contribute points to the total." A Gradescope ``hidden`` test with points
would thus leak its score: students see the total (the top-level ``score``, all parts, which
Gradescope needs to grade) and every visible test, and subtract. So a hidden part that carries
points (every part does: a rubric refuses ``points: 0``) is an ``after_published`` test: it, and
with it the total, stay from students until the instructor publishes the grades.
"after_due_date" and "after_published" keep their meaning (the total waits with them).

The top-level ``output``, which students do see, sums the visible parts only. A hidden part's
own output is "passed" or "failed" and nothing of its spec; everything the instructor needs is
in feedback.txt (and on stdout in Gradescope mode, ``stdout_visibility`` "hidden": only
instructors see it).
"""
from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from decimal import Decimal
from pathlib import Path
from typing import Any

from shaderlab.grade.rubric import Rubric
from shaderlab.grade.runner import PartResult, SubmissionResult
from shaderlab.grade.scoring import as_number

# Rubric visibility -> Gradescope test visibility: a hidden part waits for publication (see above).
GRADESCOPE_VISIBILITY = {"visible": "visible", "hidden": "after_published", "after_due_date": "after_due_date",
                         "after_published": "after_published"}


def _test(part: PartResult) -> dict[str, Any]:
    return {"name": part.name, "score": as_number(part.score), "max_score": as_number(part.max_score),
            "status": part.status, "output": part.output, "visibility": GRADESCOPE_VISIBILITY[part.visibility]}


def results_json(rubric: Rubric, result: SubmissionResult) -> dict[str, Any]:
    return {
        "score": as_number(result.score),
        "execution_time": round(result.execution_time, 3),
        "output": _overall(rubric, result),
        "stdout_visibility": "hidden",
        "tests": [_test(part) for part in result.parts],
    }


def _overall(rubric: Rubric, result: SubmissionResult) -> str:
    """The submission's line, and every file problem: a missing file is about the submission, not
    about a spec, so it is told even for a hidden part (without the part's name). Students read
    this line: with parts not shown to them it sums the visible parts only."""
    lines = [score_line(rubric.name, result)]
    lines += [part.file_problem for part in result.parts if part.file_problem]
    return "\n".join(dict.fromkeys(lines))


def score_line(name: str, result: SubmissionResult) -> str:
    """"Assignment: 20/30 points", or with parts not shown to students the visible parts' sum."""
    shown = [part for part in result.parts if part.visibility == "visible"]
    if len(shown) == len(result.parts):
        return f"{name}: {result.score}/{result.max_score} points"
    score = sum((part.score for part in shown), Decimal(0))
    maximum = sum((part.max_score for part in shown), Decimal(0))
    others = len(result.parts) - len(shown)
    return (f"{name}: {score.quantize(Decimal('0.01'))}/{maximum.quantize(Decimal('0.01'))} points in the visible "
            f"parts ({others} more part{'s' if others != 1 else ''} not shown here)")


def write_results_json(path: Path, rubric: Rubric, result: SubmissionResult) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results_json(rubric, result), indent=2) + "\n", encoding="utf-8")


def instructor_text(rubric: Rubric, result: SubmissionResult) -> str:
    """Every part's full feedback, hidden ones included: never shown to the student."""
    lines = [f"{result.student}: {result.score}/{result.max_score} ({rubric.name})", ""]
    for part in result.parts:
        lines += [f"[{part.visibility}] {part.detail}", ""]
    return "\n".join(lines)


def _cell(text: str) -> str:
    """A student's folder name must not become a spreadsheet formula."""
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


def class_csv(rubric: Rubric, results: Sequence[SubmissionResult]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["student", *(part.name for part in rubric.parts), "total"])
    for result in results:
        writer.writerow([_cell(result.student), *(str(p.score) for p in result.parts), str(result.score)])
    return buffer.getvalue()


def class_summary(rubric: Rubric, results: Sequence[SubmissionResult]) -> dict[str, Any]:
    return {
        "rubric": rubric.name,
        "max_score": as_number(Decimal(str(rubric.points)).quantize(Decimal("0.01"))),
        "students": [{"student": r.student, "folder": r.slug, "score": as_number(r.score),
                      "parts": {p.name: {"score": as_number(p.score), "status": p.status, "reason": p.reason}
                                for p in r.parts}} for r in results],
    }
