"""Specs: YAML files that pair a shader with uniforms, inputs and expectations.

The names below load with their module on first use: the GPU side, which receives a spec's
values (shaderlab.spec.model, .cases) but never reads YAML, does not import the loader.
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from shaderlab.spec.loader import load_spec
    from shaderlab.spec.model import (
        MATRIX_CONVENTION,
        Case,
        ModelUse,
        Spec,
        Tolerance,
        Value,
    )

_WHERE = {"load_spec": "loader", "MATRIX_CONVENTION": "model", "Case": "model", "ModelUse": "model",
          "Spec": "model", "Tolerance": "model", "Value": "model"}

__all__ = ["MATRIX_CONVENTION", "Case", "ModelUse", "Spec", "Tolerance", "Value", "load_spec"]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'shaderlab.spec' has no attribute '{name}'")
    value = getattr(importlib.import_module(f"shaderlab.spec.{module}"), name)
    globals()[name] = value
    return value
