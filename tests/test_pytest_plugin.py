"""The pytest plugin, run for real in a fresh pytest process (pytester) on copies of shipped specs."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
WRONG = Path(__file__).parent / "student_shaders" / "wrong"


def _copy_spec(pytester: pytest.Pytester, name: str) -> Path:
    """A shipped spec in the sandbox, its shader path made absolute."""
    text = (ROOT / "shader_specs" / name).read_text(encoding="utf-8")
    text = text.replace("../shaders/", f"{ROOT / 'shaders'}/")
    folder = pytester.path / "specs"
    folder.mkdir(exist_ok=True)
    target = folder / name
    target.write_text(text, encoding="utf-8")
    return target


def test_each_case_is_an_item_and_a_correct_shader_passes(pytester: pytest.Pytester) -> None:
    _copy_spec(pytester, "phong_fragment.yaml")
    result = pytester.runpytest_subprocess("specs", "-v", "-p", "no:cacheprovider")
    result.assert_outcomes(passed=13)  # 6 cases, the sampled cases and 6 properties
    result.stdout.fnmatch_lines(["*phong_fragment.yaml::head-on light and viewer PASSED*",
                                 "*phong_fragment.yaml::sampled cases PASSED*",
                                 "*phong_fragment.yaml::property reference PASSED*"])


def test_a_failure_reads_like_the_check_report(pytester: pytest.Pytester) -> None:
    _copy_spec(pytester, "phong_fragment.yaml")
    student = WRONG / "phong_no_normalize.frag"
    junit = pytester.path / "junit.xml"
    result = pytester.runpytest_subprocess("specs", "--shaderlab-shader", f"fragment={student}",
                                           f"--junitxml={junit}", "-p", "no:cacheprovider")
    assert result.ret == 1
    result.stdout.fnmatch_lines([
        "*case 'interpolated normal of length 0.5' (*phong_fragment.yaml:43):",
        "*expected fragColor = *", "*actual   fragColor = *",
    ])
    assert "Traceback" not in result.stdout.str()
    assert "shaderlab/" not in result.stdout.str().split("short test summary")[0].replace(str(ROOT), "")
    assert junit.read_text(encoding="utf-8").count("<failure") >= 3


def test_k_and_x_select_and_stop(pytester: pytest.Pytester) -> None:
    _copy_spec(pytester, "phong_fragment.yaml")
    result = pytester.runpytest_subprocess("specs", "-k", "mirror", "-p", "no:cacheprovider")
    result.assert_outcomes(passed=1, deselected=12)
    student = WRONG / "phong_no_global_ambient.frag"
    result = pytester.runpytest_subprocess("specs", "-x", "--shaderlab-shader", f"fragment={student}",
                                           "-p", "no:cacheprovider")
    result.assert_outcomes(failed=1)


def test_a_bad_spec_is_one_failing_item_with_its_error(pytester: pytest.Pytester) -> None:
    folder = pytester.path / "specs"
    folder.mkdir()
    shutil.copy(Path(__file__).parent / "spec_cases" / "bad" / "unknown_model.yaml", folder / "bad.yaml")
    (folder / "other.yaml").write_text("name: not a spec\nitems: [1, 2]\n", encoding="utf-8")
    result = pytester.runpytest_subprocess("specs", "-p", "no:cacheprovider")
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines(["*bad.yaml:3: unknown model 'phongg' (hint: did you mean 'phong'?*"])


def test_xdist_runs_spec_items_in_parallel(pytester: pytest.Pytester) -> None:
    _copy_spec(pytester, "phong_fragment.yaml")
    _copy_spec(pytester, "gouraud_vertex.yaml")
    result = pytester.runpytest_subprocess("specs", "-n", "2", "--dist", "loadfile", "-p", "no:cacheprovider")
    result.assert_outcomes(passed=24)


UNIT_NORMALS_ONLY = """fragment: {shader}
model: phong
uniforms:
  globalAmbient: [0.3, 0.3, 0.3, 1.0]
  light: {{ambient: [0.15, 0.1, 0.05, 1.0], diffuse: [1.0, 0.9, 0.7, 1.0], specular: [0.6, 0.8, 1.0, 1.0],
          position: [5.0, 2.0, 2.0]}}
  material: gold
inputs:
  varyingLightDir: "light.position - varyingVertPos"
  varyingVertPos: [0.0, 0.0, -4.0]
  varyingNormal: [0.0, 0.0, 1.0]
samples: 0
cases:
  - {{name: head-on, varyingVertPos: [0.0, 0.0, -4.0], varyingNormal: [0.0, 0.0, 1.0]}}
  - {{name: tilted, varyingVertPos: [1.0, -0.5, -5.0], varyingNormal: [0.0, 0.6, 0.8]}}
properties:
  examples: 20
  check: [normal_length]
"""


def test_a_shader_that_fails_only_a_property_fails_that_item(pytester: pytest.Pytester) -> None:
    """Unit normals in every case, so a shader that never normalizes passes them, and the
    normal_length property fails it: pytest fails that item, as shaderlab check exits 1."""
    folder = pytester.path / "specs"
    folder.mkdir()
    (folder / "spec.yaml").write_text(UNIT_NORMALS_ONLY.format(shader=WRONG / "phong_no_normalize.frag"))
    result = pytester.runpytest_subprocess("specs", "-v", "-p", "no:cacheprovider")
    assert result.ret == 1
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines(["*spec.yaml::property normal_length FAILED*",
                                 "*property normal_length: FAILED*"])
    assert "Traceback" not in result.stdout.str()


def test_a_spec_the_loader_cannot_handle_does_not_stop_collection(pytester: pytest.Pytester) -> None:
    folder = pytester.path / "specs"
    folder.mkdir()
    shutil.copy(Path(__file__).parent / "spec_cases" / "bad" / "alias_bomb.yaml", folder / "bomb.yaml")
    _copy_spec(pytester, "flat_fragment.yaml")
    result = pytester.runpytest_subprocess("specs", "-p", "no:cacheprovider", timeout=120)
    result.stdout.fnmatch_lines(["*bomb.yaml:8: the spec expands to more than 100,000 values*"])
    outcomes = result.parseoutcomes()
    assert outcomes["failed"] == 1 and outcomes["passed"] >= 2


def test_a_failing_case_of_an_own_interface_spec_names_the_cause(pytester: pytest.Pytester) -> None:
    course = Path(__file__).parent / "data" / "own_interface"
    folder = pytester.path / "specs"
    folder.mkdir()
    for name in ("gouraud_vertex.yaml", "lit_fragment.yaml", "gouraud.vert", "lit.frag"):
        shutil.copy(course / name, folder / name)
    students = course / "class"
    result = pytester.runpytest_subprocess(
        "specs", "-p", "no:cacheprovider",
        "--shaderlab-shader", f"vertex={students / 'renamed_uniform' / 'gouraud.vert'}",
        "--shaderlab-shader", f"fragment={students / 'no_gate' / 'lit.frag'}")
    assert result.ret == 1
    result.stdout.fnmatch_lines([
        "*gouraud_vertex.yaml:29: SPEC004 the spec sets 'uLamp' (*) for the reference model, but gouraud.vert "
        "does not declare it*(the shader declares 'uLight': renamed?)",
        "*likely cause: the specular term is not gated*",
    ])
