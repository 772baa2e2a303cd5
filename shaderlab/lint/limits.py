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

glslang also has gaps it says nothing of (``glslang_gap``): a file that turns on an extension
glslang knows by name (no warning) while glslang lacks what the extension adds at this version
(``#extension GL_ARB_uniform_buffer_object : require`` in GLSL 1.30, whose first error is then a
syntax error at ``layout``), and built-in functions glslang declares from a later version than
the specification (``GLSLANG_FUNCTION_GAPS``). Such a rejection is no limit glslang admits, so
only the driver's acceptance of the whole file overrules it.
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


# glslang: a missing extension, and its gating of GLSL 1.10 and 1.20 features the specification
# gives without an extension or version condition: it asks for GL_ARB_shader_texture_lod before a vertex shader's
# texture2DLod (GLSL 1.10 section 8.7: the Lod built-ins are the vertex shader's own; the
# extension brings them to the fragment shader, where Mesa asks for it too), and it lacks the
# embedded struct definitions of GLSL 1.10 (section 4.1.8; GLSL 1.20 removed them, and Mesa
# rejects them there). Only these: glslang's "required extension not requested" for another
# feature is the code's fault (460.frag's [[unroll]] without GL_EXT_control_flow_attributes).
GLSLANG = Patterns(
    errors=_compiled(r"extension not supported: ",
                     r"'\w+Lod' ?: required extension not requested: GL_ARB_shader_texture_lod",
                     r"cannot nest a structure definition inside a structure"),
    warnings=_compiled(r"extension not supported: ", r"extension is only partially supported: "),
    cascades=_compiled(r"undeclared identifier", r"no matching overloaded function found",
                       r"syntax error", r"not supported for this version or the enabled extensions"),
)
# Built-in functions glslang 13.1.1 declares only from a later version than the specification's:
# inverse() is GLSL 1.40 (1.40 section 8.5), glslang declares it from 1.50.
GLSLANG_FUNCTION_GAPS = _compiled(r"^'inverse' ?: no matching overloaded function found")
# An #extension that turns an extension on (all cannot be required or enabled).
_EXTENSION_ON = re.compile(r"^[ \t]*#[ \t]*extension[ \t]+(?!all\b)\w+[ \t]*:[ \t]*(?:require|enable)\b",
                           re.MULTILINE)
# Mesa's GLSL compiler (the llvmpipe driver here).
# Mesa's preprocessor resolves #include (GL_ARB_shading_language_include) against the named
# strings the application defines; the driver check defines none, so an include it cannot find
# says nothing of the code (globjects' shaderincludes/test.frag, whose include glslang resolves).
MESA = Patterns(
    # An #error of the shader's own that fires in Mesa but not in glslang took its branch on a
    # macro the two define differently: an extension's (#ifndef GL_ARB_bindless_texture), a
    # version's or a profile's, which is the driver's implementation, not the code.
    errors=_compiled(r"extension `[^']+' unsupported in ", r"is not supported\. Supported versions are",
                     r"profile is not supported", r"unrecognized layout identifier", r"^#error\b",
                     r"^include \S.* not found$"),
    warnings=_compiled(r"extension `[^']+' unsupported in "),
    cascades=_compiled(r"undeclared", r"no function with name", r"no matching function",
                       r"syntax error"),
)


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


def glslang_gap(diagnostics: Sequence[Diagnostic], source: str) -> str | None:
    """Why glslang's rejection of ``source`` may be a gap of glslang's that it does not admit
    (None: no such sign): its first error is a missing built-in function of GLSLANG_FUNCTION_GAPS,
    or the file turns on an extension glslang did not warn about and the first error is of a kind
    a missing extension causes."""
    errors = [d.message for d in diagnostics if d.severity is Severity.ERROR]
    if not errors:
        return None
    if any(p.search(errors[0]) for p in GLSLANG_FUNCTION_GAPS):
        return errors[0]
    warned = any(p.search(d.message) for d in diagnostics for p in GLSLANG.warnings)
    if warned or not _EXTENSION_ON.search(source) or not any(p.search(errors[0]) for p in GLSLANG.cascades):
        return None
    return errors[0]


DriverMessage = tuple[str, "int | None", "int | None", str, str]


def driver_limit(messages: Sequence[DriverMessage]) -> str | None:
    """Why the driver's rejection of a file is the driver's limit (None: trusted, or none)."""
    errors = [m[4] for m in messages if m[3] == "error"]
    warnings = [m[4] for m in messages if m[3] == "warning"]
    return limit_reason(errors, warnings, MESA)


def driver_rejects(messages: Sequence[DriverMessage]) -> bool:
    return any(m[3] == "error" for m in messages)


def yield_glslang_limits(diagnostics: list[Diagnostic], messages: Sequence[DriverMessage] | None,
                         source: str = "") -> list[Diagnostic]:
    """One file's glslang findings under the --driver policy: where glslang rejects it for its
    own limit and the driver answered (accepting, or rejecting for its own reason, which SL801
    reports), glslang's errors become warnings; so they do for a gap of glslang's (glslang_gap
    on ``source``, the file's text) when the driver accepts the file. Without the driver's
    answer they stay."""
    if messages is None or any(m[3] == "crash" for m in messages):
        return diagnostics
    reason = glslang_limit(diagnostics)
    if reason is None and not driver_rejects(messages):
        reason = glslang_gap(diagnostics, source)
    if reason is None:
        return diagnostics
    return [d._replace(severity=Severity.WARNING, message=d.message + " (glslang's own limit: "
                       "with --driver the GL driver's verdict decides)")
            if d.severity is Severity.ERROR else d for d in diagnostics]
