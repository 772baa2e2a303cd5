"""The in-process backend (shaderlab.compile.libglslang) against the process backend: identical
diagnostics on every shader the project ships or tests, selection, fallbacks, threads, isolation."""
from __future__ import annotations

import faulthandler
import os
import shutil
import signal
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import pytest

from shaderlab.compile import (
    Compiler,
    Program,
    ast_texts,
    check_shaders,
    compile_shaders,
    find_compiler,
    link_programs,
)
from shaderlab.compile import inprocess as glslang_batch
from shaderlab.compile.inprocess import check_in_process
from shaderlab.compile.libglslang import (
    in_background,
    isolated,
    library_next_to,
    load,
    run_parallel,
    wait_for_background,
)
from shaderlab.compile.process import check_with_processes
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError, ToolError
from shaderlab.glsl.stages import SHADER_EXTENSIONS, Stage
from shaderlab.lint.api import lint_paths
from shaderlab.lint.files import ShaderFile, group_programs, load_shader

Checked = dict[Path, list[Diagnostic]]
ROOT = Path(__file__).parent.parent
CORPORA = [ROOT / "shaders", ROOT / "tests" / "lint_cases", ROOT / "tests" / "student_shaders"]

VERTEX = """#version 330 core
layout(location = 0) in vec3 position;
out vec3 vColor;
void main() { vColor = position; gl_Position = vec4(position, 1.0); }
"""
FRAGMENT = """#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
"""
# Shaders where the C interface's parse of preprocessed text could differ from glslangValidator:
# preprocessor messages, macros, #line, errors before and after directives, no #version at all.
TRICKY: dict[str, str] = {
    "warn.vert": VERTEX.replace("core\n", "core\n#extension GL_FOO_bar : warn\n"),
    "warn.frag": FRAGMENT.replace("core\n", "core\n#extension GL_BAR_foo : warn\n"),
    "macro.vert": VERTEX.replace("core\n", "core\n#define POS position\n").replace("= position;", "= POS;"),
    "macro.frag": FRAGMENT.replace("core\n", "core\n#define TINT(c) vec4(c, 1.0)\n")
                          .replace("vec4(vColor, 1.0)", "TINT(vColor)"),
    "late.vert": VERTEX.replace("void main() {", "void main() { x;") + "#extension GL_FOO_late : warn\n",
    "late.frag": FRAGMENT,
    "error.vert": VERTEX + "#error this stage is not finished\n",
    "error.frag": FRAGMENT,
    "line.vert": VERTEX.replace("core\n", "core\n#line 40\n").replace("= position;", "= positio;"),
    "line.frag": FRAGMENT.replace("core\n", "core\n#pragma optimize(off)\n"),
    "noversion.vert": "attribute vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n",
    "noversion.frag": "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
    "mismatch.vert": VERTEX,
    "mismatch.frag": FRAGMENT.replace("in vec3 vColor;", "in vec4 vColor;").replace("vec4(vColor, 1.0)", "vColor"),
    "nomain.vert": VERTEX.replace("void main()", "void notmain()"),
    "nomain.frag": FRAGMENT,
    "geom.vert": VERTEX,
    "geom.geom": "#version 330 core\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
                 "in vec3 vColor[];\nout vec3 gColor;\nvoid main() {\n  for (int i = 0; i < 3; ++i) {\n"
                 "    gColor = vColor[i]; gl_Position = gl_in[i].gl_Position; EmitVertex();\n  }\n}\n",
    "geom.frag": FRAGMENT.replace("vColor", "gColor"),
    "versions.vert": VERTEX.replace("330 core", "410 core"),
    "versions.frag": FRAGMENT.replace("330 core", "300 es\nprecision mediump float;"),
    "halfbroken.vert": VERTEX.replace("= position;", "= position"),
    "halfbroken.frag": FRAGMENT.replace("core\n", "core\n#extension GL_ZAP : warn\n"),
}


@pytest.fixture(scope="module")
def process_compiler(library_compiler: Compiler) -> Compiler:
    return library_compiler._replace(library=None)


def shader_files(folders: list[Path]) -> list[ShaderFile]:
    files = []
    for folder in folders:
        for path in sorted(folder.rglob("*")):
            if path.is_file() and path.name.lower().endswith(SHADER_EXTENSIONS):
                try:
                    files.append(load_shader(path))
                except ShaderlabError:
                    continue  # binary, not UTF-8, unknown stage: lint never compiles these
    return files


