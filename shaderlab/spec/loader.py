"""YAML spec -> Spec. Every mistake is a SpecError with the spec's path, the line and a hint."""
from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from shaderlab.errors import close_match_hint
from shaderlab.glsl.stages import Stage
from shaderlab.spec.context import (
    SpecContext,
    check_keys,
    mapping_section,
    plain_mapping,
    string_list,
    whole_number,
)
from shaderlab.spec.document import load_document
from shaderlab.spec.interface import parse_compare, parse_interpolation
from shaderlab.spec.lines import LineDict, LineList
from shaderlab.spec.model import (
    DEFAULT_PROBES,
    DEFAULT_SAMPLES,
    DEFAULT_SEED,
    DEFAULT_SIZE,
    Mesh,
    Spec,
    Tolerance,
)
from shaderlab.spec.model_use import names_models_read, parse_models
from shaderlab.spec.textures import parse_texture
from shaderlab.spec.values import (
    case_value_names,
    check_booleans,
    flatten_section,
    parse_cases,
    parse_values,
)

if TYPE_CHECKING:
    from shaderlab.compile.cache import Store

TOP_KEYS = ("name", "description", "vertex", "fragment", "model", "options", "map", "outputs",
            "uniforms", "inputs", "cases", "samples", "seed", "tolerance", "ignore", "textures",
            "properties", "mesh", "attributes", "size", "probes", "interpolation", "compare")
PROGRAM_KEYS = ("mesh", "attributes", "size", "probes", "interpolation")
MESH_KINDS: dict[str, tuple[str, ...]] = {
    "sphere": ("u_steps", "v_steps"),
    "torus": ("major_radius", "minor_radius", "u_steps", "v_steps"),
    "height_field": ("n", "time"),
    "triangles": ("positions", "normals", "texcoords", "indices"),
}
TOLERANCE_KEYS = ("atol", "rtol")


def top_level_keys(text: str) -> set[str]:
    """The keys at a YAML document's top level, read without parsing it (cheap for a folder scan).

    A key indented with a tab counts: YAML refuses tabs in indentation, so ``\tfragment: ...`` is
    a broken spec to report (its YAML error and line), not other YAML to skip."""
    keys = set()
    for line in text.splitlines():
        key = line.lstrip("\t") if line[:1] == "\t" else line
        if key[:1].isalpha() and ":" in key:
            keys.add(key.split(":", 1)[0].strip())
    return keys


def looks_like_spec(text: str) -> bool:
    """A spec names a shader or uses spec keys; a rubric (``parts:``) or other YAML does not."""
    keys = top_level_keys(text)
    if keys & {"vertex", "fragment"}:
        return True
    return "parts" not in keys and bool(keys & set(TOP_KEYS) - {"name", "description"})


def load_spec(path: Path | str, cache: Store | None = None) -> Spec:
    """``cache``: a store that may hold the spec's parse (shaderlab.spec.document); the Spec and
    every error are the same either way."""
    path = Path(path)
    ctx = SpecContext(path)
    raw = load_document(path, cache)
    if not isinstance(raw, LineDict):
        raise ctx.error("a spec must be a YAML mapping (key: value lines)", 1,
                        "start with 'fragment: path/to/shader.frag' or 'vertex: ...'")
    check_keys(ctx, raw, TOP_KEYS, "the spec")
    shaders, shader_lines = _shaders(ctx, raw)
    uniform_raw = flatten_section(ctx, raw, "uniforms")
    input_raw = mapping_section(ctx, raw, "inputs")
    cases_raw = raw.get("cases", LineList())
    known = set(uniform_raw) | set(input_raw)
    case_names = case_value_names(ctx, cases_raw)
    known |= case_names
    uniforms = parse_values(ctx, uniform_raw, known, allow_domains=False)
    inputs = parse_values(ctx, {k: (v, input_raw.line_of(k)) for k, v in input_raw.items()}, known,
                     allow_domains=True)
    cases = parse_cases(ctx, cases_raw, known, inputs)
    program = len(shaders) == 2
    _check_program_keys(ctx, raw, program)
    models = parse_models(ctx, raw, shaders)
    check_booleans(ctx, [*uniforms.values(), *(v for case in cases for v in case.values.values())],
                   names_models_read(models) | set(inputs))
    return Spec(
        path=path,
        name=str(raw.get("name", path.stem)),
        description=str(raw.get("description", "")),
        shaders=shaders,
        shader_lines=shader_lines,
        models=models,
        uniforms=uniforms,
        inputs=inputs,
        cases=cases,
        samples=whole_number(ctx, raw, "samples", DEFAULT_SAMPLES, minimum=0),
        seed=whole_number(ctx, raw, "seed", DEFAULT_SEED, minimum=0),
        tolerances=_tolerances(ctx, raw),
        ignore=frozenset(string_list(ctx, raw, "ignore")),
        textures=_textures(ctx, raw),
        line_of=dict(raw.key_lines),
        mesh=_mesh(ctx, raw) if program else None,
        attributes={str(k): str(v) for k, v in plain_mapping(ctx, raw, "attributes").items()},
        size=_size(ctx, raw),
        probes=whole_number(ctx, raw, "probes", DEFAULT_PROBES, minimum=1),
        properties=_properties(ctx, raw, shaders),
        interpolation=parse_interpolation(ctx, raw, models),
        compare=parse_compare(ctx, raw, models, cases),
    )


def _properties(ctx: SpecContext, raw: LineDict, shaders: dict[Stage, Path]) -> Any:
    if "properties" not in raw:
        return None
    from shaderlab.spec.properties import parse_properties

    return parse_properties(raw["properties"], raw.line_of("properties"), ctx.error, shaders,
                            "model" in raw)


