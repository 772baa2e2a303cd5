"""The lint API: ``lint_paths`` collects, reads and pairs the files (shaderlab.lint.files), runs
glslang and the rules over them (shaderlab.lint.part, over the cores by shaderlab.lint.shares),
applies each file's configuration and suppressions, and returns every finding as a Diagnostic.

The programs are those of ``[tool.shaderlab.programs]`` where a project declares them, else
files with the same stem in one folder (``phong.vert`` + ``phong.frag``); shaderlab.lint.programs
chooses them. A program's file on disk that was not named (pre-commit passes only changed files)
is linked too, but findings are reported only for the files asked for. The rules are the
registry in shaderlab.lint.rules (``shaderlab rules`` and docs/rules.md list them).

A file that cannot be checked at all (missing, unreadable, binary, not UTF-8, unknown stage) is
a problem of the LintResult, not a finding: the command reports it as a one-line error and still
checks the other files.
"""
from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from shaderlab.compile import Compiler, find_compiler
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import Stage
from shaderlab.lint.files import (
    ShaderFile,
    collect_files,
    group_programs,
    load_shader,
)

if TYPE_CHECKING:
    from shaderlab.lint.config import Config
    from shaderlab.lint.programs import Plan
    from shaderlab.lint.rules.base import Rule


def all_rules() -> dict[str, Rule]:
    """Every rule, keyed by code (shaderlab.lint.rules.RULES). The families are imported on
    first use, not with this module: lint_paths loads them while glslang builds its symbol
    tables on another thread."""
    from shaderlab.lint.rules import RULES

    return RULES


class LintResult(NamedTuple):
    diagnostics: list[Diagnostic]
    problems: list[ShaderlabError]  # files that could not be checked
    checked: list[Path]
    notes: tuple[str, ...] = ()  # files left unlinked where no programs are declared
    details: tuple[str, ...] = ()  # files in no declared program (said with --verbose)

    def count(self, severity: Severity) -> int:
        return sum(1 for d in self.diagnostics if d.severity is severity)


def lint_paths(
    paths: Sequence[str],
    stage: Stage | None = None,
    compiler: Compiler | None = None,
    rules: Mapping[str, Rule] | None = None,
    *,
    driver: bool = False,
    config: Config | None = None,
    suppressions: bool = True,
) -> LintResult:
    """Lint ``paths``. Each file's [tool.shaderlab] (shaderlab.lint.config) is found by walking up from
    it unless ``config`` is given; ``driver`` also compiles with the GL driver (SL801-SL803);
    ``rules``: all_rules() when not given. ``suppressions=False`` ignores the files' noqa comments
    (grading: a student's comment must not cancel a deduction)."""
    read = read_files(paths, stage, config)
    if not read.files:
        return LintResult([], read.problems, [])
    compiler = compiler or find_compiler()
    with glslang_soon(compiler, read.files):  # meanwhile, here: the rules and lint's modules load
        plan = plan_files(read, config)
        found = lint_planned(read.files, plan, compiler, rules, read.configs, driver, suppressions)
    return LintResult(found, [*read.problems, *plan.problems], [f.path for f in read.files],
                      plan.notes, plan.details)


class ReadFiles(NamedTuple):
    files: list[ShaderFile]  # the files asked for, read
    configs: dict[Path, Config]  # each file's configuration (partners' are added when planned)
    problems: list[ShaderlabError]
    given: Config | None  # the configuration given for every file, if any


def read_files(paths: Sequence[str], stage: Stage | None, config: Config | None = None) -> ReadFiles:
    """The files ``paths`` name or hold, read, with their configurations; what could not be."""
    from shaderlab.lint.config import config_for, config_for_file, extensions

    try:
        configs_of_paths = [config or config_for(Path(name)) for name in paths]
    except ShaderlabError as error:
        return ReadFiles([], {}, [error], config)
    candidates, problems = collect_files(paths, extensions(configs_of_paths))
    files: list[ShaderFile] = []
    configs: dict[Path, Config] = {}
    for path in candidates:
        try:
            file_config = config or config_for_file(path)  # collect_files gives no folder
            mapped = file_config.stages.get(path.suffix.lower())
            files.append(load_shader(path, mapped or stage))
            configs[files[-1].path] = file_config
        except ShaderlabError as error:
            problems.append(error)
    return ReadFiles(files, configs, problems, config)


