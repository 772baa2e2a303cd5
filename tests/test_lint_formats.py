"""Every lint output format over the same hand-built findings, and the command's --format."""
from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from shaderlab.cli import main
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.lint.codes import catalog as rule_catalog
from shaderlab.report.lint_formats import (
    FORMATS,
    LintReport,
    artifact_uri,
    escape_property,
    format_github,
    format_json,
    format_junit,
    format_sarif,
    format_text,
)

ROOT = Path.cwd()  # the findings' relative paths are relative to it
FINDINGS = [
    Diagnostic("shaders/a b.frag", 3, 12, "GL003", Severity.ERROR, "'foo': undeclared identifier", "glslang"),
    Diagnostic("shaders/a b.frag", 5, None, "GL020", Severity.WARNING, "'#extension': odd, 100%\nsure", "glslang"),
    Diagnostic("shaders/p.frag", None, None, "GL012", Severity.ERROR, "Linking fragment stage: Missing entry point", "glslang"),
]
REPORT = LintReport(FINDINGS, ["shaders/a b.frag", "shaders/p.frag", "shaders/ok.vert"],
                    ["gone.frag: no such file or directory"], rule_catalog(), root=ROOT)


def test_text() -> None:
    assert format_text(REPORT) == (
        "shaders/a b.frag:3:12: GL003 'foo': undeclared identifier\n"
        "shaders/a b.frag:5: GL020 '#extension': odd, 100% sure\n"  # one line per finding
        "shaders/p.frag: GL012 Linking fragment stage: Missing entry point\n"
        "2 errors, 1 warning in 2 files (3 files checked); 1 could not be checked\n"
    )
    assert format_text(LintReport([], ["a.frag"])) == "1 file checked, no problems\n"


def test_json() -> None:
    document = json.loads(format_json(REPORT))
    assert document["summary"] == {"error": 2, "warning": 1, "note": 0}
    assert document["errors"] == ["gone.frag: no such file or directory"]
    assert document["files_checked"] == ["shaders/a b.frag", "shaders/p.frag", "shaders/ok.vert"]
    assert document["diagnostics"][2] == {
        "path": "shaders/p.frag", "line": None, "column": None, "code": "GL012",
        "severity": "error", "message": "Linking fragment stage: Missing entry point", "source": "glslang"}


def test_sarif_is_what_github_code_scanning_reads(tmp_path: Path) -> None:
    document = json.loads(format_sarif(REPORT))
    assert (document["version"], document["$schema"]) == (
        "2.1.0", "https://json.schemastore.org/sarif-2.1.0.json")
    [run] = document["runs"]
    rules = run["tool"]["driver"]["rules"]
    ids = [rule["id"] for rule in rules]
    assert ids == sorted(ids) and {"GL003", "GL012", "GL020", "SL101", "SL102"} <= set(ids)
    assert rules[ids.index("SL101")] == {
        "id": "SL101", "name": "unfed-fragment-input",
        "shortDescription": {"text": "a fragment input that no vertex output writes"},
        "defaultConfiguration": {"level": "error"}}
    first, second, third = run["results"]
    assert first == {
        "ruleId": "GL003", "level": "error", "ruleIndex": ids.index("GL003"),
        "message": {"text": "'foo': undeclared identifier"},
        "locations": [{"physicalLocation": {
            "artifactLocation": {"uri": "shaders/a%20b.frag", "uriBaseId": "%SRCROOT%"},
            "region": {"startLine": 3, "startColumn": 12}}}]}
    assert second["level"] == "warning"
    assert second["locations"][0]["physicalLocation"]["region"] == {"startLine": 5}
    # GitHub needs a startLine: a finding without one sits on line 1 of its file.
    assert third["locations"][0]["physicalLocation"]["region"] == {"startLine": 1}
    assert run["invocations"] == [{"executionSuccessful": False, "toolExecutionNotifications": [
        {"level": "error", "message": {"text": "gone.frag: no such file or directory"}}]}]


