"""The part of a check that touches the GPU: run in a child process so a shader cannot take the
checker down with it. Everything here is picklable in and out."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shaderlab.execute.bind import StageBinding
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Variable

MAX_RUN_CALLS = 64  # runs of cases sharing a uniform set drawn as slices; more: one call per set


@dataclass(frozen=True)
class ExecuteJob:
    path: str
    text: str
    binding: StageBinding
    count: int  # number of cases
    # A fragment job's inputs with the source's locations and interpolation (fragment_inputs):
    # the parent reads the declarations, the child never parses the source. Required for a
    # fragment job; a vertex job feeds its binding's input_vars.
    feed: tuple[Variable, ...] | None = None


@dataclass(frozen=True)
class RunFailure:
    reason: str  # "timeout", "crashed", "memory", "driver error", ...
    message: str


@dataclass(frozen=True)
class ExecuteOutcome:
    outputs: dict[str, np.ndarray]  # output -> (n, components) float32
    inactive_uniforms: tuple[str, ...]
    unset_uniforms: tuple[str, ...]
    inactive_inputs: tuple[str, ...]
    discarded: np.ndarray | None = None  # fragment runs: cases whose fragment the shader discarded


def execute_job(job: ExecuteJob) -> ExecuteOutcome:
    from shaderlab.execute import ShaderSource, run_fragment, run_vertex
    from shaderlab.execute.errors import ExecutionError

    binding = job.binding
    source = ShaderSource(binding.stage, job.text, job.path)
    if binding.stage is Stage.FRAGMENT:
        if job.feed is None:
            raise ExecutionError("a fragment job needs its inputs from the parent (ExecuteJob.feed, "
                                 "from shaderlab.execute.passthrough.fragment_inputs)", path=job.path)
        result = run_fragment(source, binding.inputs, job.feed, binding.output_vars,
                              list(binding.uniform_sets), binding.groups, binding.textures, count=job.count,
                              inputs_complete=True)
        return ExecuteOutcome(dict(result.outputs), tuple(result.inactive_uniforms),
                              tuple(result.unset_uniforms), tuple(result.inactive_inputs),
                              np.asarray(result.discarded, dtype=bool))
    return _vertex_groups(source, binding, job.count, run_vertex)


def _vertex_groups(source, binding: StageBinding, count: int, run_vertex) -> ExecuteOutcome:  # type: ignore[no-untyped-def]
    """Transform feedback takes one uniform set per call: one call per group, scattered back."""
    groups = binding.groups if binding.groups is not None else np.zeros(count, dtype=np.int64)
    outputs: dict[str, np.ndarray] = {}
    inactive: set[str] = set()
    unset: set[str] = set()
    unused: set[str] = set()
    for rows, index in _calls(groups, len(binding.uniform_sets)):
        inputs = {name: array[rows] for name, array in binding.inputs.items()}
        result = run_vertex(source, inputs, binding.input_vars, binding.output_vars, binding.uniform_sets[index])
        for name, array in result.outputs.items():
            if name not in outputs:
                outputs[name] = np.empty((count, *array.shape[1:]), dtype=array.dtype)
            outputs[name][rows] = array
        inactive |= set(result.inactive_uniforms)
        unset |= set(result.unset_uniforms)
        unused |= set(result.inactive_inputs)
    return ExecuteOutcome(outputs, tuple(sorted(inactive)), tuple(sorted(unset)), tuple(sorted(unused)))


def _calls(groups: np.ndarray, sets: int) -> list[tuple[slice | np.ndarray, int]]:
    """(cases, uniform set) per transform-feedback call. A few explicit cases then a million
    samples make a few runs of one set: slices of those are views, where gathering a group's
    rows would copy every input and scatter every output (0.1 s at a million cases)."""
    if groups.size:
        starts = np.flatnonzero(np.concatenate([[True], groups[1:] != groups[:-1]]))
        if starts.size <= MAX_RUN_CALLS:
            stops = np.append(starts[1:], groups.size)
            return [(slice(int(a), int(b)), int(groups[a])) for a, b in zip(starts, stops)]
    return [(np.flatnonzero(groups == index), index) for index in range(sets)]


@dataclass(frozen=True)
class RenderJob:
    vertex_path: str
    vertex_text: str
    fragment_path: str
    fragment_text: str
    attributes: dict[str, np.ndarray]  # (V, k) per shader attribute
    triangles: np.ndarray  # (T, 3)
    uniforms: dict[str, np.ndarray]
    size: tuple[int, int]
    textures: dict[str, np.ndarray]
    output_vars: tuple[Variable, ...]  # fragment outputs
    probes: np.ndarray  # (P, 2) pixel x, y (y up)


def render_job(job: RenderJob) -> ExecuteOutcome:
    """Draw the mesh; return each fragment output at the probe pixels, and the clip positions."""
    from shaderlab.execute import ShaderSource
    from shaderlab.execute.render import CLIP_POSITIONS, render_program

    vertex = ShaderSource(Stage.VERTEX, job.vertex_text, job.vertex_path)
    fragment = ShaderSource(Stage.FRAGMENT, job.fragment_text, job.fragment_path)
    images = render_program(vertex, fragment, job.attributes, job.triangles, job.uniforms, job.size,
                            job.textures, job.output_vars)
    x, y = job.probes[:, 0], job.probes[:, 1]
    outputs = {name: (image if name == CLIP_POSITIONS else image[y, x]) for name, image in images.items()}
    return ExecuteOutcome(outputs, (), (), ())
