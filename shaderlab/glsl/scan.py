"""The one parser of a GLSL file's global declarations: lint, reflection and the checker all read
them here (shaderlab.glsl.declarations names them as GL does for the checker).

A small tokenizer (identifiers, numbers, punctuation; comments and preprocessor lines skipped, so
``#version`` and a commented-out ``in vec3 x;`` are not declarations), then a parser of the
statements at brace depth 0. scan first preprocesses as glslang would (shaderlab.glsl.preprocess:
the branches of ``#if`` not taken are not read, object-like macros are expanded), so it reads the
text the compiler reads, at the file's own lines and columns. Function bodies are skipped; struct
definitions are kept by name with their members; a global ``const int`` keeps its value (array
sizes use it); an interface block (``out Block { vec3 n; } name;``) becomes one Declaration with
its members. Between stages blocks are matched by block name, as GLSL does; loose variables by
location when both sides declare one, else by name.

Known limits: function-like macros and token pasting (``##``) are not expanded; a declaration
made by one reads with the macro's name as written.
"""
from __future__ import annotations

import re
from collections.abc import Iterator, Mapping, Sequence
from typing import NamedTuple

from shaderlab.glsl.stages import Stage

# One alternative per token kind; whitespace and newlines are matched so positions stay exact.
_TOKEN = re.compile(
    r"(?P<newline>\r\n|\n|\r)"
    r"|(?P<space>[ \t\f\v]+)"
    # A backslash-newline continues a line comment (the loop unrolled: runs without a backslash).
    r"|(?P<line_comment>//[^\r\n\\]*(?:\\(?:\r\n|\n|\r)?[^\r\n\\]*)*)"
    r"|(?P<block_comment>/\*.*?(?:\*/|\Z))"
    r"|(?P<ident>[A-Za-z_][A-Za-z_0-9]*)"
    r"|(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[A-Za-z]*)"
    r"|(?P<punct>.)",
    re.DOTALL,
)

STORAGE = {"in", "out", "uniform", "varying", "attribute", "buffer", "inout", "const", "shared"}
INTERPOLATION = {"flat", "smooth", "noperspective"}
OTHER_QUALIFIERS = {
    "centroid", "sample", "patch", "invariant", "precise", "highp", "mediump", "lowp",
    "coherent", "volatile", "restrict", "readonly", "writeonly",
}
INTERFACE_STORAGE = {"in", "out", "uniform", "varying", "attribute"}


class Token(NamedTuple):
    kind: str  # "ident", "number", "punct"
    text: str
    line: int  # 1-based
    column: int  # 1-based


def tokenize(text: str) -> list[Token]:
    tokens: list[Token] = []
    line, line_start, at_line_start = 1, 0, True
    in_directive = False
    for match in _TOKEN.finditer(text):
        kind = match.lastgroup or "punct"
        value = match.group()
        if kind == "newline":
            # A backslash-newline continues a preprocessor line.
            continued = in_directive and tokens_end_with_backslash(text, match.start())
            in_directive = in_directive and continued
            line, line_start, at_line_start = line + 1, match.end(), True
            continue
        if kind in ("block_comment", "line_comment") and "\n" in value:
            newlines = value.count("\n")
            if newlines:
                line += newlines
                line_start = match.start() + value.rindex("\n") + 1
            continue
        if kind in ("space", "line_comment", "block_comment"):
            continue
        if at_line_start and value == "#":
            in_directive = True
        at_line_start = False
        if not in_directive:
            tokens.append(Token(kind, value, line, match.start() - line_start + 1))
    return tokens


def tokens_end_with_backslash(text: str, newline_at: int) -> bool:
    return text[:newline_at].rstrip(" \t").endswith("\\")


