"""How close is a small ``shaderlab check`` or ``grade`` to a plain moderngl process doing the same?

Run: ``python benchmarks/bench_start.py [--repeat N] [--students N] [--no-grade] [--no-folder]
[--against CHECKOUT]``.
Measures whole processes, in turns within each repeat (so that other work on the machine slows
all alike), best and median of N:

- ``python -m shaderlab check ONE.yaml``: a generated spec with one fragment case, against a plain
  process that imports moderngl and numpy, makes an EGL context, links the same shader, draws the
  one pixel, reads it back and compares it. Goal: at most 1.3 x the plain process. Both with this
  environment's bytecode as it is, and with a warm bytecode cache (``PYTHONPYCACHEPREFIX`` in a
  temporary folder), as after ``pip install``; each with a warm cache of compiles (the spec
  checked before, as a user checks again) and a cold one (no entry for the spec, as after an
  edit of its shader: the compile, and writing its entry).
- ``python -m shaderlab check shader_specs/`` (the shipped specs) as one process, and with
  ``--examples 0``. Goal: at most 4 s.
- ``check_spec`` in this process, specs one after another (``--examples 0``): with the GPU jobs
  on one warm worker, against a child per spec (the worker's share of the figures above).
- ``python -m shaderlab grade shader_specs/assignment.yaml CLASS -j 2 --no-pictures`` on a
  generated class (benchmarks/bench_grade.py's generator), seconds per part against the plain
  one-case process. Goal: at most 1.0.

``--against CHECKOUT`` times another checkout's one-case check (without bytecode; with it, warm
and cold compiles) and grade in the same turns.

The commands run with this interpreter's folder first on PATH, as an installed ``shaderlab``
console script (or an activated environment) runs.
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_grade import PARTS, RUBRIC, make_class  # noqa: E402

CHECK_NAMESPACE = "check"  # shaderlab.compile.check_cache.NAMESPACE, not imported: the runs time it

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "shader_specs"
ONE_CASE_GOAL = 1.3
FOLDER_GOAL_SECONDS = 4.0
PART_GOAL = 1.0

FRAGMENT = """#version 430
flat in vec4 varyingColor;
out vec4 fragColor;
void main() { fragColor = varyingColor; }
"""
SPEC = """name: one case
fragment: one.frag
model: passthrough
samples: 0
cases:
  - name: a color
    varyingColor: [0.9, 0.5, 0.2, 0.5]
"""
# The same work without shaderlab: the context, the link, one point drawn, read back, compared.
PLAIN = """import sys
import moderngl
import numpy as np

