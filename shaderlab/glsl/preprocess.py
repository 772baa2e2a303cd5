"""What the GLSL preprocessor leaves of a source, as far as declarations need it.

Object-like ``#define``s (``#define LIGHTS 4``, ``#define N (LIGHTS + 1)``) and ``#undef``, and
the conditionals ``#if``/``#ifdef``/``#ifndef``/``#elif``/``#else``/``#endif`` over them, with the
macros glslang predefines (``__VERSION__``, ``GL_ES``, ``GL_core_profile``,
``GL_compatibility_profile``). A conditional is decided as glslang decides it: a name no
``#define`` gave reads as 0. Function-like macros are not expanded; a condition that needs one
(or is not an integer expression at all) counts as true, so its declarations stay visible.

``active_text`` blanks the lines of the branches not taken (keeping every newline, so lines and
columns stay those of the file); ``evaluate`` is the integer arithmetic of array sizes and
``#if`` lines. No module parses GLSL declarations but shaderlab.glsl.scan, which uses both.
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from typing import NamedTuple

_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*(\w+)(.*)$")
# A line that could change what is read (in a comment too: then the slow path blanks comments first).
_ACTING = re.compile(r"^[ \t]*#[ \t]*(?:if|ifdef|ifndef|elif|else|endif|define|undef)\b", re.MULTILINE)
_DEFINE = re.compile(r"^[ \t]*([A-Za-z_]\w*)(\(?)(.*)$", re.DOTALL)
_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?", re.MULTILINE)
_EXPRESSION_TOKEN = re.compile(
    r"\s*(?:(?P<number>0[xX][0-9a-fA-F]+|\d+)[uU]?|(?P<name>[A-Za-z_]\w*)"
    r"|(?P<op>\|\||&&|==|!=|<=|>=|<<|>>|[-+*/%()<>!~&|^?:]))")
_COMMENT = re.compile(r"//[^\r\n\\]*(?:\\(?:\r\n|\n|\r)?[^\r\n\\]*)*|/\*.*?(?:\*/|\Z)", re.DOTALL)


class Preprocessed(NamedTuple):
    text: str  # the source with the lines of untaken branches (and every directive) blanked
    macros: dict[str, str]  # object-like macros defined when the text ends, name -> replacement


def predefined(text: str) -> dict[str, str]:
    """The macros glslang defines before the first line, from the ``#version`` line."""
    match = _VERSION.search(text)
    number = int(match.group(1)) if match else 110
    profile = (match.group(2) or "") if match else ""
    macros = {"__VERSION__": str(number)}
    if profile == "es" or number == 100:
        macros["GL_ES"] = "1"
    elif profile == "compatibility":
        macros["GL_compatibility_profile"] = "1"
    elif number >= 150:
        macros["GL_core_profile"] = "1"
    return macros


def active_text(text: str) -> Preprocessed:
    """``text`` with untaken branches and directives blanked, and the macros in force at its end."""
    macros = predefined(text)
    if _ACTING.search(text) is None:  # most shaders: nothing to decide, the text is as it is
        return Preprocessed(text, macros)
    text = _COMMENT.sub(_blank, text)  # a directive inside a comment is none
    # One frame per open conditional: (this branch is taken, some branch of it was taken,
    # the enclosing text is live).
    frames: list[tuple[bool, bool, bool]] = []
    live = True
    lines = _logical_lines(text)
    out: list[str] = []
    for line, newlines in lines:
        directive = _DIRECTIVE.match(line)
        if directive is None:
            out.append((line if live else "") + newlines)
            continue
        out.append(newlines)
        word, rest = directive.group(1), directive.group(2).strip()
        if word in ("if", "ifdef", "ifndef"):
            taken = live and _condition(word, rest, macros)
            frames.append((taken, taken, live))
            live = taken
        elif word == "elif" and frames:
            _, any_taken, outer = frames[-1]
            taken = outer and not any_taken and _condition("if", rest, macros)
            frames[-1] = (taken, any_taken or taken, outer)
            live = taken
        elif word == "else" and frames:
            _, any_taken, outer = frames[-1]
            frames[-1] = (outer and not any_taken, True, outer)
            live = outer and not any_taken
        elif word == "endif" and frames:
            live = frames.pop()[2]
        elif live and word == "define":
            _define(rest, macros)
        elif live and word == "undef":
            macros.pop(rest.split()[0] if rest.split() else "", None)
    return Preprocessed("".join(out), macros)


def _blank(comment: re.Match[str]) -> str:
    """A comment as spaces, its line breaks kept: every later line and column stays where it was."""
    return re.sub(r"[^\r\n]", " ", comment.group())


def _logical_lines(text: str) -> list[tuple[str, str]]:
    """(line, the newlines after it): a backslash-newline continues a line, as in a directive."""
    result: list[tuple[str, str]] = []
    pending, newlines = "", ""
    for raw in text.splitlines(keepends=True):
        body = raw.rstrip("\r\n")
        ending = raw[len(body):]
        if body.rstrip(" \t").endswith("\\") and _DIRECTIVE.match(pending + body):
            pending += body.rstrip(" \t")[:-1] + " "
            newlines += ending
            continue
        result.append((pending + body, newlines + ending))
        pending, newlines = "", ""
    if pending:
        result.append((pending, newlines))
    return result


