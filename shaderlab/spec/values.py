"""The spec's values: uniforms, inputs and cases, each a constant, an expression, a material
preset or (inputs only) a domain to sample; structs and arrays of structs are flattened to
``light.ambient`` and ``lights[0].position``."""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from shaderlab.errors import SpecError, close_match_hint
from shaderlab.spec import domains as dom
from shaderlab.spec.context import SpecContext, mapping_section
from shaderlab.spec.expressions import ExpressionError, parse_expression
from shaderlab.spec.lines import LineDict, LineList
from shaderlab.spec.model import Case, Value

CASE_RESERVED = ("name", "expect")
FLOAT32_MAX = float(np.finfo(np.float32).max)  # the GPU's float: a larger value reads as inf


def flatten_section(ctx: SpecContext, raw: LineDict, key: str) -> dict[str, tuple[Any, int]]:
    """``light: {ambient: ...}`` -> ``light.ambient``; ``lights: [{...}]`` -> ``lights[0].x``."""
    return dict(flatten(mapping_section(ctx, raw, key), ""))


def _is_struct_value(value: Any) -> bool:
    """A mapping of members, as opposed to a domain or builder mapping with one known key."""
    return isinstance(value, LineDict) and not (len(value) == 1 and next(iter(value)) in dom.SAMPLERS)


def flatten(mapping: LineDict, prefix: str) -> Iterable[tuple[str, tuple[Any, int]]]:
    for key, value in mapping.items():
        name = f"{prefix}{key}"
        line = mapping.line_of(key)
        if _is_struct_value(value):
            yield from flatten(value, name + ".")
        elif isinstance(value, LineList) and value and all(isinstance(v, LineDict) for v in value):
            for index, item in enumerate(value):
                yield from flatten(item, f"{name}[{index}].")
        else:
            yield name, (value, line)


def parse_values(ctx: SpecContext, raw: Mapping[str, tuple[Any, int]], known: set[str],
            *, allow_domains: bool) -> dict[str, Value]:
    values: dict[str, Value] = {}
    for name, (value, line) in raw.items():
        for parsed in _value(ctx, name, value, line, known, allow_domains):
            values[parsed.name] = parsed
    return values


def _value(ctx: SpecContext, name: str, raw: Any, line: int, known: set[str],
           allow_domains: bool) -> list[Value]:
    if isinstance(raw, str):
        from shaderlab.reference import MATERIALS  # only a string can name a preset

        if raw in MATERIALS and raw not in known:
            return _preset(name, raw, line)
        try:
            expression = parse_expression(raw, known.__contains__)
        except ExpressionError as error:
            raise ctx.error(f"{name}: {error.message}", line, error.hint) from None
        unknown = sorted(n for n in expression.names if n not in known)
        if unknown:
            hint = close_match_hint(unknown[0], known) if known else None
            if raw.isidentifier() and not known & {raw}:
                hint = f"material presets: {', '.join(sorted(MATERIALS))}; " + (hint or "")
            raise ctx.error(f"{name}: unknown name '{unknown[0]}' in '{raw}'", line, hint)
        return [Value(name, line, expression=expression)]
    if isinstance(raw, LineDict):
        if not allow_domains:
            raise ctx.error(f"{name}: a uniform cannot be sampled from a domain", line,
                            "give a value, an expression string or a material preset")
        return [Value(name, line, domain=_domain(ctx, name, raw, known))]
    if isinstance(raw, bool):
        if allow_domains:  # an input: GLSL has no bool shader inputs
            raise not_a_number(ctx, name, line)
        return [Value(name, line, constant=np.asarray(1.0 if raw else 0.0), boolean=True)]
    return [Value(name, line, constant=number_array(ctx, name, raw, line))]


def _preset(name: str, preset: str, line: int) -> list[Value]:
    from shaderlab.reference import MATERIALS

    material = MATERIALS[preset]
    members = {"ambient": material.ambient, "diffuse": material.diffuse,
               "specular": material.specular, "shininess": material.shininess,
               "emission": material.emission}
    return [Value(f"{name}.{member}", line, constant=np.asarray(value, dtype=np.float64), preset=preset)
            for member, value in members.items()]


