"""What the outputs should be: the reference model's values, and explicit ``expect:`` values."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from shaderlab.errors import SpecError, close_match_hint
from shaderlab.spec.cases import CaseTable
from shaderlab.spec.expressions import ExpressionError, evaluate, parse_expression
from shaderlab.spec.model import ModelUse, Spec


@dataclass(frozen=True)
class Expectations:
    values: dict[str, np.ndarray]  # shader output -> (n, k) expected; NaN rows: no expectation
    terms: dict[str, dict[str, np.ndarray]]  # shader output -> lighting terms (n, 3)
    shininess: np.ndarray | None  # effective specular exponent per case, for tolerances
    model_inputs: tuple[str, ...]  # spec names the model read
    # shader output -> {"undefined": (n,) bool where GLSL leaves the result undefined (not compared),
    #                   "specular_cosine": (n,) the specular base, to name a wrong exponent}
    extras: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    # shader output -> the model's typical-slip variants there, (words, (n, k) values); computed
    # on demand, for a failing output only (shaderlab.compare.variants)
    variants: Callable[[str], list[tuple[str, np.ndarray]]] | None = field(default=None, compare=False)


def model_quantities(spec: Spec, use: ModelUse, table: CaseTable) -> tuple[dict[str, np.ndarray], tuple[str, ...]]:
    """Each model quantity as (n, *shape), from the mapping, the spec's values or the default."""
    from shaderlab.reference import MODELS

    model = MODELS[use.name]
    result: dict[str, np.ndarray] = {}
    read: list[str] = []
    for quantity in model.quantities_for(use.options):
        source = use.mapping.get(quantity.name, quantity.source)
        if not quantity.per_case:
            result[quantity.name] = _texture(spec, quantity.name, source, use.line)
            continue
        mapped = _mapped_expression(spec, use, quantity.name, source, table)
        if isinstance(source, np.ndarray):
            array = source[None, ...]
        elif source is not None and source in table.values:
            array = table.values[source]
            read.append(source)
        elif mapped is not None:
            array, names = mapped
            read.extend(names)
        elif quantity.default is not None:
            array = np.asarray(quantity.default, dtype=np.float64)[None, ...]
        else:
            shader_name = f" (the shader's '{source}')" if source else ""
            raise SpecError(
                f"model '{model.name}' needs '{quantity.name}'{shader_name}, and the spec gives no value",
                path=str(spec.path), line=use.line,
                hint=f"set '{source or quantity.name}' under 'uniforms:' or 'inputs:', "
                     f"or map '{quantity.name}' to another name under 'map:'")
        where = _source_line(spec, use, quantity.name, source, table)
        label = f"{source}: " if isinstance(source, str) and source in table.values else ""
        result[quantity.name] = _fit(spec, quantity.name, quantity.shape, array, table.count, where, label)
    return result, tuple(read)


def _source_line(spec: Spec, use: ModelUse, quantity: str, source: object, table: CaseTable) -> int:
    """The line of the value a quantity is read from: a ``map:`` entry's, else the spec value's
    (a case's own where only it gives one, as the size check of the cases does), else the model's."""
    if quantity in use.mapping and not (isinstance(source, str) and source in table.values):
        return use.map_lines.get(quantity, use.line)
    if isinstance(source, str):
        for values in (spec.inputs, spec.uniforms, *(case.values for case in spec.cases)):
            if source in values:
                return values[source].line
    return use.line


def _mapped_expression(spec: Spec, use: ModelUse, quantity: str, source: object, table: CaseTable,
                       ) -> tuple[np.ndarray, list[str]] | None:
    """A ``map:`` expression (``normalize(Normal)``, ``lightPos.xyz``) over the table's values;
    None for a plain name or none mapped (the caller's fallbacks apply)."""
    if quantity not in use.mapping or not isinstance(source, str) or source in table.values:
        return None
    known = table.values.__contains__
    line = use.map_lines.get(quantity, use.line)
    try:
        expression = parse_expression(source, known)
    except ExpressionError as error:
        raise SpecError(f"map.{quantity}: {error.message}", path=str(spec.path), line=line,
                        hint=error.hint) from None
    unknown = sorted(name for name in expression.names if not known(name))
    if expression.names == {source}:
        return None
    if unknown:
        raise SpecError(f"map.{quantity}: unknown name '{unknown[0]}' in '{source}'", path=str(spec.path),
                        line=line, hint=close_match_hint(unknown[0], table.values))
    try:
        value = evaluate(expression, table.values.__getitem__, known)
    except ExpressionError as error:
        raise SpecError(f"map.{quantity}: {error.message}", path=str(spec.path), line=line,
                        hint=error.hint) from None
    return np.asarray(value, dtype=np.float64), sorted(expression.names)


