"""Property runs on the real GPU: correct shaders pass every property, each wrong shader fails
the property that names its mistake with a batch shrunk to one case, and that case, pasted into
the spec as YAML, really fails ``check_spec``."""
from __future__ import annotations

from pathlib import Path

import moderngl
import numpy as np
import pytest
import yaml

from shaderlab.check.run import CheckOptions, check_spec
from shaderlab.compare.results import PropertyResult, SpecResult
from shaderlab.glsl.stages import Stage

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "shader_specs"
WRONG = Path(__file__).parent / "student_shaders" / "wrong"
EXTRA = Path(__file__).parent / "property_shaders"
PHONG = SPECS / "phong_fragment.yaml"
BLINN = SPECS / "blinn_phong_fragment.yaml"
GOURAUD = SPECS / "gouraud_vertex.yaml"
IN_PROCESS = CheckOptions(isolate=False)


def _stage(spec: Path) -> str:
    return "vertex" if "vertex" in spec.name else "fragment"


def _spec_copy(tmp_path: Path, base: Path, checks: list[str], examples: int = 20, *,
               model: bool = True, **settings: object) -> Path:
    """The shipped spec with absolute paths and its own ``properties:``."""
    data = yaml.safe_load(base.read_text(encoding="utf-8"))
    stage = _stage(base)
    data[stage] = str((base.parent / data[stage]).resolve())
    data["properties"] = {"examples": examples, "check": checks, **settings}
    if not model:
        for key in ("model", "options"):
            data.pop(key, None)
    path = tmp_path / f"{base.stem}_{'_'.join(checks)}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def _check(spec: Path, shader: Path | None = None, options: CheckOptions = IN_PROCESS) -> SpecResult:
    overrides = {Stage(_stage(spec)): shader} if shader is not None else {}
    return check_spec(spec, overrides, options)


def _property(result: SpecResult, name: str) -> PropertyResult:
    return next(p for p in result.properties if p.name == name)


def _replay(spec: Path, prop: PropertyResult, shader: Path, tmp_path: Path) -> SpecResult:
    """Paste the printed case under 'cases:' (and nothing sampled, no properties) and check again."""
    assert prop.failure is not None
    data = yaml.safe_load(spec.read_text(encoding="utf-8"))
    data["cases"] = yaml.safe_load(prop.failure.yaml)
    data["samples"] = 0
    data.pop("properties")
    path = tmp_path / f"{spec.stem}_replay.yaml"  # keeps the stage in the name, for _stage
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return _check(path, shader)


@pytest.mark.parametrize("spec", [PHONG, BLINN, GOURAUD], ids=lambda p: p.stem)
def test_shipped_specs_hold_every_property_with_their_own_shader(spec: Path, gl_context: moderngl.Context) -> None:
    result = _check(spec)
    assert result.status == "passed", result.message
    assert len(result.properties) == 6
    assert all(p.passed and p.examples == 25 and p.failure is None for p in result.properties)
    assert all(p.cases > 25 for p in result.properties)  # batches, not single cases


# The corpus' correct files hold every property too: tests/test_shipped_specs.py checks them with
# these specs, whose verdict includes the properties.


FAILS = [  # (spec, shader, the property its mistake breaks)
    (PHONG, WRONG / "phong_no_global_ambient.frag", "reference"),
    (PHONG, WRONG / "phong_missing_max_spec.frag", "finite"),
    (PHONG, WRONG / "phong_light_position_as_direction.frag", "light_behind"),
    (PHONG, WRONG / "phong_no_global_ambient.frag", "lights_off"),
    (PHONG, EXTRA / "phong_clamped_color.frag", "diffuse_linear"),
    (PHONG, WRONG / "phong_no_normalize.frag", "normal_length"),
    (BLINN, WRONG / "blinn_phong_no_normalize.frag", "normal_length"),
    (GOURAUD, WRONG / "gouraud_untransformed_normal.vert", "light_behind"),
    (GOURAUD, WRONG / "gouraud_object_space_light.vert", "rigid_motion"),
    (GOURAUD, WRONG / "gouraud_no_global_ambient.vert", "lights_off"),
]


