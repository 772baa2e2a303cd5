"""What check needs of a spec's shaders (shaderlab.compile.api.compile_for_check), remembered for
the rest of the process, so that a shader many specs share (or every part of one student's
submission) is compiled once.

An entry is keyed by what its compile reads: the compiler, and for each file its stage, path
(diagnostics name it), bytes and glslang options; a program's entry by the tuple of its files'
keys. A file with an ``#include`` reads other files too, so it is never remembered. Both tables
are LRUs of MEMO_ENTRIES entries: grading a class of 500 keeps the latest ones, not all.
"""
from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping
from contextlib import suppress
from pathlib import Path
from typing import TYPE_CHECKING, Generic, NamedTuple, TypeVar

from shaderlab.compile.discovery import Compiler
from shaderlab.compile.messages import CompileFailed, Program
from shaderlab.compile.options import Options, source_has_include
from shaderlab.diagnostics import Diagnostic
from shaderlab.glsl.stages import Stage

if TYPE_CHECKING:
    from shaderlab.glsl.types import Reflection

MEMO_ENTRIES = 256  # programs, and files, kept per process

# (compiler, stage, path, source bytes, the file's glslang options)
FileKey = tuple[Compiler, Stage, Path, bytes, tuple[str, ...]]
ProgramKey = tuple[FileKey, ...]


class Compiled(NamedTuple):
    """Everything check needs of one program's files (a single stage is a program of one); a
    NamedTuple, as Compiler (lint's start-up never imports dataclasses).

    ``diagnostics``: compile_shaders' answer (each file compiled on its own). ``reflection``:
    reflect's answer, or the CompileFailed it raises; None where a file has a compile error
    (nothing is linked: check reports the compile error). ``asts``: each file's ``-i`` text,
    which declare reads; in-process the same compile made them, the process backend leaves them
    to ast_texts (empty here)."""

    diagnostics: Mapping[Path, tuple[Diagnostic, ...]]
    reflection: Reflection | CompileFailed | None
    asts: Mapping[Path, str]


K = TypeVar("K")
V = TypeVar("V")


class LRU(Generic[K, V]):
    """A dict that forgets its least recently used entry beyond ``size`` entries.

    Threads may share it without a lock (which a fork could copy held): each OrderedDict call
    is atomic under the GIL, and an entry another thread dropped in between is simply gone."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.entries: OrderedDict[K, V] = OrderedDict()

    def get(self, key: K) -> V | None:
        found = self.entries.get(key)
        if found is not None:
            with suppress(KeyError):
                self.entries.move_to_end(key)
        return found

    def put(self, key: K, value: V) -> None:
        self.entries[key] = value
        with suppress(KeyError):
            self.entries.move_to_end(key)
            while len(self.entries) > self.size:
                self.entries.popitem(last=False)

    def clear(self) -> None:
        self.entries.clear()

    def __len__(self) -> int:
        return len(self.entries)


PROGRAMS: LRU[ProgramKey, Compiled] = LRU(MEMO_ENTRIES)
ASTS: LRU[FileKey, str] = LRU(MEMO_ENTRIES)


def clear() -> None:
    """Forget everything (tests compare results with and without the memo)."""
    PROGRAMS.clear()
    ASTS.clear()


def file_key(compiler: Compiler, stage: Stage, path: Path, options: Options | None) -> FileKey | None:
    """None where the compile reads more than the file (an ``#include``) or the file cannot be
    read (glslang reports that, every time)."""
    try:
        source = path.read_bytes()
    except OSError:
        return None
    if source_has_include(source):
        return None
    return compiler, stage, path, source, tuple((options or {}).get(path, ()))


def program_key(compiler: Compiler, files: Program, options: Options | None) -> ProgramKey | None:
    keys = [file_key(compiler, stage, path, options) for stage, path in files]
    return None if any(key is None for key in keys) else tuple(k for k in keys if k is not None)


def remember(key: ProgramKey, compiled: Compiled) -> None:
    PROGRAMS.put(key, compiled)
    for file in key:
        text = compiled.asts.get(file[2])
        if text is not None:
            ASTS.put(file, text)


def diagnostics_of(compiler: Compiler, stage: Stage, path: Path, options: Options | None) -> tuple[Diagnostic, ...] | None:
    """What a remembered compile_for_check of ``path`` on its own found, as check_shaders finds
    it (grading lints the files its check compiled); None when none is remembered."""
    if not PROGRAMS.entries:
        return None
    key = file_key(compiler, stage, path, options)
    found = None if key is None else PROGRAMS.get((key,))
    return None if found is None else tuple(found.diagnostics.get(path, ()))


def ast_texts(compiler: Compiler, files: Program, options: Options | None) -> dict[Path, str]:
    """The ``-i`` texts of ``files`` that a remembered compile made (the others are absent)."""
    texts: dict[Path, str] = {}
    if not ASTS.entries:  # lint's runs: no check compiled anything
        return texts
    for stage, path in files:
        key = file_key(compiler, stage, path, options)
        text = None if key is None else ASTS.get(key)
        if text is not None:
            texts[path] = text
    return texts
