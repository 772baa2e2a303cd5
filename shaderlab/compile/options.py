"""Per-file glslang options (``-I`` folders and ``-D`` defines from [tool.shaderlab]) and which
files need them.

glslangValidator 13.1.1 takes ``-D`` only with ``-l`` ("-D, -U and -P options require -l"), and
resolves ``#include`` only on that path (ShCompile, the path without ``-l`` and the one the
in-process backend calls, has no includer). A file with options or an ``#include`` is therefore
compiled by the process backend as a program of its own (``-l``), with its options.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

Options = Mapping[Path, Sequence[str]]  # each file's extra glslang arguments

_INCLUDE = re.compile(rb"^[ \t]*#[ \t]*include\b", re.MULTILINE)


def has_include(path: Path) -> bool:
    try:
        return source_has_include(path.read_bytes())
    except OSError:
        return False  # glslang reports the unreadable file


def source_has_include(source: bytes) -> bool:
    return _INCLUDE.search(source) is not None


def group_options(paths: Iterable[Path], options: Options | None) -> tuple[str, ...]:
    """The arguments a compile of ``paths`` together takes: each file's options in order, once,
    and the folder of each file with an ``#include`` (a file compiled under an alias with
    glslang's extension still finds its neighbours)."""
    found: dict[str, None] = {}
    for path in paths:
        for argument in (options or {}).get(path, ()):
            found.setdefault(argument, None)
        if has_include(path):
            found.setdefault(f"-I{path.resolve().parent}", None)
    return tuple(found)


def needs_options(paths: Iterable[Path], options: Options | None) -> bool:
    return bool(group_options(paths, options))
