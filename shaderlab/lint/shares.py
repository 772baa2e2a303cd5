"""lint over many files on every core: one forked child per core lints a share of them.

The rules are Python, so threads cannot run them in parallel, and glslang's compiles hardly
gain from threads here either; a forked child (copy-on-write: nothing to import or load again)
compiles its share, parses the ASTs and runs the rules, and sends the findings back as plain
tuples. The findings come back in the order one process gives (glslang's for every file, then
the rules'). With the process backend (no library) each child runs the glslangValidator
processes of its share, on its share of the cores.

A share whose child dies (glslang past its CPU time or data on a macro bomb, or a crash) is
linted again unit by unit (a single file, or programs that share files), each in a child of its
own and all at once: every other file gets its normal findings, and the unit that dies again gets
one GL009 finding. A bomb is thus compiled at its full limits twice at most, however many files
are linted beside it.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from shaderlab import errors
from shaderlab.compile import Compiler
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError, ToolError
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.part import lint_part

if TYPE_CHECKING:
    from shaderlab.lint.config import Config
    from shaderlab.lint.rules.base import Rule


def lint_in_shares(
    files: Sequence[ShaderFile], parts: Sequence[Share], by_path: Mapping[Path, ShaderFile],
    compiler: Compiler, rules: Mapping[str, Rule], configs: Mapping[Path, Config] | None,
) -> list[Diagnostic]:
    """shaderlab.lint.api.lint_files over ``parts`` (from ``shares``), one forked child each."""
    from shaderlab.compile.inprocess import prepare_symbol_tables
    from shaderlab.compile.libglslang import isolated_each

    if compiler.library:
        prepare_symbol_tables(compiler, (f.text.encode() for f in files))
    computes = [_forked_share(share, by_path, compiler, rules, configs) for share in parts]
    # Grading lints the files its check compiled: with every compile remembered, glslang has
    # nothing to run, and the rules need no child of their own (forking a process that holds a
    # GL context costs more than linting one file).
    results = [compute() for compute in computes] if _remembered(parts, compiler, configs) else isolated_each(computes)
    retry = [unit for part, result in zip(parts, results)
             if not _linted(result) and len(_units(part)) > 1 for unit in _units(part)]
    retried = iter([result for start in range(0, len(retry), REDO_AT_ONCE)
                    for result in isolated_each([_forked_share(unit, by_path, compiler, rules, configs)
                                                 for unit in retry[start:start + REDO_AT_ONCE]])])
    outcomes: list[tuple[Share, Any]] = []
    for part, result in zip(parts, results):
        units = _units(part)
        if _linted(result) or len(units) == 1:
            outcomes.append((part, result))
        else:
            outcomes.extend((unit, next(retried)) for unit in units)
    # An error that every piece raises is not any file's (glslang cannot run): it is raised.
    raised = [result for _, result in outcomes if result is not None and result[0] == "error"]
    if raised and len(raised) == len(outcomes):
        raise _error(raised[0])
    done = [_from_tuples(result) if _linted(result) else (_given_up(piece, result), [])
            for piece, result in outcomes]
    return [d for glslang, _ in done for d in glslang] + [d for _, found in done for d in found]


def _remembered(parts: Sequence[Share], compiler: Compiler, configs: Mapping[Path, Config] | None) -> bool:
    """Whether every file is a single whose diagnostics, and AST where it compiles, a check in
    this process remembered (shaderlab.compile.memo)."""
    from shaderlab.compile import memo

    if not memo.PROGRAMS.entries or any(programs for _, programs in parts):
        return False
    options = {path: c.glslang_args() for path, c in (configs or {}).items() if c.glslang_args()}
    for singles, _ in parts:
        for file in singles:
            found = memo.diagnostics_of(compiler, file.stage, file.path, options)
            if found is None:
                return False
            failed = any(d.severity is Severity.ERROR for d in found)
            if not failed and not memo.ast_texts(compiler, [(file.stage, file.path)], options):
                return False
    return True


Linted = tuple[list[Diagnostic], list[Diagnostic]]
# The pieces of a failed share are linted this many children at a time: a share holds hundreds
# of files, and hundreds of children at once would crowd the machine for nothing.
REDO_AT_ONCE = 8


def _linted(result: Any) -> bool:
    return result is not None and result[0] == "linted"


def _units(part: Share) -> list[Share]:
    """The smallest pieces a share can be linted in: each single, each cluster of programs."""
    singles, programs = part
    return [([f], []) for f in singles] + [([], cluster) for cluster in _clusters(programs)]


_GAVE_UP = "GL009"  # glslang's internal error: the compile of this file could not finish


def _given_up(unit: Share, result: Any) -> list[Diagnostic]:
    singles, programs = unit
    unit_files = list({id(f): f for f in [*singles, *(f for p in programs for f in p)]}.values())
    if result is None:
        message = ("glslang exceeded its CPU-time or memory limit on this file (or crashed); "
                   "look for macros that expand without bound or a huge generated shader")
    else:
        message = str(_error(result))
    return [Diagnostic(str(f.path), None, None, _GAVE_UP, Severity.ERROR, message, "glslang")
            for f in unit_files]


# Fewer files per child than this and a fork (a few ms) costs more than it saves.
MIN_FILES_PER_SHARE = 16
Share = tuple[list[ShaderFile], list[list[ShaderFile]]]  # (singles, programs)


def shares(singles: list[ShaderFile], programs: list[list[ShaderFile]], compiler: Compiler,
           driver: bool) -> list[Share]:
    """Consecutive shares of the files (a program stays whole, and so do programs that share a
    file), one per core; a single share with --driver (the driver's child compiles every
    program at once)."""
    if driver:
        return [(singles, programs)]
    from shaderlab.compile.libglslang import worker_count

    total = len(singles) + sum(len(p) for p in programs)
    count = min(worker_count(), total // MIN_FILES_PER_SHARE)
    if count < 2:
        return [(singles, programs)]
    units = _units((singles, programs))
    parts: list[Share] = []
    taken, start = 0, 0
    for index, (alone, linked) in enumerate(units):
        taken += len(alone) + sum(len(p) for p in linked)
        if taken * count >= total * (len(parts) + 1) or index == len(units) - 1:
            share = units[start:index + 1]
            parts.append(([f for alone, _ in share for f in alone],
                          [p for _, linked in share for p in linked]))
            start = index + 1
    return parts


def _clusters(programs: list[list[ShaderFile]]) -> list[list[list[ShaderFile]]]:
    """The programs in groups that share no file: a shared file is judged in one share."""
    owner: dict[int, int] = {}  # a file's id -> its cluster's index
    clusters: list[list[list[ShaderFile]] | None] = []
    for program in programs:
        joined = sorted({owner[id(f)] for f in program if id(f) in owner})
        target = joined[0] if joined else len(clusters)
        if not joined:
            clusters.append([])
        merged = clusters[target]
        assert merged is not None
        for other in joined[1:]:
            merged.extend(clusters[other] or [])
            for p in clusters[other] or []:
                owner.update((id(f), target) for f in p)
            clusters[other] = None
        merged.append(program)
        owner.update((id(f), target) for f in program)
    return [c for c in clusters if c]


def _forked_share(part: Share, by_path: Mapping[Path, ShaderFile], compiler: Compiler,
                  rules: Mapping[str, Rule], configs: Mapping[Path, Config] | None,
                  ) -> Callable[[], tuple[object, ...]]:
    """("linted", glslang's tuples, the rules' tuples), or ("error", its class's name, message,
    path, line, hint) when the share raised an error that is not a finding (it crosses the pipe
    as a value)."""
    def compute() -> tuple[object, ...]:
        try:
            glslang, found = lint_part(*part, by_path, compiler, rules, configs, False)
        except ShaderlabError as error:
            return ("error", type(error).__name__, error.message, error.path, error.line, error.hint)
        return "linted", [_as_tuple(d) for d in glslang], [_as_tuple(d) for d in found]
    return compute


def _error(result: tuple[Any, ...]) -> ShaderlabError:
    """The error a child sent back, as the class it raised (one of shaderlab.errors)."""
    _, name, message, path, line, hint = result
    kind = getattr(errors, name, ToolError)
    if not (isinstance(kind, type) and issubclass(kind, ShaderlabError)):
        kind = ToolError
    return kind(message, path=path, line=line, hint=hint)


def _as_tuple(d: Diagnostic) -> tuple[object, ...]:
    # marshal carries only plain values across the pipe
    return (d.path, d.line, d.column, d.code, d.severity.value, d.message, d.source)


def _from_tuples(result: tuple[Any, ...]) -> Linted:
    def diagnostic(t: tuple[Any, ...]) -> Diagnostic:
        return Diagnostic(t[0], t[1], t[2], t[3], Severity(t[4]), t[5], t[6])

    _, glslang, found = result
    return [diagnostic(t) for t in glslang], [diagnostic(t) for t in found]
