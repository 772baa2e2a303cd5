"""Fixes: the edits that resolve a finding, shared by ``shaderlab lint --fix`` and the language server.

A Fix is a finding plus its edits, each a span (1-based lines and columns, the end exclusive)
and the text that replaces it; the spans come from the tokens (shaderlab.glsl.scan.tokenize).

=======  ====================================================================================
SL201    inserts ``#version`` + the configuration's target-version at the top (no target: none)
SL401    wraps the interpolant in ``normalize()``, where it is an argument of the dot() or
         reflect() on the finding's line (not when it reaches them through a variable)
SL402    wraps pow()'s base in ``max(..., 0.0)`` (the dot itself when the base is the dot)
SL403    wraps the dot in ``max(..., 0.0)`` when the one unclamped dot() is on the finding's line
SL302    (unused input), SL303 (unwritten output): none; deleting a declaration changes the
         interface another stage or the application binds to
=======  ====================================================================================

A fix is applied only when it is verified: the file is linted again with the fix, and the
other rules' findings on the lines the fix did not touch must not change (SL201's ``#version``
may make ``gl_FragColor`` a removed built-in, for instance: then it is not applied).
"""
from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import NamedTuple

from shaderlab.diagnostics import Diagnostic
from shaderlab.glsl.scan import Token, tokenize

# How many rounds --fix makes at most: a fix can uncover the next finding of its rule (SL401
# reports an input at its first unnormalized use only), which the next round fixes.
MAX_PASSES = 10
_QUOTED_NAME = re.compile(r"^'([A-Za-z_][A-Za-z_0-9]*)'")
_DOT_AT_LINE = re.compile(r"dot product at line (\d+)")
_INTERPOLANT_USERS = ("dot", "reflect")
_CLAMPS = ("max", "clamp", "abs")


class Edit(NamedTuple):
    """Replace ``line:column`` up to (not including) ``end_line:end_column`` with ``text``."""

    line: int
    column: int
    end_line: int
    end_column: int
    text: str


class Fix(NamedTuple):
    diagnostic: Diagnostic
    title: str  # "wrap 'varyingNormal' in normalize()"
    edits: tuple[Edit, ...]


Lint = Callable[[str], list[Diagnostic]]  # one file's findings, were it to hold this text


def fix_for(diagnostic: Diagnostic, text: str, target_version: str | None = None,
            tokens: Sequence[Token] | None = None) -> Fix | None:
    """The fix of one finding in ``text``, None when its rule has none or the span is unclear.
    Not verified: see verified_fixes."""
    maker = _MAKERS.get(diagnostic.code)
    if maker is None or diagnostic.line is None:
        return None
    if diagnostic.code == "SL201":
        return _missing_version(diagnostic, target_version)
    edits = maker(diagnostic, list(tokens) if tokens is not None else tokenize(text))
    return Fix(diagnostic, *edits) if edits is not None else None


def fixes_for(diagnostics: Iterable[Diagnostic], text: str,
              target_version: str | None = None) -> list[Fix]:
    tokens = tokenize(text)
    found = (fix_for(d, text, target_version, tokens) for d in diagnostics)
    return [fix for fix in found if fix is not None]


def apply_edits(text: str, edits: Iterable[Edit]) -> str:
    """``text`` with the edits made; they must not overlap."""
    lines = text.splitlines(keepends=True) or [""]
    starts = [0]
    for line in lines:
        starts.append(starts[-1] + len(line))

    def offset(line: int, column: int) -> int:
        return starts[min(line, len(lines)) - 1] + column - 1

    for edit in sorted(edits, key=lambda e: (e.line, e.column), reverse=True):
        start, end = offset(edit.line, edit.column), offset(edit.end_line, edit.end_column)
        text = text[:start] + edit.text + text[end:]
    return text


def verified_fixes(text: str, diagnostics: Sequence[Diagnostic], lint: Lint,
                   target_version: str | None = None) -> list[Fix]:
    """Each fix of ``diagnostics`` that passes verification on its own (one lint per fix)."""
    return [fix for fix in fixes_for(diagnostics, text, target_version)
            if _verify(text, diagnostics, [fix], lint) is not None]


class Fixed(NamedTuple):
    text: str
    applied: list[Fix]
    diagnostics: list[Diagnostic]  # what is left, as linted after the last fix


