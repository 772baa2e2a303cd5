"""The compiler's API: compile, link, the typed AST and reflection, whichever backend runs.

Each backend is imported only when used: the in-process one never loads subprocess. What the
compiler is and where it comes from is shaderlab.compile.discovery; its messages and codes are
shaderlab.compile.messages.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.compile import memo
from shaderlab.compile.discovery import Compiler
from shaderlab.compile.memo import Compiled
from shaderlab.compile.messages import CompileFailed, Program
from shaderlab.compile.options import Options, needs_options
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage

if TYPE_CHECKING:
    from shaderlab.glsl.declarations import Declarations
    from shaderlab.glsl.types import Reflection


def compile_shaders(compiler: Compiler, files: Program,
                    options: Options | None = None) -> dict[Path, list[Diagnostic]]:
    """Compile each file on its own (no linking); ``options``: each file's extra glslang
    arguments (shaderlab.compile.options)."""
    return check_shaders(compiler, files, [], options)


def link_programs(compiler: Compiler, programs: Sequence[Program],
                  options: Options | None = None) -> list[dict[Path, list[Diagnostic]]]:
    """Compile and link each program (``glslangValidator -l``)."""
    merged = check_shaders(compiler, [], programs, options)
    return [{path: merged[path] for _, path in program} for program in programs]


def check_shaders(
    compiler: Compiler, singles: Program, programs: Sequence[Program],
    options: Options | None = None,
) -> dict[Path, list[Diagnostic]]:
    """Every file's diagnostics: ``singles`` compiled on their own, each program linked. A file
    in several programs gets the diagnostics of each compile (its caller removes repeats).

    Each backend is imported only when used: the in-process one never loads subprocess. Files
    with options or an ``#include`` go to the processes (shaderlab.compile.options says why).
    """
    if not compiler.library:
        from shaderlab.compile.process import check_with_processes

        return check_with_processes(compiler, singles, programs, options)
    from shaderlab.compile.inprocess import check_in_process

    plain = [single for single in singles if not needs_options([single[1]], options)]
    linkable = [p for p in programs if not needs_options([path for _, path in p], options)]
    result = check_in_process(compiler, plain, linkable) if plain or linkable else {}
    if len(plain) == len(singles) and len(linkable) == len(programs):
        return result
    from shaderlab.compile.process import check_with_processes

    configured = check_with_processes(
        compiler, [s for s in singles if s not in plain], [p for p in programs if p not in linkable],
        options)
    for path, diagnostics in configured.items():
        result.setdefault(path, []).extend(diagnostics)
    return result


def ast_texts(compiler: Compiler, files: Program, options: Options | None = None) -> dict[Path, str]:
    """Each file's ``glslangValidator -i`` output (messages, then the typed AST), compiled on
    its own. A compile_for_check of the same files, or in-process the latest check_shaders, made
    them already (shaderlab.compile.memo, shaderlab.compile.inprocess)."""
    texts = memo.ast_texts(compiler, files, options)
    plain = [f for f in files if f[1] not in texts and not needs_options([f[1]], options)]
    if compiler.library and plain:
        from shaderlab.compile.inprocess import ast_texts as in_process

        found = in_process(compiler, plain)
        if found is not None:
            texts.update(found)
    left = [f for f in files if f[1] not in texts]
    if left:
        from shaderlab.compile.process import ast_texts_with_processes

        texts.update(ast_texts_with_processes(compiler, left, options))
    return {path: texts[path] for _, path in files if path in texts}


def reflect(compiler: Compiler, shaders: Sequence[tuple[Stage, Path]],
            options: Options | None = None) -> Reflection:
    """The active interface of the program the shaders link into (``glslangValidator -l -q``):
    in-process from the wheel's library when it runs and no option asks for the processes, else
    (or when the library cannot vouch for the program) from a glslangValidator process.

    Raises CompileFailed carrying glslang's diagnostics when they do not compile or link.
    """
    if compiler.library and not needs_options([path for _, path in shaders], options):
        from shaderlab.compile.inprocess import reflect_in_process

        reflection = reflect_in_process(compiler, shaders)
        if reflection is not None:
            return reflection
    from shaderlab.compile.process import reflect_with_process

    return reflect_with_process(compiler, shaders, options)


def compile_for_check(compiler: Compiler, files: Program, options: Options | None = None) -> Compiled:
    """Everything check needs of a spec's files, one stage or a program's stages linked:
    compile_shaders' diagnostics, reflect's answer and the files' ``-i`` texts (see
    memo.Compiled), made once per process for the same files (shaderlab.compile.memo).

    In-process that is one forked child (inprocess.compile_once_in_process). The process
    backend (no library, options, an ``#include``) and a run that cannot fork now make the
    separate calls, as check did before; a crash goes to the processes, which report it."""
    key = memo.program_key(compiler, files, options)
    found = None if key is None else memo.PROGRAMS.get(key)
    if found is not None:
        return found
    # The key holds the bytes it read: the compile reads no file again.
    compiled = _compile_for_check(compiler, files, options, None if key is None else [k[3] for k in key])
    if key is not None:
        memo.remember(key, compiled)
    return compiled


def _compile_for_check(compiler: Compiler, files: Program, options: Options | None,
                       sources: list[bytes] | None) -> Compiled:
    if not compiler.library or needs_options([path for _, path in files], options):
        return _separately(compiler, files, options)
    from shaderlab.compile.inprocess import compile_once_in_process
    from shaderlab.compile.libglslang import can_fork

    if not can_fork():
        return _separately(compiler, files, options)
    if sources is None:
        try:
            sources = [path.read_bytes() for _, path in files]
        except OSError:  # glslangValidator reports the unreadable file
            return _separately(compiler._replace(library=None), files, options)
    if not _same_alone(sources):
        return _separately(compiler, files, options)
    once = compile_once_in_process(compiler, files, sources)
    if once is None:  # a crash, a limit or an unreadable file: glslangValidator says which
        return _separately(compiler._replace(library=None), files, options)
    diagnostics, texts, reflection = once
    if _has_error(diagnostics):
        reflection = None  # as check, which links only what compiles
    elif reflection is None:  # the library cannot vouch for this program (see inprocess)
        from shaderlab.compile.process import reflect_with_process

        reflection = _reflected(lambda: reflect_with_process(compiler, files, options))
    return Compiled({path: tuple(found) for path, found in diagnostics.items()}, reflection, texts)


def compiles_as_alone(files: Program) -> bool:
    """Whether each of ``files`` compiles in their program as on its own, so that the program's
    compile gives each file's own messages and AST: not so where a file without #version is read
    as ES for its program's sake (shaderlab.compile.options.default_version)."""
    try:
        sources = [path.read_bytes() for _, path in files]
    except OSError:
        return True  # compile_once_in_process leaves an unreadable file to glslangValidator
    return _same_alone(sources)


def _same_alone(sources: Sequence[bytes]) -> bool:
    from shaderlab.compile.options import same_alone

    return all(same_alone(source, sources) for source in sources)


def _separately(compiler: Compiler, files: Program, options: Options | None) -> Compiled:
    diagnostics = compile_shaders(compiler, files, options)
    reflection = None if _has_error(diagnostics) else _reflected(lambda: reflect(compiler, files, options))
    return Compiled({path: tuple(found) for path, found in diagnostics.items()}, reflection, {})


def _reflected(call: Callable[[], Reflection]) -> Reflection | CompileFailed:
    try:
        return call()
    except CompileFailed as error:
        return error


def _has_error(diagnostics: Mapping[Path, Sequence[Diagnostic]]) -> bool:
    return any(d.severity is Severity.ERROR for found in diagnostics.values() for d in found)


def declare(compiler: Compiler, stage: Stage, path: Path, options: Options | None = None) -> Declarations:
    """One shader's declared globals: read by shaderlab.glsl.declarations from the source as the
    driver gets it (gl_source: the ``-D`` defines and ``#include``s of ``options`` applied), with
    the static use (which globals the code refers to) from glslang's ``-i`` AST. ast_texts picks
    the backend: in-process it reuses the AST the preceding compile of the same file already
    made, instead of starting another glslang process."""
    from shaderlab.compile.project import gl_source
    from shaderlab.glsl.declarations import declarations_of
    from shaderlab.glsl.static_use import static_use

    used = static_use(ast_texts(compiler, [(stage, path)], options)[path])
    return declarations_of(gl_source(path, options), stage, used)


_VERSIONS: dict[str, str] = {}


def glslang_version(compiler: Compiler) -> str:
    """``13.1.1``; asked lazily because a process start costs as much as linting a file."""
    if compiler.path not in _VERSIONS:
        from shaderlab.compile.process import run_glslang

        result = run_glslang(compiler, ["-dumpfullversion"])
        # 13.1.1 prints "11:13.1.1" (glslang's API version, then the release).
        _VERSIONS[compiler.path] = result.stdout.strip().rpartition(":")[2] or "unknown"
    return _VERSIONS[compiler.path]
