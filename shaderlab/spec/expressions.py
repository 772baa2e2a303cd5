"""Safe expressions for spec values: ``"inverse_transpose(mv_matrix)"``, ``"light.position - varyingVertPos"``.

Only arithmetic, ``@`` (matrix product), unary minus, numbers, lists, names from the spec, GLSL-style
swizzles (``.xyz``) and the functions in FUNCTIONS are allowed: Python's ``ast`` parses the text and
nothing is ever passed to ``eval``. Every value is an array with a leading case axis: shape
``(1, *shape)`` for one value shared by all cases, ``(n, *shape)`` for one value per case.
"""
from __future__ import annotations

import ast
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from shaderlab.errors import close_match_hint

Array = np.ndarray


class ExpressionError(Exception):
    """A problem in one expression; the caller adds file and line."""

    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint
        self.operands: tuple[Operand, Operand] | None = None  # of the operation whose sizes differ


@dataclass(frozen=True)
class Operand:
    """One side of an operation that failed: its text, its shape (without the case axis), and the
    spec name it is (None for a number, a list or a compound expression)."""

    text: str
    shape: tuple[int, ...]
    name: str | None
    literal: bool  # written in the expression itself: a number or a list


SWIZZLE_SETS = ("xyzw", "rgba", "stpq")


@dataclass(frozen=True)
class Expression:
    text: str
    tree: ast.expr
    names: frozenset[str]  # spec names it refers to (dotted: "light.position")


def _dotted(node: ast.expr) -> list[str] | None:
    """``a.b.c`` -> ["a", "b", "c"]; ``lights[0].position`` -> ["lights[0]", "position"]."""
    if isinstance(node, ast.Name):
        return [node.id]
    if isinstance(node, ast.Attribute):
        base = _dotted(node.value)
        return None if base is None else [*base, node.attr]
    if isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant):
        base = _dotted(node.value)
        if base is None or not isinstance(node.slice.value, int):
            return None
        return [*base[:-1], f"{base[-1]}[{node.slice.value}]"]
    return None


def _is_swizzle(part: str) -> bool:
    return 1 <= len(part) <= 4 and any(all(c in chars for c in part) for chars in SWIZZLE_SETS)


def split_name(parts: list[str], known: Callable[[str], bool]) -> tuple[str, str | None]:
    """The longest dotted prefix that names a spec value, and an optional trailing swizzle."""
    for end in range(len(parts), 0, -1):
        name = ".".join(parts[:end])
        rest = parts[end:]
        if known(name) and (not rest or (len(rest) == 1 and _is_swizzle(rest[0]))):
            return name, rest[0] if rest else None
    if len(parts) > 1 and _is_swizzle(parts[-1]):
        return ".".join(parts[:-1]), parts[-1]
    return ".".join(parts), None


# An expression is a formula, not a program: these bound the parse, the checks and the evaluation
# (each recursive) long before Python's recursion limit.
MAX_EXPRESSION_LENGTH = 2000  # characters
MAX_EXPRESSION_DEPTH = 100  # nested nodes


def is_plain_name(text: str) -> bool:
    """``Normal``, ``light.position``, ``lights[1].diffuse``: a name, not an expression."""
    if len(text) > MAX_EXPRESSION_LENGTH:
        return False
    try:
        tree = ast.parse(text.strip(), mode="eval").body
    except (SyntaxError, ValueError, RecursionError, MemoryError):  # parse_expression says why
        return False
    return _dotted(tree) is not None and ".".join(_dotted(tree) or []) == text.strip()


def parse_expression(text: str, known: Callable[[str], bool]) -> Expression:
    hint = "split it into helper values (name: expression) that use each other"
    if len(text) > MAX_EXPRESSION_LENGTH:
        raise ExpressionError(f"expression of {len(text)} characters is too long "
                              f"(at most {MAX_EXPRESSION_LENGTH})", hint)
    try:
        tree = ast.parse(text.strip(), mode="eval").body
    except SyntaxError as error:
        raise ExpressionError(f"cannot parse expression '{_short(text)}': {error.msg}") from None
    except (RecursionError, MemoryError):
        raise ExpressionError("expression is nested too deeply to parse", hint) from None
    depth = _depth(tree)
    if depth > MAX_EXPRESSION_DEPTH:
        raise ExpressionError(f"expression '{_short(text)}' nests {depth} operations "
                              f"(at most {MAX_EXPRESSION_DEPTH})", hint)
    names: set[str] = set()
    _check(tree, known, names, text)
    return Expression(text, tree, frozenset(names))


