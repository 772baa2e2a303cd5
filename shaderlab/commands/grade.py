"""`shaderlab grade`: score a class of student shaders against a rubric."""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from shaderlab.commands.check import _seconds
from shaderlab.errors import EXIT_OK, EXIT_USAGE, UsageError

HELP = "grade student shaders against a rubric: scores, feedback, Gradescope results.json, CSV, HTML"
GRADESCOPE_ROOT_ENV = "SHADERLAB_GRADESCOPE_ROOT"
GRADESCOPE_ROOT = "/autograder"
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("rubric", type=Path, metavar="RUBRIC",
                        help="the rubric YAML (see shader_specs/assignment.yaml), or 'merge' to join slices")
    parser.add_argument("submissions", type=Path, nargs="*", metavar="SUBMISSIONS",
                        help="a folder with one sub-folder per student, or one submission folder "
                             "(after 'merge': the --out folders of the slices)")
    parser.add_argument("--shard", metavar="K/N", help="grade slice K of N of the class (see 'grade merge')")
    parser.add_argument("--out", type=Path, metavar="DIR", help="where results.json, reports and summary.csv go")
    parser.add_argument("-j", "--jobs", type=_jobs, default=1, metavar="N", help="grade N submissions at once")
    parser.add_argument("--timeout", type=_seconds, default=None, metavar="SECONDS",
                        help="CPU-time limit per part, instead of the rubric's")
    parser.add_argument("--format", choices=("text", "json"), default="text",
                        help="the class summary on standard output (json: no progress bar)")
    parser.add_argument("--no-pictures", action="store_true", help="skip the rendered pictures in the reports")
    parser.add_argument("--gradescope", action="store_true",
                        help="the whole run_autograder: read ROOT/submission, write ROOT/results/results.json")
    parser.add_argument("--gradescope-root", type=Path, default=None, metavar="ROOT",
                        help=f"Gradescope's folder (default ${GRADESCOPE_ROOT_ENV} or {GRADESCOPE_ROOT})")


