"""Output formats, code selection, summary line and exit codes."""

from __future__ import annotations

import json

import pytest

from foon_tui.cli.report import (
    SelectionError,
    exit_code,
    format_github,
    format_json,
    format_text,
    parse_selection,
    render,
    select,
    summary,
)
from foon_tui.diagnostics import Diagnostic

ERR = Diagnostic(path="a.txt", line=3, col=14, code="FOON402",
                 message="end 0:05 is before start 0:09; fix whichever time is wrong")
WARN = Diagnostic(path="b.txt", line=57, col=1, code="FOON205",
                  message="unit repeats the unit on line 19")
SYNTAX = Diagnostic(path="a.txt", line=1, col=2, code="FOON104",
                    message="motion flag '00' must be 0 (not moved) or 1 (moved)")


def test_summary_lines():
    assert summary([], 111) == "All checks passed (111 files)."
    assert summary([], 1) == "All checks passed (1 file)."
    assert summary([ERR], 1) == "Found 1 problem (1 error, 0 warnings) in 1 file."
    assert summary([ERR, WARN, SYNTAX], 111) == \
        "Found 3 problems (2 errors, 1 warning) in 2 of 111 files."
    assert summary([ERR, WARN], 2) == "Found 2 problems (1 error, 1 warning) in 2 files."


def test_text_format():
    assert format_text([ERR, WARN], 2) == (
        "a.txt:3:14: FOON402 end 0:05 is before start 0:09; fix whichever time is wrong\n"
        "b.txt:57:1: FOON205 unit repeats the unit on line 19\n"
        "Found 2 problems (1 error, 1 warning) in 2 files.\n"
    )
    assert format_text([ERR], 1, quiet=True).count("\n") == 1
    assert format_text([], 3, quiet=True) == ""


def test_json_format():
    doc = json.loads(format_json([ERR, WARN], 5))
    assert doc["version"] == 1 and doc["files"] == 5
    assert doc["summary"] == {"problems": 2, "errors": 1, "warnings": 1,
                              "files_with_problems": 2}
    assert doc["diagnostics"][0] == {
        "path": "a.txt", "line": 3, "col": 14, "code": "FOON402", "severity": "error",
        "group": "time", "message": ERR.message}
    assert doc["diagnostics"][1]["severity"] == "warning"
    assert json.loads(format_json([], 0))["diagnostics"] == []


def test_github_format_and_escaping():
    assert format_github([ERR, WARN]) == (
        "::error file=a.txt,line=3,col=14,title=FOON402::"
        "end 0:05 is before start 0:09; fix whichever time is wrong\n"
        "::warning file=b.txt,line=57,col=1,title=FOON205::unit repeats the unit on line 19\n"
    )
    odd = Diagnostic(path="dir,x/a:b.txt", line=1, col=1, code="FOON101",
                     message="100% broken\nline")
    assert format_github([odd]) == \
        "::error file=dir%2Cx/a%3Ab.txt,line=1,col=1,title=FOON101::100%25 broken%0Aline\n"


def test_render_dispatches():
    assert render([ERR], 1, "github").startswith("::error ")
    assert render([ERR], 1, "json").startswith("{")
    assert render([ERR], 1, "text").startswith("a.txt:3:14:")


def test_selection_by_code_prefix_and_group():
    diags = [ERR, WARN, SYNTAX]
    assert select(diags) == diags
    assert select(diags, parse_selection(["FOON4"])) == [ERR]
    assert select(diags, parse_selection(["foon104,time"])) == [ERR, SYNTAX]
    assert select(diags, parse_selection(["structure"])) == [WARN]
    assert select(diags, (), parse_selection(["FOON1", "FOON205"])) == [ERR]
    assert select(diags, parse_selection(["FOON"]), parse_selection(["syntax"])) == [ERR, WARN]


@pytest.mark.parametrize("bad", ["FOON999", "E501", "spelling", "FOON40x"])
def test_selection_rejects_unknown_items(bad):
    with pytest.raises(SelectionError, match=bad):
        parse_selection([bad])


def test_exit_codes():
    assert exit_code([]) == 0
    assert exit_code([WARN]) == 0
    assert exit_code([WARN], strict=True) == 1
    assert exit_code([ERR, WARN]) == 1
