"""Run a spec's properties with Hypothesis on the GPU; every example is one batch of cases.

Runs inside the isolated child that already ran the spec's cases (``run_cases_and_properties``),
so the context and the linked program are reused and a runaway shader is still killed. Without an
example database the generated examples are first judged together (shaderlab.properties.bulk);
a second Hypothesis pass, one GPU call per example, runs only when some example fails, to find it
again and shrink it.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from hypothesis import given
from hypothesis import seed as hypothesis_seed
from hypothesis.errors import HypothesisException

from shaderlab.compare.expect import Expectations, expectations
from shaderlab.compare.results import (
    FAILED,
    PASSED,
    CaseFailure,
    PropertyFailure,
    PropertyResult,
)
from shaderlab.compare.verdict import Comparison, compare_outputs
from shaderlab.errors import SpecError
from shaderlab.execute.bind import bind_stage
from shaderlab.execute.job import ExecuteJob, ExecuteOutcome, execute_job
from shaderlab.glsl.declarations import Declarations
from shaderlab.properties import bulk
from shaderlab.properties.batches import (
    Batch,
    BatchPlan,
    Expander,
    batch_strategy,
    case_table,
    plan_batches,
)
from shaderlab.properties.checks import (
    PROPERTIES,
    Property,
    PropertyContext,
    check_needs,
    make_context,
)
from shaderlab.properties.profiles import RunSettings, resolve
from shaderlab.properties.yaml_case import case_yaml
from shaderlab.spec.cases import CaseTable, uniform_values
from shaderlab.spec.model import Spec

GL_POSITION = "gl_Position"
# A case counts as failing a property only when its error exceeds the tolerance this many times:
# the shrinker drives a failure toward the smallest error that still fails, and a case right at
# the tolerance could pass when replayed from its YAML (rounded inputs, another float order).
FAIL_MARGIN = 2.0


@dataclass(frozen=True)
class PropertyJob:
    """Everything the child needs to run the properties of one single-stage spec."""

    spec: Spec
    execute: ExecuteJob  # the cases' job: the shader's path and text; its binding is not reused
    declared: Declarations
    active_uniforms: tuple[str, ...]
    used_inputs: tuple[str, ...]
    helpers: tuple[str, ...]  # names the model reads (helper values the shader need not declare)
    run: RunSettings = field(default_factory=RunSettings)


@dataclass(frozen=True)
class Example:
    """One example evaluated: run 0's table and outputs, and the comparison that judged it."""

    comparison: Comparison
    runs: list[dict[str, np.ndarray]]
    outputs: list[dict[str, np.ndarray]]
    shown: tuple[str, ...]  # the names that define a case: drawn inputs and run 0's overrides

    @property
    def failed(self) -> bool:
        worst = max((s.worst_ratio for s in self.comparison.summaries), default=0.0)
        return worst > FAIL_MARGIN or bool(self.comparison.missing)