def _check_program_keys(ctx: SpecContext, raw: LineDict, program: bool) -> None:
    if program:
        if "mesh" not in raw:
            raise ctx.error("a spec with a vertex and a fragment shader draws a mesh: 'mesh' is missing",
                            raw.line, "mesh: {sphere: {u_steps: 24, v_steps: 48}}")
        for key in ("inputs", "cases"):
            if key in raw:
                raise ctx.error(f"'{key}' is for single-stage specs; a program's inputs come from the mesh",
                                raw.line_of(key), "check one stage with its own spec to give it cases")
        return
    for key in PROGRAM_KEYS:
        if key in raw:
            raise ctx.error(f"'{key}' is only for specs with both a vertex and a fragment shader",
                            raw.line_of(key))


def _mesh(ctx: SpecContext, raw: LineDict) -> Mesh:
    value, line = raw["mesh"], raw.line_of("mesh")
    if not isinstance(value, LineDict):
        raise ctx.error("'mesh' must be a mapping such as {sphere: {u_steps: 24, v_steps: 48}}", line)
    flat = value.get("flat", False)
    if not isinstance(flat, bool):
        raise ctx.error("mesh 'flat' must be true or false", value.line_of("flat"))
    kinds = [k for k in value if k != "flat"]
    if len(kinds) != 1 or kinds[0] not in MESH_KINDS:
        word = kinds[0] if kinds else ""
        raise ctx.error(f"unknown mesh '{word}'" if word else "the mesh names no shape", line,
                        close_match_hint(word, MESH_KINDS) if word else "expected one of: " + ", ".join(MESH_KINDS))
    kind = kinds[0]
    params = value[kind] if value[kind] is not None else LineDict()
    if not isinstance(params, LineDict):
        raise ctx.error(f"mesh '{kind}' takes a mapping of parameters", value.line_of(kind))
    check_keys(ctx, params, MESH_KINDS[kind], f"mesh '{kind}'")
    if kind == "triangles":
        for key in ("positions", "indices"):
            if key not in params:
                raise ctx.error(f"mesh 'triangles' needs '{key}'", value.line_of(kind))
    return Mesh(kind, dict(params), flat, line)


def _size(ctx: SpecContext, raw: LineDict) -> tuple[int, int]:
    value = raw.get("size", list(DEFAULT_SIZE))
    ok = isinstance(value, list) and len(value) == 2 and all(
        isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= 4096 for v in value)
    if not ok:
        raise ctx.error("'size' must be [width, height] in pixels (1 to 4096)", raw.line_of("size"))
    return int(value[0]), int(value[1])


def _shaders(ctx: SpecContext, raw: LineDict) -> tuple[dict[Stage, Path], dict[Stage, int]]:
    shaders: dict[Stage, Path] = {}
    lines: dict[Stage, int] = {}
    for stage in (Stage.VERTEX, Stage.FRAGMENT):
        key = stage.value
        if key not in raw:
            continue
        value = raw[key]
        if not isinstance(value, str) or not value.strip():
            raise ctx.error(f"'{key}' must be a path to a shader file", raw.line_of(key),
                            f"{key}: ../shaders/phong.{'vert' if stage is Stage.VERTEX else 'frag'}")
        shaders[stage] = (ctx.path.parent / value).resolve()
        lines[stage] = raw.line_of(key)
    if not shaders:
        raise ctx.error("the spec names no shader", raw.line,
                        "add 'vertex: path.vert' and/or 'fragment: path.frag' (relative to the spec)")
    return shaders, lines


def _tolerances(ctx: SpecContext, raw: LineDict) -> dict[str, Tolerance]:
    value = raw.get("tolerance")
    if value is None:
        return {}
    line = raw.line_of("tolerance")
    if not isinstance(value, LineDict):
        raise ctx.error("'tolerance' must be a mapping", line, "tolerance: {atol: 1e-4, rtol: 1e-3}")
    if set(value) <= set(TOLERANCE_KEYS):
        return {"*": _tolerance(ctx, value, "tolerance")}
    result = {}
    for output, item in value.items():
        if not isinstance(item, LineDict):
            raise ctx.error(f"tolerance for '{output}' must be a mapping with atol and/or rtol",
                            value.line_of(output))
        result[output] = _tolerance(ctx, item, f"tolerance.{output}")
    return result


def _tolerance(ctx: SpecContext, raw: LineDict, what: str) -> Tolerance:
    check_keys(ctx, raw, TOLERANCE_KEYS, f"'{what}'")
    numbers = {}
    for key in TOLERANCE_KEYS:
        item = raw.get(key)
        if item is not None and (not isinstance(item, (int, float)) or isinstance(item, bool)
                                 or not math.isfinite(item) or item < 0):
            raise ctx.error(f"{what}.{key} must be a finite number >= 0", raw.line_of(key),
                            "e.g. tolerance: {atol: 1e-4, rtol: 1e-3}")
        numbers[key] = None if item is None else float(item)
    return Tolerance(numbers["atol"], numbers["rtol"])


def _textures(ctx: SpecContext, raw: LineDict) -> dict[str, np.ndarray]:
    section = mapping_section(ctx, raw, "textures")
    result = {}
    for name, value in section.items():
        try:
            result[name] = parse_texture(value)
        except ValueError as error:
            raise ctx.error(f"texture '{name}': {error}", section.line_of(name),
                            "use {color: [r, g, b, a]}, {checker: {size: [w, h], colors: [c0, c1]}} "
                            "or {pixels: [[row0...], ...]}") from None
    return result
