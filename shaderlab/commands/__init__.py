"""One module per ``shaderlab`` subcommand, each with HELP, add_arguments(parser) and run(args);
and ``lint_record``, the lint run's record that cli.py replays before any command loads.

Command modules keep heavy imports (numpy, moderngl) inside ``run``: building the parser imports
every command, and ``shaderlab lint`` runs on every commit as a pre-commit hook.
"""
from __future__ import annotations
