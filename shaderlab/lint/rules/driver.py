"""``lint --driver``: the machine's GL driver as a second compiler (SL801-SL803).

Each program is compiled and linked by the driver, each single file only compiled (a file need not
be a whole program), through shaderlab.execute.compile_with_driver, in a child process (shaderlab.sandbox.job.run_isolated) so a
driver crash or hang cannot take lint down. All programs go to one child; when it fails, each
program is retried in a child of its own so the one that crashes is named. Mesa's log
(``0:5(12): error: ...``) is parsed by shaderlab.execute.program.parse_driver_log; link messages
carry no line, so the line of the declaration the message quotes is used.

Where the two compilers disagree, the finding is at the line the rejecting compiler names (SL801
when the driver rejects, SL802 when glslang does). Each rejection is trusted unless its reason is
the rejecting compiler's own implementation limit (shaderlab.lint.limits): a trusted driver
rejection is an SL801 error, one for the driver's limit a warning, and glslang's errors for
glslang's own limit become warnings. docs/rules-policy.md says why and gives the measured
agreement with a conformance suite.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.compile.options import (
    DESKTOP_DEFAULT_VERSION,
    default_version,
    needs_options,
)
from shaderlab.compile.project import gl_source
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.limits import (
    DriverMessage,
    driver_limit,
    glslang_limit,
)
from shaderlab.lint.rules.base import AstRule, declaration_line
from shaderlab.lint.rules.portability import version_directive

if TYPE_CHECKING:
    from shaderlab.sandbox.job import ChildFailure

_QUOTED = re.compile(r"[`'\"]([A-Za-z_][A-Za-z_0-9]*)'")
DRIVER_TIMEOUT = 30.0  # seconds for all programs of a run; llvmpipe compiles take milliseconds


def compile_groups(groups: Sequence[Sequence[tuple[str, str, str]]]) -> list[list[DriverMessage]]:
    """In the child: (stage value, text, path) per source -> the driver's messages per group."""
    from shaderlab.execute import ShaderSource, compile_with_driver

    return [compile_with_driver([ShaderSource(Stage(stage), text, path) for stage, text, path in group])
            for group in groups]


def driver_messages(groups: Sequence[Sequence[ShaderFile]],
                    options: Mapping[Path, Sequence[str]] | None = None,
                    ) -> dict[str, tuple[DriverMessage, ...]]:
    """Every file's driver messages (a file in several programs: each message once); a group
    whose child failed gets one ("crash", ...) entry. The driver gets each file with its
    configuration's defines and includes applied (shaderlab.compile.project.gl_source)."""
    from shaderlab.sandbox.job import ChildFailure

    def text(file: ShaderFile) -> str:
        return gl_source(file.path, options) if needs_options([file.path], options) else file.text

    plain = [[(f.stage.value, text(f), str(f.path)) for f in group] for group in groups]
    result: dict[str, tuple[DriverMessage, ...]] = {str(f.path): () for g in groups for f in g}
    for group, messages in zip(plain, _per_group(plain)):
        if isinstance(messages, ChildFailure):
            for _, _, path in group:
                result[path] = ((path, None, None, "crash", messages.message),)
            continue
        for message in messages:
            if message not in result.get(message[0], ()):
                result[message[0]] = result.get(message[0], ()) + (message,)
    return result


def _per_group(plain: list[list[tuple[str, str, str]]]) -> list[list[DriverMessage] | ChildFailure]:
    """All groups in one child; when it fails, each group in its own, to name the culprit."""
    from shaderlab.sandbox.job import ChildFailure, run_isolated

    together = run_isolated(compile_groups, (plain,), timeout=DRIVER_TIMEOUT)
    if not isinstance(together, ChildFailure):
        return list(together)
    if len(plain) == 1:
        return [together]
    alone: list[list[DriverMessage] | ChildFailure] = []
    for group in plain:
        outcome = run_isolated(compile_groups, ([group],), timeout=DRIVER_TIMEOUT)
        alone.append(outcome if isinstance(outcome, ChildFailure) else outcome[0])
    return alone


def _errors(messages: Iterable[DriverMessage]) -> list[DriverMessage]:
    return [m for m in messages if m[3] == "error"]


def _glslang_errors(context: FileContext) -> list[Diagnostic]:
    return [d for d in context.glslang if d.severity is Severity.ERROR]


class _DriverRule(AstRule):
    needs_ast = False  # the driver's messages and glslang's are all it reads


