"""Cost of a property run against evaluating the same cases in one batch.

    /work/venv/bin/python benchmarks/bench_properties.py [--spec shader_specs/phong_fragment.yaml]
        [--examples 200] [--batch 256] [--property reference] [--repeat 3]

Both sides run in this process with the context up and the program linked, through the same
Evaluator (values from the spec's domains, one bind, one GPU call, the reference, the comparison):

- property run: ``run_property`` as ``shaderlab check`` runs it: Hypothesis (profile
  shaderlab-ci) draws ``--examples`` batches of up to ``--batch`` cases, which are judged in bulk
  (shaderlab.properties.bulk); Hypothesis' own cost is included. A correct shader never needs the
  second, per-example pass.
- one batch: ``examples x batch`` cases (51,200 by default: the run's drawn rows, repeated to
  fill) evaluated in one call.

Goal: overhead ratio <= 3. Two ratios are printed: time against time, and time per
case against time per case (the run draws fewer than ``batch`` cases in some examples, so per case
is the stricter figure).
"""
from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _evaluator(spec_path: Path, examples: int, batch: int, name: str):  # type: ignore[no-untyped-def]
    from shaderlab.compile import declare, find_compiler, reflect
    from shaderlab.execute.bind import bind_stage
    from shaderlab.execute.job import ExecuteJob
    from shaderlab.execute.passthrough import fragment_inputs
    from shaderlab.glsl.stages import Stage
    from shaderlab.properties.profiles import CI_PROFILE, RunSettings
    from shaderlab.properties.runner import Evaluator, PropertyJob
    from shaderlab.spec import load_spec
    from shaderlab.spec.cases import build_cases
    from shaderlab.spec.model import PropertySettings
    from shaderlab.spec.properties import DEFAULT_EXAMPLES

    spec = load_spec(spec_path)
    settings = PropertySettings(line=1, checks=(name,), check_lines={name: 1},
                                examples=examples or DEFAULT_EXAMPLES, batch=batch)
    spec = replace(spec, properties=settings)
    compiler = find_compiler()
    stage, path = next(iter(spec.shaders.items()))
    declared = declare(compiler, stage, path)
    active = reflect(compiler, [(stage, path)]).uniforms
    helpers: tuple[str, ...] = ()
    table = build_cases(spec, 1, 0)
    if spec.model is not None:
        from shaderlab.compare.expect import expectations

        helpers = expectations(spec, spec.model, table).model_inputs
    # The fragment inputs the generated vertex shader feeds, as the checker sends them to its child.
    text = path.read_text(encoding="utf-8")
    binding = bind_stage(spec, stage, path.name, declared, active, declared.used_inputs(), table, helpers)
    feed = fragment_inputs(text, binding.inputs, binding.input_vars) if stage is Stage.FRAGMENT else None
    job = ExecuteJob(str(path), text, binding, 0, feed)
    return Evaluator(PropertyJob(spec, job, declared, tuple(active), tuple(declared.used_inputs()),
                                 helpers, RunSettings(CI_PROFILE, None, examples)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=ROOT / "shader_specs" / "phong_fragment.yaml")
    parser.add_argument("--examples", type=int, default=200)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--property", default="reference")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)

    from shaderlab.properties import bulk
    from shaderlab.properties.batches import Batch
    from shaderlab.properties.checks import PROPERTIES
    from shaderlab.properties.runner import run_property

    evaluator = _evaluator(args.spec, args.examples, args.batch, args.property)
    prop = PROPERTIES[args.property]
    plan = evaluator.plan(prop)
    evaluator.example(prop, plan, Batch(np.zeros((4, plan.case_width)), np.zeros(plan.example_extra)))  # warm up
    drawn: list[Batch] = []
    spent = {"bulk": 0.0}
    judge_all = bulk.candidates

    def timed_candidates(ev, p, pl, batches):  # type: ignore[no-untyped-def]
        drawn[:] = list(batches)
        start = time.perf_counter()
        try:
            return judge_all(ev, p, pl, batches)
        finally:
            spent["bulk"] += time.perf_counter() - start

    bulk.candidates = timed_candidates  # type: ignore[assignment]
    runs = []
    shares = []
    for _ in range(args.repeat):  # derandomized: every repeat draws the same examples
        spent["bulk"] = 0.0
        start = time.perf_counter()
        result = run_property(evaluator, args.property)
        runs.append(time.perf_counter() - start)
        shares.append(spent["bulk"])
    run_seconds = min(runs)
    bulk_seconds = shares[runs.index(run_seconds)]
    bulk.candidates = judge_all  # type: ignore[assignment]
    run_cases = sum(b.count for b in drawn)

    total = args.examples * args.batch
    rows = np.concatenate([b.cases for b in drawn])
    rows = np.resize(rows, (total, rows.shape[1])) if rows.size else np.zeros((total, 0))
    big = Batch(rows, drawn[0].example)
    times = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        evaluator.example(prop, plan, big)
        times.append(time.perf_counter() - start)
    batch_seconds = min(times)

    print(f"spec {args.spec.relative_to(ROOT) if args.spec.is_relative_to(ROOT) else args.spec}, "
          f"property '{args.property}': {result.status}")
    print(f"property run : {result.examples} examples, {run_cases} cases ({run_cases / max(result.examples, 1):.0f} "
          f"per example), {run_seconds * 1000:.0f} ms (best of {args.repeat}), {run_seconds / max(result.examples, 1) * 1000:.2f} ms per example")
    print(f"one batch    : {total} cases in one call, {batch_seconds * 1000:.0f} ms (best of {args.repeat})")
    print(f"split        : Hypothesis drawing {(run_seconds - bulk_seconds) * 1000:.0f} ms "
          f"({(run_seconds - bulk_seconds) / max(result.examples, 1) * 1000:.2f} ms per example), judging every "
          f"example in bulk {bulk_seconds * 1000:.0f} ms")
    ratio = run_seconds / batch_seconds
    per_case = (run_seconds / max(run_cases, 1)) / (batch_seconds / total)
    print(f"overhead ratio: {ratio:.2f} (time), {per_case:.2f} (per case); goal <= 3")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
