"""What the GPU side raises, importable without moderngl: a parent that only builds jobs
(shaderlab.execute.passthrough, .bind, .job) never loads the driver's bindings."""
from __future__ import annotations

from shaderlab.errors import ShaderlabError


class ExecutionError(ShaderlabError):
    """GL reported an error, or the values given cannot be fed to the shader."""

    exit_code = 1
