"""Running shaders for real on the GL driver (llvmpipe here): the only code that imports moderngl.

The names below load on first use: a parent that only builds jobs (``shaderlab.execute.bind``,
``.job``) and hands them to a GPU worker does not import the runners, the driver or the renderer.
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from shaderlab.execute.arrays import RunResult
    from shaderlab.execute.context import get_context
    from shaderlab.execute.driver import compile_with_driver, gl_info
    from shaderlab.execute.errors import ExecutionError
    from shaderlab.execute.fragment import run_fragment
    from shaderlab.execute.program import DriverError, ShaderSource
    from shaderlab.execute.render import render_program
    from shaderlab.execute.vertex import run_vertex

_WHERE = {"RunResult": "arrays", "ExecutionError": "errors", "get_context": "context",
          "compile_with_driver": "driver", "gl_info": "driver", "run_fragment": "fragment",
          "DriverError": "program", "ShaderSource": "program", "render_program": "render",
          "run_vertex": "vertex"}

__all__ = ["DriverError", "ExecutionError", "RunResult", "ShaderSource", "compile_with_driver", "get_context",
           "gl_info", "render_program", "run_fragment", "run_vertex"]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'shaderlab.execute' has no attribute '{name}'")
    value = getattr(importlib.import_module(f"shaderlab.execute.{module}"), name)
    globals()[name] = value
    return value
