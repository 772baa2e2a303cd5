"""The small project the lint cache tests and the run record tests lint: a linked pair with
findings, a broken file, a file with an #include, in every report format."""
from __future__ import annotations

from pathlib import Path

import pytest
from cli_helpers import lint

from shaderlab.compile.project import pyprojects_above
from shaderlab.lint import config as lint_config

VERTEX = """#version 330 core
layout(location = 0) in vec3 position;
out vec3 vNormal;
out vec3 vExtra;
void main() {
    vNormal = position;
    vExtra = position;
    gl_Position = vec4(position, 1.0);
}
"""
FRAGMENT = """#version 330 core
in vec3 vNormal;
in vec3 vColor;
uniform float unused;
out vec4 fragColor;
void main() {
    fragColor = vec4(normalize(vNormal) + vColor, 1.0);  // shaderlab: noqa SL402
}
"""
BROKEN = """#version 330 core
out vec4 c;
void main() { c = vec4(lightColour, 1.0); }
"""
INCLUDING = """#version 330 core
#extension GL_GOOGLE_include_directive : require
#include "common.inc"
out vec4 c;
void main() { c = vec4(tint(), 1.0); }
"""
COMMON = "vec3 tint() { return vec3(1.0); }\n"
FORMATS = ("text", "json", "sarif", "github", "junit")


def write_project(root: Path) -> None:
    """The project under ``root``: a pyproject.toml (SL204 ignored) and the shaders in shaders/."""
    (root / "shaders").mkdir(parents=True)
    (root / "pyproject.toml").write_text('[tool.shaderlab]\nignore = ["SL204"]\n')
    files = {"phong.vert": VERTEX, "phong.frag": FRAGMENT, "broken.frag": BROKEN,
             "lit.frag": INCLUDING, "common.inc": COMMON}
    for name, text in files.items():
        (root / "shaders" / name).write_text(text)


def fresh_lint(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shaderlab lint ARGS`` in this process as a new process would run it: no configuration
    remembered from a run before."""
    lint_config._config_in.cache_clear()
    lint_config._loaded.cache_clear()
    pyprojects_above.cache_clear()
    return lint(capsys, *args)
