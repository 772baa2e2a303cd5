"""A spec's parse through the store (shaderlab.spec.document): the same document, lines and
errors as the parser's, cold and warm; what it cannot hold is parsed every time, and a broken
entry is a miss."""
from __future__ import annotations

import marshal
from pathlib import Path
from typing import Any

import pytest

from shaderlab.compile.cache import Store
from shaderlab.errors import SpecError
from shaderlab.spec import document
from shaderlab.spec.lines import LineDict, LineList
from shaderlab.spec.loader import load_spec
from shaderlab.spec.yaml_lines import load_yaml

ROOT = Path(__file__).parent.parent
SHIPPED = sorted((ROOT / "shader_specs").glob("*.yaml"))


def shape(value: Any) -> Any:
    """The document with its lines and types, for comparison."""
    if isinstance(value, LineDict):
        return ("d", value.line, [(k, value.key_lines[k], shape(v)) for k, v in value.items()])
    if isinstance(value, LineList):
        return ("l", value.line, value.item_lines, [shape(v) for v in value])
    return (type(value).__name__, repr(value))


def entries(store: Store) -> list[Path]:
    folder = store.root / document.NAMESPACE
    return sorted(p for p in folder.iterdir() if not p.name.startswith(".")) if folder.is_dir() else []


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_a_stored_parse_is_the_parsers_document(tmp_path: Path, path: Path) -> None:
    store = Store(tmp_path / "cache")
    parsed = shape(load_yaml(path))
    cold = shape(document.load_document(path, store))
    assert entries(store), "the parse was not stored"
    warm = shape(document.load_document(path, store))
    assert cold == warm == parsed


def test_a_spec_error_reads_the_same_from_a_stored_parse(tmp_path: Path) -> None:
    store = Store(tmp_path / "cache")
    spec = tmp_path / "bad.yaml"
    spec.write_text("name: bad\nfragment: a.frag\nsamples: -3\n")
    (tmp_path / "a.frag").write_text("void main() {}\n")
    messages = []
    for cache in (None, store, store):
        with pytest.raises(SpecError) as raised:
            load_spec(spec, cache)
        messages.append(str(raised.value))
    assert entries(store)
    assert messages[0] == messages[1] == messages[2]
    assert ":3:" in messages[0], messages[0]


def test_a_document_that_does_not_parse_has_no_entry(tmp_path: Path) -> None:
    store = Store(tmp_path / "cache")
    spec = tmp_path / "broken.yaml"
    spec.write_text("name: [unclosed\nfragment: a.frag\n")
    messages = []
    for _ in range(2):
        with pytest.raises(SpecError) as raised:
            document.load_document(spec, store)
        messages.append(str(raised.value))
    assert messages[0] == messages[1] and "invalid YAML" in messages[0]
    assert not entries(store)


def test_a_value_other_than_plain_scalars_is_parsed_every_time(tmp_path: Path) -> None:
    store = Store(tmp_path / "cache")
    spec = tmp_path / "dated.yaml"
    spec.write_text("name: x\ndescription: 2026-12-18\n")
    first = document.load_document(spec, store)
    assert not entries(store)
    assert shape(document.load_document(spec, store)) == shape(first) == shape(load_yaml(spec))


def test_a_changed_spec_misses_and_a_broken_entry_is_a_miss(tmp_path: Path) -> None:
    store = Store(tmp_path / "cache")
    spec = tmp_path / "s.yaml"
    spec.write_text("name: one\nsamples: 4\n")
    assert document.load_document(spec, store)["samples"] == 4
    spec.write_text("name: one\nsamples: 5\n")
    assert document.load_document(spec, store)["samples"] == 5
    for entry in entries(store):
        entry.write_bytes(b"not marshal data")
    assert document.load_document(spec, store)["samples"] == 5
    assert document._decode(marshal.dumps(("d", None, ()))) is None  # a mapping without its line
    assert document._decode(marshal.dumps(("s", None))) == (None,)  # an empty spec's document
