"""Interface array sizes that GLSL 1.50 fixes at compile time and glslang 13.1.1 lets through
(SL611, SL612).

Both are errors of the specification's own wording, checked only where it leaves no doubt:
literal sizes, desktop GLSL from 1.50, and the stages and blocks the sentence names.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.preprocess import active_text
from shaderlab.glsl.scan import Declaration, Token, tokenize
from shaderlab.glsl.stages import Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.portability import file_version

# GLSL 1.50 section 4.3.8.1: the input primitives and the size they give each input array.
PRIMITIVE_SIZES = {"points": 1, "lines": 2, "lines_adjacency": 4, "triangles": 3, "triangles_adjacency": 6}
FIRST_VERSION = 150  # geometry shaders and interface blocks
# Tessellation (GLSL 4.00) sizes its blocks by layouts of its own; 3.30 words the rule as 1.50 does.
LAST_UNSIZED_BLOCK_VERSION = 330


def _desktop_version(context: FileContext) -> int | None:
    version = file_version(context)
    return None if version is None or version.is_es else version.number


def input_layouts(text: str) -> list[tuple[int, list[str]]]:
    """Each ``layout(...) in;`` of the preprocessed text: (line, its identifiers, lowercased,
    without ``= value``)."""
    tokens = tokenize(active_text(text).text)
    found: list[tuple[int, list[str]]] = []
    for index, token in enumerate(tokens):
        if token.text != "layout" or index + 1 >= len(tokens) or tokens[index + 1].text != "(":
            continue
        close = _closing(tokens, index + 1)
        if close is None or close + 2 >= len(tokens):
            continue
        if tokens[close + 1].text == "in" and tokens[close + 2].text == ";":
            found.append((token.line, _identifiers(tokens[index + 2:close])))
    return found


def _closing(tokens: Sequence[Token], opening: int) -> int | None:
    depth = 0
    for index in range(opening, len(tokens)):
        depth += {"(": 1, ")": -1}.get(tokens[index].text, 0)
        if depth == 0:
            return index
    return None


def _identifiers(inside: Sequence[Token]) -> list[str]:
    names: list[str] = []
    expect_name = True
    for token in inside:
        if token.text == ",":
            expect_name = True
        elif expect_name and token.kind == "ident":
            names.append(token.text.lower())
            expect_name = False
    return names


def _sized_inputs(declarations: Iterable[Declaration]) -> list[tuple[Declaration, int]]:
    """The geometry inputs (variables and block instances) whose array size is a literal."""
    return [(d, int(d.array_size)) for d in declarations
            if d.storage == "in" and d.array_size is not None and d.array_size.isdigit()]


class GeometryInputSize(AstRule):
    code = "SL611"
    name = "geometry-input-size"
    severity = Severity.ERROR
    needs_ast = False
    example_stage = Stage.GEOMETRY
    summary = ("a geometry shader's input layout names two primitives, or its input arrays' sizes disagree "
               "with each other or with the input layout")
    assumes = ("desktop GLSL 1.50 or later, section 4.3.8.1: a geometry input layout takes one primitive, and "
               "it is a compile-time error if a layout's array size does not match any array size declared "
               "for an input in the same shader (inputs of sizes 2 and 3 are the specification's own example). "
               "Only literal sizes are compared; glslang 13.1.1 catches a size that contradicts the layout, "
               "not two layouts' primitives in one declaration nor two inputs that disagree")
    precision = "no finding on the 1453-file corpus nor on glslang's valid compile tests"
    bad_example = ("#version 150\nlayout(points, max_vertices = 1) out;\nin vec4 a[2];\nin vec4 b[3];\n"
                   "void main() {\n    gl_Position = a[0] + b[0];\n    EmitVertex();\n}\n")
    good_example = ("#version 150\nlayout(lines) in;\nlayout(points, max_vertices = 1) out;\nin vec4 a[2];\n"
                    "in vec4 b[];\nvoid main() {\n    gl_Position = a[0] + b[1];\n    EmitVertex();\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        version = _desktop_version(context)
        if context.file.stage is not Stage.GEOMETRY or version is None or version < FIRST_VERSION:
            return []
        found: list[Diagnostic] = []
        size = None
        for line, names in input_layouts(context.file.text):
            primitives = [n for n in names if n in PRIMITIVE_SIZES]
            if len(primitives) > 1:
                found.append(self.diagnostic(context, line, f"one input layout names {len(primitives)} "
                                             f"primitives ({', '.join(primitives)}): it takes one (GLSL 1.50 "
                                             "section 4.3.8.1); keep the primitive this shader receives",
                                             "layout"))
            elif primitives and size is None:
                size = (PRIMITIVE_SIZES[primitives[0]], f"the input layout '{primitives[0]}' gives the inputs")
        sized = _sized_inputs(context.file.declarations)
        if size is None and sized:
            size = (sized[0][1], f"input '{sized[0][0].name}' has")
        for declaration, count in sized:
            if size is not None and count != size[0]:
                found.append(self.diagnostic(
                    context, declaration.line, f"geometry input '{declaration.name}' has {count} elements, but "
                    f"{size[1]} {size[0]} (GLSL 1.50 section 4.3.8.1: the sizes must match); "
                    f"declare it '{declaration.name}[]' to take the layout's size", declaration.name))
        return found


class UnsizedBlockArray(AstRule):
    code = "SL612"
    name = "unsized-block-array"
    severity = Severity.ERROR
    needs_ast = False
    summary = "an array of interface blocks without a size, other than a geometry shader's input block"
    assumes = ("desktop GLSL 1.50 to 3.30, section 4.3.7: geometry shader input blocks are sized by the input "
               "layout, all other input and output block arrays, and uniform block arrays, must specify an "
               "array size. Later versions add tessellation blocks with sizes of their own, so they are not "
               "checked; glslang 13.1.1 accepts such a block")
    precision = "no finding on the 1453-file corpus nor on glslang's valid compile tests"
    bad_example = ("#version 150\nuniform Transform {\n    mat4 m;\n} transforms[];\nout vec4 color;\n"
                   "void main() {\n    color = transforms[0].m[0];\n}\n")
    good_example = ("#version 150\nuniform Transform {\n    mat4 m;\n} transforms[2];\nout vec4 color;\n"
                    "void main() {\n    color = transforms[0].m[0];\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        version = _desktop_version(context)
        if version is None or not FIRST_VERSION <= version <= LAST_UNSIZED_BLOCK_VERSION:
            return []
        stage = context.file.stage
        if stage not in (Stage.VERTEX, Stage.GEOMETRY, Stage.FRAGMENT):
            return []
        return [self.diagnostic(context, d.line, f"the block array '{d.name}' ({d.storage} {d.type_name}) has no "
                                f"size: only geometry shader input blocks may leave it out (GLSL 1.50 section "
                                f"4.3.7); give it one, '{d.name}[N]'", d.name)
                for d in context.file.declarations
                if d.is_block and d.array_size == "" and d.name
                and not (stage is Stage.GEOMETRY and d.direction(stage) == "in")]


RULES = (GeometryInputSize(), UnsizedBlockArray())
