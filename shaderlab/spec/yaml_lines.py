"""YAML loading that remembers where every key and item came from (shaderlab.spec.lines), so
errors can name the line."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from shaderlab.errors import SpecError

# Re-exported for callers that parse YAML anyway (a rubric); modules a warm check imports take
# them from shaderlab.spec.lines, which imports no yaml.
from shaderlab.spec.lines import MAX_SPEC_BYTES as MAX_SPEC_BYTES
from shaderlab.spec.lines import MAX_VALUES, read_spec_bytes, spec_text
from shaderlab.spec.lines import LineDict as LineDict
from shaderlab.spec.lines import LineList as LineList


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
    return parse_yaml(path, read_spec_bytes(path))


def parse_yaml(path: Path, data: bytes) -> Any:
    """Parse ``data``, the bytes of ``path``; every failure is a SpecError naming the file and line."""
    text = spec_text(path, data)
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
