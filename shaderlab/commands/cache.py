"""``shaderlab cache clear|dir [PATH...]``: empty the cache (lint's findings, check's compiles), or
say where it is."""
from __future__ import annotations

import argparse

from shaderlab.errors import EXIT_OK

HELP = "empty the cache of lint findings and check compiles (clear), or show where it is (dir)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("action", choices=["clear", "dir"],
                        help="clear: remove its entries; dir: print its folder")
    parser.add_argument("paths", nargs="*", default=["."], metavar="PATH",
                        help="the files or folders lint would be run on (default: this folder)")


def run(args: argparse.Namespace) -> int:
    from shaderlab.lint.cache import cache_of

    folder, store = cache_of(args.paths)
    if args.action == "dir":
        print(folder if store is not None else f"{folder} (turned off by the configuration)")
        return EXIT_OK
    from shaderlab.compile.cache import Store

    cleared = Store(folder).clear()
    if not cleared.entries and not cleared.size:
        print(f"nothing to remove in {cleared.folder}")
    else:
        entries = f"{cleared.entries} entr{'y' if cleared.entries == 1 else 'ies'}"
        print(f"removed {entries} ({_size(cleared.size)}) from {cleared.folder}")
    return EXIT_OK


def _size(count: int) -> str:
    return f"{count} bytes" if count < 1024 else f"{count / 1024:.1f} KiB"