class Evaluator:
    """Batch -> runs -> one GPU call -> comparison. The benchmark drives it directly too."""

    def __init__(self, job: PropertyJob) -> None:
        self.job = job
        self.spec = job.spec
        stage = self.spec.stage
        outputs = {name: (v.type.shape[0] if v.type is not None and len(v.type.shape) == 1 else 1)
                   for name, v in job.declared.outputs.items() if name not in self.spec.ignore}
        self.context: PropertyContext = make_context(self.spec, outputs)
        self.declared_outputs = [*job.declared.outputs, *([GL_POSITION] if stage.value == "vertex" else [])]
        try:
            self.base = uniform_values(self.spec)
        except SpecError:  # a uniform computed from per-case inputs has no single base value
            self.base = {}

        self._expanders: dict[BatchPlan, Expander] = {}

    def plan(self, prop: Property) -> BatchPlan:
        check_needs(prop, self.context)
        plan = plan_batches(self.spec, prop.case_params, prop.example_params)
        self._expanders.setdefault(plan, Expander(self.spec, plan))
        return plan

    def example(self, prop: Property, plan: BatchPlan, batch: Batch) -> Example:
        runs, changed = self.runs(prop, plan, batch)
        shown = tuple(dict.fromkeys([name for name, _, _ in plan.drawn] + list(changed)))
        comparison, outputs = self.judge(prop, runs, batch.count, shown)
        return Example(comparison, runs, outputs, shown)

    def runs(self, prop: Property, plan: BatchPlan, batch: Batch) -> tuple[list[dict[str, np.ndarray]], tuple[str, ...]]:
        """The values of every run of a batch, and the names run 0 overrides."""
        expander = self._expanders.setdefault(plan, Expander(self.spec, plan))
        first = expander.values(batch)
        drawn_width = plan.case_width - plan.case_extra
        variants = prop.variants(self.context, first, batch.cases[:, drawn_width:], batch.example)
        runs = [first if not overrides else expander.values(batch, overrides) for overrides in variants]
        return runs, tuple(variants[0])

    def judge(self, prop: Property, runs: list[dict[str, np.ndarray]], count: int,
              shown: Sequence[str]) -> tuple[Comparison, list[dict[str, np.ndarray]]]:
        """Every run in one GPU call; run 0's outputs against the model or the other runs."""
        table = case_table(runs[0], count)
        outputs = self._execute(runs, table)
        if prop.expected is None:
            expected = expectations(self.spec, self.spec.model, table, explicit=False)
        else:
            expected = Expectations(prop.expected(self.context, runs, outputs), {}, self._shininess(runs[0]), ())
        comparison = compare_outputs(self.spec, table, expected, outputs[0], self.declared_outputs, shown, self.base)
        return comparison, outputs

    def evaluate_table(self, table: CaseTable) -> ExecuteOutcome:
        """One GPU call for a table, bound as the checker binds a spec's cases."""
        binding = bind_stage(self.spec, self.spec.stage, self.job.execute.path.rsplit("/", 1)[-1], self.job.declared,
                             self.job.active_uniforms, self.job.used_inputs, table, self.job.helpers)
        return execute_job(ExecuteJob(self.job.execute.path, self.job.execute.text, binding, table.count,
                                      self.job.execute.feed))

    def _execute(self, runs: Sequence[Mapping[str, np.ndarray]], first: CaseTable) -> list[dict[str, np.ndarray]]:
        """Every run of the example in one GPU call, split back per run."""
        count = first.count
        if len(runs) == 1:
            return [self.evaluate_table(first).outputs]
        joined = {name: np.concatenate([np.broadcast_to(r[name], (count, *r[name].shape[1:])) for r in runs])
                  for name in runs[0]}
        outcome = self.evaluate_table(case_table(joined, count * len(runs)))
        return [{name: array[k * count:(k + 1) * count] for name, array in outcome.outputs.items()}
                for k in range(len(runs))]

    def _shininess(self, values: Mapping[str, np.ndarray]) -> np.ndarray | None:
        """The specular exponent sets the float32 tolerance (pow's error grows with it)."""
        name = self.context.member(self.context.names.get("material", "material"), "shininess")
        if name not in values:
            return None
        scale = 1.0
        model = self.spec.model
        if model is not None and "shininess_scale" in model.options:
            scale = float(model.options["shininess_scale"])
        return np.asarray(values[name], dtype=np.float64).reshape(-1) * scale


class _Fails(Exception):
    """Raised inside the Hypothesis test so it shrinks; never leaves this module."""


