"""glslang's typed AST (``glslangValidator -i``) as a tree of nodes with line numbers.

glslang prints one node a line: ``0:LINE`` (or ``0:?`` followed by one space) and then two
spaces per depth, then the node: ``'name' ( qualifiers type)`` for a symbol, ``op ( type)`` for
an operation, bare labels (``Condition``, ``true case``, ``Loop Body``, ...) before the child they
name, and ``Constant:`` followed by its values one depth deeper. The tree keeps that text as it is
(rules match glslang's fixed operator names, e.g. ``dot-product``), folds every label onto the
child it names, and splits off the functions and the "Linker Objects" list (every global, used
or not: lint rules read it; the checker reads declarations from the source, shaderlab.glsl.declarations).

One glslang process prints the ASTs of many files, each after a line with the file's name
(split_files cuts them apart).
"""
from __future__ import annotations

import re
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

# Labels glslang prints before the child they describe (intermediate.cpp's OutputTreeText users).
LABELS = frozenset({
    "Condition", "true case", "false case", "Loop Condition", "Loop Body",
    "Loop Terminal Expression", "default:",  # not "Function Parameters:": it holds its own
})
_VERSION = re.compile(r"^Shader version: (\d+)", re.MULTILINE)


class Node:
    """One AST node. ``text`` is glslang's: ``'L'`` for a symbol, ``dot-product``, ``Function
    Call: f(vf3;``, ``Condition`` (a label, its child is what it names); ``type`` the words in the
    parentheses (``temp 3-component vector of float``), "" when glslang prints none. ``name``,
    ``op`` and ``argument`` are derived from ``text`` once (rules ask for them on every node).

    Not changed once built; equal to another node with the same line, text, type and
    children. A plain class, not a dataclass: lint's start-up path (shaderlab.diagnostics)."""

    line: int | None
    text: str
    type: str
    children: tuple[Node, ...]
    name: str | None
    op: str
    argument: str

    def __init__(self, line: int | None, text: str, type: str = "",
                 children: tuple[Node, ...] = ()) -> None:
        name, op, argument = _derive(text)
        self.__dict__.update(line=line, text=text, type=type, children=children, name=name, op=op,
                             argument=argument)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Node) and (self.line, self.text, self.type, self.children) == \
            (other.line, other.text, other.type, other.children)

    def __hash__(self) -> int:
        return hash((self.line, self.text, self.type, self.children))

    def __repr__(self) -> str:
        return f"Node({self.line!r}, {self.text!r}, {self.type!r}, {self.children!r})"

    @property
    def storage(self) -> str:
        """``in``, ``out``, ``uniform``, ``temp``, ``global``, ``const``... the qualifier word
        glslang prints first among the storage words, "" when none."""
        for word in self.type.split():
            if word in ("in", "out", "inout", "uniform", "buffer", "temp", "global", "const"):
                return word
        return ""

    @property
    def is_vec3(self) -> bool:
        return self.type.endswith("3-component vector of float")

    def label(self, name: str) -> Node | None:
        """The child a label names: ``node.label("true case")``."""
        for child in self.children:
            if child.text == name:
                return child.children[0] if child.children else None
        return None

    def walk(self) -> Iterator[Node]:
        """This node and all below it, in print order (a stack: nested generators cost per depth)."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def symbols(self) -> Iterator[str]:
        for node in self.walk():
            if node.name is not None:
                yield node.name


class ShaderAST:
    """One file's AST: its functions by mangled name (``"main("``, ``"f(vf3;"`` -> the Function
    Definition node), the Linker Objects (every global: ``'name' ( qualifiers type)``), the
    global initializers outside functions, and ``cache``, where rules keep what they derive."""

    def __init__(self, version: int | None, functions: Mapping[str, Node],
                 linker_objects: tuple[Node, ...], globals_init: tuple[Node, ...] = ()) -> None:
        self.version = version
        self.functions = functions
        self.linker_objects = linker_objects
        self.globals_init = globals_init
        self.cache: dict[object, object] = {}

    def __repr__(self) -> str:
        return f"ShaderAST(version={self.version!r}, functions={sorted(self.functions)!r})"

    @property
    def main(self) -> Node | None:
        return self.functions.get("main(")

    def body(self, function: Node) -> Node | None:
        """A function's statement Sequence (None for an empty body)."""
        return next((c for c in function.children if c.text == "Sequence"), None)


def _derive(text: str) -> tuple[str | None, str, str]:
    """(name, op, argument): ``'L'`` -> ("L", "symbol", ""); ``Function Call: f(vf3;`` ->
    (None, "Function Call", "f(vf3;"); ``gl_Position: direct index for structure`` ->
    (None, "direct index for structure", "gl_Position"); ``dot-product`` -> (None, it, "")."""
    if len(text) >= 2 and text[0] == "'" and text[-1] == "'":
        return text[1:-1], "symbol", ""
    head, colon, tail = text.partition(": ")
    if not colon:
        return None, text, ""
    if head in ("Function Call", "Function Definition"):
        return None, head, tail
    return None, tail, head


