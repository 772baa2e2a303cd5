"""The "did you mean" hint picks the choice a typo most likely meant."""
from __future__ import annotations

import pytest

from shaderlab.errors import close_match_hint, closest_match


@pytest.mark.parametrize(("word", "choices", "meant"), [
    # difflib rates both 0.8; one look-alike letter (O for 0) is closer than two changed digits.
    ("SL1O1", ["SL101", "SL511", "SL611"], "SL101"),
    ("SL1O1", ["SL611", "SL511", "SL101"], "SL101"),
    ("sl101", ["SL611", "SL101"], "SL101"),
    ("fragmnet", ["vertex", "fragment"], "fragment"),
    # equally close: the first of the choices
    ("SL10", ["SL101", "SL102"], "SL101"),
    ("xyz", ["vertex", "fragment"], None),
    ("x", [], None),
])
def test_closest_match(word: str, choices: list[str], meant: str | None) -> None:
    assert closest_match(word, choices) == meant


def test_hint_lists_the_choices_when_none_is_close() -> None:
    assert close_match_hint("xyz", ["a1", "b2"]) == "expected one of: a1, b2"
    assert close_match_hint("SL1O1", ["SL611", "SL101"]) == "did you mean 'SL101'?"
