"""Per-file glslang options (``-I`` folders and ``-D`` defines from [tool.shaderlab]) and which
files need them.

glslangValidator 13.1.1 takes ``-D`` only with ``-l`` ("-D, -U and -P options require -l"), and
resolves ``#include`` only on that path (ShCompile, the path without ``-l`` and the one the
in-process backend calls, has no includer). A file with options or an ``#include`` is therefore
compiled by the process backend as a program of its own (``-l``), with its options.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

Options = Mapping[Path, Sequence[str]]  # each file's extra glslang arguments

_INCLUDE = re.compile(rb"^[ \t]*#[ \t]*include\b", re.MULTILINE)


def has_include(path: Path) -> bool:
    try:
        return source_has_include(path.read_bytes())
    except OSError:
        return False  # glslang reports the unreadable file


def source_has_include(source: bytes) -> bool:
    return _INCLUDE.search(source) is not None


# The GLSL a file without #version is compiled as. The OpenGL Shading Language specification
# says such a shader is version 1.10; glslangValidator assumes OpenGL ES 1.00 unless given -d,
# and then rejects a valid 1.10 fragment shader's first ``float`` for its missing default
# precision. A file that speaks ES (a precision qualifier or statement, or GL_ES: WebGL 1 shaders
# have no #version) keeps ES 1.00, where a precision statement is valid and 1.10 has none. What
# a desktop compiler skips does not count: ``#ifdef GL_ES`` / ``precision mediump float;`` /
# ``#endif`` is a file written for both languages, and desktop GLSL 1.10 leaves GL_ES undefined.
DESKTOP_DEFAULT_VERSION = 110
ES_DEFAULT_VERSION = 100
_VERSION_DIRECTIVE = re.compile(rb"^[ \t]*#[ \t]*version\b", re.MULTILINE)
_SPEAKS_ES = re.compile(rb"\b(?:lowp|mediump|highp|GL_ES)\b")
_SPEAKS_ES_TEXT = re.compile(_SPEAKS_ES.pattern.decode())


def speaks_es(source: bytes) -> bool:
    """Whether ``source`` names ES precision or GL_ES in what a desktop GLSL 1.10 compiler reads
    of it: the branches its preprocessor takes, and the macros they define (``#define P mediump``)."""
    if _SPEAKS_ES.search(source) is None:
        return False
    # imported here: most files say no ES word, and lint's start-up needs no preprocessor
    from shaderlab.glsl.preprocess import active_text

    read = active_text(source.decode("utf-8", "replace"))
    return any(_SPEAKS_ES_TEXT.search(text) for text in (read.text, *read.macros.values()))


def default_version(*sources: bytes) -> int:
    """The version glslang is told to assume for a file without #version among ``sources``, the
    files of one program (or one file): a program is one language, so ES if any of them speaks
    it (a WebGL vertex shader often has no precision statement; its fragment shader must)."""
    return ES_DEFAULT_VERSION if any(speaks_es(source) for source in sources) else DESKTOP_DEFAULT_VERSION


def reads_default(source: bytes) -> bool:
    """Whether ``source`` has no #version, so that the default version decides its language."""
    return _VERSION_DIRECTIVE.search(source) is None


def same_alone(source: bytes, sources: Sequence[bytes]) -> bool:
    """Whether ``source`` compiles as one of ``sources`` (a program) exactly as it does alone:
    not so for a file without #version in a program whose other files choose ES for it."""
    return not reads_default(source) or default_version(source) == default_version(*sources)


def desktop_default(sources: Sequence[bytes]) -> bool:
    """Whether a compile of ``sources`` together reads a file without #version as GLSL 1.10
    (glslangValidator -d)."""
    return any(reads_default(source) for source in sources) and default_version(*sources) == DESKTOP_DEFAULT_VERSION


def desktop_default_files(paths: Iterable[Path]) -> bool:
    try:
        return desktop_default([path.read_bytes() for path in paths])
    except OSError:
        return False  # glslang reports the unreadable file


def group_options(paths: Iterable[Path], options: Options | None) -> tuple[str, ...]:
    """The arguments a compile of ``paths`` together takes: each file's options in order, once,
    and the folder of each file with an ``#include`` (a file compiled under an alias with
    glslang's extension still finds its neighbours)."""
    found: dict[str, None] = {}
    for path in paths:
        for argument in (options or {}).get(path, ()):
            found.setdefault(argument, None)
        if has_include(path):
            found.setdefault(f"-I{path.resolve().parent}", None)
    return tuple(found)


def needs_options(paths: Iterable[Path], options: Options | None) -> bool:
    return bool(group_options(paths, options))
