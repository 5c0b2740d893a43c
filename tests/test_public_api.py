"""The public face survives the layout: the README's imports, the console script, the hook."""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
README = (REPO / "README.md").read_text()
IMPORTS = sorted({(m, n.strip()) for block in re.findall(r"```python\n(.*?)```", README, re.S)
                  for m, names in re.findall(r"^from (foon_tui[\w.]*) import (.+)$", block, re.M)
                  for n in names.split(",")})


def test_the_readme_shows_python_imports():
    assert len(IMPORTS) >= 5, IMPORTS


@pytest.mark.parametrize("module, name", IMPORTS)
def test_readme_imports_work(module, name):
    assert hasattr(importlib.import_module(module), name), f"from {module} import {name}"


def test_console_script_and_cli_main_resolve():
    script = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["scripts"]["foon"]
    module, _, attr = script.partition(":")
    assert module == "foon_tui.cli" and callable(getattr(importlib.import_module(module), attr))
    from foon_tui.cli import main
    from foon_tui.cli.dispatch import main as dispatch_main

    assert main is dispatch_main  # `foon_tui.cli:main`, as scripts of earlier installs name it


@pytest.mark.parametrize("entry", ["foon_tui.hook", "foon_tui.cli.hook"])
def test_both_hook_entries_validate(tmp_path, entry):
    bad = tmp_path / "broken.txt"
    bad.write_text("//\nO1\tbowl\t0\nS1\tempty\nM1\tpour\t0:09\t0:05\nO1\tbowl\t0\nS2\tfull\n//\n")
    proc = subprocess.run([sys.executable, "-m", entry, str(bad)], capture_output=True,
                          text=True, check=False, cwd=REPO)
    assert proc.returncode == 1 and "broken.txt:4:14: FOON402" in proc.stdout, proc.stderr
