"""A persistent store of results: namespaced keys -> bytes, one file per entry, under a cache folder.

Where: ``$SHADERLAB_CACHE_DIR``, else a folder the project configures, else ``.shaderlab_cache/``
in the folder holding the nearest ``pyproject.toml`` or ``.git`` above the files, else the user
cache folder (``$XDG_CACHE_HOME/shaderlab``, ``~/.cache/shaderlab``). A folder made here gets a
``.gitignore`` of ``*`` and a ``CACHEDIR.TAG``, as ruff's does.

An entry is ``root/NAMESPACE/DIGEST``, DIGEST the BLAKE2b of the key; its bytes start with a
checksum of what follows, so a truncated or garbled entry reads as a miss (and is written again);
an entry another user owns is a miss too (anyone can compute the checksum).
Writes go to a temporary file that ``os.replace`` puts in place: concurrent runs writing the same
entry leave one whole entry. A folder that cannot be made or written never fails the caller: the
first failure is kept in ``warning`` (one line for the user) and later writes are skipped.

Size: entries not read or written for PRUNE_AFTER_DAYS are removed, at most once a day per
namespace, by a run that writes; a hit older than a day refreshes its entry's time.

The keys' parts that say what code computed a result: ``code_identity`` (shaderlab's version, the
Python that runs it and the content of the package's files) and ``glslang_identity`` (the content
of the glslang binary and libraries). Both hash file contents once per set of file sizes, times
(the change time included: bytes rewritten in place with the modification time put back) and
inodes: the digest is itself kept in the store, keyed by those (a CI that installs afresh each run,
new times but the same files, still finds its entries).
"""
from __future__ import annotations

import marshal
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

from shaderlab import __version__
from shaderlab.compile.discovery import Compiler

try:  # BLAKE2 without hashlib's OpenSSL import (a few ms of every lint's start)
    from _blake2 import blake2b
except ImportError:  # pragma: no cover - an interpreter built without it
    from hashlib import blake2b

CACHE_FORMAT = 1  # bumped whenever an entry's layout or a key's derivation changes
FOLDER_NAME = ".shaderlab_cache"
NO_CACHE_VAR = "SHADERLAB_NO_CACHE"  # "1": neither read nor write
CACHE_DIR_VAR = "SHADERLAB_CACHE_DIR"
PRUNE_AFTER_DAYS = 30
DAY = 24 * 3600
GITIGNORE = "# Created by shaderlab: the whole folder is a cache.\n*\n"
CACHEDIR_TAG = ("Signature: 8a477f597d28d172789f06886806bc55\n"
                "# This file is a cache directory tag created by shaderlab.\n"
                "# For information about cache directory tags, see https://bford.info/cachedir/\n")
_CHECK = 16  # bytes of BLAKE2b over an entry's payload, in front of it
_PRUNED = ".pruned"  # in a namespace folder: its time is that of the last pruning
_TEMPORARY = ".tmp"
IDENTITY = "identity"  # the namespace of the identities' content digests
_USER = os.geteuid() if hasattr(os, "geteuid") else 0  # only this user's entries are read


def digest(data: bytes) -> bytes:
    return blake2b(data, digest_size=16).digest()


def cache_disabled() -> bool:
    return os.environ.get(NO_CACHE_VAR, "") not in ("", "0")


class Cleared(NamedTuple):
    folder: Path
    entries: int
    size: int  # bytes


