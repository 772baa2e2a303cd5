"""Drawing a property's examples as choice sequences, and Hypothesis shrinking from them.
No GPU: the examples are judged by plain predicates over their unit parameters."""
from __future__ import annotations

import numpy as np

from shaderlab.properties.batches import Batch, BatchPlan
from shaderlab.properties.choices import batch_of, simplest, with_one_row
from shaderlab.properties.generate import draw_examples, key
from shaderlab.properties.shrink import shrink

PLAN = BatchPlan((("position", 0, 3), ("normal", 3, 2)), 1, 3)  # 6 parameters per case, 3 per example
BATCH = 64


def test_the_first_example_is_the_simplest_and_none_repeats() -> None:
    drawn = draw_examples(PLAN, BATCH, 25, "spec.yaml:reference", None)
    assert len(drawn) == 25
    assert drawn[0].choices == simplest(PLAN)
    assert drawn[0].batch.count == 1 and not drawn[0].batch.cases.any() and not drawn[0].batch.example.any()
    assert len({key(d.batch) for d in drawn}) == 25
    assert sum(d.batch.count == BATCH for d in drawn) > 15  # the full batch most of the time


def test_the_draws_depend_on_the_label_and_the_seed_only() -> None:
    def keys(label: str, seed: int | None) -> list[bytes]:
        return [key(d.batch) for d in draw_examples(PLAN, BATCH, 10, label, seed)]

    assert keys("a.yaml:finite", None) == keys("a.yaml:finite", None)
    assert keys("a.yaml:finite", 7) == keys("a.yaml:finite", 7)
    assert keys("a.yaml:finite", None)[1:] != keys("b.yaml:finite", None)[1:]
    assert keys("a.yaml:finite", 7)[1:] != keys("a.yaml:finite", 8)[1:]


def test_a_domain_with_few_examples_gives_each_once() -> None:
    nothing_drawn = BatchPlan((), 0, 0)  # a batch is then only its size: 4 distinct examples
    drawn = draw_examples(nothing_drawn, 4, 25, "spec.yaml:finite", None)
    assert sorted(d.batch.count for d in drawn) == [1, 2, 3, 4]


def test_one_row_of_an_example_is_that_row_alone() -> None:
    example = draw_examples(PLAN, BATCH, 3, "spec.yaml:finite", None)[2]
    for row in (0, 5, example.batch.count - 1):
        alone = batch_of(PLAN, BATCH, with_one_row(PLAN, BATCH, example.choices, row))
        assert alone.count == 1
        assert np.array_equal(alone.cases[0], example.batch.cases[row])
        assert np.array_equal(alone.example, example.batch.example)


def test_the_shrinker_replays_the_choices_it_is_given_exactly() -> None:
    example = draw_examples(PLAN, BATCH, 5, "spec.yaml:finite", None)[4]
    seen: list[Batch] = []

    def fails(batch: Batch) -> bool:
        seen.append(batch)
        return True

    assert shrink(PLAN, BATCH, "spec.yaml:finite", fails, [example.choices]) is None
    assert key(seen[0]) == key(example.batch)


def test_the_shrinker_goes_to_one_case_at_the_edge_of_the_failure() -> None:
    drawn = draw_examples(PLAN, BATCH, 25, "spec.yaml:finite", None)
    start = next(d for d in drawn if (d.batch.cases[:, 0] > 0.5).sum() > 3)
    last: list[Batch] = []

    def fails(batch: Batch) -> bool:  # fails when some case's first parameter exceeds 0.5
        failed = bool((batch.cases[:, 0] > 0.5).any())
        if failed:
            last[:] = [batch]
        return failed

    assert shrink(PLAN, BATCH, "spec.yaml:finite", fails, [start.choices]) is None
    minimal, = last
    assert minimal.count == 1
    assert 0.5 < minimal.cases[0, 0] < 0.6
    assert not minimal.cases[0, 1:].any() and not minimal.example.any()  # what does not matter goes to 0


def test_an_example_that_no_longer_fails_is_reported() -> None:
    example = draw_examples(PLAN, BATCH, 2, "spec.yaml:finite", None)[1]
    assert shrink(PLAN, BATCH, "spec.yaml:finite", lambda batch: False, [example.choices]) == "passed"


def test_every_stored_example_is_replayed_until_one_fails() -> None:
    from hypothesis.database import InMemoryExampleDatabase, choices_to_bytes

    from shaderlab.properties.shrink import SECONDARY, database_key

    # Hypothesis replays in shortlex order of the stored bytes: the passing one comes first.
    passing, failing = sorted(draw_examples(PLAN, BATCH, 3, "spec.yaml:finite", None)[1:],
                              key=lambda d: (len(choices_to_bytes(d.choices)), choices_to_bytes(d.choices)))
    database = InMemoryExampleDatabase()
    for example in (passing, failing):
        database.save(database_key("spec.yaml:finite") + SECONDARY, choices_to_bytes(example.choices))
    seen: list[bytes] = []

    def fails(batch: Batch) -> bool:  # only the one example fails; nothing it shrinks to does
        seen.append(key(batch))
        return key(batch) == failing.key

    assert shrink(PLAN, BATCH, "spec.yaml:finite", fails, (), database) is None
    assert {passing.key, failing.key} <= set(seen)
