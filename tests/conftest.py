"""Shared fixtures. ``gl_context``: the process's real llvmpipe context, checked clean after each test;
``library_compiler``: glslang with the wheel's library, the in-process backend."""
from __future__ import annotations

import os
from collections.abc import Iterator

import moderngl
import pytest

from shaderlab.compile import Compiler, find_compiler
from shaderlab.execute import get_context

pytest_plugins = ("pytester",)

# The cache (lint's findings, check's compiles) stays out of the other tests (they lint and check
# the same files again and again, and some count glslang's work); tests/test_lint_cache.py and
# tests/test_check_cache.py turn it on where they test it.
os.environ.setdefault("SHADERLAB_NO_CACHE", "1")


@pytest.fixture(scope="session")
def library_compiler() -> Compiler:
    found = find_compiler()
    if found.library is None:
        pytest.fail(f"the wheel's libglslang is not found next to {found.path}")
    return found


@pytest.fixture(scope="session")
def _session_gl_context() -> moderngl.Context:
    return get_context()


@pytest.fixture
def gl_context(_session_gl_context: moderngl.Context) -> Iterator[moderngl.Context]:
    """The shared context; a test that leaves a GL error behind fails here, never silently."""
    ctx = _session_gl_context
    assert ctx.error == "GL_NO_ERROR", "a GL error was pending before this test"
    yield ctx
    assert ctx.error == "GL_NO_ERROR"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Iterator[None]:
    """In CI every test runs: the compiler and the GL context are always there, so a skip is a
    failure, never a silent pass."""
    outcome = yield
    report = outcome.get_result()
    if os.environ.get("CI") and report.skipped and not hasattr(report, "wasxfail"):
        report.outcome = "failed"
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.longrepr = f"skipped in CI ({reason}): CI must run every test"
