"""Linting one share of the files: glslang over them, then every rule over each file's context.

lint_paths runs one part in this process, or one per core in forked children (shaderlab.lint.shares).
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.compile import Compiler, check_shaders
from shaderlab.compile.memo import diagnostics_of
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.codes import ANALYSIS_CODES, ANALYSIS_LIMIT
from shaderlab.lint.context import FileContext
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.limits import yield_glslang_limits

if TYPE_CHECKING:
    from shaderlab.glsl.scan import Declaration
    from shaderlab.lint.config import Config
    from shaderlab.lint.rules.base import Rule


def lint_part(
    singles: list[ShaderFile], programs: list[list[ShaderFile]],
    by_path: Mapping[Path, ShaderFile], compiler: Compiler, rules: Mapping[str, Rule],
    configs: Mapping[Path, Config] | None, driver: bool,
) -> tuple[list[Diagnostic], list[Diagnostic]]:
    """(glslang's findings, the rules') for these files and programs. A file in several programs
    is compiled in each; its findings are reported once."""
    options = {path: c.glslang_args() for path, c in (configs or {}).items() if c.glslang_args()}
    compiled = _check_shaders(compiler, singles, programs, options)
    compiled = {path: list(dict.fromkeys(found)) for path, found in compiled.items()}
    partners = _partners(programs)
    glslang: list[Diagnostic] = []
    # In the order of the files given, whichever backend compiled them in which batches
    order: dict[Path, int] = {}
    for file in [*singles, *(f for program in programs for f in program)]:
        order.setdefault(file.path, len(order))
    for path in sorted(compiled, key=lambda p: order.get(p, len(order))):
        diagnostics = compiled[path]
        file = by_path[path]
        glslang.extend(locate(d, file, partners.get(id(file), [])) for d in diagnostics)
    glslang_places = {(d.path, d.line) for d in glslang if d.code == "GL011" and d.line is not None}
    needs_ast = any(getattr(rule, "needs_ast", False) for rule in rules.values())
    files = list({id(f): f for f in [*singles, *(f for p in programs for f in p)]}.values())
    extras = _Extras(compiler, files if needs_ast else [], compiled, options, configs or {}, driver,
                     singles, programs)
    if extras.driver is not None:  # --driver: a rejection for glslang's own limit decides nothing
        glslang = [d for path, found in _by_path(glslang).items()
                   for d in yield_glslang_limits(found, extras.driver.get(path), _text(by_path, path))]
    else:  # plain: an error the file itself shows glslang wrong on is a warning
        glslang = _spec_allowed(compiler, glslang, singles, programs, options)
    found: list[Diagnostic] = []
    for context in _contexts(singles, programs, compiled, extras):
        too_deep: list[str] = []
        for rule in rules.values():
            try:
                found.extend(d for d in rule.check(context)
                             if not (d.code == "SL102" and (d.path, d.line) in glslang_places))
            except RecursionError:  # generated code nested past what the recursive walks follow
                too_deep.append(rule.code)
        if too_deep:
            found.append(_too_deep(context, too_deep))
    return glslang, found


def _check_shaders(compiler: Compiler, singles: Sequence[ShaderFile], programs: Sequence[Sequence[ShaderFile]],
                   options: Mapping[Path, Sequence[str]]) -> dict[Path, list[Diagnostic]]:
    """check_shaders, but a file on its own that check compiled already in this process (with
    the same bytes and options: grading lints the files it checked) is not compiled again."""
    linked = {f.path for program in programs for f in program}
    remembered = {f.path: found for f in singles if f.path not in linked
                  and (found := diagnostics_of(compiler, f.stage, f.path, options)) is not None}
    compiled = check_shaders(compiler, [(f.stage, f.path) for f in singles if f.path not in remembered],
                             [[(f.stage, f.path) for f in program] for program in programs], options)
    if not remembered:
        return compiled
    ordered = {f.path: list(remembered[f.path]) if f.path in remembered else compiled.pop(f.path, [])
               for f in singles}
    return {**ordered, **compiled}


def _spec_allowed(compiler: Compiler, glslang: list[Diagnostic], singles: Sequence[ShaderFile],
                  programs: Sequence[Sequence[ShaderFile]], options: Mapping[Path, Sequence[str]]) -> list[Diagnostic]:
    """shaderlab.lint.spec_allows.correct over the files compiled alone that glslang rejected."""
    linked = {f.path for program in programs for f in program}
    alone = {str(f.path): f for f in singles if f.path not in linked}
    found = _by_path(glslang)
    if not any(d.severity is Severity.ERROR for path in alone.keys() & found.keys() for d in found[path]):
        return glslang
    from shaderlab.lint.spec_allows import correct

    return [d for path, diagnostics in found.items()
            for d in (correct(compiler, alone[path], diagnostics, options.get(alone[path].path, ()))
                      if path in alone else diagnostics)]


def _text(by_path: Mapping[Path, ShaderFile], path: str) -> str:
    file = by_path.get(Path(path))
    return file.text if file is not None else ""


def _by_path(diagnostics: Sequence[Diagnostic]) -> dict[str, list[Diagnostic]]:
    found: dict[str, list[Diagnostic]] = {}
    for diagnostic in diagnostics:
        found.setdefault(diagnostic.path, []).append(diagnostic)
    return found


def _too_deep(context: FileContext, codes: Sequence[str]) -> Diagnostic:
    _, severity, _ = ANALYSIS_CODES[ANALYSIS_LIMIT]
    return Diagnostic(str(context.file.path), None, None, ANALYSIS_LIMIT, severity,
                      f"the code nests too deeply for shaderlab's analysis; {', '.join(codes)} "
                      "did not run on this file (glslang's own checks did)")


def _partners(programs: Sequence[Sequence[ShaderFile]]) -> dict[int, list[ShaderFile]]:
    """By a file's id: the other files of every program it is in."""
    found: dict[int, dict[int, ShaderFile]] = {}
    for program in programs:
        for file in program:
            found.setdefault(id(file), {}).update((id(f), f) for f in program if f is not file)
    return {key: list(others.values()) for key, others in found.items()}


