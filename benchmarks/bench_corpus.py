"""Precision of shaderlab's own rules on a real, hand-judged shader corpus.

Run: ``python benchmarks/bench_corpus.py REPOS --judged JUDGED.tsv [--judged MORE.tsv]
[--programs programs.tsv] [--manifest MANIFEST.tsv] [--markdown] [--show new,FP,lost]``.

REPOS holds one folder per repository, named ``owner__name``, with the shader files at their
original paths. With ``--programs`` (columns repo, program, evidence, stages; stages as
``stage=path`` words, ``stage-part=path`` for library text prepended to that stage), each program
is written to a temporary folder as ``p.vert``/``p.frag``/... (so lint pairs its stages the way the
application links them) and files in no program are linted alone, staged by ``--manifest``'s
``stage_guess`` column; without ``--programs`` the folders are linted as they are. Findings are
mapped back to the original file and line, de-duplicated by (repo, file, line, code), and compared
with the judged TSV (columns repo, file, line, code, severity, verdict: TP, FP, debatable or
excluded); a later ``--judged`` file overrides an earlier one (benchmarks/corpus_verdicts.tsv
holds the verdicts of findings the corpus's own JUDGED.tsv does not list). A finding no judged
file lists is "new": it needs a verdict before the precision means anything. "lost" counts
judged true positives that no longer appear.
"""
from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from collections import Counter, defaultdict
from pathlib import Path

from shaderlab.lint.api import lint_paths
from shaderlab.lint.rules import RULES

EXTENSIONS = {"vertex": "vert", "tesscontrol": "tesc", "tesseval": "tese", "geometry": "geom",
              "fragment": "frag", "compute": "comp"}
LEFT_OUT = frozenset({"SL302"})  # not in the overall figure (its precision is measured alone)

Key = tuple[str, str, int, str]  # repo, file, line, code
Part = tuple[str, int, int]  # original path, first line in the written file, line count


def read_tsv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle, delimiter="\t"))


class Materialiser:
    """Writes each stage text once under ``work`` (``N.vert``, ``N.frag``, ...: a stage's parts
    concatenated, parts first) and declares the programs in ``work/pyproject.toml``, so a file in
    several programs is one file in several programs, as lint sees it in a project."""

    def __init__(self, work: Path) -> None:
        self.work = work
        self.written: dict[Path, tuple[str, list[Part]]] = {}
        self.by_key: dict[tuple[str, str, tuple[str, ...]], Path] = {}
        self.programs: list[list[Path]] = []

    def stage_file(self, repo: str, repo_dir: Path, stage: str, paths: list[str]) -> Path:
        key = (repo, stage, tuple(paths))
        if key in self.by_key:
            return self.by_key[key]
        text, parts, line = "", [], 1
        for path in paths:
            part = (repo_dir / path).read_text(encoding="utf-8", errors="replace")
            part = part if part.endswith("\n") else part + "\n"
            parts.append((path, line, part.count("\n")))
            line += part.count("\n")
            text += part
        target = self.work / f"{len(self.by_key):05d}.{EXTENSIONS[stage]}"
        target.write_text(text, encoding="utf-8")
        self.by_key[key] = target
        self.written[target] = (repo, parts)
        return target

    def program(self, repo: str, repo_dir: Path, stages: list[tuple[str, str]]) -> list[Path]:
        per_stage: dict[str, list[str]] = defaultdict(list)
        for stage, path in stages:
            per_stage[stage.removesuffix("-part")].append(path)
        files = [self.stage_file(repo, repo_dir, stage, paths)
                 for stage, paths in per_stage.items() if stage in EXTENSIONS]
        self.programs.append([f for f in files if f.suffix != ".comp"])  # links with nothing
        return files

    def declare(self) -> None:
        lines = ["[tool.shaderlab.programs]"]
        lines += [f"p{index:04d} = [" + ", ".join(f'"{f.name}"' for f in files) + "]"
                  for index, files in enumerate(self.programs) if files]
        (self.work / "pyproject.toml").write_text("\n".join(lines) + "\n", encoding="utf-8")


def materialise(repos: Path, programs: Path, manifest: Path | None,
                work: Path) -> dict[Path, tuple[str, list[Part]]]:
    """Every program (and every file in none) written under ``work``: written path -> (repo, parts)."""
    out = Materialiser(work)
    used: dict[str, set[str]] = defaultdict(set)
    for row in read_tsv(programs):
        stages = [tuple(word.split("=", 1)) for word in row["stages"].split()]
        repo_dir = repos / row["repo"].replace("/", "__")
        out.program(row["repo"], repo_dir, stages)  # type: ignore[arg-type]
        used[row["repo"]].update(path for _, path in stages)
    for row in read_tsv(manifest) if manifest else []:
        stage = row["stage_guess"].split("(")[0]
        if row["path"] in used[row["repo"]] or stage not in EXTENSIONS:
            continue
        out.stage_file(row["repo"], repos / row["repo"].replace("/", "__"), stage, [row["path"]])
    out.declare()
    return out.written


