"""Lighting: the lecture's classic mistakes, found by the data-flow pass in shaderlab.lint.rules.flow.

Tuned on the seed's shaders (shaders/) and the student corpus (tests/student_shaders/), where
the correct ones come out clean, and measured on 1453 real shaders (docs/rules-policy.md). What
each rule takes for granted is in its ``assumes`` and message, what it gets wrong in ``precision``;
all five are heuristics, hence warnings.
"""
from __future__ import annotations

from collections.abc import Iterable

import shaderlab.lint.rules.flow as flow
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.glsl.stages import Stage
from shaderlab.lint.context import FileContext
from shaderlab.lint.rules.base import AstRule
from shaderlab.lint.rules.flow_values import Event

_CORPUS = "on the 12-repository corpus (docs/rules-policy.md): "
_WORDS = {flow.UNNORMALIZED: None, flow.POW_NEGATIVE: "pow", flow.UNCLAMPED_DIFFUSE: None,
          flow.NORMAL_TRANSLATED: None, flow.REFLECT_SIGN: "reflect"}


def flow_events(context: FileContext) -> list[Event]:
    """One data-flow pass per file, shared by the five lighting rules."""
    cached = context.memo.get("flow")
    if cached is None:
        ast = context.ast
        assert ast is not None
        vertex = context.ast_of(Stage.VERTEX) if context.file.stage is Stage.FRAGMENT else None
        toward = flow.vertex_output_toward(vertex) if vertex is not None else {}
        run = flow.FlowPass(ast, fragment=context.file.stage is Stage.FRAGMENT, input_toward=toward)
        run.run()
        cached = context.memo["flow"] = run.events
    return cached  # type: ignore[return-value]


class _FlowRule(AstRule):
    def find(self, context: FileContext) -> Iterable[Diagnostic]:
        for event in flow_events(context):
            if event.code == self.code:
                word = _WORDS.get(self.code)
                if self.code == flow.UNNORMALIZED:
                    word = event.message.split("'")[1].rsplit(".", 1)[-1]
                yield self.diagnostic(context, event.line, event.message, word)


_PHONG_HEAD = ("#version 330 core\nin vec3 varyingNormal;\nin vec3 varyingLightDir;\n"
               "in vec3 varyingVertPos;\nuniform vec3 kd;\nuniform float shininess;\nout vec4 color;\n"
               "void main() {\n")


class UnnormalizedInterpolant(_FlowRule):
    code = flow.UNNORMALIZED
    name = "unnormalized-interpolant"
    summary = "an interpolated normal or direction used in dot()/reflect() without normalize() in the fragment stage"
    assumes = ("a smooth 3-component float input is a direction or normal unless its name says "
               "position or colour; dot(v, v) (a squared length), v / length(v) and v * inversesqrt(dot(v, v)) "
               "are allowed; reflect()'s first argument only matters where the result's length does")
    precision = (_CORPUS + "25 TP, 4 FP (a ray direction whose length cancels out; voxel face normals "
                 "that every vertex of a face shares, so interpolation keeps them unit). Known "
                 "problems with no general fix: the vertex stage does not show that a face's "
                 "vertices share one table normal, and telling a length that cancels (p + d * t "
                 "with t divided by dot(n, d)) needs algebra over the whole expression")
    bad_example = _PHONG_HEAD + ("    vec3 L = normalize(varyingLightDir);\n"
                                 "    color = vec4(kd * max(dot(varyingNormal, L), 0.0), 1.0);\n}\n")
    good_example = _PHONG_HEAD + ("    vec3 N = normalize(varyingNormal);\n"
                                  "    vec3 L = normalize(varyingLightDir);\n"
                                  "    color = vec4(kd * max(dot(N, L), 0.0), 1.0);\n}\n")


class PowNegativeBase(_FlowRule):
    code = flow.POW_NEGATIVE
    name = "pow-negative-base"
    severity = Severity.WARNING
    summary = "pow(x, y) whose x comes from an unclamped dot product (undefined for x < 0, NaN on GPUs)"
    assumes = ("a dot product of two directions can be negative unless max/clamp/abs, 1.0 - x, a "
               "square, an offset by a term of unknown size (its sign is no longer the cosine's), or a guard (x > 0.0, x > cutoff, acos(x) < cutoff, an early continue/discard) "
               "says otherwise")
    precision = _CORPUS + ("no finding (1 debatable before a cosine offset by a term of "
                                   "unknown size stopped counting as a cosine: a PBR sum whose N.V "
                                   "may be negative at silhouettes); it no longer reports a squared "
                                   "difference (1 TP before, for the wrong reason). On the held-out "
                                   "corpus (benchmarks/lint_precision.md): 1 FP before, a "
                                   "Henyey-Greenstein phase 1 + g*g - 2*g*cos, which is >= 0")
    bad_example = _PHONG_HEAD + ("    vec3 N = normalize(varyingNormal);\n"
                                 "    vec3 L = normalize(varyingLightDir);\n"
                                 "    vec3 V = normalize(-varyingVertPos);\n"
                                 "    float s = pow(dot(reflect(-L, N), V), shininess);\n"
                                 "    color = vec4(kd * s, 1.0);\n}\n")
    good_example = bad_example.replace("pow(dot(reflect(-L, N), V), shininess)",
                                       "pow(max(dot(reflect(-L, N), V), 0.0), shininess)")