class _Extras:
    """What the AST rules and the driver rules add to a FileContext: the ASTs (``glslangValidator
    -i`` of every file that compiled, with its configuration's options), the driver's messages,
    and the configuration's target."""

    def __init__(self, compiler: Compiler, files: Sequence[ShaderFile],
                 compiled: Mapping[Path, list[Diagnostic]], options: Mapping[Path, Sequence[str]],
                 configs: Mapping[Path, Config], driver: bool, singles: Sequence[ShaderFile],
                 programs: Sequence[Sequence[ShaderFile]]) -> None:
        """``files``: those whose ASTs the rules need (none when no AST rule runs)."""
        from shaderlab.compile import ast_texts
        from shaderlab.glsl.ast import parse_ast

        self.configs = configs
        clean = [(f.stage, f.path) for f in files
                 if not any(d.severity is Severity.ERROR and d.code < "GL010" for d in compiled[f.path])]
        # shaderlab.glsl.ast.build_asts, but through the backend: in-process, check_shaders above
        # already compiled these files with -i, so no second compile and no glslang process.
        texts = ast_texts(compiler, clean, options)
        self.asts = {path: parse_ast(text) for path, text in texts.items()}
        self.driver: dict[str, tuple[tuple[str, int | None, int | None, str, str], ...]] | None = None
        if driver:
            from shaderlab.lint.rules.driver import driver_messages

            self.driver = driver_messages([*([f] for f in singles), *programs], options)

    def target(self, file: ShaderFile) -> str | None:
        config = self.configs.get(file.path)
        return config.target_version if config else None


def _contexts(
    singles: Sequence[ShaderFile], programs: Sequence[Sequence[ShaderFile]],
    compiled: Mapping[Path, list[Diagnostic]], extras: _Extras,
) -> Iterable[FileContext]:
    def clean(group: Sequence[ShaderFile]) -> bool:
        # Link errors (GL01x) leave the declarations intact; compile errors may not.
        return not any(d.severity is Severity.ERROR and d.code < "GL010"
                       for f in group for d in compiled[f.path])

    def context(file: ShaderFile, member_of: Sequence[Sequence[ShaderFile]], ok: bool) -> FileContext:
        driver = extras.driver.get(str(file.path), ()) if extras.driver is not None else None
        maps = tuple({f.stage: f for f in program} for program in member_of)
        return FileContext(file, None, ok, extras.asts, tuple(compiled[file.path]), driver,
                           extras.target(file), maps)

    for file in singles:
        yield context(file, (), clean([file]))
    memberships: dict[int, tuple[ShaderFile, list[Sequence[ShaderFile]]]] = {}
    for program in programs:
        for file in program:
            memberships.setdefault(id(file), (file, []))[1].append(program)
    for file, member_of in memberships.values():
        yield context(file, member_of, all(clean(program) for program in member_of))


_VERSION_LINE = re.compile(r"^[ \t]*#[ \t]*version\b", re.MULTILINE)
_LEADING_TOKEN = re.compile(r"^'([A-Za-z_][A-Za-z_0-9]*)'")
_TYPES_MUST_MATCH = re.compile(r'"[^"]*?(\w+)"$')
_BLOCK_NAME = re.compile(r"must match: Block: (\w+);")


def locate(diagnostic: Diagnostic, file: ShaderFile, others: Sequence[ShaderFile]) -> Diagnostic:
    """Add what glslang leaves out: the column of the token a message names, and for a
    link-time "Types must match" the declaration in this file (and its twin in the other)."""
    if diagnostic.line is not None and diagnostic.column is None:
        from shaderlab.glsl.scan import token_column

        token = _LEADING_TOKEN.match(diagnostic.message)
        column = token_column(file.tokens, diagnostic.line, token.group(1)) if token else None
        if column is not None:
            return diagnostic._replace(column=column)
    if diagnostic.code == "GL011" and diagnostic.line is None:
        return _locate_types_must_match(diagnostic, file, others)
    if diagnostic.line is None and "version" in diagnostic.message:  # "version not supported"
        found = _VERSION_LINE.search(file.text)
        if found is not None:
            hash_at = file.text.index("#", found.start())
            return diagnostic._replace(line=file.text.count("\n", 0, hash_at) + 1,
                                       column=hash_at - file.text.rfind("\n", 0, hash_at))
    return diagnostic


def _locate_types_must_match(
    diagnostic: Diagnostic, file: ShaderFile, files: Sequence[ShaderFile]
) -> Diagnostic:
    block = _BLOCK_NAME.search(diagnostic.message)
    name = block or _TYPES_MUST_MATCH.search(diagnostic.message)
    if name is None:
        return diagnostic
    ours = _find_global(file, name.group(1))
    if ours is None:
        return diagnostic
    others = [(other, d) for other in files
              if (d := _find_global(other, name.group(1))) is not None]
    where = "".join(f" ({other.stage.value} declaration: {other.path}:{d.line})" for other, d in others)
    return diagnostic._replace(line=ours.line, column=ours.column,
                               message=diagnostic.message + where)


def _find_global(file: ShaderFile, name: str) -> Declaration | None:
    return next((d for d in file.declarations
                 if d.name == name or (d.is_block and d.type_name == name)), None)
