"""Which files a lint run checks: the files and folders named, read and given their stages, and
grouped into programs by name.

Files with the same stem in one folder (``phong.vert`` + ``phong.frag``, also ``phong.vert.glsl``
and ``phong_vs.glsl``) form a program; a folder with two files of one stage for a stem
(``a.frag`` and ``a.fs``) gives one program for each. A partner on disk that was not named
(pre-commit passes only the changed files) is found by find_partners. Programs declared in
``[tool.shaderlab.programs]`` are shaderlab.lint.programs. A file that cannot be checked at all (missing, unreadable, binary,
not UTF-8, unknown stage) raises a UsageError: the command reports it as a one-line error and
still checks the other files.
"""
from __future__ import annotations

import itertools
import os
import stat
from collections.abc import Iterable, Mapping, Sequence
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

from shaderlab.errors import ShaderlabError, UsageError
from shaderlab.glsl.source import read_source
from shaderlab.glsl.stages import (
    EXTENSION_STAGE,
    NAME_SUFFIX_STAGE,
    SHADER_EXTENSIONS,
    SHARED_EXTENSIONS,
    Stage,
    detect_stage,
    name_parts,
)

if TYPE_CHECKING:  # the scanner is imported when first needed: clean unpaired files never need it
    from shaderlab.glsl.scan import Declaration, Token

# Pipeline order: the stages glslang links together in one program.
LINKABLE = (Stage.VERTEX, Stage.TESS_CONTROL, Stage.TESS_EVALUATION, Stage.GEOMETRY, Stage.FRAGMENT)
# The stages before rasterization: the last of them in a program writes gl_Position.
PRE_RASTER = LINKABLE[:4]


class ShaderFile:
    """One shader source as read. ``path`` is as the user named it (joined with the folder
    walk) and is used in every message. The tokens and declarations are scanned on first use.
    Compared by identity (programs are grouped by id). A plain class, not a dataclass, on
    lint's start-up path: see shaderlab.diagnostics."""

    def __init__(self, path: Path, stage: Stage, text: str) -> None:
        self.path = path
        self.stage = stage
        self.text = text

    def __repr__(self) -> str:
        return f"ShaderFile({self.path!r}, {self.stage}, {len(self.text)} characters)"

    @cached_property
    def tokens(self) -> list[Token]:
        from shaderlab.glsl.scan import tokenize

        return tokenize(self.text)

    @cached_property
    def declarations(self) -> list[Declaration]:
        from shaderlab.glsl.scan import scan_declarations

        return scan_declarations(self.text)


def find_partners(files: Sequence[ShaderFile]) -> list[ShaderFile]:
    """Files on disk that complete a program some of ``files`` belong to, and were not given."""
    given: dict[tuple[Path, str], set[Stage]] = {}
    for f in files:
        given.setdefault(program_key(f), set()).add(f.stage)
    known = {os.path.abspath(f.path) for f in files}
    listings: dict[Path, set[str]] = {}
    partners: list[ShaderFile] = []
    for (folder, stem), stages in given.items():
        # One directory listing per folder instead of a stat per candidate name: for a
        # pre-commit run over many files this was most of lint's own time.
        listing = listings.get(folder)
        if listing is None:
            listing = listings[folder] = _names_in(folder)
        for stage, name in _partner_names(stem):
            if name.lower() not in listing or stage in stages:
                continue  # is_file() below still decides (and case-insensitive disks agree)
            path = folder / name
            if os.path.abspath(path) in known or not path.is_file():
                continue
            try:
                partners.append(load_shader(path))
            except ShaderlabError:
                continue  # not asked for: its own problems show when it is linted itself
            stages.add(stage)
    return partners


def _names_in(folder: Path) -> set[str]:
    try:
        return {name.lower() for name in os.listdir(folder)}
    except OSError:
        return set()


def _partner_names(stem: str) -> Iterable[tuple[Stage, str]]:
    return [(stage, stem + tail) for stage, tail in _PARTNER_TAILS]


_PARTNER_TAILS = (  # what follows a stem in the name of a partner of each stage
    *((stage, extension) for extension, stage in EXTENSION_STAGE.items() if stage in LINKABLE),
    *((stage, tail) for suffix, stage in NAME_SUFFIX_STAGE.items() if stage in LINKABLE
      for tail in (f".{suffix}.glsl", f"_{suffix}.glsl")),
)


