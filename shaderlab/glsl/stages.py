"""Shader stages and how a file's stage is found: the extension or the name's stage suffix
(``phong.vert``, ``phong.vs``, ``phong.vert.glsl``, ``phong_vs.glsl``), then
``#pragma shader_stage``."""
from __future__ import annotations

import enum
import re
from pathlib import Path

from shaderlab.errors import UsageError


class Stage(enum.Enum):
    VERTEX = "vertex"
    FRAGMENT = "fragment"
    GEOMETRY = "geometry"
    COMPUTE = "compute"
    TESS_CONTROL = "tesscontrol"
    TESS_EVALUATION = "tesseval"


GLSLANG_STAGE = {
    Stage.VERTEX: "vert",
    Stage.FRAGMENT: "frag",
    Stage.GEOMETRY: "geom",
    Stage.COMPUTE: "comp",
    Stage.TESS_CONTROL: "tesc",
    Stage.TESS_EVALUATION: "tese",
}

EXTENSION_STAGE: dict[str, Stage] = {
    ".vert": Stage.VERTEX,
    ".vs": Stage.VERTEX,
    ".frag": Stage.FRAGMENT,
    ".fs": Stage.FRAGMENT,
    ".geom": Stage.GEOMETRY,
    ".gs": Stage.GEOMETRY,
    ".comp": Stage.COMPUTE,
    ".cs": Stage.COMPUTE,
    ".tesc": Stage.TESS_CONTROL,
    ".tcs": Stage.TESS_CONTROL,
    ".tese": Stage.TESS_EVALUATION,
    ".tes": Stage.TESS_EVALUATION,
}

# How messages name a stage.
STAGE_LABEL = {
    Stage.VERTEX: "vertex", Stage.TESS_CONTROL: "tessellation control",
    Stage.TESS_EVALUATION: "tessellation evaluation", Stage.GEOMETRY: "geometry",
    Stage.FRAGMENT: "fragment", Stage.COMPUTE: "compute",
}

# Extensions whose stage must come from the name's suffix, the file or the command line.
GENERIC_EXTENSIONS = (".glsl",)
SHADER_EXTENSIONS = tuple(EXTENSION_STAGE) + GENERIC_EXTENSIONS
# Taken from a folder walk only when the text says GLSL (a #version line): C# sources share it.
SHARED_EXTENSIONS = (".cs",)

# The stage suffix of a generic file's name: ``phong.vert.glsl``, ``phong.vs.glsl``,
# ``phong_vs.glsl``, ``phong_frag.glsl`` (the conventions of the popular tutorial code bases).
NAME_SUFFIX_STAGE: dict[str, Stage] = {
    **{extension[1:]: stage for extension, stage in EXTENSION_STAGE.items()},
    "vertex": Stage.VERTEX, "fragment": Stage.FRAGMENT, "pixel": Stage.FRAGMENT,
    "ps": Stage.FRAGMENT, "geometry": Stage.GEOMETRY, "geo": Stage.GEOMETRY,
    "compute": Stage.COMPUTE,
}

# Names accepted by --stage and by `#pragma shader_stage(NAME)` (shaderc's spelling).
STAGE_NAMES: dict[str, Stage] = {
    **{stage.value: stage for stage in Stage},
    **{name: stage for stage, name in GLSLANG_STAGE.items()},
    "tess_control": Stage.TESS_CONTROL,
    "tess_evaluation": Stage.TESS_EVALUATION,
}

_PRAGMA = re.compile(r"^[ \t]*#[ \t]*pragma[ \t]+shader_stage[ \t]*\([ \t]*(\w+)[ \t]*\)", re.MULTILINE)


def parse_stage_name(name: str) -> Stage:
    try:
        return STAGE_NAMES[name.lower()]
    except KeyError:
        raise UsageError(
            f"unknown stage '{name}'",
            hint="expected one of: " + ", ".join(stage.value for stage in Stage),
        ) from None


def stage_from_pragma(text: str) -> str | None:
    match = _PRAGMA.search(text)
    return match.group(1) if match else None


def name_parts(name: str) -> tuple[str, Stage | None]:
    """(the program stem, the stage the name gives): ``phong.vert`` and ``phong_vs.glsl`` are
    ("phong", vertex); ``common.glsl`` is ("common", None)."""
    stem, dot, extension = name.rpartition(".")
    if not dot or not stem:
        return name, None
    by_extension = EXTENSION_STAGE.get("." + extension.lower())
    if by_extension is not None:
        return stem, by_extension
    if "." + extension.lower() not in GENERIC_EXTENSIONS:
        return stem, None
    for separator in (".", "_"):
        base, found, suffix = stem.rpartition(separator)
        stage = NAME_SUFFIX_STAGE.get(suffix.lower()) if found and base else None
        if stage is not None:
            return base, stage
    return stem, None


def detect_stage(path: Path, text: str, override: Stage | None = None) -> Stage:
    """The stage of one shader file: the name first (extension or stage suffix), then the
    pragma, then ``override``.

    An explicit ``#pragma shader_stage`` that contradicts the name is an error, not a guess.
    """
    by_extension = name_parts(path.name)[1]
    pragma = stage_from_pragma(text)
    by_pragma = None
    if pragma is not None:
        try:
            by_pragma = parse_stage_name(pragma)
        except UsageError as error:
            raise UsageError(error.message, path=str(path), hint=error.hint) from None
    if by_extension and by_pragma and by_extension is not by_pragma:
        raise UsageError(
            f"extension says {by_extension.value} but #pragma shader_stage says {by_pragma.value}",
            path=str(path),
            hint="make them agree",
        )
    stage = by_extension or by_pragma or override
    if stage is None:
        raise UsageError(
            "cannot tell the shader stage",
            path=str(path),
            hint="use a stage extension (.vert, .frag, ...) or suffix (name_vs.glsl), add "
            "'#pragma shader_stage(vertex)', or pass --stage",
        )
    return stage
