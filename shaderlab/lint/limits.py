"""``lint --driver``: which compiler's rejection decides, and which rejections are a compiler's
own implementation limit rather than a verdict on the GLSL.

A rejection is trusted unless its reason is a limit of the compiler that gives it: an extension
it does not support, a version or profile it lacks, a qualifier it does not implement. A limit
is no verdict: the other compiler's acceptance wins, and a file fails when either compiler
rejects it for a trusted reason (docs/rules-policy.md, "lint --driver: which compiler decides").

A compiler's rejection is a limit when

- one of its errors says so itself (``LIMIT_ERRORS``), or
- it warned that an extension the file enables is unsupported (``LIMIT_WARNINGS``) and its first
  error is of a kind a missing extension causes (``CASCADES``): a name or function the extension
  would declare, a syntax error on a type or keyword it would add. Errors come in source order,
  so the first one is the cause; what follows it may be cascades of it. A first error of another
  kind (a literal out of range, a misplaced qualifier) is a verdict on the code.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import NamedTuple

from shaderlab.diagnostics import Diagnostic, Severity


class Patterns(NamedTuple):
    errors: tuple[re.Pattern[str], ...]  # an error that is the compiler's own limit
    warnings: tuple[re.Pattern[str], ...]  # a warning that an extension the file enables is missing
    cascades: tuple[re.Pattern[str], ...]  # a first error a missing extension causes


def _compiled(*patterns: str) -> tuple[re.Pattern[str], ...]:
    return tuple(re.compile(p) for p in patterns)


GLSLANG = Patterns(
    errors=_compiled(r"extension not supported: "),
    warnings=_compiled(r"extension not supported: ", r"extension is only partially supported: "),
    cascades=_compiled(r"undeclared identifier", r"no matching overloaded function found",
                       r"syntax error", r"not supported for this version or the enabled extensions"),
)
# Mesa's GLSL compiler (the llvmpipe driver here).
MESA = Patterns(
    errors=_compiled(r"extension `[^']+' unsupported in ", r"is not supported\. Supported versions are",
                     r"profile is not supported", r"unrecognized layout identifier"),
    warnings=_compiled(r"extension `[^']+' unsupported in "),
    cascades=_compiled(r"undeclared", r"no function with name", r"no matching function",
                       r"syntax error"),
)

# glslang's gating of GLSL 1.10 and 1.20 features the specification gives without an extension
# or version condition: it asks for GL_ARB_shader_texture_lod before a vertex shader's
# texture2DLod (GLSL 1.10 section 8.7: the Lod built-ins are the vertex shader's own; the
# extension brings them to the fragment shader, where Mesa asks for it too), and it lacks the
# embedded struct definitions of GLSL 1.10 (section 4.1.8; GLSL 1.20 removed them, and Mesa
# rejects them there). Only these: glslang's "required extension not requested" for another
# feature is the code's fault (460.frag's [[unroll]] without GL_EXT_control_flow_attributes).
GLSLANG = GLSLANG._replace(errors=GLSLANG.errors + _compiled(
    r"'\w+Lod' ?: required extension not requested: GL_ARB_shader_texture_lod",
    r"cannot nest a structure definition inside a structure"))

# Mesa's preprocessor resolves #include (GL_ARB_shading_language_include) against the named
# strings the application defines; the driver check defines none, so an include it cannot find
# says nothing of the code (globjects' shaderincludes/test.frag, whose include glslang resolves).
MESA = MESA._replace(errors=MESA.errors + _compiled(r"^include \S.* not found$"))


def limit_reason(errors: Sequence[str], warnings: Iterable[str], patterns: Patterns) -> str | None:
    """The message that makes this rejection the compiler's own limit, or None (trusted)."""
    for message in errors:
        if any(p.search(message) for p in patterns.errors):
            return message
    if not errors or not any(p.search(errors[0]) for p in patterns.cascades):
        return None
    return next((w for w in warnings if any(p.search(w) for p in patterns.warnings)), None)


def glslang_limit(diagnostics: Sequence[Diagnostic]) -> str | None:
    """Why glslang's rejection of a file is glslang's limit (None: trusted, or no rejection)."""
    errors = [d.message for d in diagnostics if d.severity is Severity.ERROR]
    warnings = [d.message for d in diagnostics if d.severity is not Severity.ERROR]
    return limit_reason(errors, warnings, GLSLANG)


DriverMessage = tuple[str, "int | None", "int | None", str, str]


def driver_limit(messages: Sequence[DriverMessage]) -> str | None:
    """Why the driver's rejection of a file is the driver's limit (None: trusted, or none)."""
    errors = [m[4] for m in messages if m[3] == "error"]
    warnings = [m[4] for m in messages if m[3] == "warning"]
    return limit_reason(errors, warnings, MESA)


def driver_rejects(messages: Sequence[DriverMessage]) -> bool:
    return any(m[3] == "error" for m in messages)


def yield_glslang_limits(diagnostics: list[Diagnostic],
                         messages: Sequence[DriverMessage] | None) -> list[Diagnostic]:
    """One file's glslang findings under the --driver policy: where glslang rejects it for its
    own limit and the driver answered (accepting, or rejecting for its own reason, which SL801
    reports), glslang's errors become warnings. Without the driver's answer they stay."""
    if messages is None or any(m[3] == "crash" for m in messages):
        return diagnostics
    reason = glslang_limit(diagnostics)
    if reason is None:
        return diagnostics
    return [d._replace(severity=Severity.WARNING, message=d.message + " (glslang's own limit: "
                       "with --driver the GL driver's verdict decides)")
            if d.severity is Severity.ERROR else d for d in diagnostics]


_EXTENSION_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*extension[ \t]+(\w+)[ \t]*:", re.MULTILINE)
_CONDITIONAL = re.compile(r"^[ \t]*#[ \t]*(if|ifdef|ifndef|elif|else|endif)\b(.*)$")


def guarded_error(messages: Sequence[DriverMessage], text: str) -> str | None:
    """The driver's first error, when it is the file's own ``#error`` under a conditional on an
    extension the file enables (``#ifndef GL_ARB_x`` / ``#error`` / ``#endif``): the compiler
    defines an extension's macro only where it supports the extension, so the file stopped the
    compile because the driver lacks the extension. Mesa's preprocessor stops at ``#error``, so
    no message of its own says so."""
    errors = [m for m in messages if m[3] == "error"]
    if not errors or not errors[0][4].startswith("#error") or errors[0][1] is None:
        return None
    enabled = {name for name in _EXTENSION_DIRECTIVE.findall(text) if name != "all"}
    conditions: list[str] = []
    for line in text.splitlines()[:errors[0][1] - 1]:
        match = _CONDITIONAL.match(line)
        if match is None:
            continue
        word, rest = match.groups()
        if word in ("if", "ifdef", "ifndef"):
            conditions.append(rest)
        elif word == "endif" and conditions:
            conditions.pop()
        elif word in ("elif", "else") and conditions:
            conditions[-1] += " " + rest
    names = {name for condition in conditions for name in re.findall(r"\w+", condition)}
    return errors[0][4] if names & enabled else None