class UnclampedDiffuse(_FlowRule):
    code = flow.UNCLAMPED_DIFFUSE
    name = "unclamped-diffuse"
    summary = "an unclamped dot(N, L) scaling a colour (negative light on the unlit side)"
    assumes = ("only a dot of a normal with a light vector is N.L (a luma weight, a clip w or a "
               "path tracer's cosine is not); one scaling a vector that is not one of its own "
               "arguments scales a colour (2.0 * dot(N, L) * N, the reflection formula, is not flagged); "
               "the colour counts where it reaches an output, so a path that tests the dot's "
               "local (if (d > 0.02)) or replaces the colour drops it")
    precision = _CORPUS + ("1 TP, 0 FP (11 FP before N.L was required). On the held-out corpus "
                           "(benchmarks/lint_precision.md): 1 FP before the finding waited for "
                           "the colour to reach an output (a toon shader that overwrites it on "
                           "every path below its lowest band)")
    bad_example = _PHONG_HEAD + ("    vec3 N = normalize(varyingNormal);\n"
                                 "    vec3 L = normalize(varyingLightDir);\n"
                                 "    color = vec4(kd * dot(N, L), 1.0);\n}\n")
    good_example = bad_example.replace("kd * dot(N, L)", "kd * max(dot(N, L), 0.0)")


class TranslatedNormal(_FlowRule):
    code = flow.NORMAL_TRANSLATED
    name = "normal-translated"
    summary = "a normal extended with w = 1.0 and multiplied by a matrix with a translation"
    assumes = ("a normal is known by its data flow, else by its own name (*normal*, n, N), never by "
               "names upstream (position + normal * k is a position); a matrix named *norm*, "
               "*inverseTranspose* or with an IT suffix (worldIT), or transpose(inverse(m)), is the "
               "inverse transpose, whose translation only reaches .w")
    precision = _CORPUS + ("1 debatable (a normal deliberately projected as a point for a UV "
                           "offset); 8 FP before, all positions named after normals upstream. "
                           "On a second, held-out corpus of 16 repositories (benchmarks/"
                           "lint_precision.md): 1 FP before the IT suffix was read (worldIT)")
    example_stage = Stage.VERTEX
    bad_example = ("#version 330 core\nin vec3 vertPos;\nin vec3 vertNormal;\nuniform mat4 mv_matrix;\n"
                   "out vec3 n;\nvoid main() {\n    n = (mv_matrix * vec4(vertNormal, 1.0)).xyz;\n"
                   "    gl_Position = mv_matrix * vec4(vertPos, 1.0);\n}\n")
    good_example = bad_example.replace("vec4(vertNormal, 1.0)", "vec4(vertNormal, 0.0)")


class ReflectSign(_FlowRule):
    code = flow.REFLECT_SIGN
    name = "reflect-toward-light"
    severity = Severity.WARNING
    summary = "reflect(L, N) with L pointing toward the light (reflect wants the incident direction)"
    assumes = ("light vectors point from the surface to the light: light.position - P, or an "
               "input with 'light' in its name, as in the lecture; a uniform light *direction* may be "
               "the way the light travels, so its sign is unknown; -reflect(L, N) is reflect(-L, N)")
    precision = _CORPUS + "no finding (7 FP before: negated results, travel directions)"
    bad_example = _PHONG_HEAD + ("    vec3 N = normalize(varyingNormal);\n"
                                 "    vec3 L = normalize(varyingLightDir);\n"
                                 "    vec3 V = normalize(-varyingVertPos);\n"
                                 "    vec3 R = reflect(L, N);\n"
                                 "    color = vec4(kd * pow(max(dot(R, V), 0.0), shininess), 1.0);\n}\n")
    good_example = bad_example.replace("reflect(L, N)", "reflect(-L, N)")


RULES = (UnnormalizedInterpolant(), PowNegativeBase(), UnclampedDiffuse(), TranslatedNormal(),
              ReflectSign(),)
