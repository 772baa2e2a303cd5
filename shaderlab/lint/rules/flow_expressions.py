"""The expression half of the lighting data-flow pass: built-in operations and functions.

``Expressions`` evaluates arithmetic, constructors, ``normalize``/``max``/``clamp``/...,
``dot``, ``reflect`` and ``pow`` on abstract Values (shaderlab.lint.rules.flow_values) and reports
the lighting events found on the way; shaderlab.lint.rules.flow adds statements, variables and
calls on top, and dispatches every node to its handler.
"""
from __future__ import annotations

from shaderlab.glsl.ast import Node
from shaderlab.lint.rules.flow_values import (
    DIRECTION,
    LIGHT,
    NORMAL,
    POSITION,
    Event,
    Value,
    constant_of,
    difference_kind,
    is_cosine,
    is_light_dot,
    mentions_light,
    offset,
    product_bound,
    sum_kind,
    union,
)

Env = dict[str, "Value"]

UNNORMALIZED = "SL401"
POW_NEGATIVE = "SL402"
UNCLAMPED_DIFFUSE = "SL403"
NORMAL_TRANSLATED = "SL404"
REFLECT_SIGN = "SL405"

NONNEG_FUNCTIONS = frozenset({"length", "distance", "sqrt", "exp", "exp2", "inversesqrt",
                              "inverse sqrt", "abs", "Absolute value", "step", "smoothstep", "pow"})
MULTIPLY = frozenset({"component-wise multiply", "vector-scale", "multiply"})


