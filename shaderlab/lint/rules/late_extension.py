"""An ``#extension`` directive after code (SL514), an error of GLSL 1.10 to 1.50 that glslang
13.1.1 accepts.

GLSL 1.10 to 1.50 section 3.3: "If nothing is said, the granularity is a shader (that is, a
single compilation unit), and the extension directives must occur before any non-preprocessor
tokens." The extensions of that era say nothing else; Mesa rejects a directive after code.
"""
from __future__ import annotations

import re
from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.old_versions import active_tokens, desktop_version

FIRST_VERSION, LAST_VERSION = 110, 150
_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.DOTALL)
_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*(\w*)")
_OPENS = ("if", "ifdef", "ifndef")


class ExtensionAfterCode(AstRule):
    code = "SL514"
    name = "extension-after-code"
    severity = Severity.ERROR
    needs_ast = False
    summary = "an #extension directive after code, in GLSL 1.10 to 1.50"
    assumes = ("GLSL 1.10-1.50 section 3.3: the extension directives of a shader must come before any "
               "non-preprocessor token. Only directives outside #if blocks are judged, after the first "
               "token of the branches the preprocessor takes; GLSL ES and 3.30 and later are not")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 150\nout vec4 color;\n#extension GL_ARB_explicit_attrib_location : enable\n"
                   "void main() {\n    color = vec4(1.0);\n}\n")
    good_example = ("#version 150\n#extension GL_ARB_explicit_attrib_location : enable\nout vec4 color;\n"
                    "void main() {\n    color = vec4(1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        version = desktop_version(context)
        tokens = active_tokens(context)
        if version is None or not FIRST_VERSION <= version <= LAST_VERSION or not tokens:
            return []
        first = tokens[0]
        text = _COMMENT.sub(lambda m: "\n" * m.group().count("\n"), context.file.text)
        found, depth = [], 0
        for number, line in enumerate(text.split("\n"), start=1):
            directive = _DIRECTIVE.match(line)
            if directive is None:
                continue
            word = directive.group(1)
            if word in _OPENS:
                depth += 1
            elif word == "endif":
                depth = max(depth - 1, 0)
            elif word == "extension" and depth == 0 and number > first.line:
                found.append(self.diagnostic(
                    context, number, f"#extension after code (line {first.line}): GLSL "
                    f"{version // 100}.{version % 100:02d} wants extension directives before any "
                    "non-preprocessor token (section 3.3); move it up, after #version"))
        return found


RULES = (ExtensionAfterCode(),)
