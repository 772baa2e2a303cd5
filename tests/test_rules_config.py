"""[tool.shaderlab] configuration and ``// shaderlab: noqa`` suppressions, through real lint runs."""
from __future__ import annotations

from pathlib import Path

import pytest

from shaderlab.cli import main
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ConfigError
from shaderlab.glsl.stages import Stage
from shaderlab.lint.api import lint_paths
from shaderlab.lint.config import Config, config_for, load_config
from shaderlab.lint.noqa import apply_suppressions, find_suppressions

UNUSED = "#version 330 core\nuniform float unused;\nout vec4 c;\nvoid main() {\n    c = vec4(1.0);\n}\n"


def project(tmp_path: Path, table: str) -> Path:
    (tmp_path / "pyproject.toml").write_text("[project]\nname = \"x\"\n\n[tool.shaderlab]\n" + table)
    return tmp_path


def codes(paths: list[Path]) -> list[tuple[str, int | None, str]]:
    result = lint_paths([str(p) for p in paths])
    assert result.problems == []
    return [(Path(d.path).name, d.line, d.code) for d in result.diagnostics]


def test_unknown_key_names_the_key_file_and_line(tmp_path: Path) -> None:
    project(tmp_path, 'select = ["SL"]\nignor = ["SL301"]\n')
    with pytest.raises(ConfigError) as caught:
        load_config(tmp_path / "pyproject.toml")
    assert str(caught.value) == (
        f"{tmp_path}/pyproject.toml:6: [tool.shaderlab] ignor: unknown key (hint: expected one of: "
        "select, ignore, per-file-ignores, stages, include, defines, target-version, programs, cache, "
        "cache-dir)")


def test_bad_values_are_config_errors_with_the_key(tmp_path: Path) -> None:
    cases = {
        'ignore = ["SL999"]': "ignore: unknown rule code 'SL999'",
        'select = "SL"': "select: expected a list of strings, got 'SL'",
        'target-version = "331"': "target-version: not a GLSL version: '331'",
        '[tool.shaderlab.stages]\n".vsh" = "pixel"': "stages: bad entry '.vsh' = 'pixel'",
    }
    for table, message in cases.items():
        project(tmp_path, table + "\n")
        with pytest.raises(ConfigError, match="^" + str(tmp_path).replace(".", r"\.")) as caught:
            load_config(tmp_path / "pyproject.toml")
        assert message in str(caught.value)


