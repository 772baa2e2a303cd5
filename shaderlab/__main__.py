from __future__ import annotations

from shaderlab.cli import run

run()
