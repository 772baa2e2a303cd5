"""The registry of reference models by name (the spec schema lists its keys).

Each model loads with its module on first use: checking a Phong spec imports the seed models and
the lighting equation, not the classic, textured and world-space ones. The names are known
without importing any (the schema's list of keys, the close-match hint).
"""
from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping

from shaderlab.reference.contract import (
    ModelOptionError,
    ModelResult,
    Option,
    Output,
    Quantity,
    ReferenceModel,
    validate_options,
)

# name -> (module of shaderlab.reference, its constant); the order is the schema's.
_WHERE: dict[str, tuple[str, str]] = {
    "gouraud": ("seed_models", "GOURAUD"),
    "phong": ("seed_models", "PHONG"),
    "blinn_phong": ("seed_models", "BLINN_PHONG"),
    "phong_vertex": ("seed_models", "PHONG_VERTEX"),
    "blinn_phong_vertex": ("seed_models", "BLINN_PHONG_VERTEX"),
    "textured_phong_vertex": ("seed_models", "TEXTURED_PHONG_VERTEX"),
    "passthrough": ("seed_models", "PASSTHROUGH"),
    "classic_gouraud": ("classic_models", "CLASSIC_GOURAUD"),
    "classic_phong": ("classic_models", "CLASSIC_PHONG"),
    "classic_phong_vertex": ("classic_models", "CLASSIC_PHONG_VERTEX"),
    "height_field": ("classic_models", "HEIGHT_FIELD"),
    "mesh_lit": ("classic_models", "MESH_LIT"),
    "textured": ("textured", "TEXTURED"),
    "flat": ("seed_models", "FLAT"),
    "world_vertex": ("world_models", "WORLD_VERTEX"),
    "world_lighting": ("world_models", "WORLD_LIGHTING"),
}


class Registry(Mapping[str, ReferenceModel]):
    """The models by name, each imported from its module when first asked for."""

    def __init__(self, where: Mapping[str, tuple[str, str]]) -> None:
        self._where = dict(where)
        self._loaded: dict[str, ReferenceModel] = {}

    def __getitem__(self, name: str) -> ReferenceModel:
        found = self._loaded.get(name)
        if found is None:
            module, constant = self._where[name]  # KeyError for an unknown name, as a dict
            found = getattr(importlib.import_module(f"shaderlab.reference.{module}"), constant)
            assert isinstance(found, ReferenceModel) and found.name == name, (module, constant)
            self._loaded[name] = found
        return found

    def __iter__(self) -> Iterator[str]:
        return iter(self._where)

    def __len__(self) -> int:
        return len(self._where)

    def __contains__(self, name: object) -> bool:
        return name in self._where


MODELS: Mapping[str, ReferenceModel] = Registry(_WHERE)

__all__ = [
    "MODELS", "ModelOptionError", "ModelResult", "Option", "Output", "Quantity",
    "ReferenceModel", "Registry", "validate_options",
]
