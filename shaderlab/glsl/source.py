"""Reading a shader's source: a regular file of UTF-8 text, never a device, a FIFO or a binary.

lint, check and grade read every shader through ``read_source``, so each gets the same one-line
error for a file that is not GLSL source, and none blocks on a FIFO or reads /dev/zero forever.
"""
from __future__ import annotations

import os
import stat
from pathlib import Path

from shaderlab.errors import UsageError

# Far above any real shader (the largest in public engines are a few hundred kilobytes).
MAX_SOURCE_BYTES = 4 << 20


def read_source(path: Path) -> str:
    """The text of the shader at ``path``; a UsageError naming the file (and the line, for a
    byte that is not UTF-8) otherwise."""
    data = _read_regular(path)
    if b"\0" in data:
        raise UsageError("binary file, not GLSL source", path=str(path), hint="a shader is GLSL source text")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data[: error.start].count(b"\n") + 1
        raise UsageError(f"not UTF-8 text (byte 0x{data[error.start]:02x})", path=str(path),
                         line=line, hint="save the file as UTF-8") from None


def _read_regular(path: Path) -> bytes:
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; the mode check then refuses it.
        descriptor = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as error:
        raise UsageError(f"cannot read the file: {error.strerror}", path=str(path)) from None
    with os.fdopen(descriptor, "rb") as handle:
        status = os.fstat(descriptor)
        mode = status.st_mode
        if stat.S_ISDIR(mode):
            raise UsageError("is a directory, not a shader file", path=str(path))
        if not stat.S_ISREG(mode):
            raise UsageError("not a regular file (a device, FIFO or socket)", path=str(path),
                             hint="name the shader's source file")
        try:
            # A buffer of the file's size, not of the limit: read(4 MiB) maps and unmaps 4 MiB
            # per file (a fifth of linting 200 files from a warm cache). A file that grew
            # meanwhile is read on up to the limit.
            wanted = min(status.st_size, MAX_SOURCE_BYTES) + 1
            data = handle.read(wanted)
            if len(data) == wanted:
                data += handle.read(MAX_SOURCE_BYTES + 1 - len(data))
        except OSError as error:
            raise UsageError(f"cannot read the file: {error.strerror}", path=str(path)) from None
    if len(data) > MAX_SOURCE_BYTES:
        raise UsageError(f"larger than {MAX_SOURCE_BYTES >> 20} MiB: not a shader source", path=str(path))
    return data
