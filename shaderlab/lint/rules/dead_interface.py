"""Dead interface: declared globals the code never uses, and outputs not written (SL301-SL305).

glslang's reflection (``-l -q``) lists only active variables; the declaration scanner
(shaderlab.glsl.scan, the one parser of declarations) has every declared one, and the AST's
function bodies show every use. Uses count statically (a use in a function main never calls
still counts): the rules flag what no code mentions at all.
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.ast import Node, ShaderAST
from shaderlab.glsl.scan import Declaration
from shaderlab.glsl.stages import STAGE_LABEL, Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.files import PRE_RASTER
from shaderlab.lint.interface import stage_interface
from shaderlab.lint.rules.base import AstRule, declaration_line
from shaderlab.lint.rules.capture import placeholder, xfb_captured
from shaderlab.lint.rules.writes import used_names, written


def declared(context: FileContext, storage: str) -> Iterator[Declaration]:
    """The file's global variables of ``storage`` ("in", "out", "uniform"; the old ``attribute``
    and ``varying`` spellings resolved for its stage), blocks and built-ins left out."""
    stage = context.file.stage
    for declaration in context.file.declarations:
        if declaration.is_block or not declaration.name or declaration.name.startswith("gl_"):
            continue
        if declaration.direction(stage) == storage:
            yield declaration


class _Unused(AstRule):
    storage = ""
    what = ""

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        ast = context.ast
        assert ast is not None
        used = used_names(ast) | self.used_elsewhere(context)
        for node in declared(context, self.storage):
            if node.name not in used:
                line, _ = declaration_line(context, node.name)
                yield self.diagnostic(context, line, f"{self.what} '{node.name}' is declared but "
                                      "never used", node.name)

    def used_elsewhere(self, context: FileContext) -> set[str]:
        return set()


class UnusedUniform(_Unused):
    code = "SL301"
    name = "unused-uniform"
    summary = ("a declared uniform that no stage of any program the shader is in uses (absent "
               "from reflection: setting it fails)")
    assumes = ("a use anywhere counts, even in a function main() never calls, and in any stage "
               "linked with the shader; uniform blocks are left alone (their members are used "
               "through the block)")
    storage = "uniform"
    what = "uniform"

    def used_elsewhere(self, context: FileContext) -> set[str]:
        """A uniform is the program's: a use in any stage linked with this file counts."""
        elsewhere: set[str] = set()
        for program in context.programs:
            for other in program.values():
                ast = context.asts.get(other.path) if other is not context.file else None
                if ast is not None:
                    elsewhere |= used_names(ast)
        return elsewhere
    bad_example = ("#version 330 core\nuniform vec4 tint;\nuniform float unused;\nout vec4 c;\n"
                   "void main() {\n    c = tint;\n}\n")
    good_example = "#version 330 core\nuniform vec4 tint;\nout vec4 c;\nvoid main() {\n    c = tint;\n}\n"