def both(library: Compiler, process: Compiler, files: list[ShaderFile], link: bool = True) -> list[Program]:
    """Assert both backends agree; the programs the in-process backend left to processes."""
    singles, programs = group_programs(files) if link else (files, [])
    single_args = [(f.stage, f.path) for f in singles]
    program_args = [[(f.stage, f.path) for f in p] for p in programs]
    left: list[Program] = []

    def recording_fallback(compiler: Compiler, singles: Program, programs: Sequence[Program]) -> Checked:
        left.extend(programs)
        return check_with_processes(compiler, singles, programs)

    expected = check_with_processes(process, single_args, program_args)
    # In this process, unisolated: a crash in the library fails the test instead of falling back.
    assert check_in_process(library, single_args, program_args, isolate=False,
                            fallback=recording_fallback) == expected
    assert check_shaders(library, single_args, program_args) == expected  # the isolated path
    return left


def test_the_wheel_is_compiled_in_process(library_compiler: Compiler) -> None:
    assert library_compiler.library == library_next_to(library_compiler.path)
    assert library_compiler.library is not None
    assert library_compiler.backend == f"in-process ({library_compiler.library})"
    assert Path(library_compiler.library).name == "libglslang.so.13"


@pytest.mark.parametrize("folder", CORPORA, ids=lambda p: p.name)
def test_identical_diagnostics_on_the_project_shaders(
    library_compiler: Compiler, process_compiler: Compiler, folder: Path
) -> None:
    files = shader_files([folder])
    assert len(files) >= 5
    assert both(library_compiler, process_compiler, files) == []  # paired as lint pairs them
    both(library_compiler, process_compiler, files, link=False)  # and every file on its own


def test_identical_diagnostics_where_preprocessing_matters(
    library_compiler: Compiler, process_compiler: Compiler, tmp_path: Path
) -> None:
    for name, text in TRICKY.items():
        (tmp_path / name).write_text(text)
    files = shader_files([tmp_path])
    singles, programs = group_programs(files)
    assert (len(singles), len(programs)) == (0, 11)
    assert both(library_compiler, process_compiler, files) == []  # none needs the processes
    both(library_compiler, process_compiler, files, link=False)


def test_identical_lint_results(library_compiler: Compiler, process_compiler: Compiler) -> None:
    paths = [str(folder) for folder in CORPORA]
    by_library = lint_paths(paths, compiler=library_compiler)
    by_process = lint_paths(paths, compiler=process_compiler)
    assert by_library.diagnostics == by_process.diagnostics
    assert len(by_library.diagnostics) > 20


def test_a_preprocessor_warning_is_reported_once_in_a_linked_program(
    library_compiler: Compiler, tmp_path: Path
) -> None:
    vertex = tmp_path / "warn.vert"
    vertex.write_text(TRICKY["warn.vert"])
    fragment = tmp_path / "warn.frag"
    fragment.write_text(FRAGMENT)
    [result] = link_programs(library_compiler, [[(Stage.VERTEX, vertex), (Stage.FRAGMENT, fragment)]])
    assert result == {
        vertex: [Diagnostic(str(vertex), 2, None, "GL020", Severity.WARNING,
                            "'#extension': extension not supported: GL_FOO_bar", "glslang")],
        fragment: [],
    }


def test_link_errors_come_from_the_library(library_compiler: Compiler, tmp_path: Path) -> None:
    vertex = tmp_path / "m.vert"
    vertex.write_text(VERTEX)
    fragment = tmp_path / "m.frag"
    fragment.write_text(TRICKY["mismatch.frag"])
    [result] = link_programs(library_compiler, [[(Stage.VERTEX, vertex), (Stage.FRAGMENT, fragment)]])
    assert result == {vertex: [], fragment: [Diagnostic(
        str(fragment), None, None, "GL011", Severity.ERROR,
        'Linking vertex and fragment stages: Types must match: vertex stage: "vec3 vColor"; '
        'fragment stage: "vec4 vColor"', "glslang")]}


