"""`foon init`: a base universal FOON from --universal or asked in a terminal."""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import data_dir, open_workspace
from foon_tui.cli.dispatch import main

PANTRY = data_dir() / "demo/universal/pantry.txt"  # a real FOON file, un-indexed dialect


def universal_of(ws: Path) -> list[str]:
    return tomllib.loads((ws / "foon.toml").read_text())["workspace"]["universal"]


def units_loaded(ws: Path) -> int:
    s = Session(open_workspace(ws))
    s.load()
    return len(s.index)


def test_universal_is_written_as_given_and_loads(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "base").mkdir()
    (tmp_path / "base/pantry.txt").write_bytes(PANTRY.read_bytes())
    assert main(["init", ".", "--universal", "base/pantry.txt"]) == 0
    assert universal_of(tmp_path) == ["base/pantry.txt"]  # as given: same from the workspace
    assert units_loaded(tmp_path) > 0
    # a workspace elsewhere: the same file, named relative to the workspace
    assert main(["init", "ws", "--universal", "base/pantry.txt"]) == 0
    assert universal_of(tmp_path / "ws") == ["../base/pantry.txt"]
    assert units_loaded(tmp_path / "ws") == units_loaded(tmp_path)
    assert main(["init", "abs", "--universal", str(PANTRY)]) == 0
    assert universal_of(tmp_path / "abs") == [str(PANTRY)]
    out = capsys.readouterr().out
    assert "universal = []" not in out  # the hint is only for a workspace without one


@pytest.mark.parametrize("make, says", [
    (lambda d: d / "missing.txt", "no such file or folder"),
    (lambda d: (d / "notes.txt").write_text("just words\n") and d / "notes.txt",
     "no functional units found"),
    (lambda d: (os.mkfifo(d / "fifo.txt"), d / "fifo.txt")[1], "not a regular file"),
])
def test_a_universal_that_is_not_a_foon_file_is_refused(tmp_path, capsys, make, says):
    given = make(tmp_path)
    assert main(["init", str(tmp_path / "ws"), "--universal", str(given)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"foon init: --universal {given}: ") and says in err
    assert err.count("\n") == 1
    assert not (tmp_path / "ws").exists()  # nothing half made


def test_universal_with_demo_is_refused(tmp_path, capsys):
    assert main(["init", str(tmp_path / "ws"), "--demo", "--universal", str(PANTRY)]) == 2
    assert "the demo names its own" in capsys.readouterr().err


def _init(args: list[str], cwd: Path, stdin) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    return subprocess.run([sys.executable, "-m", "foon_tui", "init", *args], cwd=cwd,
                          stdin=stdin, capture_output=True, text=True, env=env, timeout=60)


def test_without_a_terminal_it_asks_nothing_and_says_what_to_do(tmp_path):
    done = _init(["ws"], tmp_path, subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    assert "Base universal FOON" not in done.stdout + done.stderr
    assert universal_of(tmp_path / "ws") == []
    assert "foon init --universal PATH" in done.stdout


def test_in_a_terminal_it_asks_until_the_answer_is_a_foon_file(tmp_path):
    primary, secondary = os.openpty()
    try:
        os.write(primary, f"nothere.txt\n{PANTRY}\n".encode())
        done = _init(["ws"], tmp_path, secondary)
    finally:
        os.close(secondary)
        os.close(primary)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("Base universal FOON") == 2  # asked again after the bad one
    assert "nothere.txt: no such file or folder; try again" in done.stderr
    assert universal_of(tmp_path / "ws") == [str(PANTRY)]
