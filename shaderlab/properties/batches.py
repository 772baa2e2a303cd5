"""Batches of cases: cheap to draw, and shrinkable by Hypothesis to one small, readable case.

Drawing a batch value by value costs Hypothesis microseconds per number, more than the GPU spends
on the case, and even one byte string per batch costs ~1 us per byte. So an example is a few
compact choices and NumPy expands them into unit parameters u in [0, 1] per case, which the spec's
input domains map to values (inverse-CDF style, so u = 0 is each domain's simplest point: the
hemisphere's axis, the box's minimum, a point straight ahead at the nearest distance).
shaderlab.properties.choices says which choices make an example.

Every value is rounded to DECIMALS places after mapping, so the case printed as YAML reproduces
the same float64 inputs (and float32 GPU inputs) when pasted under ``cases:``.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from shaderlab.errors import SpecError
from shaderlab.spec.cases import CaseTable, evaluate_values
from shaderlab.spec.model import Spec, Value

DECIMALS = 6  # printed exactly by repr(); float32 keeps ~7 significant digits anyway

Lookup = Callable[[str], np.ndarray]


def quantize(values: np.ndarray) -> np.ndarray:
    return np.round(np.asarray(values, dtype=np.float64), DECIMALS) + 0.0  # + 0.0: no -0.0


# -- domains fed from unit parameters ---------------------------------------------------------

def _direction3(u: np.ndarray) -> np.ndarray:
    """Uniform on the sphere; u = (0, 0) is +z."""
    z = 1.0 - 2.0 * u[:, 0]
    phi = 2.0 * np.pi * u[:, 1]
    r = np.sqrt(np.clip(1.0 - z * z, 0.0, 1.0))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _direction(u: np.ndarray, dim: int) -> np.ndarray:
    if dim == 3:
        return _direction3(u)
    if dim == 2:
        angle = 2.0 * np.pi * u[:, 0]
        return np.stack([np.cos(angle), np.sin(angle)], axis=1)
    cube = 2.0 * u - 1.0  # not uniform, but every direction is reachable
    norms = np.linalg.norm(cube, axis=1, keepdims=True)
    return np.where(norms > 1e-9, cube / np.maximum(norms, 1e-9), np.eye(dim)[:1])


def _direction_params(dim: int) -> int:
    return {3: 2, 2: 1}.get(dim, dim)


def _between(u: np.ndarray, pair: Any) -> np.ndarray:
    low, high = (float(v) for v in pair)
    return low + (high - low) * u


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product (np.cross spends most of its time moving axes for 256 rows)."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


def _basis(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors perpendicular to each (unit) axis row."""
    helper = np.where(np.abs(axis[:, :1]) < 0.9, np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]))
    first = _cross(axis, helper)
    first /= np.sqrt(np.sum(first * first, axis=1, keepdims=True))
    return first, _cross(axis, first)


