"""Spec -> a table of cases: every named value as an array with one row per case.

Explicit cases come first, in spec order, then ``samples`` cases drawn from the ``inputs:``
domains with a seeded generator, so the same spec and seed give the same cases on every machine.
A value an explicit case does not set comes from the spec's ``inputs:``/``uniforms:`` entry (a
domain entry is sampled for that case too).
"""
from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import overload

import numpy as np

from shaderlab.errors import SpecError
from shaderlab.spec.expressions import ExpressionError, Operand, evaluate
from shaderlab.spec.model import Spec, Value

FLOAT32_MAX = float(np.finfo(np.float32).max)  # the GPU's float: a larger value reads as inf


class CaseNames(Sequence[str]):
    """The explicit cases' names, then "sample 1".."sample N", made when asked for: a million
    name strings would be 60 MiB and 0.2 s for the few that a report ever shows."""

    def __init__(self, explicit: Sequence[str], samples: int) -> None:
        self.explicit = tuple(explicit)
        self.samples = samples

    def __len__(self) -> int:
        return len(self.explicit) + self.samples

    @overload
    def __getitem__(self, index: int) -> str: ...
    @overload
    def __getitem__(self, index: slice) -> tuple[str, ...]: ...

    def __getitem__(self, index: int | slice) -> str | tuple[str, ...]:
        if isinstance(index, slice):
            return tuple(self[i] for i in range(*index.indices(len(self))))
        position = index + len(self) if index < 0 else index
        if not 0 <= position < len(self):
            raise IndexError("case index out of range")
        if position < len(self.explicit):
            return self.explicit[position]
        return f"sample {position - len(self.explicit) + 1}"

    def __iter__(self) -> Iterator[str]:
        return (self[i] for i in range(len(self)))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, CaseNames):
            return (self.explicit, self.samples) == (other.explicit, other.samples)
        return isinstance(other, Sequence) and tuple(self) == tuple(other)

    def __hash__(self) -> int:
        return hash((self.explicit, self.samples))

    def __repr__(self) -> str:
        return f"CaseNames({list(self.explicit)!r}, samples={self.samples})"


@dataclass(frozen=True)
class CaseTable:
    count: int
    names: Sequence[str]  # "head-on light", "sample 3"
    lines: tuple[int | None, ...]  # spec line of an explicit case; None for a sampled one
    values: dict[str, np.ndarray]  # name -> (count, *shape)

    def row(self, index: int) -> dict[str, np.ndarray]:
        return {name: array[index] for name, array in self.values.items()}


# A million cases take ~0.75 GiB in the parent; this bound keeps a run under ~2 GiB and says so
# instead of failing an allocation deep inside NumPy.
MAX_SAMPLES = 2_000_000


def build_cases(spec: Spec, samples: int | None = None, seed: int | None = None) -> CaseTable:
    given = samples is not None
    samples = spec.samples if samples is None else samples
    if samples > MAX_SAMPLES:
        raise SpecError(f"{samples:,} sampled cases is more than the {MAX_SAMPLES:,} one run checks",
                        path=str(spec.path), line=None if given else spec.line_of.get("samples"),
                        hint=("--samples " if given else "samples: ") + f"{MAX_SAMPLES:,}".replace(",", "")
                        + " or fewer; run several seeds (--seed) for more")
    base = {**spec.uniforms, **spec.inputs}
    rng = _generator(spec.seed if seed is None else seed, [base, *(case.values for case in spec.cases)])
    has_domains = any(value.domain is not None for value in spec.inputs.values())
    blocks: list[dict[str, np.ndarray]] = []
    for case in spec.cases:
        blocks.append(evaluate_values(spec, {**base, **case.values}, 1, rng))
    sampled = samples if has_domains and samples > 0 else 0
    if sampled:
        blocks.append(evaluate_values(spec, base, sampled, rng))
    if not blocks:
        raise SpecError("the spec has no cases", path=str(spec.path), line=1,
                        hint="add 'cases:' or sampled 'inputs:' domains with samples > 0")
    names = CaseNames([case.name for case in spec.cases], sampled)
    lines = tuple(case.line for case in spec.cases) + (None,) * sampled
    return CaseTable(len(names), names, lines, _concatenate(spec, blocks))


def uniform_values(spec: Spec) -> dict[str, np.ndarray]:
    """The spec's uniforms (and helper values), one value each: shape (*shape)."""
    rng = _generator(spec.seed, [spec.uniforms])
    return {name: array[0] for name, array in evaluate_values(spec, spec.uniforms, 1, rng).items()}


