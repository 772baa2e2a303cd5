"""Rubric YAML -> Rubric: the parts of an assignment, each judged by one or more specs.

Every mistake is a ConfigError naming the rubric's file and line, with a close-match hint, in the
same form as the spec loader's errors. The specs a part names are loaded here too, so a broken
spec stops the run before any student is graded (with the spec's own file:line).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

from shaderlab.errors import ConfigError, ShaderlabError, close_match_hint
from shaderlab.glsl.stages import Stage, parse_stage_name
from shaderlab.spec.lines import LineDict, LineList
from shaderlab.spec.yaml_lines import load_yaml

TOP_KEYS = ("name", "timeout", "memory_limit", "parts")
MIN_MEMORY_LIMIT = 64 << 20  # bytes: below this a part's child cannot even import what it runs
PART_KEYS = ("name", "spec", "specs", "files", "points", "credit", "visibility", "lint", "timeout", "solution")
CREDIT_MODES = ("fraction", "all_or_nothing")
# Gradescope's visibility words; "hidden" here means the student sees the part's name and
# whether it passed, nothing else (see shaderlab.grade.feedback).
VISIBILITIES = ("visible", "hidden", "after_due_date", "after_published")
DEFAULT_TIMEOUT_S = 10.0  # per part: CPU time of its child process (compile, run, compare)
MAX_TIMEOUT_S = 600.0


@dataclass(frozen=True)
class Part:
    name: str
    line: int
    specs: tuple[Path, ...]  # resolved, in rubric order
    files: dict[Stage, str]  # stage -> submitted file name (relative, "/"-separated)
    points: float
    credit: str  # "fraction" | "all_or_nothing"
    visibility: str
    lint: dict[str, float]  # rule code -> points deducted when the code is found (once per code)
    timeout: float
    # stage -> the instructor's shader for a stage the part's specs do not judge (pictures only)
    solution: dict[Stage, Path] = field(default_factory=dict)

    @property
    def hidden(self) -> bool:
        return self.visibility == "hidden"


@dataclass(frozen=True)
class Rubric:
    path: Path
    name: str
    parts: tuple[Part, ...]
    memory_limit: int | None  # bytes per part's child; None: shaderlab.sandbox.job's default

    @property
    def points(self) -> float:
        return sum(part.points for part in self.parts)

    @property
    def expected_files(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(name for part in self.parts for name in part.files.values()))


class _Context:
    def __init__(self, path: Path) -> None:
        self.path = path

    def error(self, message: str, line: int | None, hint: str | None = None) -> ConfigError:
        return ConfigError(message, path=str(self.path), line=line, hint=hint)


def load_rubric(path: Path | str) -> Rubric:
    path = Path(path)
    ctx = _Context(path)
    try:
        raw = load_yaml(path)
    except ShaderlabError as error:  # the YAML layer speaks of specs; a rubric is configuration
        raise ConfigError(error.message, path=error.path, line=error.line, hint=error.hint) from None
    if not isinstance(raw, LineDict):
        raise ctx.error("a rubric must be a YAML mapping with 'parts:'", 1,
                        "see shader_specs/assignment.yaml")
    _check_keys(ctx, raw, TOP_KEYS, "the rubric")
    default_timeout = _positive(ctx, raw, "timeout", DEFAULT_TIMEOUT_S, MAX_TIMEOUT_S)
    parts_raw = raw.get("parts")
    if not isinstance(parts_raw, LineList) or not parts_raw:
        raise ctx.error("'parts' must be a non-empty list of parts", raw.line_of("parts") if "parts" in raw else 1,
                        "- {name: ..., spec: ..., files: {fragment: phong.frag}, points: 10}")
    parts = tuple(_part(ctx, item, parts_raw.line_of(i), default_timeout) for i, item in enumerate(parts_raw))
    _check_unique(ctx, parts)
    memory = raw.get("memory_limit")
    if memory is not None and (not isinstance(memory, int) or isinstance(memory, bool) or memory < MIN_MEMORY_LIMIT):
        raise ctx.error(f"memory_limit must be a whole number of bytes, at least {MIN_MEMORY_LIMIT} (64 MiB)",
                        raw.line_of("memory_limit"), "the default, 2 GiB, fits a million cases; omit it to use it")
    return Rubric(path, str(raw.get("name", path.stem)), parts, memory)


def _check_keys(ctx: _Context, mapping: LineDict, allowed: tuple[str, ...], what: str) -> None:
    for key in mapping:
        if key not in allowed:
            raise ctx.error(f"unknown key '{key}' in {what}", mapping.line_of(key), close_match_hint(key, allowed))


def _positive(ctx: _Context, raw: LineDict, key: str, default: float, largest: float) -> float:
    value = raw.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= largest \
            or not math.isfinite(value):
        raise ctx.error(f"{key} must be a number of seconds in (0, {largest:g}]", raw.line_of(key))
    return float(value)


def _part(ctx: _Context, raw: Any, line: int, default_timeout: float) -> Part:
    if not isinstance(raw, LineDict):
        raise ctx.error("each part must be a mapping (name, spec, files, points, ...)", line)
    _check_keys(ctx, raw, PART_KEYS, "a part")
    name = raw.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ctx.error("a part needs a 'name'", raw.line, "name: Phong fragment shader")
    specs, judged = _specs(ctx, raw)
    files = _files(ctx, raw, judged)
    points = raw.get("points")
    if isinstance(points, bool) or not isinstance(points, (int, float)) or not math.isfinite(points) or points <= 0:
        raise ctx.error(f"part '{name}': points must be a number > 0", raw.line_of("points"), "points: 10")
    return Part(name=name.strip(), line=raw.line, specs=specs, files=files, points=float(points),
                credit=_choice(ctx, raw, "credit", CREDIT_MODES, "fraction"),
                visibility=_choice(ctx, raw, "visibility", VISIBILITIES, "visible"),
                lint=_lint(ctx, raw), timeout=_positive(ctx, raw, "timeout", default_timeout, MAX_TIMEOUT_S),
                solution=_solution(ctx, raw, judged))


def _specs(ctx: _Context, raw: LineDict) -> tuple[tuple[Path, ...], set[Stage]]:
    """The part's spec files, each loaded once (a bad spec is the instructor's to fix before
    anyone is graded), and the stages they judge."""
    from shaderlab.spec import load_spec

    if ("spec" in raw) == ("specs" in raw):
        raise ctx.error("a part names its spec(s) with either 'spec: FILE' or 'specs: [FILE, ...]'",
                        raw.line_of("specs") if "specs" in raw else raw.line)
    key = "spec" if "spec" in raw else "specs"
    value = raw[key]
    names = [value] if key == "spec" else value
    if not isinstance(names, list) or not names or not all(isinstance(n, str) and n for n in names):
        raise ctx.error(f"'{key}' must be {'a spec file' if key == 'spec' else 'a list of spec files'}",
                        raw.line_of(key))
    paths = []
    judged: set[Stage] = set()
    for name in names:
        path = (ctx.path.parent / name).resolve()
        if not path.is_file():
            raise ctx.error(f"spec file not found: {name}", raw.line_of(key), "paths are relative to the rubric")
        judged.update(load_spec(path).shaders)
        paths.append(path)
    return tuple(paths), judged


def _stage(ctx: _Context, key: str, name: Any, line: int) -> Stage:
    """A stage named under ``key`` ("files", "solution")."""
    try:
        return parse_stage_name(name)
    except ShaderlabError:
        raise ctx.error(f"{key}: unknown stage '{name}'", line,
                        close_match_hint(name, [s.value for s in (Stage.VERTEX, Stage.FRAGMENT)])) from None


def _files(ctx: _Context, raw: LineDict, stages: set[Stage]) -> dict[Stage, str]:
    value = raw.get("files")
    line = raw.line_of("files")
    if not isinstance(value, LineDict) or not value:
        raise ctx.error("a part needs 'files': which submitted file plays which stage", line,
                        "files: {fragment: phong.frag}")
    files: dict[Stage, str] = {}
    for stage_name, file_name in value.items():
        stage = _stage(ctx, "files", stage_name, value.line_of(stage_name))
        if stage not in stages:
            raise ctx.error(f"files: the part's spec(s) have no {stage.value} stage", value.line_of(stage_name),
                            "expected one of: " + ", ".join(sorted(s.value for s in stages)))
        files[stage] = _file_name(ctx, file_name, value.line_of(stage_name))
    return files


def _solution(ctx: _Context, raw: LineDict, judged: set[Stage]) -> dict[Stage, Path]:
    """``solution: {vertex: FILE}``: the instructor's shader for the stage the part leaves out, so
    its pictures can pair the student's stage with it (paths relative to the rubric)."""
    value = raw.get("solution")
    if value is None:
        return {}
    line = raw.line_of("solution")
    if not isinstance(value, LineDict) or not value:
        raise ctx.error("'solution' must map a stage to the instructor's shader for it", line,
                        "solution: {vertex: solution.vert}")
    solution: dict[Stage, Path] = {}
    for stage_name, file_name in value.items():
        where = value.line_of(stage_name)
        stage = _stage(ctx, "solution", stage_name, where)
        if stage in judged:
            raise ctx.error(f"solution: the part's spec(s) judge the {stage.value} stage themselves", where,
                            "name the instructor's shader for the other stage")
        if not isinstance(file_name, str) or not file_name.strip():
            raise ctx.error(f"solution: the {stage.value} stage needs a shader file", where)
        path = (ctx.path.parent / file_name.strip()).resolve()
        if not path.is_file():
            raise ctx.error(f"solution: shader file not found: {file_name}", where, "paths are relative to the rubric")
        solution[stage] = path
    return solution


