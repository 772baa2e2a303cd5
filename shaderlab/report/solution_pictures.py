"""Pictures of a stage paired with the instructor's solution for the other stage, for any interface.

Where a stage spec's interface is not the lecture's (no partner shader in shaders/), the rubric
names the instructor's solution for the other stage. Both images are then real draws on the GL
driver with that solution: the student's stage, and the spec's own shader for the same stage
(the instructor's, which passes the spec) as the reference. The mesh reaches the vertex stage by
the names its inputs carry, the camera by the names of its matrix uniforms (CAMERA_NAMES); the
spec's own uniforms fill in the rest.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import Stage
from shaderlab.spec.model import Mesh, Spec

if TYPE_CHECKING:
    from shaderlab.compile import Compiler
    from shaderlab.glsl.declarations import Declarations

# Vertex input name (lower case, a regular expression searched in it) -> mesh array.
ATTRIBUTE_NAMES = (("norm", "normal"), ("tex|uv", "texcoord"), ("pos|vert", "position"))
# Matrix uniform name (lower case, searched in order) -> camera matrix of the scene.
CAMERA_NAMES = (("norm", "normal"), ("mvp|model_?view_?proj|view_?proj", "view_projection"),
                ("mv|model_?view", "model_view"), ("proj", "projection"), ("view", "view"),
                ("model|world", "model"))


class SolutionPictureError(ShaderlabError):
    """The solution and the spec cannot be drawn together (a vertex input or uniform without a value)."""


def camera(mesh: str) -> dict[str, np.ndarray]:
    """The picture's camera, by role: the same view of each mesh as the lecture-interface pictures."""
    from shaderlab.reference import transforms as tf

    tilt = 30.0 if mesh == "sphere" else 55.0
    model = tf.rotate(tilt, (1.0, 0.0, 0.0)) @ tf.scale(1.25, 0.9, 1.0)
    view = tf.translate(0.0, 0.0, -3.2)
    projection = tf.perspective(50.0, 1.0, 0.1, 100.0)
    mv = view @ model
    return {"model": model, "view": view, "projection": projection, "model_view": mv,
            "view_projection": projection @ mv, "normal": tf.inverse_transpose(mv)}


def _role(name: str, table: tuple[tuple[str, str], ...]) -> str | None:
    lowered = name.lower()
    return next((role for pattern, role in table if re.search(pattern, lowered)), None)


def _attributes(spec: Spec, mesh, declared: Declarations, solution: Path) -> dict[str, np.ndarray]:  # type: ignore[no-untyped-def]
    attributes = {}
    for name, variable in declared.inputs.items():
        role = _role(name, ATTRIBUTE_NAMES)
        if role is None or (role == "texcoord" and mesh.texcoord is None):
            raise SolutionPictureError(f"no mesh array for the solution's vertex input '{name}'",
                                       path=str(solution), hint="name it like position, normal or texCoord")
        array = mesh.array(role)
        width = variable.type.components if variable.type is not None else array.shape[1]
        if width == array.shape[1] + 1:
            array = np.concatenate([array, np.ones((len(array), 1))], axis=1)
        attributes[name] = np.asarray(array[:, :width], dtype=np.float32)
    return attributes


def _uniforms(spec: Spec, mesh_name: str, declared: list[Declarations]) -> dict[str, np.ndarray]:
    from shaderlab.check.scene import program_uniforms
    from shaderlab.spec.cases import uniform_values

    matrices = camera(mesh_name)
    values = {name: value for name, value in uniform_values(spec).items()
              if name in spec.uniforms and any(name in d.uniforms for d in declared)}
    uniforms = program_uniforms(spec, values, *declared)
    for decl in declared:
        for name, variable in decl.uniforms.items():
            size = variable.type.shape if variable.type is not None else ()
            if name in uniforms or size not in ((4, 4), (3, 3)):
                continue
            role = _role(name, CAMERA_NAMES)
            if role is not None:
                uniforms[name] = matrices[role][:size[0], :size[1]]
    return uniforms


def draw_with_solution(spec: Spec, judged: Stage, shader: Path, solution: Path, shape: Mesh,
                       size: int, compiler: Compiler) -> np.ndarray:
    """``shader`` for the judged stage and ``solution`` for the other, on the mesh ``shape``:
    (size, size, 4) float32, row 0 at the bottom as GL gives it."""
    from shaderlab.check.program import build_mesh
    from shaderlab.compile import declare
    from shaderlab.execute import ShaderSource, render_program

    stages = {judged: shader, (Stage.VERTEX if judged is Stage.FRAGMENT else Stage.FRAGMENT): solution}
    declared = {stage: declare(compiler, stage, path) for stage, path in stages.items()}
    mesh = build_mesh(spec, shape)
    mesh_name = shape.kind
    sources = {stage: ShaderSource(stage, path.read_text(encoding="utf-8", errors="replace"), str(path))
               for stage, path in stages.items()}
    outputs = tuple(declared[Stage.FRAGMENT].outputs.values())
    images = render_program(sources[Stage.VERTEX], sources[Stage.FRAGMENT],
                            _attributes(spec, mesh, declared[Stage.VERTEX], stages[Stage.VERTEX]),
                            mesh.triangles.astype(np.uint32),
                            _uniforms(spec, mesh_name, list(declared.values())), (size, size),
                            dict(spec.textures), outputs, clip_positions=False)
    if not images:
        raise SolutionPictureError("the fragment stage writes no output to draw", path=str(stages[Stage.FRAGMENT]))
    return np.asarray(next(iter(images.values())), dtype=np.float32)