def _generator(seed: int | None, definitions: Sequence[Mapping[str, Value]]) -> np.random.Generator | None:
    """The seeded generator the domains among ``definitions`` draw from; None where no value has
    a domain (numpy.random then stays unimported: a spec of given cases draws nothing)."""
    if not any(value.domain is not None for values in definitions for value in values.values()):
        return None
    return np.random.default_rng(seed)


def evaluate_values(spec: Spec, definitions: Mapping[str, Value], count: int,
                    rng: np.random.Generator | None) -> dict[str, np.ndarray]:
    """Every definition as (count, *shape), in dependency order; errors name the value's line.
    ``rng``: what the domains draw from (None only where none of ``definitions`` has one)."""
    evaluator = _Evaluator(spec, definitions, count, rng)
    for name in definitions:
        evaluator.compute(name)
    return evaluator.done


class _Evaluator:
    """The values of one block of cases, each computed once, dependencies first.

    A class rather than a self-referencing closure: the closure's cycle kept every sampled block
    (23 MiB per vec3 at a million cases) alive until the garbage collector happened by.
    """

    def __init__(self, spec: Spec, definitions: Mapping[str, Value], count: int,
                 rng: np.random.Generator | None) -> None:
        self.spec, self.definitions, self.count, self.rng = spec, definitions, count, rng
        self.done: dict[str, np.ndarray] = {}
        self.visiting: set[str] = set()

    def known(self, name: str) -> bool:
        return name in self.definitions

    def compute(self, name: str) -> np.ndarray:
        spec = self.spec
        if name in self.done:
            return self.done[name]
        value = self.definitions.get(name)
        if value is None:
            raise SpecError(f"unknown name '{name}'", path=str(spec.path), line=1)
        if name in self.visiting:
            raise SpecError(f"{name}: its value depends on itself", path=str(spec.path),
                            line=value.line, hint="break the cycle between the expressions")
        self.visiting.add(name)
        try:
            with np.errstate(all="ignore"):  # a value that is not finite is reported below instead
                array = _compute(value, self.count, self.rng, self.compute, self.known)
        except ExpressionError as error:
            if error.operands is not None and value.expression is not None:
                raise self._size_error(name, value, error.operands) from None
            raise SpecError(f"{name}: {error.message}", path=str(spec.path), line=value.line,
                            hint=error.hint) from None
        except (ValueError, KeyError, IndexError, np.linalg.LinAlgError) as error:
            raise SpecError(f"{name}: cannot compute the value: {error}", path=str(spec.path),
                            line=value.line) from None
        self.visiting.discard(name)
        if not np.isfinite(array).all() or np.any(np.abs(array) > FLOAT32_MAX):
            raise SpecError(f"{name}: the value is not finite ({_first_nonfinite(array)})",
                            path=str(spec.path), line=value.line,
                            hint="check for a division by zero or a domain that reaches it")
        count = self.count
        self.done[name] = np.broadcast_to(array, (count, *array.shape[1:])) if array.shape[0] == 1 else array
        return self.done[name]


    def _size_error(self, name: str, value: Value, operands: tuple[Operand, Operand]) -> SpecError:
        """Sizes that do not match, each operand's named; the line is that of the value written
        with the odd size: a name's own constant when the other side is not written in the
        expression (``light.position: [5, 2]`` in ``light.position - varyingVertPos``), else the
        expression's (``[1, 2] + offset``)."""
        assert value.expression is not None
        parts, line, culprit = [], value.line, None
        for operand in operands:
            source = self.definitions.get(operand.name) if operand.name is not None else None
            where = f" (line {source.line})" if source is not None and source.line != value.line else ""
            parts.append(f"{operand.text} is {_size(operand.shape)}{where}")
        named = [o for o in operands if o.name is not None]
        constants = [o for o in named if self.definitions[o.name or ""].constant is not None]
        # A case's value whose size differs from the spec's own entry for it is the odd one first.
        resized = [o for o in constants if self._resized_by_case(o.name or "")]
        if len(resized) == 1:
            culprit = resized[0]
        elif len(constants) == 1 and not any(o.literal for o in operands):
            culprit = constants[0]
        if culprit is not None:
            line = self.definitions[culprit.name or ""].line
        hint = (f"give {culprit.name} the size the shader declares" if culprit is not None
                else "give the operands the same size (or one of them a single number)")
        return SpecError(f"{name}: sizes do not match in '{value.expression.text}': {', '.join(parts)}",
                         path=str(self.spec.path), line=line, hint=hint)


    def _resized_by_case(self, name: str) -> bool:
        value, own = self.definitions[name], {**self.spec.uniforms, **self.spec.inputs}.get(name)
        return (own is not None and own is not value and own.constant is not None and value.constant is not None
                and own.constant.shape != value.constant.shape)


