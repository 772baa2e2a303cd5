"""The in-process backend: one run's files and programs as jobs for the library (glslang_lib).

Every file is compiled with ``ShCompile``, glslangValidator's own path without ``-l``, so its
messages are the binary's; a linked program adds the C interface's link log (see glslang_lib for
why nothing else is taken from that interface). The compiles also ask for the typed AST (``-i``,
about 5% more time): lint's rules need it for every file that compiles, and ``ast_texts`` then
hands it out without compiling again. What the library cannot vouch for goes to the process
backend (shaderlab.compile.process): unreadable files, a crash, a program whose two parses
disagree, and a link message with a location.
"""
from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from shaderlab.compile.discovery import Compiler
from shaderlab.compile.libglslang import (
    Glslang,
    ProgramLogs,
    ShaderLog,
    in_background,
    isolated,
    load,
    run_parallel,
    wait_for_background,
    worker_count,
)
from shaderlab.compile.messages import (
    MESSAGE,
    NUMERIC_LOCATION,
    CompileFailed,
    Program,
    parse_output,
    without_link_cascade,
)
from shaderlab.compile.options import default_version, same_alone
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage

if TYPE_CHECKING:
    from shaderlab.glsl.types import Reflection

Checked = dict[Path, list[Diagnostic]]
Fallback = Callable[[Compiler, Program, Sequence[Program]], Checked]
# A job for a worker: ("file", stage, source) or ("program", ((stage, source), ...)).
Job = tuple[Any, ...]
AST_START = "Shader version: "  # -i's first line after the messages

# The -i text of every file the latest check compiled, by (stage, source): lint asks for the
# ASTs right after checking. Replaced at each check, so it never holds more than one run.
_ASTS: dict[tuple[Stage, bytes], str] = {}


def _work(glslang: Glslang) -> Callable[[Job], ShaderLog | ProgramLogs]:
    def work(job: Job) -> ShaderLog | ProgramLogs:
        if job[0] == "file":
            return glslang.compile(job[1], job[2], ast=True)
        return glslang.link(job[1], ast=True)
    return work


def _compute(glslang: Glslang, jobs: list[Job], isolate: bool) -> list[Any] | None:
    def compute() -> list[ShaderLog | ProgramLogs]:
        return run_parallel(_work(glslang), jobs, worker_count())

    if not isolate:
        return compute()
    _prepare(glslang, ([job[2]] if job[0] == "file" else [source for _, source in job[1]] for job in jobs))
    return isolated(compute)


def _prepare(glslang: Glslang, sources: Iterable[Iterable[bytes]]) -> None:
    """The symbol tables of ``sources``' versions, built here before a child is forked to
    compile them: the child then starts with them (a first compile of #version 430 costs ~75 ms,
    later ones ~1 ms), and so does every later child of this run."""
    wait_for_background()  # the library's first use happens on one thread
    prepare_tables(glslang, (source for group in sources for source in group))


def check_in_process(
    compiler: Compiler, singles: Program, programs: Sequence[Program], *,
    isolate: bool = True, fallback: Fallback | None = None,
) -> Checked:
    """check_shaders through the library; what it cannot vouch for goes to ``fallback`` (the
    process backend). ``isolate=False`` compiles in this process (tests: a crash must show)."""
    fallback = fallback or _check_with_processes
    assert compiler.library is not None
    try:
        single_jobs: list[Job] = [("file", stage, path.read_bytes()) for stage, path in singles]
        program_jobs: list[Job] = [("program", tuple((stage, path.read_bytes()) for stage, path in p))
                                   for p in programs]
    except OSError:  # glslangValidator reports unreadable files (a ToolError, as always)
        return fallback(compiler, singles, programs)
    raw = _compute(load(compiler.library), single_jobs + program_jobs, isolate)
    _ASTS.clear()
    if raw is None:  # glslang crashed: the processes report which batch, as before
        return fallback(compiler, singles, programs)
    result: Checked = {path: [] for group in (singles, *programs) for _, path in group}
    for (stage, path), job, (_, log) in zip(singles, single_jobs, raw):
        messages = _messages(log, stage, job[2])
        result[path].extend(parse_output(messages, {str(path): path}, {path: stage}, linked=False))
    left: list[Program] = []
    for program, job, logs in zip(programs, program_jobs, raw[len(singles):]):
        diagnostics = _program_diagnostics(program, job[1], logs)
        if diagnostics is None:
            left.append(program)
            continue
        for diagnostic in without_link_cascade(diagnostics):
            result[Path(diagnostic.path)].append(diagnostic)
    if left:
        result.update(fallback(compiler, [], left))
    return result


def _messages(log: str, stage: Stage, source: bytes, keep: bool = True) -> str:
    """The messages of an ``-i`` log; its whole text is kept for ast_texts (``keep``: a log made
    without ``-i``, as reflection's, has no AST and must not replace one)."""
    if keep:
        _ASTS[(stage, source)] = _ast_text(log)
    if log.startswith(AST_START):
        return ""
    at = log.find("\n" + AST_START)
    return log if at < 0 else log[:at + 1]