@contextmanager
def glslang_soon(compiler: Compiler, files: Sequence[ShaderFile]) -> Iterator[None]:
    """In-process, glslang's symbol tables for ``files`` are built on another thread while the
    block runs (the rules load meanwhile); the block ends once that thread has."""
    if not compiler.library:
        yield
        return
    from shaderlab.compile.inprocess import prepare_symbol_tables_soon
    from shaderlab.compile.libglslang import wait_for_background

    prepare_symbol_tables_soon(compiler, (f.text.encode() for f in files))
    try:
        yield
    finally:
        wait_for_background()


def plan_files(read: ReadFiles, given: Config | None = None) -> Plan:
    """The programs of the files read, with their partners' configurations added to
    ``read.configs``."""
    from shaderlab.lint.config import DEFAULT, config_for
    from shaderlab.lint.programs import plan_programs

    configs = read.configs

    def config_of(file: ShaderFile) -> Config:
        if file.path not in configs:  # a partner: its own configuration gives its options
            try:
                configs[file.path] = given or config_for(file.path)
            except ShaderlabError:  # reported when that file is linted itself
                configs[file.path] = DEFAULT
        return configs[file.path]

    plan = plan_programs(read.files, config_of)
    for file in plan.files:
        config_of(file)
    return plan


def lint_planned(asked_files: Sequence[ShaderFile], plan: Plan, compiler: Compiler,
                 rules: Mapping[str, Rule] | None, configs: Mapping[Path, Config], driver: bool,
                 suppressions: bool = True, selecting: Sequence[ShaderFile] | None = None,
                 ) -> list[Diagnostic]:
    """The findings of ``asked_files``, sorted, linked as ``plan`` says. The rules that run are
    those the configuration of any of ``selecting`` (default: ``asked_files``) selects."""
    from shaderlab.lint.noqa import apply_suppressions

    # pre-commit passes only the changed files: phong.frag alone is still linked with the
    # phong.vert beside it, but only the files asked for are reported on.
    asked = {str(f.path): f for f in asked_files}
    # A rule no file's configuration selects is not run (and without AST rules, no AST is read);
    # a rule off by default (its precision on real code is too low) runs where select names it.
    every = all_rules() if rules is None else rules
    off = {code for code, rule in every.items() if not getattr(rule, "enabled_by_default", True)}

    def selected(config: Config, code: str, path: str) -> bool:
        return config.enabled(code, path) and (code not in off or config.names(code))

    choosing = [(str(f.path), configs[f.path]) for f in (asked_files if selecting is None else selecting)]
    rules = {code: rule for code, rule in every.items()
             if any(selected(c, code, path) for path, c in choosing)}
    found = lint_files(plan.files, compiler, rules, configs=configs, driver=driver,
                       linking=(plan.singles, plan.programs))
    by_path = {str(path): c for path, c in configs.items() if str(path) in asked}

    def enabled(code: str, path: str) -> bool:
        return selected(by_path[path], code, path) if path in by_path else True

    reported = [d for d in found if d.path in asked and enabled(d.code, d.path)]
    if not suppressions:
        return sorted(reported, key=Diagnostic.sort_key)
    diagnostics = apply_suppressions(reported, {p: f.text for p, f in asked.items()}, enabled)
    return sorted(diagnostics, key=Diagnostic.sort_key)


def lint_files(
    files: Sequence[ShaderFile], compiler: Compiler, rules: Mapping[str, Rule],
    configs: Mapping[Path, Config] | None = None, driver: bool = False,
    linking: tuple[list[ShaderFile], list[list[ShaderFile]]] | None = None,
) -> list[Diagnostic]:
    """Every finding for ``files``, linked as ``linking`` says ((singles, programs); by stem
    when not given)."""
    # lint_part is imported here, not with this module: a run served by the cache never needs it
    from shaderlab.lint.part import lint_part
    from shaderlab.lint.shares import lint_in_shares, shares

    singles, programs = group_programs(files) if linking is None else linking
    by_path = {f.path: f for f in files}
    parts = shares(singles, programs, compiler, driver)
    if driver:  # one share (see shares), linted in this process
        glslang, found = lint_part(singles, programs, by_path, compiler, rules, configs, driver)
        return glslang + found
    return lint_in_shares(files, parts, by_path, compiler, rules, configs)