def _jobs(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError("must be a whole number >= 1")
    return value


class ProgressBar:
    """``[#####-----] 3/10 grading ada`` on one terminal line, redrawn in place."""

    WIDTH = 24

    def __init__(self, stream) -> None:  # type: ignore[no-untyped-def]
        self.stream = stream

    def __call__(self, done: int, total: int, student: str) -> None:
        filled = self.WIDTH * done // max(total, 1)
        bar = "#" * filled + "-" * (self.WIDTH - filled)
        self.stream.write(f"\r\x1b[2K[{bar}] {done}/{total} {student[:40]}")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\r\x1b[2K")
        self.stream.flush()


def run(args: argparse.Namespace) -> int:
    from shaderlab.check.workers import gpu_workers
    from shaderlab.grade import GradeOptions, find_submissions, grade_class, load_rubric
    from shaderlab.grade.runner import GradingInterrupted, preload_children
    from shaderlab.grade.submissions import hidden_folders
    from shaderlab.lint.config import config_for

    if str(args.rubric) == "merge":
        return _merge(args)
    if len(args.submissions) > 1:
        raise UsageError("give one SUBMISSIONS folder", hint="shaderlab grade rubric.yaml submissions/ --out grades/")
    args.submissions = args.submissions[0] if args.submissions else None
    rubric = load_rubric(args.rubric)
    config_for(rubric.path)  # the instructor's [tool.shaderlab]: a mistake in it stops the run here
    if args.gradescope:
        return _gradescope(args, rubric)
    if args.submissions is None or args.out is None:
        raise UsageError("give SUBMISSIONS and --out DIR (or --gradescope)",
                         hint="shaderlab grade rubric.yaml submissions/ --out grades/")
    from shaderlab.grade.write import prepare, write_class, write_student

    submissions = find_submissions(args.submissions, rubric)
    if args.shard is not None:
        from shaderlab.grade.merge import shard

        submissions = shard(submissions, args.shard)
    hidden = hidden_folders(args.submissions)
    if hidden:
        print(f"shaderlab: note: {len(hidden)} folder(s) whose name starts with a dot are not graded: "
              + ", ".join(hidden), file=sys.stderr)
    cores = os.cpu_count() or 1
    if args.jobs > cores:
        # More at once would only share the cores (the limits count CPU time, so the grades would
        # not change) and multiply the memory: each part's child holds a GL context.
        print(f"shaderlab: note: -j {args.jobs} is more than this machine's {cores} cores; grading "
              f"{cores} submissions at once", file=sys.stderr)
        args.jobs = cores
    prepare(args.out)
    bar = ProgressBar(sys.stderr) if args.format == "text" and sys.stderr.isatty() else None
    preload_children()
    # -j warm workers, forked from this thread, grade the parts and draw the pictures.
    workers = gpu_workers(args.jobs)
    workers.start()
    try:
        results = grade_class(rubric, submissions, GradeOptions(timeout=args.timeout, workers=workers), args.jobs,
                              bar, lambda r: write_student(rubric, r, args.out / r.slug, not args.no_pictures,
                                                           args.timeout, workers))
    except GradingInterrupted as stopped:
        if bar is not None:
            bar.close()
        write_class(rubric, stopped.results, args.out)  # the students graded so far keep their grades
        print(f"shaderlab: interrupted: {len(stopped.results)} of {len(submissions)} submissions graded; "
              f"their scores are in {args.out}/summary.csv", file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        workers.close(wait=False)
    if bar is not None:
        bar.close()
    write_class(rubric, results, args.out)
    _summary(args, rubric, results)
    return _internal_errors(results)


def _merge(args: argparse.Namespace) -> int:
    """``shaderlab grade merge DIR... --out OUT``: the slices' students in one class."""
    from shaderlab.grade.merge import merge
    from shaderlab.grade.write import prepare, write_class

    if not args.submissions or args.out is None:
        raise UsageError("give the slices' folders and --out DIR", hint="shaderlab grade merge slice-*/ --out grades/")
    prepare(args.out)
    rubric, results = merge(args.submissions, args.out)
    write_class(rubric, results, args.out)
    _summary(args, rubric, results)
    return EXIT_OK


def _internal_errors(results) -> int:  # type: ignore[no-untyped-def]
    """Parts shaderlab failed to grade are named on stderr, and the exit code says regrade."""
    failed = [(r.student, p) for r in results for p in r.internal_errors]
    for student, part in failed:
        why = part.detail.removeprefix(f"FAIL {part.name}: ")
        print(f"shaderlab: error: {student}: {part.name}: {why}", file=sys.stderr)
    return EXIT_USAGE if failed else EXIT_OK


def _summary(args: argparse.Namespace, rubric, results) -> None:  # type: ignore[no-untyped-def]
    from shaderlab.grade.outputs import class_summary

    if args.format == "json":
        sys.stdout.write(json.dumps(class_summary(rubric, results), indent=2) + "\n")
        return
    for result in results:
        parts = ", ".join(f"{p.name} {p.score}" + (f" ({p.reason})" if p.reason else "") for p in result.parts)
        print(f"{result.student}: {result.score}/{result.max_score} ({parts})")
    print(f"{len(results)} submission{'s' if len(results) != 1 else ''} graded; "
          f"reports in {args.out}/index.html, scores in {args.out}/summary.csv")


def _gradescope(args: argparse.Namespace, rubric) -> int:  # type: ignore[no-untyped-def]
    """Gradescope runs one container per submission: this process grades exactly that one."""
    from shaderlab.check.workers import gpu_workers
    from shaderlab.grade import GradeOptions, find_submissions, grade_submission
    from shaderlab.grade.outputs import instructor_text, write_results_json
    from shaderlab.grade.runner import preload_children

    root = args.gradescope_root or Path(os.environ.get(GRADESCOPE_ROOT_ENV, GRADESCOPE_ROOT))
    folder = (args.submissions[0] if args.submissions else None) or root / "submission"
    submission = find_submissions(folder, rubric, single=True)[0]
    preload_children()
    with gpu_workers() as workers:  # one GL context for all the parts
        workers.start()
        result = grade_submission(rubric, submission, GradeOptions(timeout=args.timeout, workers=workers))
    target = (args.out or root / "results") / "results.json"
    try:
        write_results_json(target, rubric, result)
    except OSError as error:
        raise UsageError(f"cannot write results.json: {error.strerror}", path=str(target)) from None
    sys.stdout.write(instructor_text(rubric, result))  # Gradescope's stdout: instructors only
    return _internal_errors([result])
