"""Typical slips as variants of the reference: the spec's model run again with one mistake made
(the light vector reversed, the view vector from the origin, Phong's R.V for Blinn's N.H, the half
vector of unnormalized vectors, a gate the model does not have). A shader whose outputs match a
variant, within the comparison's own tolerance, in nearly every failing case made that slip: the
words say so, where a lighting term's factor could only say which term is off.

Pure NumPy over the quantities the comparison already gathered; evaluated only for a failing
output (``Expectations.variants`` is a function, called on demand).
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

# A variant names the cause when it matches the shader in this share of the failing cases.
VARIANT_SHARE = 0.9

Quantities = dict[str, np.ndarray]
Options = dict[str, Any]
Variant = tuple[str, Quantities, Options]

REVERSED_LIGHT = ("the light vector points the wrong way: it must go from the surface to the light "
                  "(light position - surface point)")
VIEW_FROM_ORIGIN = ("the view vector is taken from the origin, not from the eye position: "
                    "V = normalize(eye position - surface point)")
PHONG_FOR_BLINN = "the specular term uses Phong's R.V where the spec expects Blinn-Phong's N.H"
BLINN_FOR_PHONG = "the specular term uses Blinn-Phong's N.H where the spec expects Phong's R.V"
UNNORMALIZED_HALF = ("the half vector is built from the unnormalized light and view vectors: "
                     "normalize L and V before adding them")
GATED = "the specular term is gated on N.L, which the spec's model does not do"
NORMALS_BY_MODEL_VIEW = ("the normals are transformed with the model-view matrix, not the normal matrix "
                         "(its inverse transpose): wrong under a non-uniform scale")
NORMALS_BY_MODEL = ("the normals are transformed with mat3(model), not the normal matrix "
                    "mat3(transpose(inverse(model))): wrong under a non-uniform scale")


def variants(quantities: Mapping[str, np.ndarray], options: Mapping[str, Any]) -> list[Variant]:
    """The slips this model's quantities and options allow, each as (words, quantities, options)."""
    q, o = dict(quantities), dict(options)
    found: list[Variant] = []
    if "light_dir" in q:  # the interpolated surface-to-light vector
        found.append((REVERSED_LIGHT, {**q, "light_dir": -q["light_dir"]}, o))
    elif "light_position" in q and "position" in q and o.get("light", "point") == "point":
        mirrored = 2.0 * np.asarray(q["position"]) - np.asarray(q["light_position"])
        found.append((REVERSED_LIGHT, {**q, "light_position": mirrored}, o))
    elif "light_direction" in q:
        found.append((REVERSED_LIGHT, {**q, "light_direction": -q["light_direction"]}, o))
    if "eye_position" in q and o.get("space", "world") == "world":
        found.append((VIEW_FROM_ORIGIN, {**q, "eye_position": np.zeros_like(q["eye_position"])}, o))
    if o.get("specular") == "blinn" and o.get("half_vector") != "given":
        found.append((PHONG_FOR_BLINN, q, {**o, "specular": "phong"}))
        if o.get("half_vector") == "normalized":
            found.append((UNNORMALIZED_HALF, q, {**o, "half_vector": "unnormalized_sum"}))
    elif o.get("specular") == "phong":
        found.append((BLINN_FOR_PHONG, q, {**o, "specular": "blinn"}))
    if o.get("specular_gate") is False:
        found.append((GATED, q, {**o, "specular_gate": True}))
    if "norm_matrix" in q and "mv_matrix" in q:
        found.append((NORMALS_BY_MODEL_VIEW, {**q, "norm_matrix": q["mv_matrix"]}, o))
    if o.get("normal_matrix") == "inverse_transpose":
        found.append((NORMALS_BY_MODEL, q, {**o, "normal_matrix": "model"}))
    return found


def matching_variant(actual: np.ndarray, expected: np.ndarray, allowed: np.ndarray,
                     outputs: Callable[[], list[tuple[str, np.ndarray]]]) -> str | None:
    """The words of the variant the failing cases' ``actual`` values match (rows: the failing
    cases; ``allowed``: the comparison's tolerance there), or None."""
    for words, values in outputs():
        values = np.asarray(values, dtype=np.float64).reshape(actual.shape)
        if not np.isfinite(values).all() or np.array_equal(values, expected):
            continue
        with np.errstate(invalid="ignore"):
            close = (np.abs(actual - values) <= allowed).all(axis=1)
        if close.mean() >= VARIANT_SHARE:
            return words
    return None
