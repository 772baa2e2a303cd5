"""The bulk judgement expands all examples at once: its runs must be each example's own runs,
row for row, and its suspects the examples a judgement one by one finds failing."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import moderngl
import numpy as np
import pytest

from shaderlab.compare.expect import expectations
from shaderlab.compile import declare, find_compiler, reflect
from shaderlab.execute.bind import bind_stage
from shaderlab.execute.job import ExecuteJob
from shaderlab.execute.passthrough import fragment_inputs
from shaderlab.glsl.stages import Stage
from shaderlab.properties import bulk
from shaderlab.properties.checks import PROPERTIES
from shaderlab.properties.generate import draw_examples
from shaderlab.properties.runner import Evaluator, PropertyJob
from shaderlab.spec import load_spec
from shaderlab.spec.cases import build_cases
from shaderlab.spec.model import PropertySettings

SPECS = Path(__file__).resolve().parent.parent / "shader_specs"
WRONG = Path(__file__).parent / "student_shaders" / "wrong"


def _evaluator(spec_path: Path, name: str, shader: Path | None = None) -> Evaluator:
    spec = load_spec(spec_path)
    spec = replace(spec, properties=PropertySettings(line=1, checks=(name,), check_lines={name: 1}, examples=12,
                                                     batch=32))
    stage, path = next(iter(spec.shaders.items()))
    path = shader or path
    compiler = find_compiler()
    declared = declare(compiler, stage, path)
    active = reflect(compiler, [(stage, path)]).uniforms
    table = build_cases(spec, 1, 0)
    helpers = expectations(spec, spec.model, table).model_inputs if spec.model is not None else ()
    # The fragment inputs the generated vertex shader feeds, as the checker sends them to its child.
    text = path.read_text(encoding="utf-8")
    binding = bind_stage(spec, stage, path.name, declared, active, declared.used_inputs(), table, helpers)
    feed = fragment_inputs(text, binding.inputs, binding.input_vars) if stage is Stage.FRAGMENT else None
    job = ExecuteJob(str(path), text, binding, 0, feed)
    return Evaluator(PropertyJob(spec, job, declared, tuple(active), tuple(declared.used_inputs()), helpers))


@pytest.mark.parametrize(("spec", "name"), [("phong_fragment.yaml", "diffuse_linear"),
                                            ("phong_fragment.yaml", "normal_length"),
                                            ("gouraud_vertex.yaml", "rigid_motion"),
                                            ("gouraud_vertex.yaml", "light_behind")])
def test_the_runs_of_all_examples_are_each_examples_runs(spec: str, name: str) -> None:
    evaluator = _evaluator(SPECS / spec, name)
    prop = PROPERTIES[name]
    plan = evaluator.plan(prop)
    batches = [d.batch for d in draw_examples(plan, 32, 12, f"{spec}:{name}", None)]
    joined = bulk.runs_of(evaluator, prop, plan, batches)
    start = 0
    for batch in batches:
        own, _ = evaluator.runs(prop, plan, batch)
        assert len(own) == len(joined)
        for together, alone in zip(joined, own):
            assert set(together) == set(alone)
            for value, array in alone.items():
                rows = np.broadcast_to(array, (batch.count, *array.shape[1:]))
                np.testing.assert_array_equal(together[value][start:start + batch.count] if together[value].shape[0] > 1
                                              else np.broadcast_to(together[value], rows.shape), rows, err_msg=value)
        start += batch.count


def test_the_suspects_are_the_examples_that_fail_alone(gl_context: moderngl.Context) -> None:
    evaluator = _evaluator(SPECS / "phong_fragment.yaml", "light_behind",
                           WRONG / "phong_light_position_as_direction.frag")
    prop = PROPERTIES["light_behind"]
    plan = evaluator.plan(prop)
    batches = [d.batch for d in draw_examples(plan, 32, 12, "phong_fragment.yaml:light_behind", None)]
    suspects = bulk.candidates(evaluator, prop, plan, batches)
    alone = {i for i, b in enumerate(batches) if evaluator.example(prop, plan, b).comparison.failed.any()}
    assert suspects == alone and 0 < len(alone) < len(batches)



def test_examples_are_judged_together_only_with_the_same_largest_exponent() -> None:
    evaluator = _evaluator(SPECS / "phong_fragment.yaml", "reference")
    counts = np.array([2, 3, 1, 2])
    exponents = np.array([8.0, 100.0, 8.0, 8.0, 8.0, 100.0, 8.0, 5.0])  # largest per example: 100, 8, 100, 8
    groups = bulk._tolerance_groups(evaluator, {"material.shininess": exponents}, counts)
    assert sorted(groups) == [[0, 2], [1, 3]]
    assert bulk._tolerance_groups(evaluator, {"material.shininess": np.array([[8.0]])}, counts) == [[0, 1, 2, 3]]
    assert bulk._tolerance_groups(evaluator, {}, counts) == [[0, 1, 2, 3]]
