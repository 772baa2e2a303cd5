"""Cost of a spec's properties: against the same cases in one batch, and in whole `shaderlab check` runs.

    /work/venv/bin/python benchmarks/bench_properties.py [--spec shader_specs/phong_fragment.yaml]
        [--examples 200] [--batch 256] [--property reference] [--repeat 3]
    /work/venv/bin/python benchmarks/bench_properties.py --cli [--against OTHER_CHECKOUT] [--repeat 3]
    /work/venv/bin/python benchmarks/bench_properties.py --million [--samples 1000000] [--repeat 3]

Default, in this process, with the context up and the program linked, through the same Evaluator
(values from the spec's domains, one bind, one GPU call, the reference, the comparison):

- property run: ``run_property`` as ``shaderlab check`` runs it (profile shaderlab-ci):
  ``--examples`` batches of up to ``--batch`` cases drawn, then judged in bulk. A correct shader
  never needs Hypothesis' shrinker.
- one batch: ``examples x batch`` cases (the run's drawn rows, repeated to fill) in one call.

Goal: overhead ratio <= 3 (time against time, and per case: some examples draw fewer than
``batch`` cases, so per case is the stricter figure).

``--cli``: `python -m shaderlab check SPEC` and the same with ``--examples 0``, each a fresh
process in turns, for shader_specs/phong_fragment.yaml, gouraud_vertex.yaml and the whole folder;
a spec's property time is the difference. With ``--against`` another checkout (e.g. the main
branch's) takes turns with this one, each run from its own folder with its own code.

``--million``: ``--samples`` sampled cases of shader_specs/phong_fragment.yaml by
`shaderlab check` with the spec's properties, with ``--examples 0``, and by a plain moderngl+numpy
process doing the cases alone (benchmarks/bench_check.py's plain loop, its own process), in turns.
Goal: with properties at most 1.5x the plain process, and no process above 1 GiB.

The CLI figures are per process: wall time, CPU time (user + system of the process and its
children, which on a shared machine moves less than the wall clock) and peak RSS of the largest
process (Linux's ru_maxrss of the waited-for tree).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CLI_SPECS = ("shader_specs/phong_fragment.yaml", "shader_specs/gouraud_vertex.yaml", "shader_specs/")
MILLION_SPEC = "shader_specs/phong_fragment.yaml"
MILLION_GOAL = 1.5  # with properties / plain process
MEMORY_LIMIT_MIB = 1024.0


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


def in_process(args: argparse.Namespace) -> int:
    sys.path.insert(0, str(ROOT))
    from shaderlab.properties import bulk
    from shaderlab.properties.batches import Batch
    from shaderlab.properties.checks import PROPERTIES
    from shaderlab.properties.runner import run_property

    evaluator = _evaluator(args.spec, args.examples, args.batch, args.property)
    prop = PROPERTIES[args.property]
    plan = evaluator.plan(prop)
    evaluator.example(prop, plan, Batch(np.zeros((4, plan.case_width)), np.zeros(plan.example_extra)))  # warm up
    drawn: list[Batch] = []
    judge_all = bulk.candidates

    def recording_candidates(ev, p, pl, batches):  # type: ignore[no-untyped-def]
        drawn[:] = list(batches)
        return judge_all(ev, p, pl, batches)

    bulk.candidates = recording_candidates  # type: ignore[assignment]
    result = run_property(evaluator, args.property)
    bulk.candidates = judge_all  # type: ignore[assignment]
    total = args.examples * args.batch
    rows = np.concatenate([b.cases for b in drawn])
    rows = np.resize(rows, (total, rows.shape[1])) if rows.size else np.zeros((total, 0))
    big = Batch(rows, drawn[0].example)
    run_cases = sum(b.count for b in drawn)
    runs, times = [], []
    for _ in range(args.repeat):  # in turns; derandomized: every repeat draws the same examples
        start = time.perf_counter()
        run_property(evaluator, args.property)
        runs.append(time.perf_counter() - start)
        start = time.perf_counter()
        evaluator.example(prop, plan, big)
        times.append(time.perf_counter() - start)
    run_seconds, batch_seconds = min(runs), min(times)
    shown = args.spec.relative_to(ROOT) if args.spec.is_relative_to(ROOT) else args.spec
    print(f"spec {shown}, property '{args.property}': {result.status}")
    print(f"property run : {result.examples} examples, {run_cases} cases ({run_cases / max(result.examples, 1):.0f} "
          f"per example), {run_seconds * 1000:.0f} ms (best of {args.repeat}), "
          f"{run_seconds / max(result.examples, 1) * 1000:.2f} ms per example")
    print(f"one batch    : {total} cases in one call, {batch_seconds * 1000:.0f} ms (best of {args.repeat})")
    ratio = run_seconds / batch_seconds
    per_case = (run_seconds / max(run_cases, 1)) / (batch_seconds / total)
    print(f"overhead ratio: {ratio:.2f} (time), {per_case:.2f} (per case); goal <= 3")
    return 0


@dataclass(frozen=True)
class Process:
    wall: float
    cpu: float
    peak_mib: float
    code: int


def run_process(command: list[str], cwd: Path, env: dict[str, str]) -> Process:
    """One process, waited for with its resource usage (its own and its waited-for children's)."""
    start = time.perf_counter()
    pid = _spawn(command, cwd, env)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - start
    return Process(wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0, os.waitstatus_to_exitcode(status))


def _spawn(command: list[str], cwd: Path, env: dict[str, str]) -> int:
    pid = os.fork()
    if pid == 0:  # the child: its own folder, output discarded
        try:
            os.chdir(cwd)
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, 1)
            os.dup2(null, 2)
            os.execve(command[0], command, env)
        finally:
            os._exit(127)
    return pid


