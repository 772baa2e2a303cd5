"""Compare shader outputs with the reference: tolerances, per-case verdicts, and which lighting
term a failure points to. Pure functions over arrays; imports NumPy only, never the GPU.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

# float32 machine epsilon (2**-23): the unit of the GPU's rounding.
FLOAT32_EPS = float(np.finfo(np.float32).eps)
# ULPs for everything but pow: normalize (inversesqrt <= 3 ULP) of three vectors, a dozen dot
# products, products and sums of colors near 1, the matrix transforms upstream.
BASE_ULPS = 64.0
# ULPs per unit of specular exponent: pow(x, n) turns a relative error e in x into n*e, and x
# (a dot of normalized vectors) carries a few ULPs; ARB_shader_precision allows pow 16 ULP more.
# Measured here: max relative error 3e-5 = 250 ULP at n = 100 over 1e6 cases (2.5 ULP per unit);
# 8 ULP per unit leaves a factor ~3 of headroom.
ULPS_PER_SHININESS = 8.0
POW_ULPS = 16.0
# Colors are O(1), so the absolute floor uses the same ULP count at magnitude 1: it covers values
# near 0 (a dim specular tail, a term that cancels), where a relative bound alone would be 0.
COLOR_SCALE = 1.0


@dataclass(frozen=True)
class Tolerance:
    atol: float
    rtol: float


def default_tolerance(shininess: float | None) -> Tolerance:
    """Tolerance for float32 GPU results against the float64 reference.

    ulps = BASE_ULPS + POW_ULPS + ULPS_PER_SHININESS * max(shininess, 0) (no specular exponent:
    BASE_ULPS only); rtol = ulps * FLOAT32_EPS; atol = rtol * COLOR_SCALE.
    At shininess 100: 880 ULP, rtol = atol ~1.05e-4 (the measured error is ~3e-5).
    """
    ulps = BASE_ULPS
    if shininess is not None:
        ulps += POW_ULPS + ULPS_PER_SHININESS * max(float(shininess), 0.0)
    rtol = ulps * FLOAT32_EPS
    return Tolerance(atol=rtol * COLOR_SCALE, rtol=rtol)


@dataclass(frozen=True)
class OutputCheck:
    """One output over n cases: what was allowed, the error, and the verdict per case."""

    name: str
    actual: np.ndarray
    expected: np.ndarray
    allowed: np.ndarray
    error: np.ndarray
    passed: np.ndarray
    nonfinite: np.ndarray

    @property
    def ratio(self) -> np.ndarray:
        """Per case, the worst error / allowed (0 where both are 0; inf where only allowed is)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where(self.allowed > 0, self.error / self.allowed,
                         np.where(self.error > 0, np.inf, 0.0))
        return r.max(axis=1) if r.shape[1] else np.zeros(len(r))

    @property
    def all_passed(self) -> bool:
        return bool(self.passed.all())

    def failed_indices(self) -> np.ndarray:
        return np.flatnonzero(~self.passed)

    def worst_index(self) -> int | None:
        """The case with the largest error ratio, or None when there are no cases."""
        if len(self.passed) == 0:
            return None
        return int(np.argmax(self.ratio))


def _as_cases(values: np.ndarray, n: int | None = None) -> np.ndarray:
    a = np.asarray(values, dtype=np.float64)
    if a.ndim == 0:
        a = a.reshape(1, 1)
    return a.reshape(len(a) if n is None else n, -1)


