"""`shaderlab check`: run shaders on the GPU and compare them with the reference."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.errors import (
    EXIT_FINDINGS,
    EXIT_OK,
    EXIT_USAGE,
    ShaderlabError,
    UsageError,
)
from shaderlab.glsl.stages import Stage, parse_stage_name
from shaderlab.sandbox.fork import cpu_seconds
from shaderlab.sandbox.worker import Workers

if TYPE_CHECKING:
    from shaderlab.compile.cache import Store

HELP = "run shaders for real and compare their outputs with the NumPy lighting reference"
SPEC_SUFFIXES = (".yaml", ".yml")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("specs", nargs="+", metavar="SPEC_OR_FOLDER", help="spec files or folders of them")
    parser.add_argument("--shader", action="append", default=[], metavar="STAGE=PATH",
                        help="check another file for that stage (vertex or fragment), e.g. a student's")
    parser.add_argument("--samples", type=_count, default=None, metavar="N",
                        help="cases drawn from each spec's input domains (default: the spec's own)")
    parser.add_argument("--seed", type=_count, default=None, metavar="S",
                        help="seed for sampled cases and for the properties' Hypothesis run (replays it)")
    parser.add_argument("--examples", type=_count, default=None, metavar="N",
                        help="Hypothesis examples per property (default: the spec's; 0 skips properties)")
    parser.add_argument("--profile", default=None, metavar="NAME",
                        help="Hypothesis profile for properties: shaderlab-ci (reproducible, the default), "
                             "shaderlab-dev (random, remembers failures in .hypothesis/) or ci "
                             "(Hypothesis' own; the default when CI is set)")
    parser.add_argument("--timeout", type=_seconds, default=10.0, metavar="SECONDS",
                        help="CPU-time limit per spec, properties included (default 10)")
    parser.add_argument("--format", choices=("text", "json", "junit"), default="text")
    parser.add_argument("--output", "-o", type=Path, default=None, metavar="FILE",
                        help="write the report to FILE instead of standard output")
    parser.add_argument("--no-cache", action="store_true",
                        help="neither read nor write the cache of compiles (docs/specs.md#the-cache-of-compiles)")


def _count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError("must be >= 0")
    return value


def _seconds(text: str) -> float:
    try:
        return cpu_seconds(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def parse_overrides(items: list[str]) -> dict[Stage, Path]:
    overrides: dict[Stage, Path] = {}
    for item in items:
        stage_name, sep, path = item.partition("=")
        if not sep or not path:
            raise UsageError(f"--shader {item}: expected STAGE=PATH", hint="e.g. --shader fragment=phong.frag")
        stage = parse_stage_name(stage_name)
        if stage not in (Stage.VERTEX, Stage.FRAGMENT):
            raise UsageError(f"--shader {item}: only vertex and fragment stages can be checked")
        if stage in overrides:
            raise UsageError(f"--shader {stage.value} given twice")
        overrides[stage] = Path(path)
    return overrides


def collect_specs(arguments: list[str]) -> tuple[list[Path], list[str]]:
    """Spec files from files and folders (searched recursively), and one-line errors for the rest."""
    specs: list[Path] = []
    errors: list[str] = []
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            # In a folder, YAML that is not a spec (a grading rubric, CI configuration) is skipped;
            # a spec with a mistake still looks like a spec and gets its error.
            found, unreadable = _specs_in(path)
            errors += unreadable
            if not found and not unreadable:
                errors.append(f"{argument}: no spec files (*.yaml, *.yml) in this folder")
            specs += found
        elif path.is_file():
            specs.append(path)
        elif path.exists():
            errors.append(f"{argument}: not a regular file")
        else:
            errors.append(f"{argument}: file not found")
    return specs, errors


def _specs_in(folder: Path) -> tuple[list[Path], list[str]]:
    """The specs under ``folder``; a file that cannot be read is an error of its own (the other
    specs still run)."""
    from shaderlab.spec.lines import MAX_SPEC_BYTES
    from shaderlab.spec.loader import looks_like_spec

    found: list[Path] = []
    errors: list[str] = []
    for path in sorted(folder.rglob("*")):
        if path.suffix not in SPEC_SUFFIXES:
            continue
        if path.is_symlink() and not path.exists():
            errors.append(f"{path}: a link to nothing ({os.readlink(path)})")
            continue
        if path.is_dir():
            errors.append(f"{path}: a folder named like a spec file; its specs are checked too" if
                          any(path.rglob("*.y*ml")) else f"{path}: a folder named like a spec file")
            continue
        if not path.is_file():
            errors.append(f"{path}: not a regular file")
            continue
        try:
            with path.open("rb") as handle:
                head = handle.read(MAX_SPEC_BYTES + 1)
        except OSError as error:
            errors.append(f"{path}: cannot read: {error.strerror}")
            continue
        if b"\0" in head:
            errors.append(f"{path}: a binary file, not a YAML spec")
        elif looks_like_spec(head.decode("utf-8", errors="replace")):
            found.append(path)
    return found, errors


# OpenBLAS starts a thread per core when numpy loads, and they spin for a while: ~80 ms of CPU
# (`import numpy`: 0.17-0.26 s of CPU, 0.09-0.12 s with one thread) on the core the GPU worker
# starts on. check's arrays are batched small vectors and matrices, which no BLAS thread speeds
# up. A value the user set stays.
BLAS_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")


# What both this process and the GPU worker import (numpy; the job records, whose bindings hold
# the spec's values): loaded once, before the fork, which copies them.
SHARED_MODULES = ("shaderlab.execute.job",)


def run(args: argparse.Namespace) -> int:
    from shaderlab.check.workers import gpu_workers
    from shaderlab.sandbox.job import preload

    if "numpy" not in sys.modules and not any(os.environ.get(name) for name in BLAS_THREAD_VARS):
        os.environ["OPENBLAS_NUM_THREADS"] = "1"
    # The GPU worker is forked after the shared imports and before the rest: its own imports
    # (moderngl, the runners), its EGL context and the driver's start run on the second core
    # while this process imports the checker, loads the specs, compiles and builds the cases.
    preload(*SHARED_MODULES)
    workers = gpu_workers()
    workers.start()
    try:
        return _run(args, workers)
    finally:
        workers.close(wait=False)  # the report is out: the command does not wait for the teardown


def _run(args: argparse.Namespace, workers: Workers) -> int:
    from shaderlab.check.run import CheckOptions, check_spec
    from shaderlab.compile import find_compiler
    from shaderlab.report.output import check_target, write_report

    overrides = parse_overrides(args.shader)
    for stage, path in overrides.items():
        if not path.is_file():
            raise UsageError(f"--shader {stage.value}={path}: file not found")
    specs, errors = collect_specs(args.specs)
    if args.output is not None:
        check_target(args.output, [*specs, *overrides.values()])
    compiler = find_compiler()
    if args.profile is not None:
        from shaderlab.properties.profiles import check_profile

        check_profile(args.profile)
    store = None if args.no_cache else open_store(specs)
    options = CheckOptions(samples=args.samples, seed=args.seed, timeout=args.timeout,
                           examples=args.examples, profile=args.profile, workers=workers, cache=store)
    results = []
    for spec in specs:
        try:
            results.append(check_spec(spec, overrides, options, compiler))
        except ShaderlabError as error:
            errors.append(str(error))
        except (Exception, RecursionError) as error:  # noqa: BLE001 - one spec never loses the others
            errors.append(f"{spec}: internal error ({type(error).__name__}: {error}); "
                          "the other specs were checked (please report this with the spec)")
    for stage in overrides:
        if results and not any(stage.value in r.shaders for r in results):
            errors.append(f"--shader {stage.value}=...: none of the specs has a {stage.value} stage")
    # Imported once the specs ran: the records it formats (shaderlab.compare.results) load while
    # the GPU shades (shaderlab.check.run._overlapped), not before the first job is handed over.
    from shaderlab.report.check_formats import CHECK_FORMATS

    report = CHECK_FORMATS[args.format](results, errors)
    if args.output is not None:
        shaders = [Path(path) for result in results for path in result.shaders.values()]
        write_report(args.output, report, [*specs, *overrides.values(), *shaders])
    else:
        sys.stdout.write(report)
        sys.stdout.flush()  # the report first, then the errors on stderr
    if store is not None and store.warning is not None:
        print(f"shaderlab: warning: {store.warning}", file=sys.stderr)
    for line in errors:
        print(f"shaderlab: error: {line}", file=sys.stderr)
    if errors:
        return EXIT_USAGE
    return EXIT_FINDINGS if any(not r.passed for r in results) else EXIT_OK


def open_store(specs: list[Path]) -> Store | None:
    """The store of the specs' compiles: the cache folder lint uses for files there (the nearest
    project's ``.shaderlab_cache``; ``cache`` and ``cache-dir`` of its [tool.shaderlab]), None
    where SHADERLAB_NO_CACHE or ``cache = false`` turns it off."""
    from shaderlab.compile.cache import (
        Store,
        cache_disabled,
        cache_folder,
        common_folder,
    )
    from shaderlab.compile.project import pyprojects_above

    if cache_disabled() or not specs:
        return None
    common = common_folder([str(spec) for spec in specs])
    enabled, configured = True, None
    if pyprojects_above(common):  # only a pyproject.toml can configure it
        from shaderlab.lint.config import cache_settings

        enabled, configured = cache_settings(common)
    return Store(cache_folder(common, configured)) if enabled else None
