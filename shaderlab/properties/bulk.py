"""Judge many examples of a property in one GPU call.

A GPU call has a fixed cost (~1 ms on llvmpipe: buffers, target, read-back), and expanding a
batch's values has one too, so 25 examples of 256 cases cost several times one table of 6,400.
Every example of a run is drawn before any is judged (shaderlab.properties.generate), so they are
expanded and judged together: the cases of all examples in one table, each run of the property
(its variants) over that table, every run in one GPU call, and one comparison. An example with a
case outside the tolerance is a suspect, judged again on its own, exactly as a single example.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from shaderlab.properties.batches import Batch, BatchPlan
from shaderlab.properties.checks import Property

BULK_CASES = 1 << 18  # cases per call, over all runs: bounds the child's memory like a big spec

Values = dict[str, np.ndarray]


def _groups(batches: Sequence[Batch], runs: int) -> list[list[int]]:
    groups: list[list[int]] = [[]]
    size = 0
    for index, batch in enumerate(batches):
        if groups[-1] and size + batch.count * runs > BULK_CASES:
            groups.append([])
            size = 0
        groups[-1].append(index)
        size += batch.count * runs
    return groups


def candidates(evaluator: object, prop: Property, plan: BatchPlan, batches: Sequence[Batch]) -> set[int]:
    """Indices of the batches with at least one case outside the tolerance.

    A batch outside this set passes for certain (no case exceeds the tolerance, let alone the
    failure margin); one inside is judged again on its own, exactly as a single example.
    """
    if not batches:
        return set()
    runs = len(prop.variants(evaluator.context, *_probe(evaluator, plan, batches[0])))  # type: ignore[attr-defined]
    found: set[int] = set()
    for group in _groups(batches, runs):
        found |= _judge_group(evaluator, prop, plan, [batches[i] for i in group], group)
    return found


def _probe(evaluator: object, plan: BatchPlan, batch: Batch) -> tuple[Values, np.ndarray, np.ndarray]:
    """A one-case slice of a batch, enough for a property to say how many runs it makes."""
    one = Batch(batch.cases[:1], batch.example)
    first = evaluator.expander(plan).values(one)  # type: ignore[attr-defined]
    return first, one.cases[:, plan.case_width - plan.case_extra:], one.example


def runs_of(evaluator: object, prop: Property, plan: BatchPlan, batches: Sequence[Batch]) -> list[Values]:
    """The values of every run over all the batches' cases, in order: the property's variants
    come from each batch with its own example parameters; each run is expanded once for all."""
    joined = Batch(np.concatenate([b.cases for b in batches]), batches[0].example)
    if prop.example_params == 0:  # the variants read per-case parameters only: one batch of all
        return list(evaluator.runs(prop, plan, joined)[0])  # type: ignore[attr-defined]
    expander = evaluator.expander(plan)  # type: ignore[attr-defined]
    first = expander.values(joined)
    total = joined.count
    extra = plan.case_width - plan.case_extra
    per_batch = []
    start = 0
    for b in batches:
        stop = start + b.count
        own = {name: array[start:stop] if array.shape[0] == total else array for name, array in first.items()}
        per_batch.append(prop.variants(evaluator.context, own, b.cases[:, extra:], b.example))  # type: ignore[attr-defined]
        start = stop
    if any([set(o) for o in v] != [set(o) for o in per_batch[0]] for v in per_batch[1:]):
        return _runs_one_by_one(evaluator, prop, plan, batches)  # the examples override different names
    runs = []
    for k, overrides in enumerate(per_batch[0]):
        if not overrides:
            runs.append(first)
            continue
        joined_overrides = {name: np.concatenate([np.broadcast_to(v[k][name], (b.count, *v[k][name].shape[1:]))
                                                  for v, b in zip(per_batch, batches)])
                            for name in overrides}
        runs.append(expander.values(joined, joined_overrides, first))
    return runs


def _runs_one_by_one(evaluator: object, prop: Property, plan: BatchPlan, batches: Sequence[Batch]) -> list[Values]:
    per_batch = [evaluator.runs(prop, plan, b)[0] for b in batches]  # type: ignore[attr-defined]
    return [{name: np.concatenate([np.broadcast_to(r[k][name], (b.count, *r[k][name].shape[1:]))
                                   for r, b in zip(per_batch, batches)])
             for name in per_batch[0][k]} for k in range(len(per_batch[0]))]


def _tolerance_groups(evaluator: object, values: Values, counts: np.ndarray) -> list[list[int]]:
    """The examples by the largest specular exponent among their cases: the comparison's
    tolerance follows the largest in its table, so examples are judged together only with
    others that give them their own tolerance."""
    shininess = evaluator.shininess(values)  # type: ignore[attr-defined]
    if shininess is None or shininess.size != int(counts.sum()) or np.all(shininess == shininess[0]):
        return [list(range(len(counts)))]
    largest = np.maximum.reduceat(shininess, np.concatenate([[0], np.cumsum(counts)[:-1]]))
    return [list(np.flatnonzero(largest == value)) for value in np.unique(largest)]


def _judge_group(evaluator: object, prop: Property, plan: BatchPlan, batches: list[Batch],
                 indices: list[int]) -> set[int]:
    counts = np.array([b.count for b in batches])
    runs = runs_of(evaluator, prop, plan, batches)
    tolerances = _tolerance_groups(evaluator, runs[0], counts)
    if len(tolerances) > 1:
        return set().union(*(_judge_group(evaluator, prop, plan, [batches[i] for i in group],
                                          [indices[i] for i in group]) for group in tolerances))
    comparison, _ = evaluator.judge(prop, runs, int(counts.sum()), ())  # type: ignore[attr-defined]
    if comparison.missing:
        return set(indices)
    owner = np.repeat(np.arange(len(batches)), counts)
    return {indices[i] for i in np.unique(owner[comparison.failed])}