def _short(text: str) -> str:
    return text if len(text) <= 60 else text[:57] + "..."


def _depth(tree: ast.AST) -> int:
    """The nesting depth of ``tree``, without recursion."""
    deepest = 0
    stack = [(tree, 1)]
    while stack:
        node, depth = stack.pop()
        deepest = max(deepest, depth)
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(node))
    return deepest


def _check(node: ast.expr, known: Callable[[str], bool], names: set[str], text: str) -> None:
    if isinstance(node, ast.Constant):
        if not isinstance(node.value, (int, float)) or isinstance(node.value, bool):
            raise ExpressionError(f"only numbers are allowed as constants in '{text}'")
        return
    dotted = _dotted(node)
    if dotted is not None:
        names.add(split_name(dotted, known)[0])
        return
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.MatMult)):
        _check(node.left, known, names, text)
        _check(node.right, known, names, text)
    elif isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        _check(node.operand, known, names, text)
    elif isinstance(node, (ast.List, ast.Tuple)):
        for item in node.elts:
            _check(item, known, names, text)
    elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
        if node.func.id not in FUNCTIONS:
            hint = close_match_hint(node.func.id, sorted(FUNCTIONS), listing="functions: ")
            raise ExpressionError(f"unknown function '{node.func.id}' in '{text}'", hint)
        for arg in node.args:
            _check(arg, known, names, text)
    else:
        raise ExpressionError(f"unsupported syntax in expression '{text}'",
                              "use numbers, names, + - * / @, swizzles and the listed functions")


def evaluate(expression: Expression, lookup: Callable[[str], Array], known: Callable[[str], bool]) -> Array:
    return _eval(expression.tree, lookup, known)


def _eval(node: ast.expr, lookup: Callable[[str], Array], known: Callable[[str], bool]) -> Array:
    if isinstance(node, ast.Constant):
        assert isinstance(node.value, (int, float))  # _check allowed numbers only
        return np.asarray([float(node.value)])
    dotted = _dotted(node)
    if dotted is not None:
        name, swizzle = split_name(dotted, known)
        value = lookup(name)
        return _swizzle(value, swizzle) if swizzle else value
    if isinstance(node, ast.BinOp):
        left, right = _eval(node.left, lookup, known), _eval(node.right, lookup, known)
        try:
            return _binary(node.op, left, right)
        except ExpressionError as error:
            error.operands = (_operand(node.left, left, known), _operand(node.right, right, known))
            raise
    if isinstance(node, ast.UnaryOp):
        operand = _eval(node.operand, lookup, known)
        return -operand if isinstance(node.op, ast.USub) else operand
    if isinstance(node, (ast.List, ast.Tuple)):
        return _concatenate([_eval(item, lookup, known) for item in node.elts])
    assert isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    args = [_eval(arg, lookup, known) for arg in node.args]
    try:
        return FUNCTIONS[node.func.id](*args)
    except TypeError as error:
        raise ExpressionError(f"wrong arguments for {node.func.id}(): {error}") from None


def _operand(node: ast.expr, value: Array, known: Callable[[str], bool]) -> Operand:
    dotted = _dotted(node)
    name, swizzle = split_name(dotted, known) if dotted is not None else (None, None)
    if swizzle is not None:  # its size is the swizzle's, written in the expression
        name = None
    literal = isinstance(node, (ast.Constant, ast.List, ast.Tuple, ast.UnaryOp)) and not _names_in(node)
    return Operand(ast.unparse(node), tuple(value.shape[1:]), name, literal)


def _names_in(node: ast.expr) -> bool:
    return any(isinstance(n, (ast.Name, ast.Attribute)) for n in ast.walk(node))


def _swizzle(value: Array, swizzle: str) -> Array:
    chars = next(chars for chars in SWIZZLE_SETS if all(c in chars for c in swizzle))
    indices = [chars.index(c) for c in swizzle]
    if value.ndim != 2 or max(indices) >= value.shape[1]:
        raise ExpressionError(f"cannot swizzle .{swizzle} on a value of shape {value.shape[1:]}")
    return value[:, indices]


