"""A lint run's record: a warm run replays the cold run's bytes and exit status without linting,
and every input that changes (a file, a partner, the configuration, an include, a folder's files,
the record itself) makes the next run a full one with the full run's output."""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from lint_project import (
    BROKEN,
    COMMON,
    FORMATS,
    FRAGMENT,
    INCLUDING,
    VERTEX,
    write_project,
)
from lint_project import fresh_lint as lint

import shaderlab.commands.lint as lint_command
from shaderlab.cli import main
from shaderlab.commands import lint_record
from shaderlab.compile import cache as compile_cache


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A project with the cache on, linted from its folder; file times are trusted at once
    (RACY_SECONDS is 0: every edit below lands well after the run that recorded)."""
    root = tmp_path / "project"
    write_project(root)
    monkeypatch.delenv("SHADERLAB_NO_CACHE", raising=False)
    monkeypatch.delenv("SHADERLAB_CACHE_DIR", raising=False)
    monkeypatch.setattr(lint_record, "RACY_SECONDS", 0.0)
    monkeypatch.chdir(root)
    yield root


@pytest.fixture
def full(monkeypatch: pytest.MonkeyPatch) -> list[list[str]]:
    """The paths of each run that ran in full (was not replayed)."""
    runs: list[list[str]] = []
    real = lint_command.run

    def spy(args: argparse.Namespace) -> int:
        runs.append(list(args.paths))
        return real(args)

    monkeypatch.setattr(lint_command, "run", spy)
    return runs


def uncached(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    return lint(capsys, "--no-cache", *args)


def test_a_recorded_run_replays_the_full_runs_bytes_in_every_format(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    for form in FORMATS:
        for flags in ((), ("--strict", "-v")):
            expected = uncached(capsys, "--format", form, *flags, "shaders")
            recorded = lint(capsys, "--format", form, *flags, "shaders")
            replayed = lint(capsys, f"--format={form}", *flags, "shaders")
            assert recorded == replayed == expected
    assert expected[0] == 1 and "GL003" in expected[1]
    assert lint(capsys, "shaders") == uncached(capsys, "shaders")
    ran = len(full)
    assert lint(capsys, "shaders") == uncached(capsys, "shaders")
    assert len(full) == ran + 1  # the --no-cache run only
    assert len(list((project / ".shaderlab_cache" / "runs").glob("[0-9a-f]*"))) == 2 * len(FORMATS)


def test_a_file_just_written_is_not_trusted(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(lint_record, "RACY_SECONDS", 3600.0)
    first, second = lint(capsys, "shaders"), lint(capsys, "shaders")
    assert first == second and len(full) == 2
    assert not (project / ".shaderlab_cache" / "runs").exists()


def _edit(path: Path, old: str, new: str) -> None:
    path.write_text(path.read_text().replace(old, new))


CHANGES = {
    "an edited file": lambda root: _edit(root / "shaders" / "broken.frag", "lightColour", "lightColor"),
    "an edited partner": lambda root: _edit(root / "shaders" / "phong.vert", "vExtra = position;\n", ""),
    "a changed configuration": lambda root: _edit(root / "pyproject.toml", '"SL204"', '"SL204", "SL3"'),
    "a changed include": lambda root: _edit(root / "shaders" / "common.inc", "1.0", "x"),
    "a deleted file": lambda root: (root / "shaders" / "broken.frag").unlink(),
    "a new file": lambda root: (root / "shaders" / "new.frag").write_text(BROKEN),
    "a removed include": lambda root: (root / "shaders" / "common.inc").unlink(),
    "a configuration below": lambda root: (root / "shaders" / "pyproject.toml").write_text(
        '[tool.shaderlab]\nselect = ["GL"]\n'),
    "an include folder": lambda root: ((root / "lib").mkdir(), (root / "lib" / "common.inc").write_text(
        "vec3 tint() { return vec3(2.0); }\n"), _edit(root / "pyproject.toml", '"SL204"]\n', '"SL204"]\ninclude = ["lib"]\n')),
}


@pytest.mark.parametrize("change", list(CHANGES))
def test_any_change_runs_in_full_with_the_full_runs_output(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str], change: str) -> None:
    for form in ("text", "sarif"):
        lint(capsys, "--format", form, "shaders")
    before = lint(capsys, "shaders")
    assert len(full) == 2
    CHANGES[change](project)
    after = lint(capsys, "shaders")
    assert len(full) == 3 and after == uncached(capsys, "shaders")
    assert lint(capsys, "shaders") == after
    # recorded again and replayed; but a pyproject.toml in shaders/ moves the cache into it: that
    # folder changed during the run, which then records nothing, and the next one does
    ran = len(full)
    assert ran == (5 if change == "a configuration below" else 4)
    assert lint(capsys, "shaders") == after and len(full) == ran
    if change != "an include folder":
        assert after != before


def test_an_include_that_appears_ahead_of_the_one_used_runs_in_full(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (project / "lib").mkdir()
    (project / "lib" / "extra.inc").write_text(COMMON)
    (project / "pyproject.toml").write_text('[tool.shaderlab]\ninclude = ["lib"]\n')
    (project / "shaders" / "lit.frag").write_text(INCLUDING.replace("common.inc", "extra.inc"))
    before = lint(capsys, "shaders/lit.frag")
    assert lint(capsys, "shaders/lit.frag") == before and len(full) == 1
    (project / "shaders" / "extra.inc").write_text("vec3 tint() { return vec3(x); }\n")
    after = lint(capsys, "shaders/lit.frag")
    assert len(full) == 2 and "GL003" in after[1] and after == uncached(capsys, "shaders/lit.frag")


def test_a_named_files_new_partner_runs_in_full(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (project / "shaders" / "lone.frag").write_text(FRAGMENT)
    alone = lint(capsys, "shaders/lone.frag")
    assert lint(capsys, "shaders/lone.frag") == alone and len(full) == 1
    (project / "shaders" / "lone.vert").write_text(VERTEX)
    linked = lint(capsys, "shaders/lone.frag")
    assert len(full) == 2 and linked != alone and "SL101" in linked[1]
    assert linked == uncached(capsys, "shaders/lone.frag")


def test_a_touched_file_costs_a_hash_and_the_record_takes_its_new_times(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    expected = lint(capsys, "shaders")
    [record] = (project / ".shaderlab_cache" / "runs").glob("[0-9a-f]*")
    written = record.read_bytes()
    earlier = time.time() - 100
    for name in ("broken.frag", "phong.vert"):
        os.utime(project / "shaders" / name, (earlier, earlier))
    assert lint(capsys, "shaders") == expected and len(full) == 1  # replayed: the same content
    assert record.read_bytes() != written  # with the new times: not read again next time
    assert lint(capsys, "shaders") == expected and len(full) == 1


def test_a_damaged_record_is_a_full_run(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    expected = lint(capsys, "shaders")
    [record] = (project / ".shaderlab_cache" / "runs").glob("[0-9a-f]*")
    good = record.read_bytes()
    for damaged in (good[:len(good) // 2], b"garbage" * 10, b"", good[:16] + b"x" + good[17:]):
        record.write_bytes(damaged)
        assert lint(capsys, "shaders") == expected
    assert len(full) == 5
    assert record.read_bytes() == good and lint(capsys, "shaders") == expected and len(full) == 5


def test_only_plain_runs_are_replayed(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    expected = lint(capsys, "shaders")
    lint(capsys, "shaders")
    monkeypatch.setenv("SHADERLAB_NO_CACHE", "1")
    assert lint(capsys, "shaders") == expected
    monkeypatch.delenv("SHADERLAB_NO_CACHE")
    lint(capsys, "--no-cache", "shaders")
    lint(capsys, "--output", "report.txt", "shaders")
    lint(capsys, "--output", "report.txt", "shaders")
    assert (project / "report.txt").read_text() == expected[1]
    lint(capsys, "--stage", "fragment", "shaders/broken.frag")
    lint(capsys, "--stage", "fragment", "shaders/broken.frag")
    assert len(full) == 7
    (project / "pyproject.toml").write_text('[tool.shaderlab]\nignore = ["SL204"]\ncache = false\n')
    lint(capsys, "shaders")
    lint(capsys, "shaders")
    assert len(full) == 9


def test_a_cache_dir_from_the_configuration_is_not_replayed(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    (project / "pyproject.toml").write_text('[tool.shaderlab]\ncache-dir = "build/cache"\n')
    assert lint(capsys, "shaders") == lint(capsys, "shaders") and len(full) == 2
    assert not (project / "build" / "cache" / "runs").exists()


def test_a_run_with_a_file_it_cannot_check_is_not_recorded(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    first = lint(capsys, "shaders", "missing.frag")
    assert first[0] == 2 and lint(capsys, "shaders", "missing.frag") == first and len(full) == 2


def test_cache_clear_removes_the_records(project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    lint(capsys, "shaders")
    assert main(["cache", "clear"]) == 0
    capsys.readouterr()
    assert not (project / ".shaderlab_cache").exists()


@pytest.mark.parametrize(("arguments", "expected"), [
    (["a.frag"], (("a.frag",), "text", False, False)),
    (["--strict", "a", "b", "-v"], (("a", "b"), "text", True, True)),
    (["--format", "json", "a"], (("a",), "json", False, False)),
    (["a", "--format=sarif"], (("a",), "sarif", False, False)),
    (["a", "--strict", "b"], None),  # argparse refuses the second run of paths
    (["--format"], None),
    (["--format", "--strict", "a"], None),
    ([], None),
    (["--no-cache", "a"], None),
    (["--form", "json", "a"], None),  # an abbreviation: argparse decides
    (["-o", "out.txt", "a"], None),
    (["--fix", "a"], None),
    (["--", "a"], None),
    (["-"], None),
])
def test_the_arguments_a_record_is_kept_for(arguments: list[str], expected: object) -> None:
    run = lint_record.parse(arguments)
    assert (None if run is None else run.parts()) == expected


def test_the_record_agrees_with_the_cache_about_names_and_folders(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    assert (lint_record.NO_CACHE_VAR, lint_record.CACHE_DIR_VAR, lint_record.FOLDER_NAME) == (
        compile_cache.NO_CACHE_VAR, compile_cache.CACHE_DIR_VAR, compile_cache.FOLDER_NAME)
    monkeypatch.delenv("SHADERLAB_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    (tmp_path / "repo" / ".git").mkdir(parents=True)
    (tmp_path / "repo" / "sub" / "deep").mkdir(parents=True)
    (tmp_path / "repo" / "sub" / "pyproject.toml").write_text("")
    (tmp_path / "repo" / "a.frag").write_text("")
    for paths in (["repo/sub/deep"], ["repo/a.frag", "repo/sub"], ["repo/a.frag"], ["/"]):
        names = [str(tmp_path / p) for p in paths]
        run = lint_record.Run(tuple(names), "text", False, False)
        assert lint_record._folder(run) == str(compile_cache.cache_folder(compile_cache.common_folder(names)))
    store = compile_cache.Store(tmp_path / "store")
    store.put(lint_record.NAMESPACE, b"key", b"payload")
    [entry] = (tmp_path / "store" / lint_record.NAMESPACE).iterdir()
    assert lint_record._read(str(entry)) == b"payload"  # the store's entry layout
    assert lint_record._write(str(entry), b"other")
    assert store.get(lint_record.NAMESPACE, b"key") == b"other"


def test_code_that_changed_is_a_full_run(tmp_path: Path) -> None:
    module = tmp_path / "module.py"
    module.write_text("x = 1\n")
    seen = lint_record._stat(str(module))
    inputs = (("s", str(module), seen),)
    assert lint_record._check(inputs) == inputs
    later = time.time() + 5
    os.utime(module, (later, later))  # the same bytes: code is known by its times alone
    assert lint_record._check(inputs) is None


def test_a_replayed_run_imports_nothing_of_lint(project: Path) -> None:
    script = (
        "import sys\n"
        "import shaderlab.commands.lint_record as record\n"
        "record.RACY_SECONDS = 0.0\n"
        "from shaderlab.cli import main\n"
        "code = main(['lint', '--format', 'sarif', 'shaders'])\n"
        "print(code, sorted(m for m in sys.modules if m.startswith('shaderlab.') or m == 'argparse'))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "SHADERLAB_NO_CACHE"}
    full, replayed = (subprocess.run([sys.executable, "-c", script], cwd=project, env=env,
                                     capture_output=True, text=True, check=False) for _ in range(2))
    assert "shaderlab.lint.api" in full.stdout.splitlines()[-1], full.stderr
    assert replayed.stdout.splitlines()[-1] == (
        "1 ['shaderlab.cli', 'shaderlab.commands', 'shaderlab.commands.lint_record']"), replayed.stderr
    assert replayed.stdout.splitlines()[:-1] == full.stdout.splitlines()[:-1]


@pytest.mark.parametrize("pattern", ["common/*.vert", "common/**/*.vert"])
def test_a_file_a_declared_programs_glob_comes_to_match_runs_in_full(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str], pattern: str) -> None:
    (project / "common" / "deep").mkdir(parents=True)
    (project / "common" / "a.vert").write_text(VERTEX)
    (project / "pyproject.toml").write_text(
        f'[tool.shaderlab]\n[tool.shaderlab.programs]\nlit = ["{pattern}", "shaders/phong.frag"]\n')
    before = lint(capsys, "shaders/phong.frag")
    assert lint(capsys, "shaders/phong.frag") == before and len(full) == 1
    where = project / "common" / ("deep" if "**" in pattern else "") / "b.vert"
    where.write_text(VERTEX.replace("vExtra = position;\n", ""))
    after = lint(capsys, "shaders/phong.frag")
    assert len(full) == 2 and after == uncached(capsys, "shaders/phong.frag") and after != before


def test_a_modification_time_in_the_future_does_not_stop_the_record(
        project: Path, full: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    future = time.time() + 3600  # as tar leaves files made on a machine whose clock is ahead
    os.utime(project / "shaders" / "broken.frag", (future, future))
    expected = lint(capsys, "shaders")
    assert lint(capsys, "shaders") == expected and len(full) == 1
    _edit(project / "shaders" / "broken.frag", "lightColour", "lightColoux")
    # the same size and modification time: the change time tells
    os.utime(project / "shaders" / "broken.frag", (future, future))
    assert lint(capsys, "shaders") == uncached(capsys, "shaders") != expected
