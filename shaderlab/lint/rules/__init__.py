"""shaderlab's own lint rules, one module per family; each registers its rules explicitly.

=============  ==========================================================
codes          family
=============  ==========================================================
SL101-SL105    cross-stage and interface (SL101/SL102: shaderlab.lint.interface)
SL201-SL204    portability
SL301-SL305    dead interface
SL306          completeness (a stage file without main)
SL401-SL405    lighting (data flow: shaderlab.lint.rules.flow)
SL511          fragment outputs (GLSL errors glslang 13.1.1 misses)
SL512-SL515    GLSL 1.10/1.20 errors glslang 13.1.1 misses (centroid, const initializers,
               #extension after code (also 1.30-1.50), ?: over arrays)
SL611-SL612    interface array sizes GLSL 1.50 fixes at compile time
SL613          deprecated storage on an interface block member
SL614          gl_FragColor or gl_FragData with a declared fragment output (GLSL 1.30-1.50)
SL615          a uniform block array indexed by a non-constant expression (GLSL 1.50)
SL801-SL803    the GL driver as a second compiler (``lint --driver``)
SL900          unused suppression (shaderlab.lint.noqa)
=============  ==========================================================
"""
from __future__ import annotations

from collections.abc import Iterable

from shaderlab.lint.rules import (
    block_indexing,
    block_members,
    completeness,
    cross_stage,
    dead_interface,
    driver,
    fragment_outputs,
    interface_arrays,
    late_extension,
    lighting,
    old_versions,
    portability,
    user_outputs,
)
from shaderlab.lint.rules.base import INTERFACE_RULES, Rule


def _registry(rules: Iterable[Rule]) -> dict[str, Rule]:
    """Rules by code; codes and names are unique because SARIF and configurations key on them."""
    registry: dict[str, Rule] = {}
    for rule in rules:
        if rule.code in registry or any(other.name == rule.name for other in registry.values()):
            raise ValueError(f"rule {rule.code} ({rule.name}) is registered twice")
        registry[rule.code] = rule
    return registry


# In the order the families were always run in (the findings' order within a line follows it).
RULES: dict[str, Rule] = _registry([
    *INTERFACE_RULES, *dead_interface.RULES, *cross_stage.RULES, *driver.RULES, *lighting.RULES,
    *portability.RULES, *completeness.RULES, *fragment_outputs.RULES, *interface_arrays.RULES,
    *block_members.RULES, *old_versions.RULES, *late_extension.RULES, *user_outputs.RULES,
    *block_indexing.RULES,
])

__all__ = ["RULES", "Rule"]
