"""The NumPy lighting reference: the lecture's shaders as float64 math, vectorized over cases.

Pure NumPy; never imports moderngl (a test asserts it). See ``models.MODELS`` for the registry
the spec layer uses, ``lighting.shade`` for the equation, ``raster`` for the rasterizer's
interpolation.

Every name below loads with its module on first use (a spec of one model does not import the
others, the rasterizer or the transforms).
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from shaderlab.reference.contract import (
        ModelOptionError,
        ModelResult,
        Option,
        Output,
        Quantity,
        ReferenceModel,
        validate_options,
    )
    from shaderlab.reference.geometry import (
        displace_height,
        facet_normals,
        height,
        height_field,
        height_normal,
        sphere,
        torus,
        unshared_flat,
        vertex_normals,
    )
    from shaderlab.reference.lighting import (
        LightArrays,
        LightingOptions,
        MaterialArrays,
        Terms,
        clamp,
        glsl_pow,
        light_vector,
        normalize,
        reflect,
        shade,
    )
    from shaderlab.reference.materials import MATERIALS, Material
    from shaderlab.reference.models import MODELS
    from shaderlab.reference.raster import (
        RasterResult,
        choose_probes,
        interpolate,
        rasterize,
    )
    from shaderlab.reference.transforms import (
        identity,
        inverse_transpose,
        look_at,
        normal_matrix3,
        ortho,
        perspective,
        rotate,
        scale,
        translate,
    )

_WHERE = {
    "ModelOptionError": "contract", "ModelResult": "contract", "Option": "contract",
    "Output": "contract", "Quantity": "contract", "ReferenceModel": "contract",
    "validate_options": "contract", "displace_height": "geometry", "facet_normals": "geometry",
    "height": "geometry", "height_field": "geometry", "height_normal": "geometry",
    "sphere": "geometry", "torus": "geometry", "unshared_flat": "geometry",
    "vertex_normals": "geometry", "LightArrays": "lighting", "LightingOptions": "lighting",
    "MaterialArrays": "lighting", "Terms": "lighting", "clamp": "lighting", "glsl_pow": "lighting",
    "light_vector": "lighting", "normalize": "lighting", "reflect": "lighting", "shade": "lighting",
    "MATERIALS": "materials", "Material": "materials", "MODELS": "models", "RasterResult": "raster",
    "choose_probes": "raster", "interpolate": "raster", "rasterize": "raster",
    "identity": "transforms", "inverse_transpose": "transforms", "look_at": "transforms",
    "normal_matrix3": "transforms", "ortho": "transforms", "perspective": "transforms",
    "rotate": "transforms", "scale": "transforms", "translate": "transforms",
}

__all__ = [
    "MATERIALS", "MODELS", "LightArrays", "LightingOptions", "Material", "MaterialArrays",
    "ModelOptionError", "ModelResult", "Option", "Output", "Quantity", "ReferenceModel", "Terms",
    "clamp", "displace_height", "facet_normals", "glsl_pow", "height", "height_field",
    "height_normal", "identity", "inverse_transpose", "light_vector", "look_at", "normal_matrix3",
    "normalize", "ortho", "perspective", "reflect", "rotate", "scale", "shade", "sphere", "torus",
    "translate", "unshared_flat", "validate_options", "vertex_normals",
    "RasterResult", "choose_probes", "interpolate", "rasterize",
]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'shaderlab.reference' has no attribute '{name}'")
    value = getattr(importlib.import_module(f"shaderlab.reference.{module}"), name)
    globals()[name] = value
    return value
