"""How much slower is ``shaderlab lint`` than glslangValidator run bare over the same files?

Run: ``python benchmarks/bench_lint.py [--repeat N] [--files N]``. One run measures, for 200
shader files, the wall time of one bare ``glslangValidator FILES...`` process against one
``shaderlab lint FILES...`` process (target: ratio <= 1.3), and ``shaderlab lint`` on one file as a
whole process (target: <= 0.3 s), for:

- two corpora: 200 files that pair with nothing, and 100 vertex/fragment pairs (each pair is
  also linked; the process backend needs one ``glslangValidator -l`` process per program);
- both glslang backends: in-process (the wheel's libglslang, the default) and process
  (``SHADERLAB_GLSLANG_BACKEND=process``);
- with and without a bytecode cache. This machine sets PYTHONDONTWRITEBYTECODE=1, so every start
  recompiles shaderlab's modules, while a pip install (pre-commit's hook environment) writes .pyc
  files at install time: "installed" runs with a warm cache in a temporary PYTHONPYCACHEPREFIX.

"compile only" is a process that does only lint's glslang stage (read the files, pair them, compile
and link them through ``shaderlab.compile.api.check_shaders``; Python's start and those imports
included): it separates the compiler backend's cost from the rules' (the rules import
their families and walk every file's AST in Python).

The cache of findings (docs/lint.md#cache), in-process backend, with bytecode: "cold" runs pass
``--no-cache``; "cold, writing the cache" starts from an empty cache folder each time (what the
entries and the run's record cost to write); "warm" replays the run's record: every file is as it
was (target: <= 0.5 x bare glslang); "touched" is warm over a copy of the files whose times are
set anew before each run (a ``touch``, a fresh checkout): each file is read and hashed again,
none linted. The files are written RACY_SECONDS before the warm cache is filled: a record trusts
only file times older than that (shaderlab.commands.lint_record).

All commands of one repeat run back to back, round-robin, so that a busy machine slows them
alike; figures are the best of N wall times, and the median.

The floor, last: what any Python front end over glslang pays before its own work (the
interpreter's start, glslang's fixed cost: its built-in symbol tables, and the compiles split
over the cores), against what is left of 1.3 times bare glslang for everything else, and what
shaderlab's own work (parsing the ASTs, running the rules) takes of CPU, over the cores.
"""
from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from shaderlab.commands.lint_record import NAMESPACE as RUNS
from shaderlab.commands.lint_record import RACY_SECONDS
from shaderlab.compile import BACKEND_VAR, find_compiler, glslang_version
from shaderlab.compile.cache import CACHE_DIR_VAR, NO_CACHE_VAR

VERTEX = """#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;
out vec3 vPosition;
out vec3 vNormal;

void main() {
    vec4 world = model * vec4(position, 1.0);
    vPosition = world.xyz;
    vNormal = normalize(normalMatrix * normal) * VARIANT;
    gl_Position = projection * view * world;
}
"""
FRAGMENT = """#version 330 core
in vec3 vPosition;
in vec3 vNormal;
uniform vec3 lightPosition;
uniform vec3 cameraPosition;
uniform vec3 ambient;
uniform vec3 diffuse;
uniform vec3 specular;
uniform float shininess;
out vec4 fragColor;

vec3 phong(vec3 n, vec3 l, vec3 v) {
    float lambert = max(dot(n, l), 0.0);
    vec3 r = reflect(-l, n);
    float highlight = lambert > 0.0 ? pow(max(dot(r, v), 0.0), shininess) : 0.0;
    return ambient + diffuse * lambert + specular * highlight;
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(lightPosition - vPosition);
    vec3 v = normalize(cameraPosition - vPosition);
    fragColor = vec4(phong(n, l, v) * VARIANT, 1.0);
}
"""
# The glslang stage alone, as lint runs it (same pairing by folder and stem, same backend
# choice), without importing shaderlab.lint.api: that module loads every rule family.
COMPILE_ONLY = """
import sys
from pathlib import Path
from shaderlab.compile import check_shaders, find_compiler
from shaderlab.glsl.stages import Stage, detect_stage
files = [(detect_stage(Path(name), Path(name).read_text()), Path(name)) for name in sys.argv[1:]]
groups = {}
for stage, path in files:
    groups.setdefault((path.parent, path.stem), []).append((stage, path))
singles = [group[0] for group in groups.values() if len(group) == 1]
programs = [sorted(group, key=lambda item: item[0] is not Stage.VERTEX) for group in groups.values()
            if len(group) > 1]
check_shaders(find_compiler(), singles, programs)
"""
BACKENDS = ("in-process", "process")
CACHES = ("installed (.pyc)", "no bytecode cache")


