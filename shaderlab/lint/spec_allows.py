"""Plain lint: glslang 13.1.1 errors that the code alone shows wrong, reported as warnings.

Without ``--driver`` glslang is lint's only compiler, and it rejects a few things the GLSL
specification allows. An error becomes a warning here only when the file itself proves it wrong:
its stage, its ``#version`` and glslang's first error say which case it is, and glslang, given
the same file with that one gap filled, compiles all of it. glslang stops at its first error
(or reports what follows from it), so the second compile is what shows that nothing else in the
file is wrong. The cases:

- ``'texture2DLod' : required extension not requested: GL_ARB_shader_texture_lod`` in a vertex
  shader of GLSL 1.10 or 1.20: section 8.7 of both gives the ``Lod`` lookups to the vertex
  shader without an extension (the extension brings them to the fragment shader). The second
  compile enables the extension; a file that names what only the extension adds (the
  ``...GradARB`` lookups) is left alone.
- ``cannot nest a structure definition inside a structure`` in GLSL 1.10: section 4.1.8 allows
  embedded structure definitions, their names scoped at the level of the outer structure (1.20
  removed them). The second compile moves each embedded definition in front of its outer one.
- ``'inverse' : no matching overloaded function found`` in GLSL 1.40: section 8.5 of 1.40 adds
  ``inverse`` of ``mat2``, ``mat3`` and ``mat4``; glslang declares it from 1.50. The second
  compile declares those three overloads, so an argument of another type still fails.

With ``--driver`` none of this runs: the driver's verdict decides (shaderlab.lint.limits).
"""
from __future__ import annotations

import re
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import NamedTuple

from shaderlab.compile import Compiler, check_shaders
from shaderlab.compile.options import speaks_es
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.scan import Token
from shaderlab.glsl.stages import Stage
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.rules.portability import version_directive

# GLSL 1.10 and 1.20 section 8.7: the vertex shader's Lod lookups.
VERTEX_LOD = frozenset({
    "texture1DLod", "texture1DProjLod", "texture2DLod", "texture2DProjLod", "texture3DLod",
    "texture3DProjLod", "textureCubeLod", "shadow1DLod", "shadow2DLod", "shadow1DProjLod",
    "shadow2DProjLod",
})
_LOD_ERROR = re.compile(r"^'(\w+)' ?: required extension not requested: GL_ARB_shader_texture_lod$")
_ONLY_THE_EXTENSION = re.compile(r"\w+GradARB\b")  # what GL_ARB_shader_texture_lod adds to GLSL
_NESTED_ERROR = re.compile(r"cannot nest a structure definition inside a structure")
_INVERSE_ERROR = re.compile(r"^'inverse' ?: no matching overloaded function found")
_INVERSES = "".join(f"mat{n} inverse(mat{n} m) {{ return m; }} " for n in (2, 3, 4))
_VERSION_LINE = re.compile(r"^[ \t]*#[ \t]*version\b[^\n]*\n?", re.MULTILINE)
SUFFIX = "glslang 13.1.1 rejects this valid GLSL"
MOST_EMBEDDED = 64  # embedded definitions moved out of one file


class Correction(NamedTuple):
    reason: str  # what the specification says, for the warning
    source: str  # the file with glslang's gap filled, for the second compile


def correct(compiler: Compiler, file: ShaderFile, found: Sequence[Diagnostic],
            options: Sequence[str] = ()) -> list[Diagnostic]:
    """``found``, glslang's findings for ``file`` compiled alone, with an error of the cases above
    a warning and glslang's other errors dropped when the second compile has no error: the file
    with only that gap filled compiles, so they were that error's consequences."""
    errors = [d for d in found if d.severity is Severity.ERROR]
    for error in errors:
        correction = correction_for(file, error.message.strip())
        if correction is not None:
            break
    else:
        return list(found)
    if not _compiles(compiler, file, correction.source, options):
        return list(found)
    return [d._replace(severity=Severity.WARNING, message=f"{d.message.strip()}: {correction.reason}; {SUFFIX}")
            if d is error else d for d in found if d.severity is not Severity.ERROR or d is error]