class Store:
    """The entries under ``root``; made on the first write."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.warning: str | None = None  # why writing failed, said once
        self._folders: set[str] = set()

    def get(self, namespace: str, key: bytes) -> bytes | None:
        path = self._path(namespace, key)
        try:
            descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_CLOEXEC", 0))
        except OSError:
            return None
        try:
            with os.fdopen(descriptor, "rb") as handle:
                data = handle.read()
                seen = os.fstat(handle.fileno())
        except OSError:
            return None
        touched = seen.st_mtime
        if seen.st_uid != _USER:  # another user's entry: a checksum anyone can write proves nothing
            return None
        if len(data) < _CHECK or digest(data[_CHECK:]) != data[:_CHECK]:
            return None
        if touched < time.time() - DAY:  # an entry in use is not pruned
            try:
                os.utime(path)
            except OSError:
                pass
        return data[_CHECK:]

    def put(self, namespace: str, key: bytes, data: bytes) -> None:
        if self.warning is not None or not self._ready(namespace):
            return
        try:
            _write_atomically(self._path(namespace, key), digest(data) + data)
        except OSError as error:
            self._failed(error)

    def prune(self, namespace: str, now: float | None = None) -> int:
        """Remove the namespace's entries unused for PRUNE_AFTER_DAYS, at most once a day;
        the number removed."""
        now = time.time() if now is None else now
        folder = self.root / namespace
        marker = folder / _PRUNED
        try:
            if marker.stat().st_mtime > now - DAY:
                return 0
        except OSError:
            pass
        if self.warning is not None or not self._ready(namespace):
            return 0
        removed = 0
        try:
            marker.touch()
            with os.scandir(folder) as entries:
                for entry in entries:
                    limit = DAY if entry.name.endswith(_TEMPORARY) else PRUNE_AFTER_DAYS * DAY
                    if entry.name != _PRUNED and _ours(entry.name) and \
                            entry.stat().st_mtime < now - limit:
                        os.unlink(entry.path)
                        removed += 1
        except OSError:
            pass  # another run pruned it first, or the folder is read-only: nothing lost
        return removed

    def clear(self) -> Cleared:
        """Remove every entry and the files this store made; the folder too once empty. Only
        what shaderlab writes is removed (a cache-dir set to a project folder loses nothing else)."""
        entries = size = 0
        if _read(self.root / "CACHEDIR.TAG") != CACHEDIR_TAG.encode():
            return Cleared(self.root, 0, 0)  # not a folder this store made
        try:
            namespaces = [e for e in os.scandir(self.root) if e.is_dir(follow_symlinks=False)]
        except OSError:
            return Cleared(self.root, 0, 0)
        for namespace in namespaces:
            with os.scandir(namespace.path) as found:
                for entry in found:
                    if entry.is_file(follow_symlinks=False) and _ours(entry.name):
                        size += entry.stat().st_size
                        os.unlink(entry.path)
                        entries += entry.name != _PRUNED
            _remove_empty(namespace.path)
        for name, text in ((".gitignore", GITIGNORE), ("CACHEDIR.TAG", CACHEDIR_TAG)):
            if _read(self.root / name) == text.encode():  # a project's own .gitignore stays
                try:
                    os.unlink(self.root / name)
                except OSError:
                    pass
        _remove_empty(str(self.root))
        return Cleared(self.root, entries, size)

    def _path(self, namespace: str, key: bytes) -> str:
        return os.path.join(self.root, namespace, digest(namespace.encode() + b"\0" + key).hex())

    def _ready(self, namespace: str) -> bool:
        """The root (with its .gitignore and CACHEDIR.TAG) and the namespace's folder exist."""
        if namespace in self._folders:
            return True
        try:
            if not self.root.is_dir():
                os.makedirs(self.root, exist_ok=True)
            for name, text in ((".gitignore", GITIGNORE), ("CACHEDIR.TAG", CACHEDIR_TAG)):
                if not os.path.exists(self.root / name):
                    _write_atomically(str(self.root / name), text.encode())
            os.makedirs(self.root / namespace, exist_ok=True)
        except OSError as error:
            self._failed(error)
            return False
        self._folders.add(namespace)
        return True

    def _failed(self, error: OSError) -> None:
        if self.warning is None:
            self.warning = (f"cannot write the cache in {self.root}: {error.strerror or error}; "
                            f"running uncached (hint: --no-cache or {NO_CACHE_VAR}=1 skips it)")


def _ours(name: str) -> bool:
    """An entry (a hex digest), a temporary file of one, or the pruning marker."""
    stem = name.split(".", 1)[0]
    return name == _PRUNED or (len(stem) == 32 and all(c in "0123456789abcdef" for c in stem))


def _read(path: Path) -> bytes | None:
    try:
        return path.read_bytes()
    except OSError:
        return None


def _remove_empty(folder: str) -> None:
    try:
        os.rmdir(folder)
    except OSError:
        pass


def _write_atomically(path: str, data: bytes) -> None:
    # The process's own temporary name: two runs never write one file; O_TRUNC covers what a
    # dead process of the same pid left.
    temporary = f"{path}.{os.getpid()}{_TEMPORARY}"
    descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | getattr(os, "O_CLOEXEC", 0),
                         0o644)
    try:
        with os.fdopen(descriptor, "wb") as handle:
            handle.write(data)
        os.replace(temporary, path)
    except OSError:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise


def cache_folder(common: str, configured: Path | None = None) -> Path:
    """Where the cache of a run over files whose common folder is ``common`` lives (see the
    module's docstring)."""
    given = os.environ.get(CACHE_DIR_VAR)
    if given:
        return Path(given)
    if configured is not None:
        return configured
    root = project_root(common)
    return Path(root, FOLDER_NAME) if root is not None else user_cache_folder()


