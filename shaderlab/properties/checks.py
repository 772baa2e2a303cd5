"""The properties: what each runs on the GPU (variants of one batch) and what it expects.

A property turns one batch into *runs*: overrides of spec values (per case, or one row for the
whole batch so uniforms stay uniform and the batch stays one draw). Run 0 is the case being
judged (its inputs are what a failure prints); ``expected`` builds run 0's expected outputs from
the other runs' outputs, or is None to use the spec's reference model. All runs of an example
go to the GPU in one call.
"""
from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from shaderlab.errors import SpecError
from shaderlab.properties.batches import _direction3
from shaderlab.spec.expressions import (
    ExpressionError,
    evaluate,
    parse_expression,
)
from shaderlab.spec.model import Spec
from shaderlab.spec.properties import names_from_map
from shaderlab.spec.property_catalog import CATALOG, MEMBER_KEYS, ROLES, role_name

Values = dict[str, np.ndarray]
Overrides = dict[str, np.ndarray]


@dataclass(frozen=True)
class PropertyContext:
    spec: Spec
    stage: str  # "vertex" or "fragment"
    outputs: dict[str, int]  # compared output -> components (gl_Position and ignored ones left out)
    names: dict[str, str]  # role -> the spec's name, for the roles the spec has
    lights: tuple[str, ...]  # light struct prefixes: "light", or "lights[0]", "lights[1]", ...
    specular_gate: bool
    members: dict[str, str] = field(default_factory=dict)  # "light.diffuse" -> the spec's name or expression

    def name(self, role: str) -> str:
        return self.names[role]

    def member(self, prefix: str, member: str) -> str:
        """The spec's name (or expression) for a struct member: the first light's and the
        material's may be renamed, ``names: {light.diffuse: lightColor}``."""
        struct = "material" if prefix == self.names.get("material", "material") else (
            "light" if prefix == (self.lights[0] if self.lights else "light") else None)
        return self.members.get(f"{struct}.{member}", f"{prefix}.{member}")

    def settable(self, prefix: str, member: str, prop: str) -> str:
        """A member a property sets: it must name one spec value, not an expression."""
        name = self.member(prefix, member)
        known = {**self.spec.uniforms, **self.spec.inputs}
        if name not in known and f"{prefix}.{member}" != name:
            settings = self.spec.properties
            assert settings is not None
            raise SpecError(f"property '{prop}' sets {prefix}.{member}, and properties.names gives it as "
                            f"the expression '{name}'", path=str(self.spec.path),
                            line=settings.check_lines.get(prop, settings.line),
                            hint=f"name the uniform it is: names: {{{prefix}.{member}: ...}}")
        return name

    def value(self, values: Values, prefix: str, member: str) -> np.ndarray | None:
        """A member's values in a run, evaluating an expression ``names:`` gave for it."""
        name = self.member(prefix, member)
        if name in values:
            return values[name]
        if name == f"{prefix}.{member}":
            return None
        try:
            expression = parse_expression(name, lambda n: n in values)
            return np.asarray(evaluate(expression, lambda n: values[n], lambda n: n in values), dtype=np.float64)
        except (ExpressionError, KeyError):
            return None


@dataclass(frozen=True)
class Property:
    name: str
    needs: Callable[[PropertyContext], list[str]]  # names the spec must have
    variants: Callable[[PropertyContext, Values, np.ndarray, np.ndarray], list[Overrides]]
    expected: Callable[[PropertyContext, list[Values], list[Values]], Values] | None
    case_params: int = 0
    example_params: int = 0

    @property
    def doc(self) -> str:
        return CATALOG[self.name].doc


def make_context(spec: Spec, outputs: Mapping[str, int]) -> PropertyContext:
    settings = spec.properties
    assert settings is not None
    stage = spec.stage.value
    known = {**spec.uniforms, **spec.inputs}
    names = {}
    mapped = names_from_map(spec.model)
    for role in ROLES:
        name = settings.names.get(role) or mapped.get(role) or role_name(role, stage, {})
        if name is not None:
            names[role] = name
    light = names.get("light", "light")
    pattern = re.compile(re.escape(light) + r"s?(\[\d+\])?")
    lights = sorted({n.rsplit(".", 1)[0] for n in known if "." in n
                     and pattern.fullmatch(n.rsplit(".", 1)[0])})
    members = {key: value for key, value in settings.names.items() if key in MEMBER_KEYS}
    if not lights and any(key.startswith("light.") for key in members):
        lights = [light]  # a flat interface: every member the first light has is renamed
    gate = settings.specular_gate
    model = spec.model
    if model is not None and "specular_gate" in model.options:
        gate = bool(model.options["specular_gate"])
    return PropertyContext(spec, stage, dict(outputs), names, tuple(lights), bool(gate), members)