class DriverRejects(_DriverRule):
    code = "SL801"
    name = "driver-rejects"
    severity = Severity.ERROR
    summary = ("the GL driver (lint --driver) rejects what glslang accepted, or rejected only for "
               "glslang's own limit; a warning where the driver's reason is its own limit")
    assumes = ("only with --driver; the driver is this machine's (Mesa llvmpipe here); a lone "
               "file is compiled, not linked. A rejection is trusted unless its reason is an "
               "implementation limit of the driver (an extension it lacks, a version or profile "
               "it does not support, a layout qualifier it does not implement): then it is a "
               "portability warning (shaderlab.lint.limits, docs/rules-policy.md). A file without "
               "#version is GLSL 1.10, for the driver and for glslang, and is judged like any "
               "other; one that speaks ES (precision qualifiers, GL_ES) glslang reads as GLSL ES "
               "1.00: the engines that ship such files prepend their own #version (and defines), "
               "so the driver's GLSL 1.10 reading gets a warning")
    precision = ("on glslang's 178 compile tests (docs/rules-policy.md) the driver rejects 21 "
                 "files glslang accepts: 19 for its own limits (warnings), 2 trusted (errors) that "
                 "the suite expects to pass, both Mesa's own defects: cppRelaxSkipTokensErrors.vert "
                 "(Mesa's preprocessor reads a skipped #if 0 block) and precise_struct_block.vert "
                 "(Mesa's parser lacks precise on a block member); on the GLSL 1.10/1.20 suite no "
                 "trusted rejection is wrong")
    bad_example = ("#version 110\nvoid main() {\n    const float x = sin(1.0);\n"
                   "    gl_FragColor = vec4(x);\n}\n")
    good_example = ("#version 110\nvoid main() {\n    float x = sin(1.0);\n"
                    "    gl_FragColor = vec4(x);\n}\n")

    def check(self, context: FileContext) -> Iterable[Diagnostic]:
        if context.driver is None or (_glslang_errors(context) and glslang_limit(context.glslang) is None):
            return []
        limit = driver_limit(context.driver)
        alike = read_alike(context)
        severity = Severity.ERROR if limit is None and alike else Severity.WARNING
        why = (" (the driver's own limit, not a verdict on the GLSL)" if limit is not None else
               "" if alike else " (the file has no #version and speaks ES: glslang read it as "
               "GLSL ES 1.00, the driver as GLSL 1.10, and a host that prepends #version reads it "
               "otherwise)")
        found = []
        for _, line, column, _, message in _errors(context.driver):
            if not line:  # a link message, or Mesa's 0:0 for a whole-shader check
                line, column = _quoted_declaration(context, message)
            found.append(Diagnostic(str(context.file.path), line, column, self.code, severity,
                                    f"the GL driver rejects what glslang accepted: {message}{why}"))
        return found


def read_alike(context: FileContext) -> bool:
    """Whether glslang and the driver read the file as the same GLSL: it has #version, or glslang
    too read it as desktop GLSL 1.10, the version the specification gives a file without one.
    A file without #version that speaks ES (precision qualifiers, GL_ES), or shares a program
    with one that does, glslang reads as GLSL ES 1.00 (shaderlab.compile.options)."""
    if version_directive(context.file.text) is not None:
        return True
    texts = [context.file.text, *(f.text for program in context.programs for f in program.values())]
    return default_version(*(text.encode("utf-8", "replace") for text in texts)) == DESKTOP_DEFAULT_VERSION


def _quoted_declaration(context: FileContext, message: str) -> tuple[int | None, int | None]:
    """Where the first name the message quotes that this file declares is declared."""
    for quoted in _QUOTED.finditer(message):
        line, column = declaration_line(context, quoted.group(1))
        if line is not None:
            return line, column
    return None, None


class DriverAccepts(_DriverRule):
    code = "SL802"
    name = "driver-accepts"
    severity = Severity.WARNING
    summary = "glslang rejects what the GL driver (lint --driver) accepts: portable code must pass both"
    assumes = "only with --driver; glslang's error stays reported as well, and decides the exit status"
    precision = ("on glslang's 178 compile tests (docs/rules-policy.md) glslang rejects 3 "
                 "files the driver accepts; the suite expects 2 of them to fail (Mesa is lenient: "
                 "420_size_gl_in.geom, glsl.430.layoutOffset.error.vert)")
    bad_example = ("#version 330 core\n#extension GL_ARB_arrays_of_arrays : enable\nout vec4 c;\n"
                   "void main() {\n    float a[2][2];\n    a[0][0] = 1.0;\n    c = vec4(a[0][0]);\n}\n")
    good_example = "#version 330 core\nout vec4 c;\nvoid main() {\n    c = vec4(1.0);\n}\n"

    def check(self, context: FileContext) -> Iterable[Diagnostic]:
        if context.driver is None or _errors(context.driver) or \
                any(m[3] == "crash" for m in context.driver):
            return []
        return [Diagnostic(str(context.file.path), d.line, d.column, self.code, self.severity,
                           f"glslang rejects this but the GL driver accepts it ({d.code}: {d.message})")
                for d in _glslang_errors(context)]


class DriverCrashed(_DriverRule):
    code = "SL803"
    name = "driver-check-failed"
    severity = Severity.WARNING
    summary = "the driver check could not finish (the driver crashed or hung in its child process)"
    precision = "reports a fact (a crash or a timeout of the child), not a guess"
    assumes = "only with --driver"
    bad_example = ""  # needs a driver bug: tested by making the child fail
    good_example = "#version 330 core\nout vec4 c;\nvoid main() {\n    c = vec4(1.0);\n}\n"

    def check(self, context: FileContext) -> Iterable[Diagnostic]:
        if context.driver is None:
            return []
        return [Diagnostic(str(context.file.path), None, None, self.code, self.severity,
                           f"the GL driver check failed: {m[4]}")
                for m in context.driver if m[3] == "crash"]


RULES = (DriverRejects(), DriverAccepts(), DriverCrashed())
