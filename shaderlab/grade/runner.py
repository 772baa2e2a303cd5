"""Grade submissions: each part of each submission as one job on a warm worker, with limits.

A worker (shaderlab.sandbox.worker) is a child that makes its GL context once and then runs
part after part, each under the part's own CPU-time and memory limits; a part that hits them or
crashes takes its worker along, and a fresh one serves the next part. Why a job per part and not
per spec: the part is what a student is scored on, and one job covers everything a submission can
make run long or crash -- glslang on a pathological file, the GL driver, the NumPy comparison of
what came back -- under one CPU-time and memory limit, so a runaway Gouraud shader costs its own
part and the other parts still score. Inside the worker the checker runs in-process (it is
already isolated). ``-j N`` grades N submissions at once on N workers, from threads of the
parent, which only wait on the workers and add up scores.
"""
from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from decimal import Decimal
from pathlib import Path

from shaderlab.check.workers import gpu_workers
from shaderlab.compare.results import SpecResult
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import Stage
from shaderlab.grade import feedback
from shaderlab.grade.rubric import Part, Rubric
from shaderlab.grade.scoring import deductions, fraction, part_score, spec_passed
from shaderlab.grade.submissions import Submission, part_files
from shaderlab.sandbox.worker import Workers

# A part shaderlab itself could not grade (a bug, a missing tool): never the student's fault, so
# the command exits non-zero and the instructor regrades instead of trusting the 0.
INTERNAL_ERROR = "internal error"
INTERNAL_MESSAGE = "shaderlab could not grade this part (not a fault of the shader)"
GRADING_PROFILE = "shaderlab-ci"  # shaderlab.properties.profiles.CI_PROFILE (not imported: hypothesis)


# What every part's child imports, loaded once into this process, which the children are forked
# from: with no bytecode cache (PYTHONDONTWRITEBYTECODE) importing them costs ~0.3 s per child
# otherwise. Modules that do not exist are skipped. Not Hypothesis (~0.17 s of CPU, before the
# first worker could start): only the one failure a part's feedback shows is shrunk, and the
# worker that meets one imports it then, once.
CHILD_PRELOAD = ("shaderlab.grade.runner", "shaderlab.check.run", "shaderlab.lint.api", "shaderlab.report.pictures",
                 "shaderlab.properties.runner")


def preload_children() -> None:
    """Import CHILD_PRELOAD here before the first child is forked; it changes nothing but
    start-up time."""
    from shaderlab.sandbox.job import preload

    preload(*CHILD_PRELOAD)


@dataclass(frozen=True)
class PartJob:
    specs: tuple[str, ...]
    files: dict[Stage, str]
    lint: bool  # run the linter (for deductions and for feedback on a failing part)
    config_from: str = ""  # the instructor's folder: its [tool.shaderlab] is the only one that counts
    shrink_every_failure: bool = False  # as check does; the feedback is the same (only one case is shown)


@dataclass(frozen=True)
class PartOutcome:
    # per spec, in the part's order: its result, or why it could not be checked with this submission
    checks: tuple[SpecResult | str, ...]
    findings: tuple[Diagnostic, ...]

    @property
    def results(self) -> tuple[SpecResult, ...]:
        return tuple(c for c in self.checks if not isinstance(c, str))


def grade_part_job(job: PartJob) -> PartOutcome:
    """The child's work: check every spec with the student's files, then lint them."""
    from shaderlab.check.run import CheckOptions, check_spec
    from shaderlab.compile import find_compiler

    compiler = find_compiler()
    overrides = {stage: Path(path) for stage, path in job.files.items()}
    # The derandomized profile whatever the environment (CI selects Hypothesis' own otherwise):
    # the same submission gets the same shrunk case on a laptop, in CI and on Gradescope. Only
    # the failure the feedback shows is shrunk (feedback.spec_lines shows one case).
    options = CheckOptions(isolate=False, profile=GRADING_PROFILE, shrink_shown=not job.shrink_every_failure)
    checks: list[SpecResult | str] = []
    for spec in job.specs:
        try:
            checks.append(check_spec(Path(spec), overrides, options, compiler))
        except ShaderlabError as error:  # e.g. the shader lacks a uniform the spec sets
            checks.append(str(error))
    findings: tuple[Diagnostic, ...] = ()
    if job.lint:
        from shaderlab.lint.api import lint_paths
        from shaderlab.lint.config import config_for

        try:
            # Only the instructor's configuration counts (its include and defines too): a
            # pyproject.toml or a noqa comment in the submission must not cancel the rubric's
            # deductions. The submission's files are linked with each other by name, not by the
            # course's programs.
            course = config_for(Path(job.config_from))._replace(programs=(), declares_programs=False)
            findings = tuple(lint_paths([str(p) for p in job.files.values()], compiler=compiler,
                                        config=course, suppressions=False).diagnostics)
        except ShaderlabError:
            findings = ()  # lint findings only add explanations (and deductions): the checks stand
    return PartOutcome(tuple(checks), findings)


