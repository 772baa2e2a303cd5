"""Every global a shader declares, used or not, as the checker binds them: GL names and types.

Reflection lists only active variables; a spec must still be allowed to set a uniform the
compiler optimized away (reported, not an error), and must be told when it names one the shader
does not declare at all. The declarations are shaderlab.glsl.scan's, read from the source as the
driver gets it (shaderlab.compile.project.gl_source); this module only names them as GL does:
struct members and uniform array elements flattened (``lights[0].position``), array sizes
evaluated (macros, ``const int``s), interface blocks left out (spec values never address them).
Which globals the code uses is glslang's word (shaderlab.glsl.static_use), passed in.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from shaderlab.glsl.preprocess import evaluate
from shaderlab.glsl.scan import Scan, scan
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import GLSLType, Variable, type_from_name

# Only the non-default interpolations are kept: Mesa rejects a link where one side spells out
# "smooth" and the other leaves it implicit.
_INTERPOLATION = ("flat", "noperspective")
# Names one shader's declarations may expand to: GL has no room for more uniforms (4,096 vec4s at
# most), and a hostile ``uniform S s[65536]`` of a struct of arrays must not take the memory.
MAX_FLATTENED = 1 << 16


@dataclass(frozen=True)
class Declarations:
    """Declared globals of one shader, struct members and array elements flattened to GL names."""

    uniforms: dict[str, Variable]
    inputs: dict[str, Variable]
    outputs: dict[str, Variable]
    used: frozenset[str] = frozenset()  # globals the code refers to (static use), by base name

    def used_inputs(self) -> list[str]:
        return [name for name in self.inputs if name in self.used]


def declarations_of(text: str, stage: Stage, used: Iterable[str] = ()) -> Declarations:
    """The Declarations of source ``text`` of ``stage``; ``used``: the globals its code refers to."""
    scanned = scan(text)
    found: dict[str, dict[str, Variable]] = {"uniform": {}, "in": {}, "out": {}}
    budget = [MAX_FLATTENED]
    for declaration in scanned.declarations:
        direction = declaration.direction(stage)
        if declaration.is_block or direction not in found or declaration.name.startswith("gl_"):
            continue
        interpolation = declaration.interpolation if declaration.interpolation in _INTERPOLATION else None
        target = found[direction]
        array_size = declaration.array_size
        if array_size is not None and array_size.partition("][")[0] == "":
            implicit = implicit_size(stage, direction, scanned.defaults)
            array_size = str(implicit) + array_size if implicit is not None else array_size
        for name, glsl_type, size in _flatten(declaration.name, declaration.type_name, array_size, scanned,
                                              budget, expand_arrays=direction == "uniform", depth=0):
            target[name] = Variable(name, glsl_type, size, declaration.location, interpolation)
    return Declarations(found["uniform"], found["in"], found["out"], frozenset(used))


# Built-in constants an array may be sized with, at glslang's default resource limits.
BUILTIN_CONSTANTS = {
    "gl_MaxVertexAttribs": "64", "gl_MaxDrawBuffers": "32", "gl_MaxClipDistances": "8",
    "gl_MaxTextureCoords": "32", "gl_MaxTextureUnits": "32", "gl_MaxLights": "32",
    "gl_MaxClipPlanes": "6", "gl_MaxPatchVertices": "32", "gl_MaxTextureImageUnits": "32",
    "gl_MaxVertexTextureImageUnits": "32", "gl_MaxCombinedTextureImageUnits": "80",
    "gl_MaxVaryingFloats": "64", "gl_MaxVaryingVectors": "8", "gl_MaxVertexUniformVectors": "128",
    "gl_MaxFragmentUniformVectors": "16",
}
# glslang's default gl_MaxPatchVertices: the size of a tessellation stage's unsized input arrays.
MAX_PATCH_VERTICES = 32
_PRIMITIVE_VERTICES = {"points": 1, "lines": 2, "lines_adjacency": 4, "triangles": 3, "triangles_adjacency": 6}


def implicit_size(stage: Stage, direction: str, defaults: Iterable[tuple[str, tuple[str, ...]]]) -> int | None:
    """The size GLSL gives an unsized per-vertex array (``in vec3 normal[];``): a geometry
    shader's input primitive, gl_MaxPatchVertices, a tessellation control shader's
    ``layout(vertices = N) out;``. None where the stage gives none."""
    if stage in (Stage.TESS_CONTROL, Stage.TESS_EVALUATION) and direction == "in":
        return MAX_PATCH_VERTICES
    wanted = {(Stage.GEOMETRY, "in"), (Stage.TESS_CONTROL, "out")}
    if (stage, direction) not in wanted:
        return None
    for storage, words in defaults:
        for word in words:
            if storage != direction or not word.startswith("layout("):
                continue
            parts = word[len("layout("):-1].replace(",", " , ").split()
            if stage is Stage.GEOMETRY:
                found = next((_PRIMITIVE_VERTICES[p] for p in parts if p in _PRIMITIVE_VERTICES), None)
            else:
                at = parts.index("vertices") if "vertices" in parts else -1
                found = int(parts[at + 2]) if 0 <= at < len(parts) - 2 and parts[at + 2].isdigit() else None
            if found is not None:
                return found
    return None


def _flatten(name: str, type_name: str, array_size: str | None, scanned: Scan, budget: list[int], *,
             expand_arrays: bool, depth: int) -> list[tuple[str, GLSLType | None, int]]:
    """GL's names for one variable: each struct member (of each element of an array of structs),
    each element of a uniform array; an input or output array stays one name with its size.
    ``budget``: the names left to make (MAX_FLATTENED for a whole shader)."""
    if budget[0] <= 0:
        return []
    sizes = _sizes(array_size, {**BUILTIN_CONSTANTS, **scanned.constants})
    size = sizes[0] if sizes else 1
    members = scanned.structs.get(type_name)
    if members is not None and len(sizes) <= 1 and depth <= len(scanned.structs):  # arrays of arrays: no GL names
        bases = [f"{name}[{i}]" for i in range(min(size, budget[0]))] if sizes else [name]
        return [flat for base in bases for member in members
                for flat in _flatten(f"{base}.{member.name}", member.type_name, member.array_size, scanned,
                                     budget, expand_arrays=expand_arrays, depth=depth + 1)]
    glsl_type = type_from_name(type_name) if len(sizes) <= 1 else None  # arrays of arrays: no GL type
    if size > 1 and expand_arrays:
        count = min(size, budget[0])
        budget[0] -= count
        return [(f"{name}[{i}]", glsl_type, 1) for i in range(count)]
    budget[0] -= 1
    return [(name, glsl_type, size)]


def _sizes(array_size: str | None, constants: Mapping[str, str]) -> list[int]:
    """``"3"`` -> [3], ``"N+1"`` -> [N + 1], ``"][2"`` (``[][2]``) -> [1, 2]; [] when not an array.
    A size that is no whole number (unsized, or not evaluable) counts as 1."""
    if array_size is None:
        return []
    values = [evaluate(part, constants) if part.strip() else None for part in array_size.split("][")]
    return [value if value is not None and value > 0 else 1 for value in values]
