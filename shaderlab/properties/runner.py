"""Run a spec's properties on the GPU; every example is one batch of cases.

Runs inside the isolated child that already ran the spec's cases (``run_cases_and_properties``),
so the context and the linked program are reused and a runaway shader is still killed. A
property's examples are drawn first (shaderlab.properties.generate) and judged together
(shaderlab.properties.bulk); only when one fails is Hypothesis loaded, to shrink it one GPU call
per step (shaderlab.properties.shrink).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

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
from shaderlab.properties.choices import Choices, with_one_row
from shaderlab.properties.generate import Drawn, draw_examples, key
from shaderlab.properties.profiles import (
    SHRINK_FIRST,
    SHRINK_NONE,
    RunSettings,
    draw_seed,
    stores_failures,
)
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
        self.expander(plan)
        return plan

    def expander(self, plan: BatchPlan) -> Expander:
        return self._expanders.setdefault(plan, Expander(self.spec, plan))

    def example(self, prop: Property, plan: BatchPlan, batch: Batch) -> Example:
        runs, changed = self.runs(prop, plan, batch)
        shown = tuple(dict.fromkeys([name for name, _, _ in plan.drawn] + list(changed)))
        comparison, outputs = self.judge(prop, runs, batch.count, shown)
        return Example(comparison, runs, outputs, shown)

    def runs(self, prop: Property, plan: BatchPlan, batch: Batch) -> tuple[list[dict[str, np.ndarray]], tuple[str, ...]]:
        """The values of every run of a batch, and the names run 0 overrides."""
        expander = self.expander(plan)
        first = expander.values(batch)
        drawn_width = plan.case_width - plan.case_extra
        variants = prop.variants(self.context, first, batch.cases[:, drawn_width:], batch.example)
        runs = [first if not overrides else expander.values(batch, overrides, first) for overrides in variants]
        return runs, tuple(variants[0])

    def judge(self, prop: Property, runs: list[dict[str, np.ndarray]], count: int,
              shown: Sequence[str]) -> tuple[Comparison, list[dict[str, np.ndarray]]]:
        """Every run in one GPU call; run 0's outputs against the model or the other runs."""
        table = case_table(runs[0], count)
        outputs = self._execute(runs, table)
        if prop.expected is None:
            expected = expectations(self.spec, self.spec.model, table, explicit=False, slips=False)
        else:
            expected = Expectations(prop.expected(self.context, runs, outputs), {}, self.shininess(runs[0]), ())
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
        joined = {name: _joined([r[name] for r in runs], count) for name in runs[0]}
        outcome = self.evaluate_table(case_table(joined, count * len(runs)))
        return [{name: array[k * count:(k + 1) * count] for name, array in outcome.outputs.items()}
                for k in range(len(runs))]

    def shininess(self, values: Mapping[str, np.ndarray]) -> np.ndarray | None:
        """The specular exponent sets the float32 tolerance (pow's error grows with it)."""
        name = self.context.member(self.context.names.get("material", "material"), "shininess")
        if name not in values:
            return None
        scale = 1.0
        model = self.spec.model
        if model is not None and "shininess_scale" in model.options:
            scale = float(model.options["shininess_scale"])
        return np.asarray(values[name], dtype=np.float64).reshape(-1) * scale


def _joined(arrays: Sequence[np.ndarray], count: int) -> np.ndarray:
    """One value over every run's cases; the same single row in every run stays one row."""
    if arrays[0].shape[0] == 1 and all(a is arrays[0] or (a.shape[0] == 1 and np.array_equal(a, arrays[0]))
                                       for a in arrays[1:]):
        return arrays[0]
    return np.concatenate([np.broadcast_to(a, (count, *a.shape[1:])) for a in arrays])


ROW_TRIES = 4  # failing rows of the first failing example tried as one-case starts for the shrinker


@dataclass
class Tally:
    """The distinct examples judged (a repeated one is looked up, not judged again) and their cases."""

    judged: dict[bytes, Example | None] = field(default_factory=dict)
    cases: int = 0

    def add(self, batch: Batch, result: Example | None, identity: bytes | None = None) -> None:
        identity = key(batch) if identity is None else identity
        if identity not in self.judged:
            self.cases += batch.count
        self.judged[identity] = result


