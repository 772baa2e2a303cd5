"""A fragment shader that writes gl_FragColor or gl_FragData and a declared output (SL614), an
error of GLSL 1.30 to 1.50 that glslang 13.1.1 accepts.

GLSL 1.30 to 1.50 section 7.2: if a shader statically assigns a user-declared fragment output,
it may not assign gl_FragColor or gl_FragData (one or the other, SL511).
"""
from __future__ import annotations

from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.fragment_outputs import FRAG_COLOR, FRAG_DATA, first_write
from shaderlab.lint.rules.old_versions import desktop_version
from shaderlab.lint.rules.writes import written

FIRST_VERSION, LAST_VERSION = 130, 150


class BuiltInAndDeclaredOutput(AstRule):
    code = "SL614"
    name = "builtin-and-declared-output"
    severity = Severity.ERROR
    summary = "a fragment shader assigns gl_FragColor or gl_FragData and a declared output"
    assumes = ("GLSL 1.30-1.50 section 7.2: a shader that statically assigns a user-declared output may "
               "not assign gl_FragColor or gl_FragData. Static: an assignment anywhere in the file's "
               "functions counts, taken or not. Only one file is judged")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 150\nout vec4 color;\nvoid main() {\n    gl_FragColor = vec4(1.0);\n"
                   "    color = vec4(0.0);\n}\n")
    good_example = "#version 150\nout vec4 color;\nvoid main() {\n    color = vec4(1.0);\n}\n"

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        assert context.ast is not None
        version = desktop_version(context)
        if context.file.stage is not Stage.FRAGMENT or version is None or not FIRST_VERSION <= version <= LAST_VERSION:
            return []
        functions = context.ast.functions.values()
        names = set().union(*(written(context.ast, f) for f in functions))
        outputs = {d.name for d in context.file.declarations if d.storage == "out" and not d.is_block}
        declared = sorted(names & outputs)
        built_in = next((n for n in (FRAG_COLOR, FRAG_DATA) if n in names), None)
        if not declared or built_in is None:
            return []
        return [self.diagnostic(context, first_write(functions, built_in),
                                f"this shader assigns {built_in} and its declared output '{declared[0]}': "
                                "GLSL allows one or the other (section 7.2); write the declared output only",
                                built_in)]


RULES = (BuiltInAndDeclaredOutput(),)
