"""Hypothesis shrinks a failing example to the smallest one that still fails.

Loaded only when a property has something to shrink or replay: a failing example from the bulk
judgement, or failures a ``shaderlab-dev`` run stored in ``.hypothesis/``. The example's choices
(shaderlab.properties.choices) go into an example database under the property's key, as
Hypothesis' secondary corpus (examples that failed but are not minimal yet); a Hypothesis run with
only its reuse and shrink phases then replays them, keeps the first that fails and shrinks it,
one GPU call per step. With ``shaderlab-dev`` that database is the one in ``.hypothesis/``, so the
minimal example is stored there and tried first next time; otherwise it lives in memory and
nothing touches the disk.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, Phase, Verbosity, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st
from hypothesis.database import (
    DirectoryBasedExampleDatabase,
    ExampleDatabase,
    InMemoryExampleDatabase,
    choices_to_bytes,
)
from hypothesis.errors import HypothesisException

from shaderlab.properties.batches import Batch, BatchPlan
from shaderlab.properties.choices import SEED_LIMIT, Choices, batch_of, size_count
from shaderlab.properties.profiles import DATABASE_DIR

# No generate phase: the examples were drawn and judged already (shaderlab.properties.generate).
PHASES = (Phase.reuse, Phase.shrink)
SHRINK_SEED = 0  # the shrinker's own random choices: fixed, so a shrink repeats exactly
SECONDARY = b".secondary"  # Hypothesis' key suffix for failing examples it has not shrunk yet
# Hypothesis stops replaying once this many examples passed with none failing: more than the
# starts and a database's few entries, so each of them is tried.
REPLAYS = 100


class _Fails(Exception):
    """Raised inside the Hypothesis test so it shrinks; never leaves this module."""


def batch_strategy(plan: BatchPlan, batch: int) -> st.SearchStrategy[Batch]:
    """Draws exactly the choices batches.batch_of reads, so a stored example replays as drawn."""
    sizes = st.integers(0, size_count(batch) - 1)
    skips = st.integers(0, batch - 1)
    seeds = st.integers(0, SEED_LIMIT)
    scales = st.binary(min_size=plan.case_width, max_size=plan.case_width)
    example_bytes = st.binary(min_size=2 * plan.example_extra, max_size=2 * plan.example_extra)

    @st.composite
    def draw(draw: Any) -> Batch:
        items: list[int | bytes] = [draw(example_bytes)] if plan.example_extra else []
        items += [draw(sizes), draw(skips), draw(seeds)]
        if plan.case_width:
            items.append(draw(scales))
        return batch_of(plan, batch, tuple(items))

    return draw()


def database_key(label: str) -> bytes:
    return f"shaderlab:{label}".encode()


def stored_database() -> ExampleDatabase:
    """``.hypothesis/examples`` in the working directory of this run (made when first written)."""
    return DirectoryBasedExampleDatabase(Path(DATABASE_DIR).resolve())


def has_stored(database: ExampleDatabase, label: str) -> bool:
    key = database_key(label)
    return any(True for _ in database.fetch(key)) or any(True for _ in database.fetch(key + SECONDARY))


def shrink(plan: BatchPlan, batch: int, label: str, fails: Callable[[Batch], bool],
           starts: Sequence[Choices] = (), database: ExampleDatabase | None = None) -> str | None:
    """Replay ``starts`` (and what ``database`` holds for the property), shrink the first that fails.

    ``fails`` judges one batch and remembers the last failing one: after the run that is the
    minimal example. Returns None when some example failed, "passed" when none did, else why
    Hypothesis could not go on (a shader that answers differently on a replay).
    """
    store = database if database is not None else InMemoryExampleDatabase()
    key = database_key(label)
    for choices in starts:
        store.save(key + SECONDARY, choices_to_bytes(choices))
    failed = [False]

    def test(example: Batch) -> None:
        if fails(example):
            failed[0] = True
            raise _Fails

    test.__name__ = test.__qualname__ = "property_" + "".join(c if c.isalnum() else "_" for c in label)
    chosen = settings(database=store, derandomize=False, max_examples=max(len(starts), REPLAYS), phases=PHASES,
                      deadline=None, suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet,
                      report_multiple_bugs=False, print_blob=False)
    # @seed first (it would drop the database), then the settings that keep it.
    runner = chosen(hypothesis_seed(SHRINK_SEED)(given(batch_strategy(plan, batch))(test)))
    runner._hypothesis_internal_database_key = key  # type: ignore[attr-defined]
    try:
        runner()
    except _Fails:
        return None
    except HypothesisException as error:  # Flaky: the shader answered differently on a replay
        text = str(error).strip().splitlines()
        return f"Hypothesis could not replay the failure: {text[0] if text else error}"
    return "passed" if not failed[0] else None
