"""``shaderlab lint PATH...``: glslang's compile and link checks plus shaderlab's rules."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from shaderlab.commands.lint_record import Run, record
from shaderlab.diagnostics import Severity
from shaderlab.errors import EXIT_FINDINGS, EXIT_OK, EXIT_USAGE, UsageError
from shaderlab.glsl.stages import Stage, parse_stage_name
from shaderlab.lint.api import LintResult
from shaderlab.lint.cache import CachedLint, lint_cached
from shaderlab.lint.codes import catalog
from shaderlab.report.lint_formats import FORMATS, LintReport
from shaderlab.report.output import check_target, write_report

HELP = "check GLSL shaders with glslang and shaderlab's rules"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("paths", nargs="+", metavar="PATH", help="shader files and folders to search")
    parser.add_argument("--stage", type=_stage, metavar="STAGE",
                        help="stage of files whose extension and pragma do not say "
                             "(" + ", ".join(s.value for s in Stage) + ")")
    parser.add_argument("--format", choices=list(FORMATS), default="text", help="output format")
    parser.add_argument("--output", "-o", metavar="FILE", help="write the report here instead of stdout")
    parser.add_argument("--strict", action="store_true", help="warnings fail the run too")
    parser.add_argument("--verbose", "-v", action="store_true",
                        help="also say which shaders are linked with no other stage, and why")
    parser.add_argument("--driver", action="store_true",
                        help="also compile with this machine's OpenGL driver (in a child process; "
                             "programs are linked, single files only compiled) and report where it "
                             "and glslang disagree (SL801-SL803); glslang decides the exit status")
    parser.add_argument("--no-cache", action="store_true",
                        help="neither read nor write the cache of findings (docs/lint.md#cache)")
    fixing = parser.add_mutually_exclusive_group()
    fixing.add_argument("--fix", action="store_true",
                        help="apply the safe fixes (SL201, SL401, SL402, SL403) to the files, then "
                             "report what is left")
    fixing.add_argument("--diff", action="store_true",
                        help="show the fixes as a unified diff instead of writing them; exit 1 "
                             "when there is one")


def _stage(name: str) -> Stage:
    try:
        return parse_stage_name(name)
    except UsageError as error:  # argparse turns ArgumentTypeError into a usage message
        raise argparse.ArgumentTypeError(str(error)) from None


def exit_code(result: LintResult, strict: bool) -> int:
    if result.problems:
        return EXIT_USAGE
    failing = result.count(Severity.ERROR) + (result.count(Severity.WARNING) if strict else 0)
    return EXIT_FINDINGS if failing else EXIT_OK


def run(args: argparse.Namespace) -> int:
    started = time.time()
    if args.output:
        check_target(Path(args.output), map(Path, args.paths))
    recordable = _recordable(args)
    linted = _lint(args, sources=recordable is not None)
    result = linted.result
    if args.diff:
        return _show_diff(result)
    if args.fix:
        result = _fix(result, args)
    said = [f"shaderlab: error: {problem}\n" for problem in result.problems]
    # docs/lint-programs.md: which files were left unlinked, when a program was likely meant.
    said += [f"shaderlab: note: {note}\n" for note in (result.details if args.verbose else result.notes)]
    sys.stderr.write("".join(said))
    report = LintReport(result.diagnostics, [str(p) for p in result.checked],
                        [str(p) for p in result.problems], catalog(), strict=args.strict)
    text = FORMATS[args.format](report)
    if args.output:
        write_report(Path(args.output), text, result.checked)
    else:
        sys.stdout.write(text)
    code = exit_code(result, args.strict)
    if recordable is not None and linted.sources is not None and linted.store is not None \
            and linted.warning is None:
        record(recordable, linted.sources, started, code, text, "".join(said), str(linted.store.root))
    return code


def _recordable(args: argparse.Namespace) -> Run | None:
    """The run, when a later one may replay its report (shaderlab.commands.lint_record)."""
    if args.output or args.fix or args.diff or args.driver or args.no_cache or args.stage:
        return None
    return Run(tuple(args.paths), args.format, args.strict, args.verbose)


def _show_diff(result: LintResult) -> int:
    """ruff's --diff: the diffs on stdout, a count on stderr, 1 when anything would change."""
    from shaderlab.lint.fix_files import fix_files, unified_diff

    for problem in result.problems:
        print(f"shaderlab: error: {problem}", file=sys.stderr)
    fixes = fix_files(result.diagnostics)
    for fix in fixes:
        sys.stdout.write(unified_diff(fix))
    count = sum(len(fix.applied) for fix in fixes)
    print(f"would fix {_findings(count)} in {_files(len(fixes))}", file=sys.stderr)
    if result.problems:
        return EXIT_USAGE
    return EXIT_FINDINGS if fixes else EXIT_OK


def _fix(result: LintResult, args: argparse.Namespace) -> LintResult:
    """The files fixed and linted again: the report then shows what is left."""
    from shaderlab.lint.fix_files import fix_files, write_fixes

    fixes = fix_files(result.diagnostics, stage=args.stage)
    write_fixes(fixes)
    count = sum(len(fix.applied) for fix in fixes)
    print(f"fixed {_findings(count)} in {_files(len(fixes))}", file=sys.stderr)
    return _lint(args).result if fixes else result


def _lint(args: argparse.Namespace, sources: bool = False) -> CachedLint:
    linted = lint_cached(args.paths, args.stage, driver=args.driver, cache=not args.no_cache,
                         sources=sources)
    if linted.warning is not None and not getattr(args, "cache_warned", False):  # --fix lints twice
        print(f"shaderlab: warning: {linted.warning}", file=sys.stderr)
        args.cache_warned = True
    return linted


def _findings(count: int) -> str:
    return f"{count} finding{'' if count == 1 else 's'}"


def _files(count: int) -> str:
    return f"{count} file{'' if count == 1 else 's'}"
