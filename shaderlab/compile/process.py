"""The process backend: glslangValidator run as child processes, and reflection (``-l -q``).

Used when shaderlab runs a glslangValidator other than the wheel's (a binary on PATH, or
``SHADERLAB_GLSLANG_BACKEND=process``), for what the in-process backend does not do (reflection,
``-i`` with extra options such as ``-I``), and as that backend's fallback. Kept apart from the in-process backend so that lint with it never imports subprocess or tempfile.
"""
from __future__ import annotations

import math
import re
import resource
import signal
import subprocess
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.compile.discovery import INSTALL_HINT, Compiler
from shaderlab.compile.messages import (
    CompileFailed,
    Program,
    parse_output,
    without_link_cascade,
)
from shaderlab.compile.options import Options, desktop_default_files, group_options
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ToolError
from shaderlab.glsl.stages import GLSLANG_STAGE, Stage
from shaderlab.sandbox.batch import compile_limits
from shaderlab.sandbox.fork import lowered_limit

if TYPE_CHECKING:
    from shaderlab.glsl.types import Reflection



@dataclass(frozen=True)
class GlslangRun:
    argv: tuple[str, ...]
    returncode: int
    stdout: str
    stderr: str


def _limited(argv: Sequence[str]) -> list[str]:
    """``argv`` under the compile limits: the files may be a student's, and a macro bomb takes
    glslang past 5 GiB. The shell sets them and execs glslang (same pid, same exit status). Not
    preexec_fn: that forces subprocess to fork() this process instead of vfork(), ~15 ms more
    per glslang process here (measured), and forking with threads running is unsafe."""
    limits = compile_limits()
    cpu = lowered_limit(resource.RLIMIT_CPU, math.ceil(limits.cpu_seconds or 0) + 1)
    data = lowered_limit(resource.RLIMIT_DATA, limits.memory or 0) >> 10
    return ["/bin/sh", "-c", f'ulimit -t {cpu}; ulimit -d {data}; exec "$0" "$@"', *argv]


def _popen(compiler: Compiler, args: Sequence[str]) -> subprocess.Popen[str]:
    try:
        return subprocess.Popen(
            _limited([compiler.path, *args]), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True, errors="replace", env=compiler.child_env(),
        )
    except OSError as error:
        raise ToolError(f"cannot run {compiler.path}: {error.strerror}", hint=INSTALL_HINT) from None


def run_glslang(compiler: Compiler, args: Sequence[str]) -> GlslangRun:
    return run_many(compiler, [args])[0]


def _cores() -> int:
    """The cores this process may use: its share of them in a child of lint's shares."""
    from shaderlab.compile.libglslang import worker_count

    return worker_count()


def run_many(compiler: Compiler, jobs: Sequence[Sequence[str]]) -> list[GlslangRun]:
    """Run several glslang processes, as many at once as there are cores."""
    width = max(2, _cores())
    results: list[GlslangRun] = []
    running: list[tuple[Sequence[str], subprocess.Popen[str]]] = []
    pending = list(jobs)
    try:
        while pending or running:
            while pending and len(running) < width:
                args = pending.pop(0)
                running.append((args, _popen(compiler, args)))
            args, process = running.pop(0)
            stdout, stderr = process.communicate()
            results.append(GlslangRun(tuple(args), process.returncode, stdout, stderr))
    finally:
        for _, process in running:  # only left over when something failed: do not leak them
            process.kill()
            process.wait()
    for result in results:
        _check_tool_failure(compiler, result)
    return results


def _check_tool_failure(compiler: Compiler, result: GlslangRun) -> None:
    # glslangValidator exits 0 clean, 2 on compile errors, 3 on link errors; 1 is a usage error
    # (e.g. a file it cannot open), 4-6 and signals mean it could not do the job at all.
    if result.returncode in (0, 2, 3):
        return
    _check_limits(compiler, result)
    if result.returncode < 0:
        raise ToolError(f"{Path(compiler.path).name} crashed (signal {-result.returncode})")
    detail = (result.stderr.strip() or result.stdout.strip()).splitlines()
    reason = detail[0] if detail and not detail[0].startswith("Usage:") else "usage error"
    raise ToolError(f"{Path(compiler.path).name} failed (exit code {result.returncode}): {reason}")


