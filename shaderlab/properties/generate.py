"""The examples of a property run, drawn without Hypothesis' engine.

Hypothesis spends ~1-2 ms of its own per example (its engine, the choice tree, the strategy's
draws), more than a GPU call spends on the example's cases, and importing it costs ~0.2-0.4 s.
A property's examples are all judged together anyway (shaderlab.properties.bulk), so they are
drawn here as choice sequences of the batch strategy (shaderlab.properties.choices),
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

from shaderlab.properties.batches import Batch, BatchPlan
from shaderlab.properties.choices import (
    SEED_LIMIT,
    Choices,
    batches_of,
    simplest,
    size_count,
)

REDRAWS = 4  # rounds of drawing again the examples that repeated one drawn before


@dataclass(frozen=True)
class Drawn:
    """One example: its batch, and the choices that make it (what the shrinker starts from)."""

    batch: Batch
    choices: Choices
    key: bytes  # key(batch)


def key(batch: Batch) -> bytes:
    """The identity of an example: its parameters, exactly, and its size (a plan may have none)."""
    return b"%d|" % batch.count + batch.cases.tobytes() + b"|" + batch.example.tobytes()


def digest(label: str) -> int:
    """A stable 64-bit number for a spec file name and a property (not Python's salted hash)."""
    return int.from_bytes(hashlib.sha256(label.encode()).digest()[:8], "big")


def _choices(rng: np.random.Generator, plan: BatchPlan, batch: int, count: int) -> list[Choices]:
    """``count`` uniform choice sequences, drawn column by column."""
    example = rng.integers(0, 256, (count, 2 * plan.example_extra), dtype=np.uint8)
    sizes = rng.integers(0, size_count(batch), count)
    skips = rng.integers(0, batch, count)
    seeds = rng.integers(0, SEED_LIMIT, count, endpoint=True)
    scales = rng.integers(0, 256, (count, plan.case_width), dtype=np.uint8)
    return [(*([example[i].tobytes()] if plan.example_extra else []), int(sizes[i]), int(skips[i]), int(seeds[i]),
             *([scales[i].tobytes()] if plan.case_width else [])) for i in range(count)]


def draw_examples(plan: BatchPlan, batch: int, examples: int, label: str, seed: int | None) -> list[Drawn]:
    """``examples`` distinct examples (fewer when the domain has fewer), the simplest first."""
    if examples <= 0:
        return []
    rng = np.random.default_rng([digest(label)] + ([] if seed is None else [seed]))
    drawn: list[Drawn] = []
    seen: set[bytes] = set()
    pending = [simplest(plan)] + _choices(rng, plan, batch, examples - 1)
    for _ in range(REDRAWS):
        for choices, made in zip(pending, batches_of(plan, batch, pending)):
            identity = key(made)
            if len(drawn) < examples and identity not in seen:
                seen.add(identity)
                drawn.append(Drawn(made, choices, identity))
        if len(drawn) == examples:
            break
        pending = _choices(rng, plan, batch, examples - len(drawn))
    return drawn
