"""Pieces shared by the model definitions: light/material quantities and their arrays."""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from shaderlab.reference.contract import ModelResult, Option, Quantity
from shaderlab.reference.lighting import (
    LightArrays,
    LightingOptions,
    MaterialArrays,
    Terms,
)

BLACK = (0.0, 0.0, 0.0, 1.0)
NO_EMISSION = (0.0, 0.0, 0.0, 0.0)


def matvec(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Per-case matrix @ column vector: (n, k, k) x (n, k) -> (n, k)."""
    return np.asarray(np.einsum("nij,nj->ni", m, v), dtype=np.float64)


def homogeneous(v: np.ndarray, w: float) -> np.ndarray:
    """(n, 3) -> (n, 4) with the given w."""
    return np.concatenate([v, np.full((v.shape[0], 1), w)], axis=1)


def light_prefixes(count: int) -> list[str]:
    """The seed's one light is ``light``; several are ``lights[i]`` (a uniform array of structs)."""
    return ["light"] if count == 1 else [f"lights[{i}]" for i in range(count)]


def light_quantities(count: int, *, position: bool = True) -> list[Quantity]:
    out: list[Quantity] = []
    for prefix in light_prefixes(count):
        out += [
            Quantity(f"{prefix}.ambient", (4,), f"{prefix}.ambient", BLACK,
                     "light ambient color (the seed's application sets it to black)"),
            Quantity(f"{prefix}.diffuse", (4,), f"{prefix}.diffuse", None, "light diffuse color"),
            Quantity(f"{prefix}.specular", (4,), f"{prefix}.specular", None, "light specular color"),
        ]
        if position:
            out.append(Quantity(f"{prefix}.position", (4,), f"{prefix}.position", None,
                                "eye-space light position (w=1 point; w=0 direction toward it)"))
    return out


def material_quantities() -> list[Quantity]:
    return [
        Quantity("global_ambient", (4,), "globalAmbient", None, "global ambient light"),
        Quantity("material.ambient", (4,), "material.ambient", None, ""),
        Quantity("material.diffuse", (4,), "material.diffuse", None, ""),
        Quantity("material.specular", (4,), "material.specular", None, ""),
        Quantity("material.shininess", (), "material.shininess", None, "specular exponent"),
        Quantity("material.emission", (4,), "material.emission", NO_EMISSION,
                 "glow color; the seed's shaders have none, so it defaults to zero"),
    ]


def lights_from(q: Mapping[str, np.ndarray], count: int, *, position: bool = True) -> list[LightArrays]:
    out = []
    for prefix in light_prefixes(count):
        n = q[f"{prefix}.diffuse"].shape[0]
        pos = q[f"{prefix}.position"] if position else np.zeros((n, 4))
        out.append(LightArrays(q[f"{prefix}.ambient"], q[f"{prefix}.diffuse"],
                               q[f"{prefix}.specular"], pos))
    return out


def material_from(q: Mapping[str, np.ndarray]) -> MaterialArrays:
    return MaterialArrays(q["material.ambient"], q["material.diffuse"], q["material.specular"],
                          q["material.shininess"], q["material.emission"])


def unit_material(shininess: np.ndarray) -> MaterialArrays:
    """Material of ones: for interfaces that pass light*material products (the old slides)."""
    n = shininess.shape[0]
    ones = np.ones((n, 4))
    return MaterialArrays(ones, ones, ones, shininess, np.zeros((n, 4)))


def lighting_option_specs(
    *, specular: str, scale: float, half_vector: str, gate: bool, allow_given: bool
) -> tuple[Option, ...]:
    halves = ("normalized", "unnormalized_sum", "given") if allow_given else ("normalized", "unnormalized_sum")
    return (
        Option("specular", specular, ("phong", "blinn"),
               "phong: R.V with R = reflect(-L, N); blinn: N.H"),
        Option("shininess_scale", scale, None,
               "multiplies the shininess (the 430 Blinn-Phong slide uses 3.0)", minimum=0.0),
        Option("half_vector", half_vector, halves,
               "normalized: normalize(L^+V^); unnormalized_sum: normalize(Lraw+Vraw)"
               + ("; given: the interpolated varying" if allow_given else "")),
        Option("specular_gate", gate, None, "zero specular where N.L < 0 (the old slides do)"),
    )


def lighting_options(options: Mapping[str, object]) -> LightingOptions:
    return LightingOptions(
        specular=options["specular"],  # type: ignore[arg-type]
        shininess_scale=float(options["shininess_scale"]),  # type: ignore[arg-type]
        half_vector=options["half_vector"],  # type: ignore[arg-type]
        specular_gate=bool(options["specular_gate"]),
    )


def lit_result(outputs: dict[str, np.ndarray], terms: Terms,
               parts: dict[str, np.ndarray] | None = None,
               part_colors: dict[str, np.ndarray] | None = None) -> ModelResult:
    """A lit model's result: the color's terms (or ``parts`` as they appear in the output, with
    ``part_colors``), the cases GLSL leaves undefined, with one light the specular cosine, and
    each term's color ("color.ambient", ...) for explain_terms."""
    extras: dict[str, np.ndarray] = {}
    if terms.specular_cosine is not None:
        extras["specular_cosine"] = terms.specular_cosine
    if terms.undefined is not None:
        extras["undefined"] = terms.undefined
    if terms.ungated_specular is not None and parts is None:
        extras["ungated_specular"] = terms.ungated_specular
    colors = terms.colors if parts is None else part_colors
    for name, color in (colors or {}).items():
        extras[f"color.{name}"] = color
    return ModelResult(outputs, {"color": terms.as_dict() if parts is None else parts}, {"color": extras})
