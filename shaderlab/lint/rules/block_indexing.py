"""A uniform block array indexed by a non-constant expression (SL615), an error of GLSL 1.50 that
glslang 13.1.1 accepts.

GLSL 1.50 section 4.3.7: an array of uniform blocks may only be indexed with an integral constant
expression (GLSL 4.00 allows a dynamically uniform one). glslang folds constant indices into a
``direct index``; what it prints as ``indirect index`` of a uniform block array is not constant.
"""
from __future__ import annotations

from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.old_versions import desktop_version

VERSION = 150
INDIRECT = "indirect index"


class UniformBlockArrayVariableIndex(AstRule):
    code = "SL615"
    name = "uniform-block-array-variable-index"
    severity = Severity.ERROR
    summary = "a GLSL 1.50 uniform block array indexed by a non-constant expression"
    assumes = ("GLSL 1.50 section 4.3.7: indices into an array of uniform blocks must be integral constant "
               "expressions (1.40 has no block arrays, 4.00 allows dynamically uniform indices). Constant: "
               "what glslang folds (its AST's direct index)")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 150\nuniform int which;\nuniform Transform {\n    mat4 m;\n} transforms[4];\n"
                   "out vec4 color;\nvoid main() {\n    color = transforms[which].m[0];\n}\n")
    good_example = ("#version 150\nconst int which = 2;\nuniform Transform {\n    mat4 m;\n} transforms[4];\n"
                    "out vec4 color;\nvoid main() {\n    color = transforms[which].m[0] + transforms[1].m[0];\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        assert context.ast is not None
        if desktop_version(context) != VERSION:
            return []
        found = []
        for root in (*context.ast.functions.values(), *context.ast.globals_init):
            for node in root.walk():
                if node.op != INDIRECT or not node.children or node.children[0].name is None:
                    continue
                array = node.children[0]
                words = array.type.split("{", 1)[0].split()
                if "uniform" in words and array.type.split("{", 1)[0].endswith("array of block"):
                    found.append(self.diagnostic(
                        context, node.line, f"'{array.name}', an array of uniform blocks, indexed by a "
                        "non-constant expression: GLSL 1.50 wants an integral constant expression there "
                        "(section 4.3.7); index with a constant or use one block with an array member",
                        array.name))
        return found


RULES = (UniformBlockArrayVariableIndex(),)
