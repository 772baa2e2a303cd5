"""lint's forked shares (one child per core, shaderlab.lint.shares): the same findings, in the same
order, as one process linting everything; a share whose child dies is linted again file by file."""
from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import pytest

from shaderlab.compile import Compiler, find_compiler
from shaderlab.compile import libglslang as glslang_lib
from shaderlab.compile.inprocess import symbol_table_versions
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage
from shaderlab.lint import shares as lint_shares
from shaderlab.lint.api import lint_files
from shaderlab.lint.files import ShaderFile, group_programs, load_shader
from shaderlab.lint.rules import RULES
from shaderlab.sandbox import fork as sandbox_fork

ROOT = Path(__file__).parent.parent
# Every shader the rules are measured on: real findings of every kind, linked pairs and singles.
FOLDERS = [ROOT / "shaders", ROOT / "tests" / "student_shaders", ROOT / "tests" / "rule_cases"]


def corpus() -> list[ShaderFile]:
    paths = sorted(p for folder in FOLDERS for p in folder.rglob("*")
                   if p.suffix in (".vert", ".frag") and "SL8" not in str(p))
    return [load_shader(p) for p in paths]


def run(files: list[ShaderFile], compiler: Compiler | None = None) -> list[Diagnostic]:
    return lint_files(files, compiler or find_compiler(), RULES)


@pytest.fixture
def two_cores(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(glslang_lib, "worker_count", lambda: 2)


def test_shares_keep_programs_whole_and_order(two_cores: None) -> None:
    files = corpus()
    singles, programs = group_programs(files)
    parts = lint_shares.shares(singles, programs, find_compiler(), driver=False)
    assert len(parts) == 2
    assert [f for s, _ in parts for f in s] == singles
    assert [p for _, ps in parts for p in ps] == programs
    sizes = [len(s) + sum(len(p) for p in ps) for s, ps in parts]
    assert abs(sizes[0] - sizes[1]) <= 2  # a program is at most two files here


@pytest.mark.parametrize("backend", ["in-process", "process"])
def test_forked_shares_find_what_one_process_finds(
    two_cores: None, monkeypatch: pytest.MonkeyPatch, backend: str
) -> None:
    # The process backend shares the files too: each child runs its own glslangValidator
    # processes for its share, then parses its ASTs and runs the rules.
    files = corpus()
    compiler = find_compiler()
    if backend == "process":
        compiler = compiler._replace(library=None)
    started: list[object] = []
    real = sandbox_fork.start
    monkeypatch.setattr(sandbox_fork, "start", lambda w, lim, **k: started.append(w) or real(w, lim, **k))
    forked = run(files, compiler)
    assert len(started) == 2  # two shares; each compiles in its own child, isolated already
    monkeypatch.setattr(lint_shares, "MIN_FILES_PER_SHARE", len(files) + 1)  # one share
    alone = run(files, compiler)
    assert len(alone) > 50 and {d.source for d in alone} == {"glslang", "shaderlab"}
    assert forked == alone


def test_a_share_whose_child_dies_is_linted_again_file_by_file(
    two_cores: None, monkeypatch: pytest.MonkeyPatch
) -> None:
    files = corpus()
    expected = run(files)
    real = glslang_lib.isolated_each
    calls: list[int] = []

    parent = os.getpid()

    def first_share_dies(computes: list[Callable[[], object]]) -> list[object]:
        if os.getpid() != parent:  # a share's child compiles in itself
            return real(computes)
        calls.append(len(computes))
        return [None, *real(computes[1:])] if len(calls) == 1 else real(computes)

    monkeypatch.setattr(glslang_lib, "isolated_each", first_share_dies)
    assert run(files) == expected
    first_share = lint_shares.shares(*group_programs(files), find_compiler(), driver=False)[0]
    units = len(first_share[0]) + len(lint_shares._clusters(first_share[1]))
    assert calls[0] == 2 and sum(calls[1:]) == units  # each unit of the dead share in a child


def test_a_file_whose_own_child_dies_gets_one_finding(monkeypatch: pytest.MonkeyPatch) -> None:
    files = [load_shader(ROOT / "shaders" / name) for name in ("flat.frag", "gouraud.frag")]
    real = glslang_lib.isolated_each
    parent = os.getpid()

    def flat_dies(computes: list[Callable[[], object]]) -> list[object]:
        if os.getpid() != parent:  # a share's child compiles in itself
            return real(computes)
        return [None, *real(computes[1:])]  # the share's child, then flat.frag's own child

    expected = [d for d in run(files) if d.path.endswith("gouraud.frag")]
    monkeypatch.setattr(glslang_lib, "isolated_each", flat_dies)
    found = run(files)
    assert found[0] == Diagnostic(
        str(ROOT / "shaders" / "flat.frag"), None, None, "GL009", Severity.ERROR,
        "glslang exceeded its CPU-time or memory limit on this file (or crashed); look for macros "
        "that expand without bound or a huge generated shader", "glslang")
    assert found[1:] == expected


def test_few_files_are_not_split(two_cores: None) -> None:
    files = corpus()[: 2 * lint_shares.MIN_FILES_PER_SHARE - 1]
    singles, programs = group_programs(files)
    assert len(lint_shares.shares(singles, programs, find_compiler(), driver=False)) == 1
    assert len(lint_shares.shares(*group_programs(corpus()), find_compiler(), driver=True)) == 1
    assert all(f.stage in (Stage.VERTEX, Stage.FRAGMENT) for f in files)


def test_symbol_tables_prepared_before_forking_are_the_declared_known_versions() -> None:
    sources = [b"#version 330 core\nvoid main() {}", b"  #  version 150\n", b"void main() {}",
               b"// a comment\n#version 300 es\nprecision mediump float;", b"#version 999\n",
               b"#version 460 compatibility\n"]
    # a file without #version is GLSL 1.10 unless it speaks ES (shaderlab.compile.options)
    assert symbol_table_versions(sources) == {(330, "core"), (150, "core"), (110, ""),
                                              (300, "es"), (460, "compatibility")}
    assert symbol_table_versions([b"precision mediump float;\nvoid main() {}"]) == {(100, "")}


def test_an_error_every_file_raises_in_its_child_is_raised_as_it_was(tmp_path: Path) -> None:
    from shaderlab.errors import ToolError

    files = [load_shader(ROOT / "shaders" / name) for name in ("flat.frag", "gouraud.frag")]
    missing = find_compiler()._replace(library=None, path=str(tmp_path / "glslangValidator"))
    with pytest.raises(ToolError) as raised:
        run(files, missing)
    # glslang cannot run at all: no file's finding, the one error of the run (as in one process)
    assert str(raised.value).startswith("glslangValidator failed (exit code 127): ")