def _ast_text(log: str) -> str:
    # As glslangValidator prints it and shaderlab.glsl.ast.split_files reads it back: line by line.
    return "\n".join((log + "\n").splitlines())


def _check_with_processes(compiler: Compiler, singles: Program, programs: Sequence[Program]) -> Checked:
    # subprocess and tempfile are imported only when the processes are needed
    from shaderlab.compile.process import check_with_processes

    return check_with_processes(compiler, singles, programs)


def _program_diagnostics(
    program: Program, sources: Sequence[tuple[Stage, bytes]], logs: ProgramLogs, keep: bool = True
) -> list[Diagnostic] | None:
    """In glslangValidator -l's order: each file's messages, then the link's; None if unsure."""
    compile_logs, (_, link_log), consistent = logs
    if not consistent or any(_located(line) for line in link_log.splitlines()):
        return None  # the C interface names no file in a located link message: -l does
    stages = {path: stage for stage, path in program}
    diagnostics: list[Diagnostic] = []
    texts = [source for _, source in sources]
    for (stage, path), (_, source), (_, log) in zip(program, sources, compile_logs):
        # a file's AST is kept for ast_texts only where the program compiled it as it compiles alone
        own = keep and same_alone(source, texts)
        diagnostics.extend(parse_output(_messages(log, stage, source, own), {str(path): path}, stages,
                                        linked=False))
    # -l prints every file's name before its messages: the last one is current at link time.
    names = {str(path): path for _, path in reversed(program)}
    diagnostics.extend(parse_output(link_log, names, stages))
    return diagnostics


def _located(line: str) -> bool:
    match = MESSAGE.match(line)
    return bool(match and NUMERIC_LOCATION.match(match.group(2)))


def ast_texts(compiler: Compiler, files: Program, isolate: bool = True) -> dict[Path, str] | None:
    """Each file's ``glslangValidator -i`` text (as shaderlab.glsl.ast.split_files gives it), from the
    latest check where it has not changed since, else compiled now; None: ask the processes."""
    assert compiler.library is not None
    texts: dict[Path, str] = {}
    missing: list[tuple[Path, Job]] = []
    for stage, path in files:
        try:
            source = path.read_bytes()
        except OSError:
            return None  # glslangValidator reports it
        text = _ASTS.get((stage, source))
        if text is None:
            missing.append((path, ("file", stage, source)))
        else:
            texts[path] = text
    if missing:
        raw = _compute(load(compiler.library), [job for _, job in missing], isolate)
        if raw is None:
            return None
        for (path, (_, stage, source)), (_, log) in zip(missing, raw):
            _messages(log, stage, source)
            texts[path] = _ASTS[(stage, source)]
    return {path: texts[path] for _, path in files}


# Versions whose built-in symbol tables prepare_symbol_tables builds with a trivial shader: the
# ones every glslang release compiles (anything else is built by whichever child needs it).
_KNOWN_VERSIONS = frozenset({
    (100, ""), (110, ""), (120, ""), (130, ""), (140, ""), (150, "core"), (150, "compatibility"),
    *((v, p) for v in (330, 400, 410, 420, 430, 440, 450, 460) for p in ("core", "compatibility")),
    (300, "es"), (310, "es"), (320, "es"),
})
_VERSION_LINE = re.compile(rb"^[ \t]*#[ \t]*version[ \t]+(\d+)[ \t]*(core|compatibility|es)?",
                           re.MULTILINE)


def warm_up(names: Sequence[str]) -> None:
    """Start glslang before lint has even parsed its arguments: read the files among ``names``
    (options, folders and missing names are passed over) and, on a background thread, load the
    library and build the symbol tables of the versions they declare. A guess that only saves
    time: lint_paths prepares whatever this missed (a table built already costs a trivial
    compile), and reports what fails here. The caller waits for it (wait_for_background).

    The files are read here, not on that thread: a thread that gives up the GIL at every system
    call waits for it again each time (up to the 5 ms switch interval) while imports hold it."""
    from shaderlab.compile.discovery import find_compiler
    from shaderlab.errors import ShaderlabError

    try:
        compiler = find_compiler()
    except ShaderlabError:
        return
    if not compiler.library:
        return
    sources = []
    for name in names:
        if name.startswith("-") or not os.path.isfile(name):
            continue
        try:
            with open(name, "rb") as handle:
                sources.append(handle.read())
        except OSError:
            continue
    if sources:
        prepare_symbol_tables_soon(compiler, sources)


def prepare_symbol_tables_soon(compiler: Compiler, sources: Iterable[bytes]) -> None:
    """prepare_symbol_tables on a background thread (glslang_lib.in_background): lint starts it
    as soon as it has read the files, and imports its rules meanwhile (~25 ms of glslang's work
    that no longer waits for Python, nor Python for it)."""
    wanted = list(sources)
    in_background(lambda: prepare_symbol_tables(compiler, wanted, wait=False))


