"""What the GL driver itself says: its identity and its compile/link logs (``lint --driver``)."""
from __future__ import annotations

import secrets
from collections.abc import Sequence

from shaderlab.execute import rawgl
from shaderlab.execute.context import check_gl, get_context
from shaderlab.execute.program import DriverMessage, ShaderSource, parse_driver_log
from shaderlab.glsl.stages import Stage

GL_STAGE_ENUMS = {
    Stage.VERTEX: 0x8B31,
    Stage.FRAGMENT: 0x8B30,
    Stage.GEOMETRY: 0x8DD9,
    Stage.TESS_CONTROL: 0x8E88,
    Stage.TESS_EVALUATION: 0x8E87,
    Stage.COMPUTE: 0x91B9,
}


def gl_info() -> dict[str, str]:
    """Renderer, version, vendor and GLSL version, for ``shaderlab doctor``."""
    info = get_context().info
    return {
        "renderer": str(info["GL_RENDERER"]),
        "version": str(info["GL_VERSION"]),
        "vendor": str(info["GL_VENDOR"]),
        "glsl_version": rawgl.glsl_version(),
    }


def _uncached(text: str) -> str:
    """The source with a unique trailing comment: Mesa's shader cache, keyed by the source's hash,
    otherwise skips recompiling a shader it has seen and the info log (its warnings) comes back empty.
    A comment after the last line moves no line numbers."""
    return f"{text}\n// shaderlab driver check {secrets.token_hex(8)}\n"


def compile_with_driver(sources: Sequence[ShaderSource]) -> list[DriverMessage]:
    """Compile each source, and link them when they are a program (two stages or more); Mesa's
    messages (warnings too) as tuples, [] when clean.

    A lone shader is compiled only: a file need not be a whole program (a library part without
    main, a vertex shader whose fragment stage the application supplies), and linking it alone
    would report what the application's real link never sees. Link messages carry no line; they
    are reported against the last source (the fragment shader in a vertex+fragment pair, which is
    where an unfed input is declared).
    """
    ctx = get_context()
    messages: list[DriverMessage] = []
    handles: list[int] = []
    all_compiled = True
    try:
        for source in sources:
            handle, ok, log = rawgl.compile_shader(GL_STAGE_ENUMS[source.stage], _uncached(source.text))
            handles.append(handle)
            all_compiled &= ok
            found = parse_driver_log(log, source.path)
            if not ok and not any(m[3] == "error" for m in found):  # a rejection is never lost
                found.append((source.path, None, None, "error",
                              log.strip() or "the driver rejected the shader and gave no message"))
            messages.extend(found)
        if all_compiled and len(handles) > 1:
            _, log = rawgl.link_program(handles)
            messages.extend(m for m in parse_driver_log(log, sources[-1].path) if m not in messages)
    finally:
        for handle in handles:
            rawgl.delete_shader(handle)
    check_gl(ctx, "compiling with the driver")
    return messages
