"""Errors of GLSL 1.10 and 1.20 that glslang 13.1.1 accepts (SL512, SL513, read from the tokens
of the branches the preprocessor takes; SL515, from glslang's AST).

- SL512: ``centroid`` qualifies only ``varying`` in GLSL 1.20 (section 4.3.6, and its grammar:
  ``CENTROID VARYING``, ``INVARIANT CENTROID VARYING``); 1.10 has no ``centroid``.
- SL513: a GLSL 1.10 ``const`` initialized by a function call. 1.10 section 4.3.2: "Initializers
  for const declarations must be formed from literal values, other const variables (not
  including function call parameters), and expressions of these"; section 5.10 lists constructors
  but no function calls among constant expressions. GLSL 1.20 added built-in function calls.
- SL515: ``?:`` over arrays in GLSL 1.10. Section 5.9: the second and third expressions "can be
  of any type other than an array" (1.20 made arrays first-class and dropped the exception).
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence

from shaderlab.compile.options import speaks_es
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.preprocess import active_text
from shaderlab.glsl.scan import Token, tokenize
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.portability import file_version

# GLSL 1.10 section 5.4: the constructors (a structure's name is one too).
CONSTRUCTORS = frozenset({"float", "int", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4",
                          "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4"})


def desktop_version(context: FileContext) -> int | None:
    """The file's desktop GLSL version: its #version, or 110 without one unless it or a file of
    a program it is in speaks ES (glslang then reads the whole program as ES 1.00)."""
    version = file_version(context)
    if version is None:
        files = [context.file, *(f for program in context.programs for f in program.values())]
        return None if any(speaks_es(f.text.encode()) for f in files) else 110
    return None if version.is_es else version.number


def active_tokens(context: FileContext) -> list[Token]:
    """The tokens of the branches the preprocessor takes (lines keep their numbers)."""
    if "active tokens" not in context.memo:
        context.memo["active tokens"] = tokenize(active_text(context.file.text).text)
    return context.memo["active tokens"]  # type: ignore[return-value]


class CentroidWithoutVarying(AstRule):
    code = "SL512"
    name = "centroid-without-varying"
    severity = Severity.ERROR
    needs_ast = False
    summary = "centroid on a declaration that is not varying, in GLSL 1.20"
    assumes = ("GLSL 1.20 section 4.3.6 and its grammar: centroid comes only right before varying "
               "(centroid varying, invariant centroid varying); GLSL 1.30 adds centroid in and out. "
               "Only the branches the preprocessor takes count; a centroid a macro expands to is not seen")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = "#version 120\ncentroid uniform vec4 color;\nvoid main() {\n    gl_FragColor = color;\n}\n"
    good_example = "#version 120\ncentroid varying vec4 color;\nvoid main() {\n    gl_FragColor = color;\n}\n"

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        if desktop_version(context) != 120:
            return []
        tokens = active_tokens(context)
        return [self.diagnostic(context, token.line, f"'centroid' before '{following}': GLSL 1.20 allows "
                                "centroid only on a varying (section 4.3.6); write 'centroid varying' "
                                "or drop centroid", "centroid")
                for token, following in _pairs(tokens) if token.text == "centroid" and following != "varying"]


class ConstFromCall(AstRule):
    code = "SL513"
    name = "const-from-call-110"
    severity = Severity.ERROR
    needs_ast = False
    summary = "a GLSL 1.10 const initialized by a function call"
    assumes = ("GLSL 1.10 sections 4.3.2 and 5.10: a const initializer is formed from literals, other "
               "consts, operators and constructors; GLSL 1.20 added built-in function calls. A file "
               "without #version is GLSL 1.10 unless it speaks ES (GLSL ES 1.00 allows built-in calls). "
               "Only the branches the preprocessor takes count; a call a macro expands to is not seen")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 110\nvoid main() {\n    const float k = sqrt(2.0);\n"
                   "    gl_FragColor = vec4(k);\n}\n")
    good_example = ("#version 110\nvoid main() {\n    const float k = 1.41421356;\n"
                    "    gl_FragColor = vec4(k);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        if desktop_version(context) != 110:
            return []
        tokens = active_tokens(context)
        structs = {b.text for a, b in zip(tokens, tokens[1:]) if a.text == "struct" and b.kind == "ident"}
        found = []
        for index, token in enumerate(tokens):
            if token.text != "const":
                continue
            for call in _initializer_calls(tokens, index + 1):
                if call.text not in CONSTRUCTORS and call.text not in structs:
                    found.append(self.diagnostic(
                        context, call.line, f"'{call.text}(...)' initializes a const: GLSL 1.10 allows "
                        "only literals, consts, operators and constructors there (sections 4.3.2, 5.10; "
                        "1.20 adds built-in calls); drop const or write the value", call.text))
        return found


class TernaryOverArrays(AstRule):
    code = "SL515"
    name = "ternary-over-arrays-110"
    severity = Severity.ERROR
    summary = "a GLSL 1.10 ?: whose operands are arrays"
    assumes = ("GLSL 1.10 section 5.9: the second and third expressions of ?: can be of any type other "
               "than an array (a structure with array members is no array); GLSL 1.20 allows arrays. The "
               "type is glslang's, from its AST. A file without #version is GLSL 1.10 unless it speaks ES")
    precision = ("no finding on the 1453-file corpus nor on the valid files of the conformance suites "
                 "(benchmarks/conformance.md)")
    bad_example = ("#version 110\nuniform bool flag;\nuniform float a[2];\nuniform float b[2];\n"
                   "void main() {\n    gl_FragColor = vec4((flag ? a : b)[1]);\n}\n")
    good_example = ("#version 110\nuniform bool flag;\nuniform float a[2];\nuniform float b[2];\n"
                    "void main() {\n    gl_FragColor = vec4(flag ? a[1] : b[1]);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        assert context.ast is not None
        if desktop_version(context) != 110:
            return []
        roots = (*context.ast.functions.values(), *context.ast.globals_init)
        lines = sorted({node.line for root in roots for node in root.walk()
                        if node.text == SELECT and ARRAY in node.type.split("{", 1)[0] and node.line is not None})
        return [self.diagnostic(context, line, "?: over arrays: GLSL 1.10 allows any operand type but an "
                                "array (section 5.9); select the elements instead (c ? a[i] : b[i])")
                for line in lines]


SELECT = "Test condition and select"  # glslang's ?: (an if statement's type is void)
ARRAY = "-element array of"


def _pairs(tokens: Sequence[Token]) -> Iterable[tuple[Token, str]]:
    for index, token in enumerate(tokens):
        yield token, tokens[index + 1].text if index + 1 < len(tokens) else ""


def _initializer_calls(tokens: Sequence[Token], start: int) -> Iterable[Token]:
    """The names called in the initializers of the const declaration whose type begins at
    ``start`` (nothing for a const parameter, which has no initializer)."""
    depth, initializing = 0, False
    for index in range(start, len(tokens)):
        text = tokens[index].text
        if text in ("(", "["):
            depth += 1
        elif text in (")", "]"):
            depth -= 1
            if depth < 0:  # the end of a parameter list: a const parameter
                return
        elif depth == 0 and text in (";", "{", "}"):
            return
        elif depth == 0 and text == "=":
            initializing = True
        elif depth == 0 and text == ",":
            initializing = False
        if (initializing and tokens[index].kind == "ident" and index + 1 < len(tokens)
                and tokens[index + 1].text == "("):
            yield tokens[index]


RULES = (CentroidWithoutVarying(), ConstFromCall(), TernaryOverArrays())
