"""The parsed spec's containers, which remember where every key and item came from, so that
errors can name the line; and the reading of a spec file. No YAML here: a spec whose parse is
in the store (shaderlab.spec.document) is rebuilt from it without importing PyYAML."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from shaderlab.errors import SpecError


class LineDict(dict[str, Any]):
    """A mapping from YAML that knows its own line and the line of each key (1-based)."""

    line: int
    key_lines: dict[str, int]

    def line_of(self, key: str) -> int:
        return self.key_lines.get(key, self.line)


class LineList(list[Any]):
    """A sequence from YAML that knows its own line and the line of each item (1-based)."""

    line: int
    item_lines: list[int]

    def line_of(self, index: int) -> int:
        return self.item_lines[index] if index < len(self.item_lines) else self.line


# A spec is small: a YAML alias bomb ("billion laughs") expands to far more values than this,
# and the largest shipped spec is a few kilobytes.
MAX_VALUES = 100_000
MAX_SPEC_BYTES = 1 << 20


def read_spec_bytes(path: Path) -> bytes:
    """The file's bytes; every failure is a SpecError naming the file."""
    try:
        return _read(path)
    except FileNotFoundError:
        raise SpecError("file not found", path=str(path), hint="check the path") from None
    except IsADirectoryError:
        raise SpecError("is a directory, not a spec file", path=str(path)) from None
    except OSError as error:
        raise SpecError(f"cannot read: {error.strerror}", path=str(path)) from None


def spec_text(path: Path, data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise SpecError("not UTF-8 text", path=str(path), hint="save the spec as UTF-8") from None


def _read(path: Path) -> bytes:
    """A regular file of at most MAX_SPEC_BYTES (a FIFO or /dev/zero would block or never end)."""
    import stat

    mode = path.stat().st_mode
    if stat.S_ISDIR(mode):
        raise IsADirectoryError(path)
    if not stat.S_ISREG(mode):
        raise SpecError("not a regular file", path=str(path), hint="give the spec's YAML file")
    with path.open("rb") as handle:
        data = handle.read(MAX_SPEC_BYTES + 1)
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError(f"larger than {MAX_SPEC_BYTES >> 20} MiB: not a spec", path=str(path),
                        hint="a spec is a short YAML file; cases are sampled, not listed by the million")
    return data