ctx = moderngl.create_standalone_context(backend="egl", libgl="libGL.so.1", libegl="libEGL.so.1")
vertex = '''#version 430
in vec2 position; in vec4 color; flat out vec4 varyingColor;
void main() { varyingColor = color; gl_Position = vec4(position, 0.0, 1.0); gl_PointSize = 1.0; }
'''
program = ctx.program(vertex_shader=vertex, fragment_shader=open(sys.argv[1]).read())
target = ctx.framebuffer([ctx.renderbuffer((1, 1), components=4, dtype="f4")])
target.use()
case = np.array([[0.0, 0.0, 0.9, 0.5, 0.2, 0.5]], dtype="f4")
vao = ctx.vertex_array(program, [(ctx.buffer(case.tobytes()), "2f 4f", "position", "color")])
vao.render(moderngl.POINTS)
pixel = np.frombuffer(target.read(components=4, dtype="f4"), dtype="f4")
sys.exit(0 if np.allclose(pixel, case[0, 2:], atol=1e-6) else 1)
"""


def environment(pycache: Path | None = None, root: Path = ROOT, cache: Path | None = None) -> dict[str, str]:
    """``cache``: the folder of check's cache of compiles (shaderlab.compile.check_cache); in a
    folder named ``cold`` the compiles' entries are removed before every run (timed does it), as
    after an edit of the shader: the digests of shaderlab's and glslang's files stay."""
    env = {**os.environ, "PYTHONPATH": str(root),
           "PATH": os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")}
    env.pop("SHADERLAB_NO_CACHE", None)
    if cache is not None:
        env["SHADERLAB_CACHE_DIR"] = str(cache)
    if pycache is not None:
        env["PYTHONPYCACHEPREFIX"] = str(pycache)
        env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


def timed(command: list[str], env: dict[str, str], ok: tuple[int, ...] = (0,)) -> float:
    cache = env.get("SHADERLAB_CACHE_DIR")
    if cache is not None and Path(cache).name == "cold":
        shutil.rmtree(Path(cache, CHECK_NAMESPACE), ignore_errors=True)
    started = time.perf_counter()
    # From the checkout the environment names: ``python -m`` puts the working folder first on
    # sys.path, ahead of PYTHONPATH.
    done = subprocess.run(command, env=env, cwd=env.get("PYTHONPATH", ROOT), stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE)
    seconds = time.perf_counter() - started
    if done.returncode not in ok:
        raise SystemExit(f"{' '.join(command)} exited {done.returncode}: {done.stderr.decode()[-500:]}")
    return seconds


def measure(commands: dict[str, tuple[list[str], dict[str, str], tuple[int, ...]]],
            repeat: int) -> dict[str, list[float]]:
    """Each command once per repeat, in turns."""
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(repeat):
        for name, (command, env, ok) in commands.items():
            times[name].append(timed(command, env, ok))
    return times


def show(name: str, seconds: list[float]) -> None:
    print(f"  {name:<40} best {min(seconds):6.3f} s   median {statistics.median(seconds):6.3f} s")


def ratio_line(what: str, over: list[float], under: list[float], goal: float, scale: float = 1.0) -> None:
    best = min(over) / scale / min(under)
    median = statistics.median(over) / scale / statistics.median(under)
    verdict = "meets" if best <= goal else "misses"
    print(f"  {what:<40} best {best:5.2f}   median {median:5.2f}   (goal <= {goal}: {verdict})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--students", type=int, default=6, help="the generated class's size (x 3 parts)")
    parser.add_argument("--no-grade", action="store_true")
    parser.add_argument("--no-folder", action="store_true")
    parser.add_argument("--against", type=Path, default=None, metavar="CHECKOUT",
                        help="also time another checkout's check of the one-case spec and its grade, in the same turns")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as temp:
        work = Path(temp)
        (work / "one.frag").write_text(FRAGMENT)
        (work / "one.yaml").write_text(SPEC)
        (work / "plain.py").write_text(PLAIN)
        cache = work / "pycache"
        warm, cold = work / "compiles" / "warm", work / "compiles" / "cold"
        plain = [sys.executable, str(work / "plain.py"), str(work / "one.frag")]
        check = [sys.executable, "-m", "shaderlab", "check", str(work / "one.yaml")]
        timed(check, environment(cache, cache=warm))  # fills the bytecode cache and the compiles'
        timed(check, environment(cache=warm))
        timed(check, environment(cache=cold))  # the identities' digests of the cold folder
        timed(plain, environment(cache))
        print(f"one spec, one case ({os.cpu_count()} cores, {args.repeat} repeats, in turns; "
              f"load average {os.getloadavg()[0]:.1f})")
        commands = {"plain": (plain, environment(), (0,)),
                    "check": (check, environment(cache=warm), (0,)),
                    "check, cold compiles": (check, environment(cache=cold), (0,)),
                    "plain, bytecode cache": (plain, environment(cache), (0,)),
                    "check, bytecode cache": (check, environment(cache, cache=warm), (0,)),
                    "check, bytecode cache, cold compiles": (check, environment(cache, cache=cold), (0,))}
        if args.against is not None:
            other = args.against.resolve()
            against_warm, against_cold = work / "compiles-against" / "warm", work / "compiles-against" / "cold"
            commands[f"check of {args.against}"] = (check, environment(root=other), (0,))
            commands[f"check of {args.against}, bytecode cache"] = (
                check, environment(cache, root=other, cache=against_warm), (0,))
            commands[f"check of {args.against}, bytecode, cold compiles"] = (
                check, environment(cache, root=other, cache=against_cold), (0,))
            timed(check, environment(cache, root=other, cache=against_warm))
            timed(check, environment(cache, root=other, cache=against_cold))
        one = measure(commands, args.repeat)
        for name, seconds in one.items():
            show(name, seconds)
        ratio_line("check / plain", one["check"], one["plain"], ONE_CASE_GOAL)
        ratio_line("check / plain, cold compiles", one["check, cold compiles"], one["plain"], ONE_CASE_GOAL)
        ratio_line("check / plain, bytecode cache", one["check, bytecode cache"], one["plain, bytecode cache"],
                   ONE_CASE_GOAL)
        ratio_line("check / plain, bytecode, cold compiles", one["check, bytecode cache, cold compiles"],
                   one["plain, bytecode cache"], ONE_CASE_GOAL)
        if args.against is not None:
            ratio_line(f"check of {args.against} / plain", one[f"check of {args.against}"], one["plain"],
                       ONE_CASE_GOAL)
            ratio_line(f"check of {args.against} / plain, bytecode", one[f"check of {args.against}, bytecode cache"],
                       one["plain, bytecode cache"], ONE_CASE_GOAL)
            ratio_line(f"check of {args.against} / plain, bytecode, cold",
                       one[f"check of {args.against}, bytecode, cold compiles"], one["plain, bytecode cache"],
                       ONE_CASE_GOAL)
        gpu_jobs(work / "one.yaml", args.repeat)
        if not args.no_folder:
            folder(args.repeat)
        if not args.no_grade:
            grade(work, args.students, args.repeat, plain, args.against)


def gpu_jobs(one: Path, repeat: int) -> None:
    """Each spec checked in turns on the worker and in a child of its own, wall time per spec."""
    sys.path.insert(0, str(ROOT))
    from shaderlab.check.run import CheckOptions, check_spec
    from shaderlab.check.workers import gpu_workers
    from shaderlab.compile import find_compiler
    from shaderlab.sandbox.job import preload

    preload("shaderlab.check.run")
    compiler = find_compiler()
    specs = [one, SHIPPED / "phong_fragment.yaml", SHIPPED / "gouraud_vertex.yaml"]
    times: dict[str, list[float]] = {"worker": [], "child per spec": []}
    with gpu_workers() as workers:
        workers.start()
        check_spec(one, options=CheckOptions(examples=0, workers=workers), compiler=compiler)  # warm
        for _ in range(repeat):
            for spec in specs:
                for name, options in (("worker", CheckOptions(examples=0, workers=workers)),
                                      ("child per spec", CheckOptions(examples=0))):
                    started = time.perf_counter()
                    if not check_spec(spec, options=options, compiler=compiler).passed:
                        raise SystemExit(f"{spec} failed")
                    times[name].append(time.perf_counter() - started)
    print(f"check_spec in this process, {len(specs)} specs in turns, --examples 0, seconds per spec")
    for name, seconds in times.items():
        show(name, seconds)
    print(f"  {'worker / child per spec':<40} median "
          f"{statistics.median(times['worker']) / statistics.median(times['child per spec']):5.2f}")


def folder(repeat: int) -> None:
    print("the shipped specs folder as one process")
    command = [sys.executable, "-m", "shaderlab", "check", str(SHIPPED)]
    times = measure({"check shader_specs/": (command, environment(), (0,)),
                     "check shader_specs/ --examples 0": ([*command, "--examples", "0"], environment(), (0,))},
                    max(1, repeat // 2))
    for name, seconds in times.items():
        show(name, seconds)
        verdict = "meets" if min(seconds) <= FOLDER_GOAL_SECONDS else "misses"
        print(f"  {'':<40} (goal <= {FOLDER_GOAL_SECONDS:.0f} s: {verdict})")


def grade(work: Path, students: int, repeat: int, plain: list[str], against: Path | None = None) -> None:
    make_class(work / "class", students)
    parts = students * len(PARTS)
    print(f"grade -j 2 of a generated class: {students} submissions x {len(PARTS)} parts")
    command = [sys.executable, "-m", "shaderlab", "grade", str(RUBRIC), str(work / "class"), "--out",
               str(work / "grades"), "--no-pictures", "-j", "2", "--format", "json"]
    commands = {"plain one-case process": (plain, environment(), (0,)), "grade -j 2": (command, environment(), (0,))}
    if against is not None:
        commands[f"grade -j 2 of {against}"] = (command, environment(root=against.resolve()), (0,))
    times = measure(commands, repeat)
    for name, seconds in times.items():
        show(name if name.startswith("plain") else f"{name}, whole class", seconds)
    for name, seconds in times.items():
        if not name.startswith("plain"):
            print(f"  {name + ' per part':<40} best {min(seconds) / parts:6.3f} s   "
                  f"median {statistics.median(seconds) / parts:6.3f} s")
            ratio_line(f"{name} per part / plain", seconds, times["plain one-case process"], PART_GOAL, parts)


if __name__ == "__main__":
    main()
