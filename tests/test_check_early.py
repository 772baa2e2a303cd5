"""glslang started early by ``shaderlab check``: the guess of a spec's files from its text, when
the work starts (a compile the store does not hold) and when not, and that a wrong guess changes
no report."""
from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_helpers import check

from shaderlab.check.early import guess_shaders, start_compiler_early
from shaderlab.compile import find_compiler, libglslang, memo, project
from shaderlab.compile.cache import Store
from shaderlab.compile.check_cache import compile_cached, is_cached
from shaderlab.glsl.stages import Stage

ROOT = Path(__file__).parent.parent
FRAGMENT = """#version 430
flat in vec4 varyingColor;
out vec4 fragColor;
void main() { fragColor = varyingColor; }
"""
SPEC = """name: one case
fragment: one.frag
model: passthrough
samples: 0
cases:
  - name: a color
    varyingColor: [0.9, 0.5, 0.2, 0.5]
"""


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    folder = tmp_path / "cache"
    monkeypatch.delenv("SHADERLAB_NO_CACHE", raising=False)
    monkeypatch.setenv("SHADERLAB_CACHE_DIR", str(folder))
    yield folder


def write_spec(folder: Path, text: str = SPEC) -> Path:
    (folder / "one.frag").write_text(FRAGMENT)
    (folder / "one.yaml").write_text(text)
    return folder / "one.yaml"


@pytest.mark.parametrize("line", [
    "fragment: one.frag", "fragment:   one.frag   # the shader", "fragment: 'one.frag'",
    'fragment: "one.frag"', "fragment:one.frag",
])
def test_the_guess_reads_a_top_level_stage_line(tmp_path: Path, line: str) -> None:
    spec = write_spec(tmp_path, SPEC.replace("fragment: one.frag", line))
    assert guess_shaders(spec) == [(Stage.FRAGMENT, (tmp_path / "one.frag").resolve())]


def test_the_guess_orders_a_program_vertex_first(tmp_path: Path) -> None:
    spec = tmp_path / "program.yaml"
    spec.write_text("fragment: shaders/a.frag\nvertex: ../b.vert\n")
    assert guess_shaders(spec) == [(Stage.VERTEX, (tmp_path.parent / "b.vert").resolve()),
                                   (Stage.FRAGMENT, (tmp_path / "shaders" / "a.frag").resolve())]


@pytest.mark.parametrize("text", [
    "name: x\n",  # no stage
    "fragment: a.frag\nfragment: b.frag\n",  # a key twice: the loader's error
    "fragment:\n",  # empty
    "{fragment: a.frag}\n",  # flow style: not guessed at
    "options:\n  fragment: a.frag\n",  # not at the top level
], ids=["none", "twice", "empty", "flow", "nested"])
def test_no_guess_where_the_text_does_not_say_plainly(tmp_path: Path, text: str) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    assert guess_shaders(spec) is None


def test_no_guess_for_a_missing_spec(tmp_path: Path) -> None:
    assert guess_shaders(tmp_path / "absent.yaml") is None


def test_glslang_starts_only_for_a_compile_the_store_lacks(tmp_path: Path) -> None:
    compiler = find_compiler()
    if compiler.library is None:
        pytest.fail("the wheel's libglslang is always installed here")
    spec = write_spec(tmp_path)
    store = Store(tmp_path / "cache")
    files = [(Stage.FRAGMENT, (tmp_path / "one.frag").resolve())]
    assert not is_cached(store, compiler, files)
    assert start_compiler_early([spec], {}, store, compiler) is True
    libglslang.wait_for_background()
    memo.clear()
    compile_cached(store, compiler, files, {})
    assert is_cached(store, compiler, files)
    assert start_compiler_early([spec], {}, store, compiler) is False
    # Another file for the stage (--shader) is another compile.
    other = tmp_path / "other.frag"
    other.write_text(FRAGMENT.replace("varyingColor;", "varyingColor * 0.5;"))
    assert start_compiler_early([spec], {Stage.FRAGMENT: other}, store, compiler) is True
    libglslang.wait_for_background()
    assert start_compiler_early([spec], {}, None, compiler) is True  # no store: always compiled
    libglslang.wait_for_background()
    assert start_compiler_early([spec], {}, None, compiler._replace(library=None)) is False


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    memo.clear()
    project.pyprojects_above.cache_clear()
    project._options_in.cache_clear()
    code, out, err = check(capsys, *args)
    return code, re.sub(r'"seconds": [0-9.e-]+', '"seconds": 0', out), err


@pytest.mark.parametrize("text", [
    SPEC.replace("fragment: one.frag", "fragment: &shader one.frag"),  # guessed as '&shader one.frag'
    SPEC.replace("fragment: one.frag", "fragment: >-\n  one.frag"),  # guessed as '>-'
    # YAML reads 'one.frag#330' (a '#' after no space starts no comment); the guess 'one.frag'.
    SPEC.replace("fragment: one.frag", "fragment: one.frag#330"),
], ids=["anchor", "folded", "another-file"])
def test_a_wrong_guess_changes_no_report(tmp_path: Path, cache: Path, capsys: pytest.CaptureFixture[str],
                                         text: str) -> None:
    spec = write_spec(tmp_path, text)
    (tmp_path / "one.frag#330").write_text(FRAGMENT.replace("#version 430", "#version 330"))
    if "#330" in text:
        assert guess_shaders(spec) == [(Stage.FRAGMENT, (tmp_path / "one.frag").resolve())]
    for form in ("text", "json"):
        uncached = run(capsys, str(spec), "--format", form, "--no-cache")
        cold = run(capsys, str(spec), "--format", form)
        warm = run(capsys, str(spec), "--format", form)
        assert cold == warm == uncached
        assert uncached[0] == 0, uncached