def check_needs(prop: Property, ctx: PropertyContext) -> None:
    """A listed property the spec cannot run is a spec error at its line."""
    known = {**ctx.spec.uniforms, **ctx.spec.inputs}
    settings = ctx.spec.properties
    assert settings is not None
    try:
        missing = [n for n in _referenced(prop.needs(ctx), known) if n not in known]
    except KeyError as error:
        raise SpecError(f"property '{prop.name}' needs the {ctx.stage} stage's {error.args[0]}, and "
                        "the lecture's interface has no name for it", path=str(ctx.spec.path),
                        line=settings.check_lines.get(prop.name, settings.line),
                        hint=f"name it: properties: {{names: {{{error.args[0]}: ...}}}}") from None
    if missing:
        raise SpecError(f"property '{prop.name}' needs a value for '{missing[0]}', the spec has none",
                        path=str(ctx.spec.path), line=settings.check_lines.get(prop.name, settings.line),
                        hint="set it under 'uniforms:'/'inputs:', or name yours under "
                             "'properties: {names: {...}}'")


def _referenced(needed: list[str], known: Mapping[str, object]) -> list[str]:
    """The spec names a property needs: an expression ``names:`` gave stands for the names in it."""
    result = []
    for text in needed:
        try:
            result += [text] if text in known else sorted(parse_expression(text, lambda n: n in known).names)
        except ExpressionError:
            result.append(text)
    return result


def _rgb_outputs(ctx: PropertyContext) -> list[str]:
    return [name for name, width in ctx.outputs.items() if width in (3, 4)]


def _finite(array: np.ndarray) -> np.ndarray:
    """Expected values built from shader outputs: a NaN there fails run 0 as non-finite anyway."""
    return np.where(np.isfinite(array), array, 0.0)


def _combine(*terms: tuple[float, np.ndarray]) -> np.ndarray:
    """sum(weight * output); Inf - Inf in a broken shader's outputs is a NaN, not a warning."""
    with np.errstate(invalid="ignore", over="ignore"):
        total = np.zeros_like(np.asarray(terms[0][1], dtype=np.float64))
        for weight, array in terms:
            total = total + weight * np.asarray(array, dtype=np.float64)
    return _finite(total)


def _rows(array: np.ndarray, count: int) -> np.ndarray:
    return np.broadcast_to(array, (count, *np.shape(array)[1:]))


def _count(values: Values) -> int:
    return int(max(a.shape[0] for a in values.values()))


# -- reference, finite --------------------------------------------------------------------------