def number_array(ctx: SpecContext, name: str, raw: Any, line: int, *, finite: bool = True) -> np.ndarray:
    """A number, vector or matrix. Non-finite numbers are refused (``finite``): a NaN uniform
    makes the reference NaN, and NaN expectations accept anything, so the check would be void."""
    if isinstance(raw, bool):
        raise not_a_number(ctx, name, line)
    if isinstance(raw, list) and any(isinstance(v, bool) for v in _leaves(raw)):
        raise ctx.error(f"{name}: true/false inside a list of numbers", line,
                        "write numbers (1.0, 0.0); a bool uniform takes a lone true or false")
    try:
        array = np.asarray(raw, dtype=np.float64)
    except (TypeError, ValueError):
        raise ctx.error(f"{name}: expected a number, a list of numbers or a list of rows", line,
                        "e.g. [0.0, 0.0, 1.0] or an expression string such as 'normalize([1, 1, 0])'") from None
    if array.dtype == object or array.ndim > 2:
        raise ctx.error(f"{name}: rows of a matrix must all have the same length", line)
    if finite and not np.isfinite(array).all():
        raise ctx.error(f"{name}: the value is not finite ({_nonfinite(array)})", line,
                        "give finite numbers")
    if finite and np.any(np.abs(array) > FLOAT32_MAX):
        raise ctx.error(f"{name}: the value is beyond float's range (3.4e38): the GPU would read inf", line,
                        "give numbers a float can hold")
    return array


def not_a_number(ctx: SpecContext, name: str, line: int) -> SpecError:
    return ctx.error(f"{name}: true/false where a number is expected", line,
                     "write a number such as 1.0 or 0.0; only a bool uniform takes true or false")


def check_booleans(ctx: SpecContext, values: Iterable[Value], numeric: set[str]) -> None:
    """A lone true/false for a name the reference model reads (``numeric``) is an error: YAML's
    true would pass as 1.0 (``shininess: true`` as a shininess of 1)."""
    for value in values:
        if value.boolean and value.name in numeric:
            raise not_a_number(ctx, value.name, value.line)


def _leaves(raw: list[Any]) -> Iterable[Any]:
    for item in raw:
        if isinstance(item, list):
            yield from _leaves(item)
        else:
            yield item


def _nonfinite(array: np.ndarray) -> str:
    return "nan" if np.isnan(array).any() else "inf"


def _domain(ctx: SpecContext, name: str, raw: LineDict, known: set[str]) -> dom.Domain:
    if len(raw) != 1:
        raise ctx.error(f"{name}: a domain is a mapping with one key", raw.line,
                        "domains: " + ", ".join(dom.SAMPLERS))
    kind, params = next(iter(raw.items()))
    if kind not in dom.SAMPLERS:
        raise ctx.error(f"{name}: unknown domain '{kind}'", raw.line, close_match_hint(kind, dom.SAMPLERS))
    if not isinstance(params, LineDict):
        params = _shorthand(kind, params)
    required, optional = dom.DOMAIN_PARAMS[kind]
    for key in params:
        if key not in required | optional:
            raise ctx.error(f"{name}: unknown parameter '{key}' for domain '{kind}'", raw.line,
                            close_match_hint(key, sorted(required | optional)))
    missing = sorted(required - set(params))
    if missing:
        raise ctx.error(f"{name}: domain '{kind}' needs '{missing[0]}'", raw.line)
    depends: tuple[str, ...] = ()
    around = params.get("around")
    if isinstance(around, str):
        if around not in known:
            raise ctx.error(f"{name}: unknown name '{around}' for 'around'", raw.line,
                            close_match_hint(around, known))
        depends = (around,)
    _check_domain_numbers(ctx, name, kind, params, raw.line)
    return dom.Domain(kind, dict(params), depends)


