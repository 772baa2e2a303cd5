"""Which outputs of a stage go to transform feedback rather than to the next stage.

GL captures the outputs of the last stage before rasterization that the host names in
glTransformFeedbackVaryings, or that carry ``xfb_buffer``/``xfb_offset`` layouts (GLSL 4.40,
ARB_enhanced_layouts). Lint cannot see the host's call, so it reads what the shader shows:

- an output with an ``xfb_`` layout is captured;
- an output written on a path through main() that never writes gl_Position is captured when
  another path does write it: the path without a position rasterizes nothing, so it only makes
  sense with GL_RASTERIZER_DISCARD, as the update pass of a particle system that renders in
  another pass (``if (Pass == 1) update(); else render();``);
- every output of a stage that never writes gl_Position is captured when the fragment stage is a
  placeholder, taking nothing from rasterization (no input, no gl_FragCoord): GL ES links no
  program without a fragment stage, so a transform feedback program gets an empty one.

SL104 leaves captured outputs alone; SL304 (shaderlab.lint.rules.dead_interface) reads the same
evidence. Paths are followed through ``if``/``else``, calls to the shader's own functions,
``return`` and loops (a loop body may run zero times); a ``switch`` is taken as both writing and not.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from shaderlab.glsl.ast import Node, ShaderAST
from shaderlab.glsl.scan import Declaration
from shaderlab.glsl.stages import Stage
from shaderlab.lint.files import ShaderFile
from shaderlab.lint.interface import stage_interface
from shaderlab.lint.rules.writes import used_names, written

POSITION = "gl_Position"
RASTER_INPUTS = frozenset({"gl_FragCoord", "gl_PointCoord", "gl_FrontFacing", "gl_PrimitiveID",
                           "gl_SampleID", "gl_SamplePosition", "gl_Layer", "gl_ViewportIndex"})
# Whether gl_Position is written so far -> the outputs some path in that state has written.
State = dict[bool, frozenset[str]]


def xfb_captured(declarations: Sequence[Declaration]) -> set[str]:
    """Outputs (and blocks' members) with an xfb_buffer or xfb_offset layout."""
    found: set[str] = set()
    for declaration in declarations:
        marked = any(word.startswith("layout(") and "xfb_" in word for word in declaration.qualifiers)
        members = declaration.members or ()
        found.update(m.name for m in members if marked or _marked(m))
        if marked:
            found.add(declaration.name)
    return found


def _marked(declaration: Declaration) -> bool:
    return any(word.startswith("layout(") and "xfb_" in word for word in declaration.qualifiers)


def unpositioned_writes(ast: ShaderAST) -> tuple[frozenset[str], bool]:
    """(the globals written on some path through main() that ends without writing gl_Position,
    whether another path writes gl_Position)."""
    cached = ast.cache.get("unpositioned")
    if cached is not None:
        return cached  # type: ignore[return-value]
    main = ast.main
    body = ast.body(main) if main is not None else None
    found: tuple[frozenset[str], bool] = (frozenset(), False)
    if body is not None:
        fall, returned = _Walk(ast).block(body.children, {False: frozenset()}, frozenset({"main("}))
        ends = _merge(fall, returned)
        found = (ends.get(False, frozenset()), True in ends)
    ast.cache["unpositioned"] = found
    return found


def captured(ast: ShaderAST, declarations: Sequence[Declaration], fragments: Sequence[ShaderFile],
             asts: Mapping[Path, ShaderAST]) -> frozenset[str]:
    """The outputs transform feedback captures, for a stage that feeds ``fragments``: those with
    an xfb_ layout, and those written on a path without gl_Position where another path writes
    it (two passes) or where the fragment stages are placeholders."""
    marked = frozenset(xfb_captured(declarations))
    if not fragments:
        return marked
    unpositioned, positioned = unpositioned_writes(ast)
    if positioned or all(placeholder(f, asts.get(f.path)) for f in fragments):
        return marked | unpositioned
    return marked


def placeholder(fragment: ShaderFile, ast: ShaderAST | None) -> bool:
    """A fragment shader that takes nothing from rasterization: no input, no gl_FragCoord (GL ES
    needs one to link a transform feedback program; some desktop hosts link one too)."""
    if stage_interface(fragment.declarations, Stage.FRAGMENT, "in"):
        return False
    return ast is None or not RASTER_INPUTS & used_names(ast)


def _merge(*states: State) -> State:
    merged: State = {}
    for state in states:
        for positioned, names in state.items():
            merged[positioned] = merged.get(positioned, frozenset()) | names
    return merged


class _Walk:
    """(the states falling through, the states at a ``return``) of statements, two states per
    path set: gl_Position written or not, with the union of what such paths wrote."""

    def __init__(self, ast: ShaderAST) -> None:
        self.ast = ast

    def block(self, statements: Iterable[Node], state: State,
              calling: frozenset[str]) -> tuple[State, State]:
        returned: State = {}
        for statement in statements:
            if not state:
                break
            state, more = self.statement(statement, state, calling)
            returned = _merge(returned, more)
        return state, returned

    def statement(self, node: Node, state: State, calling: frozenset[str]) -> tuple[State, State]:
        op = node.op
        if node.text == "Sequence":
            return self.block(node.children, state, calling)
        if op == "Kill":
            return {}, {}
        if op.startswith("Return"):
            return {}, self.write(state, node)
        if op == "Test condition and select" and node.type.endswith("void"):
            condition = node.label("Condition")
            state = self.write(state, condition) if condition is not None else state
            falls, returns = [], []
            for arm in (node.label("true case"), node.label("false case")):
                fall, returned = self.statement(arm, state, calling) if arm is not None else (state, {})
                falls.append(fall)
                returns.append(returned)
            return _merge(*falls), _merge(*returns)
        if op.startswith("Loop") or op == "switch":
            fall, returned = self.block(node.children, state, calling)
            return _merge(state, fall), returned
        if op == "Function Call" and node.argument in self.ast.functions and node.argument not in calling:
            body = self.ast.body(self.ast.functions[node.argument])
            state = self.write_arguments(state, node)
            if body is None:
                return state, {}
            fall, returned = self.block(body.children, state, calling | {node.argument})
            return _merge(fall, returned), {}
        return self.write(state, node), {}

    def write(self, state: State, node: Node) -> State:
        names = frozenset(written(self.ast, node))
        if not names:
            return state
        return _merge(*({positioned or POSITION in names: done | names}
                        for positioned, done in state.items()))

    def write_arguments(self, state: State, call: Node) -> State:
        for argument in call.children:
            state = self.write(state, argument)
        return state
