"""Findings as values: every problem shaderlab reports is a Diagnostic.

The records on lint's start-up path are NamedTuples, not dataclasses: ``dataclasses`` imports
``inspect`` (about 11 ms, a tenth of linting 200 files), and a pre-commit hook pays each start.
"""
from __future__ import annotations

import enum
from typing import NamedTuple


class Severity(enum.Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


class Diagnostic(NamedTuple):
    """One finding. ``line`` and ``column`` are 1-based; None where the tool gives no location.
    Immutable; ``diagnostic._replace(column=4)`` makes a changed copy."""

    path: str
    line: int | None
    column: int | None
    code: str
    severity: Severity
    message: str
    source: str = "shaderlab"  # "glslang", "shaderlab", "driver"

    def sort_key(self) -> tuple[str, int, int, str]:
        return (self.path, self.line or 0, self.column or 0, self.code)


# The checker's notes on a spec's values against the shader's interface: a uniform the shader
# uses that nothing sets (SPEC002), a value the reference reads that the shader does not declare
# (SPEC004). They name the cause of a wrong output (a renamed or missing uniform) that no lighting
# term explains, so every report of a failing case shows them.
INTERFACE_NOTES = ("SPEC002", "SPEC004")
