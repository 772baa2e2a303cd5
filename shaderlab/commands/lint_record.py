"""A ``shaderlab lint`` run's report, kept with what it depends on and replayed while that is as
it was: a warm run over unchanged files imports none of lint, glslang or the rules.

A run that lints with the cache on writes one record (``runs/`` in lint's cache folder, an entry
of shaderlab.compile.cache's store): its standard output, its standard error and its exit status,
and every input shaderlab.lint.sources names, each with what ``os.stat`` said of it. A later run
with the same arguments, working folder, environment and Python finds the record before it
imports anything but the standard library and checks each input, as ruff does: by its stat first
(mode, size, modification and change times in ns, inode, device, and the real path it stands
for); one whose stat changed (a ``touch``, a fresh checkout) is read again and compared by content
(a file's BLAKE2b, a folder's names), and the record is rewritten with the new stat. A real path
that changed (a symlink retargeted: its #include files are found elsewhere) is a full run. Any other change, or a record that does
not read as one, falls back to the full run, whose per-file entries still spare the unchanged
files a compile.

A stat is trusted only when the file's change time is RACY_SECONDS older than the start of the
run that recorded it: a file changed during that run, or within the resolution of its file
system's clock, may keep its size and times, so a run that read one records nothing. (The change
time, not the modification time: every write sets it from this machine's clock, and no tool sets
it back, where ``tar`` or ``touch -d`` may put a modification time in the future.) Only plain runs are
recorded: any option but ``--format``, ``--strict`` and ``--verbose`` (``--output``, ``--fix``,
``--diff``, ``--driver``, ``--stage``), a run with a file it could not check, a cache folder
set in ``[tool.shaderlab]`` (``cache-dir``: finding it needs the configuration) or a cache that
is off (``--no-cache``, SHADERLAB_NO_CACHE, ``cache = false``) runs in full.

Standard library only: this module decides before the command's modules load. It reads and
writes the store's entry layout (a 16-byte BLAKE2b of the payload, then the payload; marshal
data, and only a record this user owns: anyone can compute the checksum) and finds
the cache folder as shaderlab.compile.cache does, without importing that package.
"""
from __future__ import annotations

import marshal
import os
import stat
import sys
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from shaderlab import __version__

try:  # BLAKE2 without hashlib's OpenSSL import
    from _blake2 import blake2b
except ImportError:  # pragma: no cover - an interpreter built without it
    from hashlib import blake2b

if TYPE_CHECKING:
    from shaderlab.lint.sources import Sources

RECORD_FORMAT = 2  # bumped whenever a record's layout or its key's derivation changes
NAMESPACE = "runs"
RACY_SECONDS = 2.0  # above the step of common file systems' clocks (FAT's is 2 s)
_CHECK = 16
_DAY = 24 * 3600
_USER = os.geteuid() if hasattr(os, "geteuid") else 0  # whose records and entries are read
# shaderlab.compile.cache's names (tests/test_lint_record.py holds them equal)
NO_CACHE_VAR = "SHADERLAB_NO_CACHE"
CACHE_DIR_VAR = "SHADERLAB_CACHE_DIR"
FOLDER_NAME = ".shaderlab_cache"
# The environment a run's findings may depend on besides shaderlab's own variables: which
# glslang is found (PATH, the library path) and which Python packages load.
_ENVIRONMENT = ("PATH", "LD_LIBRARY_PATH", "PYTHONPATH", "PYTHONHOME")
_VALUED = ("--format",)  # the options a record's run may have, with a value
_FLAGS = ("--strict", "--verbose", "-v")  # and without

Stat = tuple[int, int, int, int, int, int, str]  # os.stat's, and the real path
Item = tuple[Any, ...]  # one input: (kind, path, stat or presence[, content or names digest])
_LENGTHS = {"f": 4, "d": 4, "s": 3, "e": 3}  # an item's length, by its kind


Replay = tuple[int, str, str]  # the exit status, standard output, standard error


class Run:
    """The arguments of a recordable ``shaderlab lint`` run. A plain class, not a NamedTuple:
    making a NamedTuple's class costs a replayed run a tenth of a millisecond each."""

    __slots__ = ("paths", "format", "strict", "verbose")

    def __init__(self, paths: tuple[str, ...], format: str, strict: bool, verbose: bool) -> None:
        self.paths = paths
        self.format = format
        self.strict = strict
        self.verbose = verbose

    def parts(self) -> tuple[tuple[str, ...], str, bool, bool]:
        return self.paths, self.format, self.strict, self.verbose

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Run) and self.parts() == other.parts()

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Run{self.parts()!r}"


