"""Program specs: draw a mesh with the vertex and fragment shader together and probe pixels.

The reference runs the same pipeline in NumPy: the vertex model at every mesh vertex, the
rasterizer's perspective-correct interpolation (shaderlab.reference.raster) at pixels chosen well
inside triangles, then the fragment model — so per-vertex (Gouraud) and per-fragment (Phong)
lighting are checked the way the lecture compares them.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from shaderlab.errors import SpecError, close_match_hint, closest_match
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.stages import Stage
from shaderlab.spec.cases import CaseTable
from shaderlab.spec.model import Mesh, ModelUse, Spec

# Mesh arrays a shader attribute can take, and the vertex-model quantity each fills by default.
MESH_ARRAYS = ("position", "normal", "texcoord")
QUANTITY_ARRAY = {"vertex": "position", "normal": "normal", "texcoord": "texcoord"}


@dataclass(frozen=True)
class MeshArrays:
    position: np.ndarray  # (V, 3) object space
    normal: np.ndarray  # (V, 3)
    texcoord: np.ndarray  # (V, 2)
    triangles: np.ndarray  # (T, 3)

    def array(self, name: str) -> np.ndarray:
        return {"position": self.position, "normal": self.normal, "texcoord": self.texcoord}[name]


def _grid_texcoords(rows: int, cols: int) -> np.ndarray:
    i, j = np.meshgrid(np.arange(rows + 1) / rows, np.arange(cols + 1) / cols, indexing="ij")
    return np.stack([j.ravel(), i.ravel()], axis=1)


def build_mesh(spec: Spec, mesh: Mesh) -> MeshArrays:
    from shaderlab.reference import geometry

    p = mesh.params
    try:
        if mesh.kind == "sphere":
            rows, cols = int(p.get("u_steps", 24)), int(p.get("v_steps", 48))
            position, normal, triangles = geometry.sphere(rows, cols)
            texcoord = _grid_texcoords(rows, cols)
        elif mesh.kind == "torus":
            rows, cols = int(p.get("u_steps", 48)), int(p.get("v_steps", 24))
            position, normal, triangles = geometry.torus(float(p.get("major_radius", 0.7)),
                                                         float(p.get("minor_radius", 0.3)), rows, cols)
            texcoord = _grid_texcoords(rows, cols)
        elif mesh.kind == "height_field":
            n = int(p.get("n", 16))
            position, normal, triangles = geometry.height_field(n, float(p.get("time", 0.0)))
            texcoord = position[:, [0, 2]]
        else:
            position = np.asarray(p["positions"], dtype=np.float64).reshape(-1, 3)
            triangles = np.asarray(p["indices"], dtype=np.int64).reshape(-1, 3)
            normal = (np.asarray(p["normals"], dtype=np.float64).reshape(-1, 3) if "normals" in p
                      else geometry.vertex_normals(position, triangles))
            texcoord = (np.asarray(p["texcoords"], dtype=np.float64).reshape(-1, 2) if "texcoords" in p
                        else np.zeros((len(position), 2)))
            if triangles.size and (triangles.min() < 0 or triangles.max() >= len(position)) \
                    or len(normal) != len(position) or len(texcoord) != len(position):
                raise ValueError("indices, normals and texcoords must match the positions")
    except (ValueError, TypeError, KeyError) as error:
        raise SpecError(f"mesh '{mesh.kind}': {error}", path=str(spec.path), line=mesh.line) from None
    if mesh.flat:
        corners = triangles.reshape(-1)
        position, normal, triangles = geometry.unshared_flat(position, triangles)
        texcoord = texcoord[corners]
    return MeshArrays(position, normal, texcoord, np.asarray(triangles, dtype=np.int64))


def attribute_sources(spec: Spec, declared: Declarations) -> dict[str, str]:
    """Shader attribute -> mesh array: the spec's ``attributes:``, else the vertex model's names."""
    from shaderlab.reference import MODELS

    sources: dict[str, str] = {}
    use = spec.models.get(Stage.VERTEX)
    if use is not None:
        for quantity in MODELS[use.name].quantities_for(use.options):
            source = use.mapping.get(quantity.name, quantity.source)
            if quantity.name not in QUANTITY_ARRAY or not isinstance(source, str):
                continue
            if source in declared.inputs:
                sources[source] = QUANTITY_ARRAY[quantity.name]
            elif source not in spec.uniforms and source not in spec.attributes.values():
                _refuse_unfed(spec, use, quantity.name, source, declared)
    line = spec.line_of.get("attributes")
    for attribute, array in spec.attributes.items():
        if attribute not in declared.inputs:
            raise SpecError(f"attributes: '{attribute}' is not an input of the vertex shader",
                            path=str(spec.path), line=line, hint=close_match_hint(attribute, declared.inputs))
        if array not in MESH_ARRAYS:
            raise SpecError(f"attributes: unknown mesh array '{array}'", path=str(spec.path), line=line,
                            hint="expected one of: " + ", ".join(MESH_ARRAYS))
        sources[attribute] = array
    return sources


def _refuse_unfed(spec: Spec, use: ModelUse, quantity: str, source: str, declared: Declarations) -> None:
    """The vertex model reads the mesh's array as an input the vertex shader does not declare:
    the shader's input has another name, or the spec maps the quantity to the wrong one."""
    inputs = list(declared.inputs)
    close = closest_match(source, inputs)
    declares = f"; it declares {', '.join(repr(n) for n in inputs)}" if inputs else "; it declares no inputs"
    raise SpecError(f"the mesh's {QUANTITY_ARRAY[quantity]}s go to the vertex input '{source}' (the model's "
                    f"'{quantity}'), which the vertex shader does not declare{declares}",
                    path=str(spec.path), line=use.map_lines.get(quantity, use.line),
                    hint=(f"name the shader's input '{source}' (not '{close}'), or map '{quantity}: {close}'"
                          if close else f"map '{quantity}' to the shader's input under the vertex model's 'map:'"))


def vertex_attributes(spec: Spec, mesh: MeshArrays, sources: Mapping[str, str],
                      declared: Declarations) -> dict[str, np.ndarray]:
    """Mesh arrays shaped as the shader declares them (a vec4 position gets w = 1)."""
    attributes = {}
    for attribute, array_name in sources.items():
        array = mesh.array(array_name)
        variable = declared.inputs[attribute]
        width = variable.type.components if variable.type is not None else array.shape[1]
        if width == array.shape[1] + 1:
            array = np.concatenate([array, np.ones((len(array), 1))], axis=1)
        elif width != array.shape[1]:
            raise SpecError(f"attribute '{attribute}' is {variable.type.name if variable.type else '?'}; "
                            f"the mesh's {array_name} has {array.shape[1]} components",
                            path=str(spec.path), line=spec.line_of.get("attributes", spec.mesh.line if spec.mesh else 1))
        attributes[attribute] = array
    return attributes


def table_of(values: Mapping[str, np.ndarray], count: int, per_row: Mapping[str, np.ndarray],
             label: str) -> CaseTable:
    """A case table whose rows are mesh vertices or probe pixels."""
    columns = {name: np.broadcast_to(value, (count, *np.shape(value))) for name, value in values.items()}
    columns.update(per_row)
    return CaseTable(count, tuple(f"{label} {i}" for i in range(count)), (None,) * count, columns)

