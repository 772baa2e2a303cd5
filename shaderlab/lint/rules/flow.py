"""A small data-flow pass over glslang's AST for the lighting rules.

Each expression gets an abstract ``Value``: which interpolated inputs it still carries without a
``normalize``, whether it may be negative because it comes from an unclamped ``dot``, whether it
is known to be >= 0, and which way it points relative to the light. Locals carry their value
from assignment to use (``vec3 N = normalize(varyingNormal); dot(N, L)`` is clean), branches
join, ``if (x > 0.0)`` makes ``x`` non-negative in its true case, and user functions are
evaluated with their arguments' values (GLSL has no recursion, so this terminates). Members
of structs and interface blocks are values of their own (``vs_out.Normal``, ``fs_in.FragPos``).

The pass reports ``Event`` records (code, line, message); the lighting rules pick theirs.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping

from shaderlab.glsl.ast import Node, ShaderAST
from shaderlab.lint.rules.flow_expressions import (
    MULTIPLY,
    NORMAL_TRANSLATED,
    POW_NEGATIVE,
    REFLECT_SIGN,
    UNCLAMPED_DIFFUSE,
    UNNORMALIZED,
    Env,
    Expressions,
)
from shaderlab.lint.rules.flow_values import (
    COLOUR,
    LIGHT,
    POSITION,
    Event,
    Value,
    constant_of,
    is_normal_matrix_name,
    kind_of_name,
    union,
)

__all__ = ["NORMAL_TRANSLATED", "POW_NEGATIVE", "REFLECT_SIGN", "UNCLAMPED_DIFFUSE", "UNNORMALIZED",
           "Event", "FlowPass", "vertex_output_toward"]
_ASSIGN = frozenset({"move second child to first child"})
_UPDATE = frozenset({"add second child into first child", "subtract second child into first child",
                     "multiply second child into first child", "divide second child into first child",
                     "vector scale second child into first child"})


class FlowPass(Expressions):
    """Evaluate one shader's ``main`` (and what it calls); ``input_toward``: which way the
    vertex stage's outputs point, by name."""

    def __init__(self, ast: ShaderAST, fragment: bool,
                 input_toward: Mapping[str, int] | None = None) -> None:
        super().__init__()
        self.ast = ast
        self.fragment = fragment
        self.input_toward: Mapping[str, int] = input_toward or {}  # from the vertex stage
        self._globals: dict[tuple[str, str], Value] = {}  # symbol()'s values of globals

    def run(self) -> Env:
        main = self.ast.main
        env: Env = {}
        body = self.ast.body(main) if main is not None else None
        if body is not None:
            self.block(body, env)
        return env

    # statements ------------------------------------------------------------------------------
    def block(self, node: Node, env: Env) -> Value | None:
        returned: Value | None = None
        for statement in node.children:
            value = self.statement(statement, env)
            if value is not None:
                returned = value if returned is None else returned.join(value)
        return returned

    def statement(self, node: Node, env: Env) -> Value | None:
        """Evaluate a statement; a return's value comes back (the function's result)."""
        op = node.op
        if node.text == "Sequence":
            return self.block(node, env)
        if op == "Test condition and select" and node.type.endswith("void"):
            return self.branches(node, env)
        if op.startswith("Loop"):
            return self.loop(node, env)
        if op == "Return with expression":
            return self.value(node.children[0], env) if node.children else None
        self.value(node, env)
        return None

    def branches(self, node: Node, env: Env) -> Value | None:
        condition = node.label("Condition")
        if condition is not None:
            self.value(condition, env)
        true_env, false_env = dict(env), dict(env)
        if condition is not None:
            self._guard(condition, true_env, false_env)
        returned = [r for r in (self._arm(node.label("true case"), true_env),
                                self._arm(node.label("false case"), false_env)) if r is not None]
        if node.label("false case") is None and _exits(node.label("true case")):
            env.update(false_env)  # if (x < cutoff) continue; ...: the rest sees x >= cutoff
            return union(returned) if returned else None
        for name in set(true_env) | set(false_env):
            left, right = true_env.get(name), false_env.get(name)
            env[name] = left.join(right) if left and right else (left or right)  # type: ignore[assignment]
        return union(returned) if returned else None

    def _arm(self, arm: Node | None, env: Env) -> Value | None:
        return self.statement(arm, env) if arm is not None else None

    def loop(self, node: Node, env: Env) -> Value | None:
        inner = dict(env)
        returned = None
        for _ in range(2):  # twice: a value assigned late in the body reaches its start
            for name in ("Loop Condition", "Loop Body", "Loop Terminal Expression"):
                part = node.label(name)
                if part is not None:
                    found = self.statement(part, inner)
                    returned = found if found is not None else returned
        for name, value in inner.items():
            env[name] = env[name].join(value) if name in env else value
        return returned

    def _guard(self, condition: Node, true_env: Env, false_env: Env) -> None:
        """``x > t`` / ``x >= t`` make x non-negative where true, ``x < t`` where false, for a
        threshold t that is a constant >= 0 or a value that is not itself a dot product (a spot
        light's cut-off); ``acos(x) < cutoff`` (an angle below a cut-off) makes x positive."""
        if condition.op == "logical-and":
            for part in condition.children:
                self._guard(part, true_env, {})
            return
        if len(condition.children) != 2:
            return
        left, right = condition.children
        positive = {"Compare Greater Than": true_env, "Compare Greater Than or Equal": true_env,
                    "Compare Less Than or Equal": false_env, "Compare Less Than": false_env}
        target = positive.get(condition.op)
        angle_of = self._angle_of(left, true_env) if condition.op == "Compare Less Than" else None
        if angle_of is not None:
            true_env[angle_of] = true_env.get(angle_of, Value())._replace(nonneg=True, dot_line=None)
        bound, threshold = constant_of(right), self.value(right, dict(true_env))
        is_threshold = bound >= 0 if bound is not None else not threshold.may_be_negative
        if target is None or left.name is None or not is_threshold:
            return
        current = target.get(left.name, Value(symbols=frozenset({left.name})))
        target[left.name] = current._replace(nonneg=True, dot_line=None)
        for other, value in target.items():  # colours it scaled are positive here too
            if any(decided == left.name for _, _, decided in value.unclamped):
                target[other] = value._replace(unclamped=frozenset(
                    entry for entry in value.unclamped if entry[2] != left.name))

    def _angle_of(self, node: Node, env: Env) -> str | None:
        """The local x of ``acos(x)`` (or of a local holding it)."""
        if node.op == "arc cosine" and node.children and node.children[0].name:
            return node.children[0].name
        return env[node.name].angle_of if node.name in env else None

    # expressions ------------------------------------------------------------------------------
    def value(self, node: Node, env: Env) -> Value:
        """The expression's Value: the handler of its op (_HANDLERS), or _generic's join."""
        return _HANDLERS.get(node.op, FlowPass._generic)(self, node, env)

    def select(self, node: Node, env: Env) -> Value:
        condition = node.label("Condition")
        true_env, false_env = dict(env), dict(env)
        if condition is not None:
            self.value(condition, env)
            self._guard(condition, true_env, false_env)
        arms = [(node.label("true case"), true_env), (node.label("false case"), false_env)]
        return union(self.value(arm, arm_env) for arm, arm_env in arms if arm is not None)

    def _generic(self, node: Node, env: Env) -> Value:
        if node.op == "direct index for structure":
            return self.member(node, env)
        values = [self.value(c, env) for c in node.children]
        result = union(values)
        if node.op in ("vector swizzle", "direct index", "indirect index"):
            return values[0] if values else Value()
        if node.op.startswith("Compare") or node.op.startswith("logical"):
            return Value(symbols=result.symbols)
        if node.op.startswith("Construct"):
            return self.construct(node, values, result)
        if result.normal_w1 or result.constant is not None:  # (_replace costs; most need none)
            return result._replace(normal_w1=False, constant=None)
        return result

    def symbol(self, node: Node, env: Env) -> Value:
        name = node.name or ""
        if name in env:
            return env[name]
        key = (name, node.type)  # a global's value depends only on its declaration
        known = self._globals.get(key)
        if known is None:
            known = self._globals[key] = self._global(node, name)
        return known

    def member(self, node: Node, env: Env) -> Value:
        """``s.m``: its own value when assigned (or a global's member), else the base's."""
        path = _path(node)
        if path is not None and path in env:
            return env[path]
        base = node.children[0]
        if path is not None and base.name is not None and base.name not in env:
            key = (path, node.type)
            known = self._globals.get(key)
            if known is None:
                known = self._globals[key] = self._global(node, path)
            return known
        value = self.value(base, env)
        kind = kind_of_name(node.argument) if "vector" in node.type else ""
        return value._replace(symbols=value.symbols | {node.argument}, kind=kind, raw=frozenset())

    def _global(self, node: Node, name: str) -> Value:
        """An input, uniform or member of one: ``name`` is its path (``fs_in.Normal``)."""
        storage = node.storage
        own = name.rsplit(".", 1)[-1]
        kind = kind_of_name(own) if "vector" in node.type else ""
        raw: frozenset[str] = frozenset()
        interpolated = "flat" not in node.type.split()
        if self.fragment and storage == "in" and node.is_vec3 and interpolated \
                and kind not in (POSITION, COLOUR):  # a point's or a colour's length is meant
            raw = frozenset({name})
        toward = self.input_toward.get(name, self.input_toward.get(own, 0))
        # The lecture's convention: a light vector points from the surface to the light; a
        # uniform light *direction* is as often the way the light travels, so its sign is unknown.
        travel = storage in ("uniform", "global") and "dir" in own.lower()
        if toward == 0 and node.is_vec3 and kind == LIGHT and storage != "temp" and not travel:
            toward = 1
        return Value(raw=raw, toward=toward, symbols=frozenset(name.split(".")),
                     normal_matrix=is_normal_matrix_name(own), kind=kind)

    def assign(self, node: Node, env: Env) -> Value:
        target, source = node.children[0], node.children[-1]
        value = self.value(source, env)
        root = target
        while _path(root) is None and root.children:
            self.value_of_indices(root, env)
            root = root.children[0]
        name = _path(root)
        if value.unclamped and (root.storage in _OUTPUTS or (name or "").startswith("gl_")):
            self.report_unclamped(value)
        if name is None:
            return value
        if node.op in _UPDATE or root is not target:
            before = env.get(name) or self.value(root, env)
            value = before.join(value)
        own = name.rsplit(".", 1)[-1]
        # The local's own name joins its symbols (dot(N, L) * N must see the same N) and says
        # what it holds when the data flow does not.
        kind = value.kind or (kind_of_name(own) if "vector" in root.type else "")
        env[name] = value._replace(symbols=value.symbols | {own}, kind=kind)
        return value

    def value_of_indices(self, node: Node, env: Env) -> None:
        for child in node.children[1:]:
            self.value(child, env)

    def call(self, node: Node, env: Env) -> Value:
        args = [self.value(c, env) for c in node.children]
        function = self.ast.functions.get(node.argument)
        if function is None:
            return union(args)
        inner: Env = {}
        parameters = next((c for c in function.children if c.text == "Function Parameters:"), None)
        for parameter, value in zip(parameters.children if parameters else (), args):
            if parameter.name is not None:
                inner[parameter.name] = value
        body = self.ast.body(function)
        result = self.block(body, inner) if body is not None else None
        return result if result is not None else Value(symbols=union(args).symbols)

