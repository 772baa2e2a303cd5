"""The spec's say over the shader interface: how a program's varyings reach the pixels
(``interpolation:``) and how each output is compared (``compare:``)."""
from __future__ import annotations

from shaderlab.errors import close_match_hint
from shaderlab.glsl.stages import Stage
from shaderlab.reference.contract import INTERPOLATIONS
from shaderlab.spec.context import SpecContext
from shaderlab.spec.lines import LineDict
from shaderlab.spec.model import Case, ModelUse

# direction: both vectors normalized first (a student may normalize a varying the model leaves
# raw); position and color: component by component (color is the default).
COMPARE_KINDS = ("direction", "position", "color")


def model_targets(use: ModelUse) -> dict[str, str]:
    """Shader output name -> the model output it carries, for one stage's model."""
    from shaderlab.reference import MODELS

    return {use.outputs.get(o.name, o.target): o.name for o in MODELS[use.name].outputs}


def _section(ctx: SpecContext, raw: LineDict, key: str, example: str) -> LineDict | None:
    value = raw.get(key)
    if value is None:
        return None
    if not isinstance(value, LineDict):
        raise ctx.error(f"'{key}' must be a mapping", raw.line_of(key), f"{key}: {example}")
    return value


def _choice(ctx: SpecContext, section: LineDict, key: str, what: str, names: list[str],
            choices: tuple[str, ...]) -> str:
    line = section.line_of(key)
    if key not in names:
        hint = close_match_hint(key, names, always_list=True) if names else None
        raise ctx.error(f"{what}: unknown output '{key}'", line, hint)
    value = section[key]
    if not isinstance(value, str) or value not in choices:
        word = value if isinstance(value, str) else repr(value)
        raise ctx.error(f"{what}.{key}: unknown kind '{word}'", line,
                        close_match_hint(word, choices, always_list=True))
    return value


def parse_interpolation(ctx: SpecContext, raw: LineDict, models: dict[Stage, ModelUse]) -> dict[str, str]:
    """``interpolation: {fN: flat}``: varyings of the vertex model, each smooth, flat or noperspective."""
    section = _section(ctx, raw, "interpolation", "{varyingColor: flat}")
    if section is None:
        return {}
    vertex = models.get(Stage.VERTEX)
    names = [n for n in model_targets(vertex) if n != "gl_Position"] if vertex is not None else []
    return {str(key): _choice(ctx, section, str(key), "interpolation", names, INTERPOLATIONS)
            for key in section}


def parse_compare(ctx: SpecContext, raw: LineDict, models: dict[Stage, ModelUse],
                  cases: tuple[Case, ...]) -> dict[str, str]:
    """``compare: {Normal: direction}``: how each compared output is compared."""
    section = _section(ctx, raw, "compare", "{Normal: direction}")
    if section is None:
        return {}
    names: list[str] = []
    program = len(models) == 2
    for stage, use in models.items():
        targets = list(model_targets(use))
        names += [n for n in targets if n == "gl_Position"] if program and stage is Stage.VERTEX else targets
    names += [name for case in cases for name in case.expected if name not in names]
    return {str(key): _choice(ctx, section, str(key), "compare", names, COMPARE_KINDS) for key in section}
