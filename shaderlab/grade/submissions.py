"""Where the students' files are: one folder per student, or one submission folder.

A submission is untrusted: a file may be missing or misnamed, huge, binary, or a symlink out of
the folder (a student's link to the instructor's solution, say). Each problem is a one-line
message that scores the part 0 and says which file was expected; nothing here raises for them.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from shaderlab.errors import UsageError, closest_match
from shaderlab.glsl.stages import SHADER_EXTENSIONS, Stage, name_parts
from shaderlab.grade.rubric import Part, Rubric

MAX_SHADER_BYTES = 256 * 1024  # far above any hand-written shader; keeps glslang and memory bounded
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")
# The class files beside the students' folders in --out: no student's folder may take their names.
CLASS_FILES = ("summary.csv", "index.html", "class.json")


@dataclass(frozen=True)
class Submission:
    student: str  # the folder's name as given ("single" for a lone submission folder)
    folder: Path  # resolved
    slug: str  # a file-system-safe, unique name for the student's output folder


@dataclass(frozen=True)
class PartFiles:
    files: dict[Stage, Path]  # stage -> the submitted file, resolved inside the folder
    problem: str | None  # why the part cannot be graded (it scores 0), None when it can
    reason: str = "missing file"  # the problem in a word or two, for the summary


def find_submissions(folder: Path, rubric: Rubric, single: bool = False) -> list[Submission]:
    """A folder holding any expected file (or no sub-folders, or ``single``) is one submission;
    otherwise each sub-folder is a student's, sorted by name so every run grades in the same order."""
    if not folder.is_dir():
        raise UsageError("submissions folder not found", path=str(folder),
                         hint="give a folder with one sub-folder per student, or one submission folder")
    root = folder.resolve()
    try:
        entries = sorted(folder.iterdir(), key=lambda p: p.name)
    except OSError as error:
        raise UsageError(f"cannot read the submissions folder: {error.strerror}", path=str(folder)) from None
    children = [p for p in entries if p.is_dir() and not p.name.startswith(".") and not p.is_symlink()]
    direct = any((folder / name).exists() for name in rubric.expected_files)
    if single or direct:
        name = root.name or "submission"
        return [Submission(_printable(name), root, _slug(name, set(CLASS_FILES)))]
    if not children:
        expected = ", ".join(sorted(rubric.expected_files))
        hidden = hidden_folders(folder)
        skipped = f"; folders whose names start with a dot are not graded: {', '.join(hidden)}" if hidden else ""
        raise UsageError("no submissions: the folder holds no student folders and none of the expected files "
                         f"({expected}){skipped}", path=str(folder),
                         hint="give a folder with one sub-folder per student, or one submission folder")
    used: set[str] = set(CLASS_FILES)
    return [Submission(_printable(child.name), child.resolve(), _slug(child.name, used)) for child in children]


def hidden_folders(folder: Path) -> list[str]:
    """Sub-folders find_submissions passes over because their names start with a dot."""
    try:
        return sorted(p.name for p in folder.iterdir() if p.is_dir() and p.name.startswith("."))
    except OSError:
        return []


def _printable(name: str) -> str:
    """A folder name that is not UTF-8 (Python keeps its bytes as surrogates) cannot be written
    to JSON, CSV or HTML as is: its bad bytes become U+FFFD."""
    return name.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def _slug(name: str, used: set[str]) -> str:
    base = _UNSAFE.sub("_", name).strip("._") or "student"
    slug, number = base, 2
    while slug.lower() in used:  # case-insensitive file systems would merge "Ann" and "ann"
        slug, number = f"{base}_{number}", number + 1
    used.add(slug.lower())
    return slug


def part_files(submission: Submission, part: Part) -> PartFiles:
    files: dict[Stage, Path] = {}
    for stage, name in part.files.items():
        try:
            path, problem = _resolve(submission.folder, name, stage)
        except OSError as error:  # the submission's folder itself cannot be read
            path, problem = None, f"expected the {stage.value} shader '{name}': it cannot be read ({error.strerror})"
        if problem is not None:
            return PartFiles({}, problem, _reason(problem))
        assert path is not None
        files[stage] = path
    return PartFiles(files, None)


def _resolve(folder: Path, name: str, stage: Stage) -> tuple[Path | None, str | None]:
    candidate = folder / name
    expected = f"expected the {stage.value} shader '{name}'"
    if candidate.is_symlink() or any(parent.is_symlink() for parent in _parents(folder, candidate)):
        target = candidate.resolve()
        if not _inside(target, folder):
            return None, f"{expected}: '{name}' is a link to a file outside the submission; submit the file itself"
    if not candidate.exists():
        return None, f"{expected}, but it is not in the submission{_did_you_mean(folder, name, stage)}"
    if not candidate.is_file():
        return None, f"{expected}: '{name}' is not a regular file"
    try:
        size = candidate.stat().st_size
        if size > MAX_SHADER_BYTES:
            return None, f"{expected}: '{name}' is {size} bytes, more than the {MAX_SHADER_BYTES} allowed"
        if b"\0" in candidate.read_bytes():
            return None, f"{expected}: '{name}' is a binary file, not GLSL source"
    except OSError as error:
        return None, f"{expected}: '{name}' cannot be read ({error.strerror})"
    return candidate.resolve(), None


_REASONS = (("a link to a file outside", "link outside the submission"), ("not a regular file", "not a file"),
            ("cannot be read", "unreadable file"),
            ("bytes, more than", "file too large"), ("binary file", "binary file"))


def _reason(problem: str) -> str:
    return next((reason for needle, reason in _REASONS if needle in problem), "missing file")


def _parents(folder: Path, path: Path) -> list[Path]:
    parents = []
    current = path.parent
    while current != folder and folder in current.parents:
        parents.append(current)
        current = current.parent
    return parents


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def _did_you_mean(folder: Path, name: str, stage: Stage) -> str:
    """Names a student probably meant ("Phong.frag", "phong.frag.txt", "phong.fs"), so the fix is
    obvious. A file whose name gives another stage ("phong.vert" for a missing "phong.frag") is
    another shader, never the one to rename."""
    present = sorted(str(p.relative_to(folder)) for p in _files_in(folder))
    renamable = [p for p in present if name_parts(os.path.basename(p))[1] in (None, stage)]
    lowered = {p.lower(): p for p in renamable}
    close = lowered.get(name.lower()) or closest_match(name, renamable)
    if close is not None:
        return f" (found '{close}': rename it to '{name}')"
    shaders = [p for p in present if p.lower().endswith(SHADER_EXTENSIONS)]
    if shaders:
        return " (found: " + ", ".join(f"'{p}'" for p in shaders[:5]) + ")"
    return " (the folder has no shader files)"


def _files_in(folder: Path) -> list[Path]:
    found: list[Path] = []
    for root, dirs, names in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        found.extend(Path(root) / n for n in sorted(names))
        if len(found) > 200:  # a huge upload: enough to suggest a name
            break
    return found