_HANDLERS: dict[str, Callable[[FlowPass, Node, Env], Value]] = {
    "symbol": FlowPass.symbol,  # ast.Node.op of every 'name'
    "Constant:": FlowPass.constant,
    **{name: FlowPass.assign for name in (*_ASSIGN, *_UPDATE)},
    "Function Call": FlowPass.call,
    **{name: FlowPass.multiply for name in MULTIPLY},
    "matrix-times-vector": FlowPass.matrix_times_vector,
    "Test condition and select": FlowPass.select,  # ?: in an expression (an if is a statement)
    "dot-product": FlowPass.dot,
    "reflect": FlowPass.reflect,
    "pow": FlowPass.pow,
    "Negate value": FlowPass.negate,
    "subtract": FlowPass.subtract,
    "divide": FlowPass.divide,
    "add": FlowPass.add,
    **{name: FlowPass.builtin for name in (
        "normalize", "max", "min", "clamp", "inverse", "transpose", "length", "distance", "sqrt",
        "exp", "exp2", "inversesqrt", "inverse sqrt", "arc cosine", "Absolute value", "step", "smoothstep", "mix", "texture",
        "cross", "faceforward", "refract", "fract", "floor", "ceil", "sign", "sine", "cosine")},
}
_OUTPUTS = frozenset({"out", "inout", "buffer"})  # where a colour is seen (and gl_FragColor...)
_EXITS = frozenset({"Branch: Kill", "Branch: Continue", "Branch: Break", "Branch: Return"})


def _exits(node: Node | None) -> bool:
    """An if's arm that leaves: ``discard``, ``continue``, ``break``, ``return`` (last)."""
    while node is not None and node.text == "Sequence" and node.children:
        node = node.children[-1]
    return node is not None and (node.text in _EXITS or node.op == "Return with expression")


def _path(node: Node) -> str | None:
    """``N``, ``vs_out.Normal``, ``light.color``: where a value is kept; None for an element."""
    if node.name is not None:
        return node.name
    if node.op == "direct index for structure" and node.children:
        base = _path(node.children[0])
        return f"{base}.{node.argument}" if base is not None else None
    return None


def vertex_output_toward(vertex: ShaderAST) -> dict[str, int]:
    """Which vertex outputs point toward the light, from their assignments in the vertex main."""
    env = FlowPass(vertex, fragment=False).run()
    return {name: value.toward for name, value in env.items() if value.toward}