def parse(arguments: Sequence[str]) -> Run | None:
    """The run ``lint ARGUMENTS`` asks for, when argparse would read them this way and it is
    one that is recorded; None for any other (argparse then decides)."""
    paths: list[str] = []
    form, strict, verbose = "text", False, False
    ended = False  # the paths are one run of words, as argparse takes nargs="+"
    at = 0
    while at < len(arguments):
        word = arguments[at]
        at += 1
        if not word.startswith("-"):
            if ended and paths:
                return None
            paths.append(word)
            continue
        ended = bool(paths)
        name, equals, value = word.partition("=")
        if name in _VALUED:
            if not equals:
                if at == len(arguments) or arguments[at].startswith("-"):
                    return None
                value, at = arguments[at], at + 1
            form = value
        elif word in _FLAGS:
            strict, verbose = strict or word == "--strict", verbose or word != "--strict"
        else:
            return None
    return Run(tuple(paths), form, strict, verbose) if paths else None


def replay(arguments: Sequence[str]) -> Replay | None:
    """The recorded report of ``lint ARGUMENTS`` when every input is as it was; else None."""
    run = parse(arguments)
    if run is None or os.environ.get(NO_CACHE_VAR, "") not in ("", "0"):
        return None
    try:
        path = _record_path(run)
        payload = _read(path)
        if payload is None:
            return None
        inputs, out, err, code = marshal.loads(payload)
        if not (isinstance(out, str) and isinstance(err, str) and isinstance(code, int)):
            return None
        checked = _check(inputs)
    except (OSError, ValueError, TypeError, EOFError, IndexError):  # not a record: the full run
        return None
    if checked is None:
        return None
    if checked != inputs:  # new stats for unchanged inputs
        _write(path, marshal.dumps((checked, out, err, code)))
    return code, out, err


def record(run: Run, sources: Sources, started: float, code: int, out: str, err: str,
           root: str) -> bool:
    """Keep the report of ``run`` (begun at ``started``, time.time()) with ``sources``, in the
    cache folder ``root`` when that is where a later run looks; whether it was written."""
    if os.path.abspath(_folder(run)) != os.path.abspath(root):
        return False  # a cache-dir from the configuration: a later run would not find it
    limit = int((started - RACY_SECONDS) * 1e9)
    inputs: list[Item] = []
    resolved: dict[str, str] = {}
    for kind, names in (("f", sources.files), ("d", sources.folders), ("s", sources.code)):
        for name in names:
            found = _stat(name, resolved)
            if found is not None and found[3] >= limit:
                return False  # changed during the run, or too recently to trust its stat
            if kind == "s":
                if found is None:
                    return False
                inputs.append((kind, name, found))
                continue
            state = _state(kind, name)
            if _stat(name, resolved) != found:
                return False  # changed while it was read
            inputs.append((kind, name, found, state))
    inputs.extend(("e", name, _presence(name, resolved)) for name in sources.exists)
    try:
        return _write(_record_path(run), marshal.dumps((tuple(inputs), out, err, code)))
    finally:
        _prune(root)


def _check(inputs: tuple[Item, ...]) -> tuple[Item, ...] | None:
    """``inputs`` with the stats seen now, when every one holds what it held; None otherwise
    (also for inputs that are not a record's)."""
    if type(inputs) is not tuple:
        return None
    fresh: list[Item] | None = None
    limit = time.time_ns() - int(RACY_SECONDS * 1e9)
    resolved: dict[str, str] = {}
    for index, item in enumerate(inputs):
        if type(item) is not tuple or not item or len(item) != _LENGTHS.get(item[0], -1) or \
                type(item[1]) is not str:
            return None
        kind, name = item[0], item[1]
        if kind == "e":
            if _presence(name, resolved) != item[2]:
                return None
            continue
        found = _stat(name, resolved)
        if found == item[2]:
            continue
        if kind == "s" or found is None or type(item[3]) is not bytes or \
                (item[2] is not None and found[6] != item[2][6]) or _state(kind, name) != item[3]:
            return None  # changed, or reached through other links (an #include looks there)
        if _stat(name, resolved) != found or found[3] >= limit:
            continue  # the same content, but a stat not to trust yet: read again next time
        fresh = list(inputs) if fresh is None else fresh
        fresh[index] = (kind, name, found, item[3])
    return inputs if fresh is None else tuple(fresh)


def _stat(name: str, resolved: dict[str, str] | None = None) -> Stat | None:
    """What os.stat says of ``name``, and the real path it stands for (a symlink retargeted to
    the same bytes in another folder changes where its #include files are found)."""
    try:
        found = os.lstat(name)  # one call for a file that is no link, as os.stat
        if stat.S_ISLNK(found.st_mode):
            found, real = os.stat(name), os.path.realpath(name)
        else:
            real = _real(name, {} if resolved is None else resolved)
    except (OSError, ValueError):
        return None
    return (found.st_mode, found.st_size, found.st_mtime_ns, found.st_ctime_ns, found.st_ino,
            found.st_dev, real)