class UnusedInput(_Unused):
    code = "SL302"
    name = "unused-input"
    summary = "a declared vertex attribute (or geometry/tessellation input) the shader never reads"
    assumes = ("fragment inputs are left alone: declaring the whole varying set of a shared vertex "
               "shader is idiomatic (the seed's blinn_phong.frag does); SL104 covers the vertex side")
    storage = "in"
    what = "input"
    example_stage = Stage.VERTEX
    bad_example = ("#version 330 core\nin vec3 position;\nin vec3 normal;\n"
                   "void main() {\n    gl_Position = vec4(position, 1.0);\n}\n")
    good_example = ("#version 330 core\nin vec3 position;\n"
                    "void main() {\n    gl_Position = vec4(position, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        if context.file.stage is Stage.FRAGMENT:
            return []
        return super().find(context)


class UnusedOutput(_Unused):
    code = "SL303"
    name = "unwritten-output"
    summary = "a declared output the shader never writes"
    assumes = "a write anywhere counts, in any function (component writes like color.a too)"
    storage = "out"
    what = "output"
    bad_example = ("#version 330 core\nout vec4 color;\nout vec4 extra;\n"
                   "void main() {\n    color = vec4(1.0);\n}\n")
    good_example = "#version 330 core\nout vec4 color;\nvoid main() {\n    color = vec4(1.0);\n}\n"

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        ast = context.ast
        assert ast is not None
        done = set().union(*(written(ast, f) for f in ast.functions.values()))
        for node in declared(context, "out"):
            if node.name not in done:
                line, _ = declaration_line(context, node.name)
                yield self.diagnostic(context, line, f"output '{node.name}' is declared but never "
                                      "written", node.name)


class MissingPosition(AstRule):
    code = "SL304"
    name = "missing-gl-position"
    severity = Severity.ERROR
    summary = ("the last stage before the fragment stage (vertex, tessellation evaluation or "
               "geometry) never writes gl_Position, in a program that shows it is that stage")
    assumes = ("only a program with a fragment stage rasterizes: a shader linked with nothing, "
               "a vertex shader feeding tessellation or a geometry stage, and a program of "
               "vertex stages alone are not judged. A shader whose outputs transform feedback "
               "captures is not judged either: outputs with an xfb_ layout, or outputs beside "
               "a placeholder fragment stage that takes no input and no gl_FragCoord (GL ES "
               "needs one to link a transform feedback program)")
    precision = ("no finding on the 12-repository corpus (docs/rules-policy.md); its 7 "
                 "transform feedback programs and lone vertex shaders are not judged, and no "
                 "program with a fragment stage lacks gl_Position")
    example_stage = Stage.VERTEX
    bad_example = "#version 330 core\nin vec3 p;\nout vec3 q;\nvoid main() {\n    q = p;\n}\n"
    good_example = ("#version 330 core\nin vec3 p;\nout vec3 q;\nvoid main() {\n    q = p;\n"
                    "    gl_Position = vec4(p, 1.0);\n}\n")
    partner = ("#version 330 core\nin vec3 q;\nout vec4 c;\n"
               "void main() {\n    c = vec4(q, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        ast = context.ast
        assert ast is not None
        stage = context.file.stage
        if stage not in PRE_RASTER or ast.main is None or "gl_Position" in written(ast, ast.main):
            return
        fragments = list({id(f): f for f in context.next_stages()
                          if f is not None and f.stage is Stage.FRAGMENT}.values())
        if not fragments or xfb_captured(context.file.declarations):
            return
        main_writes = written(ast, ast.main)
        outputs = [o for o in stage_interface(context.file.declarations, stage, "out")
                   if o.name in main_writes]
        if outputs and all(placeholder(f, context.asts.get(f.path)) for f in fragments):
            return  # the outputs go to transform feedback; the fragment stage is a placeholder
        yield self.diagnostic(context, ast.main.line, f"the {STAGE_LABEL[stage]} shader never "
                              "writes gl_Position: nothing is rasterized where it should be", "main")


class Paths:
    """Which globals are written on every path through a function: (falls through, returns).

    ``fall`` is None when no path reaches the end (every path returned or discarded); ``exits``
    are the write sets at each ``return`` with the line it is on. A ``discard`` ends a path with
    nothing owed, a loop body may not run, and a ``switch`` is taken as writing nothing.
    """

    def __init__(self, ast: ShaderAST) -> None:
        self.ast = ast

    def block(self, statements: Iterable[Node], done: frozenset[str]) -> tuple[frozenset[str] | None,
                                                                              list[tuple[int | None, frozenset[str]]]]:
        exits: list[tuple[int | None, frozenset[str]]] = []
        current: frozenset[str] | None = done
        for statement in statements:
            if current is None:
                break
            current, more = self.statement(statement, current)
            exits.extend(more)
        return current, exits

    def statement(self, node: Node, done: frozenset[str]) -> tuple[frozenset[str] | None,
                                                                   list[tuple[int | None, frozenset[str]]]]:
        op = node.op
        if node.text == "Sequence":
            return self.block(node.children, done)
        if op == "Kill":
            return None, []
        if op.startswith("Return"):
            return None, [(node.line, done | self.expression(node))]
        if op == "Test condition and select" and node.type.endswith("void"):
            condition = node.label("Condition")
            done = done | (self.expression(condition) if condition is not None else frozenset())
            arms = [node.label("true case"), node.label("false case")]
            results = [self.statement(arm, done) if arm is not None else (done, []) for arm in arms]
            falls = [fall for fall, _ in results if fall is not None]
            fall = frozenset.intersection(*falls) if falls else None
            return fall, [exit for _, found in results for exit in found]
        if op.startswith("Loop"):
            body = node.label("Loop Body")
            _, exits = self.statement(body, done) if body is not None else (None, [])
            if op == "Loop with condition not tested first" and body is not None:
                fall, _ = self.statement(body, done)
                return (fall if fall is not None else done), exits
            return done, exits
        if op == "switch":
            return self.switch(node, done)
        return done | self.expression(node), []

    def switch(self, node: Node, done: frozenset[str]) -> tuple[frozenset[str] | None,
                                                                list[tuple[int | None, frozenset[str]]]]:
        """Every section must write (and a default must exist); a section that falls through
        into the next one is taken on its own, which can only miss writes, never invent them."""
        body = node.label("body")
        if body is None or len(node.children) < 2:
            return done, []
        sections: list[Node] = []
        has_default = False
        for item in body.children:
            if item.text == "default:":
                has_default = True
                sections.extend(item.children)
            elif not item.text.startswith("case:"):
                sections.append(item)
        results = [self.statement(section, done) for section in sections]
        exits = [exit for _, found in results for exit in found]
        falls = [fall for fall, _ in results if fall is not None]
        if not has_default or not falls:
            return done, exits
        return frozenset.intersection(*falls), exits

    def expression(self, node: Node) -> frozenset[str]:
        return frozenset(written(self.ast, node))


class OutputNotAlwaysWritten(AstRule):
    code = "SL305"
    name = "output-not-always-written"
    severity = Severity.WARNING
    summary = "a fragment output that some path through main() leaves unwritten (undefined colour)"
    assumes = "paths that discard owe nothing; a loop body may run zero times"
    bad_example = ("#version 330 core\nin float v;\nout vec4 color;\nvoid main() {\n"
                   "    if (v > 0.5) {\n        color = vec4(1.0);\n    }\n}\n")
    good_example = ("#version 330 core\nin float v;\nout vec4 color;\nvoid main() {\n"
                    "    if (v > 0.5) {\n        color = vec4(1.0);\n    } else {\n        discard;\n    }\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        ast = context.ast
        assert ast is not None
        main = ast.main
        body = ast.body(main) if main is not None else None
        if context.file.stage is not Stage.FRAGMENT or body is None:
            return
        fall, exits = Paths(ast).block(body.children, frozenset())
        ends = ([(None, fall)] if fall is not None else []) + exits
        anywhere = written(ast, main) if main is not None else set()
        outputs = [n.name for n in declared(context, "out")] + \
            [n for n in ("gl_FragColor", "gl_FragData") if n in anywhere]
        for name in outputs:
            if name not in anywhere:
                continue  # never written at all: SL303
            missing = [line for line, done in ends if name not in done]
            if not missing:
                continue
            where = (f"the return at line {missing[0]}" if missing[0] is not None
                     else "a path reaching the end of main()")
            line, _ = declaration_line(context, name)
            yield self.diagnostic(context, line or (main.line if main else None),
                                  f"output '{name}' is not written on every path through main() "
                                  f"({where} leaves it undefined)", name)


RULES = (UnusedUniform(), UnusedInput(), UnusedOutput(), MissingPosition(),
              OutputNotAlwaysWritten(),)
