"""Every code lint can report, in one catalog: glslang's (``GL...``, shaderlab.compile.messages),
the rules' (shaderlab.lint.rules), SL900, an unused suppression (shaderlab.lint.noqa), and SL901,
a file the rules could not analyse (shaderlab.lint.part).

The catalog feeds configuration checks, SARIF's rules array, ``shaderlab rules`` and the rules
table of docs/rules.md.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

from shaderlab.diagnostics import Severity

UNUSED_SUPPRESSION = "SL900"
NOQA_CODES = {UNUSED_SUPPRESSION: ("unused-suppression", Severity.WARNING,
                                   "a '// shaderlab: noqa' comment that suppresses nothing")}
ANALYSIS_LIMIT = "SL901"
ANALYSIS_CODES = {ANALYSIS_LIMIT: ("analysis-limit", Severity.WARNING,
                                   "code nested too deeply for the rules' analysis: they did not run on the file")}


class RuleInfo(NamedTuple):
    code: str
    name: str
    severity: Severity
    summary: str


# The catalog as the same code built it before, kept by lint's cache (shaderlab.lint.cache): with
# it, checking a configuration's codes and writing a report import no rule.
_PRELOADED: dict[str, RuleInfo] = {}


def preload_catalog(found: Mapping[str, RuleInfo]) -> None:
    _PRELOADED.clear()
    _PRELOADED.update(found)


def catalog() -> dict[str, RuleInfo]:
    """code -> RuleInfo: glslang's codes, then the rules, then SL900."""
    if _PRELOADED:
        return dict(_PRELOADED)
    from shaderlab.compile.messages import GLSLANG_CODES
    from shaderlab.lint.rules import RULES

    found = {code: RuleInfo(code, *entry) for code, entry in GLSLANG_CODES.items()}
    found.update({code: RuleInfo(code, r.name, r.severity, r.summary) for code, r in RULES.items()})
    found.update({code: RuleInfo(code, *entry) for code, entry in {**NOQA_CODES, **ANALYSIS_CODES}.items()})
    return found


def known_codes() -> set[str]:
    return set(catalog())