def _env(checkout: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(checkout)  # the checkout's own code (python -m puts its folder first too)
    env.pop("CI", None)
    return env


def _best(runs: list[Process]) -> Process:
    return Process(min(r.wall for r in runs), min(r.cpu for r in runs), max(r.peak_mib for r in runs),
                   max(r.code for r in runs))


def cli(args: argparse.Namespace) -> int:
    checkouts = [ROOT] + ([args.against.resolve()] if args.against else [])
    results: dict[tuple[Path, str, bool], list[Process]] = {}
    for _ in range(args.repeat):
        for spec in CLI_SPECS:
            for checkout in checkouts:  # in turns: the load drifts
                for properties in (True, False):
                    command = [sys.executable, "-m", "shaderlab", "check", spec, *([] if properties else ["--examples", "0"])]
                    results.setdefault((checkout, spec, properties), []).append(
                        run_process(command, checkout, _env(checkout)))
    print(f"best of {args.repeat}, each a fresh process; property time = with - without (--examples 0)")
    print("| checkout | spec | with properties s (CPU s) | --examples 0 s (CPU s) | properties s (CPU s) |")
    print("| --- | --- | ---: | ---: | ---: |")
    for spec in CLI_SPECS:
        for checkout in checkouts:
            with_, without = _best(results[checkout, spec, True]), _best(results[checkout, spec, False])
            print(f"| {checkout.name} | `{spec}` | {with_.wall:.2f} ({with_.cpu:.2f}) | {without.wall:.2f} "
                  f"({without.cpu:.2f}) | {with_.wall - without.wall:.2f} ({with_.cpu - without.cpu:.2f}) |")
    return 0


def million(args: argparse.Namespace) -> int:
    env = _env(ROOT)
    kinds = {
        "check, properties": [sys.executable, "-m", "shaderlab", "check", "--samples", str(args.samples), MILLION_SPEC],
        "check, --examples 0": [sys.executable, "-m", "shaderlab", "check", "--samples", str(args.samples),
                                "--examples", "0", MILLION_SPEC],
        "plain process": [sys.executable, str(ROOT / "benchmarks" / "bench_check.py"), "--worker", "plain",
                          "fragment", str(args.samples), "1"],
    }
    results: dict[str, list[Process]] = {}
    for _ in range(args.repeat):
        for kind, command in kinds.items():
            results.setdefault(kind, []).append(run_process(command, ROOT, env))
    best = {kind: _best(runs) for kind, runs in results.items()}
    plain = best["plain process"]
    print(f"{args.samples} cases of {MILLION_SPEC}, best of {args.repeat} in turns, each a fresh process")
    print("| run | wall s | CPU s | peak MiB | wall / plain | CPU / plain |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for kind, p in best.items():
        print(f"| {kind} | {p.wall:.2f} | {p.cpu:.2f} | {p.peak_mib:.0f} | {p.wall / plain.wall:.2f} | {p.cpu / plain.cpu:.2f} |")
    ours = best["check, properties"]
    missed = [f"{ours.wall / plain.wall:.2f}x the plain process (goal <= {MILLION_GOAL})"] if ours.wall / plain.wall > MILLION_GOAL else []
    missed += [f"{kind} peaks at {p.peak_mib:.0f} MiB" for kind, p in best.items() if p.peak_mib > MEMORY_LIMIT_MIB]
    missed += [f"{kind} exited {p.code}" for kind, p in best.items() if p.code != 0]
    for line in missed:
        print(f"goal missed: {line}")
    return 1 if missed else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=ROOT / "shader_specs" / "phong_fragment.yaml")
    parser.add_argument("--examples", type=int, default=200)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--property", default="reference")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cli", action="store_true", help="whole `shaderlab check` runs, with and without properties")
    parser.add_argument("--against", type=Path, help="with --cli: another checkout, measured in turns")
    parser.add_argument("--million", action="store_true", help="--samples cases: check with properties vs plain")
    parser.add_argument("--samples", type=int, default=10**6)
    args = parser.parse_args(argv)
    if args.cli:
        return cli(args)
    if args.million:
        return million(args)
    return in_process(args)


if __name__ == "__main__":
    raise SystemExit(main())
