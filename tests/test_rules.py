"""shaderlab's own rules end to end on the real glslang (and, for SL8xx, the real llvmpipe driver).

Every folder tests/rule_cases/CODE/ holds bad* and good* shaders; a comment ``expect: CODE[, CODE]``
on a line says a finding of that code is expected on that line (``expect-file: CODE`` for one
without a line). Each folder must produce exactly those (path, line, code) findings.

Known limits are cases too: ``known-fp: CODE`` marks a finding the rule makes though the shader is
right (the test expects it, benchmarks/bench_rules.py counts it as a false positive) and
``known-fn: CODE`` one it misses (not expected here, counted as a false negative there).
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

import shaderlab.lint.rules.driver as driver_rules
from shaderlab.cli import main
from shaderlab.lint.api import lint_paths
from shaderlab.lint.codes import NOQA_CODES
from shaderlab.lint.rules import RULES
from shaderlab.lint.rules.base import AstRule

ROOT = Path(__file__).parent.parent
CASES = Path(__file__).parent / "rule_cases"
STUDENTS = Path(__file__).parent / "student_shaders"
_EXPECT = re.compile(r"(?<![-\w])expect:\s*([A-Z]{2}\d{3}(?:\s*,\s*[A-Z]{2}\d{3})*)")
_KNOWN = re.compile(r"known-(fp|fn):\s*([A-Z]{2}\d{3})")

Finding = tuple[str, "int | None", str]


def expected_findings(files: list[Path]) -> set[Finding]:
    """What lint reports on ``files``: the expect: findings and the known false positives."""
    return {(p, line, code) for p, line, code, kind in annotations(files) if kind != "known-fn"}


def annotations(files: list[Path]) -> set[tuple[str, int | None, str, str]]:
    """(path, line, code, "expect" | "known-fp" | "known-fn") from the files' comments."""
    found: set[tuple[str, int | None, str, str]] = set()
    for path in files:
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            if "expect-file:" in line:
                found.add((str(path), None, line.split("expect-file:")[1].strip(), "expect"))
                continue
            match = _EXPECT.search(line)
            if match:
                found |= {(str(path), number, code.strip(), "expect") for code in match.group(1).split(",")}
            known = _KNOWN.search(line)
            if known:
                found.add((str(path), number, known.group(2), "known-" + known.group(1)))
    return found


def shaders_in(folder: Path, prefix: str = "") -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.suffix in (".vert", ".geom", ".frag") and p.name.startswith(prefix))


def lint_findings(files: list[Path], driver: bool = False) -> set[Finding]:
    result = lint_paths([str(p) for p in files], driver=driver)
    assert result.problems == []
    return {(d.path, d.line, d.code) for d in result.diagnostics}


def groups() -> list[tuple[str, str]]:
    """(code folder, file prefix): SL803's bad files run with a driver that cannot answer in time."""
    found = []
    for folder in sorted(p for p in CASES.iterdir() if p.is_dir()):
        prefixes = ("bad", "good") if folder.name == "SL803" else ("",)
        found.extend((folder.name, prefix) for prefix in prefixes)
    return found