def _check_limits(compiler: Compiler, result: GlslangRun) -> None:
    limits = compile_limits()
    files = ", ".join(a for a in result.argv if not a.startswith("-"))
    hint = "look for macros that expand without bound or a huge generated shader"
    name = Path(compiler.path).name
    if result.returncode in (-signal.SIGXCPU, -signal.SIGKILL):
        raise ToolError(f"{name} exceeded its CPU-time limit of {limits.cpu_seconds:.0f} s on {files}", hint=hint)
    if "std::bad_alloc" in result.stderr and limits.memory is not None:
        raise ToolError(f"{name} ran out of memory (limit {limits.memory / (1 << 30):.1f} GiB) on {files}",
                        hint=hint)


def split_by_default(files: Program) -> tuple[list[tuple[Stage, Path]], list[tuple[Stage, Path]]]:
    """(the files read as glslangValidator reads them, those that need -d): one flag per
    process, so unlinked files that differ run in separate processes."""
    plain: list[tuple[Stage, Path]] = []
    desktop: list[tuple[Stage, Path]] = []
    for file in files:
        (desktop if desktop_default_files([file[1]]) else plain).append(file)
    return plain, desktop


def desktop_flag(files: Sequence[tuple[Stage, Path]]) -> list[str]:
    """``-d`` for a program (or one file) whose files without #version are read as GLSL 1.10,
    not ES 1.00 (shaderlab.compile.options.default_version): its files share one default."""
    return ["-d"] if desktop_default_files(path for _, path in files) else []


@contextmanager
def staged(files: Sequence[tuple[Stage, Path]]) -> Iterator[dict[str, Path]]:
    """Names to pass glslang -> the user's paths.

    glslang takes the stage from the extension and its -S applies to every file of a run, so a
    file whose extension is not glslang's for its stage (.glsl, .vs, ...) is passed as a symlink
    with the right extension in a temporary directory.
    """
    import tempfile  # only needed for aliases; kept off the common path's start time

    names: dict[str, Path] = {}
    tmp: tempfile.TemporaryDirectory[str] | None = None
    try:
        for index, (stage, path) in enumerate(files):
            wanted = "." + GLSLANG_STAGE[stage]
            if path.suffix == wanted and not str(path).startswith("-"):
                names[str(path)] = path
                continue
            if tmp is None:
                tmp = tempfile.TemporaryDirectory(prefix="shaderlab-")
            alias = Path(tmp.name) / f"{index}-{path.stem}{wanted}"
            try:
                alias.symlink_to(path.resolve())
            except OSError:
                import shutil

                shutil.copyfile(path, alias)
            names[str(alias)] = path
        yield names
    finally:
        if tmp is not None:
            tmp.cleanup()


def check_with_processes(
    compiler: Compiler, singles: Program, programs: Sequence[Program],
    options: Options | None = None,
) -> dict[Path, list[Diagnostic]]:
    """Every file's diagnostics from glslangValidator processes, as few as linking allows.

    All ``singles`` are compiled in one glslang process; each program (files linked together,
    e.g. phong.vert + phong.frag) needs a ``-l`` process of its own, and so does each single
    with options (``-D`` needs ``-l``: shaderlab.compile.options). The processes run in parallel.
    """
    plain = [single for single in singles if not group_options([single[1]], options)]
    es, desktop = split_by_default(plain)
    es_batches = split_batch(es, _cores())
    batches = [*es_batches, *split_batch(desktop, _cores())]
    groups = [*batches, *([single] for single in singles if single not in plain), *programs]
    result: dict[Path, list[Diagnostic]] = {path: [] for group in groups for _, path in group}
    with _staged_many(groups) as all_names:
        jobs = [[*(["-d"] if index >= len(es_batches) else []), *names] if index < len(batches) else
                ["-l", *desktop_flag(group), *group_options([path for _, path in group], options), *names]
                for index, (group, names) in enumerate(zip(groups, all_names))]
        for index, (group, names, run) in enumerate(zip(groups, all_names, run_many(compiler, jobs))):
            stages = {path: stage for stage, path in group}
            diagnostics = parse_output(run.stdout + "\n" + run.stderr, names, stages,
                                       linked=index >= len(batches))
            for diagnostic in without_link_cascade(diagnostics):
                result[Path(diagnostic.path)].append(diagnostic)
    return result


