"""What the `shaderlab check` CLI tests share (test_check_cli.py, test_properties_cli.py)."""
from __future__ import annotations

import pytest

from shaderlab.cli import main


def check(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    """``shaderlab check ARGS`` in this process: (exit code, stdout, stderr), never a traceback."""
    code = main(["check", *args])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err
    return code, captured.out, captured.err
