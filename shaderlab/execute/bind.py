"""Bind a spec's values to a shader's declared interface: what to feed, what to upload, what to read.

Names are checked against what the shader *declares* (shaderlab.glsl.declarations), so a spec that
sets a uniform the compiler optimized away is reported, not rejected; a name the shader does not
declare at all is an error unless the spec itself uses it to compute other values (a helper value).
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import SpecError, close_match_hint, closest_match
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import GLSLType, Variable, type_from_name
from shaderlab.spec.cases import CaseTable
from shaderlab.spec.expressions import ExpressionError, parse_expression
from shaderlab.spec.model import Spec, Value

GL_POSITION = Variable("gl_Position", type_from_name("vec4"))


@dataclass(frozen=True)
class StageBinding:
    """Everything the executor needs for one stage, all arrays with one row per case."""

    stage: Stage
    inputs: dict[str, np.ndarray]
    input_vars: tuple[Variable, ...]
    output_vars: tuple[Variable, ...]
    uniform_sets: tuple[dict[str, np.ndarray], ...]
    groups: np.ndarray | None  # case -> index into uniform_sets; None: one set
    textures: dict[str, np.ndarray]
    diagnostics: tuple[Diagnostic, ...]


def _spec_values(spec: Spec) -> dict[str, Value]:
    values = {**spec.uniforms, **spec.inputs}
    for case in spec.cases:
        for name, value in case.values.items():
            values.setdefault(name, value)
    return values


def referenced_names(spec: Spec, extra: Iterable[str] = ()) -> set[str]:
    """Names other values (or the model) read: a helper value need not be declared by the shader."""
    names = set(extra)
    values = _spec_values(spec)
    for value in values.values():
        names |= value.depends_on
    for use in spec.models.values():  # map: {eye_position: eye} or {N: "normalize(Normal)"}
        for target in use.mapping.values():
            if isinstance(target, str):
                names |= _names_in(target, values)
    return names


def _names_in(text: str, values: Mapping[str, Value]) -> set[str]:
    try:
        return set(parse_expression(text, values.__contains__).names)
    except ExpressionError:  # the loader checked the syntax; a program's varyings resolve later
        return set()


def shape_for(glsl_type: GLSLType | None, array: np.ndarray) -> tuple[int, ...] | None:
    if glsl_type is None or glsl_type.scalar == "sampler":
        return None
    if glsl_type.shape == (1,):
        return ()
    return glsl_type.shape


def conform(spec: Spec, name: str, array: np.ndarray, variable: Variable, line: int | None) -> np.ndarray:
    """Reshape a value to its declared type, or explain the mismatch."""
    wanted = shape_for(variable.type, array)
    if wanted is None:
        return array
    got = array.shape[1:]
    if wanted == () and got in ((), (1,)):
        return array.reshape(array.shape[0])
    if got == wanted:
        return array
    assert variable.type is not None
    size = "x".join(str(s) for s in wanted) if len(wanted) == 2 else (str(wanted[0]) if wanted else "1")
    given = "x".join(str(s) for s in got) if len(got) == 2 else (str(got[0]) if got else "1")
    raise SpecError(f"{name}: the shader declares {variable.type.name}, which takes {size} numbers; "
                    f"the spec gives {given}", path=str(spec.path), line=line,
                    hint=("give one number" if not wanted else f"give {size} numbers")
                    + (" as a list of rows" if len(wanted) == 2 else ""))


def _as_attribute(array: np.ndarray, variable: Variable) -> np.ndarray:
    """A float input as the float32 GL reads (the executor would round it the same way): half the
    bytes to pickle to the GPU child and nothing left to convert there."""
    if variable.type is not None and variable.type.scalar == "float":
        return np.ascontiguousarray(array, dtype=np.float32)
    return array


def bind_stage(spec: Spec, stage: Stage, shader_path: str, declared: Declarations,
               active_uniforms: Iterable[str], active_inputs: Iterable[str], table: CaseTable,
               helper_names: Iterable[str] = ()) -> StageBinding:
    check_output_names(spec, stage, shader_path, declared)
    values = _spec_values(spec)
    helpers = referenced_names(spec, helper_names)
    diagnostics: list[Diagnostic] = []
    inputs: dict[str, np.ndarray] = {}
    uniforms: dict[str, np.ndarray] = {}
    active = set(active_uniforms)
    for name, array in table.values.items():
        line = values[name].line if name in values else None
        if name in declared.inputs:
            inputs[name] = _as_attribute(conform(spec, name, array, declared.inputs[name], line),
                                         declared.inputs[name])
        elif name in declared.uniforms:
            uniforms[name] = conform(spec, name, array, declared.uniforms[name], line)
            if name not in active and values[name].preset is None and name not in helpers:
                diagnostics.append(_note(spec, line, "SPEC001", Severity.WARNING,
                                         f"uniform '{name}' is set but {shader_path} does not use it "
                                         "(the compiler optimized it away); its value has no effect"))
        elif name in helpers or (name in values and values[name].preset is not None):
            continue
        else:
            raise _undeclared(spec, name, line, shader_path, declared)
    diagnostics += _undeclared_model_values(spec, shader_path, declared, helper_names)
    for name in spec.textures:
        if name not in declared.uniforms:
            raise _undeclared(spec, name, spec.line_of.get("textures"), shader_path, declared)
    uniform_sets, groups = group_uniforms(uniforms)
    outputs = list(declared.outputs.values())
    if stage is Stage.VERTEX:
        outputs.append(GL_POSITION)
    input_vars = tuple(v for name, v in declared.inputs.items() if name in inputs)
    return StageBinding(stage, inputs, input_vars, tuple(outputs),
                        uniform_sets, groups, dict(spec.textures), tuple(diagnostics))


def require_inputs(spec: Spec, shader_path: str, declared: Declarations, active_inputs: Iterable[str],
                   table: CaseTable) -> None:
    """Every input the shader uses needs a value in every case."""
    for name in active_inputs:
        if name in declared.inputs and name not in table.values:
            # The spec's own inputs the shader does not declare: the shader renamed one, most likely.
            used = {n for value in _spec_values(spec).values() for n in value.depends_on}
            fed = [n for n in spec.inputs if n not in declared.inputs and n not in declared.uniforms
                   and n not in used]
            close = closest_match(name, fed) or (fed[0] if len(fed) == 1 else None)
            renamed = (f": the spec feeds '{close}', which {shader_path} does not declare (renamed?)"
                       if close else "")
            raise SpecError(f"input '{name}' of {shader_path} has no value{renamed}", path=str(spec.path),
                            line=spec.line_of.get("inputs", 1),
                            hint=(f"name the shader's input '{close}', or add '{name}' under 'inputs:'" if close
                                  else f"add '{name}' under 'inputs:' (a value, an expression or a domain) "
                                       "or set it in every case"))


def check_output_names(spec: Spec, stage: Stage, shader_path: str, declared: Declarations) -> None:
    """Every output a case expects or a tolerance names is one the shader declares: a typo there
    is the spec's mistake, not the shader's. ('ignore' may also name a model output the shader
    does not write.)"""
    outputs = [*declared.outputs, *(["gl_Position"] if stage is Stage.VERTEX else [])]

    def refuse(what: str, name: str, line: int | None) -> SpecError:
        return SpecError(f"{what}'{name}' is not an output of {shader_path}", path=str(spec.path), line=line,
                         hint=close_match_hint(name, outputs) if outputs else f"{shader_path} declares no outputs")

    for case in spec.cases:
        for name in case.expected:
            if name not in outputs:
                raise refuse(f"case '{case.name}' expects ", name, case.expected_lines.get(name, case.line))
    for name in spec.tolerances:
        if name != "*" and name not in outputs:
            raise refuse("tolerance: ", name, spec.line_of.get("tolerance"))


def _undeclared(spec: Spec, name: str, line: int | None, shader_path: str,
                declared: Declarations) -> SpecError:
    known = [*declared.uniforms, *declared.inputs]
    return SpecError(f"'{name}' is not an input or uniform of {shader_path}", path=str(spec.path),
                     line=line, hint=close_match_hint(name, known) if known else None)


def _undeclared_model_values(spec: Spec, shader_path: str, declared: Declarations,
                             model_reads: Iterable[str]) -> list[Diagnostic]:
    """Uniforms the spec sets for the reference model alone that the shader does not declare: the
    reference computes with them and the shader cannot, so its output differs for a reason no
    lighting term explains (a uniform the shader lacks, or declares under another name). A helper
    value that other values use (an eye position feeding the view matrix) is not one."""
    read = set(model_reads) | {n for use in spec.models.values() for t in use.mapping.values()
                               if isinstance(t, str) for n in _names_in(t, spec.uniforms)}
    used = {n for value in _spec_values(spec).values() for n in value.depends_on}
    names = [n for n in spec.uniforms if n in read and n not in used and spec.uniforms[n].preset is None
             and n not in declared.uniforms and n not in declared.inputs]
    groups: dict[str, list[str]] = {}
    for name in names:
        groups.setdefault(_base(name), []).append(name)
    unset: dict[str, set[str]] = {}  # the shader's uniforms the spec sets no member of, by base
    for name in declared.uniforms:
        base = _base(name)
        unset.setdefault(base, set()).add(name[len(base):])
    for name in spec.uniforms:
        unset.pop(_base(name), None)
    notes = []
    for base, members in groups.items():
        what = f"'{members[0]}'" if len(members) == 1 else f"'{base}' ({', '.join(members)})"
        suffixes = {m[len(base):] for m in members}
        alike = [b for b, own in unset.items() if suffixes <= own]  # the same members, renamed
        close = alike[0] if len(alike) == 1 else closest_match(base, list(unset))
        message = (f"the spec sets {what} for the reference model, but {shader_path} does not declare "
                   "it: the reference computes with it and the shader cannot")
        message += f" (the shader declares '{close}': renamed?)" if close else " (a missing uniform?)"
        notes.append(_note(spec, spec.uniforms[members[0]].line, "SPEC004", Severity.WARNING, message))
    return notes


def _base(name: str) -> str:
    """A uniform's variable: ``light`` of ``light.position``, ``lights`` of ``lights[0].position``."""
    return name.split(".", 1)[0].split("[", 1)[0]