def common_folder(paths: Sequence[str]) -> str:
    """The deepest folder holding every one of ``paths`` (the working folder for none)."""
    if not paths:
        return os.getcwd()
    try:
        common = os.path.commonpath([os.path.abspath(p) for p in paths])
    except ValueError:  # no common path (other drives)
        common = os.path.abspath(paths[0])
    return common if os.path.isdir(common) else os.path.dirname(common)


def project_root(folder: str) -> str | None:
    """The nearest folder from ``folder`` up holding a pyproject.toml or a .git."""
    while True:
        if os.path.isfile(os.path.join(folder, "pyproject.toml")) or \
                os.path.exists(os.path.join(folder, ".git")):
            return folder
        parent = os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent


def user_cache_folder() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base, "shaderlab")


PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # shaderlab's own folder


def code_identity(store: Store) -> bytes:
    """shaderlab's version, the interpreter's, and the content of every file of the package.
    Once per process: a process runs the code it imported, whatever its files say later (and
    a check of a folder asks twice per spec)."""
    if not _CODE_IDENTITY:
        files = package_tree()[1]
        head = f"{__version__}\0{sys.version}\0{sys.implementation.cache_tag}\0".encode()
        names = [os.path.relpath(f, PACKAGE) for f in files]
        _CODE_IDENTITY.append(head + _contents_digest(store, files, names))
    return _CODE_IDENTITY[0]


_CODE_IDENTITY: list[bytes] = []  # this process's code_identity, once computed


def package_tree() -> tuple[list[str], list[str]]:
    """(the package's folders, its .py files), each sorted: what code_identity hashes, and
    where a module added or removed shows (a folder's time changes)."""
    folders: list[str] = []
    files: list[str] = []
    _walk_package(PACKAGE, folders, files)
    return sorted(folders), sorted(files)


def _walk_package(folder: str, folders: list[str], files: list[str]) -> None:
    folders.append(folder)
    with os.scandir(folder) as entries:
        for entry in entries:
            if entry.is_dir(follow_symlinks=False):
                if entry.name != "__pycache__":
                    _walk_package(entry.path, folders, files)
            elif entry.name.endswith(".py"):
                files.append(entry.path)


def glslang_identity(compiler: Compiler, store: Store) -> bytes:
    """The backend, and the content of the compiler's binary and libraries (the wheel's
    ``lib/``, or the library the in-process backend loads)."""
    files = glslang_files(compiler)
    backend = b"in-process" if compiler.library else b"process"
    return backend + b"\0" + _contents_digest(store, files, [os.path.basename(f) for f in files])


def glslang_files(compiler: Compiler) -> list[str]:
    """The compiler's binary and the libraries it loads, as glslang_identity hashes them."""
    files = [os.path.realpath(compiler.path)]
    folders = [os.path.dirname(compiler.library)] if compiler.library else []
    folders += [value.split(os.pathsep)[0] for name, value in compiler.env if name == "LD_LIBRARY_PATH"]
    for folder in dict.fromkeys(folders):
        for name in _GLSLANG_LIBRARIES:
            candidate = os.path.join(folder, name)
            if os.path.isfile(candidate):
                files.append(os.path.realpath(candidate))
    return files


# What glslangValidator 13 and the in-process backend load from the wheel's lib/.
_GLSLANG_LIBRARIES = ("libglslang.so.13", "libglslang-default-resource-limits.so.13", "libSPIRV.so.13")


def _contents_digest(store: Store, files: Sequence[str], names: Sequence[str]) -> bytes:
    """A digest of the files' ``names`` and contents (where they are installed does not count),
    read only when their sizes or times changed."""
    stats = []
    for name in files:
        try:
            found = os.stat(name)
            # the change time too: bytes rewritten in place with the size and times kept
            stats.append((name, found.st_size, found.st_mtime_ns, found.st_ctime_ns, found.st_ino))
        except OSError:
            stats.append((name, -1, -1, -1, -1))
    memo_key = marshal.dumps(stats)
    known = store.get(IDENTITY, memo_key)
    if known is not None and len(known) == 16:
        return known
    whole = blake2b(digest_size=16)
    for path, name in zip(files, names):
        whole.update(name.encode() + b"\0")
        try:
            with open(path, "rb") as handle:
                whole.update(handle.read())
        except OSError:
            whole.update(b"\0missing")
    found_digest = whole.digest()
    store.put(IDENTITY, memo_key, found_digest)
    return found_digest
