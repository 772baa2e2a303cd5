"""YAML loading that remembers where every key and item came from, so errors can name the line."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from shaderlab.errors import SpecError


class LineDict(dict[str, Any]):
    """A mapping from YAML that knows its own line and the line of each key (1-based)."""

    line: int
    key_lines: dict[str, int]

    def line_of(self, key: str) -> int:
        return self.key_lines.get(key, self.line)


class LineList(list[Any]):
    """A sequence from YAML that knows its own line and the line of each item (1-based)."""

    line: int
    item_lines: list[int]

    def line_of(self, index: int) -> int:
        return self.item_lines[index] if index < len(self.item_lines) else self.line


# A spec is small: a YAML alias bomb ("billion laughs") expands to far more values than this,
# and the largest shipped spec is a few kilobytes.
MAX_VALUES = 100_000
MAX_SPEC_BYTES = 1 << 20


class _Loader(yaml.SafeLoader):
    pass


# YAML 1.2 floats: PyYAML implements YAML 1.1, which reads 1e-4 (no dot) as a string. The
# resolvers are copied first: PyYAML's add_implicit_resolver would append to SafeLoader's lists.
_Loader.yaml_implicit_resolvers = {first: list(resolvers) for first, resolvers
                                   in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def _construct_mapping(loader: _Loader, node: yaml.MappingNode) -> LineDict:
    result = LineDict()
    result.line = node.start_mark.line + 1
    result.key_lines = {}
    loader.flatten_mapping(node)
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            key = str(key)
        if key in result:
            raise SpecError(
                f"duplicate key '{key}'", line=key_node.start_mark.line + 1,
                hint="each key may appear once in a mapping",
            )
        result[key] = loader.construct_object(value_node, deep=True)
        result.key_lines[key] = key_node.start_mark.line + 1
    return result


def _construct_sequence(loader: _Loader, node: yaml.SequenceNode) -> LineList:
    result = LineList(loader.construct_object(child, deep=True) for child in node.value)
    result.line = node.start_mark.line + 1
    result.item_lines = [child.start_mark.line + 1 for child in node.value]
    return result


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)

# libyaml's parser, with the same resolvers and constructors (the same values and lines on every
# shipped spec): ~2 ms a spec where the pure-Python one takes ~18. Its error messages are worded
# otherwise, so a document it rejects is parsed again by _Loader, whose message is the one told.
_FastLoader: type | None = None
if getattr(yaml, "__with_libyaml__", False):
    class _CLoader(yaml.CSafeLoader):
        pass

    _CLoader.yaml_implicit_resolvers = {first: list(resolvers) for first, resolvers
                                        in _Loader.yaml_implicit_resolvers.items()}
    _CLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
    _CLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)
    _FastLoader = _CLoader


def _parse(text: str) -> Any:
    if _FastLoader is not None:
        try:
            return yaml.load(text, Loader=_FastLoader)  # noqa: S506 - derives from CSafeLoader
        except yaml.YAMLError:
            pass  # told in the pure-Python parser's words, below
    return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader derives from SafeLoader


def load_yaml(path: Path) -> Any:
    """Parse ``path``; every failure is a SpecError naming the file and line."""
    try:
        text = _read(path)
    except FileNotFoundError:
        raise SpecError("file not found", path=str(path), hint="check the path") from None
    except IsADirectoryError:
        raise SpecError("is a directory, not a spec file", path=str(path)) from None
    except UnicodeDecodeError:
        raise SpecError("not UTF-8 text", path=str(path), hint="save the spec as UTF-8") from None
    except OSError as error:
        raise SpecError(f"cannot read: {error.strerror}", path=str(path)) from None
    try:
        document = _parse(text)
        _check_size(document)
        return document
    except SpecError as error:
        raise SpecError(error.message, path=str(path), line=error.line, hint=error.hint) from None
    except yaml.MarkedYAMLError as error:
        # The context mark is where the construct began (an unclosed bracket's line), the problem
        # mark where the parser gave up: the first is where the fix goes.
        mark = error.context_mark or error.problem_mark
        line = mark.line + 1 if mark is not None else None
        problem = error.problem or error.context or "invalid YAML"
        raise SpecError(f"invalid YAML: {problem}", path=str(path), line=line,
                        hint="check indentation and quoting") from None
    except yaml.reader.ReaderError as error:  # a character YAML does not allow, anywhere in the file
        line = text[: error.position].count("\n") + 1
        raise SpecError(f"invalid YAML: {error.reason} (character #x{error.character:04x})"
                        if isinstance(error.character, int) else f"invalid YAML: {error.reason}",
                        path=str(path), line=line, hint="remove the control character") from None
    except yaml.YAMLError as error:
        first = str(error).strip().splitlines()[0] if str(error).strip() else "cannot be read"
        raise SpecError(f"invalid YAML: {first}", path=str(path)) from None


def _read(path: Path) -> str:
    """The file's text: a regular file of at most MAX_SPEC_BYTES (a FIFO or /dev/zero would block
    or never end)."""
    import stat

    mode = path.stat().st_mode
    if stat.S_ISDIR(mode):
        raise IsADirectoryError(path)
    if not stat.S_ISREG(mode):
        raise SpecError("not a regular file", path=str(path), hint="give the spec's YAML file")
    with path.open("rb") as handle:
        data = handle.read(MAX_SPEC_BYTES + 1)
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError(f"larger than {MAX_SPEC_BYTES >> 20} MiB: not a spec", path=str(path),
                        hint="a spec is a short YAML file; cases are sampled, not listed by the million")
    return data.decode("utf-8")


def _check_size(document: Any) -> None:
    """Refuse a document whose aliases expand past MAX_VALUES values (or into themselves): each
    shared node is sized once, so this costs as little as the document's distinct nodes."""
    sizes: dict[int, int] = {}
    open_nodes: set[int] = set()

    def size(value: Any) -> int:
        key = id(value)
        if key in sizes:
            return sizes[key]
        if not isinstance(value, (LineDict, LineList)):
            return 1
        if key in open_nodes:
            raise SpecError("a YAML alias refers to the node that contains it", line=value.line,
                            hint="an anchor (&name) cannot be used inside itself")
        open_nodes.add(key)
        children = value.values() if isinstance(value, LineDict) else value
        total = 1
        for child in children:
            total += size(child)
            if total > MAX_VALUES:
                break
        open_nodes.discard(key)
        sizes[key] = total
        if total > MAX_VALUES:
            raise SpecError(f"the spec expands to more than {MAX_VALUES:,} values", line=value.line,
                            hint="YAML aliases (*name) nested inside each other multiply; write the values out")
        return total

    size(document)