def compare_output(
    name: str, actual: np.ndarray, expected: np.ndarray, tolerance: Tolerance | np.ndarray,
    *, allow_nonfinite: bool = False,
) -> OutputCheck:
    """|actual - expected| <= atol + rtol * |expected| per component; non-finite actual fails.

    Expected non-finite values come only from undefined math (the reference never makes them for
    finite inputs): with allow_nonfinite those components pass whatever the GPU gave, otherwise
    they are a caller error (ValueError). ``tolerance`` may also be an (n, k) array of allowed.
    """
    exp = _as_cases(expected)
    act = _as_cases(actual)
    if act.shape != exp.shape:
        raise ValueError(f"{name}: actual has shape {act.shape}, expected {exp.shape}")
    undefined = ~np.isfinite(exp)
    if undefined.any() and not allow_nonfinite:
        raise ValueError(f"{name}: the expected values contain NaN or Inf")
    if isinstance(tolerance, Tolerance):
        allowed = tolerance.atol + tolerance.rtol * np.abs(np.where(undefined, 0.0, exp))
    else:
        allowed = np.broadcast_to(np.asarray(tolerance, dtype=np.float64), exp.shape).copy()
    bad_actual = ~np.isfinite(act)
    with np.errstate(invalid="ignore"):
        error = np.abs(act - exp)
    error = np.where(undefined, 0.0, np.where(bad_actual, np.inf, error))
    passed = np.asarray((error <= allowed).all(axis=1), dtype=bool)
    nonfinite = np.asarray(bad_actual.any(axis=1), dtype=bool)
    return OutputCheck(name, act, exp, allowed, error, passed, nonfinite)


# explain_terms: a term must account for this share of the residual's energy to be named.
EXPLAINED_SHARE = 0.9
# Where no case's colors tell the terms apart, a constant multiple of one term must explain this
# much (a residual that varies case by case is then anyone's), and that term must keep at least
# INDEPENDENT_SINE of its length away from the span of the others over the cases.
STRICT_SHARE = 0.99
INDEPENDENT_SINE = 0.1
# A residual this close to 1x the highlight a gate removes is that highlight (float32 pow's error
# stays far below it).
GATE_SLACK = 0.02
# A fitted coefficient this close to -1 / +1 reads as "missing" / "appears twice".
COEFFICIENT_SLACK = 0.1
# Constant terms whose doubling is usually the same term added twice (global + light ambient
# written as two ambients, emission added in two places), not a wrong factor.
ADDED_TWICE_TERMS = ("ambient", "emission")
# The terms' colors tell them apart in a case when their unit vectors' smallest singular value is
# at least this: a residual then splits into one part per term, whatever their geometric factors.
# Colors of one hue (white lights on one object color) give 0; the lecture's gold under tinted
# lights gives ~0.01, still 70x above float32 noise in the split.
COLOR_INDEPENDENCE = 0.005
# A term color below this (per channel) is off in that case: a case where only one term has a
# color isolates it.
COLOR_FLOOR = 1e-9
# Specular cosines used to fit an exponent: away from 0 and 1, where log x carries no signal.
COSINE_RANGE = (0.05, 0.995)
# The failing cases an explanation looks at, evenly spaced: a million say no more than this many.
MAX_EXPLAINED_CASES = 8192
VARYING_FACTOR = ("the {term} term differs by a factor that varies from case to case "
                  "(check its exponent and the vectors it is computed from)")


def _fit(residual: np.ndarray, term: np.ndarray) -> tuple[float, float]:
    """Least-squares c in residual ~ c * term, and the share of |residual|^2 it explains."""
    denom = float((term * term).sum())
    if denom == 0.0:
        return 0.0, 0.0
    c = float((residual * term).sum()) / denom
    return c, _share(residual, residual - c * term)


def _share(residual: np.ndarray, left: np.ndarray) -> float:
    return 1.0 - float((left * left).sum()) / float((residual * residual).sum())


def _words(term: str, c: float) -> str:
    factor = 1.0 + c
    if abs(c + 1.0) <= COEFFICIENT_SLACK:
        return f"the {term} term is missing"
    if abs(c - 1.0) <= COEFFICIENT_SLACK and term in ADDED_TWICE_TERMS:
        return f"the {term} term appears twice"
    if factor < 0:
        return f"the {term} term has the wrong sign (about {factor:.2g}x the expected value)"
    size = "too large" if factor > 1 else "too small"
    return f"the {term} term is about {factor:.2g}x {size}"


