"""``[tool.shaderlab]`` in pyproject.toml, found by walking up from each linted file.

The nearest pyproject.toml that has a ``[tool.shaderlab]`` table wins (one without the table is
passed over, as ruff and black do). Keys::

    select = ["SL", "GL"]            # code prefixes to report (default: every rule on by default;
                                     # SL201 and SL203 are off until named: "SL201" or "SL2")
    ignore = ["SL204"]               # code prefixes not to report
    target-version = "330 core"      # the GLSL the project targets (SL201's hint, SL204)
    include = ["shaders/include"]    # folders for #include (glslang -I), relative to pyproject
    defines = {QUALITY = "2"}        # or ["QUALITY=2", "DEBUG"] (glslang -D)
    [tool.shaderlab.per-file-ignores]
    "legacy/*.frag" = ["SL202"]      # globs relative to the pyproject.toml's folder
    [tool.shaderlab.stages]
    ".vsh" = "vertex"                # extra extensions and their stages
    cache = true                     # lint's cache of findings (shaderlab.lint.cache)
    cache-dir = ".shaderlab_cache"   # where, relative to the pyproject (default: that one)
    [tool.shaderlab.programs]        # the programs to link (default: files with one stem)
    phong = ["shaders/common.vert", "shaders/phong.frag"]   # relative to the pyproject, globs too

A wrong key or value is a ConfigError naming the key, the file and its line.
"""
from __future__ import annotations

import fnmatch
import os
import re
from collections.abc import Iterable, Mapping
from functools import lru_cache
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

from shaderlab.compile.project import (
    glslang_arguments,
    parse_defines,
    parse_include,
    pyprojects_above,
    start_folder,
)
from shaderlab.errors import ConfigError
from shaderlab.glsl.stages import STAGE_NAMES, Stage

KEYS = ("select", "ignore", "per-file-ignores", "stages", "include", "defines", "target-version",
        "programs", "cache", "cache-dir")
_CODE = re.compile(r"^[A-Z]{2}\d{0,3}$")
_VERSION = re.compile(r"^(?:100|110|120|130|300 es|310 es|320 es|"
                      r"(?:140|150|330|400|410|420|430|440|450|460)(?: core| compatibility)?)$")


class Config(NamedTuple):
    """One pyproject.toml's settings (a NamedTuple: lint's start-up path stays free of
    dataclasses, see shaderlab.diagnostics)."""

    path: Path | None = None  # the pyproject.toml, None for the defaults
    select: tuple[str, ...] = ()
    ignore: tuple[str, ...] = ()
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] = ()
    stages: Mapping[str, Stage] = MappingProxyType({})
    include: tuple[Path, ...] = ()
    defines: tuple[str, ...] = ()  # "NAME" or "NAME=VALUE"
    target_version: str | None = None
    # [tool.shaderlab.programs]: (name, (pattern, ...), line), resolved by shaderlab.lint.programs
    programs: tuple[tuple[str, tuple[str, ...], int | None], ...] = ()
    declares_programs: bool = False  # the table is there (even empty): no pairing by stem
    cache: bool = True  # lint's cache of findings (shaderlab.lint.cache)
    cache_dir: Path | None = None  # where it is, instead of the project's .shaderlab_cache

    def enabled(self, code: str, path: str) -> bool:
        if self.select and not any(code.startswith(prefix) for prefix in self.select):
            return False
        if any(code.startswith(prefix) for prefix in self.ignore):
            return False
        if not self.per_file_ignores:
            return True
        relative = self._relative(path)
        return not any(code.startswith(prefix) for pattern, prefixes in self.per_file_ignores
                       if fnmatch.fnmatch(relative, pattern) for prefix in prefixes)

    def _relative(self, path: str) -> str:
        return path if self.path is None else _relative_to(os.path.dirname(self.path), path)

    def names(self, code: str) -> bool:
        """Whether ``select`` names the code or its family (SL201, SL20, SL2), not just the tool
        (SL): what turns on a rule that is off by default."""
        return any(code.startswith(prefix) and len(prefix) > 2 for prefix in self.select)

    def glslang_args(self) -> tuple[str, ...]:
        """``-I`` and ``-D`` arguments for every compile of a file this configuration covers."""
        return glslang_arguments(self.include, self.defines)


