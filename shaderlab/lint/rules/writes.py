"""What a subtree of glslang's AST writes and mentions: the globals it assigns (callees
included), the names it uses. The dead-interface, cross-stage and transform-feedback rules share
these walks, cached in the AST.
"""
from __future__ import annotations

from typing import NamedTuple

from shaderlab.glsl.ast import Node, ShaderAST


def used_names(ast: ShaderAST) -> set[str]:
    """Every symbol and block member the code mentions (``gl_Position: direct index ...``)."""
    cached = ast.cache.get("used")
    if cached is not None:
        return cached  # type: ignore[return-value]
    names: set[str] = set()
    for root in (*ast.functions.values(), *ast.globals_init):
        names |= _summary(ast, root).names
    ast.cache["used"] = names
    return names


class _Summary(NamedTuple):
    """What one walk of a subtree finds: the names it mentions (symbols and block members), the
    variables it assigns (their roots: ``color`` for ``color.a = 1.0``), the functions it calls."""

    names: frozenset[str]
    assigned: frozenset[str]
    calls: frozenset[str]


def _summary(ast: ShaderAST, root: Node) -> _Summary:
    """The subtree's _Summary, one walk for every rule that asks (cached by node)."""
    key = ("summary", id(root))
    cached = ast.cache.get(key)
    if cached is not None:
        return cached  # type: ignore[return-value]
    names: set[str] = set()
    assigned: set[str] = set()
    calls: set[str] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        children = node.children
        stack.extend(children)
        if node.name is not None:
            names.add(node.name)
            continue
        op = node.op
        if op == "direct index for structure":
            if node.argument:
                names.add(node.argument)
        elif op == "Function Call":
            calls.add(node.argument)
        elif children and _assigns(op):
            target = assigned_root(children[0])
            if target:
                assigned.add(target)
    summary = ast.cache[key] = _Summary(frozenset(names), frozenset(assigned), frozenset(calls))
    return summary


_ASSIGNING = ("move second child to first child", "second child into first child")


def assigned_root(target: Node) -> str | None:
    node = target
    while node.name is None and node.children:
        if node.op == "direct index for structure" and node.children[0].name and \
                node.children[0].name.startswith("anon@"):
            return node.argument  # a member of gl_PerVertex (gl_Position) or an unnamed block
        node = node.children[0]
    return node.name


def written(ast: ShaderAST, root: Node) -> set[str]:
    """Globals a subtree (a function, a statement) assigns anywhere, callees included (static,
    not per path). Each function's own writes are found once, however often it is called."""
    return _written(ast, root, frozenset())[0]


def _written(ast: ShaderAST, root: Node, calling: frozenset[str]) -> tuple[set[str], bool]:
    """(the writes, whether complete): a call back into ``calling`` is cut (GLSL forbids
    recursion, but a rule must still end), and a result below a cut is not cached."""
    key = ("written", id(root))
    cached = ast.cache.get(key)
    if cached is not None:
        return cached, True  # type: ignore[return-value]
    summary = _summary(ast, root)
    names = set(summary.assigned)
    complete = True
    for callee in summary.calls:
        function = ast.functions.get(callee)
        if function is None:
            continue
        if callee in calling:
            complete = False
            continue
        found, whole = _written(ast, function, calling | {callee})
        names |= found
        complete = complete and whole
    if complete:
        ast.cache[key] = names
    return names, complete


_IS_ASSIGNING: dict[str, bool] = {}


def _assigns(op: str) -> bool:
    """``move second child to first child``, ``add second child into first child``, ..."""
    known = _IS_ASSIGNING.get(op)
    if known is None:
        known = _IS_ASSIGNING[op] = op.endswith(_ASSIGNING)
    return known
