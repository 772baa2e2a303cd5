"""SL101 and SL102: a stage input that the stage before it does not write, or one whose type
differs (vertex -> tessellation control -> tessellation evaluation -> geometry -> fragment).

glslang's linker does not report the first (PLATFORM.md) and reports only some of the second
("Types must match", GL011); both are found here from the scanner's declarations, which carry
the source positions glslang leaves out. Tessellation and geometry inputs, and tessellation
control outputs, hold one element per vertex (``in vec3 normal[];``): the element type is
compared, except for ``patch`` variables.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.scan import Declaration
from shaderlab.glsl.stages import STAGE_LABEL, Stage

# (stage, direction) whose variables are arrays with one element per vertex.
PER_VERTEX = {(Stage.TESS_CONTROL, "in"), (Stage.TESS_EVALUATION, "in"), (Stage.GEOMETRY, "in"),
              (Stage.TESS_CONTROL, "out")}


def stage_interface(declarations: Sequence[Declaration], stage: Stage, direction: str) -> list[Declaration]:
    return [d for d in declarations if d.direction(stage) == direction and not d.name.startswith("gl_")
            and not d.type_name.startswith("gl_")]


def _feeding_output(wanted: Declaration, outputs: Sequence[Declaration]) -> Declaration | None:
    if wanted.is_block:
        return next((o for o in outputs if o.is_block and o.type_name == wanted.type_name), None)
    if wanted.location is not None:
        by_location = next((o for o in outputs if not o.is_block and o.location == wanted.location), None)
        if by_location is not None and by_location.location is not None:
            return by_location
    return next((o for o in outputs if not o.is_block and o.name == wanted.name), None)


def loose_feeding(wanted: Declaration, outputs: Iterable[Declaration]) -> Declaration | None:
    """The output outside any block that feeds ``wanted``: by location when both give one, else
    by name."""
    outputs = [o for o in outputs if not o.is_block]
    if wanted.location is not None:
        found = next((o for o in outputs if o.location == wanted.location), None)
        if found is not None:
            return found
    return next((o for o in outputs if o.name == wanted.name), None)


def _block_signature(block: Declaration) -> tuple[tuple[str, str], ...]:
    return tuple((m.type_text(), m.name) for m in block.members or ())


def element_type(declaration: Declaration, stage: Stage, direction: str) -> str:
    """The type one vertex sees: ``vec3`` for a geometry shader's ``in vec3 normal[]``."""
    if (stage, direction) in PER_VERTEX and "patch" not in declaration.qualifiers:
        inner = (declaration.array_size or "").partition("][")[2]  # in T v[][2]: one vertex sees T[2]
        return declaration.type_name + (f"[{inner}]" if inner else "")
    return declaration.type_text()


def check_interface(
    producer: Sequence[Declaration], producer_path: str,
    consumer: Sequence[Declaration], consumer_path: str,
    producer_stage: Stage = Stage.VERTEX, consumer_stage: Stage = Stage.FRAGMENT,
) -> list[Diagnostic]:
    """SL101 for a consumer input no producer output feeds, SL102 for one whose type differs."""
    outputs = stage_interface(producer, producer_stage, "out")
    ours, theirs = STAGE_LABEL[consumer_stage], STAGE_LABEL[producer_stage]
    found: list[Diagnostic] = []
    for wanted in stage_interface(consumer, consumer_stage, "in"):
        source = _feeding_output(wanted, outputs)
        label = f"block '{wanted.type_name}'" if wanted.is_block else f"'{wanted.name}'"
        if source is None:
            found.append(Diagnostic(
                consumer_path, wanted.line, wanted.column, "SL101", Severity.ERROR,
                f"{ours} input {label} is not written by the {theirs} stage ({producer_path})"))
            continue
        wanted_type = element_type(wanted, consumer_stage, "in")
        source_type = element_type(source, producer_stage, "out")
        mismatch = (_block_signature(wanted) != _block_signature(source) if wanted.is_block
                    else wanted_type != source_type)
        if mismatch:
            where = f"({producer_path}:{source.line})"
            if wanted.is_block:
                message = (f"{ours} input {label} has other members than the {theirs} output "
                           f"block {where}")
            else:
                message = (f"{ours} input {label} is {wanted_type} but {theirs} output "
                           f"'{source.name}' {where} is {source_type}")
            found.append(Diagnostic(consumer_path, wanted.line, wanted.column, "SL102",
                                    Severity.ERROR, message))
    return found
