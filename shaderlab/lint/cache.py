"""``shaderlab lint``'s cache of findings: one entry per file, in the store of shaderlab.compile.cache.

A file's key holds everything its findings depend on: the cache format, shaderlab's code and the
Python running it, glslang's binary and libraries, the ``--stage`` given, and for the file and
every other file of every program it is linked in: the path as shown and as an absolute path, the
stage, the text, the effective configuration (shaderlab.lint.config: selected and ignored rules,
per-file ignores, include folders, defines, target, programs...) and the files its ``#include``
lines may name (in its folder and the include folders; an ``#include`` of a macro makes the file
uncacheable). A partner appearing or going away changes the programs, hence the key.

A run reads the files, plans the programs (no glslang, no rule imported) and looks every file up;
only the files that miss are linted, linked as the whole run's plan says, with the rules the whole
run selects, so their findings are those of an uncached run. An entry is written only when the
files its lint read are still as they were read. ``--driver`` runs are not cached: the GL driver's
messages depend on a driver no key can name without loading it. The language server lints unsaved
texts through lint_paths and is never cached.
"""
from __future__ import annotations

import marshal
import os
import re
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from shaderlab.compile import find_compiler
from shaderlab.compile.cache import (
    CACHE_FORMAT,
    IDENTITY,
    Store,
    cache_disabled,
    cache_folder,
    code_identity,
    common_folder,
    digest,
    glslang_identity,
)
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import Stage
from shaderlab.lint.api import (
    LintResult,
    glslang_soon,
    lint_paths,
    lint_planned,
    plan_files,
    read_files,
)
from shaderlab.lint.codes import RuleInfo, catalog, preload_catalog
from shaderlab.lint.files import ShaderFile

if TYPE_CHECKING:
    from shaderlab.compile import Compiler
    from shaderlab.lint.config import Config
    from shaderlab.lint.programs import Plan
    from shaderlab.lint.sources import Sources

NAMESPACE = "lint"
MAX_INCLUDE_READS = 256  # files read to key one file's includes; past that it is not cached
MAX_INCLUDE_DEPTH = 16


class CachedLint(NamedTuple):
    result: LintResult
    warning: str | None  # for the user: the cache could not be written
    # what the result depends on on disk (asked for with ``sources=True``); None when the run was
    # not cached, a file could not be checked or an #include cannot be told
    sources: Sources | None = None
    store: Store | None = None


def lint_cached(paths: Sequence[str], stage: Stage | None = None, *, driver: bool = False,
                cache: bool = True, sources: bool = False) -> CachedLint:
    """lint_paths through the cache, and a warning for the user when the cache could not be
    written. ``cache=False``, ``--driver``, ``SHADERLAB_NO_CACHE=1`` or ``cache = false`` in
    [tool.shaderlab]: lint_paths as it is."""
    store = None if driver or not cache or cache_disabled() else open_store(paths)
    if store is None:
        return CachedLint(lint_paths(paths, stage, driver=driver), None)
    result, found = _lint_with(store, paths, stage, sources)
    return CachedLint(result, store.warning, found, store)


def open_store(paths: Sequence[str]) -> Store | None:
    """The store a run over ``paths`` uses, None where the configuration turns it off."""
    try:
        return cache_of(paths)[1]
    except ShaderlabError:  # the lint of the files reports the configuration's error
        return None


def cache_of(paths: Sequence[str]) -> tuple[Path, Store | None]:
    """The cache folder of a run over ``paths``, and its store (None where ``cache = false``)."""
    from shaderlab.lint.config import cache_settings

    common = common_folder(paths)
    enabled, configured = cache_settings(common)
    folder = cache_folder(common, configured)
    return folder, Store(folder) if enabled else None


