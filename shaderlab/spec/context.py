"""What every part of the spec loader shares: the spec being read, and its small readers."""
from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

from shaderlab.errors import SpecError, close_match_hint
from shaderlab.spec.lines import LineDict


class SpecContext:
    """The spec being loaded: its path and how to raise an error at a line."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def error(self, message: str, line: int | None, hint: str | None = None) -> SpecError:
        return SpecError(message, path=str(self.path), line=line, hint=hint)


def check_keys(ctx: SpecContext, mapping: LineDict, allowed: Iterable[str], what: str) -> None:
    allowed = tuple(allowed)
    for key in mapping:
        if key not in allowed:
            raise ctx.error(f"unknown key '{key}' in {what}", mapping.line_of(key),
                            close_match_hint(key, allowed))


def mapping_section(ctx: SpecContext, raw: LineDict, key: str) -> LineDict:
    value = raw.get(key)
    if value is None:
        empty = LineDict()
        empty.line, empty.key_lines = raw.line_of(key), {}
        return empty
    if not isinstance(value, LineDict):
        raise ctx.error(f"'{key}' must be a mapping of names to values", raw.line_of(key))
    return value


def plain_mapping(ctx: SpecContext, parent: LineDict, key: str) -> dict[str, Any]:
    value = parent.get(key)
    if value is None:
        return {}
    if not isinstance(value, LineDict):
        raise ctx.error(f"'{key}' must be a mapping", parent.line_of(key))
    return dict(value)


def whole_number(ctx: SpecContext, raw: LineDict, key: str, default: int, minimum: int) -> int:
    value = raw.get(key, default)
    if not isinstance(value, int) or isinstance(value, bool) or value < minimum:
        raise ctx.error(f"'{key}' must be a whole number >= {minimum}", raw.line_of(key))
    return value


def string_list(ctx: SpecContext, raw: LineDict, key: str) -> list[str]:
    value = raw.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ctx.error(f"'{key}' must be a list of names", raw.line_of(key), f"{key}: [gl_Position]")
    return list(value)
