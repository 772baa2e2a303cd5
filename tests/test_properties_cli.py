"""`shaderlab check` with properties: --examples, --profile, --seed, and the paste-able report."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from cli_helpers import check

ROOT = Path(__file__).resolve().parent.parent
PHONG = ROOT / "shader_specs" / "phong_fragment.yaml"
NO_NORMALIZE = Path(__file__).parent / "student_shaders" / "wrong" / "phong_no_normalize.frag"


@pytest.fixture(autouse=True)
def _at_the_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)


def _only(tmp_path: Path, checks: list[str]) -> Path:
    data = yaml.safe_load(PHONG.read_text(encoding="utf-8"))
    data["fragment"] = str(ROOT / "shaders" / "phong.frag")
    data["properties"] = {"examples": 10, "check": checks}
    path = tmp_path / "phong_fragment.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def test_examples_sets_how_many_and_zero_skips(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = check(capsys, str(PHONG), "--examples", "3")
    assert code == 0
    assert out.splitlines()[0] == ("PASS shader_specs/phong_fragment.yaml (shaders/phong.frag, model phong; "
                                   "6 properties, 18 examples): 262 cases")
    code, out, _ = check(capsys, str(PHONG), "--examples", "0")
    assert code == 0 and "propert" not in out.splitlines()[0]


def test_an_unknown_profile_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = check(capsys, str(PHONG), "--profile", "shaderlab-devv")
    assert code == 2 and out == ""
    assert err.strip() == "shaderlab: error: unknown profile 'shaderlab-devv' (hint: did you mean 'shaderlab-dev'?)"


def test_a_failing_property_prints_the_minimal_case_as_yaml(capsys: pytest.CaptureFixture[str],
                                                             tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("CI", raising=False)  # outside CI the default is shaderlab's own profile
    spec = _only(tmp_path, ["normal_length"])
    code, out, _ = check(capsys, str(spec), "--shader", f"fragment={NO_NORMALIZE}", "--samples", "0")
    assert code == 1
    lines = out.splitlines()
    assert lines[0].endswith("wrong output: 2 of 6 cases differ from the reference")
    start = next(i for i, line in enumerate(lines) if line.startswith("  property normal_length: FAILED ("))
    assert lines[start].endswith(", profile shaderlab-ci): normalizing the normal input does not change the output")
    assert lines[start + 1] == "    minimal case (shrunk to 1 case):"
    assert lines[start + 2].startswith("      varyingVertPos = [")
    paste = lines.index(f"    to keep it as a case, paste under 'cases:' in {spec}:")
    assert lines[paste + 1] == "      - name: \"found by property 'normal_length'\""
    pasted = yaml.safe_load("\n".join(line[4:] for line in lines[paste + 1:paste + 4]))
    assert set(pasted[0]) == {"name", "varyingVertPos", "varyingNormal"}


def test_a_seed_replays_and_is_printed(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    spec = _only(tmp_path, ["normal_length"])
    monkeypatch.chdir(tmp_path)
    reports = []
    for _ in range(2):
        code, out, _ = check(capsys, str(spec), "--shader", f"fragment={NO_NORMALIZE}", "--samples", "0",
                             "--profile", "shaderlab-dev", "--seed", "4", "--format", "json")
        assert code == 1
        reports.append(json.loads(out)["results"][0]["properties"][0])
    assert reports[0]["seed"] == 4 and reports[0]["profile"] == "shaderlab-dev"
    assert reports[0]["failure"]["batch"] == 1
    assert reports[0]["failure"]["yaml"].startswith("  - name: \"found by property 'normal_length'\"\n")
    assert reports[0] == reports[1]


def test_json_reports_non_finite_outputs_as_strings(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    student = Path(__file__).parent / "student_shaders" / "wrong" / "phong_missing_max_spec.frag"
    code, out, _ = check(capsys, str(_only(tmp_path, ["finite"])), "--shader", f"fragment={student}",
                         "--examples", "3", "--format", "json")
    assert code == 1
    result = json.loads(out)["results"][0]
    assert result["failures"][0]["error"] == "inf"
    finite = next(p for p in result["properties"] if p["name"] == "finite")
    assert finite["failure"]["case"]["actual"][:3] == ["nan", "nan", "nan"]
    assert finite["failure"]["case"]["nonfinite"] is True
