"""lint's cache of findings: warm runs give the cold run's bytes, every part of the key misses when
it changes, broken entries and folders cost nothing but time, and a warm run loads no glslang."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest
from lint_project import (
    BROKEN,
    FORMATS,
    FRAGMENT,
    VERTEX,
    write_project,
)
from lint_project import fresh_lint as lint

import shaderlab.lint.cache as lint_cache
from shaderlab.cli import main
from shaderlab.commands import lint_record
from shaderlab.compile import find_compiler
from shaderlab.compile.cache import (
    CACHEDIR_TAG,
    PRUNE_AFTER_DAYS,
    Store,
    cache_folder,
    common_folder,
    glslang_identity,
)
from shaderlab.lint.files import ShaderFile


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A project (pyproject.toml, a linked pair, a broken file, an #include) linted from its
    folder with the cache on, and the files each run lints (not finds in the cache)."""
    root = tmp_path / "project"
    write_project(root)
    monkeypatch.delenv("SHADERLAB_NO_CACHE", raising=False)
    monkeypatch.delenv("SHADERLAB_CACHE_DIR", raising=False)
    # no run's record is trusted (tests/test_lint_record.py tests them): every run here goes
    # through the per-file entries, however slowly the machine runs
    monkeypatch.setattr(lint_record, "RACY_SECONDS", 1e9)
    monkeypatch.chdir(root)
    yield root