# "0:LINE" then two spaces per depth, or "0:?" then one space and the same. The regex only splits
# the prefix off (anything lazier costs more than all the rest of the parse: an AST has tens of
# thousands of lines per lint run); the body is cut with string methods.
_NODE_LINE = re.compile(r"^\d+:(?:(\d+)|\? )( *)(.*)$", re.MULTILINE)
# A label with no children of its own folds onto its next sibling; so does a switch (_folded).
_FOLDING = LABELS | {"switch"}
# An open node: [depth, line, text, type, (name, op, argument), children so far, fold them?]
_Open = list[Any]


def parse_tree(lines: Sequence[str] | str) -> list[Node]:
    """The nodes of one file's AST print, as top-level nodes (glslang's root ``Sequence``).
    Other lines ("Shader version", "Requested ...", glslang's rare broken ones) are skipped.

    A node is built when the next line at its depth or above shows its children are complete,
    so each line makes one Node and nothing is copied twice."""
    text = lines if isinstance(lines, str) else "\n".join(lines)
    roots: list[Node] = []
    stack: list[_Open] = []
    for number, indent, body in _NODE_LINE.findall(text):
        body = body.rstrip()
        if not body:
            continue
        depth = len(indent) >> 1
        while stack and stack[-1][0] >= depth:
            _close(stack, roots)
        line = int(number) if number else None
        if body[0] == "'":  # a symbol: 'name' ( qualifiers type)
            end = body.find("'", 1)
            if end > 0 and body.startswith(" (", end + 1) and body[-1] == ")":
                stack.append([depth, line, body[:end + 1], body[end + 3:-1].strip(),
                              (body[1:end], "symbol", ""), [], False])
                continue
        head, paren, tail = body.partition(" (")  # an operation: text ( type), or a bare label
        node_text, type_text = (head.strip(), tail[:-1].strip()) if paren and tail[-1:] == ")" \
            else (body, "")
        stack.append([depth, line, node_text, type_text, _derive(node_text), [], False])
    while stack:
        _close(stack, roots)
    return roots


def _close(stack: list[_Open], roots: list[Node]) -> None:
    _, line, text, type_text, (name, op, argument), children, fold = stack.pop()
    node: Node = _new_object(Node)
    # Node(...) without its __init__'s call and _derive, already done (a lint run builds tens
    # of thousands of nodes).
    _set_attribute(node, "__dict__", {"line": line, "text": text, "type": type_text,
                                      "children": _folded(children) if fold else tuple(children),
                                      "name": name, "op": op, "argument": argument})
    if not stack:
        roots.append(node)
        return
    parent = stack[-1]
    parent[5].append(node)
    if not children and text in _FOLDING:
        parent[6] = True


_new_object = object.__new__
_set_attribute = object.__setattr__


def _node(line: int | None, text: str, type_text: str, children: tuple[Node, ...]) -> Node:
    """``Node(line, text, type_text, children)``, equal to it, for _folded's new nodes."""
    name, op, argument = _derive(text)
    node: Node = _new_object(Node)
    _set_attribute(node, "__dict__", {"line": line, "text": text, "type": type_text,
                                      "children": children, "name": name, "op": op,
                                      "argument": argument})
    return node


def _folded(children: list[Node]) -> tuple[Node, ...]:
    """Labels take the sibling they name as their child; a switch takes its condition and body."""
    if not children:
        return ()
    kids: list[Node] = []
    index = 0
    while index < len(children):
        child = children[index]
        if child.text == "switch" and not child.children and \
                [c.text for c in children[index + 1:index + 3]] == ["condition", "body"]:
            # glslang prints a switch's condition and body beside it, not under it.
            kids.append(_node(child.line, child.text, "", tuple(children[index + 1:index + 3])))
            index += 3
            continue
        if child.text in LABELS and not child.children and index + 1 < len(children):
            kids.append(_node(child.line, child.text, "", (children[index + 1],)))
            index += 2
            continue
        kids.append(child)
        index += 1
    return tuple(kids)


def parse_ast(text: str) -> ShaderAST:
    """One file's ``-i`` output (without the file-name line) as a ShaderAST."""
    found = _VERSION.search(text)
    version = int(found.group(1)) if found else None
    functions: dict[str, Node] = {}
    objects: tuple[Node, ...] = ()
    initializers: list[Node] = []
    for root in parse_tree(text):
        for child in root.children:
            if child.op == "Function Definition":
                functions[child.argument] = child
            elif child.text == "Linker Objects":
                objects = child.children
            else:
                initializers.append(child)
    return ShaderAST(version, functions, objects, tuple(initializers))


def split_files(stdout: str, names: Mapping[str, Path]) -> dict[Path, str]:
    """glslang prints each file's name on a line of its own, then that file's output."""
    found: dict[Path, list[str]] = {}
    current: list[str] | None = None
    for line in stdout.splitlines():
        if line in names:
            current = found.setdefault(names[line], [])
            continue
        if current is not None:
            current.append(line)
    return {path: "\n".join(lines) for path, lines in found.items()}
