"""The hooks of a warm GPU worker (shaderlab.sandbox.worker, named by shaderlab.check.workers):
its start, and its clean-up between jobs."""
from __future__ import annotations

# What the jobs run, imported with this module before the first job comes: a worker forked
# early (shaderlab check of one spec) loads them while its parent loads the spec.
import shaderlab.execute.fragment
import shaderlab.execute.job
import shaderlab.execute.render
import shaderlab.execute.vertex  # noqa: F401
from shaderlab.execute.context import get_context, reset_state
from shaderlab.execute.program import PROGRAMS


def warm_worker() -> None:
    """A GPU worker's start, before its first job: the context (EGL, the driver's threads)."""
    get_context()


def reset_worker() -> None:
    """A GPU worker between jobs: one job's programs (and their uniform values) are released and
    GL's state is reset, so that the next job sees what a fresh context would give it."""
    PROGRAMS.clear()
    reset_state()