def write_corpus(folder: Path, count: int, paired: bool) -> list[str]:
    paths = []
    for index in range(count // 2):
        variant = f"{1.0 + index / 1000:.3f}"
        vertex_stem, fragment_stem = (f"p{index}", f"p{index}") if paired else (f"v{index}", f"f{index}")
        for name, text in ((f"{vertex_stem}.vert", VERTEX), (f"{fragment_stem}.frag", FRAGMENT)):
            path = folder / name
            path.write_text(text.replace("VARIANT", variant))
            paths.append(str(path))
    return paths


def wall_time(argv: Sequence[str], env: dict[str, str] | None) -> float:
    start = time.perf_counter()
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, check=False)
    elapsed = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise SystemExit(f"{argv[0]} failed with exit code {done.returncode}")
    return elapsed


def lint_env(cache: Path | None, backend: str) -> dict[str, str]:
    env = dict(os.environ)
    env.pop(BACKEND_VAR, None)
    if backend == "process":
        env[BACKEND_VAR] = "process"
    if cache is not None:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = str(cache)
    return env


def measure(commands: dict[str, tuple[list[str], dict[str, str] | None]], repeat: int,
            before: dict[str, Callable[[], None]] | None = None) -> dict[str, list[float]]:
    """Each command's wall times; ``before[label]`` runs ahead of each run of that command,
    untimed."""
    times: dict[str, list[float]] = {label: [] for label in commands}
    for _ in range(repeat):
        for label, (argv, env) in commands.items():
            if before and label in before:
                before[label]()
            used = _children_cpu()
            times[label].append(wall_time(argv, env))
            # CPU time too (the process and every child it waited for): less at the mercy of a
            # busy machine than wall time, for telling small differences apart
            times.setdefault(f"{label} cpu", []).append(_children_cpu() - used)
    return times


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def cache_env(env: dict[str, str], folder: Path) -> dict[str, str]:
    return {**env, CACHE_DIR_VAR: str(folder)}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--files", type=int, default=200)
    parser.add_argument("--cache-only", action="store_true",
                        help="only bare glslang, cold lint and the cache's runs (in-process, .pyc)")
    args = parser.parse_args(argv)
    compiler = find_compiler()
    lint = [str(Path(sys.executable).parent / "shaderlab"), "lint"]
    shaderlab = [*lint, "--no-cache"]
    compile_only = [sys.executable, "-c", COMPILE_ONLY]
    print(f"glslangValidator {glslang_version(compiler)}, {os.cpu_count()} cores, best of {args.repeat} "
          f"(median), load average {os.getloadavg()[0]:.1f} at start")
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "pycache"
        one = write_corpus(Path(tmp), 2, False)[1]
        for backend in BACKENDS:  # warm the bytecode cache
            wall_time([*shaderlab, one], lint_env(cache, backend))
            wall_time([*compile_only, one], lint_env(cache, backend))
        corpora = {}
        for paired in (False, True):
            folder = Path(tmp) / ("paired" if paired else "single")
            folder.mkdir()
            corpora[paired] = write_corpus(folder, args.files, paired)
        # The same unpaired files under a [tool.shaderlab] that selects only the foundation's checks
        # (glslang's codes, SL101/SL102): no AST is parsed and the AST rules do not run.
        glslang_only = Path(tmp) / "glslang_only"
        glslang_only.mkdir()
        (glslang_only / "pyproject.toml").write_text(
            '[tool.shaderlab]\nselect = ["GL", "SL101", "SL102"]\n')
        only_files = write_corpus(glslang_only, args.files, False)
        commands: dict[str, tuple[list[str], dict[str, str] | None]] = {
            "lint glslang only": ([*shaderlab, *only_files], lint_env(cache, BACKENDS[0])),
        }
        for paired, files in corpora.items():
            commands[f"bare {paired}"] = ([compiler.path, *files], compiler.child_env())
            for backend in BACKENDS:
                for how in CACHES:
                    if args.cache_only and (backend, how) != (BACKENDS[0], CACHES[0]):
                        continue
                    env = lint_env(cache if how == CACHES[0] else None, backend)
                    commands[f"lint {paired} {backend} {how}"] = ([*shaderlab, *files], env)
                    commands[f"compile {paired} {backend} {how}"] = ([*compile_only, *files], env)
        for backend in BACKENDS:
            for how in CACHES:
                env = lint_env(cache if how == CACHES[0] else None, backend)
                commands[f"one {backend} {how}"] = ([*shaderlab, one], env)
        if args.cache_only:
            commands = {k: v for k, v in commands.items() if k.startswith(("bare", "lint True", "lint False"))}
        commands["python start"] = ([sys.executable, "-c", "pass"], lint_env(cache, BACKENDS[0]))
        commands["bare one"] = ([compiler.path, one], compiler.child_env())
        before = cache_commands(commands, lint, corpora, Path(tmp), lint_env(cache, BACKENDS[0]))
        times = measure(commands, args.repeat, before)
        if args.cache_only:
            return report_cache(times, args.files)
        analysis = analysis_cpu([Path(name) for name in corpora[False]])
    code = report(times, args.files)
    code = max(code, report_cache(times, args.files))
    floor(times, analysis)
    return code


