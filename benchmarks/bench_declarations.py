"""Do the declarations read from the source equal what glslang resolved, on real shaders?

Run: ``python benchmarks/bench_declarations.py [FOLDER ...] [--manifest TSV] [--show N]``. Every
shader file under the folders (default: ``shaders/`` and ``tests/`` of this checkout) that
glslang compiles on its own is read twice: by shaderlab.glsl.declarations (the source, as the
checker reads it) and by the oracle of tests/declarations_oracle.py (glslang's ``-i`` Linker
Objects, with sizes from macros and constants already evaluated). It prints the count of files,
of those that compile, and of those whose Declarations differ (uniforms, inputs, outputs, with
names, types, sizes, locations, interpolation and order), with the first differences.

``--manifest``: a TSV with ``path`` and ``stage_guess`` columns (a corpus of files whose
extension does not say their stage), paths relative to the folder next to it named ``repos``.
"""
from __future__ import annotations

import argparse
import csv
import sys
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from declarations_oracle import compiled_asts, differences, linker_objects  # noqa: E402

from shaderlab.compile import find_compiler  # noqa: E402
from shaderlab.errors import ShaderlabError  # noqa: E402
from shaderlab.glsl.declarations import declarations_of  # noqa: E402
from shaderlab.glsl.stages import SHADER_EXTENSIONS, Stage, detect_stage  # noqa: E402
from shaderlab.glsl.static_use import static_use  # noqa: E402

BATCH = 200  # files per glslang process


def shader_files(folders: Sequence[Path]) -> list[tuple[Stage, Path]]:
    found: list[tuple[Stage, Path]] = []
    for folder in folders:
        for path in sorted(folder.rglob("*")):
            if path.is_file() and any(path.name.endswith(ext) for ext in SHADER_EXTENSIONS):
                try:
                    found.append((detect_stage(path, path.read_text(errors="replace")), path))
                except ShaderlabError:  # a file of no known stage is not measured
                    continue
    return found


def manifest_files(manifest: Path) -> list[tuple[Stage, Path]]:
    stages = {stage.value: stage for stage in Stage}
    found: list[tuple[Stage, Path]] = []
    with manifest.open(newline="") as handle:
        for row in csv.DictReader(handle, delimiter="\t"):
            stage = stages.get(row["stage_guess"].partition("(")[0])
            path = manifest.parent / "repos" / row["repo"].replace("/", "__") / row["path"]
            if stage is not None and path.is_file():
                found.append((stage, path))
    return found


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="*", type=Path, default=[ROOT / "shaders", ROOT / "tests"])
    parser.add_argument("--manifest", type=Path)
    parser.add_argument("--show", type=int, default=20)
    args = parser.parse_args(argv)
    files = manifest_files(args.manifest) if args.manifest else shader_files(args.folders)
    compiler = find_compiler()
    compiled = differing = 0
    shown: list[str] = []
    for start in range(0, len(files), BATCH):
        batch = files[start:start + BATCH]
        for (stage, path), text in zip(batch, compiled_asts(compiler, batch)):
            if text is None:
                continue
            compiled += 1
            source = declarations_of(path.read_text(encoding="utf-8", errors="replace"), stage,
                                     static_use(text))
            found = differences(source, linker_objects(text))
            if found:
                differing += 1
                shown.extend(f"{path}: {line}" for line in found[:3])
    print(f"{len(files)} files, {compiled} compile alone, {differing} with different declarations")
    for line in shown[:args.show]:
        print("  " + line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