def ast_texts_with_processes(
    compiler: Compiler, files: Program, options: Options | None = None
) -> dict[Path, str]:
    """One ``glslangValidator -i`` process for all the files without options, each file's part
    of its output; one ``-l -i`` process for each file with options (its AST, not the link's)."""
    from shaderlab.glsl.ast import split_files

    if not files:
        return {}
    plain = [f for f in files if not group_options([f[1]], options)]
    configured = [f for f in files if f not in plain]
    es, desktop = split_by_default(plain)
    batches = [batch for batch in (es, desktop) if batch]
    groups = [*batches, *([f] for f in configured)]
    with _staged_many(groups) as all_names:
        jobs = [["-i", *(["-d"] if group is desktop else []), *names] if index < len(batches) else
                ["-l", "-i", *desktop_flag(group), *group_options([group[0][1]], options), *names]
                for index, (group, names) in enumerate(zip(groups, all_names))]
        texts: dict[Path, str] = {}
        for names, run in zip(all_names, run_many(compiler, jobs)):
            texts.update(split_files(_before_linked_stage(run.stdout), names))
    return texts


_LINKED_STAGE = re.compile(r"^Linked [a-z ]+ stage:$", re.MULTILINE)


def _before_linked_stage(stdout: str) -> str:
    """``-l -i`` prints the file's AST, then the linked program's: keep the file's."""
    match = _LINKED_STAGE.search(stdout)
    return stdout if match is None else stdout[:match.start()]


# Below this many files one process is faster than several: each start costs ~25 ms.
PARALLEL_BATCH_MIN = 32


def split_batch(files: Program, cores: int) -> list[Program]:
    """The unlinked files as one batch, or for many files one batch per stage up to ``cores``.

    glslang builds its built-in symbol table once per stage in a process, so splitting by
    stage runs in parallel without repeating that work.
    """
    if not files:
        return []
    if len(files) < PARALLEL_BATCH_MIN or cores < 2:
        return [files]
    by_stage: dict[Stage, list[tuple[Stage, Path]]] = {}
    for stage, path in files:
        by_stage.setdefault(stage, []).append((stage, path))
    batches = sorted(by_stage.values(), key=len, reverse=True)
    while len(batches) > cores:
        smallest = batches.pop()
        batches[-1] = batches[-1] + smallest
        batches.sort(key=len, reverse=True)
    return list(batches)


@contextmanager
def _staged_many(
    programs: Sequence[Sequence[tuple[Stage, Path]]]
) -> Iterator[list[dict[str, Path]]]:
    managers = [staged(program) for program in programs]
    try:
        yield [manager.__enter__() for manager in managers]
    finally:
        for manager in managers:
            manager.__exit__(None, None, None)


def reflect_with_process(compiler: Compiler, shaders: Sequence[tuple[Stage, Path]],
                         options: Options | None = None) -> Reflection:
    """The active interface of the program the shaders link into (``glslangValidator -l -q``).

    Raises CompileFailed carrying glslang's diagnostics when they do not compile or link.
    """
    from shaderlab.compile.reflection import read_reflection

    with staged(shaders) as names:
        extra = group_options([path for _, path in shaders], options)
        run = run_glslang(compiler, ["-l", "-q", *desktop_flag(shaders), *extra, *names])
    stages = {path: stage for stage, path in shaders}
    messages, reflection = read_reflection(run.stdout, shaders)
    diagnostics = parse_output(messages + "\n" + run.stderr, names, stages)
    if run.returncode != 0 or any(d.severity is Severity.ERROR for d in diagnostics):
        raise CompileFailed(diagnostics or [_no_message_failure(shaders, run)])
    return reflection


def _no_message_failure(shaders: Sequence[tuple[Stage, Path]], run: GlslangRun) -> Diagnostic:
    path = str(shaders[0][1]) if shaders else "<none>"
    message = f"glslang failed with exit code {run.returncode} and no message"
    return Diagnostic(path, None, None, "GL010", Severity.ERROR, message, "glslang")
