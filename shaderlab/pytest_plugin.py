"""pytest plugin: ``pytest shader_specs/`` runs every spec, each case and each property as a test.

Registered through the ``pytest11`` entry point. A spec file is collected when it lies under a
path given on the command line (or under the ``shaderlab_specs`` ini paths) and its top level
names a ``vertex`` or ``fragment`` shader; other YAML is left alone. Each spec runs once (its GPU
work in an isolated child, as ``shaderlab check`` does); its items then report their own part.
Failures read like ``shaderlab check``'s report — the case, its inputs, expected and actual
values — never a traceback into shaderlab.
"""
from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

SPEC_SUFFIXES = (".yaml", ".yml")
# Reasons that fail the whole spec, so every item of it fails with the same message.
WHOLE_SPEC_REASONS = ("compile error", "link error", "driver error", "execution error", "timeout",
                      "crashed", "memory", "error", "missing output")


@pytest.fixture(scope="session")
def shader_stage() -> Any:
    """``shader_stage(path)``: a compiled ShaderStage, loaded once per session per file."""
    from shaderlab.testing import ShaderStage

    loaded: dict[Path, ShaderStage] = {}

    def load(path: str | Path) -> ShaderStage:
        key = Path(path).resolve()
        if key not in loaded:
            loaded[key] = ShaderStage.load(key)
        return loaded[key]

    return load


class ShaderCheckFailure(Exception):
    """A failed spec item; its text is the report, shown instead of a traceback."""


