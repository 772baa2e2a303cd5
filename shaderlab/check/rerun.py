"""A failing run done again with its cases reversed: outputs that change between two runs of the
same cases are garbage (llvmpipe ends a runaway loop and leaves what the registers held), not an
answer to grade."""
from __future__ import annotations

import math
import re
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from shaderlab.execute.job import ExecuteJob, ExecuteOutcome

if TYPE_CHECKING:
    from shaderlab.compare.results import SpecResult

# Built-ins whose value depends on where a case runs (its pixel, its vertex number, its
# neighbours): a shader that reads them may change its outputs when the cases change places.
ORDER_DEPENDENT = re.compile(r"\b(gl_FragCoord|gl_VertexID|gl_InstanceID|gl_PrimitiveID|gl_PointCoord|"
                             r"dFdx\w*|dFdy\w*|fwidth\w*|interpolateAt\w+)\b")


def reversed_cases(job: ExecuteJob) -> ExecuteJob:
    """The same cases in the opposite order."""
    binding = job.binding
    inputs = {k: v[::-1].copy() for k, v in binding.inputs.items()}
    groups = None if binding.groups is None else binding.groups[::-1].copy()
    return replace(job, binding=replace(binding, inputs=inputs, groups=groups))


def same_outputs(first: ExecuteOutcome, second: ExecuteOutcome) -> bool:
    """Bit for bit: the GPU gives the same bits for the same inputs, garbage aside."""
    return first.outputs.keys() == second.outputs.keys() and all(
        np.asarray(first.outputs[k]).tobytes() == np.asarray(second.outputs[k]).tobytes() for k in first.outputs)


def nondeterministic(result: SpecResult, first: ExecuteOutcome, second: ExecuteOutcome) -> SpecResult:
    """Outputs that change between two runs of the same cases are no answer: every case fails,
    and the properties, run on such outputs, count for nothing, so the score is the same on
    every run. llvmpipe ends a loop after 65,535 iterations and leaves garbage in the outputs."""
    differing = sorted(k for k in first.outputs
                       if np.asarray(first.outputs[k]).tobytes() != np.asarray(second.outputs.get(k)).tobytes())
    message = (f"{', '.join(repr(k) for k in differing)} changed between two runs of the same "
               f"{result.cases} cases: the shader does not finish, most likely a loop that never ends "
               "(llvmpipe stops a loop after 65,535 iterations and leaves garbage; a GPU would hang)")
    from shaderlab.compare.results import FAILED

    # Nothing of the garbage is shown: the same submission gets the same words on every run.
    outputs = tuple(replace(o, failed=o.cases, worst_ratio=math.inf, explanation=None) for o in result.outputs)
    return replace(result, status=FAILED, reason="nondeterministic output", message=message,
                   failed_cases=result.cases, properties=(), outputs=outputs, failures=())
