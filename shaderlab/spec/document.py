"""A spec's parsed YAML through the store of compiles (shaderlab.compile.cache): a spec read
before is rebuilt from its entry, without importing PyYAML (~17 ms) or parsing.

An entry holds the document as the parser made it (shaderlab.spec.lines: every mapping's and
sequence's line, every key's and item's), so the loader's checks, and their errors at their
lines, run on the same values. Its key: the entry's layout, shaderlab's code, PyYAML's files
(their names, sizes and times) and the spec's bytes. Only a document that parsed and holds
nothing but strings, whole numbers, floats, booleans and None is written (a YAML timestamp or
binary value is parsed each time); a spec that does not parse has no entry, and its error is
told by the parser every time. Entries are marshal data, never pickles.
"""
from __future__ import annotations

import marshal
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from shaderlab.spec.lines import LineDict, LineList, read_spec_bytes

if TYPE_CHECKING:
    from shaderlab.compile.cache import Store

NAMESPACE = "spec"
ENTRY_LAYOUT = 1  # bumped whenever an entry's layout changes
_SCALARS = (str, int, float, bool, type(None))


def load_document(path: Path, store: Store | None = None) -> Any:
    """The YAML document of the spec at ``path`` (as shaderlab.spec.yaml_lines.load_yaml gives
    it), from ``store`` where it holds the parse of these bytes."""
    data = read_spec_bytes(path)
    key = None if store is None else _key(store, data)
    if key is not None and store is not None:
        found = _decode(store.get(NAMESPACE, key))
        if found is not None:
            return found[0]
    from shaderlab.spec.yaml_lines import parse_yaml

    document = parse_yaml(path, data)
    if key is not None and store is not None:
        encoded = _encode(document)
        if encoded is not None:
            store.put(NAMESPACE, key, marshal.dumps(encoded))
            store.prune(NAMESPACE)
    return document


def _key(store: Store, data: bytes) -> bytes | None:
    from shaderlab.compile.cache import CACHE_FORMAT, code_identity

    parser = _parser_identity()
    if parser is None:
        return None
    return b"\0".join([str(CACHE_FORMAT).encode(), str(ENTRY_LAYOUT).encode(), code_identity(store),
                       parser, data])


def _parser_identity() -> bytes | None:
    """PyYAML's files, named with their sizes and times (found without importing it); None
    where it cannot be found."""
    from importlib.util import find_spec

    try:
        found = find_spec("yaml")
    except (ImportError, ValueError):
        return None
    folders = [] if found is None else list(found.submodule_search_locations or ())
    if not folders:
        return None
    rows = []
    try:
        with os.scandir(folders[0]) as entries:
            for entry in sorted(entries, key=lambda e: e.name):
                if entry.is_file():
                    stat = entry.stat()
                    rows.append((entry.name, stat.st_size, stat.st_mtime_ns))
    except OSError:
        return None
    return marshal.dumps((folders[0], rows))


# -- entries: ("d", line, ((key, key_line, value), ...)) and ("l", line, ((item_line, value), ...))

def _encode(value: Any) -> Any:
    """The document as marshal data; None where it holds something else than the parser's
    containers and plain scalars."""
    if isinstance(value, LineDict):
        items = []
        for key, item in value.items():
            encoded = _encode(item)
            if encoded is None:
                return None
            items.append((key, value.key_lines[key], encoded))
        return ("d", value.line, tuple(items))
    if isinstance(value, LineList):
        rows = []
        for line, item in zip(value.item_lines, value):
            encoded = _encode(item)
            if encoded is None:
                return None
            rows.append((line, encoded))
        if len(rows) != len(value):
            return None
        return ("l", value.line, tuple(rows))
    if isinstance(value, _SCALARS):
        return ("s", value)
    return None


def _decode(data: bytes | None) -> tuple[Any] | None:
    """The entry's document (alone in a tuple: an empty spec's is None), or None for an entry
    that does not read as one (a miss)."""
    if data is None:
        return None
    try:
        return (_value(marshal.loads(data)),)
    except (ValueError, TypeError, EOFError, IndexError, KeyError, RecursionError):
        return None


def _value(node: Any) -> Any:
    kind = node[0]
    if kind == "s":
        if not isinstance(node[1], _SCALARS):
            raise ValueError("not a scalar")
        return node[1]
    if node[1] is None or not isinstance(node[1], int):
        raise ValueError("no line")
    if kind == "d":
        mapping = LineDict()
        mapping.line = node[1]
        mapping.key_lines = {}
        for key, line, item in node[2]:
            mapping[key] = _value(item)
            mapping.key_lines[key] = line
        return mapping
    if kind == "l":
        sequence = LineList(_value(item) for _, item in node[2])
        sequence.line = node[1]
        sequence.item_lines = [line for line, _ in node[2]]
        return sequence
    raise ValueError(f"unknown node {kind!r}")