def _size(shape: tuple[int, ...]) -> str:
    if shape in ((), (1,)):
        return "a number"
    if len(shape) == 1:
        return f"a {shape[0]}-vector"
    return "a " + "x".join(str(n) for n in shape) + " matrix"


def _compute(value: Value, count: int, rng: np.random.Generator | None, compute, known) -> np.ndarray:  # type: ignore[no-untyped-def]
    if value.constant is not None:
        return value.constant[None, ...]
    if value.expression is not None:
        if count > 1:
            # Expressions act on each case alone: over values that are one row for every case
            # (the spec's matrices) one row is the answer, e.g. inverse_transpose(mv_matrix)
            # once instead of a million 4x4 inverses (0.7 s, 128 MB).
            try:
                return np.asarray(evaluate(value.expression, _one_row(compute), known), dtype=np.float64)
            except _PerCase:
                pass  # the values it read so far are computed; the full run reads them in order
        return np.asarray(evaluate(value.expression, compute, known), dtype=np.float64)
    assert value.domain is not None and rng is not None
    return value.domain.sample(rng, count, compute)


class _PerCase(Exception):
    """An expression read a value that differs between cases."""


def _one_row(compute: Callable[[str], np.ndarray]) -> Callable[[str], np.ndarray]:
    def lookup(name: str) -> np.ndarray:
        array: np.ndarray = compute(name)
        if not _single_row(array):
            raise _PerCase(name)
        return array[:1]
    return lookup


def _concatenate(spec: Spec, blocks: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    result = {}
    for name in dict.fromkeys(name for block in blocks for name in block):
        if any(name not in block for block in blocks):
            # Only some explicit cases set it, and nothing gives the others a value.
            case = next(c for c in spec.cases if name in c.values)
            raise SpecError(f"{name}: set in some cases but has no value for the others",
                            path=str(spec.path), line=case.values[name].line,
                            hint=f"give '{name}' a default under 'inputs:' or 'uniforms:'")
        arrays = [block[name] for block in blocks]
        shapes = {array.shape[1:] for array in arrays}
        if len(shapes) > 1:
            raise SpecError(f"{name}: cases give values of different sizes "
                            f"({' and '.join(str(list(s)) for s in sorted(shapes))})",
                            path=str(spec.path), line=_odd_one_out(spec, name, arrays),
                            hint="give every case the same size")
        result[name] = _joined(arrays)
    return result


def _joined(arrays: list[np.ndarray]) -> np.ndarray:
    """The blocks one after another; a value that is the same in every case (a spec's uniform, a
    material) stays one row broadcast to all cases, a read-only view instead of count copies."""
    count = sum(array.shape[0] for array in arrays)
    first = np.asarray(arrays[0][0], dtype=np.float64)
    if all(_single_row(array) and _same_bits(array[0], first) for array in arrays):
        return np.broadcast_to(first, (count, *first.shape))
    return np.ascontiguousarray(np.concatenate(arrays, axis=0), dtype=np.float64)


def _single_row(array: np.ndarray) -> bool:
    return array.shape[0] == 1 or array.strides[0] == 0


def _same_bits(row: np.ndarray, first: np.ndarray) -> bool:
    """Bit-equal, so -0.0 and 0.0 (which compare equal) each keep their own sign."""
    return np.asarray(row, dtype=np.float64).tobytes() == first.tobytes()


def _first_nonfinite(array: np.ndarray) -> str:
    rows = array.reshape(array.shape[0], -1)
    bad = int(np.flatnonzero(~(np.abs(rows) <= FLOAT32_MAX).all(axis=1))[0])
    what = "nan" if np.isnan(rows[bad]).any() else ("inf" if np.isinf(rows[bad]).any() else "beyond float's range")
    return what if array.shape[0] == 1 else f"{what} in case row {bad + 1}"


def _odd_one_out(spec: Spec, name: str, arrays: list[np.ndarray]) -> int | None:
    """The line of the first case whose value's size differs from the others' (the blocks are the
    explicit cases in order, then the sampled ones)."""
    shapes = [array.shape[1:] for array in arrays]
    # The spec's own entry (what a case that does not set the name, or a sampled case, gets) sets
    # the size; without one, the size most cases give.
    base = [shape for index, shape in enumerate(shapes)
            if index >= len(spec.cases) or name not in spec.cases[index].values]
    common = base[0] if base else max(set(shapes), key=shapes.count)
    for index, shape in enumerate(shapes):
        if shape != common and index < len(spec.cases):
            case = spec.cases[index]
            return case.values[name].line if name in case.values else case.line
    return _line(spec, name)


def _line(spec: Spec, name: str) -> int | None:
    for source in (spec.inputs, spec.uniforms):
        if name in source:
            return source[name].line
    for case in spec.cases:
        if name in case.values:
            return case.values[name].line
    return None