def collect_files(
    paths: Sequence[str], extra_extensions: Sequence[str] = ()
) -> tuple[list[Path], list[ShaderlabError]]:
    """Files named on the command line as they are; folders searched for shader extensions
    (and the configuration's own, ``extra_extensions``)."""
    found: list[Path] = []
    problems: list[ShaderlabError] = []
    for name in paths:
        path = Path(name)
        try:
            mode: int | None = os.stat(name).st_mode  # one call for "is it a folder, is it there"
        except (OSError, ValueError):
            mode = None
        if mode is not None and stat.S_ISDIR(mode):
            inside = _shaders_in(path, tuple(extra_extensions), problems)
            if not inside and not problems:
                problems.append(UsageError(
                    "no shader files in this directory", path=name,
                    hint="shader files end in " + " ".join(SHADER_EXTENSIONS)))
            found.extend(inside)
        elif mode is not None or path.is_symlink():
            # load_shader says what is wrong with it, a broken link included; a C# source handed
            # over by pre-commit is not a shader
            if not name.lower().endswith(SHARED_EXTENSIONS) or _says_glsl(path):
                found.append(path)
        else:
            problems.append(UsageError("no such file or directory", path=name))
    unique = list(dict.fromkeys(found))
    return unique, problems


def _shaders_in(folder: Path, extra_extensions: tuple[str, ...] = (),
                problems: list[ShaderlabError] | None = None) -> list[Path]:
    wanted = SHADER_EXTENSIONS + extra_extensions
    found: list[Path] = []

    def unreadable(error: OSError) -> None:  # os.walk skips a folder it cannot list: say so
        if problems is not None:
            problems.append(UsageError(f"cannot read the directory: {error.strerror}",
                                       path=error.filename or str(folder)))

    for root, dirs, names in os.walk(folder, onerror=unreadable):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))  # .git, .venv, ...
        found.extend(Path(root) / n for n in sorted(names) if n.lower().endswith(wanted)
                     and (not n.lower().endswith(SHARED_EXTENSIONS) or _says_glsl(Path(root) / n)))
    return found


def _says_glsl(path: Path) -> bool:
    """A ``.cs`` file is a compute shader only if it has a ``#version`` line (compute shaders
    need 430 or 310 es, so one without it is never GLSL: a C# source)."""
    try:
        return b"#version" in read_source(path).encode()[:4096]
    except ShaderlabError:
        return True  # load_shader reports why it cannot be read (a FIFO is never opened to wait)


def load_shader(path: Path, stage: Stage | None = None) -> ShaderFile:
    text = read_source(path)
    return ShaderFile(path, detect_stage(path, text, stage), text)


def program_key(file: ShaderFile) -> tuple[Path, str]:
    """phong.vert, phong.frag, phong.vert.glsl and phong_vs.glsl all belong to program
    (folder, "phong")."""
    return program_key_of(file.path)


def program_key_of(path: Path) -> tuple[Path, str]:
    return path.parent, name_parts(path.name)[0]


def group_programs(files: Sequence[ShaderFile]) -> tuple[list[ShaderFile], list[list[ShaderFile]]]:
    """(files compiled on their own, programs to link) by stem: a program needs 2+ distinct
    stages; a stem with two files of one stage gives a program with each (expand_program)."""
    groups: dict[tuple[Path, str], list[ShaderFile]] = {}
    for file in files:
        if file.stage in LINKABLE:
            groups.setdefault(program_key(file), []).append(file)
    programs = [program for group in groups.values() for program in expand_program(group)]
    return unlinked(files, programs), programs


def expand_program(files: Sequence[ShaderFile]) -> list[list[ShaderFile]]:
    """The programs one set of files makes, each in pipeline order: one with each file of a
    stage that has several (``quad.vert`` with every ``post/*.frag``); none below two stages."""
    by_stage: dict[Stage, list[ShaderFile]] = {}
    for file in files:
        if file.stage in LINKABLE and file not in by_stage.get(file.stage, ()):
            by_stage.setdefault(file.stage, []).append(file)
    if len(by_stage) < 2:
        return []
    ordered = [by_stage[stage] for stage in LINKABLE if stage in by_stage]
    return [list(choice) for choice in itertools.product(*ordered)]


def unlinked(files: Sequence[ShaderFile], programs: Sequence[Sequence[ShaderFile]]) -> list[ShaderFile]:
    linked = {id(f) for program in programs for f in program}
    return [f for f in files if id(f) not in linked]


def neighbours(program: Mapping[Stage, ShaderFile], stage: Stage,
               ) -> tuple[ShaderFile | None, ShaderFile | None]:
    """(the stage before ``stage`` in ``program``, the stage after), absent stages skipped."""
    if stage not in LINKABLE:
        return None, None
    at = LINKABLE.index(stage)
    before = next((program[s] for s in reversed(LINKABLE[:at]) if s in program), None)
    after = next((program[s] for s in LINKABLE[at + 1:] if s in program), None)
    return before, after
