"""The NumPy side of a program spec: the mesh, its uniforms and the reference at any pixels.

``shaderlab check`` probes a few safe pixels of it; ``shaderlab render`` (and the grader's
pictures) evaluate it at every pixel. Both build it here, so both judge a shader the same way.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shaderlab.check.program import (
    MeshArrays,
    attribute_sources,
    build_mesh,
    table_of,
    vertex_attributes,
)
from shaderlab.compare.expect import Expectations, expectations
from shaderlab.compile import Compiler, declare
from shaderlab.errors import SpecError, close_match_hint
from shaderlab.execute.bind import conform, referenced_names
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.stages import Stage
from shaderlab.reference.raster import RasterResult
from shaderlab.spec.cases import CaseTable, uniform_values
from shaderlab.spec.model import Spec


@dataclass(frozen=True)
class Scene:
    vertex_decl: Declarations
    fragment_decl: Declarations
    mesh: MeshArrays
    attributes: dict[str, np.ndarray]  # shader attribute -> (V, k)
    uniforms: dict[str, np.ndarray]  # GL uniforms, shaped as the shaders declare them
    base: dict[str, np.ndarray]  # every uniform (and helper) value, one each
    vertex_table: CaseTable  # one row per mesh vertex
    vertex_expected: Expectations  # the vertex model at every vertex


def reference_scene(spec: Spec, compiler: Compiler,
                    options: Mapping[Path, Sequence[str]] | None = None) -> Scene:
    """Declarations, mesh, uniforms and the vertex model's outputs; the spec's mistakes raise here."""
    if Stage.VERTEX not in spec.models or Stage.FRAGMENT not in spec.models:
        raise SpecError("a program spec needs a reference model for each stage", path=str(spec.path),
                        line=spec.line_of.get("model", 1), hint="model: {vertex: phong_vertex, fragment: phong}")
    vertex_decl = declare(compiler, Stage.VERTEX, spec.shaders[Stage.VERTEX], options)
    fragment_decl = declare(compiler, Stage.FRAGMENT, spec.shaders[Stage.FRAGMENT], options)
    assert spec.mesh is not None
    mesh = build_mesh(spec, spec.mesh)
    attributes = vertex_attributes(spec, mesh, attribute_sources(spec, vertex_decl), vertex_decl)
    base = uniform_values(spec)
    uniforms = program_uniforms(spec, base, vertex_decl, fragment_decl)
    vertex_table = table_of(base, len(mesh.position), attributes, "vertex")
    vertex_expected = expectations(spec, spec.models[Stage.VERTEX], vertex_table, explicit=False)
    if "gl_Position" not in vertex_expected.values:
        raise SpecError(f"vertex model '{spec.models[Stage.VERTEX].name}' gives no gl_Position to draw with",
                        path=str(spec.path), line=spec.models[Stage.VERTEX].line)
    return Scene(vertex_decl, fragment_decl, mesh, attributes, uniforms, base, vertex_table, vertex_expected)


def reference_pixels(spec: Spec, scene: Scene, raster: RasterResult,
                     rows: np.ndarray | slice = slice(None)) -> tuple[CaseTable, Expectations]:
    """The fragment model at the rasterized pixels (``rows`` of them): varyings interpolated as
    the spec or the vertex model says (see :func:`interpolation_modes`)."""
    vertex_model = spec.models[Stage.VERTEX]
    modes = interpolation_modes(spec)
    varyings = {}
    for name in scene.fragment_decl.inputs:
        if name not in scene.vertex_expected.values:
            raise SpecError(f"fragment input '{name}' has no value: the vertex model "
                            f"'{vertex_model.name}' does not compute it", path=str(spec.path),
                            line=vertex_model.line, hint=close_match_hint(name, scene.vertex_expected.values))
        varyings[name] = raster.interpolate(scene.vertex_expected.values[name], modes.get(name, "smooth"))[rows]
    count = len(next(iter(varyings.values()))) if varyings else len(raster.pixels[rows])
    table = table_of(scene.base, count, varyings, "pixel")
    return table, expectations(spec, spec.models[Stage.FRAGMENT], table, explicit=False)


def interpolation_modes(spec: Spec) -> dict[str, str]:
    """Varying -> interpolation: the spec's ``interpolation:``, else the vertex model's output
    (flat models: flat; the others smooth, perspective-correct). The shader under test has no
    say: a smooth-shaded shader must not pass a flat spec by declaring itself smooth."""
    from shaderlab.reference import MODELS

    use = spec.models[Stage.VERTEX]
    modes = {use.outputs.get(o.name, o.target): o.interpolation for o in MODELS[use.name].outputs}
    return {**modes, **spec.interpolation}


def program_uniforms(spec: Spec, values: dict[str, np.ndarray], *declared: Declarations) -> dict[str, np.ndarray]:
    """The spec's uniform values shaped for the program's shaders (helpers and preset extras left out)."""
    helpers = referenced_names(spec)
    uniforms = {}
    for name, value in values.items():
        variable = next((d.uniforms[name] for d in declared if name in d.uniforms), None)
        if variable is None:
            if name in helpers or spec.uniforms[name].preset is not None:
                continue
            known = [n for d in declared for n in d.uniforms]
            raise SpecError(f"'{name}' is not a uniform of either shader", path=str(spec.path),
                            line=spec.uniforms[name].line, hint=close_match_hint(name, known) if known else None)
        uniforms[name] = conform(spec, name, value[None, ...], variable, spec.uniforms[name].line)[0]
    return uniforms
