"""The one declaration parser (shaderlab.glsl.declarations over shaderlab.glsl.scan): hand-written
expectations for tricky shaders, and glslang's own reading of every shader in the repository."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from declarations_oracle import compiled_asts, differences, linker_objects

from shaderlab.compile import declare, find_compiler
from shaderlab.errors import UsageError
from shaderlab.execute.bind import StageBinding
from shaderlab.execute.context import ExecutionError
from shaderlab.execute.job import ExecuteJob, execute_job
from shaderlab.execute.passthrough import fragment_inputs
from shaderlab.glsl.declarations import MAX_FLATTENED, Declarations, declarations_of
from shaderlab.glsl.preprocess import active_text, evaluate
from shaderlab.glsl.scan import MAX_EXPANDED_TOKENS, scan
from shaderlab.glsl.stages import SHADER_EXTENSIONS, Stage, detect_stage
from shaderlab.glsl.static_use import static_use
from shaderlab.glsl.types import Variable, type_from_name

ROOT = Path(__file__).resolve().parent.parent


def _var(name: str, type_name: str | None, size: int = 1, location: int | None = None,
         interpolation: str | None = None) -> Variable:
    return Variable(name, type_from_name(type_name) if type_name else None, size, location, interpolation)


def _table(variables: dict[str, Variable]) -> list[tuple[str, str | None, int, int | None, str | None]]:
    return [(v.name, v.type.name if v.type else None, v.array_size, v.location, v.interpolation)
            for v in variables.values()]


STRUCTS = """#version 330 core
#define LIGHTS 2
const int SAMPLES = LIGHTS * 2 + 1;
struct Light { vec3 position; vec3 color[2]; };
struct Material { Light rim; float shininess; };
uniform Light lights[LIGHTS];
uniform Material material;
uniform float weights[SAMPLES], exposure;
uniform mat3x2 skew;
uniform sampler2D albedo;
uniform struct { vec4 tint; } fog;
uniform float unused;
out vec4 fragColor;
void main() { fragColor = vec4(lights[0].position + material.rim.color[1], weights[0]); }
"""


def test_structs_arrays_of_structs_and_sizes_from_macros_and_constants() -> None:
    declared = declarations_of(STRUCTS, Stage.FRAGMENT)
    assert _table(declared.uniforms) == [
        ("lights[0].position", "vec3", 1, None, None), ("lights[0].color[0]", "vec3", 1, None, None),
        ("lights[0].color[1]", "vec3", 1, None, None), ("lights[1].position", "vec3", 1, None, None),
        ("lights[1].color[0]", "vec3", 1, None, None), ("lights[1].color[1]", "vec3", 1, None, None),
        ("material.rim.position", "vec3", 1, None, None), ("material.rim.color[0]", "vec3", 1, None, None),
        ("material.rim.color[1]", "vec3", 1, None, None), ("material.shininess", "float", 1, None, None),
        *[(f"weights[{i}]", "float", 1, None, None) for i in range(5)],
        ("exposure", "float", 1, None, None), ("skew", "mat3x2", 1, None, None),
        ("albedo", "sampler2D", 1, None, None), ("fog.tint", "vec4", 1, None, None),
        ("unused", "float", 1, None, None),
    ]
    assert _table(declared.outputs) == [("fragColor", "vec4", 1, None, None)]


INTERFACE = """#version 410 core
#define COLOR_AT 2
layout(location = 0) in vec3 position;
layout(location = COLOR_AT) flat in ivec2 cell;
noperspective in vec2 screen;
smooth in vec3 normal[3];
in VertexData { vec3 tangent; } vs_in;
uniform Transforms { mat4 model; } transforms;
uniform Lights { vec3 direction; };
layout(location = 1) out vec4 bright;
#if __VERSION__ >= 400 && !defined(GL_ES)
out vec4 modern;
#else
out vec4 legacy;
#endif
#ifdef NEVER_DEFINED
uniform float hidden;
#endif
/*
#if 0
*/
uniform float afterComment;
void main() { bright = vec4(position, 1.0); modern = vec4(normal[0], screen.x); }
"""


def test_locations_interpolation_blocks_and_conditionals() -> None:
    declared = declarations_of(INTERFACE, Stage.FRAGMENT)
    assert _table(declared.inputs) == [
        ("position", "vec3", 1, 0, None), ("cell", "ivec2", 1, 2, "flat"),
        ("screen", "vec2", 1, None, "noperspective"), ("normal", "vec3", 3, None, None),
    ]
    assert _table(declared.outputs) == [("bright", "vec4", 1, 1, None), ("modern", "vec4", 1, None, None)]
    assert _table(declared.uniforms) == [("afterComment", "float", 1, None, None)]  # blocks are not bound


def test_implicit_sizes_of_per_vertex_arrays() -> None:
    geometry = "#version 330\nlayout(triangles_adjacency) in;\nin vec3 normal[];\nvoid main() {}\n"
    assert _table(declarations_of(geometry, Stage.GEOMETRY).inputs) == [("normal", "vec3", 6, None, None)]
    control = "#version 410\nlayout(vertices = 4) out;\nin vec3 p[];\nout vec3 q[];\nvoid main() {}\n"
    declared = declarations_of(control, Stage.TESS_CONTROL)
    assert (_table(declared.inputs), _table(declared.outputs)) == (
        [("p", "vec3", 32, None, None)], [("q", "vec3", 4, None, None)])


def test_legacy_spellings_resolve_by_stage() -> None:
    text = "attribute vec3 a;\nvarying vec2 uv;\nvoid main() {}\n"
    vertex = declarations_of(text, Stage.VERTEX)
    assert (list(vertex.inputs), list(vertex.outputs)) == (["a"], ["uv"])
    fragment = declarations_of("varying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0, 1); }\n", Stage.FRAGMENT)
    assert (list(fragment.inputs), list(fragment.outputs)) == (["uv"], [])


def test_used_comes_from_the_ast_and_unused_uniforms_stay_declared(tmp_path: Path) -> None:
    path = tmp_path / "s.frag"
    path.write_text(STRUCTS)
    declared = declare(find_compiler(), Stage.FRAGMENT, path)
    assert {"lights", "material", "weights", "fragColor"} <= declared.used
    assert not {"unused", "exposure", "skew", "albedo", "fog"} & declared.used
    assert "unused" in declared.uniforms


def test_declare_applies_the_project_defines(tmp_path: Path) -> None:
    path = tmp_path / "d.frag"
    path.write_text("#version 330\nuniform float w[N];\nout vec4 c;\nvoid main() { c = vec4(w[0]); }\n")
    declared = declare(find_compiler(), Stage.FRAGMENT, path, {path: ["-DN=3"]})
    assert list(declared.uniforms) == ["w[0]", "w[1]", "w[2]"]


def test_static_use_reads_symbols_above_the_linker_objects() -> None:
    ast = ("s.frag\nShader version: 330\n0:3  Function Definition: main( ( global void)\n"
           "0:4      move second child to first child ( temp 4-component vector of float)\n"
           "0:4        'c' ( out 4-component vector of float)\n"
           "0:4        'w' ( uniform float)\n0:?   Linker Objects\n0:?     'unused' ( uniform float)\n")
    assert static_use(ast) == {"c", "w"}


@pytest.mark.parametrize(("expression", "value"), [
    ("2 + 3 * 4", 14), ("(2 + 3) * 4", 20), ("-7 / 2", -3), ("-7 % 2", -1), ("1 << 4 | 1", 17),
    ("N * 2", 6), ("defined(N) && N > 2", None), ("0x10", 16), ("010", 8), ("1 ? 4 : 5", 4),
    ("1 << 100000", None), ("1 / 0", None), ("M", None), ("vec3(1)", None),
])
def test_integer_expressions(expression: str, value: int | None) -> None:
    assert evaluate(expression, {"N": "3"}) == value


def test_conditionals_keep_lines_and_columns() -> None:
    text = "#define A 1\n#if A\nkept;\n#elif 1\ndropped;\n#else\nalso dropped;\n#endif\n  tail;\n"
    active = active_text(text)
    assert active.text.splitlines() == ["", "", "kept;", "", "", "", "", "", "  tail;"]
    assert active.macros["A"] == "1"


def test_a_macro_bomb_stays_bounded() -> None:
    text = (ROOT / "tests/spec_cases/macro_bomb/macro_bomb.frag").read_text()
    scanned = scan(text)
    assert [d.name for d in scanned.declarations] == ["fragColor"]
    bomb = "#define A0 x+x+x+x+x+x+x+x+x+x\n" + "".join(
        f"#define A{i} " + "+".join([f"A{i - 1}"] * 10) + "\n" for i in range(1, 7))
    assert evaluate("A6", active_text(bomb).macros, defined=True) is None
    [u] = scan(bomb + "uniform float u[A6];\n").declarations
    assert u.name == "u" and u.array_size is not None and len(u.array_size) <= 2 * MAX_EXPANDED_TOKENS


# glslang runs out of memory on it, as it is meant to: test_a_macro_bomb_stays_bounded reads it.
MACRO_BOMB = ROOT / "tests/spec_cases/macro_bomb"


def test_a_huge_array_of_structs_stays_bounded() -> None:
    text = "struct S { float f[65536]; };\nuniform S s[65536];\nuniform float after;\n"
    declared = declarations_of(text, Stage.FRAGMENT)
    assert len(declared.uniforms) == MAX_FLATTENED
    assert list(declared.uniforms)[-1] == "s[0].f[65535]"


def _repository_shaders() -> list[tuple[Stage, Path]]:
    found = []
    for folder in (ROOT / "shaders", ROOT / "tests"):
        for path in sorted(folder.rglob("*")):
            if path.is_file() and path.name.endswith(SHADER_EXTENSIONS) and path.parent != MACRO_BOMB:
                try:
                    found.append((detect_stage(path, path.read_text(errors="replace")), path))
                except UsageError:  # a file of no known stage (a lint case for that)
                    continue
    return found


def test_every_repository_shader_reads_as_glslang_resolves_it() -> None:
    files = _repository_shaders()
    texts = compiled_asts(find_compiler(), files)
    compared = 0
    problems: list[str] = []
    for (stage, path), text in zip(files, texts):
        if text is None:
            continue
        compared += 1
        source = declarations_of(path.read_text(encoding="utf-8", errors="replace"), stage, static_use(text))
        problems.extend(f"{path.relative_to(ROOT)}: {line}" for line in differences(source, linker_objects(text)))
    assert compared > 250
    assert problems == []


def test_the_oracle_sees_a_difference() -> None:
    """The differential test can fail: a size the source gets wrong shows."""
    glslang = Declarations({"w[0]": _var("w[0]", "float")}, {}, {})
    source = Declarations({"w": _var("w", "float")}, {}, {})
    assert differences(source, glslang) == [
        f"uniforms w[0]: source None glslang {glslang.uniforms['w[0]']}",
        f"uniforms w: source {source.uniforms['w']} glslang None"]


FRAGMENT = "#version 330\nflat in int id;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(float(id)); }\n"


def _fragment_job(feed: tuple[Variable, ...] | None) -> ExecuteJob:
    binding = StageBinding(Stage.FRAGMENT, {"id": np.array([[3], [5]], dtype=np.int32)}, (_var("id", "int", 1, None, "flat"),),
                           (_var("fragColor", "vec4"),), ({},), None, {}, ())
    return ExecuteJob("f.frag", FRAGMENT, binding, 2, feed)


def test_the_gpu_job_takes_its_declarations_from_the_parent(monkeypatch: pytest.MonkeyPatch) -> None:
    job = _fragment_job(None)
    feed = fragment_inputs(job.text, job.binding.inputs, job.binding.input_vars)
    assert feed == (_var("id", "int", 1, None, "flat"),)

    def no_parse(text: str) -> None:
        raise AssertionError("the GPU job parsed the shader's source")

    monkeypatch.setattr("shaderlab.glsl.scan.scan", no_parse)
    monkeypatch.setattr("shaderlab.execute.passthrough.scan_declarations", no_parse)
    outcome = execute_job(_fragment_job(feed))
    assert outcome.outputs["fragColor"][:, 0].tolist() == [3.0, 5.0]
    with pytest.raises(ExecutionError, match="a fragment job needs its inputs from the parent"):
        execute_job(job)