DEFAULT = Config()


def config_for(path: Path) -> Config:
    """The configuration that applies to a file (or folder) at ``path``: the nearest
    pyproject.toml with a [tool.shaderlab] table, from its folder up."""
    return _config_in(start_folder(path))


def config_for_file(path: Path) -> Config:
    """config_for a path that is not a folder, without asking the file system which it is."""
    return _config_in(os.path.dirname(os.path.abspath(path)))


@lru_cache(maxsize=256)
def _config_in(folder: str) -> Config:
    for candidate in pyprojects_above(folder):
        loaded = _loaded(candidate)
        if loaded is not None:
            return loaded
    return DEFAULT


@lru_cache(maxsize=256)
def _loaded(pyproject: str) -> Config | None:
    """Each pyproject.toml parsed once, however many folders below it are linted."""
    return load_config(Path(pyproject))


@lru_cache(maxsize=4096)
def _relative_to(root: str, path: str) -> str:
    """``path`` relative to the configuration's folder, for per-file-ignores globs."""
    relative = os.path.relpath(os.path.abspath(path), os.path.abspath(root))
    return path if relative.startswith("..") else Path(relative).as_posix()


def load_config(pyproject: Path) -> Config | None:
    """The file's ``[tool.shaderlab]`` as a Config; None when it has no such table."""
    import tomllib

    text = pyproject.read_text(encoding="utf-8", errors="replace")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        line = re.search(r"line (\d+)", str(error))
        raise ConfigError(f"not valid TOML: {error}", path=str(pyproject),
                          line=int(line.group(1)) if line else None) from None
    table = data.get("tool", {}).get("shaderlab")
    if table is None:
        return None
    return _parse(table, _Where(pyproject, text))


class _Where(NamedTuple):
    path: Path
    text: str

    def error(self, key: str, message: str, hint: str | None = None) -> ConfigError:
        return ConfigError(f"[tool.shaderlab] {key}: {message}", path=str(self.path),
                           line=self.line_of(key), hint=hint)

    def line_of(self, key: str) -> int | None:
        """The line of ``key = ...`` or ``[tool.shaderlab.key]``, for the error message."""
        name = key.split(".")[-1]
        for number, line in enumerate(self.text.splitlines(), start=1):
            stripped = line.strip()
            if stripped.startswith("[") and stripped.strip("[]").strip() == f"tool.shaderlab.{key}":
                return number
            if re.match(rf"^[\"']?{re.escape(name)}[\"']?\s*=", stripped):
                return number
        return None


def _parse(table: Mapping[str, Any], where: _Where) -> Config:
    for key in table:
        if key not in KEYS:
            raise where.error(key, "unknown key", hint="expected one of: " + ", ".join(KEYS))
    return Config(
        path=where.path,
        select=_codes(table.get("select", []), "select", where),
        ignore=_codes(table.get("ignore", []), "ignore", where),
        per_file_ignores=_per_file(table.get("per-file-ignores", {}), where),
        stages=_stages(table.get("stages", {}), where),
        include=_include(table.get("include", []), where),
        defines=_defines(table.get("defines", []), where),
        target_version=_target(table.get("target-version"), where),
        programs=_programs(table.get("programs", {}), where),
        declares_programs="programs" in table,
        cache=_cache(table.get("cache", True), where),
        cache_dir=_cache_dir(table.get("cache-dir"), where),
    )


def cache_settings(folder: str) -> tuple[bool, Path | None]:
    """``cache`` and ``cache-dir`` of the [tool.shaderlab] that applies to ``folder``, read apart
    from the rest of the table: the cache is opened before the table's rule codes are checked
    (with the catalog of codes the cache keeps). A table that does not parse gives the defaults;
    linting the files reports its error."""
    for candidate in pyprojects_above(folder):
        import tomllib

        path = Path(candidate)
        text = path.read_text(encoding="utf-8", errors="replace")
        try:
            table = tomllib.loads(text).get("tool", {}).get("shaderlab")
        except tomllib.TOMLDecodeError:
            return True, None
        if table is not None:
            where = _Where(path, text)
            return _cache(table.get("cache", True), where), _cache_dir(table.get("cache-dir"), where)
    return True, None


