"""A killed app's mpv socket folder is removed on the next start; nobody else's is."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from foon_tui.video.controller import VideoController
from foon_tui.video.mpv.process import OWNER_FILE, make_private_dir, remove_stale_private_dirs
from tests.helpers.binaries import require_binary

REPO = Path(__file__).resolve().parents[2]
MAKER = """
import sys, time
from foon_tui.video.mpv.process import make_private_dir
print(make_private_dir(), flush=True)
sys.stdin.read()  # until the test kills us
"""


def child_dir(tmp_path: Path) -> tuple[subprocess.Popen, Path]:
    """A child process that made a private dir under tmp_path and waits."""
    env = {**os.environ, "TMPDIR": os.fspath(tmp_path)}
    child = subprocess.Popen([sys.executable, "-c", MAKER], stdout=subprocess.PIPE,
                             stdin=subprocess.PIPE, text=True, cwd=REPO, env=env)
    assert child.stdout is not None
    path = Path(child.stdout.readline().strip())
    assert path.parent == tmp_path and path.name.startswith("foon-mpv-")
    return child, path


def kill(child: subprocess.Popen) -> None:
    child.send_signal(signal.SIGKILL)  # no cleanup at all, as kill -9
    child.wait(10)


def test_only_a_killed_makers_folder_is_removed(tmp_path: Path) -> None:
    dead, stale = child_dir(tmp_path)
    alive, live = child_dir(tmp_path)
    try:
        kill(dead)
        assert stale.is_dir()  # left behind
        mine = Path(tempfile.mkdtemp(prefix="foon-mpv-", dir=tmp_path))  # no owner file
        loose = tmp_path / "foon-mpv-loose"
        loose.mkdir(mode=0o755)
        (loose / OWNER_FILE).write_text("999999999\n")  # dead, but not a 0700 folder
        (tmp_path / "foon-mpv-file").write_text("not a folder")
        assert remove_stale_private_dirs(tmp_path) == [stale]
        assert not stale.exists()
        assert live.is_dir() and mine.is_dir() and loose.is_dir()
    finally:
        alive.kill()
        alive.wait(10)


def test_a_reused_pid_does_not_keep_a_stale_folder(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(tempfile, "tempdir", os.fspath(tmp_path))
    own = make_private_dir()
    assert (own / OWNER_FILE).read_text().split()[0] == str(os.getpid())
    # A live pid with another start time: a later process was given the maker's pid.
    folder = tmp_path / "foon-mpv-reused"
    folder.mkdir(mode=0o700)
    (folder / OWNER_FILE).write_text(f"{os.getppid()} 1\n")
    assert remove_stale_private_dirs(tmp_path) == [folder]
    assert own.is_dir()  # this process's own folder stays


@pytest.mark.mpv
async def test_the_player_removes_a_killed_apps_folder_on_start(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    require_binary("mpv")
    child, stale = child_dir(tmp_path)
    kill(child)
    monkeypatch.setattr(tempfile, "tempdir", os.fspath(tmp_path))
    controller = VideoController(headless=True)
    try:
        state = await controller.start()
        assert state.status == "connected", state.message
        assert not stale.exists()
        assert state.socket is not None and Path(state.socket).parent.parent == tmp_path
    finally:
        await controller.stop()