def original(written: dict[Path, tuple[str, list[Part]]], path: str, line: int) -> tuple[str, str, int]:
    repo, parts = written[Path(path)]
    for name, start, count in parts:
        if start <= line < start + count:
            return repo, name, line - start + 1
    return repo, parts[0][0], line


def findings_with_programs(args: argparse.Namespace) -> set[Key]:
    with tempfile.TemporaryDirectory() as work:
        written = materialise(args.repos, args.programs, args.manifest, Path(work))
        result = lint_paths([str(p) for p in sorted(written)], driver=args.driver)
        return {(*original(written, d.path, d.line or 0), d.code)
                for d in result.diagnostics if d.code.startswith("SL")}


def findings_as_is(args: argparse.Namespace) -> set[Key]:
    found: set[Key] = set()
    for folder in sorted(p for p in args.repos.iterdir() if p.is_dir()):
        result = lint_paths([str(folder)], driver=args.driver)
        repo = folder.name.replace("__", "/", 1)
        found |= {(repo, str(Path(d.path).relative_to(folder)), d.line or 0, d.code)
                  for d in result.diagnostics if d.code.startswith("SL")}
    return found


def compare(found: set[Key], judged: dict[Key, str]) -> tuple[dict[str, Counter[str]], dict[str, list[Key]]]:
    counts: dict[str, Counter[str]] = defaultdict(Counter)
    lists: dict[str, list[Key]] = defaultdict(list)
    for key in sorted(found):
        verdict = judged.get(key, "new")
        counts[key[3]][verdict] += 1
        lists[verdict].append(key)
    for key, verdict in sorted(judged.items()):
        if verdict == "TP" and key not in found:
            counts[key[3]]["lost"] += 1
            lists["lost"].append(key)
    return counts, lists


def precision(tp: int, fp: int) -> str:
    return f"{tp / (tp + fp):.2f}" if tp + fp else "-"


COLUMNS = ("TP", "FP", "debatable", "excluded", "new", "lost")


def row(label: str, severity: str, c: Counter[str]) -> list[str]:
    findings = sum(v for k, v in c.items() if k != "lost")
    return [label, severity, str(findings), *(str(c[k]) for k in COLUMNS), precision(c["TP"], c["FP"])]


def table(counts: dict[str, Counter[str]], markdown: bool, groups: list[str]) -> list[str]:
    """One row per code, the total of all but LEFT_OUT, and one total per prefix group."""
    head = ["code", "severity", "findings", *COLUMNS, "precision"]
    rows = [row(code, RULES[code].severity.value if code in RULES else "-", counts[code])
            for code in sorted(counts)]
    totals = {"all but " + "/".join(sorted(LEFT_OUT)): tuple(["SL"])} | \
        {"/".join(group.split("+")): tuple(group.split("+")) for group in groups}
    for label, prefixes in totals.items():
        total: Counter[str] = Counter()
        for code, c in counts.items():
            if code.startswith(prefixes) and code not in LEFT_OUT:
                total.update(c)
        rows.append(row(label, "", total))
    if markdown:
        return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head),
                *("| " + " | ".join(r) + " |" for r in rows)]
    return ["\t".join(head), *("\t".join(r) for r in rows)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("repos", type=Path, help="folder of owner__name repository folders")
    parser.add_argument("--judged", type=Path, action="append", required=True,
                        help="judged findings (TSV); repeat to add verdicts")
    parser.add_argument("--programs", type=Path, help="programs.tsv: the stages of each program")
    parser.add_argument("--manifest", type=Path, help="MANIFEST.tsv: stage_guess of files in no program")
    parser.add_argument("--driver", action="store_true", help="lint with --driver")
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--total", action="append", default=[], metavar="PREFIXES",
                        help="also a total over codes with these prefixes, e.g. SL2+SL4+SL8")
    parser.add_argument("--show", default="", help="comma-separated lists to print: new, FP, lost, ...")
    args = parser.parse_args(argv)
    for path in (args.repos, *args.judged, args.programs, args.manifest):
        if path is not None and not path.exists():
            print(f"bench_corpus: {path}: no such file or folder", file=sys.stderr)
            return 2
    judged = {(r["repo"], r["file"], int(r["line"] or 0), r["code"]): r["verdict"]
              for path in args.judged for r in read_tsv(path)
              if args.driver or not r["code"].startswith("SL8")}  # SL8xx: only with --driver
    found = findings_with_programs(args) if args.programs else findings_as_is(args)
    counts, lists = compare(found, judged)
    print("\n".join(table(counts, args.markdown, args.total)))
    errors_fp = [k for k in lists["FP"] if k[3] in RULES and RULES[k[3]].severity.value == "error"]
    print(f"\nerror-level false positives: {len(errors_fp)}")
    for name in filter(None, args.show.split(",")):
        print(f"\n{name}:")
        for key in lists.get(name, []):
            print("  " + "\t".join(map(str, key)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
