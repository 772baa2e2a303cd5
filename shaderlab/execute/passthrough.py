"""The generated vertex shader that feeds a fragment shader one constant value set per POINT.

It speaks the fragment shader's dialect (read from its #version line): GLSL 1.10/1.20 use
attribute/varying, "300 es" needs an ES vertex shader with precision, 1.30+ core uses in/out.
Every output is a copy of one attribute; POINTS make interpolation irrelevant, but qualifiers
still have to match the fragment side or the link fails.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from shaderlab.execute.errors import ExecutionError
from shaderlab.glsl.scan import Declaration, scan_declarations
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Variable, type_from_name

PIXEL_ATTRIBUTE = "shaderlab_pixel"  # GLSL 1.10/1.20 only: they have no gl_VertexID
GRID_UNIFORM = "shaderlab_grid"  # ivec2(width, rows) of the target; case k lands on pixel k
ATTRIBUTE_PREFIX = "shaderlab_in_"
PATH = "<shaderlab pass-through vertex shader>"

_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?", re.MULTILINE)


@dataclass(frozen=True)
class Dialect:
    number: int  # 110 when the shader has no #version
    profile: str  # "", "core", "es", "compatibility"

    @property
    def legacy(self) -> bool:
        return self.number < 130 and self.profile != "es" or self.number == 100

    @property
    def explicit_locations(self) -> bool:
        return self.number >= 410 or (self.profile == "es" and self.number >= 310)

    def header(self) -> str:
        if self.profile == "es" or self.number == 100:
            suffix = " es" if self.number >= 300 else ""
            return f"#version {self.number}{suffix}\nprecision highp float;\nprecision highp int;\n"
        if self.number == 110 and not self.profile:
            return ""
        return f"#version {self.number}{' ' + self.profile if self.profile else ''}\n"


def dialect_of(text: str) -> Dialect:
    # Comments could hide a #version-looking line, but #version must come first anyway.
    match = _VERSION.search(text)
    if match is None:
        return Dialect(110, "")
    return Dialect(int(match.group(1)), match.group(2) or "")


def input_declarations(text: str) -> dict[str, Declaration]:
    """Each global fragment ``in``/``varying`` as the scanner read it from the source (interface
    blocks aside): the generated outputs must repeat its location and interpolation, or an output
    is matched to a different location and the input silently reads 0."""
    return {d.name: d for d in scan_declarations(text)
            if d.direction(Stage.FRAGMENT) == "in" and not d.is_block and not d.name.startswith("gl_")}


def _array_length(declaration: Declaration) -> int:
    size = declaration.array_size
    return int(size) if size is not None and size.isdigit() else 1


def fragment_inputs(text: str, inputs: Mapping[str, np.ndarray], input_vars: Sequence[Variable],
                    ) -> tuple[Variable, ...]:
    """Every input the generated vertex shader feeds, with the source's location and
    interpolation: the variables given, the source's own inputs the caller left out (so an active
    one without values is an error, not zeros), and float/vecN for given names declared nowhere
    (a link error if that guess is wrong). The parent computes this once and sends it to the GPU
    child with the job, so the child does not read the declarations again."""
    declared = input_declarations(text)
    variables: list[Variable] = []
    for variable in input_vars:
        found = declared.get(variable.name)
        if found is not None:
            variable = replace(variable, location=variable.location if variable.location is not None
                               else found.location, interpolation=variable.interpolation or found.interpolation)
        variables.append(variable)
    known = {variable.name for variable in variables}
    for name, found in declared.items():
        gl_type = type_from_name(found.type_name)
        if name not in known and name not in inputs and gl_type is not None:
            variables.append(Variable(name, gl_type, _array_length(found), found.location, found.interpolation))
            known.add(name)
    for name, values in inputs.items():
        if name not in known:
            width = 1 if np.ndim(values) == 1 else int(np.shape(values)[1])
            gl_type = type_from_name("float" if width == 1 else f"vec{width}")
            if gl_type is None:
                raise ExecutionError(f"input '{name}' has {width} components and no declared type")
            variables.append(Variable(name, gl_type))
    return tuple(variables)


def _qualifier(variable: Variable, dialect: Dialect) -> str:
    if dialect.legacy:
        return ""
    interpolation = variable.interpolation
    if interpolation is None and variable.type is not None and variable.type.scalar in ("int", "uint"):
        interpolation = "flat"  # integer fragment inputs must be flat, so the fragment side says so
    location = f"layout(location = {variable.location}) " if (
        variable.location is not None and dialect.explicit_locations) else ""
    return location + (f"{interpolation} " if interpolation else "")


def attribute_names(variable: Variable) -> list[str]:
    """One attribute per array element: vertex attributes cannot be arrays in every dialect."""
    base = ATTRIBUTE_PREFIX + variable.name
    return [base] if variable.array_size == 1 else [f"{base}_{i}" for i in range(variable.array_size)]


def passthrough_vertex_shader(fragment_text: str, inputs: Sequence[Variable]) -> str:
    """``inputs``: fragment_inputs' variables, in their order."""
    dialect = dialect_of(fragment_text)
    attribute = "attribute" if dialect.legacy else "in"
    varying = "varying" if dialect.legacy else "out"
    if dialect.legacy:
        lines = [dialect.header() + f"{attribute} vec2 {PIXEL_ATTRIBUTE};"]
        body = [f"    gl_Position = vec4({PIXEL_ATTRIBUTE}, 0.0, 1.0);"]
    else:  # the position from the vertex index: no buffer to fill and upload per case
        lines = [dialect.header() + f"uniform ivec2 {GRID_UNIFORM};"]
        body = [f"    ivec2 pixel = ivec2(gl_VertexID % {GRID_UNIFORM}.x, gl_VertexID / {GRID_UNIFORM}.x);",
                f"    gl_Position = vec4((2.0 * vec2(pixel) + 1.0) / vec2({GRID_UNIFORM}) - 1.0, 0.0, 1.0);"]
    for variable in inputs:
        if variable.type is None or "." in variable.name:
            raise ExecutionError(f"fragment input '{variable.name}' cannot be fed by shaderlab "
                                 "(unknown type or an interface block member)")
        names = attribute_names(variable)
        array = f"[{variable.array_size}]" if variable.array_size > 1 else ""
        lines.extend(f"{attribute} {variable.type.name} {name};" for name in names)
        lines.append(f"{_qualifier(variable, dialect)}{varying} {variable.type.name} {variable.name}{array};")
        if array:
            body.extend(f"    {variable.name}[{i}] = {name};" for i, name in enumerate(names))
        else:
            body.append(f"    {variable.name} = {names[0]};")
    return "\n".join([*lines, "void main() {", *body, "}", ""])
