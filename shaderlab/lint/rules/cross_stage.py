"""Interface checks beyond SL101/SL102: each stage against the one next to it (SL103, SL104) in
each program (vertex -> tessellation control -> tessellation evaluation -> geometry ->
fragment, absent stages skipped).

Inputs are matched to outputs as GLSL links them (shaderlab.glsl.scan: blocks by block name, loose
variables by location when both sides give one, else by name). A file in several programs
(a shared vertex shader) is judged against all of them.
"""
from __future__ import annotations

import re
from collections.abc import Iterable

from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.scan import Declaration
from shaderlab.glsl.stages import STAGE_LABEL, Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.files import PRE_RASTER, ShaderFile
from shaderlab.lint.interface import loose_feeding, stage_interface
from shaderlab.lint.rules import capture
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.writes import written


class InterpolationMismatch(AstRule):
    code = "SL103"
    name = "interpolation-mismatch"
    severity = Severity.ERROR
    summary = "a fragment input whose interpolation (flat, noperspective, smooth) differs from its vertex output"
    assumes = "GLSL before 4.40 and Mesa require matching interpolation qualifiers at link time"
    needs_ast = False  # the declarations say it all
    bad_example = ("#version 330 core\nflat in vec3 color;\nout vec4 c;\n"
                   "void main() {\n    c = vec4(color, 1.0);\n}\n")
    good_example = ("#version 330 core\nin vec3 color;\nout vec4 c;\n"
                    "void main() {\n    c = vec4(color, 1.0);\n}\n")
    partner = ("#version 330 core\nin vec3 p;\nout vec3 color;\n"
               "void main() {\n    color = p;\n    gl_Position = vec4(p, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        if context.file.stage is not Stage.FRAGMENT:
            return
        for producer in context.previous_stages():
            yield from self._against(context, producer)

    def _against(self, context: FileContext, producer: ShaderFile) -> Iterable[Diagnostic]:
        outputs = stage_interface(producer.declarations, producer.stage, "out")
        for wanted in stage_interface(context.file.declarations, Stage.FRAGMENT, "in"):
            source = None if wanted.is_block else loose_feeding(wanted, outputs)
            if source is None:
                continue
            ours, theirs = wanted.interpolation or "smooth", source.interpolation or "smooth"
            if ours != theirs:
                yield Diagnostic(str(context.file.path), wanted.line, wanted.column, self.code,
                                 self.severity,
                                 f"fragment input '{wanted.name}' is {ours} but "
                                 f"{STAGE_LABEL[producer.stage]} output '{source.name}' "
                                 f"({producer.path}:{source.line}) is {theirs}")


class UnreadOutput(AstRule):
    code = "SL104"
    name = "unread-vertex-output"
    severity = Severity.WARNING
    summary = ("a vertex (or tessellation, geometry) output that is written but that no input of "
               "the next stage receives, in any program the shader is in")
    assumes = ("the programs lint knows are the whole story (no other program reading the "
               "output); transform feedback captures what the shader marks: outputs with an "
               "xfb_buffer/xfb_offset layout, outputs written on a path through main() that "
               "never writes gl_Position where another path does (an update pass run with "
               "GL_RASTERIZER_DISCARD), and every output of a stage without gl_Position whose "
               "fragment stage takes no input. A program without a fragment stage is not judged")
    precision = ("on the 12-repository corpus (docs/rules-policy.md): 10 TP, 0 FP, 9 excluded "
                 "(one program of several fragment objects that the corpus lists apart)")
    example_stage = Stage.VERTEX
    bad_example = ("#version 330 core\nin vec3 p;\nout vec3 color;\nout vec3 extra;\n"
                   "void main() {\n    color = p;\n    extra = p;\n    gl_Position = vec4(p, 1.0);\n}\n")
    good_example = ("#version 330 core\nin vec3 p;\nout vec3 color;\n"
                    "void main() {\n    color = p;\n    gl_Position = vec4(p, 1.0);\n}\n")
    partner = ("#version 330 core\nin vec3 color;\nout vec4 c;\n"
               "void main() {\n    c = vec4(color, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        ast = context.ast
        stage = context.file.stage
        following = context.next_stages()
        if stage not in PRE_RASTER or not following or None in following or ast is None:
            return  # judged only where every program says which stage reads the outputs
        readers = list({id(f): f for f in following if f is not None}.values())
        inputs = [wanted for reader in readers
                  for wanted in stage_interface(reader.declarations, reader.stage, "in")
                  if not wanted.is_block]
        assigned = set().union(*(written(ast, f) for f in ast.functions.values()))
        fragments = [reader for reader in readers if reader.stage is Stage.FRAGMENT]
        captured = capture.captured(ast, context.file.declarations, fragments, context.asts)
        for output in stage_interface(context.file.declarations, stage, "out"):
            if output.is_block or output.name not in assigned or output.name in captured:
                continue
            if any(loose_feeding(wanted, [output]) is output for wanted in inputs):
                continue
            yield Diagnostic(str(context.file.path), output.line, output.column, self.code,
                             self.severity, f"{STAGE_LABEL[stage]} output '{output.name}' is "
                             f"written but {_no_reader(readers)} receives it")


_COMPONENT = re.compile(r"\bcomponent\s*=\s*\d+")
# The numerical type and bit width aliases must share: int and uint are both 32-bit integers.
_BASIC = (("dvec", "double"), ("dmat", "double"), ("double", "double"), ("ivec", "integer"),
          ("int", "integer"), ("uvec", "integer"), ("uint", "integer"), ("bvec", "bool"),
          ("bool", "bool"))
AUXILIARY = ("centroid", "sample", "patch")


def basic_type(type_name: str) -> str:
    """float for float, vec3, mat4; double for the doubles; integer for int, uint and their
    vectors; bool for bool; the name otherwise."""
    if type_name.startswith(("vec", "mat")) or type_name == "float":
        return "float"
    return next((basic for prefix, basic in _BASIC if type_name.startswith(prefix)), type_name)


class LocationAliasMismatch(AstRule):
    code = "SL105"
    name = "location-alias-mismatch"
    severity = Severity.ERROR
    summary = ("two inputs (or outputs) of one stage share a location through component "
               "qualifiers but differ in basic type, interpolation or auxiliary storage")
    assumes = ("GLSL 4.40 and ARB_enhanced_layouts: variables that share a location must have "
               "the same numerical type and bit width (float, double, or a 32-bit integer: int "
               "and uint may alias) and the same interpolation and "
               "auxiliary storage (centroid, sample, patch); newer glslang rejects this, 13.1.1 "
               "and Mesa accept it. Only variables outside blocks with a component qualifier")
    needs_ast = False
    precision = ("no finding on the 12-repository corpus (no component qualifier there); on "
                 "glslang's 178 compile tests it fails the 4 invalid files glslang 13.1.1 and "
                 "Mesa pass, and no valid one")
    bad_example = ("#version 440 core\nlayout(location = 1, component = 0) in float a;\n"
                   "layout(location = 1, component = 1) flat in int b;\nout vec4 c;\n"
                   "void main() {\n    c = vec4(a, float(b), 0.0, 1.0);\n}\n")
    good_example = ("#version 440 core\nlayout(location = 1, component = 0) in float a;\n"
                    "layout(location = 1, component = 1) in float b;\nout vec4 c;\n"
                    "void main() {\n    c = vec4(a, b, 0.0, 1.0);\n}\n")

    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        stage = context.file.stage
        for direction in ("in", "out"):
            shared: dict[int, Declaration] = {}
            for declaration in stage_interface(context.file.declarations, stage, direction):
                if declaration.is_block or declaration.location is None or \
                        not any(_COMPONENT.search(word) for word in declaration.qualifiers):
                    continue
                first = shared.setdefault(declaration.location, declaration)
                if first is not declaration and _alias_key(first) != _alias_key(declaration):
                    yield Diagnostic(str(context.file.path), declaration.line, declaration.column,
                                     self.code, self.severity,
                                     f"'{declaration.name}' shares location {declaration.location} "
                                     f"with '{first.name}' (line {first.line}) but not its "
                                     f"{_difference(first, declaration)}: aliases must have the same "
                                     "basic type, interpolation and auxiliary storage")


def _alias_key(declaration: Declaration) -> tuple[str, str, tuple[str, ...]]:
    return (basic_type(declaration.type_name), declaration.interpolation or "smooth",
            tuple(q for q in AUXILIARY if q in declaration.qualifiers))


def _difference(first: Declaration, other: Declaration) -> str:
    names = ("basic type", "interpolation", "auxiliary storage")
    return next(name for name, a, b in zip(names, _alias_key(first), _alias_key(other)) if a != b)


def _no_reader(readers: list[ShaderFile]) -> str:
    if len(readers) == 1:
        return f"no {STAGE_LABEL[readers[0].stage]} input of {readers[0].path}"
    return "no input of " + ", ".join(str(r.path) for r in readers) + " (its programs' next stages)"


RULES = (InterpolationMismatch(), UnreadOutput(), LocationAliasMismatch())
