"""Input domains a spec draws sampled cases from (``--samples N --seed S``).

Each sampler returns an array of shape (n, *shape) in float64. Directions are uniform on the sphere
(normalized Gaussians), so no direction is favoured.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

Array = np.ndarray


@dataclass(frozen=True)
class Domain:
    """A named domain with its parameters; ``around`` names another value for hemispheres."""

    kind: str
    params: Mapping[str, Any]
    depends_on: tuple[str, ...] = ()

    def sample(self, rng: np.random.Generator, count: int, lookup: Callable[[str], Array]) -> Array:
        return SAMPLERS[self.kind](rng, count, self.params, lookup)


def _directions(rng: np.random.Generator, count: int, dim: int) -> Array:
    v = rng.standard_normal((count, dim))
    norms = np.linalg.norm(v, axis=1, keepdims=True)
    # A zero Gaussian draw has probability 0, but never divide by it.
    return np.where(norms > 1e-12, v / np.maximum(norms, 1e-12), np.eye(dim)[:1])


def _uniform(rng: np.random.Generator, count: int, low: Array | np.floating[Any],
             high: Array | np.floating[Any]) -> Array:
    result: Array = low + (high - low) * rng.random((count, *np.shape(low)))
    return result


def _unit_vector(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    return _directions(rng, count, int(p.get("dim", 3)))


def _vector(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    low, high = p["length"]
    lengths = _uniform(rng, count, np.float64(low), np.float64(high)).reshape(-1, 1)
    result: Array = _directions(rng, count, int(p.get("dim", 3))) * lengths
    return result


def _box(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    return _uniform(rng, count, np.asarray(p["min"], float), np.asarray(p["max"], float))


def _range(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    low, high = p["range"]
    return _uniform(rng, count, np.float64(low), np.float64(high)).reshape(count)


def _choice(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    options = np.asarray(p["choice"], float)
    return options[rng.integers(0, len(options), count)]


def _hemisphere(rng: np.random.Generator, count: int, p: Mapping[str, Any],
                lookup: Callable[[str], Array]) -> Array:
    around = p["around"]
    axis = lookup(around) if isinstance(around, str) else np.asarray(around, float).reshape(1, -1)
    axis = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    v = _directions(rng, count, axis.shape[1])
    flip = np.sum(v * axis, axis=1, keepdims=True) < 0
    v = np.where(flip, -v, v)
    low, high = p.get("length", (1.0, 1.0))
    result: Array = v * _uniform(rng, count, np.float64(low), np.float64(high)).reshape(-1, 1)
    return result


def _in_front(rng: np.random.Generator, count: int, p: Mapping[str, Any], _: Any) -> Array:
    """Eye-space points the camera sees: z < 0 inside a cone of half-angle fov/2 around -z."""
    near, far = p.get("distance", (1.0, 10.0))
    half = np.radians(float(p.get("fov", 60.0))) / 2
    cos_max = np.cos(half)
    cos_theta = cos_max + (1 - cos_max) * rng.random(count)
    sin_theta = np.sqrt(1 - cos_theta**2)
    phi = 2 * np.pi * rng.random(count)
    distance = _uniform(rng, count, np.float64(near), np.float64(far))
    d = np.stack([sin_theta * np.cos(phi), sin_theta * np.sin(phi), -cos_theta], axis=1)
    result: Array = d * distance.reshape(-1, 1)
    return result


SAMPLERS: dict[str, Callable[[np.random.Generator, int, Mapping[str, Any], Callable[[str], Array]], Array]] = {
    "unit_vector": _unit_vector,
    "vector": _vector,
    "box": _box,
    "range": _range,
    "choice": _choice,
    "hemisphere": _hemisphere,
    "in_front_of_camera": _in_front,
}

# What each domain accepts: required and optional parameter names (the schema for error messages).
DOMAIN_PARAMS: dict[str, tuple[frozenset[str], frozenset[str]]] = {
    "unit_vector": (frozenset(), frozenset({"dim"})),
    "vector": (frozenset({"length"}), frozenset({"dim"})),
    "box": (frozenset({"min", "max"}), frozenset()),
    "range": (frozenset({"range"}), frozenset()),
    "choice": (frozenset({"choice"}), frozenset()),
    "hemisphere": (frozenset({"around"}), frozenset({"length"})),
    "in_front_of_camera": (frozenset(), frozenset({"distance", "fov"})),
}