def _lint_with(store: Store, paths: Sequence[str], stage: Stage | None,
               want_sources: bool) -> tuple[LintResult, Sources | None]:
    identity = code_identity(store)
    catalog_key = identity + b"\0catalog"
    has_catalog = _preload(store.get(NAMESPACE, catalog_key))
    read = read_files(paths, stage)
    if not read.files:
        return LintResult([], read.problems, []), None
    compiler = find_compiler()
    plan = plan_files(read)
    keys = _Keys(identity, compiler, store, stage, read.configs)
    found: list[Diagnostic] = []
    missed: list[tuple[ShaderFile, bytes | None]] = []
    programs_of = _programs_of(plan.programs)
    for file in read.files:
        key = keys.key(file, programs_of.get(id(file), []))
        hit = _decode(store.get(NAMESPACE, key), str(file.path)) if key is not None else None
        if hit is None:
            missed.append((file, key))
        else:
            found.extend(hit)
    if missed:
        found.extend(_lint_missed(store, read.files, missed, plan, compiler, read.configs, keys))
        if not has_catalog:
            store.put(NAMESPACE, catalog_key, _encode_catalog(catalog()))
        store.prune(NAMESPACE)
        store.prune(IDENTITY)  # a fresh install of the same code adds an entry there
    result = LintResult(sorted(found, key=Diagnostic.sort_key), [*read.problems, *plan.problems],
                        [f.path for f in read.files], plan.notes, plan.details)
    if not want_sources or result.problems or keys.uncertain:
        return result, None
    from shaderlab.lint.sources import run_sources

    return result, run_sources(paths, plan.files, read.configs.values(), keys.included, compiler)


def _lint_missed(store: Store, files: Sequence[ShaderFile], missed: Sequence[tuple[ShaderFile, bytes | None]],
                 plan: Plan, compiler: Compiler, configs: dict[Path, Config],
                 keys: _Keys) -> list[Diagnostic]:
    """The findings of the files that missed, linked as ``plan`` links them (with the partners
    their programs hold, whether they hit or not); their entries written when neither the files
    nor what their #include lines may name changed while they were linted."""
    asked = [file for file, _ in missed]
    wanted = {id(f) for f in asked}
    singles = [f for f in plan.singles if id(f) in wanted]
    programs = [p for p in plan.programs if any(id(f) in wanted for f in p)]
    linked = {id(f) for p in programs for f in p} | {id(f) for f in singles}
    part = plan._replace(files=[f for f in plan.files if id(f) in linked], singles=singles,
                         programs=programs)
    with glslang_soon(compiler, part.files):
        found = lint_planned(asked, part, compiler, None, configs, False, selecting=files)
    if _unchanged(part.files) and keys.includes_unchanged():
        by_path: dict[str, list[Diagnostic]] = {str(f.path): [] for f in asked}
        for diagnostic in found:
            by_path[diagnostic.path].append(diagnostic)
        for file, key in missed:
            if key is not None:
                store.put(NAMESPACE, key, _encode(by_path[str(file.path)]))
    return found


def _unchanged(files: Iterable[ShaderFile]) -> bool:
    """Every file still holds the text it was linted with (glslang read them from disk too)."""
    for file in files:
        try:
            with open(file.path, "rb") as handle:
                if handle.read() != file.text.encode():
                    return False
        except OSError:
            return False
    return True


def _programs_of(programs: Sequence[Sequence[ShaderFile]]) -> dict[int, list[Sequence[ShaderFile]]]:
    found: dict[int, list[Sequence[ShaderFile]]] = {}
    for program in programs:
        for file in program:
            found.setdefault(id(file), []).append(program)
    return found


class _Keys:
    """Each file's key (the module's docstring lists its parts); None for a file that cannot be
    keyed (an ``#include`` whose file cannot be told)."""

    def __init__(self, identity: bytes, compiler: Compiler, store: Store, stage: Stage | None,
                 configs: dict[Path, Config]) -> None:
        options = repr((stage.value if stage else None, "no driver", "suppressions")).encode()
        self.fixed = digest(b"\0".join([str(CACHE_FORMAT).encode(), identity,
                                        glslang_identity(compiler, store), options]))
        self.configs = configs
        self.members: dict[tuple[int, tuple[str, ...]], bytes | None] = {}
        self.shown: dict[int, str] = {}  # a configuration's repr, by its id
        # every file an #include may name, present or not, and what it held when keyed
        self.included: dict[str, str] = {}
        self.uncertain = False  # an #include whose file cannot be told
        self.moved = False  # an #include's file that changed between two keys

    def includes_unchanged(self) -> bool:
        """Every file an #include may name holds what it held when the keys were made (an edit
        during the lint would file the new text's findings under the old text's key)."""
        return not self.moved and all(_file_state(name) == state
                                      for name, state in self.included.items())

    def key(self, file: ShaderFile, programs: Sequence[Sequence[ShaderFile]]) -> bytes | None:
        folders = tuple(dict.fromkeys(str(folder) for f in [file, *(m for p in programs for m in p)]
                                      for folder in self.configs[f.path].include))
        parts = [self.fixed, self._member(file, folders)]
        for program in programs:
            parts.append(b"program")
            parts.extend(self._member(member, folders) for member in program)
        if any(part is None for part in parts):
            return None
        return b"\0".join(part for part in parts if part is not None)

    def _member(self, file: ShaderFile, folders: tuple[str, ...]) -> bytes | None:
        memo = (id(file), folders)
        if memo not in self.members:
            text = file.text.encode()
            includes = _include_state(file.path, file.text, folders) \
                if _INCLUDE.search(file.text) else []
            config = self.configs[file.path]
            shown = self.shown.get(id(config)) or self.shown.setdefault(id(config), repr(config))
            if includes is None:
                self.uncertain = True
            else:
                for name, state in includes:
                    known = self.included.setdefault(os.path.abspath(name), state)
                    self.moved = self.moved or known != state
            self.members[memo] = None if includes is None else digest(repr((
                str(file.path), os.path.abspath(file.path), file.stage.value, shown,
                includes)).encode() + b"\0" + text)
        return self.members[memo]