def _texture(spec: Spec, name: str, source: object, line: int) -> np.ndarray:
    if isinstance(source, str) and source in spec.textures:
        return spec.textures[source].astype(np.float64)
    raise SpecError(f"model quantity '{name}' needs a texture '{source}'", path=str(spec.path),
                    line=line, hint=f"define it under 'textures:' ({source}: {{color: [1, 1, 1, 1]}})")


def _fit(spec: Spec, name: str, shape: tuple[int, ...], array: np.ndarray, count: int,
         line: int, label: str = "") -> np.ndarray:
    """Broadcast to (count, *shape); a 3-vector where 4 are expected gets w (alpha) = 1."""
    got = array.shape[1:]
    if shape == () and got in ((), (1,)):
        array = array.reshape(array.shape[0])
    elif shape == (4,) and got == (3,):
        array = np.concatenate([array, np.ones((array.shape[0], 1))], axis=1)
    elif got != shape:
        raise SpecError(f"{label}model quantity '{name}' takes shape {list(shape)}, the value has {list(got)}",
                        path=str(spec.path), line=line)
    # A read-only view, not a copy: a spec's constants (material, light colors) would otherwise
    # be a dozen (count, 4) float64 arrays, 32 MB each at a million cases. The models only read.
    return np.broadcast_to(array.astype(np.float64, copy=False), (count, *shape))


Prepared = tuple[dict[str, np.ndarray], tuple[str, ...]]  # model_quantities' result


def expectations(spec: Spec, use: ModelUse | None, table: CaseTable, *, explicit: bool = True,
                 prepared: Prepared | None = None, slips: bool = True) -> Expectations:
    """The expected value of each shader output: the model's, then explicit ``expect:`` values.

    ``prepared`` passes quantities already gathered by :func:`model_quantities` (where the spec's
    mistakes are found), so the evaluation itself can overlap the GPU run. ``slips``: offer the
    model's typical-slip variants to explain a failure (a property's many examples do without).
    """
    values: dict[str, np.ndarray] = {}
    terms: dict[str, dict[str, np.ndarray]] = {}
    extras: dict[str, dict[str, np.ndarray]] = {}
    shininess = None
    read: tuple[str, ...] = ()
    variants: Callable[[str], list[tuple[str, np.ndarray]]] | None = None
    if use is not None:
        from shaderlab.reference import MODELS

        model = MODELS[use.name]
        quantities, read = prepared if prepared is not None else model_quantities(spec, use, table)
        result = model.evaluate(quantities, use.options)
        for output in model.outputs:
            target = use.outputs.get(output.name, output.target)
            value = np.asarray(result.outputs[output.name], dtype=np.float64).reshape(table.count, -1)
            # An output passed straight through from a (broadcast) quantity: _explicit writes rows.
            values[target] = value if value.flags.writeable else value.copy()
            if output.name in result.terms:
                terms[target] = result.terms[output.name]
            if output.name in result.extras:
                extras[target] = result.extras[output.name]
        shininess = model.shininess(quantities, use.options)
        variants = _variant_outputs(model, use, quantities, table.count) if slips else None
    if explicit:
        _explicit(spec, table, values)
    return Expectations(values, terms, shininess, read, extras, variants)


def _variant_outputs(model: Any, use: ModelUse, quantities: dict[str, np.ndarray],
                     count: int) -> Callable[[str], list[tuple[str, np.ndarray]]]:
    def outputs(target: str) -> list[tuple[str, np.ndarray]]:
        from shaderlab.compare.variants import variants

        names = [o.name for o in model.outputs if use.outputs.get(o.name, o.target) == target]
        if not names:
            return []
        found = []
        for words, changed, options in variants(quantities, use.options):
            try:
                value = model.evaluate(changed, options).outputs[names[0]]
            except (ValueError, KeyError):  # a variant this model cannot run
                continue
            found.append((words, np.asarray(value, dtype=np.float64).reshape(count, -1)))
        return found

    return outputs


def _explicit(spec: Spec, table: CaseTable, values: dict[str, np.ndarray]) -> None:
    """Explicit ``expect:`` values replace the model's for their cases."""
    for index, case in enumerate(spec.cases):
        for output, expected in case.expected.items():
            flat = expected.reshape(-1)
            if output not in values:
                values[output] = np.full((table.count, flat.size), np.nan)
            if values[output].shape[1] != flat.size:
                raise SpecError(f"expect.{output}: {flat.size} numbers given, the output has "
                                f"{values[output].shape[1]}", path=str(spec.path),
                                line=case.expected_lines.get(output, case.line))
            values[output][index] = flat