@pytest.mark.parametrize(("code", "prefix"), groups())
def test_rule_cases_give_exactly_their_expected_findings(
    code: str, prefix: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    files = shaders_in(CASES / code, prefix)
    if code == "SL803" and prefix == "bad":
        monkeypatch.setattr(driver_rules, "DRIVER_TIMEOUT", 0.001)  # a real, too short, wait
    assert lint_findings(files, driver=code.startswith("SL8")) == expected_findings(files)


def test_every_rule_has_a_unique_code_documentation_and_cases() -> None:
    names = [rule.name for rule in RULES.values()] + [name for name, _, _ in NOQA_CODES.values()]
    assert len(names) == len(set(names))
    for code, rule in {**RULES}.items():
        assert re.fullmatch(r"SL\d{3}", code) and rule.summary and rule.name
        folder = CASES / code
        assert shaders_in(folder, "bad"), f"{code} has no shader that triggers it"
        assert shaders_in(folder, "good"), f"{code} has no shader that passes it"
        if isinstance(rule, AstRule):
            assert rule.assumes, f"{code} does not say what it assumes"
            assert rule.good_example and (rule.bad_example or code == "SL803")
    assert shaders_in(CASES / "SL900", "bad") and shaders_in(CASES / "SL900", "good")


def _write_example(folder: Path, rule: AstRule, text: str) -> Path:
    folder.mkdir(parents=True)
    path = folder / ("shader." + {"vertex": "vert", "geometry": "geom"}.get(rule.example_stage.value, "frag"))
    path.write_text(text)
    partner = getattr(rule, "partner", None)
    if partner:
        (folder / ("shader." + ("frag" if path.suffix == ".vert" else "vert"))).write_text(partner)
    return path


def test_each_rules_own_examples_trigger_it_and_its_fix_does_not(tmp_path: Path) -> None:
    (tmp_path / "pyproject.toml").write_text(
        '[tool.shaderlab]\ntarget-version = "330 core"\nselect = ["SL", "GL", "SL201", "SL203"]\n')
    rules = [r for r in RULES.values() if isinstance(r, AstRule)]
    bad = {r.code: _write_example(tmp_path / r.code / "bad", r, r.bad_example) for r in rules if r.bad_example}
    good = {r.code: _write_example(tmp_path / r.code / "good", r, r.good_example) for r in rules}
    result = lint_paths([str(p) for p in [*bad.values(), *good.values()]], driver=True)
    codes: dict[str, set[str]] = {}
    for d in result.diagnostics:
        codes.setdefault(d.path, set()).add(d.code)
    for code, path in bad.items():
        assert code in codes.get(str(path), set()), f"{code}'s bad example does not trigger it"
    for code, path in good.items():
        assert code not in codes.get(str(path), set()), f"{code}'s fixed example still triggers it"


def test_shipped_shaders_and_correct_student_shaders_are_clean_with_all_rules() -> None:
    result = lint_paths([str(ROOT / "shaders"), str(STUDENTS / "correct")])
    assert (result.diagnostics, result.problems) == ([], [])
    assert len(result.checked) > 25


# The student mistakes the lighting and dead-interface rules catch (file -> codes): leaving a term
# out leaves its uniform unused (SL301).
STUDENT_MISTAKES = {
    "phong_no_global_ambient.frag": {"SL301"},
    "blinn_phong_no_global_ambient.frag": {"SL301"},
    "gouraud_no_global_ambient.vert": {"SL301"},
    "gouraud_no_norm_matrix.vert": {"SL301"},
    "gouraud_untransformed_normal.vert": {"SL301"},
    "gouraud_no_proj.vert": {"SL301"},
    "phong_no_normalize.frag": {"SL401"},
    "blinn_phong_no_normalize.frag": {"SL401"},
    "blinn_phong_unnormalized_half.frag": {"SL401"},
    "phong_normalize_vertex_only.frag": {"SL401"},
    "phong_missing_max_spec.frag": {"SL402"},
    "blinn_phong_missing_max_spec.frag": {"SL402"},
    "gouraud_missing_max_spec.vert": {"SL402"},
    "phong_reflect_sign.frag": {"SL405"},
    "gouraud_reflect_sign.vert": {"SL405"},
}


def test_wrong_student_shaders_get_their_lighting_findings() -> None:
    wrong = sorted((STUDENTS / "wrong").iterdir())
    result = lint_paths([str(p) for p in wrong if p.suffix in (".vert", ".frag")])
    lighting: dict[str, set[str]] = {}
    for d in result.diagnostics:
        if d.code.startswith(("SL3", "SL4")):
            lighting.setdefault(Path(d.path).name, set()).add(d.code)
    assert lighting == STUDENT_MISTAKES


def test_lighting_messages_name_the_place_and_the_fix(tmp_path: Path) -> None:
    shader = STUDENTS / "wrong" / "phong_missing_max_spec.frag"
    [finding] = [d for d in lint_paths([str(shader)]).diagnostics if d.code == "SL402"]
    assert (finding.line, finding.column) == (43, 21)
    assert finding.message == (
        "pow()'s base comes from the dot product at line 38, which is negative on the unlit side: "
        "pow(x, y) is undefined for x < 0 (NaN on real GPUs; clamp it: max(dot(...), 0.0))")


def test_rules_command_lists_every_code(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["rules"]) == 0
    out = capsys.readouterr().out
    for code in [*RULES, *NOQA_CODES, "GL001"]:
        assert re.search(rf"^{code}  ", out, re.MULTILINE), code
    assert "SL402  warning  pow-negative-base             pow(x, y) whose x comes" in out


def test_rules_command_explains_one_with_examples(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["rules", "sl405"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("SL405 reflect-toward-light (warning)\nreflect(L, N) with L pointing toward")
    assert "\nAssumes: light vectors point from the surface to the light" in out
    assert "\nKnown problems: on the 12-repository corpus (docs/rules-policy.md): no finding" in out
    assert "\nBad (fragment shader):\n    #version 330 core\n" in out
    assert "    vec3 R = reflect(L, N);\n" in out and "    vec3 R = reflect(-L, N);\n" in out
    assert out.index("reflect(L, N);") < out.index("\nFixed:\n") < out.index("reflect(-L, N);")


def test_rules_off_by_default_run_only_where_select_names_them(tmp_path: Path) -> None:
    codes = {}
    for index, select in enumerate(("", '["SL"]', '["SL2"]', '["SL201"]')):
        folder = tmp_path / str(index)  # a folder each: configurations are cached by folder
        folder.mkdir()
        config = f"[tool.shaderlab]\nselect = {select}\n" if select else "[tool.shaderlab]\n"
        (folder / "pyproject.toml").write_text(config)
        shader = folder / "a.frag"
        shader.write_text("void main() {\n    gl_FragColor = vec4(1.0);\n}\n")
        codes[select] = {d.code for d in lint_paths([str(shader)]).diagnostics}
    assert codes == {"": set(), '["SL"]': set(), '["SL2"]': {"SL201"}, '["SL201"]': {"SL201"}}


def test_rules_command_says_a_rule_is_off_by_default(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["rules", "SL203"]) == 0
    out = capsys.readouterr().out
    assert "\nKnown problems: on the 12-repository corpus (docs/rules-policy.md): 0 TP, 15 FP" in out
    assert '\nOff by default: select = ["SL203"] in [tool.shaderlab] turns it on.\n' in out


def test_rules_command_unknown_code_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["rules", "SL999"]) == 2
    assert capsys.readouterr().err == (
        "shaderlab: error: unknown rule code 'SL999' (hint: `shaderlab rules` lists every code)\n")


def test_driver_failure_is_reported_not_raised(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text("#version 330 core\nout vec4 c;\nvoid main() {\n    c = vec4(1.0);\n}\n")
    monkeypatch.setattr(driver_rules, "DRIVER_TIMEOUT", 0.001)
    [finding] = lint_paths([str(shader)], driver=True).diagnostics
    assert (finding.code, finding.line) == ("SL803", None)
    assert finding.message == "the GL driver check failed: exceeded the CPU-time limit of 0.0 s"


def test_driver_link_message_gets_the_declarations_line(capsys: pytest.CaptureFixture[str]) -> None:
    folder = CASES / "SL801"
    assert main(["lint", "--driver", str(folder / "bad_interpolation_pair.frag")]) == 1
    out = capsys.readouterr().out
    assert (f"{folder}/bad_interpolation_pair.frag:2:14: SL801 the GL driver rejects what glslang "
            "accepted: vertex shader output `vColor' specifies no interpolation qualifier, but "
            "fragment shader input specifies flat interpolation qualifier\n") in out