def _file_name(ctx: _Context, name: Any, line: int) -> str:
    """A path inside the submission: relative, no '..', so it cannot name a file elsewhere."""
    if not isinstance(name, str) or not name.strip():
        raise ctx.error("files: each stage needs a file name", line)
    pure = PurePosixPath(name.strip())
    if pure.is_absolute() or ".." in pure.parts or "\\" in name:
        raise ctx.error(f"files: '{name}' must be a path inside the submission folder", line,
                        "use a plain name such as phong.frag")
    return str(pure)


def _choice(ctx: _Context, raw: LineDict, key: str, choices: tuple[str, ...], default: str) -> str:
    value = raw.get(key, default)
    if value not in choices:
        raise ctx.error(f"unknown {key} '{value}'", raw.line_of(key), close_match_hint(str(value), choices))
    return str(value)


def _lint(ctx: _Context, raw: LineDict) -> dict[str, float]:
    value = raw.get("lint", {})
    line = raw.line_of("lint")
    if not isinstance(value, dict):
        raise ctx.error("lint must map rule codes to the points each deducts", line, "lint: {SL101: 2}")
    known = _known_codes()
    deductions: dict[str, float] = {}
    for code, points in value.items():
        where = value.line_of(code) if isinstance(value, LineDict) else line
        if code not in known:
            raise ctx.error(f"lint: unknown rule code '{code}'", where, close_match_hint(code, sorted(known)))
        if isinstance(points, bool) or not isinstance(points, (int, float)) or not points >= 0:
            raise ctx.error(f"lint: {code} must deduct a number of points >= 0", where)
        deductions[code] = float(points)
    return deductions


def _known_codes() -> set[str]:
    from shaderlab.compile import GLSLANG_CODES
    from shaderlab.lint.rules import RULES

    return set(RULES) | set(GLSLANG_CODES)


def _check_unique(ctx: _Context, parts: tuple[Part, ...]) -> None:
    seen: set[str] = set()
    for part in parts:
        if part.name in seen:
            raise ctx.error(f"two parts are named '{part.name}'", part.line, "give each part its own name")
        seen.add(part.name)