def test_an_unreadable_file_is_left_to_glslangvalidator(library_compiler: Compiler, tmp_path: Path) -> None:
    with pytest.raises(ToolError) as caught:
        check_shaders(library_compiler, [(Stage.FRAGMENT, tmp_path / "gone.frag")], [])
    assert str(caught.value).startswith("glslangValidator failed (exit code 1): ")


def test_threads_do_not_change_the_results(library_compiler: Compiler) -> None:
    glslang = load(library_compiler.library or "")
    sources = [(f.stage, f.text.encode()) for f in shader_files(CORPORA)]
    alone = [glslang.compile(stage, source) for stage, source in sources]
    assert run_parallel(lambda job: glslang.compile(*job), sources, 4) == alone
    assert sum(1 for ok, _ in alone if not ok) >= 5  # the corpus has failing files too


def test_run_parallel_keeps_order_and_raises_on_the_calling_thread() -> None:
    assert run_parallel(lambda n: n * n, list(range(50)), 3) == [n * n for n in range(50)]
    assert run_parallel(lambda n: n, [], 3) == []

    def fails_on_seven(n: int) -> int:
        if n == 7:
            raise ValueError("seven")
        return n

    with pytest.raises(ValueError, match="^seven$"):
        run_parallel(fails_on_seven, list(range(20)), 2)


def test_isolated_returns_the_childs_result_or_none_when_it_dies() -> None:
    assert isolated(lambda: [(True, "log"), None, ((False, "x"),), 3]) == [(True, "log"), None, ((False, "x"),), 3]

    def crash() -> None:
        faulthandler.disable()  # pytest's handler would print the child's stack
        os.kill(os.getpid(), signal.SIGSEGV)

    assert isolated(crash) is None


def test_a_fork_waits_for_the_background_and_its_failure_stays_quiet() -> None:
    import threading
    import time

    finished: list[str] = []

    def slow() -> None:
        time.sleep(0.2)
        finished.append("slow")

    def broken() -> None:
        raise OSError("the foreground meets this again and reports it")

    in_background(slow)
    in_background(broken)
    # isolated forks only once no other thread runs: in the child, the list shows the work done
    assert isolated(lambda: list(finished)) == ["slow"]
    assert threading.active_count() == 1


