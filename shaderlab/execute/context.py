"""The one OpenGL context per process, and the checks every call makes against it.

Only the ``shaderlab.execute`` package imports moderngl; everything downstream sees NumPy arrays.
"""
from __future__ import annotations

import moderngl

from shaderlab.errors import GLUnavailableError
from shaderlab.execute.errors import (
    ExecutionError as ExecutionError,  # re-exported: the runners raise it
)
from shaderlab.sandbox.job import forbid_fork

INSTALL_HINT = "install Mesa's EGL and DRI drivers: apt-get install libegl1 libgl1-mesa-dri (Debian/Ubuntu)"

# The versioned names first: every Mesa install has them, and naming them spares glcontext's
# ctypes.util.find_library, which starts `ldconfig -p` processes (~20 ms per context). Then
# glcontext's own search (the unversioned names, which exist only with the -dev packages).
# GLCONTEXT_LINUX_LIBGL / GLCONTEXT_LINUX_LIBEGL still override both.
_LIBRARY_CHOICES: tuple[dict[str, str], ...] = ({"libgl": "libGL.so.1", "libegl": "libEGL.so.1"}, {})

_context: moderngl.Context | None = None
_keeper_fbo: moderngl.Framebuffer | None = None


def _create() -> moderngl.Context:
    reasons: list[str] = []
    for libraries in _LIBRARY_CHOICES:
        try:
            return moderngl.create_standalone_context(backend="egl", **libraries)  # type: ignore[arg-type]
        except Exception as error:  # noqa: BLE001 - glcontext raises bare Exception
            reasons.append(str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__)
    raise GLUnavailableError(f"no OpenGL context: {reasons[-1]}", hint=INSTALL_HINT)


def get_context() -> moderngl.Context:
    """The process's standalone EGL context, created on first use with a framebuffer bound.

    A surfaceless context has no default framebuffer: without one bound, every draw and even
    transform feedback fails with GL_INVALID_FRAMEBUFFER_OPERATION and leaves zeros.
    """
    global _context, _keeper_fbo
    if _context is None:
        # A forked child would inherit this context without the driver's threads.
        forbid_fork("a GL context")
        ctx = _create()
        _keeper_fbo = ctx.simple_framebuffer((1, 1))
        _keeper_fbo.use()
        _context = ctx
    return _context


def bind_keeper_framebuffer() -> None:
    """Re-bind the 1x1 framebuffer after a call used (and released) its own."""
    get_context()
    assert _keeper_fbo is not None
    _keeper_fbo.use()


def check_gl(ctx: moderngl.Context, what: str) -> None:
    """Raise when GL recorded an error: a failed draw leaves zeros that must never pass as results."""
    error = ctx.error
    if error != "GL_NO_ERROR":
        raise ExecutionError(f"OpenGL reported {error} while {what}",
                             hint="this is a shaderlab or driver bug; please report it with the shader")


def limit(name: str) -> int:
    """An integer GL_MAX_* limit of the context."""
    value = get_context().info[name]
    return int(value[0] if isinstance(value, tuple) else value)


def reset_state() -> None:
    """GL's state as a new context has it, for the next user of this one: nothing enabled, the
    default depth function, the 1x1 framebuffer bound, no error pending."""
    ctx = get_context()
    ctx.enable_only(moderngl.NOTHING)
    ctx.depth_func = "<"
    bind_keeper_framebuffer()
    _ = ctx.error