_INCLUDE = re.compile(r"^[ \t]*#[ \t]*include\b(.*)$", re.MULTILINE)
_INCLUDE_NAME = re.compile(r'^[ \t]*(?:"([^"]+)"|<([^>]+)>)')


def _include_state(path: Path, text: str, folders: tuple[str, ...]) -> list[tuple[str, str]] | None:
    """Every file an ``#include`` of ``text`` may name, in every folder glslang may search, and
    what each holds (followed into the files found), or None when that cannot be told."""
    state: list[tuple[str, str]] = []
    budget = [MAX_INCLUDE_READS]
    here = [os.path.dirname(os.path.abspath(path)), os.path.dirname(os.path.realpath(path))]
    if not _includes(text, (*dict.fromkeys(here), *folders), folders, state, budget, 0):
        return None
    return state


def _includes(text: str, search: tuple[str, ...], folders: tuple[str, ...],
              state: list[tuple[str, str]], budget: list[int], depth: int) -> bool:
    for line in _INCLUDE.finditer(text):
        name = _INCLUDE_NAME.match(line.group(1))
        if name is None or depth >= MAX_INCLUDE_DEPTH:
            return False
        for folder in search:
            candidate = os.path.join(folder, name.group(1) or name.group(2))
            budget[0] -= 1
            if budget[0] < 0:
                return False
            data = _read_include(candidate)
            if isinstance(data, str):
                state.append((candidate, data))
                continue
            state.append((candidate, digest(data).hex()))
            inner = data.decode("utf-8", "replace")
            within = (*dict.fromkeys([os.path.dirname(candidate), *search]),)
            if not _includes(inner, within, folders, state, budget, depth + 1):
                return False
    return True


def _read_include(candidate: str) -> bytes | str:
    """A candidate's bytes, or what stands there instead (``absent ERRNO``)."""
    try:
        with open(candidate, "rb") as handle:
            return handle.read()
    except OSError as error:
        return f"absent {error.errno}"


def _file_state(candidate: str) -> str:
    data = _read_include(candidate)
    return data if isinstance(data, str) else digest(data).hex()


def _encode(findings: Sequence[Diagnostic]) -> bytes:
    return marshal.dumps(tuple((d.line, d.column, d.code, d.severity.value, d.message, d.source)
                               for d in findings))


def _decode(data: bytes | None, path: str) -> list[Diagnostic] | None:
    """The findings of an entry, or None for an entry that does not read as one (a miss)."""
    if data is None:
        return None
    try:
        rows = marshal.loads(data)
        return [Diagnostic(path, line, column, code, Severity(severity), message, source)
                for line, column, code, severity, message, source in rows]
    except (ValueError, TypeError, EOFError):
        return None


def _encode_catalog(found: dict[str, RuleInfo]) -> bytes:
    return marshal.dumps(tuple((i.code, i.name, i.severity.value, i.summary) for i in found.values()))


def _preload(data: bytes | None) -> bool:
    """The catalog of codes as this same code stored it, so that checking a configuration's
    codes and writing the report import no rule."""
    if data is None:
        return False
    try:
        rows = marshal.loads(data)
        preload_catalog({code: RuleInfo(code, name, Severity(severity), summary)
                         for code, name, severity, summary in rows})
    except (ValueError, TypeError, EOFError):
        return False
    return True