@pytest.fixture
def linted(monkeypatch: pytest.MonkeyPatch) -> list[list[str]]:
    """The files each run had to lint (the ones it did not find in the cache)."""
    runs: list[list[str]] = []
    real = lint_cache.lint_planned

    def spy(asked: Sequence[ShaderFile], *args: object, **kwargs: object) -> object:
        runs.append(sorted(str(f.path) for f in asked))
        return real(asked, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(lint_cache, "lint_planned", spy)
    return runs


def test_a_warm_run_gives_the_cold_runs_bytes_in_every_format(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    for form in FORMATS:
        uncached = lint(capsys, "--no-cache", "--format", form, "shaders")
        cold = lint(capsys, "--format", form, "shaders")
        warm = lint(capsys, "--format", form, "shaders")
        assert cold == warm == uncached
    assert lint(capsys, "--format", "json", "shaders")[0] == 1
    findings = json.loads(lint(capsys, "--format", "json", "shaders")[1])["diagnostics"]
    assert {d["code"] for d in findings} >= {"GL003", "SL101", "SL104", "SL301"}
    # the first cached run linted every file, the others none (--no-cache runs are not seen here)
    assert linted == [["shaders/broken.frag", "shaders/lit.frag", "shaders/phong.frag",
                       "shaders/phong.vert"]]
    assert (project / ".shaderlab_cache" / ".gitignore").read_text().splitlines()[-1] == "*"
    assert (project / ".shaderlab_cache" / "CACHEDIR.TAG").read_text() == CACHEDIR_TAG


def test_editing_one_file_of_a_pair_lints_both_again(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    lint(capsys, "shaders")
    fragment = project / "shaders" / "phong.frag"
    fragment.write_text(FRAGMENT.replace("in vec3 vColor;\n", "in vec3 vExtra;\n")
                        .replace("+ vColor", "+ vExtra"))
    after = lint(capsys, "shaders")
    assert linted[-1] == ["shaders/phong.frag", "shaders/phong.vert"]
    assert after == lint(capsys, "--no-cache", "shaders")
    assert "SL101" not in after[1] and "SL104" not in after[1]  # vExtra is fed and read now
    assert "GL003" in after[1]  # broken.frag's finding, from the cache


def test_a_partner_that_appears_or_goes_away_is_a_miss(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    shaders = project / "shaders"
    (shaders / "lone.frag").write_text(FRAGMENT)
    alone = lint(capsys, "shaders/lone.frag")
    (shaders / "lone.vert").write_text(VERTEX)
    linked = lint(capsys, "shaders/lone.frag")
    assert "SL101" in linked[1] and "SL101" not in alone[1]
    assert linked == lint(capsys, "--no-cache", "shaders/lone.frag")
    (shaders / "lone.vert").unlink()
    assert lint(capsys, "shaders/lone.frag") == alone  # the first run's entry again
    assert linted == [["shaders/lone.frag"], ["shaders/lone.frag"]]


@pytest.mark.parametrize("setting", [
    'ignore = ["SL204", "SL301"]',
    'ignore = ["SL204"]\nselect = ["GL", "SL1", "SL3"]',
    'ignore = ["SL204"]\ndefines = {TINT = "1"}',
    'ignore = ["SL204"]\ntarget-version = "450"',
    'ignore = ["SL204"]\n[tool.shaderlab.per-file-ignores]\n"shaders/phong.*" = ["SL1"]',
])
def test_a_changed_configuration_is_a_miss(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str], setting: str) -> None:
    lint(capsys, "shaders")
    (project / "pyproject.toml").write_text(f"[tool.shaderlab]\n{setting}\n")
    changed = lint(capsys, "shaders")
    assert len(linted) == 2 and len(linted[-1]) == 4
    assert changed == lint(capsys, "--no-cache", "shaders")


def test_an_included_file_and_the_stage_option_are_in_the_key(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    lint(capsys, "shaders")
    (project / "shaders" / "common.inc").write_text("vec3 tint() { return vec3(x); }\n")
    included = lint(capsys, "shaders")
    assert linted[-1] == ["shaders/lit.frag"]
    assert "GL003" in included[1] and included == lint(capsys, "--no-cache", "shaders")
    (project / "pragma.glsl").write_text(BROKEN)
    lint(capsys, "--stage", "fragment", "pragma.glsl")
    lint(capsys, "--stage", "vertex", "pragma.glsl")
    assert linted[-2:] == [["pragma.glsl"], ["pragma.glsl"]]


def test_a_broken_entry_is_a_miss_and_is_written_again(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str]) -> None:
    expected = lint(capsys, "shaders/broken.frag")
    [entry] = [p for p in (project / ".shaderlab_cache" / "lint").iterdir()
               if p.stat().st_size > 50 and b"lightColour" in p.read_bytes()]
    good = entry.read_bytes()
    for damaged in (good[:len(good) // 2], b"garbage" * 10, b"", good[:16] + b"x" + good[17:]):
        entry.write_bytes(damaged)
        assert lint(capsys, "shaders/broken.frag") == expected
        assert entry.read_bytes() == good
    assert len(linted) == 5


def test_no_cache_the_variable_and_the_setting_neither_read_nor_write(
        project: Path, linted: list[list[str]], capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    folder = project / ".shaderlab_cache"
    lint(capsys, "--no-cache", "shaders")
    lint(capsys, "--driver", "shaders/phong.frag")  # the GL driver is not in the key: never cached
    monkeypatch.setenv("SHADERLAB_NO_CACHE", "1")
    lint(capsys, "shaders")
    monkeypatch.delenv("SHADERLAB_NO_CACHE")
    assert not folder.exists() and linted == []
    lint(capsys, "shaders")  # written
    lint(capsys, "--no-cache", "shaders")  # not read
    (project / "pyproject.toml").write_text('[tool.shaderlab]\nignore = ["SL204"]\ncache = false\n')
    lint(capsys, "shaders")
    assert len(linted) == 1
    (project / "pyproject.toml").write_text('[tool.shaderlab]\ncache-dir = "build/lint-cache"\n')
    lint(capsys, "shaders")
    assert len(linted) == 2 and (project / "build" / "lint-cache" / "lint").is_dir()
    (project / "pyproject.toml").write_text('[tool.shaderlab]\ncache-dir = "."\n')
    code, out, err = lint(capsys, "shaders/broken.frag")
    assert (code, out) == (2, "0 files checked, no problems; 1 could not be checked\n")
    assert err == (f"shaderlab: error: {project}/pyproject.toml:2: [tool.shaderlab] cache-dir: is the "
                   "project's own folder (hint: give the cache a folder of its own, e.g. "
                   '".shaderlab_cache")\n')
    assert not (project / ".gitignore").exists()


def test_an_unwritable_cache_folder_costs_one_warning(
        project: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    expected = lint(capsys, "--no-cache", "shaders")
    (project / "a-file").write_text("")
    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(project / "a-file" / "cache"))
    code, out, err = lint(capsys, "--fix", "shaders")
    assert (code, out) == expected[:2]
    [warning] = [line for line in err.splitlines() if "cache" in line]
    assert warning == (f"shaderlab: warning: cannot write the cache in {project}/a-file/cache: Not a "
                       "directory; running uncached (hint: --no-cache or SHADERLAB_NO_CACHE=1 skips it)")


def test_cache_clear_says_what_it_removed(project: Path, capsys: pytest.CaptureFixture[str]) -> None:
    lint(capsys, "shaders")
    (project / ".shaderlab_cache" / "notes.txt").write_text("not ours")
    assert main(["cache", "dir"]) == 0
    assert capsys.readouterr().out == f"{project}/.shaderlab_cache\n"
    assert main(["cache", "clear"]) == 0
    said = capsys.readouterr().out
    assert said.startswith("removed ") and said.endswith(f" from {project}/.shaderlab_cache\n")
    assert sorted(p.name for p in (project / ".shaderlab_cache").iterdir()) == ["notes.txt"]
    (project / ".shaderlab_cache" / "notes.txt").unlink()
    assert main(["cache", "clear"]) == 0
    assert capsys.readouterr().out == f"nothing to remove in {project}/.shaderlab_cache\n"


def test_the_folder_is_the_projects_or_the_users(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SHADERLAB_CACHE_DIR", raising=False)
    (tmp_path / "repo" / ".git").mkdir(parents=True)
    (tmp_path / "repo" / "sub" / "deep").mkdir(parents=True)
    (tmp_path / "repo" / "sub" / "pyproject.toml").write_text("")
    (tmp_path / "loose").mkdir()
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    def folder(*paths: Path) -> Path:
        return cache_folder(common_folder([str(p) for p in paths]))

    repo = tmp_path / "repo"
    assert folder(repo / "sub" / "deep", repo / "sub" / "x.frag") == repo / "sub" / ".shaderlab_cache"
    assert folder(repo / "a.frag", repo / "sub") == repo / ".shaderlab_cache"
    if not any((p / "pyproject.toml").exists() or (p / ".git").exists() for p in tmp_path.parents):
        assert folder(tmp_path / "loose") == tmp_path / "xdg" / "shaderlab"
    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(tmp_path / "given"))
    assert folder(tmp_path / "loose") == tmp_path / "given"


def test_the_glslang_identity_is_its_content_not_its_place(tmp_path: Path) -> None:
    compiler = find_compiler()
    store = Store(tmp_path / "cache")
    copy = tmp_path / "bin" / "glslangValidator"
    copy.parent.mkdir()
    copy.write_bytes(Path(compiler.path).read_bytes())
    moved = compiler._replace(path=str(copy), library=None, env=())
    assert glslang_identity(moved, store) == glslang_identity(moved, store)
    first = glslang_identity(moved, store)
    os.utime(copy, (time.time() - 100, time.time() - 100))  # new times: hashed again, same content
    assert glslang_identity(moved, store) == first
    copy.write_bytes(copy.read_bytes() + b"\0")
    assert glslang_identity(moved, store) != first
    assert glslang_identity(compiler, store) != glslang_identity(compiler._replace(library=None), store)


def test_old_entries_are_pruned_and_used_ones_kept(tmp_path: Path) -> None:
    store = Store(tmp_path / "cache")
    store.put("lint", b"old", b"1")
    store.put("lint", b"used", b"2")
    month_ago = time.time() - (PRUNE_AFTER_DAYS + 1) * 24 * 3600
    for entry in (tmp_path / "cache" / "lint").iterdir():
        os.utime(entry, (month_ago, month_ago))
    assert store.get("lint", b"used") == b"2"  # refreshed
    assert store.prune("lint") == 1
    assert (store.get("lint", b"old"), store.get("lint", b"used")) == (None, b"2")
    store.put("lint", b"again", b"3")
    assert store.prune("lint") == 0  # once a day


def test_concurrent_runs_leave_whole_entries(project: Path) -> None:
    for index in range(40):
        (project / "shaders" / f"many{index}.frag").write_text(BROKEN.replace("1.0", f"{index}.0"))
    argv = [sys.executable, "-m", "shaderlab", "lint", "shaders"]
    env = {k: v for k, v in os.environ.items() if k != "SHADERLAB_NO_CACHE"}
    runs = [subprocess.Popen(argv, cwd=project, env=env, stdout=subprocess.PIPE, text=True)
            for _ in range(4)]
    outputs = {run.communicate()[0] for run in runs}
    warm = subprocess.run(argv, cwd=project, env=env, capture_output=True, text=True, check=False)
    uncached = subprocess.run([*argv, "--no-cache"], cwd=project, env=env, capture_output=True,
                              text=True, check=False)
    assert outputs == {warm.stdout} == {uncached.stdout}
    assert not [p for p in (project / ".shaderlab_cache" / "lint").iterdir() if p.name.endswith(".tmp")]


def test_a_warm_run_loads_no_glslang_no_rule_and_forks_nothing(project: Path) -> None:
    script = (
        "import os, sys\n"
        "def no_fork():\n    raise AssertionError('forked')\n"
        "if sys.argv[1] == 'warm':\n    os.fork = no_fork\n"
        "from shaderlab.cli import main\n"
        "code = main(['lint', '--format', 'sarif', 'shaders'])\n"
        "heavy = ('numpy', 'multiprocessing', 'moderngl', 'subprocess', 'dataclasses', 'shaderlab.lint.rules',\n"
        "         'shaderlab.compile.inprocess', 'shaderlab.lint.part')\n"
        "print(code, sorted(m for m in heavy if m in sys.modules))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "SHADERLAB_NO_CACHE"}
    cold, warm = (subprocess.run([sys.executable, "-c", script, run], cwd=project, env=env,
                                 capture_output=True, text=True, check=False) for run in ("cold", "warm"))
    # cold, the rules and glslang load (the compiles themselves run in forked children)
    assert cold.stdout.splitlines()[-1] == ("1 ['shaderlab.compile.inprocess', 'shaderlab.lint.part', "
                                            "'shaderlab.lint.rules']"), cold.stderr
    assert warm.stdout.splitlines()[-1] == "1 []", warm.stderr


def test_a_files_findings_do_not_depend_on_the_other_files_linted(tmp_path: Path) -> None:
    # An entry is reused whatever else a run lints; what lets it be: a file's findings depend on
    # its programs and its configuration only, not on the rules other files' configurations
    # select (these two select different rules, the AST rules among them).
    from shaderlab.lint.api import lint_paths

    for name, selection in (("a", 'select = ["GL", "SL101"]'), ("b", 'select = ["SL2", "SL3", "SL9"]')):
        (tmp_path / name).mkdir()
        (tmp_path / name / "pyproject.toml").write_text(f"[tool.shaderlab]\n{selection}\n")
        for file, text in (("phong.vert", VERTEX), ("phong.frag", FRAGMENT), ("broken.frag", BROKEN)):
            (tmp_path / name / file).write_text(text)
    alone = [d for name in "ab" for d in lint_paths([str(tmp_path / name)]).diagnostics]
    together = lint_paths([str(tmp_path / "a"), str(tmp_path / "b")]).diagnostics
    assert together == alone
    assert {d.code for d in alone} >= {"GL003", "SL101", "SL301"}
