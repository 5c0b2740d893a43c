"""``foon --help`` and ``foon validate`` never import the heavy export/stats libraries."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("networkx", "pddl", "pyperplan", "lark", "textual", "rich.bar", "rich.table",
         "foon_tui.export", "foon_tui.stats")

PROBE = """\
import sys
from foon_tui.cli.dispatch import main
try:
    main(sys.argv[1:])
except SystemExit:
    pass
heavy = %r
print("LOADED:" + ",".join(sorted(m for m in sys.modules if m in heavy or m.split(".")[0] in heavy)))
"""


def _loaded(*argv: str) -> str:
    done = subprocess.run([sys.executable, "-c", PROBE % (HEAVY,), *argv], capture_output=True,
                          text=True, timeout=120, check=False)
    lines = [x for x in done.stdout.splitlines() if x.startswith("LOADED:")]
    assert lines, done.stderr
    return lines[-1].removeprefix("LOADED:")


def test_help_imports_none(tmp_path):
    assert _loaded("--help") == ""


def test_validate_imports_none(tmp_path):
    foon = tmp_path / "a.txt"
    foon.write_text("//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    assert _loaded("validate", str(foon)) == ""


def test_the_probe_sees_imports(tmp_path):
    foon = tmp_path / "a.txt"
    foon.write_text("//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    assert "networkx" in _loaded("export", str(foon), "--to", "graphml")
