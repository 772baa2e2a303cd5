"""``shaderlab check``'s compile through the persistent store (shaderlab.compile.cache): one entry
per compile of a spec's files, so that a warm check starts no glslang.

An entry holds what check needs of the compile: compile_for_check's diagnostics and reflection,
and each file's ``-i`` text (declare reads its static use), the process backend's too. Its key:
the cache format, shaderlab's code and the Python running it, glslang's binary and libraries, and
for each file its stage, its path as given and as an absolute path (the diagnostics name it), its
glslang options (the project's ``-I`` folders and ``-D`` defines) and its bytes. A file with an
``#include`` reads other files that the key would have to follow as glslang does: such a compile
is not cached (as shaderlab.compile.memo does not remember it). An entry is written only when the
files still hold the bytes the compile read.

Entries are marshal data, never pickles: loading one runs no code, whoever wrote the folder.
"""
from __future__ import annotations

import marshal
import os
from collections.abc import Sequence
from typing import Any

from shaderlab.compile import memo
from shaderlab.compile.api import ast_texts, compile_for_check
from shaderlab.compile.cache import CACHE_FORMAT, Store, code_identity, glslang_identity
from shaderlab.compile.discovery import Compiler
from shaderlab.compile.memo import Compiled
from shaderlab.compile.messages import CompileFailed, Program
from shaderlab.compile.options import Options, source_has_include
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.types import GLSLType, Reflection, Variable

NAMESPACE = "check"
ENTRY_LAYOUT = 1  # bumped whenever an entry's layout changes


def compile_cached(store: Store | None, compiler: Compiler, files: Program,
                   options: Options | None = None) -> Compiled:
    """compile_for_check through ``store`` (None: compile_for_check as it is). After a hit the
    entry is in shaderlab.compile.memo, so that declare of these files finds their ASTs there."""
    if store is None:
        return compile_for_check(compiler, files, options)
    sources = _sources(files)
    key = None if sources is None else _key(store, compiler, files, options, sources)
    if key is not None:
        hit = _decode(store.get(NAMESPACE, key), files)
        if hit is not None:
            _remember(compiler, files, options, hit)
            return hit
    compiled = _with_asts(compile_for_check(compiler, files, options), compiler, files, options)
    if key is not None and _sources(files) == sources:
        store.put(NAMESPACE, key, _encode(compiled, files))
        store.prune(NAMESPACE)
    return compiled


def _sources(files: Program) -> tuple[bytes, ...] | None:
    """The files' bytes; None where one cannot be read or has an ``#include`` (not cached)."""
    try:
        sources = tuple(path.read_bytes() for _, path in files)
    except OSError:
        return None
    return None if any(source_has_include(source) for source in sources) else sources


def _key(store: Store, compiler: Compiler, files: Program, options: Options | None,
         sources: Sequence[bytes]) -> bytes:
    described = repr([(stage.value, str(path), os.path.abspath(path), tuple((options or {}).get(path, ())))
                      for stage, path in files]).encode()
    return b"\0".join([str(CACHE_FORMAT).encode(), str(ENTRY_LAYOUT).encode(), code_identity(store),
                       glslang_identity(compiler, store), described, *sources])


def _with_asts(compiled: Compiled, compiler: Compiler, files: Program, options: Options | None) -> Compiled:
    """``compiled`` with every file's ``-i`` text where check goes on to declare the files (they
    compile and link); the process backend leaves them to ast_texts, which declare calls anyway."""
    if not isinstance(compiled.reflection, Reflection) or all(p in compiled.asts for _, p in files):
        return compiled
    texts = {**ast_texts(compiler, [f for f in files if f[1] not in compiled.asts], options), **compiled.asts}
    whole = compiled._replace(asts=texts)
    _remember(compiler, files, options, whole)
    return whole


def _remember(compiler: Compiler, files: Program, options: Options | None, compiled: Compiled) -> None:
    key = memo.program_key(compiler, files, options)
    if key is not None:
        memo.remember(key, compiled)


# -- entries: marshal data (tuples, strings, numbers, None) ----------------------------------------

def _encode(compiled: Compiled, files: Program) -> bytes:
    reflection: Any
    if isinstance(compiled.reflection, CompileFailed):
        reflection = ("failed", _rows(compiled.reflection.diagnostics))
    elif isinstance(compiled.reflection, Reflection):
        reflection = ("reflection", *(tuple(_variable(k, v) for k, v in table.items()) for table in (
            compiled.reflection.uniforms, compiled.reflection.inputs, compiled.reflection.outputs)))
    else:
        reflection = None
    return marshal.dumps((
        tuple(_rows(compiled.diagnostics.get(path, ())) for _, path in files),
        reflection,
        tuple(compiled.asts.get(path) for _, path in files),
    ))


def _decode(data: bytes | None, files: Program) -> Compiled | None:
    """The entry's Compiled, or None for an entry that does not read as one (a miss)."""
    if data is None:
        return None
    try:
        diagnostics, reflection, asts = marshal.loads(data)
        paths = [path for _, path in files]
        if len(diagnostics) != len(paths) or len(asts) != len(paths):
            return None
        return Compiled({path: _diagnostics(rows) for path, rows in zip(paths, diagnostics)},
                        _reflection(reflection),
                        {path: text for path, text in zip(paths, asts) if text is not None})
    except (ValueError, TypeError, EOFError, IndexError, KeyError):
        return None


def _rows(found: Sequence[Diagnostic]) -> tuple[tuple[Any, ...], ...]:
    return tuple((d.path, d.line, d.column, d.code, d.severity.value, d.message, d.source) for d in found)


def _diagnostics(rows: Sequence[Sequence[Any]]) -> tuple[Diagnostic, ...]:
    return tuple(Diagnostic(path, line, column, code, Severity(severity), message, source)
                 for path, line, column, code, severity, message, source in rows)


def _variable(key: str, variable: Variable) -> tuple[Any, ...]:
    kind = variable.type
    shown = None if kind is None else (kind.name, kind.scalar, kind.shape)
    return key, variable.name, shown, variable.array_size, variable.location, variable.interpolation


def _reflection(data: Any) -> Reflection | CompileFailed | None:
    if data is None:
        return None
    if data[0] == "failed":
        return CompileFailed(list(_diagnostics(data[1])))
    if data[0] != "reflection":
        raise ValueError(f"unknown reflection entry {data[0]!r}")
    uniforms, inputs, outputs = (_table(rows) for rows in data[1:])
    return Reflection(uniforms, inputs, outputs)


def _table(rows: Sequence[Sequence[Any]]) -> dict[str, Variable]:
    table: dict[str, Variable] = {}
    for key, name, kind, array_size, location, interpolation in rows:
        shown = None if kind is None else GLSLType(kind[0], kind[1], tuple(kind[2]))
        table[key] = Variable(name, shown, array_size, location, interpolation)
    return table
