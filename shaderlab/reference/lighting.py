"""The lecture's lighting equation in float64 NumPy, vectorized over cases.

Every variant the slides show is a parameter of :func:`shade`, not a copy of it:
Phong (R.V) or Blinn-Phong (N.H) specular, the 430 Blinn-Phong slide's exponent x3, its half
vector summed from the *unnormalized* L and V, the old slides' specular gate on N.L, any number
of point (w != 0) or directional (w == 0) lights.

Array convention: every per-case array has the case axis first, ``(n, 3)`` or ``(n, 4)``.

NaN policy: GLSL's ``normalize(0)`` is 0 * inversesqrt(0) (NaN on most GPUs) and ``pow(x, y)`` is
undefined for x < 0 or x == 0, y <= 0. The reference never yields NaN for finite inputs: a
zero-length vector normalizes to zero here, pow's base is clamped by max(., 0) before use, and
pow(0, 0) is 1 (the limit x**0). Inputs that hit those corners are undefined on the GPU; callers
that generate cases should avoid them (zero normals, a light at the surface point, an eye at it);
``Terms.undefined`` (and ``ModelResult.extras[output]["undefined"]``) flags every such case.
Measured on llvmpipe: normalize(0) = NaN, pow(0, 0) = 0, max(NaN, 0) = 0.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

SpecularModel = Literal["phong", "blinn"]
HalfVectorMode = Literal["normalized", "unnormalized_sum", "given"]
SPECULAR_MODELS: tuple[str, ...] = ("phong", "blinn")
HALF_VECTOR_MODES: tuple[str, ...] = ("normalized", "unnormalized_sum", "given")


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product over the last axis: (n, k) x (n, k) -> (n,)."""
    return np.asarray(np.einsum("...i,...i->...", a, b), dtype=np.float64)


def normalize(v: np.ndarray) -> np.ndarray:
    """GLSL normalize over the last axis, except that a zero vector stays zero (see NaN policy)."""
    v = np.asarray(v, dtype=np.float64)
    length = np.sqrt(dot(v, v))[..., None]
    safe = np.where(length > 0.0, length, 1.0)
    return np.where(length > 0.0, v / safe, 0.0)


def reflect(i: np.ndarray, n: np.ndarray) -> np.ndarray:
    """GLSL reflect(I, N) = I - 2 dot(N, I) N (N assumed unit length, as GLSL assumes)."""
    return np.asarray(i - 2.0 * dot(n, i)[..., None] * n, dtype=np.float64)


