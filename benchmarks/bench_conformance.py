"""Does lint's exit status say what a conformance suite expects: pass or fail, per shader?

Run: ``python benchmarks/bench_conformance.py MANIFEST [MANIFEST ...] [--show] [--by-class]``.

MANIFEST is a TSV with columns file (relative to the manifest's folder), stage and expected
(``pass`` or ``fail``), and optionally class (the chapter or kind of the test), e.g. glslang's
own compile tests. Several manifests are run one after the other, each with its own table, and
then all of them together. Each file is linted alone, copied into
a folder of its own (so that no same-stem partner is linked with it) and given its stage, the
way ``shaderlab lint --stage STAGE FILE`` would, once plain and once with ``--driver``; the run's
exit status (0 = pass, anything else = fail) is compared with ``expected``. For reference the
same files are judged by each compiler alone: bare ``glslangValidator -S STAGE FILE`` (fail on a
non-zero exit) and this machine's GL driver (fail on an error in its compile log or a crash),
and by the policies lint does not follow, read from the same --driver findings: glslang decides
and the driver only warns; failing whenever either compiler rejects, for any reason; and a
limit yields to the other compiler's acceptance but two limits fail.
Printed: agreement with the expectation per verdict source, and the confusion counts; with
``--by-class``, the agreement of each source per class of the manifest's class column.
"""
from __future__ import annotations

import argparse
import csv
import shutil
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path
from typing import NamedTuple

from shaderlab.commands.lint import exit_code
from shaderlab.compile import find_compiler
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError
from shaderlab.glsl.stages import GLSLANG_STAGE, Stage, parse_stage_name
from shaderlab.lint.api import lint_paths
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.rules.driver import driver_messages

SOURCES = ("glslang alone", "driver alone", "lint", "lint --driver (a limit yields to the other compiler)",
           "lint --driver, glslang decides and the driver warns",
           "lint --driver, failing when either rejects (limits too)",
           "lint --driver, a limit yields, but both compilers' limits fail")
LIMIT_SUFFIX = "(glslang's own limit: with --driver the GL driver's verdict decides)"


class Test(NamedTuple):
    path: Path
    stage: Stage
    expected: str  # "pass" or "fail"
    kind: str = ""  # the manifest's class column, if it has one


def read_manifest(manifest: Path) -> list[Test]:
    with manifest.open(newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle, delimiter="\t"))
    return [Test(manifest.parent / r["file"], parse_stage_name(r["stage"]), r["expected"], r.get("class") or "")
            for r in rows]


def glslang_verdicts(tests: list[Test]) -> list[str]:
    compiler = find_compiler()
    verdicts = []
    for test in tests:
        done = subprocess.run([compiler.path, "-S", GLSLANG_STAGE[test.stage], str(test.path)], capture_output=True,
                              env=compiler.child_env(), timeout=60, check=False)
        verdicts.append("pass" if done.returncode == 0 else "fail")
    return verdicts


def driver_verdicts(tests: list[Test]) -> list[str]:
    # The driver reads bytes: a file that is not UTF-8 (lint refuses it) still gets its verdict.
    files = [ShaderFile(test.path, test.stage, test.path.read_text(encoding="utf-8", errors="replace"))
             for test in tests]
    messages = driver_messages([[file] for file in files])
    return ["fail" if any(m[3] in ("error", "crash") for m in messages[str(f.path)]) else "pass"
            for f in files]


def lint_verdicts(tests: list[Test], driver: bool) -> list[list[str]]:
    """The exit status's verdict; with the driver also those of the policies lint does not
    follow, read from the same findings (SOURCES[3:])."""
    verdicts: list[list[str]] = []
    with tempfile.TemporaryDirectory() as work:
        for index, test in enumerate(tests):
            folder = Path(work) / str(index)
            folder.mkdir()
            copy = folder / test.path.name
            shutil.copyfile(test.path, copy)
            try:
                result = lint_paths([str(copy)], stage=test.stage, driver=driver)
            except ShaderlabError:  # the command prints it and exits 2 (e.g. glslang crashed)
                verdicts.append(["fail"] * 4)
                continue
            if result.problems:  # a file lint cannot check (exit 2) fails under every policy
                verdicts.append(["fail"] * 4)
                continue
            verdicts.append(policies(result.diagnostics, exit_code(result, strict=False) != 0))
    return verdicts


