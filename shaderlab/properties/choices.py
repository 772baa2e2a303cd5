"""An example as a few compact choices, which NumPy expands into a batch of unit parameters.

The choices, in the order Hypothesis' strategy draws them (shaderlab.properties.shrink):

- ``example``: bytes for parameters shared by the whole batch (a rigid motion, a light color);
  all zero is the simplest (no motion);
- ``size``: an index into the sizes, 1 to ``batch`` then the full batch FULL_BATCH_WEIGHT times
  as often: a uniform draw picks the full batch most of the time, and shrinking the index still
  walks down to 1;
- ``skip``: where in the drawn rows the batch starts (wrapping), so the shrinker can keep just the
  failing row: it lowers ``size`` and raises ``skip`` in one step (Hypothesis' pair redistribution);
- ``seed``: the rows, ``unit_rows(seed, batch, width)`` (a counter-based hash, so the rows of many
  examples come from one NumPy expression);
- ``scales``: one byte per parameter column, multiplying it (byte b >= SCALE_LEVELS: 1, else
  b / SCALE_LEVELS): mostly 1 while generating, and the shrinker lowers each as far as the failure
  allows, down to 0 for a parameter that does not matter, which is what makes the one case left
  simple to read.

They are Hypothesis' own choice sequence for that strategy, so an example drawn without
Hypothesis (shaderlab.properties.generate) can be handed to its shrinker as it is.
"""
from __future__ import annotations

import numpy as np

from shaderlab.properties.batches import Batch, BatchPlan

FULL_BATCH_WEIGHT = 9  # the full batch is drawn ~9 times in 10
SCALE_LEVELS = 64  # scale bytes below this are fractions; a column keeps its whole range 3 times in 4
UNIT_SCALE = 65535.0  # an example parameter is one big-endian uint16
SEED_LIMIT = (1 << 32) - 1


def unit_rows(seeds: np.ndarray, batch: int, width: int) -> np.ndarray:
    """(len(seeds), batch, width) numbers in [0, 1): SplitMix64 of (seed, position) per number.
    A NumPy Generator per example costs ~50-100 us to build; this costs that for all of them."""
    index = np.arange(batch * width, dtype=np.uint64)
    z = (np.asarray(seeds, dtype=np.uint64)[:, None] << np.uint64(32)) | index[None, :]
    z = z + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return ((z >> np.uint64(11)).astype(np.float64) * 2.0**-53).reshape(len(seeds), batch, width)


def _units(raw: bytes, width: int) -> np.ndarray:
    return np.frombuffer(raw, dtype=">u2").astype(np.float64).reshape(-1, width) / UNIT_SCALE


# [example bytes], size index, skip, seed, [scale bytes]: the bracketed ones only when the plan
# has such parameters.
Choices = tuple[int | bytes, ...]


def size_count(batch: int) -> int:
    """How many size options there are: 1..batch once each, then the full batch FULL_BATCH_WEIGHT x batch times."""
    return batch + FULL_BATCH_WEIGHT * batch


def size_of(index: int, batch: int) -> int:
    return index + 1 if index < batch else batch


def simplest(plan: BatchPlan) -> Choices:
    """The all-zero choices: one case, every parameter 0 (Hypothesis' first example too)."""
    return (*([bytes(2 * plan.example_extra)] if plan.example_extra else []), 0, 0, 0,
            *([bytes(plan.case_width)] if plan.case_width else []))


def batch_of(plan: BatchPlan, batch: int, choices: Choices) -> Batch:
    """The batch a choice sequence stands for."""
    return batches_of(plan, batch, [choices])[0]


def batches_of(plan: BatchPlan, batch: int, many: list[Choices]) -> list[Batch]:
    """The batches of many choice sequences, their rows drawn together."""
    at = 1 if plan.example_extra else 0
    width = plan.case_width
    rows = unit_rows(np.array([int(c[at + 2]) for c in many], dtype=np.uint64), batch, width)
    if width:
        levels = np.frombuffer(b"".join(c[at + 3] for c in many), dtype=np.uint8).reshape(len(many), 1, width)  # type: ignore[misc]
        rows *= np.minimum(levels / SCALE_LEVELS, 1.0)
    made = []
    for k, choices in enumerate(many):
        example = _units(choices[0], 1).reshape(-1) if plan.example_extra else np.zeros(0)  # type: ignore[arg-type]
        size, skip = int(choices[at]), int(choices[at + 1])
        chosen = (skip + np.arange(size_of(size, batch))) % batch
        made.append(Batch(rows[k][chosen], example))
    return made


def with_one_row(plan: BatchPlan, batch: int, choices: Choices, row: int) -> Choices:
    """The choices of a batch of one case: row ``row`` (0-based) of the batch ``choices`` draw."""
    items = list(choices)
    at = 1 if plan.example_extra else 0
    items[at] = 0  # size 1
    items[at + 1] = (int(items[at + 1]) + row) % batch
    return tuple(items)