def _define(rest: str, macros: dict[str, str]) -> None:
    match = _DEFINE.match(rest)
    if match is None:
        return
    name, paren, body = match.groups()
    if paren:  # function-like: not expanded; "defined(F)" still holds
        macros[name] = "\0"
        return
    macros[name] = body.strip()


def _condition(word: str, rest: str, macros: Mapping[str, str]) -> bool:
    if word != "if":
        name = rest.split()[0] if rest.split() else ""
        return (name in macros) == (word == "ifdef")
    value = evaluate(rest, macros, defined=True)
    return True if value is None else value != 0


def evaluate(expression: str, names: Mapping[str, str], *, defined: bool = False) -> int | None:
    """The integer value of ``expression`` with ``names`` (macros or ``const int``s) replaced, or
    None when it is not one. ``defined``: an ``#if`` line, where ``defined(X)`` asks for a macro
    and any other unknown name reads as 0."""
    tokens = _expression_tokens(expression)
    if tokens is None:
        return None
    expanded = _expand(tokens, names, defined, depth=0)
    if expanded is None:
        return None
    parser = _Parser(expanded)
    try:
        value = parser.expression(0)
    except (ValueError, ZeroDivisionError, IndexError):
        return None
    return value if parser.at == len(expanded) else None


def _expression_tokens(text: str) -> list[str] | None:
    tokens: list[str] = []
    index = 0
    text = text.strip()
    while index < len(text):
        match = _EXPRESSION_TOKEN.match(text, index)
        if match is None or match.end() == index:
            return None
        tokens.append(match.group("number") or match.group("name") or match.group("op"))
        index = match.end()
        while index < len(text) and text[index].isspace():
            index += 1
    return tokens


_MAX_EXPANSION_DEPTH = 32
_MAX_EXPRESSION_TOKENS = 4096  # an expression longer than this once expanded is no array size


def _expand(tokens: list[str], names: Mapping[str, str], defined: bool, depth: int) -> list[str] | None:
    if depth > _MAX_EXPANSION_DEPTH or len(tokens) > _MAX_EXPRESSION_TOKENS:
        return None
    result: list[str] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        if defined and token == "defined":
            wrapped = index + 1 < len(tokens) and tokens[index + 1] == "("
            name_at = index + 2 if wrapped else index + 1
            if name_at >= len(tokens):
                return None
            result.append("1" if tokens[name_at] in names else "0")
            index = name_at + (2 if wrapped else 1)
            continue
        if token[0].isalpha() or token[0] == "_":
            if token not in names:
                if not defined:
                    return None
                result.append("0")
            elif names[token] == "\0":
                return None  # a function-like macro
            else:
                inner = _expression_tokens(names[token])
                if inner is None:
                    return None
                expanded = _expand(inner, {k: v for k, v in names.items() if k != token}, defined, depth + 1)
                if expanded is None:
                    return None
                result.extend(["(", *expanded, ")"] if expanded else [])
                if len(result) > _MAX_EXPRESSION_TOKENS:
                    return None
        else:
            result.append(token)
        index += 1
    return result


_MAX_SHIFT = 64  # glslang's integers are 32 bits; a larger shift is no size, and 1 << 10**9 no number to build
_BINARY: dict[str, int] = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7, ">=": 7,
    "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}


class _Parser:
    """Precedence climbing over C's integer operators (``?:`` included)."""

    def __init__(self, tokens: list[str]) -> None:
        self.tokens = tokens
        self.at = 0

    def expression(self, floor: int) -> int:
        left = self.unary()
        while self.at < len(self.tokens):
            op = self.tokens[self.at]
            if op == "?" and floor == 0:
                self.at += 1
                then = self.expression(0)
                if self.tokens[self.at] != ":":
                    raise ValueError("expected ':'")
                self.at += 1
                otherwise = self.expression(0)
                left = then if left else otherwise
                continue
            precedence = _BINARY.get(op)
            if precedence is None or precedence <= floor:
                return left
            self.at += 1
            left = _apply(op, left, self.expression(precedence))
        return left

    def unary(self) -> int:
        token = self.tokens[self.at]
        self.at += 1
        if token == "(":
            value = self.expression(0)
            if self.tokens[self.at] != ")":
                raise ValueError("expected ')'")
            self.at += 1
            return value
        if token in ("-", "+", "!", "~"):
            value = self.unary()
            return {"-": -value, "+": value, "!": int(not value), "~": ~value}[token]
        if token[0].isdigit():
            return int(token, 0) if not token.startswith("0") or token in ("0",) or token[1] in "xX" \
                else int(token, 8)
        raise ValueError(f"unexpected {token!r}")


def _apply(op: str, a: int, b: int) -> int:
    if op in ("<<", ">>") and not 0 <= b < _MAX_SHIFT:
        raise ValueError("shift out of range")
    if op in ("/", "%"):
        quotient = abs(a) // abs(b) * (1 if (a >= 0) == (b >= 0) else -1)  # C truncates
        return quotient if op == "/" else a - b * quotient
    return {
        "||": lambda: int(bool(a or b)), "&&": lambda: int(bool(a and b)), "|": lambda: a | b,
        "^": lambda: a ^ b, "&": lambda: a & b, "==": lambda: int(a == b), "!=": lambda: int(a != b),
        "<": lambda: int(a < b), ">": lambda: int(a > b), "<=": lambda: int(a <= b),
        ">=": lambda: int(a >= b), "<<": lambda: a << b, ">>": lambda: a >> b,
        "+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
    }[op]()