def cache_commands(commands: dict[str, tuple[list[str], dict[str, str] | None]], lint: list[str],
                   corpora: dict[bool, list[str]], tmp: Path, env: dict[str, str],
                   ) -> dict[str, Callable[[], None]]:
    """The cache's commands for both corpora (filled in ``commands``), and what runs before each
    run of one: the cold, writing run starts from a cache without lint entries (the identities
    of shaderlab's code and of glslang, hashed once per installation, stay)."""
    before: dict[str, Callable[[], None]] = {}
    env = {k: v for k, v in env.items() if k != NO_CACHE_VAR}
    copies = {paired: _copy(files, tmp / f"touched-{paired}") for paired, files in corpora.items()}
    time.sleep(RACY_SECONDS)  # the files' times old enough for a record to trust them
    for paired, files in corpora.items():
        warm, writing = tmp / f"warm-cache-{paired}", tmp / f"writing-cache-{paired}"
        touched = tmp / f"touched-cache-{paired}"
        wall_time([*lint, *files], cache_env(env, warm))  # fills it
        wall_time([*lint, *files], cache_env(env, writing))
        wall_time([*lint, *copies[paired]], cache_env(env, touched))
        commands[f"warm {paired}"] = ([*lint, *files], cache_env(env, warm))
        commands[f"writing {paired}"] = ([*lint, *files], cache_env(env, writing))
        commands[f"touched {paired}"] = ([*lint, *copies[paired]], cache_env(env, touched))
        before[f"writing {paired}"] = lambda folder=writing: _empty(folder)
        before[f"touched {paired}"] = lambda names=copies[paired]: _touch(names)
    return before


def _copy(files: list[str], folder: Path) -> list[str]:
    folder.mkdir()
    for name in files:
        shutil.copyfile(name, folder / Path(name).name)
    return [str(folder / Path(name).name) for name in files]


def _touch(files: list[str]) -> None:
    """New times for every file, a different second each run; the content stays."""
    when = time.time() - 10 - time.monotonic() % 1000
    for name in files:
        os.utime(name, (when, when))


def _empty(cache: Path) -> None:
    """A cache without lint's entries and records (the identities stay)."""
    for namespace in ("lint", RUNS):
        shutil.rmtree(cache / namespace, ignore_errors=True)


def analysis_cpu(files: list[Path]) -> float:
    """CPU seconds to parse the files' ASTs and run every rule on them (bench_rules.py)."""
    from bench_rules import rules_cost

    parse, rules = rules_cost(files)
    return parse + rules


def floor(times: dict[str, list[float]], analysis: float) -> None:
    from shaderlab.compile.libglslang import worker_count

    cores = worker_count()  # the cores lint's shares use
    bare, one = min(times["bare False"]), min(times["bare one"])
    start = min(times["python start"])
    least = start + one + (bare - one) / cores
    left = 1.3 * bare - least
    print(f"floor for a Python front end over glslang, unpaired files on {cores} cores: Python's "
          f"start {start * 1000:.1f} + glslang's fixed cost {one * 1000:.1f} (one file) + the "
          f"compiles {(bare - one) / cores * 1000:.1f} = {least * 1000:.1f} ms ({least / bare:.2f} "
          f"of bare); 1.3 x bare leaves {left * 1000:.1f} ms for everything else, and parsing the "
          f"ASTs and running the rules alone take {analysis * 1000:.1f} ms of CPU "
          f"({analysis / cores * 1000:.1f} ms on {cores} cores, imports and I/O not counted)")