def correction_for(file: ShaderFile, message: str) -> Correction | None:
    """The case of the module's docstring that glslang's first error ``message`` is, if any."""
    version = _desktop_version(file.text)
    lod = _LOD_ERROR.match(message)
    if lod is not None:
        if (file.stage is not Stage.VERTEX or version not in (110, 120) or lod.group(1) not in VERTEX_LOD
                or _ONLY_THE_EXTENSION.search(file.text)):
            return None
        return Correction(f"GLSL {_dotted(version)} section 8.7 gives the Lod lookups to the vertex shader",
                          _after_version(file.text, "#extension GL_ARB_shader_texture_lod : enable\n"))
    if _NESTED_ERROR.search(message):
        hoisted = _hoist_structs(file.text, file.tokens) if version == 110 else None
        if hoisted is None:
            return None
        return Correction("GLSL 1.10 section 4.1.8 allows embedded structure definitions", hoisted)
    if _INVERSE_ERROR.match(message) and version == 140 and file.tokens:
        first = file.tokens[0]
        at = _offset(file.text, first)
        return Correction("GLSL 1.40 section 8.5 declares inverse() of mat2, mat3 and mat4",
                          file.text[:at] + _INVERSES + file.text[at:])
    return None


def _desktop_version(text: str) -> int | None:
    """The file's desktop GLSL version: its #version, or 110 without one unless it speaks ES."""
    version = version_directive(text)
    if version is None:
        return None if speaks_es(text.encode()) else 110
    return None if version.is_es else version.number


def _dotted(version: int) -> str:
    return f"{version // 100}.{version % 100:02d}"


def _after_version(text: str, line: str) -> str:
    found = _VERSION_LINE.search(text)
    if found is None:
        return line + text
    end = found.end() if found.group().endswith("\n") else len(text)
    head = text[:end] if found.group().endswith("\n") else text + "\n"
    return head + line + text[end:]


def _offset(text: str, token: Token) -> int:
    starts = [0] + [m.end() for m in re.finditer(r"\r\n|\n", text)]
    return starts[token.line - 1] + token.column - 1


def _hoist_structs(text: str, tokens: Sequence[Token]) -> str | None:
    """``text`` with each structure definition embedded in another moved in front of the outer
    one, outermost first, so that one nested two deep ends in front of both (its place keeps the
    inner type's name and its line breaks); None for what this does not undo: an unnamed
    definition, qualifiers before the outer ``struct``."""
    from shaderlab.glsl.scan import tokenize

    moved = 0
    while (move := _embedded(text, tokens)) is not None:
        if isinstance(move, bool) or moved == MOST_EMBEDDED:
            return None
        insert_at, start, end, type_name = move
        definition = text[start:end]
        replaced = text[:start] + type_name + "\n" * definition.count("\n") + text[end:]
        text = replaced[:insert_at] + " ".join(definition.split()) + "; " + replaced[insert_at:]
        tokens, moved = tokenize(text), moved + 1
    return text if moved else None


def _embedded(text: str, tokens: Sequence[Token]) -> tuple[int, int, int, str] | bool | None:
    """The first embedded definition: (where its outer definition starts, its start, its end, its
    name); False for one that _hoist_structs does not undo, None for none."""
    stack: list[int] = []  # open braces: the index of the `struct` whose body it opens, or -1
    for index, token in enumerate(tokens):
        if token.text == "{":
            owner = _struct_owning(tokens, index)
            stack.append(owner if owner is not None else -1)
        elif token.text == "}":
            if not stack:
                return False
            stack.pop()
        elif token.text == "struct" and stack and stack[-1] >= 0:
            outer = stack[-1]
            if index + 2 >= len(tokens):
                return False
            name, brace = tokens[index + 1], tokens[index + 2]
            close = _matching(tokens, index + 2) if name.kind == "ident" and brace.text == "{" else None
            if close is None or (outer > 0 and tokens[outer - 1].kind == "ident"):
                return False
            return (_offset(text, tokens[outer]), _offset(text, token), _offset(text, tokens[close]) + 1,
                    name.text)
    return None


def _struct_owning(tokens: Sequence[Token], brace: int) -> int | None:
    """The index of the ``struct`` whose body the brace at ``brace`` opens, if it does."""
    if brace >= 1 and tokens[brace - 1].text == "struct":
        return brace - 1
    if brace >= 2 and tokens[brace - 2].text == "struct" and tokens[brace - 1].kind == "ident":
        return brace - 2
    return None


def _matching(tokens: Sequence[Token], brace: int) -> int | None:
    depth = 0
    for index in range(brace, len(tokens)):
        depth += {"{": 1, "}": -1}.get(tokens[index].text, 0)
        if depth == 0:
            return index
    return None


def _compiles(compiler: Compiler, file: ShaderFile, source: str, options: Sequence[str]) -> bool:
    with tempfile.TemporaryDirectory(prefix="shaderlab-") as folder:
        path = Path(folder) / file.path.name
        path.write_text(source, encoding="utf-8")
        configured: Mapping[Path, Sequence[str]] = {path: options} if options else {}
        found = check_shaders(compiler, [(file.stage, path)], [], configured)
    return not any(d.severity is Severity.ERROR for d in found.get(path, []))