def _cache(value: Any, where: _Where) -> bool:
    if not isinstance(value, bool):
        raise where.error("cache", f"expected true or false, got {value!r}")
    return value


def _cache_dir(value: Any, where: _Where) -> Path | None:
    if value is None:
        return None
    if not isinstance(value, str) or not value:
        raise where.error("cache-dir", f"expected a folder, got {value!r}",
                          hint="a path relative to this pyproject.toml's folder")
    folder = where.path.parent / value
    if os.path.realpath(folder) == os.path.realpath(where.path.parent):
        # the cache writes a .gitignore of "*" and a CACHEDIR.TAG into its folder
        raise where.error("cache-dir", "is the project's own folder",
                          hint='give the cache a folder of its own, e.g. ".shaderlab_cache"')
    return folder


def _strings(value: Any, key: str, where: _Where) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise where.error(key, f"expected a list of strings, got {value!r}")
    return tuple(value)


def _codes(value: Any, key: str, where: _Where) -> tuple[str, ...]:
    codes = _strings(value, key, where)
    from shaderlab.lint.codes import known_codes

    known = known_codes()
    for code in codes:
        if not _CODE.match(code) or not any(k.startswith(code) for k in known):
            raise where.error(key, f"unknown rule code '{code}'",
                              hint="`shaderlab rules` lists the codes; prefixes like 'SL4' work too")
    return codes


def _per_file(value: Any, where: _Where) -> tuple[tuple[str, tuple[str, ...]], ...]:
    if not isinstance(value, dict):
        raise where.error("per-file-ignores", "expected a table of glob = [codes]")
    return tuple((pattern, _codes(codes, f"per-file-ignores.{pattern}", where))
                 for pattern, codes in value.items())


def _stages(value: Any, where: _Where) -> dict[str, Stage]:
    if not isinstance(value, dict):
        raise where.error("stages", "expected a table of \".ext\" = \"stage\"")
    stages: dict[str, Stage] = {}
    for extension, name in value.items():
        if not extension.startswith(".") or not isinstance(name, str) or name not in STAGE_NAMES:
            raise where.error("stages", f"bad entry {extension!r} = {name!r}",
                              hint="extensions start with '.', stages are: "
                                   + ", ".join(s.value for s in Stage))
        stages[extension.lower()] = STAGE_NAMES[name]
    return stages


def _programs(value: Any, where: _Where) -> tuple[tuple[str, tuple[str, ...], int | None], ...]:
    if not isinstance(value, dict):
        raise where.error("programs", "expected a table of name = [files]",
                          hint='for example phong = ["shaders/common.vert", "shaders/phong.frag"]')
    programs = []
    for name, files in value.items():
        patterns = _strings(files, f"programs.{name}", where)
        if not patterns:
            raise where.error(f"programs.{name}", "names no file",
                              hint="list the program's shader files (globs work)")
        for pattern in patterns:
            if os.path.isabs(pattern):
                raise where.error(f"programs.{name}", f"'{pattern}' is an absolute path",
                                  hint="write it relative to this pyproject.toml's folder")
        programs.append((name, patterns, where.line_of(f"programs.{name}")))
    return tuple(programs)


def _include(value: Any, where: _Where) -> tuple[Path, ...]:
    try:
        return parse_include(value, where.path.parent)
    except ValueError as error:
        raise where.error("include", str(error)) from None


def _defines(value: Any, where: _Where) -> tuple[str, ...]:
    try:
        return parse_defines(value)
    except ValueError as error:
        raise where.error("defines", str(error)) from None


def _target(value: Any, where: _Where) -> str | None:
    if value is None:
        return None
    text = str(value).strip()
    if not _VERSION.match(text):
        raise where.error("target-version", f"not a GLSL version: {value!r}",
                          hint="for example \"330 core\", \"450\" or \"300 es\"")
    return text


def extensions(configs: Iterable[Config]) -> tuple[str, ...]:
    return tuple(sorted({ext for config in configs for ext in config.stages}))