def run_property(evaluator: Evaluator, name: str, shrink_failure: bool = True) -> PropertyResult:
    """Draw and judge the property's examples; a failing one is shrunk, unless
    ``shrink_failure`` is False: then the first failing example found is the one reported (the verdict is the same)."""
    settings_ = evaluator.spec.properties
    assert settings_ is not None
    prop = PROPERTIES[name]
    plan = evaluator.plan(prop)
    run = evaluator.job.run
    label = f"{evaluator.spec.path.name}:{name}"
    seed = draw_seed(run)
    tally = Tally()
    last: list[tuple[Batch, Example]] = []
    fields = {"name": name, "doc": prop.doc, "seed": seed, "profile": run.profile}

    def fails(batch: Batch) -> bool:
        """One example judged on its own (or looked up: the shrinker retries equal batches)."""
        identity = key(batch)
        known = tally.judged.get(identity)
        result = known if known is not None else evaluator.example(prop, plan, batch)
        tally.add(batch, result, identity)
        if result.failed:
            last[:] = [(batch, result)]
        return result.failed

    def finish(outcome: str | None) -> PropertyResult:
        counts = {"examples": len(tally.judged), "cases": tally.cases}
        if outcome is None:
            batch, result = last[0]
            return PropertyResult(status=FAILED, failure=_failure(evaluator, prop, batch, result),
                                  **counts, **fields)  # type: ignore[arg-type]
        message = "Hypothesis could not replay the failure" if outcome == "passed" else outcome
        return PropertyResult(status=FAILED, message=message, **counts, **fields)  # type: ignore[arg-type]

    database = None
    if stores_failures(run):
        from shaderlab.properties import shrink

        database = shrink.stored_database()
        if shrink.has_stored(database, label):  # a failure found before is tried first
            outcome = shrink.shrink(plan, settings_.batch, label, fails, (), database)
            if outcome != "passed":
                return finish(outcome)
    drawn = draw_examples(plan, settings_.batch, run.examples or settings_.examples, label, seed)
    suspects = bulk.candidates(evaluator, prop, plan, [d.batch for d in drawn])
    for index, example in enumerate(drawn):
        if index not in suspects:
            tally.add(example.batch, None, example.key)
        elif fails(example.batch):
            if not shrink_failure and database is None:
                return finish(None)
            from shaderlab.properties import shrink

            starts = _starts(plan, settings_.batch, example, last[0][1])
            return finish(shrink.shrink(plan, settings_.batch, label, fails, starts, database))
    return PropertyResult(status=PASSED, examples=len(tally.judged), cases=tally.cases,
                          **fields)  # type: ignore[arg-type]


def _starts(plan: BatchPlan, batch: int, example: Drawn, result: Example) -> list[Choices]:
    """Where the shrinker starts: the failing example's first failing cases alone, then the whole
    example (Hypothesis keeps the first of them that fails)."""
    rows = np.flatnonzero(result.comparison.failed)[:ROW_TRIES]
    return [with_one_row(plan, batch, example.choices, int(row)) for row in rows] + [example.choices]


def _failure(evaluator: Evaluator, prop: Property, batch: Batch, result: Example) -> PropertyFailure:
    """The worst failing case of the shrunk batch, as the report shows it and as YAML."""
    case: CaseFailure = result.comparison.failures[0] if result.comparison.failures else _missing(result)
    if prop.expected is not None:  # the lighting-term hints explain differences from a model only
        case = replace(case, explanation=None)
    if prop.name == "finite":  # no value is expected, only a finite one (not the NaN-zeroed output)
        case = replace(case, expected=[])
    index = int(case.case.rsplit(" ", 1)[-1]) - 1 if case.case.startswith("case ") else 0
    values = {name: _row(result.runs[0][name], index)[0] for name in result.shown}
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
    single = {name: _row(array, index) for name, array in result.runs[0].items()}
    table = case_table(single, 1)
    expected = expectations(spec, spec.model, table, explicit=False, slips=False)
    outputs = {name: _row(array, index) for name, array in result.outputs[0].items()}
    comparison = compare_outputs(spec, table, expected, outputs, evaluator.declared_outputs, (), {})
    return bool(comparison.failed.any())


def _row(array: np.ndarray, index: int) -> np.ndarray:
    """Case ``index`` of a run's values as one row; a value every case shares is stored once."""
    return array if array.shape[0] == 1 else array[index:index + 1]


def run_properties(job: PropertyJob) -> tuple[PropertyResult, ...]:
    settings_ = job.spec.properties
    if settings_ is None:
        return ()
    evaluator = Evaluator(job)
    shrink = job.run.shrink != SHRINK_NONE
    results = []
    for name in settings_.checks:
        results.append(run_property(evaluator, name, shrink))
        if job.run.shrink == SHRINK_FIRST and results[-1].failure is not None:
            shrink = False  # the case a report shows is found: the later failures keep their first example
    return tuple(results)


@dataclass(frozen=True)
class CasesAndProperties:
    execute: ExecuteJob
    properties: PropertyJob


def run_cases_and_properties(job: CasesAndProperties) -> tuple[ExecuteOutcome, tuple[PropertyResult, ...]]:
    """The child's work for a spec with properties: its cases, then every property."""
    outcome = execute_job(job.execute)
    return outcome, run_properties(job.properties)