def _fit_shininess(actual_specular: np.ndarray, expected_specular: np.ndarray,
                   cosine: np.ndarray, shininess: np.ndarray) -> float | None:
    """Exponent n' with actual ~ expected * x**(n' - n), fitted where it is measurable."""
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = actual_specular.sum(1) / expected_specular.sum(1)
        usable = (np.isfinite(ratio) & (ratio > 0) & (cosine > COSINE_RANGE[0])
                  & (cosine < COSINE_RANGE[1]) & (expected_specular.sum(1) > 1e-6))
        if not usable.any():
            return None
        delta = np.log(ratio[usable]) / np.log(cosine[usable])
    return float(np.median(shininess[usable] + delta))


def separable_cases(colors: np.ndarray) -> np.ndarray:
    """(n,) bool: cases whose term colors (n, k, 3) are linearly independent (or only one is on).

    Where they are not (all terms one hue, or more than three on), any term times a factor per
    case fits a residual as well as any other: no term can be named from such a case.
    """
    on = np.abs(colors).max(axis=2) > COLOR_FLOOR  # (n, k)
    units = colors / np.maximum(np.linalg.norm(colors, axis=2, keepdims=True), COLOR_FLOOR)
    units = np.where(on[..., None], units, 0.0)
    count = on.sum(axis=1)
    # Off terms give zero columns: the singular values of the rest are the count largest ones.
    singular = np.linalg.svd(np.transpose(units, (0, 2, 1)), compute_uv=False)  # (n, min(3, k))
    usable = (count >= 1) & (count <= singular.shape[1])
    smallest = np.take_along_axis(singular, np.clip(count - 1, 0, singular.shape[1] - 1)[:, None], axis=1)[:, 0]
    return np.asarray(usable & (smallest >= COLOR_INDEPENDENCE), dtype=bool)


def explain_terms(
    actual_rgb: np.ndarray, expected_rgb: np.ndarray, terms: Mapping[str, np.ndarray],
    *, colors: Mapping[str, np.ndarray] | None = None,
    specular_cosine: np.ndarray | None = None, shininess: np.ndarray | None = None,
    plausible: Callable[[str, float], bool] | None = None,
) -> str | None:
    """Which lighting term the difference comes from, in words a student can act on; None when
    the spec cannot tell the terms apart or no single term explains it.

    ``colors`` gives each term's color per case (light * material, before its geometric factor;
    by default the term's own value). Where the term colors of a case are linearly independent
    (or one term alone has a color) the residual's color says which term it comes from: a term
    whose constant multiple explains EXPLAINED_SHARE of the residual over those cases is named
    ("missing", "2x too large"), or a specular exponent that fits, or else the term whose own
    part of the residual (split by color, case by case) explains that share, as "differs by a
    factor that varies". Where no case separates the colors (white light on one object color),
    only a constant multiple of a term explaining STRICT_SHARE is named, and only when that
    term is linearly independent of the others over the cases (ambient, constant, against
    diffuse and specular, which vary); a case-by-case difference is then never attributed.
    ``plausible(term, c)`` may veto a constant multiple: the caller knows the cases that pass,
    where a term off by that factor would have failed too.
    """
    actual = np.asarray(actual_rgb, dtype=np.float64).reshape(-1, 3)
    expected = np.asarray(expected_rgb, dtype=np.float64).reshape(-1, 3)
    residual = actual - expected
    if not np.isfinite(residual).all() or not residual.any() or not terms:
        return None
    rows = np.unique(np.linspace(0, len(residual) - 1, min(len(residual), MAX_EXPLAINED_CASES)).astype(int))
    residual = residual[rows]
    names = list(terms)
    values = np.stack([np.asarray(terms[t], dtype=np.float64).reshape(-1, 3)[rows] for t in names], axis=1)
    hues = values if colors is None else np.stack(
        [np.asarray(colors[t], dtype=np.float64).reshape(-1, 3)[rows] if t in colors else values[:, i]
         for i, t in enumerate(names)], axis=1)
    keep = separable_cases(hues)
    separated = bool(keep.any()) and bool(residual[keep].any())
    if not separated:
        keep = np.ones(len(residual), dtype=bool)
    residual, values, hues = residual[keep], values[keep], hues[keep]
    needed = EXPLAINED_SHARE if separated else STRICT_SHARE
    fits = [_fit(residual, values[:, i]) for i in range(len(names))]
    best = int(np.argmax([share for _, share in fits]))
    if fits[best][1] >= needed and (separated or _independent(values, best)):
        if plausible is None or plausible(names[best], fits[best][0]):
            return _words(names[best], fits[best][0])
        return None
    if specular_cosine is not None and shininess is not None and "specular" in names:
        index = names.index("specular")
        cosine = np.asarray(specular_cosine, dtype=np.float64).reshape(-1)[rows][keep]
        exponent = np.broadcast_to(np.asarray(shininess, dtype=np.float64).reshape(-1), (len(actual),))[rows][keep]
        fitted = _exponent_words(residual, values[:, index], cosine, exponent, needed)
        if fitted is not None and (separated or _independent(values, index)):
            return fitted
    if not separated:
        return None
    return _varying_term(residual, hues, names)


