"""An oracle for shaderlab.glsl.declarations: the same Declarations read from glslang's typed AST
(``glslangValidator -i``), whose "Linker Objects" list has every global with its type as the
compiler resolved it (``'light' ( uniform structure{ global 4-component vector of float ambient,
...})``, array sizes from macros and constants already evaluated). The package reads
declarations from the source only; the tests (test_declarations.py) and
benchmarks/bench_declarations.py compare the two on every shader they have.
"""
from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from shaderlab.compile import Compiler, ast_texts
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.static_use import static_use
from shaderlab.glsl.types import GLSLType, Variable, type_from_name


def compiled_asts(compiler: Compiler, files: Sequence[tuple[Stage, Path]]) -> list[str | None]:
    """Each file's AST text, None where glslang does not compile it alone; a batch glslang cannot
    finish (a macro bomb runs out of memory) is retried file by file."""
    try:
        texts = ast_texts(compiler, files)
    except ShaderlabError:
        if len(files) == 1:
            return [None]
        return [text for single in files for text in compiled_asts(compiler, [single])]
    found = [texts.get(path) for _, path in files]
    return [t if t is not None and "ERROR:" not in t and "Linker Objects" in t else None for t in found]


def differences(source: Declarations, glslang: Declarations) -> list[str]:
    """Each variable whose name, type, size, location, interpolation or order differs (static use
    is glslang's on both sides)."""
    found: list[str] = []
    for kind in ("uniforms", "inputs", "outputs"):
        mine, theirs = getattr(source, kind), getattr(glslang, kind)
        if mine == theirs and list(mine) == list(theirs):
            continue
        for name in [*theirs, *(n for n in mine if n not in theirs)]:
            if mine.get(name) != theirs.get(name):
                found.append(f"{kind} {name}: source {mine.get(name)} glslang {theirs.get(name)}")
        if not found:
            found.append(f"{kind} order: source {list(mine)} glslang {list(theirs)}")
    return found

_OBJECT = re.compile(r"^0:\?\s+'(?P<name>[^']+)'\s+\((?P<decl>.*)\)\s*$")
_QUALIFIERS = frozenset({
    "smooth", "flat", "noperspective", "centroid", "sample", "patch", "in", "out", "uniform",
    "buffer", "global", "const", "temp", "highp", "mediump", "lowp", "invariant", "precise",
    "coherent", "volatile", "restrict", "readonly", "writeonly", "shared",
})
# glslang prints "smooth" for the default too, and Mesa rejects a link where one side spells out an
# interpolation the other leaves implicit: only the non-default qualifiers are kept.
_INTERPOLATION = ("flat", "noperspective")
_SCALARS = {"float": "float", "int": "int", "uint": "uint", "bool": "bool", "double": "double"}
_VECTOR_PREFIX = {"float": "vec", "int": "ivec", "uint": "uvec", "bool": "bvec", "double": "dvec"}


def linker_objects(ast_text: str) -> Declarations:
    """The Declarations glslang's "Linker Objects" list gives (static use: from shaderlab.glsl.static_use)."""
    uniforms: dict[str, Variable] = {}
    inputs: dict[str, Variable] = {}
    outputs: dict[str, Variable] = {}
    in_objects = False
    for line in ast_text.splitlines():
        stripped = line.strip()
        if stripped.endswith("Linker Objects"):
            in_objects = True
            continue
        if not in_objects:
            continue
        match = _OBJECT.match(stripped) if in_objects else None
        if match is None or match["name"].startswith(("gl_", "anon@")):
            continue
        words, location, rest = _qualifiers(match["decl"])
        storage = next((w for w in ("uniform", "in", "out") if w in words), None)
        if storage is None or _array(rest)[1].startswith("block{"):  # an interface block, or an array of them
            continue
        interpolation = next((w for w in _INTERPOLATION if w in words), None)
        target = {"uniform": uniforms, "in": inputs, "out": outputs}[storage]
        for name, glsl_type, size in _flatten(match["name"], rest, expand_arrays=storage == "uniform"):
            target[name] = Variable(name, glsl_type, size, location, interpolation)
    return Declarations(uniforms, inputs, outputs, static_use(ast_text))


def _qualifiers(decl: str) -> tuple[set[str], int | None, str]:
    """Leading qualifier words, the layout location, and the remaining type text."""
    text = decl.strip()
    location = None
    words: set[str] = set()
    while True:
        if text.startswith("layout("):
            end = text.index(")")
            found = re.search(r"location=(\d+)", text[:end])
            location = int(found.group(1)) if found else location
            text = text[end + 1:].strip()
            continue
        word, _, remainder = text.partition(" ")
        if word in _QUALIFIERS:
            words.add(word)
            text = remainder.strip()
            continue
        return words, location, text


def _flatten(name: str, type_text: str, *, expand_arrays: bool) -> list[tuple[str, GLSLType | None, int]]:
    size, element = _array(type_text)
    if element.startswith("structure{"):
        members = _members(element[len("structure{"):-1])
        names = [f"{name}[{i}]" for i in range(size)] if size > 1 or type_text != element else [name]
        return [flat for base in names for member_name, member_type in members
                for flat in _flatten(f"{base}.{member_name}", member_type, expand_arrays=expand_arrays)]
    glsl_type = parse_type(element)
    if size > 1 and expand_arrays:
        return [(f"{name}[{i}]", glsl_type, 1) for i in range(size)]
    return [(name, glsl_type, size)]


def _array(type_text: str) -> tuple[int, str]:
    match = re.match(r"(?:unsized )?(\d+)-element array of (.*)$", type_text)
    return (int(match.group(1)), match.group(2)) if match else (1, type_text)


def _members(body: str) -> list[tuple[str, str]]:
    """Split ``global vec... a,  global ... b`` at top-level commas; each member ends in its name."""
    members, depth, current = [], 0, ""
    for char in body + ",":
        if char == "," and depth == 0:
            if current.strip():
                members.append(current.strip())
            current = ""
            continue
        depth += {"{": 1, "}": -1}.get(char, 0)
        current += char
    result = []
    for member in members:
        type_text, _, member_name = member.rpartition(" ")
        _, _, rest = _qualifiers(type_text)
        result.append((member_name, rest))
    return result


def parse_type(text: str) -> GLSLType | None:
    """glslang's type words -> GLSLType: '3-component vector of float' -> vec3, '4X3 matrix' -> mat4x3."""
    text = _qualifiers(text)[2]  # an array's element keeps its precision: "2-element array of lowp float"
    vector = re.fullmatch(r"(\d)-component vector of (\w+)", text)
    if vector:
        return type_from_name(f"{_VECTOR_PREFIX.get(vector.group(2), 'vec')}{vector.group(1)}")
    matrix = re.fullmatch(r"(\d)X(\d) matrix of float", text)
    if matrix:
        cols, rows = matrix.groups()
        return type_from_name(f"mat{cols}" if cols == rows else f"mat{cols}x{rows}")
    if text in _SCALARS:
        return type_from_name(_SCALARS[text])
    return type_from_name(text)
