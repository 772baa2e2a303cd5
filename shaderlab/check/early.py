"""glslang's start, begun before check needs it: when the first spec's compile is not in the
store, the library's load and its built-in symbol tables (a first ``#version 430`` compile costs
~75 ms) run on a background thread (shaderlab.compile.libglslang.in_background) while this
process imports the checker and loads the spec, instead of after them.

Which files a spec compiles is guessed from its text (its top-level ``vertex:`` and ``fragment:``
lines), before the YAML loader is imported. The guess only decides whether to start the work and
for which ``#version``: the check itself loads the spec, looks the compile up and compiles as
without it, so a wrong guess costs time, never a result.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.compile.check_cache import is_cached
from shaderlab.compile.discovery import Compiler
from shaderlab.compile.options import needs_options, source_has_include
from shaderlab.compile.project import project_options
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import Stage

if TYPE_CHECKING:
    from shaderlab.compile.cache import Store

# A top-level key: at the line's start, a plain or quoted scalar value, an optional comment.
_STAGE_LINE = re.compile(
    rb"^(vertex|fragment)[ \t]*:[ \t]*(?:\"([^\"\n]*)\"|'([^'\n]*)'|([^#\n]*?))[ \t]*(?:#[^\n]*)?\r?$",
    re.MULTILINE)
# Larger specs than this are not guessed at (the loader has its own limit and message).
_GUESSED_BYTES = 1 << 20


def guess_shaders(spec: Path) -> list[tuple[Stage, Path]] | None:
    """The files the spec at ``spec`` names for its stages, as the loader resolves them, in the
    order check compiles them (vertex, then fragment); None where its text does not say plainly."""
    try:
        with spec.open("rb") as handle:
            text = handle.read(_GUESSED_BYTES + 1)
    except OSError:
        return None
    if len(text) > _GUESSED_BYTES:
        return None
    found: dict[Stage, Path] = {}
    for match in _STAGE_LINE.finditer(text):
        stage = Stage.VERTEX if match.group(1) == b"vertex" else Stage.FRAGMENT
        value = next((group for group in match.groups()[1:] if group is not None), b"").strip()
        if stage in found or not value:
            return None  # a key given twice or empty: the loader says what is wrong
        try:
            found[stage] = (spec.parent / value.decode()).resolve()
        except (UnicodeDecodeError, OSError, RuntimeError):
            return None
    return [(stage, found[stage]) for stage in (Stage.VERTEX, Stage.FRAGMENT) if stage in found] or None


def start_compiler_early(specs: Sequence[Path], overrides: Mapping[Stage, Path], store: Store | None,
                         compiler: Compiler) -> bool:
    """Begin glslang's load and symbol tables in the background if the store does not hold the
    first spec's compile (or there is no store); whether it was started. Only the first: its
    compile is the one a run waits for, and each later one's tables are built before its own
    compile as before (a key costs a stat of shaderlab's files). Only the in-process backend has
    tables to build, and only for files compiled without options."""
    if compiler.library is None or not specs:
        return False
    try:
        sources = _uncached_sources(specs[0], overrides, store, compiler)
    except (ShaderlabError, OSError, ValueError):
        return False  # the check meets it again and reports it
    if not sources:
        return False
    from shaderlab.compile.inprocess import prepare_symbol_tables_soon

    prepare_symbol_tables_soon(compiler, sources)
    return True


def _uncached_sources(spec: Path, overrides: Mapping[Stage, Path], store: Store | None,
                      compiler: Compiler) -> list[bytes]:
    """The bytes of the files the spec compiles in-process, where the store has no entry."""
    files = guess_shaders(spec)
    if files is None:
        return []
    files = [(stage, overrides[stage].resolve() if stage in overrides else path) for stage, path in files]
    options = project_options(spec, [path for _, path in files])
    if needs_options([path for _, path in files], options):
        return []
    if store is not None and is_cached(store, compiler, files, options):
        return []
    sources = [path.read_bytes() for _, path in files]
    # An #include sends the compile to glslangValidator processes, which build their own tables.
    return [] if any(source_has_include(source) for source in sources) else sources