@dataclass(frozen=True)
class PartResult:
    name: str
    score: Decimal
    max_score: Decimal
    status: str  # "passed" | "failed"
    visibility: str
    reason: str | None  # why it failed, in a word or two ("missing file", "timeout", "wrong output")
    output: str  # what the student may read
    detail: str  # everything, for the instructor
    results: tuple[SpecResult, ...] = field(default=(), compare=False)
    files: dict[str, str] = field(default_factory=dict, compare=False)  # stage -> resolved path (pictures)
    file_problem: str | None = None  # a missing, misnamed or refused file: told even for a hidden part

    @property
    def passed(self) -> bool:
        return self.status == "passed"


@dataclass(frozen=True)
class SubmissionResult:
    student: str
    slug: str
    folder: str
    parts: tuple[PartResult, ...]
    execution_time: float = field(compare=False)  # measured: varies run to run

    @property
    def score(self) -> Decimal:
        return sum((p.score for p in self.parts), Decimal(0))

    @property
    def max_score(self) -> Decimal:
        return sum((p.max_score for p in self.parts), Decimal(0))

    @property
    def internal_errors(self) -> tuple[PartResult, ...]:
        return tuple(p for p in self.parts if p.reason == INTERNAL_ERROR)


@dataclass(frozen=True)
class GradeOptions:
    timeout: float | None = None  # overrides every part's own limit
    isolate: bool = True  # False: in this process (tests of scoring only)
    # Warm workers the parts run on (shaderlab.check.workers); None: a child per part
    # (grade_class makes a pool of ``jobs`` workers itself).
    workers: Workers | None = field(default=None, compare=False)
    # Shrink every failing property, not only the one the feedback shows: the same scores and
    # feedback, several times slower (tests compare the two).
    shrink_every_failure: bool = False


def grade_submission(rubric: Rubric, submission: Submission, options: GradeOptions = GradeOptions()) -> SubmissionResult:
    started = time.perf_counter()
    paths = feedback.Paths(submission.folder, rubric.path.parent)
    parts = tuple(_grade_part(rubric, part, submission, paths, options) for part in rubric.parts)
    return SubmissionResult(submission.student, submission.slug, str(submission.folder), parts,
                            time.perf_counter() - started)


def _grade_part(rubric: Rubric, part: Part, submission: Submission, paths: feedback.Paths,
                options: GradeOptions) -> PartResult:
    located = part_files(submission, part)
    if located.problem is not None:
        return replace(_failed(part, located.reason, located.problem), file_problem=located.problem)
    job = PartJob(tuple(str(s) for s in part.specs), {s: str(p) for s, p in located.files.items()},
                  lint=True, config_from=str(rubric.path.parent),
                  shrink_every_failure=options.shrink_every_failure)
    outcome = _run(job, part, rubric, options)
    if isinstance(outcome, str):
        reason, _, message = outcome.partition(": ")
        return _failed(part, reason, message, {s.value: str(p) for s, p in located.files.items()})
    return _scored(part, outcome, paths, {s.value: str(p) for s, p in located.files.items()})


def _run(job: PartJob, part: Part, rubric: Rubric, options: GradeOptions) -> PartOutcome | str:
    """The outcome, or "reason: message" when the child timed out, crashed or ran out of memory."""
    from shaderlab.sandbox.job import ChildFailure, run_isolated

    if not options.isolate:
        return grade_part_job(job)
    limits = {} if rubric.memory_limit is None else {"memory_limit": rubric.memory_limit}
    timeout = options.timeout if options.timeout is not None else part.timeout
    run = run_isolated if options.workers is None else options.workers.run
    try:
        outcome = run(grade_part_job, (job,), timeout=timeout, **limits)
    except ShaderlabError as error:  # raised in the child: the tool, not the student, failed
        return f"{INTERNAL_ERROR}: {INTERNAL_MESSAGE}: {error}"
    if isinstance(outcome, ChildFailure):
        if outcome.reason == "timeout":
            return f"timeout: {outcome.message} (the part's limit); look for a loop that does not end"
        if outcome.reason == "error":  # a Python exception in the child: a bug in shaderlab
            return f"{INTERNAL_ERROR}: {INTERNAL_MESSAGE}: {outcome.message}"
        return f"{outcome.reason}: {outcome.message}"
    return outcome