def _same(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    return [{}]


def _finite_expected(ctx: PropertyContext, runs: list[Values], outputs: list[Values]) -> Values:
    return {name: _finite(outputs[0][name]) for name in ctx.outputs if name in outputs[0]}


# -- light_behind -------------------------------------------------------------------------------

def _eye_space(ctx: PropertyContext, values: Values) -> tuple[np.ndarray, np.ndarray]:
    """Eye-space surface point and normal of each case, as a correct shader computes them."""
    n = _count(values)
    if ctx.stage == "fragment":
        return _rows(values[ctx.name("position")], n)[:, :3], _rows(values[ctx.name("normal")], n)[:, :3]
    vertex = _rows(values[ctx.name("vertex")], n)[:, :3]
    mv = _rows(values[ctx.name("mv_matrix")], n)
    point = np.einsum("nij,nj->ni", mv[:, :3, :3], vertex) + mv[:, :3, 3]
    norm3 = _rows(values[ctx.name("norm_matrix")], n)[:, :3, :3]
    return point, np.einsum("nij,nj->ni", norm3, _rows(values[ctx.name("normal")], n)[:, :3])


def _behind_needs(ctx: PropertyContext) -> list[str]:
    roles = ["position", "normal"] if ctx.stage == "fragment" else ["vertex", "normal", "mv_matrix", "norm_matrix"]
    light = ctx.lights[0] if ctx.lights else "light"
    diffuse = ctx.member(light, "diffuse")
    shared = [m for m in ("ambient", "specular") if ctx.member(light, m) == diffuse]
    if shared:  # turning the diffuse color off would turn those off too: run 1 would not be run 0
        settings = ctx.spec.properties
        assert settings is not None
        raise SpecError(f"property 'light_behind' turns {light}.diffuse off alone, and '{diffuse}' is "
                        f"{light}.{shared[0]} too", path=str(ctx.spec.path),
                        line=settings.check_lines.get("light_behind", settings.line),
                        hint="light_behind needs a uniform that scales the diffuse term only; "
                             "lights_off and diffuse_linear work with a shared light color")
    return [ctx.name(r) for r in roles] + [ctx.member(light, m) for m in ("position", "diffuse")]


def _behind(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    """Reflect each normal across the plane perpendicular to L, so N.L < 0 with |N| kept; run 1
    turns the light's diffuse (and a gated specular) off: the two must agree."""
    n = _count(values)
    light = ctx.lights[0]
    point, normal = _eye_space(ctx, values)
    position = ctx.value(values, light, "position")
    assert position is not None  # check_needs saw it
    direction = _rows(position, n)[:, :3] - point
    if ctx.stage == "fragment" and ctx.names.get("light_dir") in values:
        direction = _rows(values[ctx.name("light_dir")], n)[:, :3]
    unit = direction / np.maximum(np.linalg.norm(direction, axis=1, keepdims=True), 1e-12)
    along = np.sum(normal * unit, axis=1, keepdims=True)
    behind = np.where(along > 0, normal - 2.0 * along * unit, normal)
    if ctx.stage == "vertex":
        norm3 = _rows(values[ctx.name("norm_matrix")], n)[:, :3, :3]
        behind = np.linalg.solve(norm3, behind[:, :, None])[:, :, 0]
    original = _rows(values[ctx.name("normal")], n)
    moved = np.concatenate([behind, original[:, 3:]], axis=1)
    diffuse = ctx.settable(light, "diffuse", "light_behind")
    off = {diffuse: np.zeros((1, *values[diffuse].shape[1:]))}
    specular = ctx.member(light, "specular")
    if ctx.specular_gate and specular in values:
        off[specular] = np.zeros((1, *values[specular].shape[1:]))
    return [{ctx.name("normal"): moved}, {ctx.name("normal"): moved, **off}]


def _run1_expected(ctx: PropertyContext, runs: list[Values], outputs: list[Values]) -> Values:
    return {name: _finite(outputs[1][name]) for name in _rgb_outputs(ctx) if name in outputs[1]}


# -- lights_off ---------------------------------------------------------------------------------

def _off_needs(ctx: PropertyContext) -> list[str]:
    return [ctx.member(ctx.lights[0], "diffuse")] if ctx.lights else ["light.diffuse"]


def _off(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    zeros = {}
    for light in ctx.lights:
        for member in ("ambient", "diffuse", "specular"):
            name = ctx.member(light, member)
            if name in values:
                zeros[ctx.settable(light, member, "lights_off")] = np.zeros((1, *values[name].shape[1:]))
    return [zeros]


def _rgb(values: Values, name: str | None, count: int, array: np.ndarray | None = None) -> np.ndarray:
    if array is None:
        if name is None or name not in values:
            return np.zeros((count, 3))
        array = values[name]
    return _rows(np.atleast_2d(array), count)[:, :3]


def _off_expected(ctx: PropertyContext, runs: list[Values], outputs: list[Values]) -> Values:
    values = runs[0]
    n = _count(values)
    material = ctx.names.get("material", "material")
    ambient = _rgb(values, ctx.names.get("global_ambient"), n) * _rgb(
        values, None, n, ctx.value(values, material, "ambient"))
    rgb = ambient + _rgb(values, None, n, ctx.value(values, material, "emission"))
    result = {}
    for name in _rgb_outputs(ctx):
        if name in outputs[0]:
            actual = outputs[0][name].reshape(n, -1)
            result[name] = np.concatenate([rgb, _finite(actual[:, 3:])], axis=1)  # alpha is not this property's
    return result


# -- diffuse_linear -----------------------------------------------------------------------------

def _linear(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    """Runs at diffuse 2d, d and 0 (d drawn per example): f(2d) = 2 f(d) - f(0) when linear."""
    name = ctx.settable(ctx.lights[0], "diffuse", "diffuse_linear")
    base = values[name][:1].astype(np.float64)
    color = base.copy()
    color[:, :3] = example_u[None, :3]
    zero = base.copy()
    zero[:, :3] = 0.0
    double = base.copy()
    double[:, :3] = 2.0 * color[:, :3]
    return [{name: double}, {name: color}, {name: zero}]


def _linear_expected(ctx: PropertyContext, runs: list[Values], outputs: list[Values]) -> Values:
    return {name: _combine((2.0, outputs[1][name]), (-1.0, outputs[2][name]))
            for name in _rgb_outputs(ctx) if name in outputs[1]}


# -- normal_length ------------------------------------------------------------------------------

def _length(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    """Run 0 scales the normal by s in [0.25, 4]; run 1 feeds it normalized."""
    n = _count(values)
    normal = _rows(values[ctx.name("normal")], n)
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    scale = 0.25 + 3.75 * case_u[:, :1]
    return [{ctx.name("normal"): normal * scale}, {ctx.name("normal"): normal / np.maximum(length, 1e-12)}]


# -- rigid_motion -------------------------------------------------------------------------------

def signed(u: np.ndarray, limit: float) -> np.ndarray:
    """[0, 0.5] -> [0, limit], (0.5, 1] -> (0, -limit]: u = 0 is no motion at all."""
    return np.where(u <= 0.5, 2.0 * u, -2.0 * (u - 0.5)) * limit


def rotation(axis_u: np.ndarray, angle_u: float) -> np.ndarray:
    from shaderlab.reference.transforms import rotate

    axis = _direction3(axis_u.reshape(1, 2))[0]
    return rotate(float(signed(np.asarray(angle_u), 180.0)), axis)[:3, :3]


def _rigid_needs(ctx: PropertyContext) -> list[str]:
    return [ctx.name(r) for r in ("vertex", "normal", "mv_matrix")] + [ctx.member(light, "position")
                                                                        for light in ctx.lights[:1]]


def _rigid(ctx: PropertyContext, values: Values, case_u: np.ndarray, example_u: np.ndarray) -> list[Overrides]:
    """Run 0 moves the object by M (object space) and the eye by a rotation Q, so every eye-space
    point, normal and light turns by Q about the viewer: a correct shader's colors stay."""
    from shaderlab.reference.transforms import inverse_transpose

    n = _count(values)
    turn = rotation(example_u[0:2], example_u[2])
    model = np.eye(4)
    model[:3, :3] = turn
    model[:3, 3] = signed(example_u[3:6], 4.0)
    eye = np.eye(4)
    eye[:3, :3] = rotation(example_u[6:8], example_u[8])
    vertex = _rows(values[ctx.name("vertex")], n)
    normal = _rows(values[ctx.name("normal")], n)
    moved_vertex = vertex.copy()
    moved_vertex[:, :3] = vertex[:, :3] @ turn.T + model[:3, 3]
    moved_normal = normal.copy()
    moved_normal[:, :3] = normal[:, :3] @ turn.T
    mv = eye @ values[ctx.name("mv_matrix")][:1] @ np.linalg.inv(model)
    overrides = {ctx.name("vertex"): moved_vertex, ctx.name("normal"): moved_normal, ctx.name("mv_matrix"): mv}
    norm = ctx.names.get("norm_matrix")
    if norm in ctx.spec.uniforms and ctx.spec.uniforms[norm].constant is not None:
        overrides[norm] = inverse_transpose(mv)  # a constant would not follow the new mv_matrix
    for light in ctx.lights:
        name = ctx.settable(light, "position", "rigid_motion")
        position = values[name][:1].astype(np.float64).copy()
        position[:, :3] = position[:, :3] @ eye[:3, :3].T
        overrides[name] = position
    return [overrides, {}]


def _changed_expected(ctx: PropertyContext, runs: list[Values], outputs: list[Values]) -> Values:
    return {name: _finite(outputs[1][name]) for name in ctx.outputs if name in outputs[1]}


PROPERTIES: dict[str, Property] = {
    prop.name: prop for prop in (
        Property("reference", lambda ctx: [], _same, None),
        Property("finite", lambda ctx: [], _same, _finite_expected),
        Property("light_behind", _behind_needs, _behind, _run1_expected),
        Property("lights_off", _off_needs, _off, _off_expected),
        Property("diffuse_linear", _off_needs, _linear, _linear_expected, example_params=3),
        Property("normal_length", lambda ctx: [ctx.name("normal")], _length, _changed_expected, case_params=1),
        Property("rigid_motion", _rigid_needs, _rigid, _changed_expected, example_params=9),
    )
}
