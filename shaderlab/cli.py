"""The ``shaderlab`` command: a thin dispatcher over one module per subcommand.

Command modules keep heavy imports (numpy, moderngl) inside ``run`` so that ``shaderlab lint``,
which a pre-commit hook runs on every commit, starts fast. A ``lint`` run whose recorded report
still holds (shaderlab.commands.lint_record) is replayed before argparse or any command loads.
"""
from __future__ import annotations

import os
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, NoReturn

from shaderlab import __version__

if TYPE_CHECKING:  # a replayed lint run needs neither argparse nor shaderlab.errors
    import argparse
    from typing import Protocol

    class Command(Protocol):
        HELP: str

        def add_arguments(self, parser: argparse.ArgumentParser) -> None: ...

        def run(self, args: argparse.Namespace) -> int: ...


# Subcommand name -> module under shaderlab.commands. Order is the order of `shaderlab --help`.
COMMANDS: dict[str, str] = {
    "lint": "shaderlab.commands.lint",
    "check": "shaderlab.commands.check",
    "doctor": "shaderlab.commands.doctor",
    "grade": "shaderlab.commands.grade",
    "render": "shaderlab.commands.render",
    "rules": "shaderlab.commands.rules",
    "lsp": "shaderlab.commands.lsp",
    "models": "shaderlab.commands.models",
    "cache": "shaderlab.commands.cache",
}


def _parser_class() -> type[argparse.ArgumentParser]:
    """argparse that exits with shaderlab's usage code and a one-line error (argparse is
    imported here: a replayed lint run never needs it)."""
    import argparse

    from shaderlab.errors import EXIT_USAGE

    class _Parser(argparse.ArgumentParser):
        def error(self, message: str) -> NoReturn:
            self.print_usage(sys.stderr)
            self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")

    return _Parser


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The whole CLI, or with ``only`` a known subcommand, just that one: its module alone is
    imported (a pre-commit hook runs ``shaderlab lint`` on every commit; the other commands'
    modules cost it start time and parse the same arguments the same way)."""
    import importlib

    parser_class = _parser_class()
    parser = parser_class(prog="shaderlab", description="Lint and validate GLSL shaders.")
    parser.add_argument("--version", action="version", version=f"shaderlab {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=parser_class)
    for name, module_name in COMMANDS.items():
        if only is not None and name != only:
            continue
        module: Command = importlib.import_module(module_name)
        sub = subparsers.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(sub)
        sub.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    arguments = list(sys.argv[1:] if argv is None else argv)
    if arguments[:1] != ["lint"]:
        return _main(arguments)
    from shaderlab.commands.lint_record import replay

    replayed = replay(arguments[1:])
    if replayed is not None:
        code, out, err = replayed
        sys.stderr.write(err)
        sys.stdout.write(out)
        return code
    if not _uncached(arguments):
        return _main(arguments)
    # glslang's start-up (loading it, its symbol tables: ~25 ms) on another thread while the
    # command's modules load and its arguments are parsed (shaderlab.compile.inprocess.warm_up).
    # Not with the cache: a run whose findings are all in it loads no glslang at all.
    from shaderlab.compile.inprocess import warm_up
    from shaderlab.compile.libglslang import wait_for_background

    warm_up(arguments[1:])
    try:
        return _main(arguments)
    finally:
        wait_for_background()  # never exit while glslang runs on that thread


def _uncached(arguments: list[str]) -> bool:
    from shaderlab.compile.cache import cache_disabled

    return "--no-cache" in arguments or "--driver" in arguments or cache_disabled()


def _main(arguments: list[str]) -> int:
    from shaderlab.errors import EXIT_USAGE, ShaderlabError

    parser = build_parser(arguments[0] if arguments and arguments[0] in COMMANDS else None)
    args = parser.parse_args(arguments)
    if args.command is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    try:
        code: int = args._run(args)
    except ShaderlabError as error:
        print(f"shaderlab: error: {error}", file=sys.stderr)
        return error.exit_code
    except KeyboardInterrupt:
        print("shaderlab: interrupted", file=sys.stderr)
        return 130
    return code


def run() -> None:
    """The ``shaderlab`` console script: main(), then a hard exit once the output is flushed.
    The interpreter's clean-up of every module and object (and libglslang's) costs ~9 ms, more
    than a tenth of linting one file in a pre-commit hook; there is nothing left to clean up
    (files are closed, child processes ended, background threads joined). mypy exits the
    same way. A reader that went away (``shaderlab lint . | head``) ends it quietly, with the
    status a shell gives a process SIGPIPE ended (141)."""
    try:
        code = main()
        sys.stdout.flush()
        sys.stderr.flush()
    except BrokenPipeError:
        code = 128 + 13
    os._exit(code)
