"""The examples of a property run, drawn without Hypothesis' engine.

Hypothesis spends ~1-2 ms of its own per example (its engine, the choice tree, the strategy's
draws), more than a GPU call spends on the example's cases, and importing it costs ~0.2-0.4 s.
A property's examples are all judged together anyway (shaderlab.properties.bulk), so they are
drawn here as choice sequences of the batch strategy (shaderlab.properties.batches.Choices),
uniformly, with NumPy: example 0 is the simplest (all choices zero, as Hypothesis starts too), and
an example whose batch repeats one already drawn is drawn again. Only when some example fails is
Hypothesis loaded, to shrink that example's choices (shaderlab.properties.shrink).

The draws depend on the spec's file name, the property and the seed only, so the default profile
draws the same examples on every machine.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from shaderlab.properties.batches import (
    SEED_LIMIT,
    Batch,
    BatchPlan,
    Choices,
    batch_of,
    simplest,
    size_count,
)

REDRAWS = 4  # a repeated example is drawn again up to this many times per example asked for


@dataclass(frozen=True)
class Drawn:
    """One example: its batch, and the choices that make it (what the shrinker starts from)."""

    batch: Batch
    choices: Choices


def key(batch: Batch) -> bytes:
    """The identity of an example: its parameters, exactly, and its size (a plan may have none)."""
    return b"%d|" % batch.count + batch.cases.tobytes() + b"|" + batch.example.tobytes()


def digest(label: str) -> int:
    """A stable 64-bit number for a spec file name and a property (not Python's salted hash)."""
    return int.from_bytes(hashlib.sha256(label.encode()).digest()[:8], "big")


def _choices(rng: np.random.Generator, plan: BatchPlan, batch: int) -> Choices:
    example = [rng.bytes(2 * plan.example_extra)] if plan.example_extra else []
    size = int(rng.integers(0, size_count(batch)))
    skip = int(rng.integers(0, batch))
    seed = int(rng.integers(0, SEED_LIMIT, endpoint=True))
    scales = [rng.bytes(plan.case_width)] if plan.case_width else []
    return (*example, size, skip, seed, *scales)


def draw_examples(plan: BatchPlan, batch: int, examples: int, label: str, seed: int | None) -> list[Drawn]:
    """``examples`` distinct examples (fewer when the domain has fewer), the simplest first."""
    rng = np.random.default_rng([digest(label)] + ([] if seed is None else [seed]))
    drawn: list[Drawn] = []
    seen: set[bytes] = set()
    choices = simplest(plan)
    for _ in range(examples * REDRAWS):
        if len(drawn) == examples:
            break
        made = batch_of(plan, batch, choices)
        if key(made) not in seen:
            seen.add(key(made))
            drawn.append(Drawn(made, choices))
        choices = _choices(rng, plan, batch)
    return drawn
