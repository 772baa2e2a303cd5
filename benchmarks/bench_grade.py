"""Does grading cost more than checking the same work one spec at a time?

Run: ``python benchmarks/bench_grade.py [--students N] [--check-students M]``. Generates a class of
N submissions (default 100) x 3 parts from tests/student_shaders (correct and wrong variants
cycled deterministically, no runaways) and measures, as whole processes:

- ``shaderlab grade shader_specs/assignment.yaml CLASS --out OUT --no-pictures`` with ``-j 1``
  and ``-j 2`` (and ``-j 2`` with the pictures, which checking does not draw: reported apart);
- the same work checked one by one: ``shaderlab check SPEC --shader STAGE=FILE`` for each part
  of each submission, one process after another (on M submissions, default all, scaled to N).

Target: grade -j 1 seconds per submission <= check's. Printed as seconds per submission.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUBRIC = ROOT / "shader_specs" / "assignment.yaml"
STUDENTS = ROOT / "tests" / "student_shaders"
PARTS = (("gouraud.vert", "gouraud", "vertex", "gouraud_vertex.yaml"),
         ("phong.frag", "phong", "fragment", "phong_fragment.yaml"),
         ("blinn_phong.frag", "blinn_phong", "fragment", "blinn_phong_fragment.yaml"))
SHADERLAB = [sys.executable, "-m", "shaderlab"]


def _variants(prefix: str, extension: str) -> list[Path]:
    """Correct variants first, then the mistakes, for one part (by file name prefix)."""
    found = []
    for kind in ("correct", "wrong"):
        found += sorted(p for p in (STUDENTS / kind).glob(f"{prefix}_*{extension}")
                        if not (prefix == "phong" and p.name.startswith("phong_multi")))
    return [p for p in found if not (prefix == "phong" and p.name.startswith("blinn"))]


def make_class(folder: Path, count: int) -> None:
    for index in range(count):
        student = folder / f"student_{index:03d}"
        student.mkdir(parents=True)
        for file_name, prefix, _, _ in PARTS:
            variants = _variants(prefix, Path(file_name).suffix)
            (student / file_name).write_bytes(variants[(index * 7 + len(prefix)) % len(variants)].read_bytes())


# This checkout's code, with this interpreter's folder first on PATH as an installed console
# script (or an activated environment) has it: glslang is then found as shaderlab's users find it.
ENV = {**os.environ, "PYTHONPATH": str(ROOT),
       "PATH": os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")}


def timed(command: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT, env=ENV)
    return time.perf_counter() - started


def check_one_by_one(folder: Path, count: int) -> float:
    started = time.perf_counter()
    for student in sorted(folder.iterdir())[:count]:
        for file_name, _, stage, spec in PARTS:
            # exit 1 (a wrong shader) is a normal outcome here
            subprocess.run([*SHADERLAB, "check", str(ROOT / "shader_specs" / spec),
                            "--shader", f"{stage}={student / file_name}"], check=False,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT, env=ENV)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=100)
    parser.add_argument("--check-students", type=int, default=None,
                        help="check only this many one by one and scale (default: all)")
    args = parser.parse_args()
    n = args.students
    checked = args.check_students or n
    with tempfile.TemporaryDirectory() as temp:
        folder = Path(temp) / "class"
        make_class(folder, n)
        print(f"class: {n} submissions x {len(PARTS)} parts ({os.cpu_count()} cores)")
        figures = {}
        for jobs in (1, 2):
            seconds = timed([*SHADERLAB, "grade", str(RUBRIC), str(folder), "--out", str(Path(temp) / f"out{jobs}"),
                             "--no-pictures", "-j", str(jobs), "--format", "json"])
            figures[f"grade -j {jobs}"] = seconds / n
        seconds = timed([*SHADERLAB, "grade", str(RUBRIC), str(folder), "--out", str(Path(temp) / "pictures"),
                         "-j", "2", "--format", "json"])
        figures["grade -j 2 with pictures"] = seconds / n
        figures["check one by one"] = check_one_by_one(folder, checked) / checked
    for name, per_submission in figures.items():
        print(f"{name:<28} {per_submission:6.3f} s per submission")
    ratio = figures["grade -j 1"] / figures["check one by one"]
    print(f"grade -j 1 / check one by one = {ratio:.2f} (target <= 1.0)")
    print(f"grade -j 2 / check one by one = {figures['grade -j 2'] / figures['check one by one']:.2f}")


if __name__ == "__main__":
    main()
