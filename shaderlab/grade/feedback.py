"""Feedback a student can act on, and the fuller text only the instructor sees.

Paths are written relative to the submission folder (the student's files) and the rubric's folder
(the specs), never absolute, and no timing goes in: the same submission gets the same words on
every run and machine. A hidden part's student text is its pass/fail word and nothing else.
"""
from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from shaderlab.compare.results import CaseFailure, SpecResult
from shaderlab.diagnostics import INTERFACE_NOTES, Diagnostic, Severity
from shaderlab.grade.scoring import properties_of, property_passed
from shaderlab.report.check_formats import format_failure, format_vector

MAX_CASES_SHOWN = 1  # the smallest failing case; more buries the one that explains the bug
MAX_LINT_SHOWN = 8
MISSING_SEMICOLON = "expecting COMMA or SEMICOLON"  # glslang's words at the token after a missing ';'


class Paths:
    """Renders paths relative to the submission and the rubric, so feedback never depends on where
    the class or the checkout lives."""

    def __init__(self, submission: Path, rubric_dir: Path) -> None:
        self.submission = submission.resolve()
        self.rubric_dir = rubric_dir.resolve()

    def show(self, path: str) -> str:
        resolved = Path(path).resolve()
        for base in (self.submission, self.rubric_dir):
            if resolved == base or base in resolved.parents:
                return resolved.relative_to(base).as_posix()
        return os.path.basename(path)

    def text(self, message: str) -> str:
        """A message with the submission's and the rubric's folders taken out of the paths in it
        (a lint finding names the other stage's file)."""
        for base in (self.submission, self.rubric_dir):
            message = message.replace(f"{base.as_posix()}/", "")
        return message


vector = format_vector  # the check report's number format, for the grader's lines


def spec_lines(result: SpecResult, paths: Paths, findings: Sequence[Diagnostic]) -> list[str]:
    spec = paths.show(result.spec)
    if result.passed:
        return [f"PASS {spec}: {result.cases} cases"] + _property_summary(result)
    message = _message(result, paths)
    lines = [f"FAIL {spec}: {result.reason}: {message}"]
    errors = [d for d in result.diagnostics if d.severity is Severity.ERROR and paths.show(d.path) != spec]
    # The first compile error is the message already: each error is said once, here or below.
    lines += [f"  {_diagnostic(d, paths)}" for d in errors if _said(d, paths) not in message]
    lines += [f"  {_diagnostic(d, paths)}" for d in result.diagnostics if d.code in INTERFACE_NOTES]
    if MISSING_SEMICOLON in message:
        lines.append("  glslang names the token after the mistake: a ';' is likely missing just before it, "
                     "often at the end of the line above")
    for summary in result.outputs:
        if summary.failed:
            because = f"; {summary.explanation}" if summary.explanation else ""
            lines.append(f"  {summary.name}: {summary.failed} of {summary.cases} cases fail{because}")
    lines += _smallest_case(result, paths)
    lines += _property_summary(result)
    said = {_diagnostic(d, paths) for d in errors}
    findings = [d for d in findings if _diagnostic(d, paths) not in said]
    if findings:
        lines.append("  lint findings in your files that may explain it:")
        lines += [f"    {_diagnostic(d, paths)}" for d in findings[:MAX_LINT_SHOWN]]
    return lines


def _said(diagnostic: Diagnostic, paths: Paths) -> str:
    """How a failure's message quotes a diagnostic: ``file:line: message``."""
    where = paths.show(diagnostic.path) + (f":{diagnostic.line}" if diagnostic.line else "")
    return f"{where}: {diagnostic.message}"


def _message(result: SpecResult, paths: Paths) -> str:
    message = result.message or ""
    return message.replace(str(Path(result.spec).resolve()), paths.show(result.spec))


def _diagnostic(diagnostic: Diagnostic, paths: Paths) -> str:
    where = paths.show(diagnostic.path)
    if diagnostic.line:
        where += f":{diagnostic.line}"
        if diagnostic.column:
            where += f":{diagnostic.column}"
    return f"{where}: {diagnostic.code} {paths.text(diagnostic.message)}"


def _smallest_case(result: SpecResult, paths: Paths) -> list[str]:
    """The case that shows the bug best: a failing named case from the spec's ``cases:`` (small
    and explained by design), else Hypothesis' shrunk case when a property found one, else the
    worst sampled case; with the scene's uniforms, so the student can reproduce it."""
    spec = paths.show(result.spec)
    named = [f for f in result.failures if f.line is not None]
    if named:
        return _failure_lines(named[0], spec, result)
    for prop in properties_of(result):
        failure = getattr(prop, "failure", None)
        if property_passed(prop) or failure is None:
            continue
        lines = [f"  smallest failing case, found by property '{getattr(prop, 'name', '?')}':"]
        case = getattr(failure, "case", None)
        if isinstance(case, CaseFailure):
            name = str(getattr(prop, "name", ""))
            lines += _failure_lines(replace(case, explanation=_cause(result, case, name)), spec, result)[1:]
        text = getattr(failure, "yaml", "")
        if isinstance(text, str) and text.strip():
            lines.append("    as a case to paste under 'cases:' in a copy of the spec:")
            lines += ["      " + line for line in text.rstrip().splitlines()]
        return lines
    return [line for failure in result.failures[:MAX_CASES_SHOWN] for line in _failure_lines(failure, spec, result)]


def _cause(result: SpecResult, case: CaseFailure, prop: str) -> str | None:
    """A shrunk case's likely cause is its output's summary, never a second opinion from one case;
    only where the spec's own cases all pass does the property's case speak for itself. A
    model-free property blames no term; 'reference' compares with the model, as the cases do."""
    summary = next((s for s in result.outputs if s.name == case.output and s.failed), None)
    if summary is None or (case.explanation is None and prop != "reference"):
        return case.explanation
    return summary.explanation


def _failure_lines(failure: CaseFailure, spec: str, result: SpecResult) -> list[str]:
    lines = format_failure(spec, failure, indent="  ", title="smallest failing case", cause=True)
    scene = {name: value for name, value in getattr(result, "uniforms", {}).items() if name not in failure.inputs}
    if scene:
        lines.append("    with the spec's uniforms:")
        lines += [f"      {name} = {format_vector(value)}" for name, value in scene.items()]
    return lines


def _property_summary(result: SpecResult) -> list[str]:
    props = properties_of(result)
    if not props:
        return []
    failed = [str(getattr(p, "name", "?")) for p in props if not property_passed(p)]
    text = f"  properties: {len(props) - len(failed)} of {len(props)} hold"
    lines = [text + (f" (failing: {', '.join(failed)})" if failed else "")]
    # What a failing property claims names the mistake ("normalizing the normal input does not
    # change the output"); 'reference' claims only what the cases already said.
    lines += [f"    {getattr(p, 'name', '?')} expects: {getattr(p, 'doc', '')}" for p in props
              if not property_passed(p) and getattr(p, "name", "") != "reference" and getattr(p, "doc", "")]
    return lines


def lint_lines(findings: Sequence[Diagnostic], paths: Paths, deducted: dict[str, object]) -> list[str]:
    lines = []
    for code, points in deducted.items():
        lines.append(f"lint deduction: -{points} for {code}")
    for finding in findings[:MAX_LINT_SHOWN]:
        lines.append(f"  {_diagnostic(finding, paths)}")
    return lines


def student_text(hidden: bool, passed: bool, full: str) -> str:
    """What a student may read: for a hidden part only whether it passed."""
    if hidden:
        return "passed" if passed else "failed"
    return full
