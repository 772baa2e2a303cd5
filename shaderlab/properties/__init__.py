"""Property-based checks of shaders: a search of a spec's input space for a failing case.

A spec's ``properties:`` section (see shaderlab.spec.properties) lists properties from
shaderlab.properties.checks.PROPERTIES; shaderlab.properties.runner runs them in the checker's
isolated child: each property's examples are drawn (generate) and judged in one GPU call (bulk),
and Hypothesis shrinks a failure to one case printed as YAML (shrink). Only the catalog is
imported here, so loading a spec does not import Hypothesis, and a run that passes never does.
"""
from __future__ import annotations

from shaderlab.spec.property_catalog import CATALOG, ROLES

__all__ = ["CATALOG", "ROLES"]