def test_sarif_uris_are_relative_to_the_root_or_absolute(tmp_path: Path) -> None:
    assert artifact_uri(str(tmp_path / "x" / "a.frag"), tmp_path) == "x/a.frag"
    assert artifact_uri("/elsewhere/a.frag", tmp_path) == "file:///elsewhere/a.frag"


def test_sarif_root_is_the_repository(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / ".git").mkdir()
    (tmp_path / "sub").mkdir()
    monkeypatch.chdir(tmp_path / "sub")
    [result] = json.loads(format_sarif(LintReport([FINDINGS[0]], ["a.frag"])))["runs"][0]["results"]
    location = result["locations"][0]["physicalLocation"]["artifactLocation"]
    assert location == {"uri": "sub/shaders/a%20b.frag", "uriBaseId": "%SRCROOT%"}


def test_github_annotations_are_escaped() -> None:
    assert format_github(REPORT).splitlines() == [
        "::error file=shaders/a b.frag,line=3,col=12,title=GL003::'foo': undeclared identifier",
        "::warning file=shaders/a b.frag,line=5,title=GL020::'#extension': odd, 100%25%0Asure",
        "::error file=shaders/p.frag,title=GL012::Linking fragment stage: Missing entry point",
        "::error::gone.frag: no such file or directory",
        "2 errors, 1 warning in 2 files (3 files checked); 1 could not be checked",
    ]
    assert escape_property("a:b,c%\r\n") == "a%3Ab%2Cc%25%0D%0A"


def test_junit_has_a_case_per_file() -> None:
    suite = ET.fromstring(format_junit(REPORT))
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("4", "2", "1")
    cases = {case.get("name"): case for case in suite.iter("testcase")}
    assert list(cases) == ["shaders/a b.frag", "shaders/p.frag", "shaders/ok.vert", "gone.frag"]
    failure = cases["shaders/a b.frag"].find("failure")
    assert failure is not None and failure.get("message") == "GL003 'foo': undeclared identifier"
    assert cases["shaders/ok.vert"].find("failure") is None
    assert cases["gone.frag"].find("error") is not None


def test_junit_strict_fails_on_warnings() -> None:
    only_warning = [FINDINGS[1]]
    lenient = ET.fromstring(format_junit(LintReport(only_warning, ["shaders/a b.frag"])))
    strict = ET.fromstring(format_junit(LintReport(only_warning, ["shaders/a b.frag"], strict=True)))
    assert (lenient.get("failures"), strict.get("failures")) == ("0", "1")


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_every_format_from_the_command(
    name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    Path("bad.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = foo; }\n")
    output = tmp_path / "report.out"
    assert main(["lint", "--format", name, "-o", str(output), "bad.frag"]) == 1
    assert capsys.readouterr() == ("", "")
    text = output.read_text()
    assert "'foo': undeclared identifier" in text
    if name in ("json", "sarif"):
        json.loads(text)
    if name == "junit":
        ET.fromstring(text)


def test_glslang_printing_its_built_ins_leaves_a_json_report_whole(tmp_path: Path) -> None:
    # A compute shader without #version: glslang cannot build that stage's built-ins and prints
    # them, with "Unable to parse built-ins", on its standard output.
    (tmp_path / "kernel.comp").write_text("__kernel void templateKernel(__global int* a) {}\n")
    (tmp_path / "ok.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    done = subprocess.run([sys.executable, "-m", "shaderlab", "lint", "--no-cache", "--format", "json",
                           str(tmp_path)], capture_output=True, text=True, check=False, timeout=120)
    report = json.loads(done.stdout)
    assert done.returncode == 1
    assert {d["code"] for d in report["diagnostics"] if d["path"].endswith("kernel.comp")} >= {"GL001"}
    assert "built-ins" not in done.stdout + done.stderr