def run_property(evaluator: Evaluator, name: str) -> PropertyResult:
    settings_ = evaluator.spec.properties
    assert settings_ is not None
    prop = PROPERTIES[name]
    plan = evaluator.plan(prop)
    examples = evaluator.job.run.examples or settings_.examples
    chosen, seed = resolve(evaluator.job.run, examples)
    calls = [0, 0]
    last: list[tuple[Batch, Example]] = []
    recording: list[Batch] | None = [] if chosen.database is None else None
    passed: set[bytes] = set()  # examples the bulk judgement cleared

    def test(batch: Batch) -> None:
        if recording is not None:
            recording.append(batch)
            return
        calls[0] += 1
        calls[1] += batch.count
        if bulk.key(batch) in passed:
            return
        result = evaluator.example(prop, plan, batch)
        if result.failed:
            last[:] = [(batch, result)]
            raise _Fails

    test.__name__ = f"property_{name}"
    test.__qualname__ = f"property_{name}"
    # Hypothesis keys the example database, and seeds a derandomized run, by the test's digest: one
    # per spec file name and property, so a checkout elsewhere draws the same examples.
    test._hypothesis_internal_add_digest = f"{evaluator.spec.path.name}:{name}".encode()  # type: ignore[attr-defined]
    runner = given(batch_strategy(plan, settings_.batch))(test)
    if seed is None:
        runner = chosen(runner)
    elif evaluator.job.run.seed is not None:  # a replay: Hypothesis' @seed leaves the database out
        runner = hypothesis_seed(seed)(chosen(runner))
    else:  # a fresh random run keeps the profile's database, and its seed is reported for replay
        runner = chosen(hypothesis_seed(seed)(runner))
    if recording is not None:
        runner()  # draws every example, judges none
        suspects = bulk.candidates(evaluator, prop, plan, recording)
        if not suspects:
            return PropertyResult(status=PASSED, examples=len(recording), cases=sum(b.count for b in recording),
                                  name=name, doc=prop.doc, seed=seed, profile=evaluator.job.run.profile)
        passed.update(bulk.key(b) for i, b in enumerate(recording) if i not in suspects)
        recording = None  # the second pass replays the same examples, for real from the first suspect
    fields = {"name": name, "doc": prop.doc, "seed": seed, "profile": evaluator.job.run.profile}
    try:
        runner()
    except _Fails:
        batch, result = last[0]
        return PropertyResult(status=FAILED, examples=calls[0], cases=calls[1],
                              failure=_failure(evaluator, prop, batch, result), **fields)  # type: ignore[arg-type]
    except HypothesisException as error:  # Flaky: the shader answered differently on a replay
        text = str(error).strip().splitlines()
        return PropertyResult(status=FAILED, examples=calls[0], cases=calls[1],
                              message=f"Hypothesis could not replay the failure: {text[0] if text else error}",
                              **fields)  # type: ignore[arg-type]
    return PropertyResult(status=PASSED, examples=calls[0], cases=calls[1], **fields)  # type: ignore[arg-type]


def _failure(evaluator: Evaluator, prop: Property, batch: Batch, result: Example) -> PropertyFailure:
    """The worst failing case of the shrunk batch, as the report shows it and as YAML."""
    case: CaseFailure = result.comparison.failures[0] if result.comparison.failures else _missing(result)
    if prop.expected is not None:  # the lighting-term hints explain differences from a model only
        case = replace(case, explanation=None)
    if prop.name == "finite":  # no value is expected, only a finite one (not the NaN-zeroed output)
        case = replace(case, expected=[])
    index = int(case.case.rsplit(" ", 1)[-1]) - 1 if case.case.startswith("case ") else 0
    values = {name: result.runs[0][name][index] for name in result.shown}
    values = {name: v for name, v in values.items() if not _is_base(evaluator.base, name, v)}
    expect = None
    if prop.expected is not None and case.expected and not _reference_fails(evaluator, result, index):
        expect = {case.output: case.expected}
    title = f"found by property '{prop.name}'"
    return PropertyFailure(case, batch.count, case_yaml(title, values, expect))


def _missing(result: Example) -> CaseFailure:
    names = ", ".join(result.comparison.missing)
    return CaseFailure("case 1", None, names, {}, [], [], 0.0, 0.0, False,
                       f"the shader does not write {names}")


def _is_base(base: Mapping[str, np.ndarray], name: str, value: np.ndarray) -> bool:
    return name in base and np.array_equal(np.asarray(base[name]).reshape(-1), np.asarray(value).reshape(-1))


def _reference_fails(evaluator: Evaluator, result: Example, index: int) -> bool:
    """With a model, a pasted case needs no ``expect:`` when the reference already rejects it."""
    spec = evaluator.spec
    if spec.model is None:
        return False
    single = {name: array[index:index + 1] for name, array in result.runs[0].items()}
    table = case_table(single, 1)
    expected = expectations(spec, spec.model, table, explicit=False)
    outputs = {name: array[index:index + 1] for name, array in result.outputs[0].items()}
    comparison = compare_outputs(spec, table, expected, outputs, evaluator.declared_outputs, (), {})
    return bool(comparison.failed.any())


def run_properties(job: PropertyJob) -> tuple[PropertyResult, ...]:
    settings_ = job.spec.properties
    if settings_ is None:
        return ()
    evaluator = Evaluator(job)
    return tuple(run_property(evaluator, name) for name in settings_.checks)


@dataclass(frozen=True)
class CasesAndProperties:
    execute: ExecuteJob
    properties: PropertyJob


def run_cases_and_properties(job: CasesAndProperties) -> tuple[ExecuteOutcome, tuple[PropertyResult, ...]]:
    """The child's work for a spec with properties: its cases, then every property."""
    outcome = execute_job(job.execute)
    return outcome, run_properties(job.properties)
