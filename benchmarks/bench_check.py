"""Speed and memory of the whole check (shaderlab.check.run.check_spec) against a plain moderngl loop.

    /work/venv/bin/python benchmarks/bench_check.py [--sizes 1000,10000,100000,1000000] [--repeat 3]
                                                    [--naive 30] [--stages fragment,vertex]

Goal: at 10^6 cases shaderlab's throughput must be >= 0.5x the plain loop's (aim 0.8x) and no
process may peak above 1 GiB. The exit status is 1 when the largest size misses either goal.

What is compared, per stage (shader_specs/phong_fragment.yaml, shader_specs/gouraud_vertex.yaml):
- shaderlab, isolated: check_spec(..., CheckOptions(samples=N)) as the CLI runs it: spec load,
  one glslang child, cases, reference, binding, the GPU part in a child process (pickled both
  ways), comparison. Peak RSS of this process and of the child (polled VmHWM, see PeakWatcher).
- shaderlab, in-process: the same with isolate=False.
- plain: what a careful user writes by hand with moderngl: program linked once, then per run the
  buffers uploaded as float32, one draw per explicit case and one for all sampled cases (they
  share their uniforms), a float readback, the same reference model's evaluate and compare_output.
  Its inputs are the identical case table, generated the same way (build_cases) inside the timed
  run; the table also shows the plain loop with its inputs given (generation not timed). It is
  never charged for parsing the spec or running glslang.
- naive: the plain loop with a new program (and buffers, target) for every case, small N.
Every measurement runs in a fresh process (peak RSS is per measurement) that warms up with a
10^3-case run and keeps the best of --repeat runs; the kinds take turns for --rounds rounds and
the best time (and the worst peak) of each is reported. Results are checked to pass. The machine
is shared (2 cores): run it when nothing else does, figures move by +-30% under load.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import threading
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # run from a checkout as well as from the installed package
SPECS = {"fragment": ROOT / "shader_specs" / "phong_fragment.yaml",
         "vertex": ROOT / "shader_specs" / "gouraud_vertex.yaml"}
SIZES = (10**3, 10**4, 10**5, 10**6)
GOAL_RATIO = 0.5  # shaderlab / plain throughput at the largest size
AIM_RATIO = 0.8
MEMORY_LIMIT_MIB = 1024.0  # peak of any process at the largest size
WARMUP_CASES = 1000
POLL_SECONDS = 0.01
TARGET_WIDTH = 1024  # the plain loop's render target, as shaderlab's


def _no_properties() -> dict[str, int]:
    """The spec's Hypothesis properties are a fixed extra (examples x batch cases, whatever N is)
    the plain loop does not do: turned off here, timed on their own by --properties."""
    from dataclasses import fields

    from shaderlab.check.run import CheckOptions

    return {"examples": 0} if any(f.name == "examples" for f in fields(CheckOptions)) else {}
RECORD_FLOATS = 8  # vertex capture: varyingColor (vec4) then gl_Position (vec4)


@dataclass(frozen=True)
class Measurement:
    kind: str  # "isolated", "in-process", "plain", "naive"
    stage: str
    cases: int  # rows in the case table: the explicit cases plus N samples
    seconds: float  # best run
    generate_seconds: float  # plain: the part of ``seconds`` spent generating the case table
    peak_mib: float  # peak RSS of the process holding the case table
    child_peak_mib: float | None  # peak RSS of the isolated child (None: no child)
    passed: bool

    @property
    def rate(self) -> float:
        return self.cases / self.seconds

    @property
    def given_rate(self) -> float:
        """Cases per second without generating the inputs (the plain loop's upper bound)."""
        return self.cases / (self.seconds - self.generate_seconds)


# --- memory ------------------------------------------------------------------------------------

def _self_peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _status_kib(pid: int, field: str) -> int:
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith(field):
                    return int(line.split()[1])
    except OSError:
        pass  # gone already
    return 0


def _children(pid: int) -> list[int]:
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as listing:
            return [int(child) for child in listing.read().split()]
    except OSError:
        return []


class PeakWatcher:
    """Peak RSS (VmHWM) of this process's children, each watched on its own: RUSAGE_CHILDREN
    gives only the largest of all children so far, glslang's included. VmHWM only grows, so
    polling every 10 ms misses at most the growth in a child's last 10 ms."""

    def __init__(self) -> None:
        self.peaks: dict[int, int] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> PeakWatcher:
        self._thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self._stop.set()
        self._thread.join()

    def _run(self) -> None:
        while not self._stop.wait(POLL_SECONDS):
            for child in _children(os.getpid()):
                self.peaks[child] = max(self.peaks.get(child, 0), _status_kib(child, "VmHWM:"))

    def peak_mib(self) -> float | None:
        return max(self.peaks.values()) / 1024 if self.peaks else None


# --- shaderlab -----------------------------------------------------------------------------------

def measure_shaderlab(stage: str, samples: int, repeat: int, isolate: bool,
                      properties: bool = False) -> Measurement:
    from shaderlab.check.run import CheckOptions, check_spec

    extra = {} if properties else _no_properties()

    def run(count: int) -> Any:
        return check_spec(SPECS[stage], options=CheckOptions(samples=count, isolate=isolate, timeout=600, **extra))

    run(WARMUP_CASES)  # imports, Mesa's shader cache
    with PeakWatcher() as watcher:
        best, result = _best(lambda: run(samples), repeat)
    return Measurement("isolated" if isolate else "in-process", stage, result.cases, best, 0.0,
                       _self_peak_mib(), watcher.peak_mib() if isolate else None, result.passed)


def _best(run: Any, repeat: int) -> tuple[float, Any]:
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return min(times), result


# --- the plain moderngl loop ---------------------------------------------------------------------

FRAGMENT_INPUTS = ("varyingNormal", "varyingLightDir", "varyingVertPos")
VERTEX_INPUTS = ("vertPos", "vertNormal")


def _passthrough(names: tuple[str, ...]) -> str:
    lines = ["#version 430", "in vec2 pixel;"]
    lines += [f"in vec3 a_{name};\nout vec3 {name};" for name in names]
    body = " ".join(f"{name} = a_{name};" for name in names)
    return "\n".join(lines) + f"\nvoid main() {{ {body} gl_Position = vec4(pixel, 0.0, 1.0); }}\n"


def _set_uniforms(program: Any, table: Any, row: int) -> None:
    for name, values in table.values.items():
        if name not in program:
            continue
        value = values[row]
        if value.ndim == 2:  # math convention (rows, cols) in, GL's column-major out
            program[name].write(np.ascontiguousarray(value.T, dtype="f4").tobytes())
        else:
            program[name].value = float(value) if value.ndim == 0 else tuple(float(v) for v in value)


def _draws(table: Any, explicit: int) -> list[tuple[int, int]]:
    """(first, count): one per explicit case (each may set its own uniforms), one for the samples."""
    draws = [(row, 1) for row in range(explicit)]
    return draws + ([(explicit, table.count - explicit)] if table.count > explicit else [])


def _pixel_centers(n: int) -> np.ndarray:
    rows = -(-n // TARGET_WIDTH)
    k = np.arange(n)
    x = (2.0 * (k % TARGET_WIDTH) + 1.0) / TARGET_WIDTH - 1.0
    y = (2.0 * (k // TARGET_WIDTH) + 1.0) / rows - 1.0
    return np.stack([x, y], axis=1).astype("f4")


def _plain_fragment(ctx: Any, program: Any, keeper: Any, table: Any, explicit: int) -> dict[str, np.ndarray]:
    import moderngl

    n = table.count
    buffers = [ctx.buffer(_pixel_centers(n))]
    buffers += [ctx.buffer(np.ascontiguousarray(table.values[name], dtype="f4")) for name in FRAGMENT_INPUTS]
    content = [(buffers[0], "2f", "pixel")] + [(b, "3f", f"a_{name}") for b, name in zip(buffers[1:], FRAGMENT_INPUTS)]
    vao = ctx.vertex_array(program, content)
    texture = ctx.texture((TARGET_WIDTH, -(-n // TARGET_WIDTH)), 4, dtype="f4")
    fbo = ctx.framebuffer([texture])
    fbo.use()
    fbo.clear()
    for first, count in _draws(table, explicit):
        _set_uniforms(program, table, first)
        vao.render(moderngl.POINTS, vertices=count, first=first)
    pixels = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(-1, 4)[:n]
    _gl_ok(ctx)
    keeper.use()  # moderngl re-binds its current framebuffer in clear(): never a released one
    for obj in [vao, fbo, texture, *buffers]:
        obj.release()
    return {"fragColor": pixels}


def _plain_vertex(ctx: Any, program: Any, table: Any, explicit: int) -> dict[str, np.ndarray]:
    import moderngl

    n = table.count
    buffers = [ctx.buffer(np.ascontiguousarray(table.values[name], dtype="f4")) for name in VERTEX_INPUTS]
    vao = ctx.vertex_array(program, [(b, "3f", name) for b, name in zip(buffers, VERTEX_INPUTS)])
    captured = ctx.buffer(reserve=n * RECORD_FLOATS * 4)
    for first, count in _draws(table, explicit):
        _set_uniforms(program, table, first)
        vao.transform(captured, moderngl.POINTS, vertices=count, first=first,
                      buffer_offset=first * RECORD_FLOATS * 4)
    records = np.frombuffer(captured.read(), np.float32).reshape(n, RECORD_FLOATS)
    _gl_ok(ctx)
    for obj in [vao, captured, *buffers]:
        obj.release()
    return {"varyingColor": records[:, :4], "gl_Position": records[:, 4:]}


def _gl_ok(ctx: Any) -> None:
    error = ctx.error
    if error != "GL_NO_ERROR":
        raise RuntimeError(f"plain loop: {error}")


def reference_passes(spec: Any, table: Any, outputs: dict[str, np.ndarray]) -> bool:
    """The same reference model and compare_output shaderlab uses, called directly."""
    from shaderlab.compare.expect import model_quantities
    from shaderlab.compare.tolerance import compare_output, default_tolerance
    from shaderlab.reference import MODELS

    use = spec.model
    model = MODELS[use.name]
    quantities, _ = model_quantities(spec, use, table)
    result = model.evaluate(quantities, use.options)
    tolerance = default_tolerance(float(np.max(model.shininess(quantities, use.options))))
    passed = True
    for output in model.outputs:
        target = use.outputs.get(output.name, output.target)
        expected = np.asarray(result.outputs[output.name]).reshape(table.count, -1)
        passed &= bool(compare_output(target, outputs[target], expected, tolerance).passed.all())
    return passed


def _plain_setup(stage: str, source: str) -> tuple[Any, Any, Any]:
    import moderngl

    ctx = moderngl.create_standalone_context(backend="egl", libgl="libGL.so.1", libegl="libEGL.so.1")
    keeper = ctx.simple_framebuffer((1, 1))
    keeper.use()  # a surfaceless context draws nothing (not even transform feedback) without one
    if stage == "fragment":
        return ctx, ctx.program(vertex_shader=_passthrough(FRAGMENT_INPUTS), fragment_shader=source), keeper
    return ctx, ctx.program(vertex_shader=source, varyings=["varyingColor", "gl_Position"]), keeper


def measure_plain(stage: str, samples: int, repeat: int) -> Measurement:
    from shaderlab.spec import load_spec
    from shaderlab.spec.cases import build_cases

    spec = load_spec(SPECS[stage])
    shader = next(iter(spec.shaders.values()))
    ctx, program, keeper = _plain_setup(stage, shader.read_text())
    explicit = len(spec.cases)

    def run(count: int) -> tuple[int, float, bool]:
        start = time.perf_counter()
        table = build_cases(spec, count)  # the same inputs, generated the same way
        generated = time.perf_counter() - start
        if stage == "fragment":
            return table.count, generated, reference_passes(
                spec, table, _plain_fragment(ctx, program, keeper, table, explicit))
        return table.count, generated, reference_passes(spec, table, _plain_vertex(ctx, program, table, explicit))

    run(WARMUP_CASES)
    runs = []
    for _ in range(repeat):
        start = time.perf_counter()
        cases, generated, passed = run(samples)
        runs.append((time.perf_counter() - start, generated, passed))
    best, generated, passed = min(runs)
    return Measurement("plain", stage, cases, best, generated, _self_peak_mib(), None, passed)


def measure_naive(stage: str, samples: int) -> Measurement:
    """A new program, buffers and target for every case (what batching replaces)."""

    from shaderlab.spec import load_spec
    from shaderlab.spec.cases import build_cases

    spec = load_spec(SPECS[stage])
    source = next(iter(spec.shaders.values())).read_text()
    ctx, _, keeper = _plain_setup(stage, source)
    table = build_cases(spec, samples)
    nonce = time.time_ns()
    start = time.perf_counter()
    pieces: dict[str, list[np.ndarray]] = {}
    for row in range(table.count):
        # A distinct source per case defeats Mesa's shader cache, as a per-case rewrite would.
        unique = source + f"\n// case {row} {nonce}\n"
        one = _row_table(table, row)
        if stage == "fragment":
            program = ctx.program(vertex_shader=_passthrough(FRAGMENT_INPUTS), fragment_shader=unique)
            got = _plain_fragment(ctx, program, keeper, one, 1)
        else:
            program = ctx.program(vertex_shader=unique, varyings=["varyingColor", "gl_Position"])
            got = _plain_vertex(ctx, program, one, 1)
        program.release()
        for name, array in got.items():
            pieces.setdefault(name, []).append(array.copy())
    passed = reference_passes(spec, table, {name: np.concatenate(parts) for name, parts in pieces.items()})
    return Measurement("naive", stage, table.count, time.perf_counter() - start, 0.0, _self_peak_mib(), None,
                       passed)


def _row_table(table: Any, row: int) -> Any:
    from shaderlab.spec.cases import CaseTable

    return CaseTable(1, (table.names[row],), (table.lines[row],),
                     {name: values[row:row + 1] for name, values in table.values.items()})


# --- driver ------------------------------------------------------------------------------------

def _worker(kind: str, stage: str, samples: int, repeat: int) -> Measurement:
    if kind == "plain":
        return measure_plain(stage, samples, repeat)
    if kind == "naive":
        return measure_naive(stage, samples)
    if kind == "properties":
        return measure_shaderlab(stage, samples, repeat, isolate=True, properties=True)
    return measure_shaderlab(stage, samples, repeat, isolate=kind == "isolated")


def measure_interleaved(stage: str, samples: int, rounds: int, repeat: int) -> dict[str, Measurement]:
    """Each kind ``rounds`` times, in turns: on a shared machine the load drifts, and measuring
    one kind after the other would hand one of them the quiet minute. Best time, worst peak."""
    best: dict[str, Measurement] = {}
    for _ in range(rounds):
        for kind in ("isolated", "in-process", "plain"):
            measured = run_measurement(kind, stage, samples, repeat)
            kept = best.get(kind, measured)
            fastest = measured if measured.seconds < kept.seconds else kept
            best[kind] = replace(fastest, peak_mib=max(kept.peak_mib, measured.peak_mib),
                                 child_peak_mib=_worst(kept.child_peak_mib, measured.child_peak_mib),
                                 passed=kept.passed and measured.passed)
    return best


def _worst(a: float | None, b: float | None) -> float | None:
    return None if a is None and b is None else max(a or 0.0, b or 0.0)


def run_measurement(kind: str, stage: str, samples: int, repeat: int) -> Measurement:
    """One measurement in a fresh interpreter, so its peak RSS is its own."""
    command = [sys.executable, __file__, "--worker", kind, stage, str(samples), str(repeat)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} {stage} {samples}: failed\n{done.stderr.strip()}")
    return Measurement(**json.loads(done.stdout.strip().splitlines()[-1]))


def _mib(value: float | None) -> str:
    return "-" if value is None else f"{value:.0f}"


def table_rows(results: dict[tuple[str, int], dict[str, Measurement]]) -> list[str]:
    """Ratios are shaderlab / plain throughput; in brackets against the plain loop with its inputs given."""
    lines = ["| stage | N | isolated cases/s | ratio | parent / child MiB | in-process cases/s | ratio "
             "| MiB | plain cases/s (inputs given) | MiB |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for (stage, samples), by_kind in results.items():
        iso, inproc, plain = by_kind["isolated"], by_kind["in-process"], by_kind["plain"]
        lines.append(f"| {stage} | {samples:,} | {iso.rate:,.0f} | {_ratios(iso, plain)} "
                     f"| {_mib(iso.peak_mib)} / {_mib(iso.child_peak_mib)} | {inproc.rate:,.0f} "
                     f"| {_ratios(inproc, plain)} | {_mib(inproc.peak_mib)} "
                     f"| {plain.rate:,.0f} ({plain.given_rate:,.0f}) | {_mib(plain.peak_mib)} |")
    return lines


def _ratios(ours: Measurement, plain: Measurement) -> str:
    return f"{ours.rate / plain.rate:.2f} ({ours.rate / plain.given_rate:.2f})"


def goal_failures(results: dict[tuple[str, int], dict[str, Measurement]], largest: int) -> list[str]:
    problems = []
    for (stage, samples), by_kind in results.items():
        for kind, measured in by_kind.items():
            if not measured.passed:
                problems.append(f"{stage} {kind} N={samples:,}: the check did not pass")
        if samples != largest:
            continue
        plain = by_kind["plain"].rate
        for kind in ("isolated", "in-process"):
            measured = by_kind[kind]
            ratio = measured.rate / plain
            if ratio < GOAL_RATIO:
                problems.append(f"{stage} {kind} N={samples:,}: throughput ratio {ratio:.2f} < {GOAL_RATIO}")
            for label, peak in (("peak", measured.peak_mib), ("child peak", measured.child_peak_mib)):
                if peak is not None and peak > MEMORY_LIMIT_MIB:
                    problems.append(f"{stage} {kind} N={samples:,}: {label} {peak:.0f} MiB > {MEMORY_LIMIT_MIB:.0f} MiB")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(str(s) for s in SIZES), help="sampled cases per run")
    parser.add_argument("--repeat", type=int, default=2, help="runs per process (best kept)")
    parser.add_argument("--rounds", type=int, default=2,
                        help="fresh processes per kind, taken in turns (the best is kept)")
    parser.add_argument("--naive", type=int, default=30, help="sampled cases for the program-per-case run")
    parser.add_argument("--stages", default="fragment,vertex")
    parser.add_argument("--worker", nargs=4, metavar=("KIND", "STAGE", "N", "REPEAT"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        kind, stage, samples, repeat = args.worker
        print(json.dumps(asdict(_worker(kind, stage, int(samples), int(repeat)))))
        return 0
    sizes = [int(size) for size in args.sizes.split(",")]
    stages = args.stages.split(",")
    results: dict[tuple[str, int], dict[str, Measurement]] = {}
    for stage in stages:
        for samples in sizes:
            results[(stage, samples)] = measure_interleaved(stage, samples, args.rounds, args.repeat)
            print(f"  measured {stage} N={samples:,}", file=sys.stderr, flush=True)
    print("\n".join(table_rows(results)))
    largest = max(sizes)
    for stage in stages:
        naive = run_measurement("naive", stage, args.naive, 1)
        batched = results[(stage, largest)]["isolated"]
        print(f"naive {stage}: a new program per case: {naive.rate:,.1f} cases/s ({naive.cases} cases); "
              f"10^6 cases would take {1e6 / naive.rate / 3600:.1f} h; shaderlab isolated at N={largest:,}: "
              f"{1e6 / batched.rate:.1f} s per 10^6 ({batched.rate / naive.rate:,.0f}x)")
        if _no_properties():
            with_properties = run_measurement("properties", stage, WARMUP_CASES, 1)
            base = results[(stage, min(sizes))]["isolated"] if min(sizes) == WARMUP_CASES else None
            extra = "" if base is None else f" ({with_properties.seconds - base.seconds:.1f} s more than without)"
            print(f"properties {stage}: the spec's Hypothesis properties with N={WARMUP_CASES:,}: "
                  f"{with_properties.seconds:.1f} s isolated{extra}, the same whatever N is")
    problems = goal_failures(results, largest)
    for problem in problems:
        print(f"GOAL MISSED: {problem}")
    if not problems:
        print(f"goals met at N={largest:,}: ratio >= {GOAL_RATIO} (aim {AIM_RATIO}), every peak <= "
              f"{MEMORY_LIMIT_MIB:.0f} MiB")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
