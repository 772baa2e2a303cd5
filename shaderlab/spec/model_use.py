"""The spec's ``model``: which reference model, its options, how its quantities map onto the
shader's names (``map``) and its outputs onto the shader's (``outputs``)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from shaderlab.errors import close_match_hint
from shaderlab.glsl.stages import Stage
from shaderlab.spec.context import SpecContext, check_keys, plain_mapping
from shaderlab.spec.expressions import ExpressionError, is_plain_name, parse_expression
from shaderlab.spec.lines import LineDict
from shaderlab.spec.model import ModelUse
from shaderlab.spec.values import number_array

MODEL_KEYS = ("name", "options", "map", "outputs")


def parse_models(ctx: SpecContext, raw: LineDict, shaders: dict[Stage, Path]) -> dict[Stage, ModelUse]:
    """``model: phong`` for one stage; ``model: {vertex: ..., fragment: ...}`` for a program."""
    from shaderlab.reference import MODELS

    if "model" not in raw:
        for key in ("options", "map", "outputs"):
            if key in raw:
                raise ctx.error(f"'{key}' needs a 'model'", raw.line_of(key),
                                "expected one of: " + ", ".join(MODELS))
        return {}
    value, line = raw["model"], raw.line_of("model")
    if isinstance(value, LineDict) and set(value) <= {"vertex", "fragment"} and value:
        for key in ("options", "map", "outputs"):
            if key in raw:
                raise ctx.error(f"'{key}' belongs under each stage's model in a program spec",
                                raw.line_of(key), "model: {vertex: {name: ..., options: ...}, fragment: ...}")
        return {Stage(key): _model(ctx, item, value.line_of(key), LineDict(), Stage(key), shaders)
                for key, item in value.items()}
    stage = next(iter(shaders)) if len(shaders) == 1 else None
    if stage is None:
        raise ctx.error("a program spec names a model per stage", line,
                        "model: {vertex: phong_vertex, fragment: phong}")
    return {stage: _model(ctx, value, line, raw, stage, shaders)}


def _model(ctx: SpecContext, value: Any, line: int, top: LineDict, stage: Stage,
           shaders: dict[Stage, Path]) -> ModelUse:
    from shaderlab.reference import MODELS, ModelOptionError, validate_options

    if isinstance(value, str):
        value = LineDict({"name": value})
        value.line, value.key_lines = line, {"name": line}
    if not isinstance(value, LineDict) or "name" not in value:
        raise ctx.error("'model' must be a model name or a mapping with 'name'", line,
                        "expected one of: " + ", ".join(MODELS))
    check_keys(ctx, value, MODEL_KEYS, "'model'")
    for key in ("options", "map", "outputs"):
        if key in top:
            if key in value:
                raise ctx.error(f"'{key}' given twice (top level and under 'model')", top.line_of(key))
            value[key] = top[key]
            value.key_lines[key] = top.line_of(key)
    name = str(value["name"])
    if name not in MODELS:
        raise ctx.error(f"unknown model '{name}'", line, close_match_hint(name, MODELS, always_list=True))
    model = MODELS[name]
    if model.stage != stage.value:
        fitting = [n for n, m in MODELS.items() if m.stage == stage.value]
        raise ctx.error(f"model '{name}' is a {model.stage} model but it is given for the {stage.value} stage",
                        line, "models for this stage: " + ", ".join(fitting))
    options = plain_mapping(ctx, value, "options")
    option_lines = value["options"] if isinstance(value.get("options"), LineDict) else None
    known_options = [o.name for o in model.options]
    for key in options:
        if key not in known_options:
            line_of_key = option_lines.line_of(key) if option_lines is not None else value.line_of("options")
            raise ctx.error(f"unknown option '{key}' for model '{name}'", line_of_key,
                            close_match_hint(key, known_options))
    try:
        options = validate_options(model, options)
    except ModelOptionError as error:
        raise ctx.error(error.message, value.line_of("options"), error.hint) from None
    mapping, map_lines = _model_map(ctx, value, model, options)
    outputs = plain_mapping(ctx, value, "outputs")
    output_names = [o.name for o in model.outputs]
    for key in outputs:
        if key not in output_names:
            raise ctx.error(f"model '{name}' has no output '{key}'", value.line_of("outputs"),
                            close_match_hint(key, output_names))
    return ModelUse(name, line, options, mapping, {k: str(v) for k, v in outputs.items()}, map_lines)


def _model_map(ctx: SpecContext, value: LineDict, model: Any, options: dict[str, Any],
               ) -> tuple[dict[str, str | np.ndarray], dict[str, int]]:
    """``map: {N: Normal}``, ``{N: "normalize(Normal)"}``, ``{shininess: 32}``. An expression's
    names are resolved when the model runs: a program's varyings exist only then."""
    raw = plain_mapping(ctx, value, "map")
    quantities = [q.name for q in model.quantities_for(options)]
    section = value.get("map")
    lines = {key: section.line_of(key) if isinstance(section, LineDict) else value.line_of("map")
             for key in raw}
    mapping: dict[str, str | np.ndarray] = {}
    for key, target in raw.items():
        line = lines[key]
        if key not in quantities:
            raise ctx.error(f"model '{model.name}' has no quantity '{key}'", line,
                            close_match_hint(key, quantities))
        if isinstance(target, str) and not is_plain_name(target):
            try:
                parse_expression(target, lambda name: False)
            except ExpressionError as error:
                raise ctx.error(f"map.{key}: {error.message}", line, error.hint) from None
        mapping[key] = target if isinstance(target, str) else number_array(ctx, f"map.{key}", target, line)
    return mapping, lines


def names_models_read(models: dict[Stage, ModelUse]) -> set[str]:
    """The spec names the reference models read as numbers: each quantity's source, or the
    names its ``map`` entry uses."""
    from shaderlab.reference import MODELS

    names: set[str] = set()
    for use in models.values():
        for quantity in MODELS[use.name].quantities_for(use.options):
            target = use.mapping.get(quantity.name, quantity.source)
            if isinstance(target, str):
                names.add(target)
                if not is_plain_name(target):
                    names |= set(parse_expression(target, lambda name: False).names)
    return names
