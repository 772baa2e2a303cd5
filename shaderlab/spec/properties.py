"""A spec's ``properties:`` section -> PropertySettings, every mistake a SpecError at its line.

Two spellings, both short::

    properties: [reference, finite, light_behind]
    properties: {examples: 100, batch: 256, check: [reference, finite], specular_gate: true}
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from shaderlab.errors import SpecError, close_match_hint
from shaderlab.glsl.stages import Stage
from shaderlab.spec.expressions import is_plain_name
from shaderlab.spec.lines import LineDict, LineList
from shaderlab.spec.model import ModelUse, PropertySettings
from shaderlab.spec.property_catalog import CATALOG, MEMBER_KEYS, ROLES

DEFAULT_EXAMPLES = 100
DEFAULT_BATCH = 256
MAX_BATCH = 4096  # one example is one GPU call; more cases than this only slow shrinking down
KEYS = ("check", "examples", "batch", "specular_gate", "names")

ErrorAt = Callable[[str, "int | None", "str | None"], SpecError]


def parse_properties(raw: Any, line: int, error: ErrorAt, shaders: Mapping[Stage, Path],
                     has_model: bool) -> PropertySettings:
    if isinstance(raw, LineList):
        section = LineDict({"check": raw})
        section.line, section.key_lines = line, {"check": line}
        raw = section
    if not isinstance(raw, LineDict):
        raise error("'properties' must be a list of property names or a mapping", line,
                    "properties: {examples: 100, check: [reference, finite]}")
    for key in raw:
        if key not in KEYS:
            raise error(f"unknown key '{key}' in 'properties'", raw.line_of(key), close_match_hint(key, list(KEYS)))
    if len(shaders) != 1:
        raise error("'properties' is for single-stage specs", line,
                    "check each stage with its own spec to run properties on it")
    stage = next(iter(shaders))
    checks, lines = _checks(raw, error, stage, has_model)
    return PropertySettings(
        line=line, checks=checks, check_lines=lines,
        examples=_whole(raw, "examples", DEFAULT_EXAMPLES, 1, None, error),
        batch=_whole(raw, "batch", DEFAULT_BATCH, 1, MAX_BATCH, error),
        specular_gate=_gate(raw, error),
        names=_names(raw, error),
    )


def _checks(raw: LineDict, error: ErrorAt, stage: Stage, has_model: bool) -> tuple[tuple[str, ...], dict[str, int]]:
    value = raw.get("check")
    line = raw.line_of("check")
    if value is None:
        raise error("'properties' names no property to check", raw.line,
                    "check: [" + ", ".join(CATALOG) + "]")
    if not isinstance(value, LineList) or not all(isinstance(v, str) for v in value):
        raise error("'check' must be a list of property names", line, "check: [reference, finite]")
    names: list[str] = []
    lines: dict[str, int] = {}
    for index, name in enumerate(value):
        where = value.line_of(index)
        if name not in CATALOG:
            raise error(f"unknown property '{name}'", where, close_match_hint(name, list(CATALOG)))
        entry = CATALOG[name]
        if entry.stages and stage.value not in entry.stages:
            raise error(f"property '{name}' applies to the {' and '.join(entry.stages)} stage, "
                        f"this spec checks the {stage.value} stage", where,
                        "properties for this stage: " + ", ".join(
                            n for n, e in CATALOG.items()
                            if (not e.stages or stage.value in e.stages) and (has_model or not e.needs_model)))
        if entry.needs_model and not has_model:
            raise error(f"property '{name}' compares with the reference model and the spec has no 'model'",
                        where, "add 'model: ...' or use the model-free properties: " + ", ".join(
                            n for n, e in CATALOG.items() if not e.needs_model))
        if name in lines:
            raise error(f"property '{name}' listed twice", where, None)
        names.append(name)
        lines[name] = where
    return tuple(names), lines


def _whole(raw: LineDict, key: str, default: int, minimum: int, maximum: int | None, error: ErrorAt) -> int:
    value = raw.get(key, default)
    ok = isinstance(value, int) and not isinstance(value, bool) and value >= minimum
    if not ok or (maximum is not None and value > maximum):
        bound = f" and <= {maximum}" if maximum is not None else ""
        raise error(f"properties.{key} must be a whole number >= {minimum}{bound}", raw.line_of(key), None)
    return int(value)


def _gate(raw: LineDict, error: ErrorAt) -> bool | None:
    value = raw.get("specular_gate")
    if value is not None and not isinstance(value, bool):
        raise error("properties.specular_gate must be true or false", raw.line_of("specular_gate"),
                    "true when the shader zeroes the specular term where N.L < 0")
    return value


def _names(raw: LineDict, error: ErrorAt) -> dict[str, str]:
    value = raw.get("names")
    if value is None:
        return {}
    if not isinstance(value, LineDict):
        raise error("properties.names must map roles to the spec's names", raw.line_of("names"),
                    "names: {normal: varyingNormal, position: varyingVertPos}")
    for role, name in value.items():
        if role not in ROLES and role not in MEMBER_KEYS:
            raise error(f"unknown role '{role}' in properties.names", value.line_of(role),
                        close_match_hint(role, [*ROLES, *MEMBER_KEYS]))
        if not isinstance(name, str) or not name.strip():
            what = "a name or an expression" if role in MEMBER_KEYS else "a name"
            raise error(f"properties.names.{role} must be {what}", value.line_of(role),
                        "names: {light.position: lightPos, light.diffuse: lightColor}" if role in MEMBER_KEYS
                        else None)
    return {str(k): str(v) for k, v in value.items()}


def names_from_map(model: ModelUse | None) -> dict[str, str]:
    """Roles the model's ``map:`` already names: a role is a model quantity of the same name
    (``vertex: inPosition``), and a struct is the prefix its members are mapped under
    (``light.diffuse: uLamp.diffuse`` makes ``uLamp`` the light), so a spec names its
    interface once for the reference and the properties."""
    if model is None:
        return {}
    plain = {key: target for key, target in model.mapping.items()
             if isinstance(target, str) and is_plain_name(target)}
    names = {role: plain[role] for role in ROLES if role in plain}
    for struct in ("light", "material"):
        prefixes = {target.rsplit(".", 1)[0] for key, target in plain.items()
                    if key.startswith(struct + ".") and target.endswith("." + key.split(".", 1)[1])}
        if len(prefixes) == 1:
            names[struct] = prefixes.pop()
    return names
