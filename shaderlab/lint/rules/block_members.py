"""A block member declared with ``varying`` or ``attribute`` (SL613), an error of GLSL 1.50 that
glslang 13.1.1 accepts.

GLSL 1.50 section 4.3.7: a member's storage, if it has one, repeats its block's (``in``, ``out``
or ``uniform``); "declarations using the deprecated attribute and varying qualifiers are not
allowed" (``varying vec2 TexCoord2; // illegal, deprecated keywords don't get new uses``).
"""
from __future__ import annotations

from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule

DEPRECATED_STORAGE = ("varying", "attribute")


class DeprecatedStorageInBlock(AstRule):
    code = "SL613"
    name = "deprecated-storage-in-block"
    severity = Severity.ERROR
    needs_ast = False
    summary = "a member of an interface block declared with varying or attribute"
    assumes = ("GLSL 1.50 section 4.3.7 and every later version: a member's storage qualifier may only "
               "repeat the block's in, out or uniform, and the deprecated attribute and varying are not "
               "allowed; interface blocks begin with 1.50 (1.40's uniform blocks have uniform members "
               "only). glslang 13.1.1 accepts varying on a member of an in or out block; Mesa rejects it")
    precision = "no finding on the 1453-file corpus nor on glslang's valid compile tests"
    bad_example = ("#version 150\nin Material {\n    varying vec2 uv;\n};\nout vec4 color;\n"
                   "void main() {\n    color = vec4(uv, 0.0, 1.0);\n}\n")
    good_example = ("#version 150\nin Material {\n    in vec2 uv;\n};\nout vec4 color;\n"
                    "void main() {\n    color = vec4(uv, 0.0, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        found = []
        for block in context.file.declarations:
            for member in block.members or ():
                word = next((q for q in member.qualifiers if q in DEPRECATED_STORAGE), None)
                if word is not None:
                    found.append(self.diagnostic(
                        context, member.line, f"'{word}' on '{member.name}', a member of block "
                        f"'{block.type_name}': a member takes its block's storage ({block.storage}); "
                        f"write '{block.storage}' or nothing (GLSL 1.50 section 4.3.7)", word))
        return found


RULES = (DeprecatedStorageInBlock(),)