def test_bad_config_through_the_command_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    project(tmp_path, 'ignore = ["XX1"]\n')
    (tmp_path / "a.frag").write_text(UNUSED)
    assert main(["lint", str(tmp_path / "a.frag")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"shaderlab: error: {tmp_path}/pyproject.toml:5: [tool.shaderlab] ignore: "
                          "unknown rule code 'XX1'")


def test_config_is_found_by_walking_up_past_pyprojects_without_the_table(tmp_path: Path) -> None:
    project(tmp_path, 'ignore = ["SL301"]\n')
    inner = tmp_path / "pkg" / "shaders"
    inner.mkdir(parents=True)
    (tmp_path / "pkg" / "pyproject.toml").write_text("[project]\nname = \"inner\"\n")
    (inner / "a.frag").write_text(UNUSED)
    assert config_for(inner / "a.frag").path == tmp_path / "pyproject.toml"
    assert codes([inner / "a.frag"]) == []


def test_select_ignore_and_per_file_ignores(tmp_path: Path) -> None:
    project(tmp_path, 'select = ["SL3", "SL2"]\n[tool.shaderlab.per-file-ignores]\n"legacy/*.frag" = ["SL301"]\n')
    (tmp_path / "legacy").mkdir()
    (tmp_path / "legacy" / "old.frag").write_text(UNUSED)
    (tmp_path / "new.frag").write_text(UNUSED)
    (tmp_path / "noversion.frag").write_text("precision mediump float;\nvoid main() {\n    gl_FragColor = vec4(1.0);\n}\n")
    assert codes([tmp_path / "legacy" / "old.frag", tmp_path / "new.frag", tmp_path / "noversion.frag"]) == [
        ("new.frag", 2, "SL301"), ("noversion.frag", 1, "SL201")]


def test_stage_map_and_target_version(tmp_path: Path) -> None:
    project(tmp_path, 'target-version = "330 core"\n[tool.shaderlab.stages]\n".vsh" = "vertex"\n')
    (tmp_path / "a.vsh").write_text("#version 410\nin vec3 p;\nvoid main() {\n    gl_Position = vec4(p, 1.0);\n}\n")
    result = lint_paths([str(tmp_path)])  # the folder walk finds .vsh through the stage map
    assert [(Path(d.path).name, d.line, d.code, d.message) for d in result.diagnostics] == [
        ("a.vsh", 1, "SL204", ("#version 410 differs from the project's target-version '330 core' "
                               "(pyproject.toml [tool.shaderlab])"))]


def test_defines_and_includes_become_glslang_arguments(tmp_path: Path) -> None:
    project(tmp_path, 'include = ["inc"]\ndefines = {QUALITY = 2, FAST = "1"}\n')
    config = load_config(tmp_path / "pyproject.toml")
    assert config is not None
    assert config.glslang_args() == (f"-I{tmp_path}/inc", "-DQUALITY=2", "-DFAST=1")


def test_noqa_forms(tmp_path: Path) -> None:
    text = ("#version 330 core\n"
            "uniform float a; // shaderlab: noqa\n"
            "uniform float b; // shaderlab: noqa SL301\n"
            "uniform float d; // shaderlab: noqa SL402, SL3\n"
            "/* // shaderlab: noqa\n*/\n"
            "out vec4 c;\nvoid main() {\n    c = vec4(1.0);\n}\n")
    found = find_suppressions(text)
    assert [(s.line, s.whole_file, s.codes) for s in found] == [
        (2, False, ()), (3, False, ("SL301",)), (4, False, ("SL402", "SL3"))]
    (tmp_path / "a.frag").write_text(text)
    result = lint_paths([str(tmp_path / "a.frag")])
    assert [(d.line, d.column, d.code, d.message) for d in result.diagnostics] == [
        (4, 18, "SL900", "unused suppression of SL402 (nothing reported it)")]


def test_noqa_file_and_unused_noqa_file(tmp_path: Path) -> None:
    (tmp_path / "a.frag").write_text("// shaderlab: noqa-file SL301\n" + UNUSED.replace("unused;", "x;\nuniform float y;"))
    (tmp_path / "b.frag").write_text("// shaderlab: noqa-file SL301\n" + UNUSED.replace("uniform float unused;\n", ""))
    assert codes([tmp_path / "a.frag", tmp_path / "b.frag"]) == [("b.frag", 1, "SL900")]


def test_ignored_unused_suppression_code_is_silent(tmp_path: Path) -> None:
    project(tmp_path, 'ignore = ["SL900"]\n')
    (tmp_path / "a.frag").write_text(UNUSED.replace("out vec4 c;", "out vec4 c; // shaderlab: noqa"))
    assert codes([tmp_path / "a.frag"]) == [("a.frag", 2, "SL301")]


def test_a_suppressed_code_that_config_switched_off_is_not_unused() -> None:
    config = Config(ignore=("SL301",))
    diagnostics = [Diagnostic("a.frag", 3, None, "SL401", Severity.WARNING, "x")]
    kept = apply_suppressions(diagnostics, {"a.frag": "\n// shaderlab: noqa SL301\n"},
                              config.enabled)
    assert kept == diagnostics


def test_default_config_when_there_is_none(tmp_path: Path) -> None:
    (tmp_path / "a.frag").write_text(UNUSED)
    config = config_for(tmp_path / "a.frag")
    if config.path is not None:  # a pyproject.toml above tmp on this machine would decide
        pytest.fail(f"unexpected configuration at {config.path}")
    assert config.stages == {} and config.enabled("SL301", "a.frag")
    assert Stage.VERTEX not in config.stages.values()


def test_rules_no_file_selects_are_not_run_and_no_ast_is_read(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    project(tmp_path, 'select = ["GL", "SL201"]\n')
    (tmp_path / "a.frag").write_text("precision mediump float;\nuniform float unused;\nvoid main() {\n    gl_FragColor = vec4(1.0);\n}\n")
    import shaderlab.glsl.ast

    def no_ast(text: str) -> None:
        raise AssertionError("an AST was parsed though no selected rule needs one")

    monkeypatch.setattr(shaderlab.glsl.ast, "parse_ast", no_ast)
    assert codes([tmp_path / "a.frag"]) == [("a.frag", 1, "SL201")]
