"""Fragment outputs: a fragment shader that writes both gl_FragColor and gl_FragData (SL511).

GLSL 1.10 section 7.2 (and every later specification that has both, 4.60's compatibility
profile included): "If a shader statically assigns a value to gl_FragColor, it may not assign a
value to any element of gl_FragData." glslang 13.1.1 compiles such a shader; Mesa rejects it.
"""
from __future__ import annotations

from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.ast import Node
from shaderlab.glsl.stages import Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.writes import assigned_root, written

FRAG_COLOR = "gl_FragColor"
FRAG_DATA = "gl_FragData"


class FragColorAndFragData(AstRule):
    code = "SL511"
    name = "fragcolor-and-fragdata"
    severity = Severity.ERROR
    summary = "a fragment shader assigns both gl_FragColor and gl_FragData, which GLSL forbids"
    assumes = ("GLSL 1.10-1.50 and the compatibility profile (section 7.2): a shader that statically "
               "assigns gl_FragColor may not assign any element of gl_FragData, and the other way "
               "round. Static: an assignment anywhere in the file's functions counts, taken or not. "
               "Only one file is judged (a program linking two fragment shader objects, one writing "
               "each, is not seen)")
    precision = ("no finding on the 12-repository corpus; on glslang's 178 compile tests one, "
                 "330comp.frag, which glslang's own linker rejects for it ('Cannot use both "
                 "gl_FragColor and gl_FragData') while the suite counts compile errors only; the "
                 "GLSL 1.10/1.20 conformance cases that write both are found "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 110\nuniform bool mrt;\nvoid main() {\n    if (mrt)\n"
                   "        gl_FragData[0] = vec4(1.0);\n    else\n        gl_FragColor = vec4(1.0);\n}\n")
    good_example = ("#version 110\nvoid main() {\n    gl_FragData[0] = vec4(1.0);\n"
                    "    gl_FragData[1] = vec4(0.5);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        assert context.ast is not None
        if context.file.stage is not Stage.FRAGMENT:
            return []
        functions = context.ast.functions.values()
        names = set().union(*(written(context.ast, f) for f in functions))
        if FRAG_COLOR not in names or FRAG_DATA not in names:
            return []
        line = first_write(functions, FRAG_DATA)
        return [self.diagnostic(context, line, "this shader assigns both gl_FragColor and gl_FragData: "
                                "GLSL allows one or the other (section 7.2); write gl_FragData[0] "
                                "instead of gl_FragColor", FRAG_DATA)]


def first_write(functions: Iterable[Node], name: str) -> int | None:
    """The first line assigning ``name`` (None when only a callee's out parameter does)."""
    lines = [node.line for function in functions for node in function.walk()
             if node.line is not None and node.op.endswith(("child to first child", "child into first child"))
             and node.children and assigned_root(node.children[0]) == name]
    return min(lines, default=None)


RULES = (FragColorAndFragData(),)