def _failed(part: Part, reason: str, message: str, files: dict[str, str] | None = None) -> PartResult:
    text = f"FAIL {part.name}: {message}"
    # An internal error's text is the grader's (paths, a Python error): the student reads only that
    # the part could not be graded.
    shown = f"FAIL {part.name}: {INTERNAL_MESSAGE}" if reason == INTERNAL_ERROR else text
    return PartResult(part.name, Decimal("0.00"), Decimal(str(part.points)).quantize(Decimal("0.01")),
                      "failed", part.visibility, reason, feedback.student_text(part.hidden, False, shown), text,
                      files=files or {})


def _scored(part: Part, outcome: PartOutcome, paths: feedback.Paths, files: dict[str, str]) -> PartResult:
    findings = tuple(d for d in outcome.findings if d.severity is not Severity.NOTE)
    deducted = deductions(part, findings)
    score = part_score(part, fraction(part, outcome.checks), deducted)
    passed = all(spec_passed(c) for c in outcome.checks)
    lines: list[str] = []
    for check in outcome.checks:
        if isinstance(check, str):
            lines.append(f"FAIL {_relative_error(check, paths)}")
        else:
            lines += feedback.spec_lines(check, paths, findings if not check.passed else ())
    lines += feedback.lint_lines(findings if deducted else (), paths, {c: p for c, p in deducted.items()})
    maximum = Decimal(str(part.points)).quantize(Decimal("0.01"))
    header = f"{part.name}: {score}/{maximum}"
    text = "\n".join([header, *lines])
    reason = None if passed else _reason(outcome)
    status = "passed" if passed else "failed"
    return PartResult(part.name, score, maximum, status, part.visibility, reason,
                      feedback.student_text(part.hidden, passed, text), text, outcome.results, files)


def _relative_error(text: str, paths: feedback.Paths) -> str:
    head, sep, rest = text.partition(":")
    if sep and head.endswith((".yaml", ".yml")):
        return paths.show(head) + sep + rest
    return text


def _reason(outcome: PartOutcome) -> str:
    for check in outcome.checks:
        if isinstance(check, str):
            return "cannot check"
        if not check.passed and check.reason:
            return check.reason
    return "properties fail"


Progress = Callable[[int, int, str], None]  # (done, total, student): at the start and end of each


def grade_class(rubric: Rubric, submissions: Sequence[Submission], options: GradeOptions = GradeOptions(),
                jobs: int = 1, progress: Progress | None = None,
                finish: Callable[[SubmissionResult], None] | None = None) -> list[SubmissionResult]:
    """Every submission, ``jobs`` at a time; results in the submissions' (sorted) order.
    ``finish`` runs in the grading thread right after each submission (writing its report)."""
    if options.isolate and options.workers is None:
        preload_children()
        # ``jobs`` warm workers, forked from this thread (they die with it), each serving parts
        # one after another: a part pays no process start nor GL context of its own.
        with gpu_workers(jobs) as workers:
            workers.start()
            return grade_class(rubric, submissions, replace(options, workers=workers), jobs, progress, finish)
    results: list[SubmissionResult | None] = [None] * len(submissions)
    done = 0
    lock = threading.Lock()

    def one(index: int) -> None:
        nonlocal done
        if progress is not None:
            with lock:
                progress(done, len(submissions), submissions[index].student)
        results[index] = graded = grade_submission(rubric, submissions[index], options)
        if finish is not None:
            finish(graded)
        with lock:  # one progress line at a time, counts in order
            done += 1
            if progress is not None:
                progress(done, len(submissions), submissions[index].student)

    try:
        if jobs <= 1:
            for index in range(len(submissions)):
                one(index)
        else:
            pool = ThreadPoolExecutor(max_workers=jobs)
            try:
                for future in [pool.submit(one, index) for index in range(len(submissions))]:
                    future.result()
            finally:
                # On Ctrl-C: no new submission starts, and this thread does not wait for the
                # running ones (their children die with this process).
                pool.shutdown(wait=False, cancel_futures=True)
    except KeyboardInterrupt:
        raise GradingInterrupted([r for r in results if r is not None]) from None
    return [r for r in results if r is not None]


class GradingInterrupted(Exception):
    """Ctrl-C during grade_class; ``results`` holds the submissions graded before it."""

    def __init__(self, results: list[SubmissionResult]) -> None:
        super().__init__(f"interrupted after {len(results)} submissions")
        self.results = results
