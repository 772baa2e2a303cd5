"""Formats for `shaderlab check` results: text for people, JSON for tools, JUnit for CI."""
from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from typing import Any

from shaderlab.compare.results import CaseFailure, PropertyResult, SpecResult


def relative(path: str) -> str:
    """``path`` relative to the working folder where it lies below it, else as given."""
    try:
        inside = os.path.relpath(path)
    except ValueError:
        return path
    return path if inside.startswith("..") else inside


def format_vector(values: list[float] | float) -> str:
    if isinstance(values, float):
        return f"{values:.6g}"
    return "[" + ", ".join(f"{v:.6g}" for v in values) + "]"


def format_failure(spec: str, failure: CaseFailure, *, indent: str = "    ", title: str = "case",
                   cause: bool = False) -> list[str]:
    """A failing case: where it is, its inputs, expected and actual values, the error.

    ``cause`` adds the lighting term that likely explains it (the grader's feedback does).
    """
    where = f" ({relative(spec)}:{failure.line})" if failure.line else ""
    lines = [f"{indent}{title} '{failure.case}'{where}:", *_case_lines(failure, indent + "  ")]
    if cause and failure.explanation:
        lines.append(f"{indent}  likely cause: {failure.explanation}")
    return lines


def _case_lines(failure: CaseFailure, indent: str) -> list[str]:
    """A case's values and error; a model-free property's failure may have no expected value."""
    lines = [f"{indent}{name} = {format_vector(value)}" for name, value in failure.inputs.items()]
    if not failure.expected and not failure.actual:  # an output never written: nothing to compare
        return lines
    if failure.expected:
        lines.append(f"{indent}expected {failure.output} = {format_vector(failure.expected)}")
    else:  # the finite property wants no value, only a finite one
        lines.append(f"{indent}expected {failure.output}: finite numbers")
    lines.append(f"{indent}actual   {failure.output} = {format_vector(failure.actual)}")
    if failure.nonfinite:
        lines.append(f"{indent}the output is not a finite number (NaN or Inf)")
    elif failure.expected:
        lines.append(f"{indent}error {failure.error:.3g} > allowed {failure.allowed:.3g}")
    return lines


def _replay(prop: PropertyResult) -> str:
    return f"seed {prop.seed}, replay with --seed {prop.seed}" if prop.seed is not None else f"profile {prop.profile}"


def property_lines(spec: str, prop: PropertyResult, causes: dict[str, str | None] | None = None) -> list[str]:
    """One line for a property that holds; the minimal case and its YAML for one that does not.
    ``causes``: the likely cause per failing output of the spec's cases, which a shrunk case
    repeats rather than contradicts with a guess from one case."""
    counts = f"{prop.examples} examples, {prop.cases} cases"
    if prop.passed:
        return [f"  property {prop.name}: passed ({counts})"]
    lines = [f"  property {prop.name}: FAILED ({counts}, {_replay(prop)}): {prop.doc}"]
    if prop.failure is None:
        return lines + [f"    {prop.message}"]
    failure = prop.failure
    shrunk = "shrunk to 1 case" if failure.batch == 1 else f"the smallest batch had {failure.batch} cases"
    cause = failure.case.explanation  # None for a model-free property: no lighting term to blame
    if cause is not None:
        cause = (causes or {}).get(failure.case.output, cause)
    because = f"; {cause}" if cause else ""
    lines.append(f"    minimal case ({shrunk}{because}):")
    lines += _case_lines(failure.case, "      ")
    lines.append(f"    to keep it as a case, paste under 'cases:' in {relative(spec)}:")
    lines += ["    " + line for line in failure.yaml.rstrip("\n").splitlines()]
    return lines


def _properties_note(result: SpecResult) -> str:
    if not result.properties:
        return ""
    examples = sum(p.examples for p in result.properties)
    return f"; {len(result.properties)} propert{'y' if len(result.properties) == 1 else 'ies'}, {examples} examples"


def _header(result: SpecResult) -> str:
    shaders = ", ".join(relative(p) for p in result.shaders.values())
    model = f", model {result.model}" if result.model else ""
    if result.passed:
        return f"PASS {relative(result.spec)} ({shaders}{model}{_properties_note(result)}): {result.cases} cases"
    return f"FAIL {relative(result.spec)} ({shaders}{model}): {result.reason}: {result.message}"