class Declaration(NamedTuple):
    """A global ``in``/``out``/``uniform`` variable, or an interface block with its members."""

    storage: str  # as written: "in", "out", "uniform", "varying", "attribute"
    type_name: str  # "vec3", a struct name, or the block name for a block
    name: str  # the variable, or the block's instance name ("" when it has none)
    line: int
    column: int
    array_size: str | None = None  # "3", "N", "" for unsized, "][2" for [][2]; None when not an array
    location: int | None = None
    interpolation: str | None = None
    qualifiers: tuple[str, ...] = ()
    members: tuple[Declaration, ...] | None = None  # set for interface blocks

    @property
    def is_block(self) -> bool:
        return self.members is not None

    def direction(self, stage: Stage) -> str:
        """"in", "out" or "uniform", with the old ``varying``/``attribute`` spellings resolved."""
        if self.storage == "varying":
            return "out" if stage is Stage.VERTEX else "in"
        if self.storage == "attribute":
            return "in"
        return self.storage

    def type_text(self) -> str:
        return self.type_name + (f"[{self.array_size}]" if self.array_size is not None else "")


class Member(NamedTuple):
    """A member of a struct: its type as written, its name, its array size as written."""

    type_name: str
    name: str
    array_size: str | None = None


class Scan(NamedTuple):
    """What the scanner reads of one file's globals (shaderlab.glsl.declarations flattens it)."""

    declarations: list[Declaration]  # in/out/uniform variables and interface blocks, in order
    structs: dict[str, tuple[Member, ...]]  # struct name -> its members
    constants: dict[str, str]  # a global ``const int`` (or uint) -> its value, when a whole number
    defaults: list[tuple[str, tuple[str, ...]]]  # qualifiers alone: ``layout(triangles) in;``


def scan(text: str) -> Scan:
    """The globals of ``text`` after preprocessing (shaderlab.glsl.preprocess): the branches of
    ``#if`` not taken are not read, and an object-like macro reads as what it stands for
    (``layout(location = COLOR)`` with ``#define COLOR 3``, ``uniform Light lights[LIGHTS]``)."""
    # Imported here: lint's rule families import this module at start-up for its types alone.
    from shaderlab.glsl.preprocess import active_text

    active = active_text(text)
    tokens = tokenize(active.text)
    macros = {name: body for name, body in active.macros.items() if body != "\0" and name in active.text}
    if macros:
        tokens = _expand_macros(tokens, macros)
    found = Scan([], {}, {}, [])
    for statement, body in _statements(tokens):
        declared = _parse_statement(statement, body, found.structs)
        if declared is not None:
            found.declarations.extend(declared)
        elif body is not None and statement and statement[0].text == "struct" and len(statement) > 1:
            found.structs[statement[1].text] = _struct_members(body)
        elif body is None and statement:
            qualifiers, index = _parse_qualifiers(statement)
            if index >= len(statement) and qualifiers.storage is not None:
                found.defaults.append((qualifiers.storage, qualifiers.words))
            else:
                _constant(statement, found.constants)
    return found


def scan_declarations(text: str) -> list[Declaration]:
    """The global ``in``/``out``/``uniform`` declarations of ``text`` (see scan)."""
    return scan(text).declarations


_MAX_MACRO_DEPTH = 16
# Tokens macros may add to one file: a "macro bomb" (each macro ten of the one before) would
# otherwise take the scanner's memory; beyond it a macro stays as written.
MAX_EXPANDED_TOKENS = 1 << 16


def _expand_macros(tokens: Sequence[Token], macros: Mapping[str, str]) -> list[Token]:
    """Each macro token replaced by the tokens of its body, at the macro's position."""
    bodies = {name: tokenize(body) for name, body in macros.items()}
    return _expanded(tokens, bodies, frozenset(), [MAX_EXPANDED_TOKENS])


def _expanded(tokens: Sequence[Token], bodies: Mapping[str, list[Token]], outer: frozenset[str],
              budget: list[int]) -> list[Token]:
    """``outer``: the macros being expanded, which stay as written inside themselves (as in C)."""
    result: list[Token] = []
    for token in tokens:
        body = bodies.get(token.text) if token.kind == "ident" and token.text not in outer else None
        if body is None or len(outer) >= _MAX_MACRO_DEPTH or budget[0] <= 0:
            result.append(token)
            continue
        budget[0] -= len(body)
        inner = [t._replace(line=token.line, column=token.column) for t in body]
        result.extend(_expanded(inner, bodies, outer | {token.text}, budget))
    return result