@pytest.mark.parametrize(("spec", "shader", "name"), FAILS, ids=lambda v: v.name if isinstance(v, Path) else v)
def test_a_wrong_shader_fails_its_property_with_one_case_that_replays(
        spec: Path, shader: Path, name: str, tmp_path: Path, gl_context: moderngl.Context) -> None:
    copy = _spec_copy(tmp_path, spec, [name])
    result = _check(copy, shader)
    prop = _property(result, name)
    assert result.status == "failed" and prop.status == "failed"
    assert prop.failure is not None
    assert prop.failure.batch == 1  # shrunk to the one failing case
    assert prop.failure.case.inputs  # the case's inputs are printed
    assert prop.failure.yaml.startswith(f"  - name: \"found by property '{name}'\"\n")
    replay = _replay(copy, prop, shader, tmp_path)
    assert replay.status == "failed" and (replay.cases, replay.failed_cases) == (1, 1), replay.message


def test_clean_shaders_pass_the_properties_their_mistaken_copies_fail(gl_context: moderngl.Context,
                                                                      tmp_path: Path) -> None:
    """The other side of FAILS: each property listed there holds for the shipped shader."""
    for spec in (PHONG, GOURAUD):
        names = sorted({name for s, _, name in FAILS if s == spec})
        result = _check(_spec_copy(tmp_path, spec, names, examples=10))
        assert [(p.name, p.status) for p in result.properties] == [(n, "passed") for n in names]


def test_model_free_properties_check_a_custom_shader_against_its_own_gate(gl_context: moderngl.Context,
                                                                           tmp_path: Path) -> None:
    """Without a model, ``specular_gate: true`` says the shader gates its highlight on N.L: the
    gated shader holds; the lecture's ungated Phong shows a highlight from a light behind."""
    checks = ["finite", "light_behind", "lights_off", "diffuse_linear", "normal_length"]
    spec = _spec_copy(tmp_path, PHONG, checks, model=False, specular_gate=True)
    gated = _check(spec, EXTRA / "phong_gated_specular.frag")
    assert gated.model is None
    assert [p.status for p in gated.properties] == ["passed"] * 5, [p.failure for p in gated.properties]
    ungated = _check(spec)
    assert [p.name for p in ungated.properties if not p.passed] == ["light_behind"]
    prop = _property(ungated, "light_behind")
    assert prop.failure is not None and prop.failure.batch == 1
    assert "    expect:\n      fragColor: [" in prop.failure.yaml  # no model: the case says what to expect
    assert ungated.reason == "property failed"
    assert ungated.message.startswith("property 'light_behind' fails: fragColor = [")
    replay = _replay(spec, prop, ROOT / "shaders" / "phong.frag", tmp_path)
    assert replay.status == "failed" and replay.failed_cases == 1


