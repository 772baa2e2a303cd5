"""Profiles for property runs: reproducible for grading and CI, random for development.

- ``shaderlab-ci``: derandomized, no example database: the same spec and shader give the same
  examples, the same minimal case and the same report on every machine.
- ``shaderlab-dev``: random, with Hypothesis' example database under ``.hypothesis/`` so a failure
  found once is tried first next time; every run prints its seed, ``--seed S`` replays it (a
  seeded replay leaves the database alone, as Hypothesis' @seed does).
- ``ci``: named after Hypothesis' own CI profile (derandomized, no database), chosen by default
  when the ``CI`` variable is set.

Nothing here imports Hypothesis: a property run that finds nothing to shrink never loads it.
No run has a deadline: a GPU call's time depends on the machine, not on the shader's logic.
"""
from __future__ import annotations

import os
import random
from dataclasses import dataclass

from shaderlab.errors import UsageError, close_match_hint

CI_PROFILE = "shaderlab-ci"
DEV_PROFILE = "shaderlab-dev"
HYPOTHESIS_CI = "ci"
DATABASE_DIR = ".hypothesis/examples"

PROFILES = (CI_PROFILE, DEV_PROFILE, HYPOTHESIS_CI)

# Which failing properties Hypothesis shrinks (RunSettings.shrink). Shrinking changes no verdict,
# only which failing example a property reports: the first one found, or the smallest.
SHRINK_ALL = "all"
SHRINK_FIRST = "first"  # in order, until one property reports a shrunk case: the one a report showing one case shows
SHRINK_NONE = "none"  # a report that shows none of them (grading, when a named case fails)
RANDOM_PROFILES = (DEV_PROFILE,)  # the others are derandomized


def default_profile() -> str:
    """Hypothesis' own ``ci`` when CI is set (as Hypothesis itself does), else reproducible."""
    return HYPOTHESIS_CI if os.environ.get("CI") else CI_PROFILE


def check_profile(name: str) -> str:
    if name not in PROFILES:
        raise UsageError(f"unknown profile '{name}'", hint=close_match_hint(name, PROFILES))
    return name


@dataclass(frozen=True)
class RunSettings:
    """How to run a spec's properties: picklable, so the isolated child gets them as they are."""

    profile: str = CI_PROFILE
    seed: int | None = None  # replay this run; None: derandomized, or a fresh seed if random
    examples: int | None = None  # None: the spec's own
    shrink: str = SHRINK_ALL  # SHRINK_ALL, SHRINK_FIRST or SHRINK_NONE; failures a database replays always are


def draw_seed(run: RunSettings) -> int | None:
    """The seed the examples are drawn with: None when derandomized, else the one to report."""
    if run.seed is not None:
        return run.seed
    if check_profile(run.profile) in RANDOM_PROFILES:
        return random.SystemRandom().randrange(1 << 32)
    return None


def stores_failures(run: RunSettings) -> bool:
    """A fresh random run keeps failures in the example database; a seeded replay leaves it alone."""
    return check_profile(run.profile) == DEV_PROFILE and run.seed is None