def _note(spec: Spec, line: int | None, code: str, severity: Severity, message: str) -> Diagnostic:
    return Diagnostic(str(spec.path), line, None, code, severity, message, source="shaderlab")


def group_uniforms(uniforms: Mapping[str, np.ndarray]) -> tuple[tuple[dict[str, np.ndarray], ...], np.ndarray | None]:
    """Cases that share every uniform value share a draw: as few groups as the values allow."""
    if not uniforms:
        return ({},), None
    count = next(iter(uniforms.values())).shape[0]
    # Where each uniform differs from the case before; a broadcast row (the case table's
    # constants) differs nowhere, at a glance.
    changes = {name: _changes(a.reshape(count, -1)) for name, a in uniforms.items()
               if count > 1 and a.strides[0] != 0}
    varying = {name: uniforms[name] for name, change in changes.items() if change.any()}
    shared = {name: a[0] for name, a in uniforms.items() if name not in varying}
    if not varying:
        return (shared,), None
    unique, groups = _unique_rows([a.reshape(count, -1) for a in varying.values()],
                                  [changes[name] for name in varying], count)
    sets = []
    for row in unique:
        members = dict(shared)
        offset = 0
        for name, array in varying.items():
            width = int(np.prod(array.shape[1:], dtype=int))
            members[name] = row[offset:offset + width].reshape(array.shape[1:])
            offset += width
        sets.append(members)
    return tuple(sets), groups.reshape(count)


def _changes(column: np.ndarray) -> np.ndarray:
    """(count - 1,) bool: case i + 1 has another value than case i."""
    return np.asarray((column[1:] != column[:-1]).any(axis=1))


def _unique_rows(columns: list[np.ndarray], changes: list[np.ndarray], count: int) -> tuple[np.ndarray, np.ndarray]:
    """np.unique(rows, axis=0, return_inverse=True) of the columns side by side, computed on one
    row per run of equal neighbours: cases come as a few explicit ones and then a long block of
    samples sharing their uniforms, so sorting a million rows (seconds) is sorting a handful."""
    change = np.zeros(count, dtype=bool)
    change[0] = True
    for differs in changes:
        change[1:] |= differs
    starts = np.flatnonzero(change)
    rows = np.concatenate([column[starts] for column in columns], axis=1)
    unique, inverse = np.unique(rows, axis=0, return_inverse=True)
    lengths = np.diff(np.append(starts, count))
    return unique, np.repeat(inverse.reshape(-1), lengths)
