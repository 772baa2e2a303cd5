"""The spec's two YAML parsers (libyaml's, and PyYAML's pure-Python one for the error messages)
read every YAML file in the repository to the same values with the same lines."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from shaderlab.spec import yaml_lines

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted(p for folder in ("shader_specs", "tests") for p in (ROOT / folder).rglob("*.y*ml") if p.is_file())


def _shape(value: Any) -> Any:
    if isinstance(value, yaml_lines.LineDict):
        return ("map", value.line, sorted(value.key_lines.items()), [(k, _shape(v)) for k, v in value.items()])
    if isinstance(value, yaml_lines.LineList):
        return ("list", value.line, value.item_lines, [_shape(v) for v in value])
    return (type(value).__name__, value)


def _read(path: Path, loader: Any) -> Any:
    try:
        document = yaml.load(path.read_text(encoding="utf-8"), Loader=loader)  # noqa: S506
        yaml_lines._check_size(document)  # an alias bomb stops here, before _shape expands it
        return _shape(document)
    except (yaml.YAMLError, UnicodeDecodeError, ValueError) as error:
        return ("error", type(error).__name__)
    except Exception as error:  # noqa: BLE001 - a SpecError (duplicate key) from the constructors
        return ("error", str(error))


def test_libyaml_is_used_here() -> None:
    assert yaml_lines._FastLoader is not None


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(ROOT)) for p in FILES])
def test_both_parsers_read_the_same_values_and_lines(path: Path) -> None:
    fast = _read(path, yaml_lines._FastLoader)
    if fast[0] == "error" and fast[1] != "SpecError":
        return  # a file libyaml rejects is parsed again by the pure-Python parser: nothing to compare
    assert fast == _read(path, yaml_lines._Loader)