def test_derandomized_runs_repeat_exactly(gl_context: moderngl.Context, tmp_path: Path,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("CI", raising=False)  # outside CI the default is shaderlab's own profile
    monkeypatch.chdir(tmp_path)
    spec = _spec_copy(tmp_path, PHONG, ["normal_length"])
    first, second = (_property(_check(spec, WRONG / "phong_no_normalize.frag"), "normal_length") for _ in range(2))
    assert first.seed is None and first.profile == "shaderlab-ci"
    assert first == second
    assert not (tmp_path / ".hypothesis").exists()  # the shrinker's database was in memory


def test_a_seed_replays_a_random_run(gl_context: moderngl.Context, tmp_path: Path,
                                     monkeypatch: pytest.MonkeyPatch) -> None:
    spec = _spec_copy(tmp_path, PHONG, ["light_behind"])
    shader = WRONG / "phong_light_position_as_direction.frag"
    runs = []
    for index in range(2):  # each run in a fresh folder: the dev profile's database starts empty
        (tmp_path / str(index)).mkdir()
        monkeypatch.chdir(tmp_path / str(index))
        runs.append(_property(_check(spec, shader, CheckOptions(isolate=False, profile="shaderlab-dev", seed=11)),
                              "light_behind"))
    assert runs[0].seed == 11 and runs[0].status == "failed"
    assert runs[0] == runs[1]
    assert not (tmp_path / "0" / ".hypothesis").exists()  # a replay leaves the database alone


def test_a_random_run_reports_its_seed_and_remembers_its_failure(gl_context: moderngl.Context, tmp_path: Path,
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    spec = _spec_copy(tmp_path, PHONG, ["normal_length"], examples=10)
    dev = CheckOptions(isolate=False, profile="shaderlab-dev")
    found = _property(_check(spec, WRONG / "phong_no_normalize.frag", dev), "normal_length")
    assert found.status == "failed" and isinstance(found.seed, int)
    assert any((tmp_path / ".hypothesis" / "examples").iterdir())
    replayed = _property(_check(spec, WRONG / "phong_no_normalize.frag",
                                CheckOptions(isolate=False, profile="shaderlab-dev", seed=found.seed)),
                         "normal_length")
    assert replayed.failure == found.failure


def _count_gpu_calls(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    from shaderlab.properties import runner

    calls: list[int] = []
    real = runner.execute_job
    monkeypatch.setattr(runner, "execute_job", lambda job: calls.append(job.count) or real(job))
    return calls


def test_a_passing_property_judges_all_its_examples_in_one_gpu_call(
        gl_context: moderngl.Context, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _count_gpu_calls(monkeypatch)
    prop = _property(_check(_spec_copy(tmp_path, PHONG, ["light_behind"], examples=30)), "light_behind")
    assert prop.passed and prop.examples == 30
    # The spec's own cases, then every example's two runs (light behind; and with its diffuse off).
    assert len(calls) == 2 and calls[1] == 2 * prop.cases


def test_with_a_database_a_stored_failure_is_replayed_first(gl_context: moderngl.Context, tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    spec = _spec_copy(tmp_path, PHONG, ["light_behind"], examples=8)
    shader = WRONG / "phong_light_position_as_direction.frag"
    dev = CheckOptions(isolate=False, profile="shaderlab-dev")
    found = _property(_check(spec, shader, dev), "light_behind")
    assert found.status == "failed" and found.failure is not None
    calls = _count_gpu_calls(monkeypatch)
    again = _property(_check(spec, shader, dev), "light_behind")
    # The spec's cases, then the stored minimal example once: nothing drawn, nothing shrunk.
    assert len(calls) == 2 and calls[1] == 2 * found.failure.batch
    assert (again.examples, again.failure) == (1, found.failure)


def test_with_a_database_a_passing_run_is_judged_in_bulk_too(gl_context: moderngl.Context, tmp_path: Path,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    calls = _count_gpu_calls(monkeypatch)
    result = _check(_spec_copy(tmp_path, PHONG, ["light_behind"], examples=8), None,
                    CheckOptions(isolate=False, profile="shaderlab-dev"))
    prop = _property(result, "light_behind")
    assert prop.passed and prop.examples == 8
    assert len(calls) == 2 and calls[1] == 2 * prop.cases
    assert not (tmp_path / ".hypothesis").exists()  # nothing failed: nothing stored


def test_only_the_first_failing_example_and_its_shrink_steps_run_alone(
        gl_context: moderngl.Context, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from shaderlab.properties import bulk
    from shaderlab.properties.generate import key
    from shaderlab.properties.runner import Evaluator

    judged: list[tuple[list[bytes], set[int]]] = []
    evaluated: list[bytes] = []
    candidates, example = bulk.candidates, Evaluator.example

    def recording_candidates(evaluator, prop, plan, batches):  # type: ignore[no-untyped-def]
        found = candidates(evaluator, prop, plan, batches)
        judged.append(([key(b) for b in batches], found))
        return found

    def recording_example(self, prop, plan, batch):  # type: ignore[no-untyped-def]
        evaluated.append(key(batch))
        return example(self, prop, plan, batch)

    monkeypatch.setattr(bulk, "candidates", recording_candidates)
    monkeypatch.setattr(Evaluator, "example", recording_example)
    calls = _count_gpu_calls(monkeypatch)
    spec = _spec_copy(tmp_path, PHONG, ["light_behind"])
    prop = _property(_check(spec, WRONG / "phong_light_position_as_direction.frag"), "light_behind")
    assert prop.status == "failed" and prop.failure is not None and prop.failure.batch == 1
    (keys, suspects), = judged
    first = min(suspects)
    assert evaluated[0] == keys[first]  # every example before it passed in the bulk judgement
    assert len(evaluated) == len(set(evaluated))  # a batch the shrinker retries is looked up, not run again
    # One GPU call for the cases, one for the bulk, then one per example judged on its own.
    assert len(calls) == 2 + len(evaluated)
    assert prop.examples == len(set(keys[:first]) | set(evaluated))  # distinct examples, each counted once


def test_a_passing_run_never_loads_hypothesis(tmp_path: Path) -> None:
    import subprocess
    import sys

    script = ("import sys\n"
              "from pathlib import Path\n"
              "from shaderlab.check.run import CheckOptions, check_spec\n"
              f"result = check_spec(Path({str(PHONG)!r}), options=CheckOptions(isolate=False))\n"
              "assert result.passed and len(result.properties) == 6, result.message\n"
              "print(sorted(m for m in sys.modules if m.split('.')[0] == 'hypothesis'))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, check=False)
    assert (done.returncode, done.stdout, done.stderr) == (0, "[]\n", "")


def test_properties_run_in_the_isolated_child(gl_context: moderngl.Context, tmp_path: Path) -> None:
    spec = _spec_copy(tmp_path, PHONG, ["reference", "normal_length"], examples=5)
    result = _check(spec, WRONG / "phong_no_normalize.frag", CheckOptions())
    assert [p.status for p in result.properties] == ["failed", "failed"]
    assert result.reason == "wrong output"  # the spec's own cases fail first; properties add the minimal case
    assert all(p.failure is not None and p.failure.batch == 1 for p in result.properties)


def test_examples_zero_skips_the_properties(gl_context: moderngl.Context) -> None:
    result = _check(PHONG, None, CheckOptions(isolate=False, examples=0))
    assert result.passed and result.properties == ()


def test_with_ci_set_hypothesis_own_ci_profile_is_the_default(gl_context: moderngl.Context, tmp_path: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    from shaderlab.properties.profiles import default_profile

    monkeypatch.setenv("CI", "true")
    assert default_profile() == "ci"
    prop = _property(_check(_spec_copy(tmp_path, PHONG, ["finite"], examples=5)), "finite")
    assert (prop.profile, prop.seed, prop.passed) == ("ci", None, True)  # derandomized: no seed to print
    monkeypatch.delenv("CI")
    assert default_profile() == "shaderlab-ci"


def test_a_property_the_spec_cannot_run_is_an_error_at_its_line(gl_context: moderngl.Context, tmp_path: Path) -> None:
    from shaderlab.errors import SpecError

    spec = _spec_copy(tmp_path, PHONG, ["normal_length"], names={"normal": "myNormal"})
    line = next(i for i, text in enumerate(spec.read_text(encoding="utf-8").splitlines(), 1) if "- normal_length" in text)
    with pytest.raises(SpecError) as caught:
        _check(spec, None, CheckOptions())  # raised in the isolated child, re-raised here
    assert str(caught.value) == (
        f"{spec}:{line}: property 'normal_length' needs a value for 'myNormal', the spec has none "
        "(hint: set it under 'uniforms:'/'inputs:', or name yours under 'properties: {names: {...}}')")


def test_the_same_spec_elsewhere_draws_the_same_examples(gl_context: moderngl.Context, tmp_path: Path) -> None:
    results = []
    for folder in ("a", "b/c"):
        (tmp_path / folder).mkdir(parents=True)
        results.append(_property(_check(_spec_copy(tmp_path / folder, PHONG, ["finite"])), "finite"))
    assert results[0] == results[1]
    # The file name does count: another name draws other batches (so the check above can fail).
    renamed = _spec_copy(tmp_path / "a", PHONG, ["finite"]).rename(tmp_path / "a" / "other_fragment.yaml")
    assert _property(_check(renamed), "finite").cases != results[0].cases


def test_the_pasted_case_of_a_failing_example_takes_its_own_row_of_every_value() -> None:
    from shaderlab.properties.runner import _row

    shared = np.zeros((1, 4, 4))  # a uniform every case of the run shares: one row
    assert _row(shared, 5).shape == (1, 4, 4)  # it was empty past case 1, and the check crashed
    per_case = np.arange(6.0).reshape(6, 1)
    assert _row(per_case, 4).tolist() == [[4.0]]