class Expressions:
    """Built-in operations over Values; ``value`` (the dispatch) is the subclass's."""

    def __init__(self) -> None:
        self.events: list[Event] = []
        self.reported_raw: set[str] = set()

    def value(self, node: Node, env: Env) -> Value:
        raise NotImplementedError

    def report(self, code: str, line: int | None, message: str) -> None:
        event = Event(code, line, message)
        if event not in self.events:  # a helper called twice reports once
            self.events.append(event)

    def constant(self, node: Node, env: Env) -> Value:
        number = constant_of(node)
        return Value(nonneg=number is not None and number >= 0, constant=number,
                     bound=abs(number) if number is not None else None,
                     constant_vector=len(node.children) > 1)

    def negate(self, node: Node, env: Env) -> Value:
        if node.children and node.children[0].op == "reflect":
            # -reflect(L, N) is reflect(-L, N): the sign check sees the negated incident vector.
            return self.reflect(node.children[0], env, negated=True)
        inner = self.value(node.children[0], env) if node.children else Value()
        dot_line = inner.dot_line if inner.dot_line is not None or not inner.nonneg else None
        kind = DIRECTION if inner.kind == POSITION else inner.kind  # -P: from the point to the eye
        return inner._replace(toward=-inner.toward, nonneg=False, dot_line=dot_line, constant=None,
                              kind=kind)

    def add(self, node: Node, env: Env) -> Value:
        left, right = (self.value(c, env) for c in node.children)
        return offset(left, right, left.join(right)._replace(
            constant=None, bound=None, kind=sum_kind(left.kind, right.kind),
            cosine=_stays_cosine(left, right)))

    def subtract(self, node: Node, env: Env) -> Value:
        left, right = (self.value(c, env) for c in node.children)
        result = offset(left, right, left.join(right)._replace(
            nonneg=False, constant=None, bound=None, kind=difference_kind(left.kind, right.kind),
            cosine=_stays_cosine(left, right)))
        if left.toward or right.toward:
            toward = left.toward if not right.toward else -right.toward if not left.toward else 0
            return result._replace(toward=toward, kind=LIGHT if toward else result.kind)
        light_left, light_right = mentions_light(left.symbols), mentions_light(right.symbols)
        if light_left != light_right and {left.kind, right.kind}.isdisjoint({NORMAL, DIRECTION}):
            return result._replace(toward=1 if light_left else -1, kind=LIGHT)
        return result

    def divide(self, node: Node, env: Env) -> Value:
        """v / length(v) is v normalized by hand."""
        left, right = (self.value(c, env) for c in node.children)
        divisor = node.children[1]
        if divisor.op == "length" and divisor.children and divisor.children[0] == node.children[0]:
            return left._replace(raw=frozenset(), nonneg=False, dot_line=None)
        return left.join(right)._replace(constant=None, bound=None, kind=left.kind)

    def construct(self, node: Node, values: list[Value], result: Value) -> Value:
        w1 = (node.op == "Construct vec4" and len(values) == 2 and values[1].constant == 1.0
              and values[0].kind == NORMAL)
        vector = node.op.startswith(("Construct vec", "Construct dvec")) and len(values) <= 2
        return result._replace(normal_w1=w1, constant=None,
                               kind=values[0].kind if vector and values else "")

    def builtin(self, node: Node, env: Env) -> Value:
        """normalize, max, clamp, ...: glslang prints built-ins by name with ``( global ...)``."""
        args = [self.value(c, env) for c in node.children]
        joined = union(args)
        name = node.op
        if name == "normalize":
            # normalize(P) is a direction; normalize(x) of an unknown x stays unknown, so the
            # name it is stored under can still say what it is (vec3 n = normalize(vN)).
            kind = DIRECTION if joined.kind == POSITION else joined.kind
            return joined._replace(raw=frozenset(), nonneg=False, kind=kind)
        if name == "arc cosine" and node.children and node.children[0].name:
            return Value(symbols=joined.symbols, angle_of=node.children[0].name)
        if name == "max":
            nonneg = any(a.nonneg for a in args)
            return joined._replace(nonneg=nonneg, dot_line=None if nonneg else joined.dot_line,
                                   unclamped=frozenset() if nonneg else joined.unclamped)
        if name == "clamp" and len(args) == 3:
            nonneg = args[1].nonneg
            return joined._replace(nonneg=nonneg, dot_line=None if nonneg else joined.dot_line,
                                   unclamped=frozenset() if nonneg else joined.unclamped)
        if name == "min":
            return joined._replace(nonneg=all(a.nonneg for a in args))
        if name in ("inverse", "transpose"):
            inverted = name == "inverse" or any(c.op == "inverse" for c in node.walk())
            inner_transposed = any(c.op == "transpose" for c in node.walk())
            return joined._replace(normal_matrix=joined.normal_matrix or (inverted and inner_transposed))
        if name in NONNEG_FUNCTIONS:
            return Value(nonneg=True, symbols=joined.symbols)
        return joined._replace(raw=frozenset(), dot_line=None, toward=0, kind="")

    def dot(self, node: Node, env: Env) -> Value:
        args = [self.value(c, env) for c in node.children]
        same = len(node.children) == 2 and node.children[0] == node.children[1]
        if not same:
            self._check_raw(node, args, "dot")
        symbols = union(args).symbols
        if same:
            return Value(nonneg=True, symbols=symbols)
        # Bounded by 1 for unit vectors (unnormalized ones are SL401's finding): 1.0 - dot(N, V)
        # (Schlick's Fresnel) and 0.5 * dot(N, L) + 0.5 (half Lambert) cannot be negative.
        return Value(dot_line=node.line, dot_symbols=symbols, symbols=symbols, bound=1.0,
                     lit=is_light_dot(args), cosine=is_cosine(args))

    def report_unclamped(self, value: Value) -> None:
        for line, dot_line, _ in sorted(value.unclamped):
            self.report(UNCLAMPED_DIFFUSE, line or None,
                        f"the dot product at line {dot_line} scales a colour without a clamp: "
                        "it is negative facing away from the light and subtracts light "
                        "(use max(dot(N, L), 0.0))")

    def reflect(self, node: Node, env: Env, negated: bool = False) -> Value:
        """reflect(I, N) is linear in I: an unnormalized I only matters where the result's length
        does (a dot() later, not a cube-map lookup or a normalize), so only N is checked here."""
        args = [self.value(c, env) for c in node.children]
        self._check_raw(node, args[1:], "reflect")
        if args and args[0].toward * (-1 if negated else 1) > 0:
            self.report(REFLECT_SIGN, node.line,
                        "reflect() takes the incident vector, pointing from the light to the "
                        "surface; its first argument points toward the light (use reflect(-L, N); "
                        "assumes light vectors go from the surface to the light, as in the lecture)")
        incident = args[0].raw if args else frozenset()
        return Value(raw=incident, symbols=union(args).symbols, kind=DIRECTION)

    def pow(self, node: Node, env: Env) -> Value:
        args = [self.value(c, env) for c in node.children]
        if args and args[0].negative_cosine:
            self.report(POW_NEGATIVE, node.line,
                        f"pow()'s base comes from the dot product at line {args[0].dot_line}, which "
                        "is negative on the unlit side: pow(x, y) is undefined for x < 0 (NaN on "
                        "real GPUs; clamp it: max(dot(...), 0.0))")
        return Value(nonneg=True, symbols=union(args).symbols)

    def multiply(self, node: Node, env: Env) -> Value:
        args = [self.value(c, env) for c in node.children]
        result = union(args)
        vector = "vector of" in node.type  # a scalar product (2.0 * dot) is not a colour yet
        for index, arg in enumerate(args):
            other = args[1 - index] if len(args) == 2 else Value()
            if not (vector and arg.may_be_negative and arg.lit) or other.may_be_negative:
                continue
            if other.symbols & arg.dot_symbols or other.kind in (NORMAL, DIRECTION, LIGHT, POSITION):
                # 2.0 * dot(N, L) * N (the reflection formula) scales the dot's own vector, and
                # T * dot(N, L) a tangent: a direction, not a colour.
                return result._replace(dot_line=None, nonneg=False, constant=None)
            # Reported where the colour reaches an output (report_unclamped): a toon shader's
            # branches may overwrite it on every path where the dot is below a threshold.
            decided_by = node.children[index].name or ""
            pending = (node.line or 0, arg.dot_line or 0, decided_by)
            return result._replace(dot_line=None, nonneg=False,
                                   unclamped=result.unclamped | {pending})
        if _inverse_length(node):  # v * inversesqrt(dot(v, v)): v normalized by hand
            return args[0]._replace(raw=frozenset(), nonneg=False, dot_line=None)
        if len(node.children) == 2 and node.children[0] == node.children[1]:  # x * x
            return result._replace(nonneg=True, dot_line=None, constant=None, bound=None)
        nonneg = all(a.nonneg for a in args)
        kinds = [a.kind for a in args if a.kind]
        return result._replace(nonneg=nonneg, dot_line=None if nonneg else result.dot_line,
                               constant=None, bound=product_bound(args),
                               kind=kinds[0] if vector and len(kinds) == 1 else "")

    def matrix_times_vector(self, node: Node, env: Env) -> Value:
        matrix, vector = (self.value(c, env) for c in node.children)
        if vector.normal_w1 and not matrix.normal_matrix:
            names = ", ".join(sorted(s for s in matrix.symbols)) or "the matrix"
            self.report(NORMAL_TRANSLATED, node.line,
                        f"a normal with w = 1.0 is multiplied by {names}: its translation is added "
                        "to the normal (use w = 0.0, or a normal matrix; a matrix named *norm* "
                        "is assumed to be the inverse transpose, whose translation only reaches .w)")
        return matrix.join(vector)._replace(normal_w1=False, normal_matrix=False, kind=vector.kind)

    def _check_raw(self, node: Node, args: list[Value], function: str) -> None:
        for name in sorted(set().union(*(a.raw for a in args)) - self.reported_raw):
            self.reported_raw.add(name)  # once per input: its first unnormalized use
            self.report(UNNORMALIZED, node.line,
                        f"'{name}' is interpolated and used in {function}() without normalize(): "
                        f"interpolation shortens unit vectors (normalize it in the fragment stage)")


def _stays_cosine(left: Value, right: Value) -> bool:
    """A cosine offset by a constant (0.5 - dot(N, V)) is still one, bounded as offset() says;
    one offset by a term of unknown size and sign is not (1.0 + g * g - 2.0 * g * dot(V, L), the
    Henyey-Greenstein denominator, is >= 0 for |g| <= 1): its sign is not the cosine's."""
    for mine, other in ((left, right), (right, left)):
        if mine.cosine and mine.dot_line is not None and other.dot_line is None \
                and other.constant is None:
            return False
    return (left.cosine and left.dot_line is not None) or (right.cosine and right.dot_line is not None)


def _inverse_length(node: Node) -> bool:
    if len(node.children) != 2 or node.children[1].op != "inverse sqrt":
        return False
    inner = node.children[1].children
    return (len(inner) == 1 and inner[0].op == "dot-product" and len(inner[0].children) == 2
            and inner[0].children[0] == inner[0].children[1] == node.children[0])
