"""What the CLI tests share: `shaderlab check` and `shaderlab lint` in this process, and files to run them on."""
from __future__ import annotations

from pathlib import Path

import pytest

from shaderlab.cli import main


def check(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shaderlab check ARGS`` in this process: (exit code, stdout, stderr), never a traceback."""
    code = main(["check", *args])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err
    return code, captured.out, captured.err


def lint(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shaderlab lint ARGS`` in this process: (exit code, stdout, stderr), never a traceback."""
    code = main(["lint", *args])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err
    return code, captured.out, captured.err


def write(folder: Path, files: dict[str, str]) -> None:
    """Each of ``files`` (a path relative to ``folder``: its text) written, folders made."""
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(text)


# A spec with one case of a pass-through fragment shader: the smallest check there is.
ONE_CASE_FRAGMENT = """#version 430
flat in vec4 varyingColor;
out vec4 fragColor;
void main() { fragColor = varyingColor; }
"""
ONE_CASE_SPEC = """name: one case
fragment: one.frag
model: passthrough
samples: 0
cases:
  - name: a color
    varyingColor: [0.9, 0.5, 0.2, 0.5]
"""