def explain_gate(residual_rgb: np.ndarray, gate_rgb: np.ndarray) -> str | None:
    """A residual that is the specular term the gate removes, exactly: the shader does not gate
    its highlight on N.L. ``gate_rgb`` is the ungated minus the gated specular of each case."""
    residual = np.asarray(residual_rgb, dtype=np.float64).reshape(-1, 3)
    gate = np.asarray(gate_rgb, dtype=np.float64).reshape(-1, 3)
    if not np.isfinite(residual).all() or not residual.any() or not gate.any():
        return None
    c, share = _fit(residual, gate)
    if abs(c - 1.0) > GATE_SLACK or share < STRICT_SHARE:
        return None
    return ("the specular term is not gated: the shader adds a highlight where the light is behind "
            "the surface (N.L < 0), where the spec's model has none")


def _independent(values: np.ndarray, index: int) -> bool:
    """Term ``index`` (over all cases and channels) is not close to a combination of the others."""
    flat = values.reshape(len(values), len(values[0]), 3).transpose(1, 0, 2).reshape(values.shape[1], -1)
    target = flat[index]
    others = np.array([row for i, row in enumerate(flat) if i != index and row.any()])
    if not target.any():
        return False
    if len(others) == 0:
        return True
    coefficients = np.linalg.lstsq(others.T, target, rcond=None)[0]
    left = target - others.T @ coefficients
    return float(np.linalg.norm(left)) >= INDEPENDENT_SINE * float(np.linalg.norm(target))


def _varying_term(residual: np.ndarray, hues: np.ndarray, names: list[str]) -> str | None:
    """The term whose part of the residual (split by color in each case) explains it."""
    on = np.abs(hues).max(axis=2) > COLOR_FLOOR
    hues = np.where(on[..., None], hues, 0.0)
    coefficients = np.einsum("nkc,nc->nk", np.linalg.pinv(np.transpose(hues, (0, 2, 1))), residual)
    parts = coefficients[..., None] * hues  # (n, k, 3)
    shares = [_share(residual, residual - parts[:, i]) for i in range(len(names))]
    best = int(np.argmax(shares))
    return VARYING_FACTOR.format(term=names[best]) if shares[best] >= EXPLAINED_SHARE else None


def _exponent_words(residual: np.ndarray, spec: np.ndarray, cos: np.ndarray, ns: np.ndarray,
                    needed: float) -> str | None:
    """A specular residual read as a wrong exponent, when one fits."""
    fitted = _fit_shininess(spec + residual, spec, cos, ns)
    if fitted is None:
        return None
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        scale = np.where(cos > 0, cos ** (fitted - ns), 0.0)
        explained = _share(residual, residual - (spec * scale[:, None] - spec))
    if explained < needed:
        return None
    return f"the specular term differs (fits a shininess of ~{fitted:.3g} instead of {float(np.median(ns)):.3g})"