def fix_text(text: str, lint: Lint, target_version: str | None = None,
             diagnostics: Sequence[Diagnostic] | None = None) -> Fixed:
    """``text`` with every verified fix applied, round after round until none is left."""
    found = list(lint(text) if diagnostics is None else diagnostics)
    applied: list[Fix] = []
    for _ in range(MAX_PASSES):
        candidates = _non_overlapping(fixes_for(found, text, target_version))
        step = _verify(text, found, candidates, lint) if candidates else None
        if step is None:  # together they change another finding: one at a time, first that passes
            step = next((s for fix in candidates if (s := _verify(text, found, [fix], lint))), None)
        if step is None:
            break
        text, found, done = step
        applied.extend(done)
    return Fixed(text, applied, found)


def _verify(text: str, before: Sequence[Diagnostic], fixes: Sequence[Fix],
            lint: Lint) -> tuple[str, list[Diagnostic], list[Fix]] | None:
    """(the fixed text, its findings, ``fixes``) when the findings elsewhere stay as they were."""
    edits = [e for fix in fixes for e in fix.edits]
    fixed = apply_edits(text, edits)
    after = lint(fixed)
    codes = {fix.diagnostic.code for fix in fixes}
    shift, touched_before, touched_after = _line_map(edits)

    def elsewhere(found: Iterable[Diagnostic], touched: set[int], moved: Callable[[int], int],
                  ) -> list[tuple[str, int | None, int | None]]:
        return sorted(((d.code, moved(d.line) if d.line is not None else None, d.column)
                       for d in found if d.code not in codes and d.line not in touched),
                      key=repr)

    if elsewhere(before, touched_before, shift) != elsewhere(after, touched_after, lambda n: n):
        return None
    return fixed, after, list(fixes)


def _line_map(edits: Sequence[Edit]) -> tuple[Callable[[int], int], set[int], set[int]]:
    """(old line -> new line for untouched lines, lines the edits touch before, and after)."""
    ordered = sorted(edits, key=lambda e: (e.line, e.column))
    touched_before: set[int] = set()
    touched_after: set[int] = set()
    moves: list[tuple[int, int]] = []  # (last old line of an edit, lines it adds)
    added = 0
    for edit in ordered:
        grows = edit.text.count("\n") - (edit.end_line - edit.line)
        touched_before.update(range(edit.line, edit.end_line + 1))
        start = edit.line + added
        touched_after.update(range(start, start + edit.text.count("\n") + 1))
        moves.append((edit.end_line, grows))
        added += grows

    def shift(line: int) -> int:
        return line + sum(grows for end, grows in moves if end < line)

    return shift, touched_before, touched_after


def _non_overlapping(fixes: Sequence[Fix]) -> list[Fix]:
    taken: list[Edit] = []
    kept: list[Fix] = []
    for fix in fixes:
        if any(_overlap(a, b) for a in fix.edits for b in taken):
            continue
        kept.append(fix)
        taken.extend(fix.edits)
    return kept


def _overlap(a: Edit, b: Edit) -> bool:
    return (a.line, a.column) <= (b.end_line, b.end_column) and \
        (b.line, b.column) <= (a.end_line, a.end_column)


# --- the rules' fixes, from the tokens -----------------------------------------------------

def _missing_version(diagnostic: Diagnostic, target_version: str | None) -> Fix | None:
    if not target_version:
        return None
    return Fix(diagnostic, f"insert '#version {target_version}'",
               (Edit(1, 1, 1, 1, f"#version {target_version}\n"),))


def _unnormalized(diagnostic: Diagnostic, tokens: list[Token]) -> tuple[str, tuple[Edit, ...]] | None:
    name = _QUOTED_NAME.match(diagnostic.message)
    if name is None:
        return None
    uses = [i for i, t in enumerate(tokens) if t.line == diagnostic.line and t.text == name.group(1)
            and t.kind == "ident" and not (i and tokens[i - 1].text == ".")
            and _inside_call(tokens, i, _INTERPOLANT_USERS)]
    if diagnostic.column is not None:
        uses = [i for i in uses if tokens[i].column == diagnostic.column]
    if len(uses) != 1:
        return None
    token = tokens[uses[0]]
    return (f"wrap '{token.text}' in normalize()",
            _wrap(token, token, "normalize(", ")"))


