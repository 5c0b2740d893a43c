"""The workspace's own state in .foon/: kept across restarts, never trusted, never fatal."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from foon_tui.annotate.state import StateStore, initial_file, last_file, remember_file
from foon_tui.annotate.workspace import Workspace, init_workspace, open_workspace


@pytest.fixture
def ws(tmp_path: Path) -> Workspace:
    init_workspace(tmp_path)
    (tmp_path / "subgraphs" / "0001-a.txt").write_text("//\n")
    (tmp_path / "subgraphs" / "0002-b.txt").write_text("//\n")
    (tmp_path / "videos" / "b.mp4").write_bytes(b"")
    return open_workspace(tmp_path)


def test_state_survives_a_restart(ws: Workspace) -> None:
    store = StateStore(ws)
    assert store.load().last_file is None and store.message is None  # no file yet: empty
    assert store.remember_file("subgraphs/0002-b.txt", 3) is None
    assert store.set_pane_width("side", 48) is None
    assert store.choose_video("subgraphs/0002-b.txt", ws.root / "videos" / "b.mp4") is None
    assert store.path == ws.root / ".foon" / "state.json"

    again = StateStore(open_workspace(ws.root))  # a new run
    again.load()
    assert again.message is None
    assert again.last_file() == (ws.root / "subgraphs" / "0002-b.txt", 3)
    assert again.pane_width("side") == 48 and again.pane_width("units") is None
    assert again.chosen_video("subgraphs/0002-b.txt") == ws.root / "videos" / "b.mp4"
    assert again.chosen_video("subgraphs/0001-a.txt") is None
    # Forgetting a video, and the plain helpers keep the rest of the state.
    again.choose_video("subgraphs/0002-b.txt", None)
    remember_file(ws, "subgraphs/0001-a.txt")
    third = StateStore(ws)
    third.load()
    assert third.chosen_video("subgraphs/0002-b.txt") is None
    assert third.pane_width("side") == 48
    assert last_file(ws) == ws.root / "subgraphs" / "0001-a.txt"
    assert initial_file(ws) == ws.root / "subgraphs" / "0001-a.txt"


def test_saves_are_atomic_and_leave_no_temp_files(ws: Workspace) -> None:
    store = StateStore(ws)
    for width in range(10, 20):
        store.set_pane_width("side", width)
    assert sorted(p.name for p in store.path.parent.iterdir() if p.is_file()) == ["state.json"]
    assert json.loads(store.path.read_text())["panes"] == {"side": 19}


@pytest.mark.parametrize("text", ["{not json", "[1, 2]", "\xff\xfe", "null", '"x"'])
def test_a_corrupt_state_file_is_ignored_with_a_message(ws: Workspace, text: str) -> None:
    path = ws.root / ".foon" / "state.json"
    path.parent.mkdir(exist_ok=True)
    path.write_bytes(text.encode("latin-1"))
    store = StateStore(ws)
    state = store.load()
    assert state.last_file is None and state.panes == {} and state.videos == {}
    assert store.message is not None and store.message.startswith(".foon/state.json: ignored")
    assert "\n" not in store.message
    # The first file is opened instead, and the next change rewrites the file.
    assert initial_file(ws) == ws.root / "subgraphs" / "0001-a.txt"
    store.set_pane_width("side", 30)
    assert json.loads(path.read_text())["panes"] == {"side": 30}


def test_entries_that_leave_the_workspace_are_dropped(ws: Workspace, tmp_path: Path) -> None:
    outside = tmp_path.parent / "outside.mp4"
    (ws.root / "videos" / "escape").symlink_to(tmp_path.parent)
    path = ws.root / ".foon" / "state.json"
    path.parent.mkdir(exist_ok=True)
    path.write_text(json.dumps({
        "last_file": "../../etc/passwd",
        "last_unit": 2,
        "panes": {"side": 40, "units": -5, "editor": "wide", "video": True},
        "videos": {"subgraphs/0002-b.txt": "videos/b.mp4",
                   "subgraphs/0001-a.txt": os.fspath(outside),
                   "../x.txt": "videos/b.mp4",
                   "subgraphs/c.txt": "videos/escape/outside.mp4"},
        "future": "kept out",
    }))
    store = StateStore(ws)
    state = store.load()
    assert state.last_file is None and state.last_unit is None
    assert state.panes == {"side": 40}
    assert state.videos == {"subgraphs/0002-b.txt": "videos/b.mp4"}
    assert store.message is not None
    assert "ignored part of the saved state: last_file '../../etc/passwd'" in store.message
    assert "(and 6 more)" in store.message
    # A video outside the workspace is not remembered either.
    assert "only a video inside the workspace" in store.choose_video("subgraphs/0001-a.txt",
                                                                     outside)
    assert "subgraphs/0001-a.txt" not in store.state.videos


def test_a_last_file_that_is_gone_is_not_opened(ws: Workspace) -> None:
    StateStore(ws).remember_file("subgraphs/0002-b.txt")
    (ws.root / "subgraphs" / "0002-b.txt").unlink()
    assert last_file(ws) is None
    assert initial_file(ws) == ws.root / "subgraphs" / "0001-a.txt"


def test_state_is_not_read_or_written_through_a_symlink(ws: Workspace, tmp_path: Path) -> None:
    target = tmp_path.parent / f"{tmp_path.name}-target.json"
    target.write_text(json.dumps({"panes": {"side": 50}}))
    path = ws.root / ".foon" / "state.json"
    path.parent.mkdir(exist_ok=True)
    path.symlink_to(target)
    store = StateStore(ws)
    assert store.load().panes == {}
    assert (store.message or "").startswith(".foon/state.json: ignored the saved state")
    assert store.set_pane_width("side", 20) is None
    assert json.loads(target.read_text()) == {"panes": {"side": 50}}  # not written through
    assert not path.is_symlink() and json.loads(path.read_text())["panes"] == {"side": 20}


def test_a_state_folder_that_leads_out_of_the_workspace_is_not_used(
        ws: Workspace, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    elsewhere = tmp_path.parent / f"{tmp_path.name}-elsewhere"
    elsewhere.mkdir()
    user = tmp_path.parent / f"{tmp_path.name}-user-state"
    monkeypatch.setenv("XDG_STATE_HOME", str(user))
    if (ws.root / ".foon").exists():
        (ws.root / ".foon").rename(ws.root / ".foon-old")
    (ws.root / ".foon").symlink_to(elsewhere)  # planted in a cloned workspace
    store = StateStore(ws)
    assert store.set_pane_width("side", 20) is None
    assert list(elsewhere.iterdir()) == []
    assert store.path.is_relative_to(user)  # kept per workspace in the user's state folder
    again = StateStore(open_workspace(ws.root))
    again.load()
    assert again.pane_width("side") == 20


def test_pane_widths_are_checked(ws: Workspace) -> None:
    with pytest.raises(ValueError, match="pane width 0 is not 1..1000 cells"):
        StateStore(ws).set_pane_width("side", 0)