def around(axis: np.ndarray, cos_theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """Directions at angle theta from each axis row (unit), azimuth phi."""
    first, second = _basis(axis)
    sin_theta = np.sqrt(np.clip(1.0 - cos_theta**2, 0.0, 1.0))[:, None]
    result: np.ndarray = cos_theta[:, None] * axis + sin_theta * (np.cos(phi)[:, None] * first
                                                                  + np.sin(phi)[:, None] * second)
    return result


def _hemisphere(u: np.ndarray, p: Mapping[str, Any], lookup: Lookup, count: int) -> np.ndarray:
    raw = p["around"]
    axis = lookup(raw) if isinstance(raw, str) else np.asarray(raw, float).reshape(1, -1)
    axis = np.broadcast_to(axis, (count, 3)).astype(np.float64)
    axis = axis / np.sqrt(np.sum(axis * axis, axis=1, keepdims=True))
    direction = around(axis, 1.0 - u[:, 0], 2.0 * np.pi * u[:, 1])
    result: np.ndarray = direction * _between(u[:, 2], p.get("length", (1.0, 1.0)))[:, None]
    return result


def _in_front(u: np.ndarray, p: Mapping[str, Any], _: Lookup, count: int) -> np.ndarray:
    cos_max = np.cos(np.radians(float(p.get("fov", 60.0))) / 2)
    cos_theta = 1.0 - u[:, 0] * (1.0 - cos_max)
    axis = np.broadcast_to(np.array([[0.0, 0.0, -1.0]]), (count, 3))
    distance = _between(u[:, 2], p.get("distance", (1.0, 10.0)))
    result: np.ndarray = around(axis, cos_theta, 2.0 * np.pi * u[:, 1]) * distance[:, None]
    return result


def _choice(u: np.ndarray, p: Mapping[str, Any], _: Lookup, count: int) -> np.ndarray:
    options = np.asarray(p["choice"], float)
    result: np.ndarray = options[np.minimum((u[:, 0] * len(options)).astype(int), len(options) - 1)]
    return result


def _box(u: np.ndarray, p: Mapping[str, Any], _: Lookup, count: int) -> np.ndarray:
    low, high = np.asarray(p["min"], float), np.asarray(p["max"], float)
    result: np.ndarray = (low + (high - low) * u).reshape(count, *low.shape)
    return result


MAPPERS: dict[str, tuple[Callable[[Mapping[str, Any]], int],
                         Callable[[np.ndarray, Mapping[str, Any], Lookup, int], np.ndarray]]] = {
    "unit_vector": (lambda p: _direction_params(int(p.get("dim", 3))),
                    lambda u, p, _, n: _direction(u, int(p.get("dim", 3)))),
    "vector": (lambda p: _direction_params(int(p.get("dim", 3))) + 1,
               lambda u, p, _, n: _direction(u[:, 1:], int(p.get("dim", 3))) * _between(u[:, 0], p["length"])[:, None]),
    "box": (lambda p: int(np.size(p["min"])), _box),
    "range": (lambda p: 1, lambda u, p, _, n: _between(u[:, 0], p["range"])),
    "choice": (lambda p: 1, _choice),
    "hemisphere": (lambda p: 3, _hemisphere),
    "in_front_of_camera": (lambda p: 3, _in_front),
}


@dataclass(frozen=True)
class Given:
    """A value already computed per case; stands in for a Domain in evaluate_values."""

    array: np.ndarray
    depends_on: tuple[str, ...] = ()

    def sample(self, rng: np.random.Generator, count: int, lookup: Lookup) -> np.ndarray:
        return self.array


@dataclass(frozen=True)
class Mapped:
    """A spec domain fed from unit parameters instead of a random generator."""

    kind: str
    params: Mapping[str, Any]
    depends_on: tuple[str, ...]
    unit: np.ndarray  # (n, parameters)

    def sample(self, rng: np.random.Generator, count: int, lookup: Lookup) -> np.ndarray:
        return quantize(MAPPERS[self.kind][1](self.unit, self.params, lookup, count))


# -- the plan: which values are drawn, and how many parameters each takes ---------------------

@dataclass(frozen=True)
class BatchPlan:
    drawn: tuple[tuple[str, int, int], ...]  # (input name, first parameter column, parameters)
    case_extra: int  # parameters a property draws per case, after the inputs'
    example_extra: int  # parameters a property draws once per example

    @property
    def case_width(self) -> int:
        return sum(width for _, _, width in self.drawn) + self.case_extra


def plan_batches(spec: Spec, case_extra: int = 0, example_extra: int = 0) -> BatchPlan:
    drawn = []
    column = 0
    for name, value in spec.inputs.items():
        if value.domain is None:
            continue
        if value.domain.kind not in MAPPERS:
            raise SpecError(f"{name}: properties cannot draw from domain '{value.domain.kind}'",
                            path=str(spec.path), line=value.line)
        width = MAPPERS[value.domain.kind][0](value.domain.params)
        drawn.append((name, column, width))
        column += width
    return BatchPlan(tuple(drawn), case_extra, example_extra)


@dataclass(frozen=True)
class Batch:
    """One Hypothesis example: unit parameters per case and per example."""

    cases: np.ndarray  # (n, plan.case_width) in [0, 1]
    example: np.ndarray  # (plan.example_extra,) in [0, 1]

    @property
    def count(self) -> int:
        return int(self.cases.shape[0])


# -- expanding a batch into values ------------------------------------------------------------

def definitions(spec: Spec, plan: BatchPlan, batch: Batch) -> dict[str, Value]:
    """The spec's values with every drawn input fed from the batch's parameters."""
    values = {**spec.uniforms, **spec.inputs}
    for name, column, width in plan.drawn:
        domain = spec.inputs[name].domain
        assert domain is not None
        mapped = Mapped(domain.kind, domain.params, domain.depends_on, batch.cases[:, column:column + width])
        values[name] = replace(values[name], domain=mapped)  # type: ignore[arg-type]
    return values


class Expander:
    """Batch -> every spec value per case. Values that depend on nothing drawn or overridden are
    computed once (a spec's matrices and presets do not change between examples)."""

    def __init__(self, spec: Spec, plan: BatchPlan) -> None:
        self.spec = spec
        self.plan = plan
        self._fixed: dict[frozenset[str], dict[str, np.ndarray]] = {}
        self._moving: dict[frozenset[str], set[str]] = {}
        self._read: dict[frozenset[str], tuple[str, ...]] = {}
        self._reached: dict[frozenset[str], set[str]] = {}

    def values(self, batch: Batch, overrides: Mapping[str, np.ndarray] | None = None,
               base: Mapping[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
        """Every value of the batch's cases. ``base``, the same batch's values without overrides,
        saves evaluating again what the overrides do not reach."""
        overrides = overrides or {}
        if base is not None and overrides:
            return self._overridden(batch, overrides, base)
        merged = definitions(self.spec, self.plan, batch)
        key = frozenset(overrides)
        if key not in self._moving:
            self._moving[key] = self._dependents({name for name, _, _ in self.plan.drawn} | set(key))
        moving = self._moving[key]
        fixed = self._fixed_values(key, moving, merged)
        # Only the moving values are evaluated; the fixed ones they read come in as one row each.
        needed = {name: merged[name] for name in merged if name in moving}
        for name in self._reads(key, moving):
            needed[name] = Value(name, merged[name].line, domain=Given(fixed[name]))  # type: ignore[arg-type]
        for name, array in overrides.items():
            line = merged[name].line if name in merged else 1
            needed[name] = Value(name, line, domain=Given(quantize(array)))  # type: ignore[arg-type]
        rng = np.random.default_rng(0)  # nothing is sampled: every domain is Mapped or Given
        return {**fixed, **evaluate_values(self.spec, needed, batch.count, rng)}

    def _overridden(self, batch: Batch, overrides: Mapping[str, np.ndarray],
                    base: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Only the values that depend on an override are evaluated again; the rest are base's."""
        key = frozenset(overrides)
        reached = self._reached.get(key)
        if reached is None:
            reached = self._reached[key] = self._dependents(set(key))
        merged = definitions(self.spec, self.plan, batch)
        needed = {name: merged[name] for name in reached if name in merged and name not in overrides}
        values = {**self.spec.uniforms, **self.spec.inputs}
        for name in {d for name in needed for d in values[name].depends_on if d not in reached}:
            needed[name] = Value(name, merged[name].line, domain=Given(base[name]))  # type: ignore[arg-type]
        for name, array in overrides.items():
            line = merged[name].line if name in merged else 1
            needed[name] = Value(name, line, domain=Given(quantize(array)))  # type: ignore[arg-type]
        rng = np.random.default_rng(0)  # nothing is sampled: every domain is Mapped or Given
        evaluated = evaluate_values(self.spec, needed, batch.count, rng)
        return {**base, **{name: array for name, array in evaluated.items() if name in reached}}

    def _reads(self, key: frozenset[str], moving: set[str]) -> tuple[str, ...]:
        """Fixed values that moving ones depend on."""
        if key not in self._read:
            values = {**self.spec.uniforms, **self.spec.inputs}
            self._read[key] = tuple(sorted({d for name in moving if name in values
                                            for d in values[name].depends_on if d not in moving}))
        return self._read[key]

    def _dependents(self, roots: set[str]) -> set[str]:
        values = {**self.spec.uniforms, **self.spec.inputs}
        moving = set(roots)
        grew = True
        while grew:
            grew = False
            for name, value in values.items():
                if name not in moving and value.depends_on & moving:
                    moving.add(name)
                    grew = True
        return moving

    def _fixed_values(self, key: frozenset[str], moving: set[str],
                      merged: Mapping[str, Value]) -> dict[str, np.ndarray]:
        if key not in self._fixed:
            still = {name: value for name, value in merged.items() if name not in moving}
            computed = evaluate_values(self.spec, still, 1, np.random.default_rng(0))
            self._fixed[key] = {name: np.asarray(array[:1]) for name, array in computed.items()}
        return self._fixed[key]


_NAMES: list[str] = []  # 'case 1', 'case 2', ...: grown once, sliced for every table


def _labels(count: int) -> tuple[tuple[str, ...], tuple[None, ...]]:
    if len(_NAMES) < count:
        _NAMES.extend(f"case {i + 1}" for i in range(len(_NAMES), count))
    return tuple(_NAMES[:count]), (None,) * count


def case_table(values: Mapping[str, np.ndarray], count: int) -> CaseTable:
    """Cases named 'case 1', 'case 2', ... (the report finds a failing case's row by its name).
    A value with one row stays one row, broadcast (as a spec's constants are in its own table)."""
    full = {name: np.broadcast_to(np.asarray(a, dtype=np.float64), (count, *np.shape(a)[1:])) for name, a in values.items()}
    names, lines = _labels(count)
    return CaseTable(count, names, lines, full)
