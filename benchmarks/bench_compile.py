"""Check's compile step per spec: compile_for_check (one child) against the separate calls it
replaces (compile_shaders, reflect, ast_texts: a child each for the first two), and a repeat
answered by the memo.

    python benchmarks/bench_compile.py [--repeat 7] [SPEC ...]

For each spec (default: every spec in shader_specs/ but the assignment) and each round, in turns: "separate" runs
compile_shaders, then reflect and each file's ast_texts where the files compile (what check did);
"once" runs compile_for_check and each file's ast_texts (declare's input, answered by the memo);
both start from an empty memo. "again" repeats compile_for_check with the memo kept. The medians
of --repeat rounds are printed per spec, then their sums and the ratio once / separate.

Target: the sum of "once" at most 0.7 x the sum of "separate". The machine is shared (2 cores):
figures move by +-30 % under load; the ratio moves less, since both take turns.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # run from a checkout as well as from the installed package
TARGET_RATIO = 0.7
NOT_SPECS = ("assignment.yaml",)  # the course's assignment, not a spec (tests/test_shipped_specs.py)

from shaderlab.compile import (  # noqa: E402 - after the path is set
    CompileFailed,
    Compiler,
    Program,
    ast_texts,
    compile_for_check,
    compile_shaders,
    find_compiler,
    memo,
    reflect,
)
from shaderlab.compile.project import project_options  # noqa: E402
from shaderlab.diagnostics import Severity  # noqa: E402
from shaderlab.glsl.stages import Stage  # noqa: E402
from shaderlab.spec import load_spec  # noqa: E402


def spec_files(spec_path: Path) -> Program:
    spec = load_spec(spec_path)
    if spec.is_program:
        return [(Stage.VERTEX, spec.shaders[Stage.VERTEX]), (Stage.FRAGMENT, spec.shaders[Stage.FRAGMENT])]
    return [next(iter(spec.shaders.items()))]


def separate(compiler: Compiler, files: Program, spec_path: Path) -> None:
    options = project_options(spec_path, [path for _, path in files])
    diagnostics = compile_shaders(compiler, files, options)
    if any(d.severity is Severity.ERROR for found in diagnostics.values() for d in found):
        return
    try:
        reflect(compiler, files, options)
    except CompileFailed:
        return
    for file in files:
        ast_texts(compiler, [file], options)


def once(compiler: Compiler, files: Program, spec_path: Path) -> None:
    options = project_options(spec_path, [path for _, path in files])
    compiled = compile_for_check(compiler, files, options)
    if compiled.reflection is not None and not isinstance(compiled.reflection, CompileFailed):
        for file in files:
            ast_texts(compiler, [file], options)


def timed(call: Callable[[], None], forget: bool) -> float:
    if forget:
        memo.clear()
    started = time.perf_counter()
    call()
    return time.perf_counter() - started


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("specs", nargs="*", type=Path)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args(argv)
    specs = args.specs or sorted(p for p in (ROOT / "shader_specs").glob("*.yaml") if p.name not in NOT_SPECS)
    compiler = find_compiler()
    print(f"backend: {compiler.backend}; medians of {args.repeat} rounds, milliseconds")
    print(f"{'spec':46} {'separate':>9} {'once':>7} {'again':>7}")
    sums = {"separate": 0.0, "once": 0.0, "again": 0.0}
    for spec in specs:
        files = spec_files(spec)
        times: dict[str, list[float]] = {kind: [] for kind in sums}
        for _ in range(args.repeat):
            times["separate"].append(timed(lambda: separate(compiler, files, spec), forget=True))
            times["once"].append(timed(lambda: once(compiler, files, spec), forget=True))
            times["again"].append(timed(lambda: once(compiler, files, spec), forget=False))
        medians = {kind: statistics.median(found) * 1000 for kind, found in times.items()}
        for kind, value in medians.items():
            sums[kind] += value
        print(f"{spec.name:46} {medians['separate']:9.1f} {medians['once']:7.1f} {medians['again']:7.1f}")
    ratio = sums["once"] / sums["separate"]
    print(f"{'sum':46} {sums['separate']:9.1f} {sums['once']:7.1f} {sums['again']:7.1f}")
    print(f"once / separate = {ratio:.2f} (target <= {TARGET_RATIO})")
    return 0 if ratio <= TARGET_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