def policies(found: list[Diagnostic], failed: bool) -> list[str]:
    """[this policy, glslang decides, either rejects, both limits fail] for one file."""
    own = any(d.severity is Severity.ERROR and d.code.startswith("SL") and not d.code.startswith("SL8")
              for d in found)
    glslang_limit = any(d.code.startswith("GL") and d.message.endswith(LIMIT_SUFFIX) for d in found)
    glslang = glslang_limit or any(d.code.startswith("GL") and d.severity is Severity.ERROR for d in found)
    driver = [d for d in found if d.code == "SL801"]
    driver_limit = bool(driver) and all(d.severity is Severity.WARNING for d in driver)
    return ["fail" if v else "pass" for v in (
        failed, own or glslang, own or glslang or bool(driver),
        failed or (glslang_limit and driver_limit))]


def report(tests: list[Test], verdicts: dict[str, list[str]], show: bool) -> list[str]:
    lines = ["| verdicts from | agree | fail→fail | pass→pass | fail→pass (missed) | pass→fail (false alarm) |",
             "| --- | --- | --- | --- | --- | --- |"]
    for source, found in verdicts.items():
        pairs = Counter((t.expected, v) for t, v in zip(tests, found))
        agree = pairs["fail", "fail"] + pairs["pass", "pass"]
        lines.append(f"| {source} | {agree}/{len(tests)} ({agree / len(tests):.1%}) | {pairs['fail', 'fail']} | "
                     f"{pairs['pass', 'pass']} | {pairs['fail', 'pass']} | {pairs['pass', 'fail']} |")
    if show:
        lines.append("")
        lines.append("file\texpected\t" + "\t".join(verdicts))
        for index, test in enumerate(tests):
            row = [verdicts[s][index] for s in verdicts]
            if any(v != test.expected for v in row):
                lines.append(f"{test.path.name}\t{test.expected}\t" + "\t".join(row))
    return lines


def by_class(tests: list[Test], verdicts: dict[str, list[str]]) -> list[str]:
    """Per class of the manifest: how many tests, and how many each compiler alone, lint and
    lint --driver (its policy) get right."""
    kinds = list(dict.fromkeys(t.kind for t in tests))
    shown = dict(zip(("glslang alone", "driver alone", "lint", "lint --driver"), SOURCES[:4]))
    lines = ["| class | tests | " + " | ".join(shown) + " |", "| --- | --- |" + " --- |" * len(shown)]
    for kind in kinds:
        members = [i for i, t in enumerate(tests) if t.kind == kind]
        cells = [str(sum(verdicts[source][i] == tests[i].expected for i in members)) for source in shown.values()]
        lines.append(f"| {kind or '(none)'} | {len(members)} | " + " | ".join(cells) + " |")
    return lines


def judge(tests: list[Test]) -> dict[str, list[str]]:
    plain = [row[0] for row in lint_verdicts(tests, driver=False)]
    driven = list(zip(*lint_verdicts(tests, driver=True)))
    return dict(zip(SOURCES, (glslang_verdicts(tests), driver_verdicts(tests), plain,
                              *(list(column) for column in driven))))


def summary(tests: list[Test]) -> str:
    return (f"{len(tests)} tests: {sum(t.expected == 'fail' for t in tests)} expected to fail, "
            f"{sum(t.expected == 'pass' for t in tests)} to pass")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("manifests", type=Path, nargs="+", metavar="MANIFEST",
                        help="TSV: file, stage, expected (pass/fail), optionally class")
    parser.add_argument("--show", action="store_true", help="list every file some source gets wrong")
    parser.add_argument("--by-class", action="store_true",
                        help="each source's agreement per class of the manifest's class column")
    args = parser.parse_args(argv)
    missing = [m for m in args.manifests if not m.is_file()]
    if missing:
        print(f"bench_conformance: {missing[0]}: no such file", file=sys.stderr)
        return 2
    everything: list[Test] = []
    merged: dict[str, list[str]] = {source: [] for source in SOURCES}
    for manifest in args.manifests:
        tests = read_manifest(manifest)
        verdicts = judge(tests)
        if len(args.manifests) > 1:
            print(f"\n## {manifest}\n")
        print(summary(tests))
        print("\n".join(report(tests, verdicts, args.show)))
        if args.by_class:
            print("")
            print("\n".join(by_class(tests, verdicts)))
        everything.extend(tests)
        for source, found in verdicts.items():
            merged[source].extend(found)
    if len(args.manifests) > 1:
        print("\n## all manifests\n")
        print(summary(everything))
        print("\n".join(report(everything, merged, show=False)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