# Parameters that are a (low, high) interval, and parameters that are numbers or vectors.
_INTERVALS = {"range": "range", "vector": "length", "hemisphere": "length", "in_front_of_camera": "distance"}
_NUMBERS = {"dim", "fov", "min", "max", "choice", "around", "range", "length", "distance"}


def _check_domain_numbers(ctx: SpecContext, name: str, kind: str, params: Mapping[str, Any], line: int) -> None:
    """Finite numbers where numbers go, and intervals whose low end is not above the high one."""
    for key, value in params.items():
        if key in _NUMBERS and not isinstance(value, str):
            number_array(ctx, f"{name}: {kind} '{key}'", value, line)
    interval = _INTERVALS.get(kind)
    if interval is not None and interval in params:
        value = params[interval]
        if not (isinstance(value, list) and len(value) == 2):
            raise ctx.error(f"{name}: {kind} '{interval}' must be [low, high]", line, f"{interval}: [0.0, 1.0]")
        if float(value[0]) > float(value[1]):
            raise ctx.error(f"{name}: {kind} '{interval}' [{value[0]}, {value[1]}] has its low end above its high end",
                            line, f"write [{value[1]}, {value[0]}]")
    if kind == "box":
        corner, opposite = np.asarray(params["min"], float), np.asarray(params["max"], float)
        if corner.shape != opposite.shape:
            raise ctx.error(f"{name}: box 'min' and 'max' have different sizes", line)
        if np.any(corner > opposite):
            raise ctx.error(f"{name}: box 'min' is above 'max' in some component", line, "swap them there")


def _shorthand(kind: str, params: Any) -> dict[str, Any]:
    """``{range: [0, 1]}``, ``{hemisphere: varyingNormal}``, ``{unit_vector: 3}`` and the like."""
    if kind in ("range", "choice"):
        return {kind: params}
    if kind == "hemisphere":
        return {"around": params}
    if kind in ("unit_vector",) and isinstance(params, int):
        return {"dim": params}
    if kind == "box" and isinstance(params, list) and len(params) == 2:
        return {"min": params[0], "max": params[1]}
    if kind == "vector" and isinstance(params, list):
        return {"length": params}
    return {} if params is None else {"?": params}


def case_value_names(ctx: SpecContext, cases: Any) -> set[str]:
    if not isinstance(cases, LineList):
        raise ctx.error("'cases' must be a list of cases ('- name: ...')", getattr(cases, "line", None))
    names: set[str] = set()
    for index, case in enumerate(cases):
        if not isinstance(case, LineDict):
            raise ctx.error("each case must be a mapping of names to values", cases.line_of(index))
        names |= {name for name, _ in flatten(_without(case, CASE_RESERVED), "")}
    return names


def _without(mapping: LineDict, keys: Iterable[str]) -> LineDict:
    result = LineDict({k: v for k, v in mapping.items() if k not in keys})
    result.line, result.key_lines = mapping.line, mapping.key_lines
    return result


def parse_cases(ctx: SpecContext, raw: LineList, known: set[str], inputs: dict[str, Value]) -> tuple[Case, ...]:
    cases = []
    for index, item in enumerate(raw):
        values = parse_values(ctx, dict(flatten(_without(item, CASE_RESERVED), "")), known,
                         allow_domains=False)
        expected, expected_lines = _expected(ctx, item)
        name = str(item.get("name", f"case {index + 1}"))
        cases.append(Case(name, item.line, values, expected, expected_lines))
    return tuple(cases)


def _expected(ctx: SpecContext, case: LineDict) -> tuple[dict[str, np.ndarray], dict[str, int]]:
    raw = case.get("expect")
    if raw is None:
        return {}, {}
    if not isinstance(raw, LineDict):
        raise ctx.error("'expect' must map output names to values", case.line_of("expect"),
                        "expect: {fragColor: [1, 0, 0, 1]}")
    # `.nan` in an expectation is the documented "any value here", so it stays allowed.
    values = {k: number_array(ctx, f"expect.{k}", v, raw.line_of(k), finite=False) for k, v in raw.items()}
    return values, dict(raw.key_lines)
