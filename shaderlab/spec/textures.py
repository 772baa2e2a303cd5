"""Small textures a spec can define: a solid color, a checkerboard, or explicit pixels (row 0 = t 0)."""
from __future__ import annotations

from typing import Any

import numpy as np


def _color(value: Any) -> np.ndarray:
    if isinstance(value, bool) or (isinstance(value, list) and any(isinstance(v, bool) for v in value)):
        raise ValueError("true/false where a number is expected in a color")
    color = np.asarray(value, dtype=np.float32)
    if color.shape == (3,):
        color = np.append(color, np.float32(1.0))
    if color.shape != (4,):
        raise ValueError("a color has 3 or 4 numbers")
    return color


def parse_texture(value: Any) -> np.ndarray:
    """An (H, W, 4) float32 image; the first row is the bottom (t = 0), as GL stores it."""
    if not isinstance(value, dict) or len(value) != 1:
        raise ValueError("a texture is a mapping with one key: color, checker or pixels")
    kind, params = next(iter(value.items()))
    if kind == "color":
        return _color(params).reshape(1, 1, 4)
    if kind == "checker":
        width, height = (int(v) for v in params.get("size", (2, 2)))
        colors = [_color(c) for c in params.get("colors", ([0, 0, 0, 1], [1, 1, 1, 1]))]
        if len(colors) != 2 or width < 1 or height < 1:
            raise ValueError("a checker needs a size [w, h] and two colors")
        y, x = np.mgrid[0:height, 0:width]
        return np.where(((x + y) % 2 == 0)[..., None], colors[0], colors[1]).astype(np.float32)
    if kind == "pixels":
        image = np.asarray([[_color(c) for c in row] for row in params], dtype=np.float32)
        if image.ndim != 3:
            raise ValueError("pixels must be rows of equal length")
        return image
    raise ValueError(f"unknown texture kind '{kind}'")