def clamp(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """GLSL clamp(x, lo, hi) = min(max(x, lo), hi)."""
    return np.asarray(np.minimum(np.maximum(x, lo), hi), dtype=np.float64)


def glsl_pow(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """pow for the specular factor: x is already max(., 0); pow(0, y > 0) = 0, pow(0, 0) = 1.

    GLSL leaves pow(0, y <= 0) undefined; the reference picks the limit x**0 = 1 for y == 0 so
    it stays finite. A negative exponent is outside the lighting model (shininess >= 0).
    """
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return np.asarray(np.power(x, y), dtype=np.float64)


@dataclass(frozen=True)
class LightingOptions:
    """Which of the slides' variants :func:`shade` computes.

    specular: "phong" uses R.V with R = reflect(-L, N) (the 430 Gouraud/Phong slides);
        "blinn" uses N.H (the old slides and the 430 Blinn-Phong slide).
    shininess_scale: multiplies the material shininess; the 430 Blinn-Phong slide uses 3.0
        (N.H is larger than R.V, so the exponent is raised to keep the highlight size).
    half_vector: "normalized": H = normalize(L^ + V^) (old slides);
        "unnormalized_sum": H = normalize(Lraw + Vraw), Lraw = light.position - P, Vraw = -P
        (the 430 slide's varyingHalfVector = varyingLightDir + (-varyingVertPos));
        "given": H comes from the caller (the interpolated varying).
    specular_gate: zero the specular term where N.L < 0 (old slides do; the 430 ones do not).
    """

    specular: SpecularModel = "phong"
    shininess_scale: float = 1.0
    half_vector: HalfVectorMode = "normalized"
    specular_gate: bool = False

    def __post_init__(self) -> None:
        if self.specular not in SPECULAR_MODELS:
            raise ValueError(f"specular must be one of {SPECULAR_MODELS}, not {self.specular!r}")
        if self.half_vector not in HALF_VECTOR_MODES:
            raise ValueError(f"half_vector must be one of {HALF_VECTOR_MODES}, not {self.half_vector!r}")


@dataclass(frozen=True)
class LightArrays:
    """One light over n cases: colors (n, 4) and homogeneous position (n, 4) in eye space.

    position w == 0: directional, xyz is the direction TOWARD the light; otherwise a point light
    at xyz (the 430 shaders declare a vec3 position and ignore w; the old ones test w != 0).
    """

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    position: np.ndarray


@dataclass(frozen=True)
class MaterialArrays:
    """A material over n cases: colors (n, 4), shininess (n,), emission (n, 4)."""

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    shininess: np.ndarray
    emission: np.ndarray


@dataclass(frozen=True)
class Terms:
    """The lighting equation's terms apart, each (n, 3); ``color`` is their sum with alpha 1."""

    emission: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    # max(R.V or N.H, 0) per case (gated cases 0) when there is one light; None for several.
    # Lets compare.explain_terms fit the exponent a wrong specular corresponds to.
    specular_cosine: np.ndarray | None = None
    # Cases where GLSL leaves the result undefined (zero-length N, L, V or H; pow(0, y <= 0)):
    # the reference's value there is a choice (see the NaN policy), so checkers should skip them.
    undefined: np.ndarray | None = None
    # Each term's color before its geometric factor (light color * material color, summed over
    # the lights), (n, 3): what tells the terms apart in a residual (compare.explain_terms).
    colors: dict[str, np.ndarray] | None = None
    # With specular_gate: the specular term as it would be without the gate, (n, 3). Where it
    # differs from ``specular`` is where a shader that forgets the gate differs.
    ungated_specular: np.ndarray | None = None

    @property
    def rgb(self) -> np.ndarray:
        return np.asarray(self.emission + self.ambient + self.diffuse + self.specular, dtype=np.float64)

    @property
    def color(self) -> np.ndarray:
        # The seed's shaders all write alpha 1.0 (vec4(..., 1.0) or color.a = 1.0).
        rgb = self.rgb
        return np.concatenate([rgb, np.ones((rgb.shape[0], 1))], axis=1)

    def as_dict(self) -> dict[str, np.ndarray]:
        return {
            "emission": self.emission,
            "ambient": self.ambient,
            "diffuse": self.diffuse,
            "specular": self.specular,
        }


def light_vector(position: np.ndarray, surface: np.ndarray) -> np.ndarray:
    """Unnormalized vector from the surface point toward the light (n, 3).

    Point light (w != 0): position.xyz - P; directional (w == 0): position.xyz.
    """
    xyz = position[:, :3]
    directional = (position[:, 3] == 0.0)[:, None]
    return np.where(directional, xyz, xyz - surface)


def _zero(v: np.ndarray) -> np.ndarray:
    return np.asarray(dot(v, v) == 0.0, dtype=bool)


def _specular_cosine(
    n: np.ndarray,
    l_hat: np.ndarray,
    l_raw: np.ndarray,
    v_raw: np.ndarray,
    half: np.ndarray | None,
    options: LightingOptions,
) -> tuple[np.ndarray, np.ndarray]:
    """(R.V or N.H, cases where the vector it needs has zero length)."""
    v_hat = normalize(v_raw)
    if options.specular == "phong":
        return dot(reflect(-l_hat, n), v_hat), _zero(v_raw)
    if options.half_vector == "normalized":
        h_raw = l_hat + v_hat
    elif options.half_vector == "unnormalized_sum":
        h_raw = l_raw + v_raw
    else:
        if half is None:
            raise ValueError("half_vector='given' needs a half vector for every light")
        h_raw = half
    return dot(n, normalize(h_raw)), _zero(h_raw) | _zero(v_raw)


def shade(
    *,
    normal: np.ndarray,
    view: np.ndarray,
    lights: Sequence[LightArrays],
    material: MaterialArrays,
    global_ambient: np.ndarray,
    options: LightingOptions = LightingOptions(),
    surface: np.ndarray | None = None,
    light_dirs: Sequence[np.ndarray | None] | None = None,
    half_vectors: Sequence[np.ndarray | None] | None = None,
) -> Terms:
    """The lecture's ADS lighting for n cases and any number of lights.

    normal: (n, 3) raw normal N (normalized here). view: (n, 3) raw vector toward the eye (Vraw;
    -P in eye space). surface: (n, 3) eye-space point P, needed for point lights unless
    ``light_dirs`` gives each light's raw L (the interpolated varyingLightDir). half_vectors:
    per light raw H, used when options.half_vector == "given".

    emission = Me; ambient = Ga*Ma + sum(La*Ma); diffuse = sum(Ld*Md*max(N.L, 0));
    specular = sum(Ls*Ms*pow(max(x, 0), shininess*scale)), x = R.V or N.H, zeroed where
    N.L < 0 if options.specular_gate. All terms are rgb (n, 3).
    """
    n_hat = normalize(normal)
    exponent = material.shininess * options.shininess_scale
    mat_amb = material.ambient[:, :3]
    ambient = global_ambient[:, :3] * mat_amb
    diffuse = np.zeros_like(ambient)
    specular = np.zeros_like(ambient)
    diffuse_color = np.zeros_like(ambient)
    specular_color = np.zeros_like(ambient)
    ungated = np.zeros_like(ambient) if options.specular_gate else None
    cosines: list[np.ndarray] = []
    undefined = _zero(normal)
    for i, light in enumerate(lights):  # a loop over lights (few), never over cases
        given = light_dirs[i] if light_dirs is not None else None
        if given is None:
            if surface is None:
                raise ValueError("shade needs surface points or light_dirs for every light")
            given = light_vector(light.position, surface)
        l_raw = given
        l_hat = normalize(l_raw)
        n_dot_l = dot(n_hat, l_hat)
        half = half_vectors[i] if half_vectors is not None else None
        cosine, degenerate = _specular_cosine(n_hat, l_hat, l_raw, view, half, options)
        clamped = np.maximum(cosine, 0.0)
        if ungated is not None:
            ungated = ungated + light.specular[:, :3] * material.specular[:, :3] * glsl_pow(clamped, exponent)[:, None]
        if options.specular_gate:
            clamped = np.where(n_dot_l < 0.0, 0.0, clamped)
        factor = glsl_pow(clamped, exponent)
        if options.specular_gate:
            factor = np.where(n_dot_l < 0.0, 0.0, factor)
        cosines.append(clamped)
        undefined = undefined | degenerate | _zero(l_raw) | ((clamped == 0.0) & (exponent <= 0.0))
        ambient = ambient + light.ambient[:, :3] * mat_amb
        diffuse = diffuse + light.diffuse[:, :3] * material.diffuse[:, :3] * np.maximum(n_dot_l, 0.0)[:, None]
        specular = specular + light.specular[:, :3] * material.specular[:, :3] * factor[:, None]
        diffuse_color = diffuse_color + light.diffuse[:, :3] * material.diffuse[:, :3]
        specular_color = specular_color + light.specular[:, :3] * material.specular[:, :3]
    single = cosines[0] if len(cosines) == 1 else None
    emission = material.emission[:, :3].copy()
    colors = {"emission": emission, "ambient": ambient, "diffuse": diffuse_color, "specular": specular_color}
    return Terms(emission, ambient, diffuse, specular, single, undefined, colors, ungated)
