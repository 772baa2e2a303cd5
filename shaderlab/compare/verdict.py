"""Compare a stage's outputs with their expectations: per-output summaries and the worst cases."""
from __future__ import annotations

from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from shaderlab.compare.expect import Expectations
from shaderlab.compare.results import (
    FAILED,
    PASSED,
    CaseFailure,
    OutputSummary,
    SpecResult,
)
from shaderlab.compare.tolerance import OutputCheck, explain_gate, explain_terms
from shaderlab.compare.variants import matching_variant
from shaderlab.diagnostics import Diagnostic
from shaderlab.spec.cases import CaseTable
from shaderlab.spec.model import Spec

SAMPLED_FAILURES_SHOWN = 3  # per output, worst first; every failing named case is shown too
COMPONENT_NAMES = ("x/red", "y/green", "z/blue", "w/alpha")
# A term is not named "c x off" when, off by that factor, it would fail more than this share of
# the cases that pass.
PASSING_VETO_SHARE = 0.5


@dataclass(frozen=True)
class Comparison:
    summaries: tuple[OutputSummary, ...]
    failures: tuple[CaseFailure, ...]
    failed: np.ndarray  # (n,) bool: the case fails some output
    missing: tuple[str, ...]  # expected outputs the shader does not declare
    notes: tuple[str, ...]
    unwritten: tuple[str, ...] = ()  # expected outputs the shader declares and never writes


def compare_outputs(spec: Spec, table: CaseTable, expected: Expectations, actual: Mapping[str, np.ndarray],
                    declared_outputs: Sequence[str], input_names: Sequence[str],
                    base: Mapping[str, np.ndarray] | None = None, *, discarded: np.ndarray | None = None,
                    unwritten: Collection[str] = ()) -> Comparison:
    """Every expected output against what the shader wrote. ``discarded`` flags the cases whose
    fragment the shader discarded; ``unwritten`` names outputs its code never assigns."""
    summaries: list[OutputSummary] = []
    failures: list[CaseFailure] = []
    failed_rows = np.zeros(table.count, dtype=bool)
    missing: list[str] = []
    shininess = None if expected.shininess is None else float(np.max(expected.shininess))
    for name in expected.values:
        if name in spec.ignore:
            continue
        if name not in actual:
            missing.append(name)
            continue
        summary, shown, bad = _compare_one(spec, table, expected, name, actual[name], shininess,
                                           input_names, base or {}, discarded, name in unwritten)
        summaries.append(summary)
        failures += shown
        failed_rows[bad] = True
    notes = tuple(f"output '{name}' is not checked: no model output or expected value "
                  "(list it under 'ignore:' to silence this)"
                  for name in sorted(set(declared_outputs) - set(expected.values) - spec.ignore))
    never = tuple(s.name for s in summaries if s.failed and s.name in unwritten)
    return Comparison(tuple(summaries), tuple(failures), failed_rows, tuple(missing), notes, never)


def _compare_one(spec: Spec, table: CaseTable, expected: Expectations, name: str, actual: np.ndarray,
                 shininess: float | None, input_names: Sequence[str], base: Mapping[str, np.ndarray],
                 discarded: np.ndarray | None = None, unwritten: bool = False,
                 ) -> tuple[OutputSummary, list[CaseFailure], np.ndarray]:
    """One output: its summary, the failures shown and the failing rows. A function of its own so
    the comparison's (n, k) float64 temporaries (32 MB each at a million cases) die with it
    before the next output is compared."""
    from shaderlab.compare.tolerance import compare_output

    values = expected.values[name]
    # A runaway invocation leaves garbage, signalling NaNs among it: widening one is no error.
    with np.errstate(invalid="ignore"):
        got = np.asarray(actual, dtype=np.float64).reshape(table.count, -1)
    if spec.compare.get(name) == "direction":  # compare: {Normal: direction}
        values, got = _unit(values), _unit(got)
    rows = ~np.all(np.isnan(values), axis=1)  # rows with no expectation are not compared
    extras = expected.extras.get(name, {})
    if "undefined" in extras:  # GLSL leaves the result undefined there: any value is right
        rows &= ~np.asarray(extras["undefined"], dtype=bool).reshape(table.count)
    chosen = slice(None) if rows.all() else rows  # usually every row: no masked copies
    # An expected NaN or Inf (written `.nan` in an `expect:`) accepts any value there.
    check = compare_output(name, got[chosen], values[chosen], _tolerance(spec, name, shininess),
                           allow_nonfinite=True)
    indices = np.flatnonzero(rows)
    bad = indices[~check.passed]
    explanation = (_cause(expected, name, got, values, bad, check, discarded, unwritten, indices,
                          direction=spec.compare.get(name) == "direction") if bad.size else None)
    ratio = np.maximum(check.allowed, np.finfo(np.float64).tiny)
    np.divide(check.error, ratio, out=ratio)  # in place: one (n, k) array less
    summary = OutputSummary(name, int(rows.sum()), int(bad.size),
                            float(np.max(ratio)) if ratio.size else 0.0, explanation)
    return summary, _case_failures(table, name, check, indices, ratio, explanation, input_names, base), bad


