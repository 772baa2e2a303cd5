"""Writing shader tests in Python: compile once, run a stage on NumPy arrays, compare with a reference.

    from shaderlab.testing import ShaderStage, assert_close
    from shaderlab.reference import MODELS

    stage = ShaderStage.load("shaders/phong.frag")          # glslang + the declared interface
    outputs = stage.run({"varyingNormal": normals, ...}, uniforms={"light.diffuse": [1, 1, 1, 1], ...})
    assert_close(outputs["fragColor"], expected_rgba, shininess=51.2)

The pytest plugin provides a session-scoped ``shader_stage`` fixture (``shader_stage(path)``) that
loads each file once. Runs happen in this process on the shared GL context: fast, but without the
child-process isolation ``shaderlab check`` uses for untrusted shaders.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from shaderlab.compile import CompileFailed, declare, find_compiler, reflect
from shaderlab.diagnostics import Severity
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.stages import Stage, detect_stage
from shaderlab.glsl.types import Variable


@dataclass(frozen=True)
class ShaderStage:
    """One compiled shader stage and its declared interface."""

    path: Path
    stage: Stage
    text: str
    declared: Declarations

    @classmethod
    def load(cls, path: str | Path, stage: Stage | None = None) -> ShaderStage:
        """Compile with glslang (raising CompileFailed with its diagnostics) and read the interface."""
        path = Path(path)
        text = path.read_text(encoding="utf-8")
        stage = detect_stage(path, text, stage)
        compiler = find_compiler()
        reflect(compiler, [(stage, path)])  # raises CompileFailed on errors
        return cls(path, stage, text, declare(compiler, stage, path))

    def run(self, inputs: Mapping[str, Any], uniforms: Mapping[str, Any] | None = None,
            textures: Mapping[str, np.ndarray] | None = None, count: int | None = None) -> dict[str, np.ndarray]:
        """Run every case (one row per case of ``inputs``) in one GPU call; outputs as float arrays."""
        from shaderlab.execute import ShaderSource, run_fragment, run_vertex

        arrays = {name: np.asarray(value, dtype=np.float32) for name, value in inputs.items()}
        values = {name: _uniform(name, value, self.declared.uniforms.get(name)) for name, value in (uniforms or {}).items()}
        source = ShaderSource(self.stage, self.text, str(self.path))
        input_vars = [self.declared.inputs[name] for name in arrays if name in self.declared.inputs]
        unknown = sorted(set(arrays) - set(self.declared.inputs))
        if unknown:
            raise ShaderlabError(f"'{unknown[0]}' is not an input of {self.path.name}", path=str(self.path),
                                 hint="inputs: " + ", ".join(self.declared.inputs))
        outputs = list(self.declared.outputs.values())
        if self.stage is Stage.VERTEX:
            result = run_vertex(source, arrays, input_vars, outputs, values, count=count)
        elif self.stage is Stage.FRAGMENT:
            result = run_fragment(source, arrays, input_vars, outputs, [values], None, textures, count=count)
        else:
            raise ShaderlabError(f"only vertex and fragment stages run, not {self.stage.value}", path=str(self.path))
        return {name: np.asarray(array) for name, array in result.outputs.items()}


def _uniform(name: str, value: Any, variable: Variable | None) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64)
    if variable is not None and variable.type is not None and variable.type.shape == (1,):
        return array.reshape(())
    return array


def assert_close(actual: np.ndarray, expected: np.ndarray, *, atol: float | None = None,
                 rtol: float | None = None, shininess: float | None = None) -> None:
    """Fail with the worst case when ``actual`` and ``expected`` differ beyond the tolerance.

    The default tolerance is shaderlab's float32-derived one (larger for a larger ``shininess``).
    """
    from shaderlab.compare.tolerance import Tolerance, compare_output, default_tolerance

    default = default_tolerance(shininess)
    tolerance = Tolerance(atol=default.atol if atol is None else atol, rtol=default.rtol if rtol is None else rtol)
    got = np.asarray(actual, dtype=np.float64)
    want = np.asarray(expected, dtype=np.float64)
    count = got.shape[0] if got.ndim else 1
    check = compare_output("output", got.reshape(count, -1), want.reshape(count, -1), tolerance)
    if check.passed.all():
        return
    worst = int(np.argmax(np.where(check.passed, -np.inf, np.max(check.error - check.allowed, axis=1))))
    failed = int((~check.passed).sum())
    raise AssertionError(
        f"{failed} of {count} cases differ; worst is case {worst}: expected {check.expected[worst].tolist()}, "
        f"actual {check.actual[worst].tolist()} (error {np.max(check.error[worst]):.3g}, "
        f"allowed {np.max(check.allowed[worst]):.3g})")


__all__ = ["CompileFailed", "ShaderStage", "Severity", "assert_close"]
