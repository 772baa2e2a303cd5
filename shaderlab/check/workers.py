"""Warm GPU workers for check and grade: each makes its GL context once and serves job after job
(shaderlab.sandbox.worker), with the limits of a child per job.

This module imports nothing heavy: ``shaderlab check`` forks its worker before it loads numpy,
the spec and the compiler, so that the worker's imports and EGL context overlap them.
"""
from __future__ import annotations

from shaderlab.sandbox.worker import Workers

# Named, not imported: the worker imports them (shaderlab.execute, numpy, moderngl) itself.
WARM_HOOK = "shaderlab.execute.warm:warm_worker"
RESET_HOOK = "shaderlab.execute.warm:reset_worker"


def gpu_workers(count: int = 1) -> Workers:
    """``count`` workers, not started yet (``start`` forks them from the calling thread)."""
    return Workers(count, warm=WARM_HOOK, reset=RESET_HOOK)
