"""Pictures for the grading report: each visible part's shader against the reference, drawn in a
child process with the part's limits (the shader is still the student's)."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from shaderlab.glsl.stages import Stage
from shaderlab.grade.rubric import Part, Rubric
from shaderlab.grade.runner import PartResult
from shaderlab.sandbox.worker import Workers

# Failures after which a picture would only repeat them (or run away again).
NO_PICTURE_REASONS = ("missing file", "timeout", "crashed", "memory", "compile error", "link error",
                      "cannot check", "internal error")


@dataclass(frozen=True)
class MeshImages:
    mesh: str
    files: dict[str, str]  # view -> image path relative to the student's report folder
    max_difference: float


@dataclass(frozen=True)
class PartPictures:
    part: str
    meshes: tuple[MeshImages, ...]
    problem: str | None  # why there is no picture


def wanted(part: Part, result: PartResult) -> bool:
    """Pictures for the parts a student sees now; a static report cannot wait for a due date."""
    return part.visibility == "visible" and bool(result.files) and result.reason not in NO_PICTURE_REASONS


def part_pictures(rubric: Rubric, part: Part, result: PartResult, folder: Path, index: int,
                  timeout: float | None = None, workers: Workers | None = None) -> PartPictures:
    """Render and write the PNGs under ``folder``/images; a failure is a message, never an error."""
    from shaderlab.errors import ShaderlabError
    from shaderlab.report.pictures import (
        PictureJob,
        color_image,
        heat_image,
        reference_image,
        render_pictures,
        write_png,
    )
    from shaderlab.sandbox.job import ChildFailure, run_isolated

    job = PictureJob(str(part.specs[0]), {Stage(stage): path for stage, path in result.files.items()},
                     solution={stage: str(path) for stage, path in part.solution.items()})
    limits = {} if rubric.memory_limit is None else {"memory_limit": rubric.memory_limit}
    try:
        run = run_isolated if workers is None else workers.run
        outcome = run(render_pictures, (job,), timeout=timeout or part.timeout, **limits)
    except ShaderlabError as error:
        return PartPictures(part.name, (), f"no picture: {error}")  # with its file and hint
    if isinstance(outcome, ChildFailure):
        return PartPictures(part.name, (), f"no picture: {outcome.message}")
    meshes = []
    for picture in outcome:
        files = {}
        images = {"student": color_image(picture.student), "reference": reference_image(picture),
                  "difference": heat_image(picture)}
        for view, image in images.items():
            relative = f"images/part{index + 1}-{picture.mesh}-{view}.png"
            write_png(folder / relative, image)
            files[view] = relative
        meshes.append(MeshImages(picture.mesh, files, picture.max_difference))
    return PartPictures(part.name, tuple(meshes), None)