def _members(body: Sequence[Token]) -> Iterator[tuple[_Qualifiers, Token, Token, str | None]]:
    """Each member of a struct's or a block's body: its qualifiers, type, name and array size
    (the declarator's own, else the type's: ``vec3[2] a`` and ``vec3 a[2]`` alike)."""
    for statement, _body in _statements(body):
        qualifiers, start = _parse_qualifiers(statement)
        if start >= len(statement) or statement[start].kind != "ident":
            continue
        type_array, after = _array_suffix(statement, start + 1)
        for name, array in _declarators(statement, after):
            yield qualifiers, statement[start], name, array if array is not None else type_array


def _struct_members(body: Sequence[Token]) -> tuple[Member, ...]:
    return tuple(Member(type_token.text, name.text, array) for _, type_token, name, array in _members(body))


def _constant(statement: Sequence[Token], constants: dict[str, str]) -> None:
    """``const int N = 4;`` (or an expression of earlier constants): N's value."""
    from shaderlab.glsl.preprocess import evaluate  # see scan
    texts = [t.text for t in statement]
    equals = texts.index("=") if "=" in texts else 0
    if equals < 3 or "const" not in texts[:equals] or texts[equals - 2] not in ("int", "uint") \
            or statement[equals - 1].kind != "ident":
        return
    value = evaluate(" ".join(texts[equals + 1:]), constants)
    if value is not None:
        constants[texts[equals - 1]] = str(value)


def _statements(tokens: Sequence[Token]) -> Iterator[tuple[list[Token], list[Token] | None]]:
    """Top-level statements; a ``{...}`` directly in one is returned as its body.

    A function definition ends at its closing brace; a struct or block ends at the ``;``.
    """
    current: list[Token] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        if token.text == "{":
            end = _matching_brace(tokens, index)
            body = list(tokens[index + 1:end])
            is_function = bool(current) and current[-1].text == ")"
            if is_function:
                current = []
                index = end + 1
                continue
            rest_end = _next_semicolon(tokens, end + 1)
            yield current + list(tokens[end + 1:rest_end]), body
            current, index = [], rest_end + 1
            continue
        if token.text == ";":
            yield current, None
            current = []
        else:
            current.append(token)
        index += 1


def _matching_brace(tokens: Sequence[Token], start: int) -> int:
    depth = 0
    for index in range(start, len(tokens)):
        if tokens[index].text == "{":
            depth += 1
        elif tokens[index].text == "}":
            depth -= 1
            if depth == 0:
                return index
    return len(tokens)


def _next_semicolon(tokens: Sequence[Token], start: int) -> int:
    for index in range(start, len(tokens)):
        if tokens[index].text == ";":
            return index
    return len(tokens)


class _Qualifiers:
    def __init__(self) -> None:
        self.storage: str | None = None
        self.location: int | None = None
        self.interpolation: str | None = None
        self.words: tuple[str, ...] = ()


def _parse_qualifiers(statement: Sequence[Token]) -> tuple[_Qualifiers, int]:
    found = _Qualifiers()
    words: list[str] = []
    index = 0
    while index < len(statement):
        text = statement[index].text
        if text == "layout" and index + 1 < len(statement) and statement[index + 1].text == "(":
            close = next((i for i in range(index, len(statement)) if statement[i].text == ")"),
                         len(statement) - 1)
            found.location = _layout_location(statement[index + 2:close])
            words.append("layout(" + " ".join(t.text for t in statement[index + 2:close]) + ")")
            index = close + 1
            continue
        if text in STORAGE:
            found.storage = found.storage or text
        elif text in INTERPOLATION:
            found.interpolation = text
        elif text not in OTHER_QUALIFIERS:
            break
        words.append(text)
        index += 1
    found.words = tuple(words)
    return found, index