def _concatenate(items: list[Array]) -> Array:
    """``[a, b, c]``: numbers and vectors side by side, or rows of a matrix."""
    if all(item.ndim == 2 for item in items) and len({item.shape[1] for item in items}) == 1 \
            and items[0].shape[1] > 1 and len(items) > 1:
        count = max(item.shape[0] for item in items)
        return np.stack([np.broadcast_to(item, (count, item.shape[1])) for item in items], axis=1)
    flat = [item.reshape(item.shape[0], -1) if item.ndim > 1 else item.reshape(-1, 1) for item in items]
    count = max(item.shape[0] for item in flat)
    return np.concatenate([np.broadcast_to(item, (count, item.shape[1])) for item in flat], axis=1)


def _scalar_or_same(a: Array, b: Array) -> tuple[Array, Array]:
    """Broadcast a scalar (shape (n, 1) or (n,)) against a vector or matrix, GLSL-style."""
    def widen(x: Array, other: Array) -> Array:
        if x.ndim == 1:
            x = x.reshape(-1, 1)
        if x.shape[1:] == (1,) and other.ndim > 2:
            x = x.reshape((x.shape[0],) + (1,) * (other.ndim - 1))
        return x
    return widen(a, b), widen(b, a)


def _binary(op: ast.operator, a: Array, b: Array) -> Array:
    if isinstance(op, ast.MatMult):
        if a.ndim != 3 or b.ndim not in (2, 3) or a.shape[-1] != b.shape[1]:
            raise ExpressionError(
                f"'@' needs a matrix on the left and a matching matrix or vector on the right, "
                f"got shapes {a.shape[1:]} and {b.shape[1:]}")
        count = max(a.shape[0], b.shape[0])
        a = np.broadcast_to(a, (count, *a.shape[1:]))
        b = np.broadcast_to(b, (count, *b.shape[1:]))
        product: Array = np.einsum("nij,nj->ni", a, b) if b.ndim == 2 else np.matmul(a, b)
        return product
    a, b = _scalar_or_same(a, b)
    if a.shape[1:] != b.shape[1:] and 1 not in (a.shape[1:] or (1,)) and 1 not in (b.shape[1:] or (1,)):
        raise ExpressionError(f"shapes {a.shape[1:]} and {b.shape[1:]} do not match")
    try:
        result: Array
        if isinstance(op, ast.Add):
            result = a + b
        elif isinstance(op, ast.Sub):
            result = a - b
        elif isinstance(op, ast.Mult):
            result = a * b
        else:
            result = a / b
        return result
    except ValueError:
        raise ExpressionError(f"shapes {a.shape[1:]} and {b.shape[1:]} do not match") from None


def _per_case(func: Callable[..., Array]) -> Callable[..., Array]:
    """Apply a single-value builder to each case (cases are few where builders take per-case args)."""
    def apply(*args: Array) -> Array:
        count = max(arg.shape[0] for arg in args) if args else 1
        plain = [[_plain(arg[min(i, arg.shape[0] - 1)]) for arg in args] for i in range(count)]
        return np.stack([np.asarray(func(*row), dtype=np.float64) for row in plain])
    return apply


def _plain(value: Array) -> float | Array:
    return float(value.reshape(-1)[0]) if value.size == 1 else value


def _normalize(v: Array) -> Array:
    unit: Array = v / np.linalg.norm(v, axis=-1, keepdims=True)
    return unit


def _builder(name: str) -> Callable[..., Array]:
    """A matrix builder from shaderlab.reference.transforms, applied per case.

    ``translate([x, y, z])`` and ``scale([x, y, z])`` take one vector as well as three numbers.
    """
    def build(*args: Array) -> Array:
        from shaderlab.reference import transforms

        func = getattr(transforms, name)
        if name in ("translate", "scale") and len(args) == 1 and args[0].ndim == 2 and args[0].shape[1] > 1:
            vector = args[0]
            args = tuple(vector[:, i] for i in range(vector.shape[1]))
        return _per_case(func)(*args)
    return build


FUNCTIONS: dict[str, Callable[..., Array]] = {
    "normalize": _normalize,
    "length": lambda v: np.linalg.norm(v, axis=-1, keepdims=True),
    "dot": lambda a, b: np.sum(a * b, axis=-1, keepdims=True),
    "cross": lambda a, b: np.cross(a, b),
    "transpose": lambda m: np.swapaxes(m, -1, -2),
    "inverse": lambda m: np.linalg.inv(m),
    "inverse_transpose": lambda m: np.swapaxes(np.linalg.inv(m), -1, -2),
    "mat3": lambda m: m[:, :3, :3],
    **{name: _builder(name) for name in ("translate", "scale", "rotate", "perspective", "look_at", "ortho")},
}