def _ms(times: dict[str, list[float]], label: str) -> str:
    return f"{min(times[label]) * 1000:7.1f} ms ({statistics.median(times[label]) * 1000:6.1f})"


def report_cache(times: dict[str, list[float]], count: int) -> int:
    """The cache's figures: cold, cold writing the entries, warm; 1 when warm misses its target."""
    ok = True
    print(f"the cache of findings, in-process, {CACHES[0]}, {count} files (best, median):")
    for paired in (False, True):
        bare = min(times[f"bare {paired}"])
        cold = min(times[f"lint {paired} {BACKENDS[0]} {CACHES[0]}"])
        writing, warm = min(times[f"writing {paired}"]), min(times[f"warm {paired}"])
        print(f"    {'linked pairs' if paired else 'no pairs':12}: glslang bare {_ms(times, f'bare {paired}')}; "
              f"cold (--no-cache) {_ms(times, f'lint {paired} {BACKENDS[0]} {CACHES[0]}')}; cold, writing "
              f"the cache {_ms(times, f'writing {paired}')} = {writing / cold:4.2f} x cold; warm "
              f"{_ms(times, f'warm {paired}')} = {warm / bare:4.2f} x bare (target <= 0.5), "
              f"{cold / warm:4.1f} x faster than cold")
        cpu = {label: min(times[f"{label} cpu"]) for label in
               (f"bare {paired}", f"lint {paired} {BACKENDS[0]} {CACHES[0]}", f"writing {paired}",
                f"warm {paired}")}
        bare_cpu, cold_cpu, writing_cpu, warm_cpu = cpu.values()
        touched, touched_cpu = min(times[f"touched {paired}"]), min(times[f"touched {paired} cpu"])
        print(f"    {'':12}  CPU time (best): bare {bare_cpu * 1000:.1f} ms, cold {cold_cpu * 1000:.1f}, "
              f"writing {writing_cpu * 1000:.1f} = {writing_cpu / cold_cpu:4.2f} x cold, warm "
              f"{warm_cpu * 1000:.1f} = {warm_cpu / bare_cpu:4.2f} x bare")
        print(f"    {'':12}  every file touched (read and hashed, none linted): {_ms(times, f'touched {paired}')} "
              f"= {touched / bare:4.2f} x bare; CPU {touched_cpu * 1000:.1f} ms = {touched_cpu / bare_cpu:4.2f} x bare")
        ok = ok and warm / bare <= 0.5
    start, start_cpu = min(times["python start"]), min(times["python start cpu"])
    print(f"    python -c pass {_ms(times, 'python start')} = {start / min(times['bare False']):4.2f} x bare "
          f"(no pairs); CPU {start_cpu * 1000:.1f} ms = {start_cpu / min(times['bare False cpu']):4.2f} x bare")
    return 0 if ok else 1


def report(times: dict[str, list[float]], count: int) -> int:
    def ms(label: str) -> str:
        return _ms(times, label)

    ok = True
    for paired in (False, True):
        bare = min(times[f"bare {paired}"])
        label = f"{count} files, " + (f"{count // 2} linked pairs" if paired else "no pairs")
        print(f"{label}: glslang bare {ms(f'bare {paired}')}")
        for backend in BACKENDS:
            for how in CACHES:
                lint = min(times[f"lint {paired} {backend} {how}"])
                only = min(times[f"compile {paired} {backend} {how}"])
                print(f"    shaderlab lint, {backend:10} {how:18} {ms(f'lint {paired} {backend} {how}')}"
                      f"  ratio {lint / bare:5.2f} (target <= 1.3);  compile only "
                      f"{ms(f'compile {paired} {backend} {how}')} ratio {only / bare:5.2f}")
                ok = ok and (backend != BACKENDS[0] or lint / bare <= 1.3)
    only = min(times["lint glslang only"])
    print(f"    shaderlab lint, foundation checks only (select = GL, SL101, SL102: no AST, none of "
          f"the AST rules), in-process {CACHES[0]}: {ms('lint glslang only')}  ratio "
          f"{only / min(times['bare False']):5.2f}")
    for backend in BACKENDS:
        for how in CACHES:
            single = min(times[f"one {backend} {how}"])
            print(f"one file, whole process, {backend:10} {how:18} {ms(f'one {backend} {how}')} (target <= 300)")
            ok = ok and (backend != BACKENDS[0] or single <= 0.3)
    print("all targets met (default backend)" if ok else "a target is missed (default backend)")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