def _pow_base(diagnostic: Diagnostic, tokens: list[Token]) -> tuple[str, tuple[Edit, ...]] | None:
    calls = [i for i, t in enumerate(tokens) if t.line == diagnostic.line and t.text == "pow"
             and i + 1 < len(tokens) and tokens[i + 1].text == "("
             and (diagnostic.column is None or t.column == diagnostic.column)]
    if len(calls) != 1:
        return None
    base = _first_argument(tokens, calls[0] + 1)
    if base is None:
        return None
    first, last = base
    return ("clamp pow()'s base: max(..., 0.0)", _wrap(tokens[first], tokens[last], "max(", ", 0.0)"))


def _unclamped_dot(diagnostic: Diagnostic, tokens: list[Token]) -> tuple[str, tuple[Edit, ...]] | None:
    at = _DOT_AT_LINE.search(diagnostic.message)
    if at is None or int(at.group(1)) != diagnostic.line:
        return None  # the dot is on another line, in a variable other code may read too
    dots = [i for i, t in enumerate(tokens) if t.line == diagnostic.line and t.text == "dot"
            and i + 1 < len(tokens) and tokens[i + 1].text == "("
            and _enclosing_call(tokens, i) not in _CLAMPS]
    if len(dots) != 1:
        return None
    close = _closing(tokens, dots[0] + 1)
    if close is None:
        return None
    return ("clamp the dot product: max(dot(...), 0.0)",
            _wrap(tokens[dots[0]], tokens[close], "max(", ", 0.0)"))


_MAKERS: dict[str, Callable[[Diagnostic, list[Token]], tuple[str, tuple[Edit, ...]] | None]] = {
    "SL201": lambda d, t: None,  # needs the configuration: fix_for makes it
    "SL401": _unnormalized,
    "SL402": _pow_base,
    "SL403": _unclamped_dot,
}
FIXABLE = tuple(_MAKERS)


def _wrap(first: Token, last: Token, before: str, after: str) -> tuple[Edit, ...]:
    end = last.column + len(last.text)
    return (Edit(first.line, first.column, first.line, first.column, before),
            Edit(last.line, end, last.line, end, after))


def _closing(tokens: Sequence[Token], open_index: int) -> int | None:
    depth = 0
    for index in range(open_index, len(tokens)):
        text = tokens[index].text
        if text in "([":
            depth += 1
        elif text in ")]":
            depth -= 1
            if depth == 0:
                return index
    return None


def _first_argument(tokens: Sequence[Token], open_index: int) -> tuple[int, int] | None:
    """(first, last) token of the call's first argument, its ``(`` at ``open_index``."""
    depth = 0
    for index in range(open_index + 1, len(tokens)):
        text = tokens[index].text
        if text in "([":
            depth += 1
        elif text in ")]" or (text == "," and depth == 0):
            if depth == 0:
                return (open_index + 1, index - 1) if index > open_index + 1 else None
            depth -= 1
    return None


def _openers(tokens: Sequence[Token], index: int) -> Iterator[str | None]:
    """The brackets around ``tokens[index]`` within its statement, innermost first: the name of
    the function each ``(`` calls, None for a ``[`` or a parenthesis of grouping."""
    depth = 0
    for back in range(index - 1, -1, -1):
        text = tokens[back].text
        if text in ")]":
            depth += 1
        elif text in "([":
            if depth > 0:
                depth -= 1
                continue
            before = tokens[back - 1] if back and text == "(" else None
            yield before.text if before is not None and before.kind == "ident" else None
        elif text in ";{}" and depth == 0:
            return


def _enclosing_call(tokens: Sequence[Token], index: int) -> str | None:
    """The function whose argument list holds ``tokens[index]`` most closely."""
    return next(_openers(tokens, index), None)


def _inside_call(tokens: Sequence[Token], index: int, names: Sequence[str]) -> bool:
    """Whether ``tokens[index]`` is (within) an argument of a call to one of ``names``, through
    arithmetic and parentheses but not through another call (``dot(vec3(n), l)`` is not)."""
    called = next((name for name in _openers(tokens, index) if name is not None), None)
    return called is not None and called in names
    return False