def _unit(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length (a zero row stays zero: it has no direction to compare)."""
    with np.errstate(invalid="ignore"):
        length = np.sqrt(np.sum(vectors * vectors, axis=1, keepdims=True))
    return np.where(length > 0.0, vectors / np.where(length > 0.0, length, 1.0), vectors)


def _cause(expected: Expectations, name: str, got: np.ndarray, values: np.ndarray, bad: np.ndarray,
           check: OutputCheck, discarded: np.ndarray | None, unwritten: bool,
           indices: np.ndarray, *, direction: bool = False) -> str | None:
    """The likely cause of the failing rows ``bad``: what the shader did (never wrote the output,
    discarded the fragment), else which components or lighting term differ; None when unsure."""
    if unwritten:
        return f"the shader never writes '{name}'"
    if discarded is not None:
        dropped = int(np.count_nonzero(np.asarray(discarded, dtype=bool).reshape(-1)[bad]))
        if dropped:
            return f"the shader discarded the fragment in {dropped} of these {bad.size} cases"
    if expected.variants is not None:
        slips = expected.variants
        slip = matching_variant(got[bad], values[bad], check.allowed[~check.passed],
                                lambda: [(words, _unit(v[bad]) if direction else v[bad])
                                         for words, v in slips(name)])
        if slip is not None:
            return slip
    hint = _component_hint(check, values.shape[1], name in expected.terms)
    if hint is not None or name not in expected.terms:
        return hint
    extras = expected.extras.get(name, {})
    terms = {t: v[bad] for t, v in expected.terms[name].items()}
    if "ungated_specular" in extras and "specular" in terms:
        gate = explain_gate(got[bad, :3] - values[bad, :3],
                            np.asarray(extras["ungated_specular"])[bad] - terms["specular"])
        if gate is not None:
            return gate
    colors = {t: np.asarray(extras[f"color.{t}"])[bad] for t in terms if f"color.{t}" in extras}
    cosine = extras.get("specular_cosine")
    exponent = expected.shininess
    return explain_terms(
        got[bad, :3], values[bad, :3], terms, colors=colors or None,
        specular_cosine=None if cosine is None else np.asarray(cosine).reshape(-1)[bad],
        shininess=None if exponent is None else np.broadcast_to(exponent, (len(got),))[bad],
        plausible=_passing_agree(expected.terms[name], check, indices))


def _passing_agree(terms: Mapping[str, np.ndarray], check: OutputCheck,
                   indices: np.ndarray) -> Callable[[str, float], bool]:
    """A veto for "term T is c x off": off by that factor in the cases that pass, T would have
    failed them too. A residual found in a few cases (a missing gate, a corner) is no constant
    factor of a term every case has. ``indices``: the case of each row ``check`` compared."""
    passing = indices[check.passed]
    allowed = check.allowed[check.passed][:, :3]

    def plausible(term: str, c: float) -> bool:
        values = np.asarray(terms[term], dtype=np.float64).reshape(-1, 3)[passing]
        carrying = values.any(axis=1)
        would_fail = (np.abs(c * values) > allowed).any(axis=1) & carrying
        return bool(would_fail.sum() <= PASSING_VETO_SHARE * carrying.sum())

    return plausible


def _component_hint(check, width: int, lit: bool) -> str | None:  # type: ignore[no-untyped-def]
    """When only some components are wrong (alpha, say), say which: no lighting term explains that.

    For a lit color (``lit``) the terms explain red, green and blue; only an alpha-only difference
    gets a hint here.
    """
    wrong = ~(check.error <= check.allowed)
    failing = wrong[~check.passed]
    columns = np.flatnonzero(failing.any(axis=0))
    if width < 2 or columns.size == 0 or columns.size == width:
        return None
    if list(columns) == [3] and width == 4:
        return "only alpha differs: the lecture's shaders write alpha = 1.0"
    if lit:
        return None
    names = ", ".join(COMPONENT_NAMES[c] if c < len(COMPONENT_NAMES) else str(c + 1) for c in columns)
    right = ", ".join(COMPONENT_NAMES[c] for c in range(min(width, 4)) if c not in columns)
    return f"only component(s) {names} differ; {right} are right"


def _tolerance(spec: Spec, output: str, shininess: float | None):  # type: ignore[no-untyped-def]
    from shaderlab.compare.tolerance import Tolerance, default_tolerance

    given = spec.tolerance_for(output)
    default = default_tolerance(shininess)
    return Tolerance(atol=default.atol if given.atol is None else given.atol,
                     rtol=default.rtol if given.rtol is None else given.rtol)


def _case_failures(table: CaseTable, output: str, check, indices: np.ndarray, ratio: np.ndarray,  # type: ignore[no-untyped-def]
                   explanation: str | None, input_names: Sequence[str],
                   base: Mapping[str, np.ndarray]) -> list[CaseFailure]:
    # Only the failing cases are ranked: a million passing ones cost nothing here.
    bad = np.flatnonzero(~check.passed)
    per_case = np.max(ratio[bad], axis=1) if ratio.ndim == 2 else ratio[bad]
    per_case = np.where(check.nonfinite[bad], np.inf, per_case)
    # Named (explicit) cases read best: all of them come first, then the worst sampled ones.
    sampled = np.array([table.lines[int(row)] is None for row in indices[bad]], dtype=bool)
    ranked = np.lexsort((-per_case, sampled))
    order = [int(bad[i]) for i in ranked if not sampled[i]]
    order += [int(bad[i]) for i in ranked[sampled[ranked]][:SAMPLED_FAILURES_SHOWN]]
    shown = []
    for local in order:
        row = int(indices[local])
        component = int(np.argmax(np.where(np.isfinite(ratio[local]), ratio[local], np.inf)))
        shown.append(CaseFailure(
            case=table.names[row], line=table.lines[row], output=output,
            inputs=_inputs_of(table, row, input_names, base),
            expected=_rounded(check.expected[local]), actual=_rounded(check.actual[local]),
            error=float(check.error[local][component]), allowed=float(check.allowed[local][component]),
            nonfinite=bool(check.nonfinite[local]), explanation=explanation))
    return shown


def _inputs_of(table: CaseTable, row: int, names: Sequence[str],
               base: Mapping[str, np.ndarray]) -> dict[str, list[float] | float]:
    """The values that define a case: its inputs, and the uniforms this case overrides."""
    result: dict[str, list[float] | float] = {}
    for name in names:
        value = table.values[name][row]
        if name in base and np.array_equal(np.asarray(base[name]).reshape(-1), np.asarray(value).reshape(-1)):
            continue
        result[name] = float(value) if np.ndim(value) == 0 else _rounded(value)
    return result


def _rounded(values: np.ndarray) -> list[float]:
    rounded: list[float] = (np.round(np.asarray(values, dtype=np.float64), 6) + 0.0).tolist()  # + 0.0: no "-0"
    return rounded


def spec_result(spec: Spec, **fields: object) -> SpecResult:
    """A SpecResult that names the spec, its shaders and its models."""
    shaders = {stage.value: str(path) for stage, path in spec.shaders.items()}
    model = " + ".join(use.name for use in spec.models.values()) or None
    return SpecResult(spec=str(spec.path), name=spec.name, shaders=shaders, model=model, **fields)  # type: ignore[arg-type]


def result_of(spec: Spec, comparisons: Sequence[tuple[Comparison, int]],
              diagnostics: Sequence[Diagnostic], uniforms: Mapping[str, np.ndarray] | None = None) -> SpecResult:
    """One verdict from the comparisons of a spec (a program has one for pixels, one for vertices);
    ``uniforms`` are the scene's values every case shares, shown with a failing case."""
    summaries = tuple(s for c, _ in comparisons for s in c.summaries)
    failures = tuple(f for c, _ in comparisons for f in c.failures)
    notes = tuple(n for c, _ in comparisons for n in c.notes)
    missing = [m for c, _ in comparisons for m in c.missing]
    unwritten = [m for c, _ in comparisons for m in c.unwritten]
    cases = sum(count for _, count in comparisons)
    failed = sum(int(c.failed.sum()) for c, _ in comparisons)
    scene = {name: float(v) if np.ndim(v) == 0 else _rounded(np.asarray(v).reshape(-1))
             for name, v in (uniforms or {}).items()}
    fields = dict(cases=cases, outputs=summaries, failures=failures, diagnostics=tuple(diagnostics),
                  notes=notes, uniforms=scene)
    if missing:
        message = f"the shader does not write {', '.join(repr(m) for m in missing)}"
        return spec_result(spec, status=FAILED, reason="missing output", message=message, failed_cases=cases, **fields)
    if unwritten:
        message = f"the shader declares {', '.join(repr(m) for m in unwritten)} but never writes it"
        return spec_result(spec, status=FAILED, reason="output never written", message=message,
                           failed_cases=failed, **fields)
    if not failed:
        return spec_result(spec, status=PASSED, reason=None, message=None, failed_cases=0, **fields)
    reason = "non-finite output" if any(f.nonfinite for f in failures) else "wrong output"
    return spec_result(spec, status=FAILED, reason=reason, failed_cases=failed,
                 message=f"{failed} of {cases} cases differ from the reference", **fields)