def _presence(name: str, resolved: dict[str, str]) -> tuple[int, str] | None:
    """Whether ``name`` exists: its mode and its real path (a glslangValidator on PATH that is a
    symlink moved to another build), or None."""
    found = _stat(name, resolved)
    return None if found is None else (found[0], found[6])


def _real(name: str, resolved: dict[str, str]) -> str:
    """The real path of ``name``, itself no symlink: its folder's, each folder resolved once
    from the one above it (an lstat per folder of the run, where os.path.realpath would take
    one per part of every path)."""
    cut = name.rfind(os.sep)
    if cut < 0:
        return os.path.realpath(name)
    folder = name[:cut] or os.sep
    real = _real_folder(folder, resolved)
    return name if real == folder else _joined(real, name[cut + 1:])


def _real_folder(folder: str, resolved: dict[str, str]) -> str:
    real = resolved.get(folder)
    if real is None:
        above, _, base = folder.rpartition(os.sep)
        if not base:
            real = folder  # the root
        elif not os.path.isabs(folder) or os.path.normpath(folder) != folder:
            real = os.path.realpath(folder)
        else:
            joined = _joined(_real_folder(above or os.sep, resolved), base)
            real = os.path.realpath(joined) if os.path.islink(joined) else joined
        resolved[folder] = real
    return real


def _joined(folder: str, name: str) -> str:  # os.path.join's result, at a tenth of its cost
    return folder + name if folder.endswith(os.sep) else folder + os.sep + name


def _state(kind: str, name: str) -> bytes:
    """A file's content digest, a folder's names' digest, or what stands there instead."""
    try:
        if kind == "d":
            return _digest("\0".join(sorted(os.listdir(name))).encode("utf-8", "surrogateescape"))
        mode = os.stat(name).st_mode
        if not stat.S_ISREG(mode):
            return b"folder" if stat.S_ISDIR(mode) else b"other"
        with open(name, "rb") as handle:
            return _digest(handle.read())
    except (OSError, ValueError) as error:
        return f"absent {getattr(error, 'errno', '')}".encode()


def _digest(data: bytes) -> bytes:
    return blake2b(data, digest_size=16).digest()


def _key(run: Run) -> bytes:
    environment = sorted((name, value) for name, value in os.environ.items()
                         if name.startswith("SHADERLAB_") or name in _ENVIRONMENT)
    # repr, not marshal: marshal's bytes for equal values differ with how the strings were made
    return repr((RECORD_FORMAT, run.parts(), os.getcwd(), environment, __version__, sys.version,
                 sys.executable, os.path.dirname(os.path.abspath(__file__)))).encode("utf-8", "surrogateescape")


def _record_path(run: Run) -> str:
    name = _digest(NAMESPACE.encode() + b"\0" + _key(run)).hex()
    return os.path.join(_folder(run), NAMESPACE, name)


def _folder(run: Run) -> str:
    """lint's cache folder for ``run`` unless its configuration sets one (cache_folder)."""
    given = os.environ.get(CACHE_DIR_VAR)
    if given:
        return given
    common = _common_folder(run.paths)
    folder = common
    while True:
        if os.path.isfile(os.path.join(folder, "pyproject.toml")) or \
                os.path.exists(os.path.join(folder, ".git")):
            return os.path.join(folder, FOLDER_NAME)
        parent = os.path.dirname(folder)
        if parent == folder:
            break
        folder = parent
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "shaderlab")


def _common_folder(paths: Sequence[str]) -> str:
    try:
        common = os.path.commonpath([os.path.abspath(p) for p in paths])
    except ValueError:
        common = os.path.abspath(paths[0])
    return common if os.path.isdir(common) else os.path.dirname(common)


def _read(path: str) -> bytes | None:
    try:
        with open(path, "rb") as handle:
            data = handle.read()
            seen = os.fstat(handle.fileno())
    except OSError:
        return None
    touched = seen.st_mtime
    if seen.st_uid != _USER:  # planted by another user: their checksum proves nothing
        return None
    if len(data) < _CHECK or _digest(data[_CHECK:]) != data[:_CHECK]:
        return None
    if touched < time.time() - _DAY:  # a record in use is not pruned
        try:
            os.utime(path)
        except OSError:
            pass
    return data[_CHECK:]


def _write(path: str, payload: bytes) -> bool:
    """The record in place whole (a temporary file, then a rename), or not at all."""
    temporary = f"{path}.{os.getpid()}.tmp"
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(temporary, "wb") as handle:
            handle.write(_digest(payload) + payload)
        os.replace(temporary, path)
    except OSError:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        return False
    return True


def _prune(root: str) -> None:
    """Records unused for a month go, as the store's entries do (by a run that writes)."""
    from pathlib import Path

    from shaderlab.compile.cache import Store

    Store(Path(root)).prune(NAMESPACE)
