"""Exceptions that mean "cannot go on". Findings are values (Diagnostic, CaseResult), not these.

Every error renders as one line a user can act on: ``path:line: message (hint: ...)``.
"""
from __future__ import annotations

from collections.abc import Iterable

# Exit codes shared by every command.
EXIT_OK = 0
EXIT_FINDINGS = 1
EXIT_USAGE = 2


class ShaderlabError(Exception):
    """Base class: a user-facing failure with an optional location and hint."""

    exit_code = EXIT_USAGE

    def __init__(
        self,
        message: str,
        *,
        path: str | None = None,
        line: int | None = None,
        hint: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.path = path
        self.line = line
        self.hint = hint

    def __str__(self) -> str:
        where = ""
        if self.path is not None:
            where = f"{self.path}:{self.line}: " if self.line is not None else f"{self.path}: "
        hint = f" (hint: {self.hint})" if self.hint else ""
        return f"{where}{self.message}{hint}"


class UsageError(ShaderlabError):
    """Bad command-line usage or an input path that cannot be used."""


class ConfigError(ShaderlabError):
    """Bad configuration ([tool.shaderlab], a rubric, ...)."""


class SpecError(ShaderlabError):
    """A YAML spec that is wrong: always carries the spec's path and, where known, the line."""


class ToolError(ShaderlabError):
    """An external tool (glslangValidator) is missing or failed in a way that is not a finding."""


class GLUnavailableError(ShaderlabError):
    """No OpenGL context could be created; the hint says what to install."""


def closest_match(word: str, choices: Iterable[str]) -> str | None:
    """The choice ``word`` was most likely meant to be, or None: among the choices difflib finds
    close (ratio cutoff 0.6), the fewest edits, where a look-alike (``O`` for ``0``, ``l`` for
    ``1``) or a change of case counts half; then difflib's ratio, then the choices' order."""
    import difflib  # only on the way to an error message

    choices = list(choices)
    close = difflib.get_close_matches(word, choices, n=len(choices) or 1)
    if not close:
        return None
    ratio = {c: difflib.SequenceMatcher(None, word, c).ratio() for c in close}
    return min(close, key=lambda c: (_edits(word, c), -ratio[c], choices.index(c)))


_LOOK_ALIKE = str.maketrans("oOlLiIsSzZ", "0011115522")


def _edits(word: str, choice: str) -> float:
    """Levenshtein distance; a substitution between look-alike or case-changed letters costs 0.5."""
    def cost(a: str, b: str) -> float:
        if a == b:
            return 0.0
        return 0.5 if a.lower() == b.lower() or a.translate(_LOOK_ALIKE) == b.translate(_LOOK_ALIKE) else 1.0

    previous = [float(j) for j in range(len(choice) + 1)]
    for i, a in enumerate(word, 1):
        current = [float(i)]
        for j, b in enumerate(choice, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost(a, b)))
        previous = current
    return previous[-1]


def close_match_hint(word: str, choices: Iterable[str], *, listing: str = "expected one of: ",
                     always_list: bool = False) -> str:
    """The hint for an unknown name: ``did you mean 'x'?`` when one choice is close, else the
    choices (``always_list``: both)."""
    choices = list(choices)
    close = closest_match(word, choices)
    guess = f"did you mean '{close}'?" if close else ""
    if close and not always_list:
        return guess
    return f"{guess} {listing}{', '.join(choices)}".lstrip()