def test_warm_up_reads_the_named_files_only(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[list[bytes]] = []

    def prepare(compiler: Compiler, sources: Sequence[bytes], wait: bool = True) -> None:
        seen.append(list(sources))

    monkeypatch.setattr(glslang_batch, "prepare_symbol_tables", prepare)
    shader = tmp_path / "a.frag"
    shader.write_bytes(b"#version 450\nvoid main() {}\n")
    glslang_batch.warm_up(["--strict", str(tmp_path), str(shader), str(tmp_path / "missing.frag")])
    wait_for_background()
    assert seen == [[shader.read_bytes()]]
    monkeypatch.setenv("SHADERLAB_GLSLANG_BACKEND", "process")  # no library: nothing to warm
    glslang_batch.warm_up([str(shader)])
    monkeypatch.setenv("SHADERLAB_GLSLANG", str(tmp_path / "missing"))  # lint reports it later
    glslang_batch.warm_up([str(shader)])
    wait_for_background()
    assert len(seen) == 1


def test_process_backend_on_request(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SHADERLAB_GLSLANG_BACKEND", "process")
    compiler = find_compiler()
    assert (compiler.library, compiler.backend) == (None, "process")


def test_a_binary_outside_the_wheel_runs_as_a_process(library_compiler: Compiler, tmp_path: Path) -> None:
    # A copy of the wheel's layout under another prefix name: not the wheel, so not in-process.
    wheel = Path(library_compiler.path).resolve().parent.parent
    (tmp_path / "bin").mkdir()
    shutil.copy(wheel / "bin" / "glslangValidator", tmp_path / "bin")
    (tmp_path / "lib").symlink_to(wheel / "lib")
    assert library_next_to(str(tmp_path / "bin" / "glslangValidator")) is None


def test_in_process_checks_import_no_subprocess(tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text(FRAGMENT)
    script = (
        # Only what shaderlab imports counts: a site hook may have imported either at start-up.
        "import sys\nbefore = set(sys.modules)\nfrom pathlib import Path\n"
        "from shaderlab.compile import check_shaders, find_compiler\n"
        "from shaderlab.glsl.stages import Stage\n"
        f"result = check_shaders(find_compiler(), [(Stage.FRAGMENT, Path({str(shader)!r}))], [])\n"
        "print(list(result.values()), sorted(m for m in ('subprocess', 'tempfile') if m in set(sys.modules) - before))\n"
    )
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert run.stdout == "[[]] []\n"


def test_doctor_names_the_backend(library_compiler: Compiler, monkeypatch: pytest.MonkeyPatch) -> None:
    from shaderlab.commands.doctor import _compiler_lines

    lines, ok = _compiler_lines()
    assert ok and lines[2] == f"           backend in-process ({library_compiler.library})"
    monkeypatch.setenv("SHADERLAB_GLSLANG_BACKEND", "process")
    assert _compiler_lines()[0][2] == "           backend process"


def test_cli_imports_only_the_command_it_runs(tmp_path: Path) -> None:
    shader = tmp_path / "a.frag"
    shader.write_text(FRAGMENT)
    script = (
        "import sys\nfrom shaderlab.cli import COMMANDS, main\n"
        f"code = main(['lint', {str(shader)!r}])\n"
        "print(code, sorted(name for name, module in COMMANDS.items() if module in sys.modules))\n"
    )
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert run.stdout.splitlines()[-1] == "0 ['lint']"


def test_ast_texts_are_glslangvalidators(
    library_compiler: Compiler, process_compiler: Compiler, tmp_path: Path
) -> None:
    for name, text in TRICKY.items():
        (tmp_path / name).write_text(text)
    files = [(f.stage, f.path) for f in shader_files([*CORPORA, tmp_path])]
    expected = ast_texts(process_compiler, files)
    assert len(expected) == len(files) > 100
    assert glslang_batch.ast_texts(library_compiler, files, isolate=False) == expected  # compiled now
    singles, programs = group_programs(shader_files([*CORPORA, tmp_path]))
    check_shaders(library_compiler, [(f.stage, f.path) for f in singles],
                  [[(f.stage, f.path) for f in p] for p in programs])
    # The check made them all, but for noversion.vert: its program with an ES fragment shader
    # reads it as ES, so its own AST (GLSL 1.10) is made by ast_texts below.
    made = set(glslang_batch._ASTS.values())
    assert made < set(expected.values())
    assert [path.name for path, text in expected.items() if text not in made] == ["noversion.vert"]
    assert ast_texts(library_compiler, files) == expected


# A file without #version is GLSL 1.10 (the GLSL specification), unless it speaks ES.
VERSIONLESS = {
    "desktop.frag": "uniform float k;\nvoid main() { float x = k; gl_FragColor = vec4(x); }\n",
    "webgl.frag": "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
    "qualified.frag": "varying lowp vec4 c;\nvoid main() { gl_FragColor = c; }\n",
    "es_only.frag": "void main() { int i = 1; float f = i; gl_FragColor = vec4(f); }\n",
    # written for both: a desktop compiler skips the guarded precision statement (GL_ES is not
    # defined in GLSL 1.10), and gl_Color is a desktop built-in ES 1.00 lacks
    "guarded.frag": "#ifdef GL_ES\nprecision mediump float;\n#endif\nvoid main() { gl_FragColor = gl_Color; }\n",
    # an unconditional macro that stands for a precision qualifier speaks ES
    "macro.frag": "#define P mediump\nvarying P vec4 c;\nvoid main() { gl_FragColor = c; }\n",
}


@pytest.mark.parametrize("which", ["library", "process"])
def test_a_file_without_version_is_glsl_110_unless_it_speaks_es(
        which: str, library_compiler: Compiler, process_compiler: Compiler, tmp_path: Path) -> None:
    compiler = library_compiler if which == "library" else process_compiler
    for name, text in VERSIONLESS.items():
        (tmp_path / name).write_text(text)
    found = compile_shaders(compiler, [(Stage.FRAGMENT, tmp_path / name) for name in VERSIONLESS])
    messages = {path.name: [d.message for d in found[path]] for path in found}
    # glslangValidator alone would reject desktop.frag's float for its missing default precision
    assert messages["desktop.frag"] == messages["webgl.frag"] == messages["qualified.frag"] == []
    assert messages["guarded.frag"] == messages["macro.frag"] == []
    # GLSL 1.10 converts no int to float either
    assert messages["es_only.frag"] and "cannot convert" in messages["es_only.frag"][0]