def _seconds(text: str) -> float:
    """A CPU-time limit: a positive number of seconds, at most a day (inf would overflow it)."""
    import argparse

    from shaderlab.sandbox.fork import cpu_seconds

    try:
        return cpu_seconds(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("shaderlab", "shaderlab shader specs")
    group.addoption("--shaderlab-shader", action="append", default=[], metavar="STAGE=PATH",
                    help="check another file for that stage, e.g. a student's shader")
    group.addoption("--shaderlab-samples", type=int, default=None, metavar="N",
                    help="cases drawn from each spec's input domains (default: the spec's own)")
    group.addoption("--shaderlab-seed", type=int, default=None, metavar="S", help="seed for sampled cases")
    group.addoption("--shaderlab-timeout", type=_seconds, default=10.0, metavar="SECONDS",
                    help="CPU-time limit per spec, properties included (default 10)")
    parser.addini("shaderlab_specs", type="paths", default=[],
                  help="folders whose spec files are collected even when not named on the command line")


def _roots(config: pytest.Config) -> list[Path]:
    roots = [Path(arg.split("::")[0]).resolve() for arg in config.args]
    roots += [Path(p).resolve() for p in config.getini("shaderlab_specs")]
    return roots


def _looks_like_spec(path: Path) -> bool:
    """Only specs that name a shader are collected: other YAML (CI config, rubrics) is left alone."""
    from shaderlab.spec.loader import top_level_keys

    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False
    return bool(top_level_keys(text) & {"vertex", "fragment"})


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    if file_path.suffix not in SPEC_SUFFIXES:
        return None
    resolved = file_path.resolve()
    if not any(resolved == root or root in resolved.parents for root in _roots(parent.config)):
        return None
    if not _looks_like_spec(file_path):
        return None
    return SpecFile.from_parent(parent, path=file_path)


class SpecFile(pytest.File):
    """One spec; runs it once, lazily, for all of its items."""

    _result: Any = None
    _error: str | None = None

    def collect(self) -> Iterator[pytest.Item]:
        from shaderlab.errors import ShaderlabError
        from shaderlab.spec import load_spec

        try:
            spec = load_spec(self.path)
        except ShaderlabError as error:
            yield SpecItem.from_parent(self, name="spec", kind="error", message=str(error), line=error.line)
            return
        except (Exception, RecursionError) as error:  # noqa: BLE001 - one spec never stops collection
            yield SpecItem.from_parent(self, name="spec", kind="error", message=_internal(self.path, error))
            return
        if spec.is_program:
            yield SpecItem.from_parent(self, name="program", kind="all", line=spec.line_of.get("mesh"))
            return
        for case in spec.cases:
            yield SpecItem.from_parent(self, name=case.name, kind="case", line=case.line)
        if any(v.domain is not None for v in spec.inputs.values()) and spec.samples > 0:
            yield SpecItem.from_parent(self, name="sampled cases", kind="sampled", line=spec.line_of.get("inputs"))
        if spec.properties is not None:
            for check in spec.properties.checks:
                yield SpecItem.from_parent(self, name=f"property {check}", kind="property",
                                           line=spec.line_of.get("properties"))

    def result(self) -> Any:
        if self._result is None and self._error is None:
            self._result, self._error = self._run()
        if self._error is not None:
            raise ShaderCheckFailure(self._error)
        return self._result

    def _run(self) -> tuple[Any, str | None]:
        from shaderlab.check.run import CheckOptions, check_spec
        from shaderlab.commands.check import parse_overrides
        from shaderlab.errors import ShaderlabError

        config = self.config
        try:
            overrides = parse_overrides(config.getoption("shaderlab_shader"))
            options = CheckOptions(samples=config.getoption("shaderlab_samples"),
                                   seed=config.getoption("shaderlab_seed"),
                                   timeout=config.getoption("shaderlab_timeout"))
            return check_spec(self.path, overrides, options), None
        except ShaderlabError as error:
            return None, str(error)
        except (Exception, RecursionError) as error:  # noqa: BLE001 - reported once, for every item
            return None, _internal(self.path, error)


def _internal(path: Path, error: BaseException) -> str:
    return f"{path}: internal error ({type(error).__name__}: {error}); please report this with the spec"


class SpecItem(pytest.Item):
    def __init__(self, *, kind: str, line: int | None = None, message: str | None = None, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.kind = kind
        self.line = line
        self.message = message

    def runtest(self) -> None:
        if self.kind == "error":
            raise ShaderCheckFailure(self.message or "bad spec")
        assert isinstance(self.parent, SpecFile)
        result = self.parent.result()
        text = _verdict(result, self.kind, self.name)
        if text is not None:
            raise ShaderCheckFailure(text)

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str:
        if isinstance(excinfo.value, ShaderCheckFailure):
            return str(excinfo.value)
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int | None, str]:
        # Not "file::name": pytest rewrites dots in such a domain ("length 0.5" would read "0::5").
        return self.path, (self.line - 1) if self.line else None, f"{self.path.name}: {self.name}"


def _verdict(result: Any, kind: str, name: str) -> str | None:
    """The failure text for one item, or None when its part passed."""
    from shaderlab.diagnostics import INTERFACE_NOTES
    from shaderlab.report.check_formats import (
        format_failure,
        format_result,
        property_lines,
        relative,
    )

    if kind == "property" and result.reason not in WHOLE_SPEC_REASONS:
        wanted = name.removeprefix("property ")
        found = [p for p in result.properties if p.name == wanted]
        if not found:
            pytest.skip(f"property {wanted} was not run (no examples)")
        return "\n".join(line for p in found if not p.passed for line in property_lines(result.spec, p)) or None
    if result.passed:
        return None
    if result.reason in WHOLE_SPEC_REASONS or kind == "all":
        return "\n".join(format_result(result))
    notes = [f"  {relative(d.path)}:{d.line or 1}: {d.code} {d.message}" for d in result.diagnostics
             if d.code in INTERFACE_NOTES]
    if kind == "case":
        mine = [f for f in result.failures if f.case == name]
        return "\n".join(notes + [line for f in mine for line in format_failure(result.spec, f, cause=True)]) if mine else None
    named = {f.case for f in result.failures if f.line is not None}
    sampled_failed = result.failed_cases - len(named)
    if sampled_failed <= 0:
        return None
    shown = [f for f in result.failures if f.line is None]
    lines = [f"{sampled_failed} sampled case(s) fail", *notes]
    lines += [f"  {s.name}: {s.failed} of {s.cases} cases fail" + (f"; {s.explanation}" if s.explanation else "")
              for s in result.outputs if s.failed]
    lines += [line for f in shown for line in format_failure(result.spec, f)]
    return "\n".join(lines)
