"""Shader sources, driver errors and linked programs (cached by source text).

Programs are cached in a small LRU: a grading spec runs the same shader for many case groups,
and a link costs 25-50 ms on llvmpipe, while a cached program is a few GL objects. Evicted
programs are released, so thousands of calls with different shaders do not leak.
"""
from __future__ import annotations

import re
from collections import OrderedDict
from dataclasses import dataclass

import moderngl

from shaderlab.errors import EXIT_FINDINGS, ShaderlabError
from shaderlab.execute.bindings import snapshot
from shaderlab.execute.context import check_gl, get_context
from shaderlab.glsl.stages import Stage

PROGRAM_CACHE_SIZE = 8

# Mesa: "0:5(12): error: message" (source string 0, line 5, column 12), "0:2(6): preprocessor
# error: Unterminated #if" from its preprocessor; link messages lack a place.
_MESA_LINE = re.compile(r"^\s*(\d+):(\d+)\((\d+)\):\s*(?:preprocessor\s+)?(error|warning)\s*:\s*(.*)$")
_MESA_BARE = re.compile(r"^\s*(error|warning)\s*:\s*(.*?)\s*\.?$")
_MODERNGL_TITLES = {"vertex_shader": Stage.VERTEX, "fragment_shader": Stage.FRAGMENT,
                    "geometry_shader": Stage.GEOMETRY, "tess_control_shader": Stage.TESS_CONTROL,
                    "tess_evaluation_shader": Stage.TESS_EVALUATION}

DriverMessage = tuple[str, "int | None", "int | None", str, str]


@dataclass(frozen=True)
class ShaderSource:
    stage: Stage
    text: str
    path: str  # for messages only


class DriverError(ShaderlabError):
    """The GL driver rejected a shader (compile or link): a shader failure, not a usage error."""

    exit_code = EXIT_FINDINGS

    def __init__(self, message: str, *, log: str, path: str | None, line: int | None = None,
                 hint: str | None = None) -> None:
        super().__init__(message, path=path, line=line, hint=hint)
        self.log = log

    def __reduce__(self) -> tuple[object, ...]:
        # Keyword-only arguments: teach pickle (child -> parent in isolate) how to rebuild it.
        return (_rebuild_driver_error, (self.message, self.log, self.path, self.line, self.hint))


def _rebuild_driver_error(message: str, log: str, path: str | None, line: int | None,
                          hint: str | None) -> DriverError:
    return DriverError(message, log=log, path=path, line=line, hint=hint)


def parse_driver_log(log: str, path: str) -> list[DriverMessage]:
    """Mesa's info log as (path, line, column, severity, message), duplicates dropped, in order."""
    found: list[DriverMessage] = []
    for raw in log.replace("\n.", "\n").splitlines():
        match = _MESA_LINE.match(raw)
        if match:
            item: DriverMessage = (path, int(match.group(2)), int(match.group(3)), match.group(4),
                                   match.group(5).strip())
        elif bare := _MESA_BARE.match(raw):
            item = (path, None, None, bare.group(1), bare.group(2))
        else:
            continue
        if item not in found:
            found.append(item)
    return found


def preserve_lines(text: str) -> str:
    """moderngl strips the source; keep leading blank lines as comments so Mesa's line numbers hold."""
    stripped = text.lstrip()
    blank_lines = text[: len(text) - len(stripped)].count("\n")
    return "//\n" * blank_lines + stripped


def _driver_error(error: moderngl.Error, sources: tuple[ShaderSource, ...]) -> DriverError:
    text = str(error)
    by_stage = {source.stage: source for source in sources}
    current = sources[-1]
    messages: list[DriverMessage] = []
    for chunk in text.splitlines():
        if chunk.strip() in _MODERNGL_TITLES:
            current = by_stage.get(_MODERNGL_TITLES[chunk.strip()], current)
            continue
        messages.extend(parse_driver_log(chunk, current.path))
    errors = [m for m in messages if m[3] == "error"] or messages
    kind = "link" if "Linker" in text else "compile"
    if not errors:
        return DriverError(f"the GL driver rejected the shader ({kind}): {text.strip()}",
                           log=text, path=current.path)
    path, line, _, _, message = errors[0]
    return DriverError(f"driver {kind} error: {message}", log=text, path=path, line=line)


def _create(sources: tuple[ShaderSource, ...], varyings: tuple[str, ...],
            fragment_outputs: tuple[tuple[str, int], ...]) -> moderngl.Program:
    ctx = get_context()
    texts = {source.stage: preserve_lines(source.text) for source in sources}
    try:
        program = ctx.program(vertex_shader=texts.get(Stage.VERTEX),
                              fragment_shader=texts.get(Stage.FRAGMENT),
                              varyings=varyings, fragment_outputs=dict(fragment_outputs))
    except moderngl.Error as error:
        _ = ctx.error  # a failed compile may leave GL_INVALID_OPERATION: it is reported as the DriverError
        raise _driver_error(error, sources) from None
    check_gl(ctx, "linking " + " + ".join(source.path for source in sources))
    return program


@dataclass(frozen=True)
class LinkedProgram:
    program: moderngl.Program
    defaults: dict[str, bytes]  # uniform bytes right after link: initializers and layout(binding)s


class ProgramCache:
    """An LRU of linked programs keyed by their sources and link-time options."""

    def __init__(self, size: int = PROGRAM_CACHE_SIZE) -> None:
        self.size = size
        self._programs: OrderedDict[tuple[object, ...], LinkedProgram] = OrderedDict()

    def get(self, sources: tuple[ShaderSource, ...], varyings: tuple[str, ...] = (),
            fragment_outputs: tuple[tuple[str, int], ...] = ()) -> LinkedProgram:
        key = (tuple((s.stage, s.text) for s in sources), varyings, fragment_outputs)
        program = self._programs.get(key)
        if program is not None:
            self._programs.move_to_end(key)
            return program
        created = _create(sources, varyings, fragment_outputs)
        program = LinkedProgram(created, snapshot(created))
        self._programs[key] = program
        while len(self._programs) > self.size:
            _, evicted = self._programs.popitem(last=False)
            evicted.program.release()
        return program

    def clear(self) -> None:
        while self._programs:
            self._programs.popitem()[1].program.release()

    def __len__(self) -> int:
        return len(self._programs)


PROGRAMS = ProgramCache()
