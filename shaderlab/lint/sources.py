"""What a lint run's output depends on, on disk: every file it read, every folder whose listing it
used, the paths whose existence alone counted, and the files that identify shaderlab's code and
glslang. shaderlab.commands.lint_record keeps a run's report with these and replays it while they
are as they were.

Each kind of input a run reads is named here, next to the code that reads it:

- the files linted and their partners (shaderlab.lint.files, shaderlab.lint.programs): their text;
  the folders they are in (find_partners lists them: a partner appearing or going away);
- the folders named, walked as collect_files walks them (a file added or removed), and the text of
  the ``.cs`` files found there (collect_files reads them to tell a compute shader from C#);
- every ``pyproject.toml`` from each file's folder, each path's and the common folder up to the
  root, present or not (shaderlab.lint.config and the cache's own settings);
- a ``[tool.shaderlab.programs]`` table's globs: the folders they search and the files they match;
- the files every ``#include`` may name (shaderlab.lint.cache's keys list them, present or not);
- ``.git`` from the working folder up (a SARIF report's paths are relative to the repository);
- shaderlab's package files and folders and glslang's binary and libraries (by their times and
  sizes: what code_identity and glslang_identity hash), and where find_compiler would look first.
"""
from __future__ import annotations

import glob
import os
import sys
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, NamedTuple

from shaderlab.compile.cache import common_folder, glslang_files, package_tree
from shaderlab.compile.discovery import BINARY, WHEEL_PREFIX
from shaderlab.glsl.stages import SHARED_EXTENSIONS

if TYPE_CHECKING:
    from shaderlab.compile import Compiler
    from shaderlab.lint.config import Config
    from shaderlab.lint.files import ShaderFile

MAX_FOLDERS = 4096  # folders a run's globs may list; past that its report is not kept


class Sources(NamedTuple):
    """Absolute paths, each list without repeats."""

    files: list[str]  # their content (or their absence) counts
    folders: list[str]  # the names in them count
    exists: list[str]  # whether they exist counts
    code: list[str]  # their times and sizes identify the code that ran


def run_sources(paths: Sequence[str], files: Iterable[ShaderFile], configs: Iterable[Config],
                included: Iterable[str], compiler: Compiler) -> Sources | None:
    """What a run over ``paths`` that read ``files`` (the files asked for and their partners),
    with ``configs`` and the ``included`` candidates, depends on; None when that cannot be told
    (a glob that lists too many folders)."""
    contents: dict[str, None] = {}
    folders: dict[str, None] = {}
    starts: dict[str, None] = {common_folder(paths): None}
    for name in paths:
        absolute = os.path.abspath(name)
        if os.path.isdir(absolute):
            starts[absolute] = None
            _walked(absolute, contents, folders)
        else:
            starts[os.path.dirname(absolute)] = None
            contents[absolute] = None
    for file in files:
        absolute = os.path.abspath(file.path)
        contents[absolute] = None
        folders[os.path.dirname(absolute)] = None
        starts[os.path.dirname(absolute)] = None
    for start in starts:
        contents.update((os.path.join(folder, "pyproject.toml"), None) for folder in _upwards(start))
    for config in configs:
        if config.declares_programs and config.path is not None and \
                not _globbed(config, contents, folders):
            return None
    contents.update((name, None) for name in included)
    exists = [os.path.join(folder, ".git") for folder in _upwards(os.getcwd())]
    package_folders, package_files = package_tree()
    code = [*package_folders, *package_files, *glslang_files(compiler)]
    exists += [os.path.join(folder or ".", BINARY)
               for folder in os.environ.get("PATH", os.defpath).split(os.pathsep)]
    exists += [os.path.join(entry, WHEEL_PREFIX, "bin", BINARY) for entry in sys.path]
    return Sources(list(contents), list(folders), list(dict.fromkeys(exists)), code)


def _upwards(folder: str) -> list[str]:
    found = [folder]
    while os.path.dirname(found[-1]) != found[-1]:
        found.append(os.path.dirname(found[-1]))
    return found


def _walked(folder: str, contents: dict[str, None], folders: dict[str, None]) -> None:
    """The folders collect_files walks under ``folder`` and the ``.cs`` files it reads there."""
    for root, dirs, names in os.walk(folder):
        folders[os.path.abspath(root)] = None
        dirs[:] = [d for d in dirs if not d.startswith(".")]
        contents.update((os.path.abspath(os.path.join(root, n)), None) for n in names
                        if n.lower().endswith(SHARED_EXTENSIONS))


def _globbed(config: Config, contents: dict[str, None], folders: dict[str, None]) -> bool:
    """The folders a [tool.shaderlab.programs] table's globs search and the files they match;
    False when they would list more than MAX_FOLDERS folders."""
    assert config.path is not None
    root = os.path.dirname(os.path.abspath(config.path))
    for _, patterns, _ in config.programs:
        for pattern in patterns:
            whole = os.path.join(root, pattern)
            contents.update((os.path.abspath(m), None) for m in glob.glob(whole, recursive=True))
            parts = whole.split(os.sep)
            magic = next((i for i, part in enumerate(parts) if glob.has_magic(part)), None)
            if magic is None:
                folders[os.path.dirname(whole)] = None
                continue
            base = os.sep.join(parts[:magic]) or os.sep
            if magic == len(parts) - 1:
                folders[os.path.abspath(base)] = None
                continue
            for found in os.walk(base):  # a folder part with a wildcard: every folder below
                folders[os.path.abspath(found[0])] = None
                if len(folders) > MAX_FOLDERS:
                    return False
    return True