def prepare_symbol_tables(compiler: Compiler, sources: Iterable[bytes], wait: bool = True) -> None:
    """Build glslang's built-in symbol tables here, for the versions ``sources`` declare, before
    forking children that compile them: otherwise each child builds its own (~25 ms each, the
    cost of a first compile). Only a fixed ``void main() {}`` is compiled in this process, never
    a user's shader, so a crash stays isolated in the children. Tables built already
    (by a background preparation, or before an earlier fork) are not built again."""
    assert compiler.library is not None
    if wait:
        wait_for_background()
    prepare_tables(load(compiler.library), sources)


def prepare_tables(glslang: Glslang, sources: Iterable[bytes]) -> None:
    """prepare_symbol_tables with the library loaded already, for the versions this process
    has not built yet (a run asks before every fork)."""
    for number, profile in sorted(symbol_table_versions(sources) - glslang.prepared):
        header = f"#version {number} {profile}".strip().encode() + b"\n"
        glslang.compile(Stage.VERTEX, header + b"void main() {}\n")
        glslang.prepared.add((number, profile))


def symbol_table_versions(sources: Iterable[bytes]) -> set[tuple[int, str]]:
    """The (version, profile) pairs of ``sources`` that prepare_symbol_tables may build."""
    wanted: set[tuple[int, str]] = set()
    for source in sources:
        found = _VERSION_LINE.search(source)
        number = int(found.group(1)) if found else default_version(source)
        profile = found.group(2).decode() if found and found.group(2) else ""
        if number >= 150 and number not in (300, 310, 320) and not profile:
            profile = "core"  # glslang's default profile from 150 on
        wanted.add((number, profile))
    return wanted & _KNOWN_VERSIONS


def reflect_in_process(compiler: Compiler, shaders: Program) -> Reflection | None:
    """``glslangValidator -l -q``'s reflection from the library, in a forked child (the dump
    writes to fd 1); None where the process backend must answer: an unreadable file, a crash, a
    program the library cannot vouch for (see _program_diagnostics). Raises CompileFailed as the
    process backend does when the shaders do not compile or link."""
    once = compile_once_in_process(compiler, shaders)
    reflection = None if once is None else once[2]
    if isinstance(reflection, CompileFailed):
        raise reflection
    return reflection


# check_in_process's diagnostics of each file compiled on its own, each file's -i text, and
# reflect_in_process's answer (None: the library cannot vouch for the program).
Once = tuple[Checked, dict[Path, str], "Reflection | CompileFailed | None"]


def compile_once_in_process(compiler: Compiler, files: Program,
                            read: Sequence[bytes] | None = None) -> Once | None:
    """Everything check needs of ``files`` (one program) from ONE forked child, instead of a
    child for check_in_process and another for reflect_in_process: Glslang.reflection compiles
    each file with ShCompile and ``-i`` besides linking, the very call check_in_process makes for
    a file on its own, so those logs are the singles' messages and ASTs; the link log and the
    dump serve the reflection only, as in reflect_in_process. None where the library cannot
    answer: no fork possible now (libglslang.can_fork; the dump writes to fd 1), an unreadable
    file, a crash or a limit (the process backend reports those). ``read``: the files' bytes,
    where the caller has read them already."""
    from shaderlab.compile.reflection import read_reflection

    assert compiler.library is not None
    try:
        sources = tuple((stage, path.read_bytes() if read is None else read[index])
                        for index, (stage, path) in enumerate(files))
    except OSError:
        return None
    glslang = load(compiler.library)
    _prepare(glslang, [[source for _, source in sources]])
    raw = isolated(lambda: glslang.reflection(sources), require_fork=True)
    if raw is None:
        return None
    logs, dump = raw
    diagnostics: Checked = {path: [] for _, path in files}
    texts: dict[Path, str] = {}
    for (stage, path), (_, source), (_, log) in zip(files, sources, logs[0]):
        messages = _messages(log, stage, source, keep=False)
        diagnostics[path].extend(parse_output(messages, {str(path): path}, {path: stage}, linked=False))
        texts[path] = _ast_text(log)
    linked = _program_diagnostics(files, sources, logs, keep=False)
    reflection: Reflection | CompileFailed | None = None
    if linked is not None and (any(d.severity is Severity.ERROR for d in linked) or not logs[1][0]):
        reflection = CompileFailed(without_link_cascade(linked) or [_unlinked(files)])
    elif linked is not None:
        reflection = read_reflection(dump, files)[1]
    return diagnostics, texts, reflection


def _unlinked(shaders: Program) -> Diagnostic:
    path = str(shaders[0][1]) if shaders else "<none>"
    return Diagnostic(path, None, None, "GL010", Severity.ERROR, "glslang could not link the program", "glslang")
