"""Present diagnostics: plain text (ruff-like), JSON, or GitHub Actions annotations.

Also the pieces a command needs around them: choosing codes with ``--select`` /
``--ignore``, the summary line and the exit code.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence

from ..diagnostics import CODES, Diagnostic, Severity

FORMATS = ("text", "json", "github")
GROUPS = frozenset(info.group for info in CODES.values())


class SelectionError(ValueError):
    """A ``--select``/``--ignore`` item that names no code or group."""


def parse_selection(items: Iterable[str] | None) -> tuple[str, ...]:
    """``["FOON4,syntax", "FOON205"]`` -> ``("FOON4", "syntax", "FOON205")``, checked."""
    out: list[str] = []
    for item in items or ():
        for token in item.split(","):
            token = token.strip()
            if not token:
                continue
            up = token.upper()
            if token.lower() in GROUPS:
                out.append(token.lower())
            elif any(code.startswith(up) for code in CODES) and up.startswith("FOON"):
                out.append(up)
            else:
                groups = ", ".join(sorted(GROUPS))
                raise SelectionError(
                    f"'{token}' is not a diagnostic code, code prefix or group "
                    f"(codes look like FOON401 or FOON4; groups are {groups})"
                )
    return tuple(out)


def _matches(code: str, selection: Sequence[str]) -> bool:
    group = CODES[code].group if code in CODES else ""
    return any(code.startswith(s) if s.startswith("FOON") else s == group for s in selection)


def select(diags: Iterable[Diagnostic], selected: Sequence[str] = (),
           ignored: Sequence[str] = ()) -> list[Diagnostic]:
    """Keep diagnostics matching ``selected`` (all when empty) and not ``ignored``."""
    return [
        d for d in diags
        if (not selected or _matches(d.code, selected)) and not _matches(d.code, ignored)
    ]


def counts(diags: Sequence[Diagnostic]) -> tuple[int, int]:
    errors = sum(1 for d in diags if d.is_error)
    return errors, len(diags) - errors


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def summary(diags: Sequence[Diagnostic], n_files: int) -> str:
    """``Found 3 problems (2 errors, 1 warning) in 2 of 111 files.`` or ``All checks passed``."""
    if not diags:
        return f"All checks passed ({_plural(n_files, 'file')})."
    errors, warnings = counts(diags)
    with_problems = len({d.path for d in diags})
    where = (f"in {_plural(n_files, 'file')}" if with_problems == n_files
             else f"in {with_problems} of {_plural(n_files, 'file')}")
    return (f"Found {_plural(len(diags), 'problem')} ({_plural(errors, 'error')}, "
            f"{_plural(warnings, 'warning')}) {where}.")


def format_text(diags: Sequence[Diagnostic], n_files: int, *, quiet: bool = False) -> str:
    lines = [str(d) for d in diags]
    if not quiet:
        lines.append(summary(diags, n_files))
    return "".join(line + "\n" for line in lines)


def format_json(diags: Sequence[Diagnostic], n_files: int) -> str:
    errors, warnings = counts(diags)
    doc = {
        "version": 1,
        "files": n_files,
        "summary": {
            "problems": len(diags),
            "errors": errors,
            "warnings": warnings,
            "files_with_problems": len({d.path for d in diags}),
        },
        "diagnostics": [d.to_json() for d in diags],
    }
    return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def github_line(d: Diagnostic) -> str:
    """One workflow command, e.g. ``::error file=a.txt,line=3,col=5,title=FOON401::...``."""
    kind = "error" if d.severity is Severity.ERROR else "warning"
    props = (f"file={_escape_property(d.path)},line={d.line},col={d.col},"
             f"title={_escape_property(d.code)}")
    return f"::{kind} {props}::{_escape_data(d.message)}"


def format_github(diags: Sequence[Diagnostic]) -> str:
    return "".join(github_line(d) + "\n" for d in diags)


def render(diags: Sequence[Diagnostic], n_files: int, fmt: str = "text", *,
           quiet: bool = False) -> str:
    if fmt == "json":
        return format_json(diags, n_files)
    if fmt == "github":
        return format_github(diags)
    return format_text(diags, n_files, quiet=quiet)


def exit_code(diags: Iterable[Diagnostic], *, strict: bool = False) -> int:
    """0 clean, 1 when an error (or, with ``strict``, any warning) remains."""
    for d in diags:
        if strict or d.is_error:
            return 1
    return 0
