"""A live workspace: subgraph and kitchen files added, changed or deleted while the app runs."""

from __future__ import annotations

import json
import queue
import threading
from pathlib import Path

import pytest

from foon_tui.annotate.session import Session
from foon_tui.annotate.watch import ChangeSet, WorkspaceWatcher, relevant
from foon_tui.annotate.workspace import init_workspace, open_workspace
from tests.helpers.sandwich import BASE, KITCHEN, RECIPE

TIMEOUT = 20.0
SUB = "subgraphs/0200-cheese_sandwich.txt"


@pytest.fixture
def session(tmp_path: Path) -> Session:
    init_workspace(tmp_path)
    (tmp_path / SUB).write_text(RECIPE)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    s = Session(open_workspace(tmp_path))
    s.load()
    return s


def test_refresh_picks_up_new_changed_and_deleted_files(session: Session) -> None:
    root = session.ws.root
    assert session.in_universal(SUB) and not session.refresh()  # nothing changed yet
    new = root / "subgraphs" / "0300-toast.txt"
    new.write_text(BASE)
    assert not session.in_universal("subgraphs/0300-toast.txt")  # not read yet
    changes = session.refresh()
    assert changes.added == ["subgraphs/0300-toast.txt"] and not changes.changed
    assert session.in_universal("subgraphs/0300-toast.txt")
    assert [p.file for u in session.index for p in session.provenance(u)
            if p.file == "subgraphs/0300-toast.txt"] == ["subgraphs/0300-toast.txt"]
    # Changed on disk: out of the universal FOON until it is read again.
    (root / SUB).write_text(RECIPE.replace("0:04\t0:06", "0:04\t0:07").replace("whole", "stale"))
    assert not session.in_universal(SUB)
    changes = session.refresh()
    assert changes.changed == [SUB] and session.in_universal(SUB)
    assert "stale" in session.vocabulary("states")
    # Deleted: its units leave the universal FOON.
    new.unlink()
    changes = session.refresh()
    assert changes.removed == ["subgraphs/0300-toast.txt"]
    assert "subgraphs/0300-toast.txt" not in session.results
    assert not any(p.file == "subgraphs/0300-toast.txt"
                   for u in session.index for p in session.provenance(u))
    assert changes.describe() == "deleted: subgraphs/0300-toast.txt"


def test_kitchens_come_and_go(session: Session) -> None:
    root = session.ws.root
    assert session.kitchen_names == ["kitchen.json"]
    (root / "kitchens" / "empty.json").write_text("[]")
    changes = session.refresh()
    assert changes.kitchens == ["kitchens/empty.json"]
    assert session.kitchen_names == ["kitchen.json", "kitchens/empty.json"]
    (root / "kitchen.json").write_text(json.dumps(KITCHEN[:1]))
    assert session.refresh().kitchens == ["kitchen.json"]
    assert len(session.kitchen("kitchen.json")) == 1
    (root / "kitchens" / "bad.json").write_text("{not json")
    changes = session.refresh()
    assert changes.problems and "bad.json" in changes.problems[0]
    assert "kitchens/bad.json" not in session.kitchen_names


def test_a_saved_file_is_not_picked_up_again(session: Session) -> None:
    doc = session.open(session.ws.root / SUB)
    doc.remove_unit(1)
    session.save(doc)
    assert session.in_universal(SUB) and not session.refresh()


def test_only_foon_files_and_kitchens_outside_dot_foon_matter(tmp_path: Path) -> None:
    assert relevant(tmp_path / "subgraphs" / "a.txt")
    assert relevant(tmp_path / "kitchens" / "k.json")
    assert relevant(tmp_path / "x.foon.json")
    assert not relevant(tmp_path / ".foon" / "conflicts" / "a.mine-1.txt")
    assert not relevant(tmp_path / ".git" / "a.txt")
    assert not relevant(tmp_path / "videos" / "clip.mp4")


def test_the_watcher_reports_new_kitchens_and_subgraphs(session: Session) -> None:
    root = session.ws.root
    batches: queue.Queue[ChangeSet] = queue.Queue()
    stop = threading.Event()

    def run() -> None:
        for batch in WorkspaceWatcher(session.ws, debounce_ms=50).changes(stop):
            batches.put(batch)

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    try:
        # Wait until the watcher is up: it reports a probe file we keep touching.
        probe = root / "probe.json"
        for attempt in range(40):
            probe.write_text(str(attempt))
            try:
                if probe in batches.get(timeout=0.5).paths:
                    break
            except queue.Empty:
                continue
        else:
            raise AssertionError("the watcher never reported a change")
        kitchen = root / "kitchens" / "late.json"
        kitchen.write_text(json.dumps(KITCHEN))
        sub = root / "subgraphs" / "0300-toast.txt"
        sub.write_text(BASE)
        (root / ".foon").mkdir(exist_ok=True)
        (root / ".foon" / "ignored.txt").write_text("//\n")
        seen: set[Path] = set()
        while not {kitchen, sub} <= seen:
            seen |= batches.get(timeout=TIMEOUT).paths
        assert root / ".foon" / "ignored.txt" not in seen
        changes = session.refresh()
        assert changes.added == ["subgraphs/0300-toast.txt"]
        assert changes.kitchens == ["kitchens/late.json"]
        assert session.in_universal("subgraphs/0300-toast.txt")
    finally:
        stop.set()
        thread.join(TIMEOUT)
    assert not thread.is_alive()