def _layout_location(tokens: Sequence[Token]) -> int | None:
    texts = [t.text for t in tokens]
    for index, text in enumerate(texts[:-2]):
        if text == "location" and texts[index + 1] == "=" and texts[index + 2].isdigit():
            return int(texts[index + 2])
    return None


def _parse_statement(statement: list[Token], body: list[Token] | None,
                     structs: dict[str, tuple[Member, ...]]) -> list[Declaration] | None:
    qualifiers, index = _parse_qualifiers(statement)
    if qualifiers.storage not in INTERFACE_STORAGE or index >= len(statement):
        return None
    type_name = statement[index].text
    if body is not None and type_name == "struct":
        # uniform struct S { ... } s;  (or an anonymous struct): a variable of a struct type.
        named = index + 2 < len(statement) and statement[index + 1].kind == statement[index + 2].kind == "ident"
        type_name = statement[index + 1].text if named else f"struct@{statement[index].line}:{statement[index].column}"
        structs[type_name] = _struct_members(body)
        index += 1 if named else 0
    elif body is not None:
        return [_parse_block(statement, index, body, qualifiers)]
    elif statement[index].kind != "ident":
        return None
    type_array, after = _array_suffix(statement, index + 1)
    return [
        Declaration(qualifiers.storage, type_name, name.text, name.line, name.column,
                    array if array is not None else type_array, qualifiers.location,
                    qualifiers.interpolation, qualifiers.words)
        for name, array in _declarators(statement, after)
    ]


def _parse_block(
    statement: list[Token], index: int, body: list[Token], qualifiers: _Qualifiers
) -> Declaration:
    block = statement[index]
    instance = statement[index + 1] if index + 1 < len(statement) else None
    array, _ = _array_suffix(statement, index + 2)
    members = [Declaration(qualifiers.storage or "", type_token.text, member.text, member.line, member.column,
                           array, member_qualifiers.location,
                           member_qualifiers.interpolation or qualifiers.interpolation, member_qualifiers.words)
               for member_qualifiers, type_token, member, array in _members(body)]
    name = instance.text if instance is not None and instance.kind == "ident" else ""
    return Declaration(qualifiers.storage or "", block.text, name, block.line, block.column, array,
                       qualifiers.location, qualifiers.interpolation, qualifiers.words, tuple(members))


def _array_suffix(statement: Sequence[Token], index: int) -> tuple[str | None, int]:
    """``[3]`` -> "3", ``[]`` -> "", ``[][2]`` -> "][2" (so that type_text gives ``T[][2]``)."""
    sizes: list[str] = []
    while index < len(statement) and statement[index].text == "[":
        close = next((i for i in range(index, len(statement)) if statement[i].text == "]"),
                     len(statement))
        sizes.append("".join(t.text for t in statement[index + 1:close]))
        index = close + 1
    return ("][".join(sizes) if sizes else None), index


def _declarators(statement: Sequence[Token], index: int) -> Iterator[tuple[Token, str | None]]:
    """``a, b[2] = ..., c``: each name with its own array size; initializers skipped."""
    depth = 0
    expecting_name = True
    while index < len(statement):
        token = statement[index]
        if expecting_name and token.kind == "ident" and depth == 0:
            array, index = _array_suffix(statement, index + 1)
            yield token, array
            expecting_name = False
            continue
        if token.text in "([":
            depth += 1
        elif token.text in ")]":
            depth -= 1
        elif token.text == "," and depth == 0:
            expecting_name = True
        index += 1


def token_column(tokens: Sequence[Token], line: int, text: str) -> int | None:
    """The column of ``text`` on ``line`` when it occurs there exactly once, else None."""
    columns = [t.column for t in tokens if t.line == line and t.text == text]
    return columns[0] if len(columns) == 1 else None