def format_result(result: SpecResult) -> list[str]:
    """One spec's block of the text report: its verdict, findings, and the failing cases."""
    lines = [_header(result)]
    for diagnostic in result.diagnostics:
        location = f"{relative(diagnostic.path)}:{diagnostic.line or 1}"
        if diagnostic.column:
            location += f":{diagnostic.column}"
        lines.append(f"  {location}: {diagnostic.code} {diagnostic.message}")
    for note in result.notes:
        lines.append(f"  note: {note}")
    for summary in result.outputs:
        if summary.failed:
            because = f"; {summary.explanation}" if summary.explanation else ""
            lines.append(f"  {summary.name}: {summary.failed} of {summary.cases} cases fail{because}")
    for failure in result.failures:
        lines.extend(format_failure(result.spec, failure))
    causes = {s.name: s.explanation for s in result.outputs if s.failed}
    for prop in result.properties:
        if not result.passed or not prop.passed:
            lines.extend(property_lines(result.spec, prop, causes))
    return lines


def format_text(results: Sequence[SpecResult], errors: Sequence[str] = ()) -> str:
    """The report; the errors themselves go to standard error, only their count is here."""
    lines = [line for result in results for line in format_result(result)]
    passed = sum(r.passed for r in results)
    failed = len(results) - passed
    summary = f"{len(results)} spec{'s' if len(results) != 1 else ''}: {passed} passed, {failed} failed"
    if errors:
        summary += f", {len(errors)} error{'s' if len(errors) != 1 else ''}"
    lines.append(summary)
    return "\n".join(lines) + "\n"


def _result_dict(result: SpecResult) -> dict[str, Any]:
    return {
        "spec": relative(result.spec), "name": result.name,
        "shaders": {k: relative(v) for k, v in result.shaders.items()},
        "model": result.model, "status": result.status, "reason": result.reason,
        "message": result.message, "cases": result.cases, "failed_cases": result.failed_cases,
        "seconds": round(result.seconds, 4),
        "outputs": [vars(s) for s in result.outputs],
        "failures": [vars(f) for f in result.failures],
        "diagnostics": [{"path": relative(d.path), "line": d.line, "column": d.column, "code": d.code,
                         "severity": d.severity.value, "message": d.message} for d in result.diagnostics],
        "notes": list(result.notes),
        "uniforms": result.uniforms,
        "properties": [_property_dict(p) for p in result.properties],
    }


def _property_dict(prop: PropertyResult) -> dict[str, Any]:
    failure = None
    if prop.failure is not None:
        failure = {"case": vars(prop.failure.case), "batch": prop.failure.batch, "yaml": prop.failure.yaml}
    return {"name": prop.name, "status": prop.status, "doc": prop.doc, "examples": prop.examples,
            "cases": prop.cases, "seed": prop.seed, "profile": prop.profile, "message": prop.message,
            "failure": failure}


def format_json(results: Sequence[SpecResult], errors: Sequence[str] = ()) -> str:
    passed = sum(r.passed for r in results)
    document = {"results": [_result_dict(r) for r in results], "errors": list(errors),
                "summary": {"specs": len(results), "passed": passed, "failed": len(results) - passed,
                            "errors": len(errors)}}
    import json  # only this format needs it: a text report never loads it

    return json.dumps(_json_safe(document), indent=2, allow_nan=False, default=_finite) + "\n"


def _json_safe(value: Any) -> Any:
    """NaN and Inf (a shader's non-finite output, its infinite error) as the strings "nan", "inf"."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def _finite(value: object) -> object:
    return str(value)


def format_junit(results: Sequence[SpecResult], errors: Sequence[str] = ()) -> str:
    # Here, not at the top: xml.sax.saxutils loads urllib, http and ssl (~20 ms of every check).
    from xml.sax.saxutils import escape, quoteattr

    failures = sum(not r.passed for r in results)
    total = sum(r.seconds for r in results)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<testsuites name="shaderlab check" tests="{len(results) + len(errors)}" '
             f'failures="{failures}" errors="{len(errors)}" time="{total:.3f}">',
             f'  <testsuite name="shaderlab check" tests="{len(results) + len(errors)}" '
             f'failures="{failures}" errors="{len(errors)}" time="{total:.3f}">']
    for result in results:
        name = quoteattr(f"{relative(result.spec)}")
        lines.append(f'    <testcase classname="shaderlab.check" name={name} time="{result.seconds:.3f}">')
        if not result.passed:
            body = escape(format_text([result]))
            lines.append(f'      <failure message={quoteattr(f"{result.reason}: {result.message}")}>'
                         f"{body}</failure>")
        lines.append("    </testcase>")
    for index, error in enumerate(errors):
        lines.append(f'    <testcase classname="shaderlab.check" name={quoteattr(f"error {index + 1}")}>')
        lines.append(f"      <error message={quoteattr(error)}/>")
        lines.append("    </testcase>")
    lines += ["  </testsuite>", "</testsuites>"]
    return "\n".join(lines) + "\n"


CHECK_FORMATS: dict[str, Callable[[Sequence[SpecResult], Sequence[str]], str]] = {
    "text": format_text,
    "json": format_json,
    "junit": format_junit,
}
