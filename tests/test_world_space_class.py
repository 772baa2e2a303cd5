"""The worked world-space example graded as a class: shader_specs/examples/world_space/rubric.yaml
over correct variants and realistic mistakes (tests/world_space_shaders/), real children and GPU.
Every correct variant scores full marks, every mistake fails a part, every report has pictures,
and the hidden part stays hidden."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from shaderlab.cli import main

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "shader_specs" / "examples" / "world_space"
SHADERS = ROOT / "tests" / "world_space_shaders"
# student -> the file that replaces the example's own (None: the example's shaders as they are)
CLASS = {
    "ana_correct": None,
    "bo_normalized_in_vertex": SHADERS / "correct" / "normalized_in_vertex.vert",
    **{path.stem: path for path in sorted((SHADERS / "wrong").iterdir())},
}
# (vertex, fragment, whole program); the fractional scores are the share of cases passed
SCORES = {
    "ana_correct": (10, 10, 10),
    "bo_normalized_in_vertex": (10, 10, 10),
    "no_normalize": (10, 4.34, 0),
    "normal_by_model": (0.03, 10, 10),
    "normal_not_transformed": (0, 10, 0),
    "phong_not_blinn": (10, 8.79, 0),
    "reversed_light": (10, 0, 0),
    "view_from_origin": (10, 8.52, 0),
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("class")
    for student, replacement in CLASS.items():
        (folder / student).mkdir()
        for name in ("blinn_phong.vert", "blinn_phong.frag"):
            shutil.copy(EXAMPLE / name, folder / student / name)
        if replacement is not None:
            shutil.copy(replacement, folder / student / f"blinn_phong{replacement.suffix}")
    out = tmp_path_factory.mktemp("grades")
    assert main(["grade", str(EXAMPLE / "rubric.yaml"), str(folder), "--out", str(out), "-j", "2"]) == 0
    return out


def _tests(out: Path, student: str) -> list[dict]:  # type: ignore[type-arg]
    return json.loads((out / student / "results.json").read_text())["tests"]


@pytest.mark.gl
def test_correct_variants_score_full_marks_and_every_mistake_fails_a_part(graded: Path) -> None:
    assert set(SCORES) == set(CLASS)
    for student, scores in SCORES.items():
        assert tuple(t["score"] for t in _tests(graded, student)) == scores, student
        assert (sum(scores) == 30) == (student in ("ana_correct", "bo_normalized_in_vertex"))


@pytest.mark.gl
def test_every_report_has_the_pictures_of_both_visible_parts(graded: Path) -> None:
    for student in CLASS:
        page = (graded / student / "report.html").read_text()
        images = sorted((graded / student / "images").iterdir())
        assert page.count("<img ") == len(images) == 12, student  # 2 parts x 2 meshes x 3 views
        assert {p.name.split("-")[0] for p in images} == {"part1", "part2"}


@pytest.mark.gl
def test_the_hidden_part_shows_only_pass_or_fail(graded: Path) -> None:
    for student in CLASS:
        hidden = _tests(graded, student)[2]
        assert (hidden["visibility"], hidden["output"]) == ("after_published", "passed" if hidden["score"] else "failed")
    summary = json.loads((graded / "no_normalize" / "results.json").read_text())["output"]
    assert summary.startswith("World-space Blinn-Phong: 14.34/20.00 points in the visible parts")
