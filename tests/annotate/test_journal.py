"""The autosave journal: records survive a kill, torn lines are skipped, saves clear it;
one journal per app; bad, planted or escaping records are set aside, never fatal."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest

from foon_tui.annotate.document import Fingerprint
from foon_tui.annotate.editing import ObjectDraft, StateDraft, UnitDraft
from foon_tui.annotate.journal import Journal, draft_from_json, draft_to_json
from foon_tui.parse import parse_text


def crashed(j: Journal) -> None:
    """What a kill -9 leaves: the files, and the lock released with the process."""
    j._fds.clear()
    os.close(j._lock)
    j._lock = None


def test_last_complete_record_wins_and_a_torn_line_is_skipped(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("//\n")
    j = Journal(tmp_path / "journal", tmp_path)
    fp = Fingerprint.of(path)
    j.record("a.txt", path, fp, "//\nO1\tegg\t1\n", None)
    j.record("a.txt", path, fp, "//\nO1\tegg\t0\n", {"motion": "crack"}, durable=False)
    with j.path_for("a.txt").open("ab") as f:
        f.write(b'{"v": 1, "time": 3, "display": "a.txt", "text": "half a li')  # kill -9 here
    crashed(j)
    j2 = Journal(tmp_path / "journal", tmp_path)
    [entry] = j2.pending()
    assert entry.text == "//\nO1\tegg\t0\n" and entry.draft["motion"] == "crack"
    assert entry.base == fp and entry.path == path
    assert j2.problems == []
    j2.discard(entry)
    assert j2.pending() == []


def test_edits_that_reached_the_file_are_not_offered(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("//\nsaved\n")
    j = Journal(tmp_path / "journal", tmp_path)
    j.record("a.txt", path, None, "//\nsaved\n", None)
    j.record("b.txt", tmp_path / "b.txt", None, "//\nnew file\n", None)
    crashed(j)
    assert [e.display for e in Journal(tmp_path / "journal", tmp_path).pending()] == ["b.txt"]


def test_big_journals_are_compacted_to_their_last_record(tmp_path, monkeypatch):
    from foon_tui.annotate import journal

    monkeypatch.setattr(journal, "COMPACT_BYTES", 200)
    j = Journal(tmp_path / "journal", tmp_path)
    for n in range(10):
        j.record("a.txt", tmp_path / "a.txt", None, f"//\nedit {n}\n" * 3, None)
    lines = j.path_for("a.txt").read_bytes().splitlines()
    assert len(lines) < 10
    assert json.loads(lines[-1])["text"] == "//\nedit 9\n" * 3
    assert j.error is None


# --- two apps on one workspace (issue 14, item 5) ---------------------------------

def test_two_instances_keep_their_own_journals_and_see_each_other(tmp_path):
    folder = tmp_path / ".foon" / "journal"
    one, two = Journal(folder, tmp_path), Journal(folder, tmp_path)
    assert one.path_for("a.txt") != two.path_for("a.txt")
    assert one.others() == [os.getpid()] and two.others() == [os.getpid()]
    one.record("a.txt", tmp_path / "a.txt", None, "//\nfrom one\n", None)
    two.record("a.txt", tmp_path / "a.txt", None, "//\nfrom two\n", None)
    two.clear("a.txt")  # two saved: one's journal is untouched
    assert one.path_for("a.txt").is_file()
    assert two.pending() == []  # one is running: its edits are its own
    two.record("a.txt", tmp_path / "a.txt", None, "//\nfrom two again\n", None)
    crashed(one)
    crashed(two)
    third = Journal(folder, tmp_path)
    texts = sorted(e.text for e in third.pending())
    assert texts == ["//\nfrom one\n", "//\nfrom two again\n"]  # every instance's edits


def test_a_clean_close_leaves_no_instance_folder_behind(tmp_path):
    folder = tmp_path / "journal"
    j = Journal(folder, tmp_path)
    j.record("a.txt", tmp_path / "a.txt", None, "//\n", None)
    j.clear("a.txt")
    j.close()
    assert list(folder.iterdir()) == []
    assert Journal(folder, tmp_path).others() == []


def test_adopting_an_entry_moves_it_into_the_running_journal(tmp_path):
    folder = tmp_path / "journal"
    old = Journal(folder, tmp_path)
    old.record("a.txt", tmp_path / "a.txt", None, "//\nkept\n", None)
    crashed(old)
    new = Journal(folder, tmp_path)
    [entry] = new.pending()
    new.adopt(entry)
    assert not old.mine.exists()
    assert b"kept" in new.path_for("a.txt").read_bytes()
    assert new.pending() == []


# --- untrusted journals (issue 14, items 6 and 12) ------------------------------

HOSTILE = Path(__file__).parents[1] / "fixtures" / "hostile"


def planted(tmp_path: Path, lines: bytes) -> tuple[Path, Path]:
    """A stopped instance's journal as a cloned workspace could carry it."""
    folder = tmp_path / ".foon" / "journal"
    dead = folder / "planted"
    dead.mkdir(parents=True)
    (dead / "lock").write_text("1\n")
    (dead / "x.jsonl").write_bytes(lines)
    return folder, dead / "x.jsonl"


@pytest.mark.parametrize("name", sorted(p.name for p in HOSTILE.glob("journal-bad-*.jsonl")))
def test_a_bad_record_is_set_aside_with_a_message(tmp_path, name):
    data = (HOSTILE / name).read_bytes().replace(b"@ROOT@", str(tmp_path).encode())
    folder, journal = planted(tmp_path, data)
    j = Journal(folder, tmp_path)
    assert j.pending() == []
    [problem] = j.problems
    assert problem.startswith(f"{journal}:") and "bad journal record" in problem
    assert not journal.exists()
    assert list(journal.parent.glob("x.jsonl.bad-*"))
    assert Journal(folder, tmp_path).pending() == []  # set aside: not read again


def test_a_record_whose_path_leaves_the_workspace_is_refused(tmp_path):
    outside = tmp_path / "elsewhere" / "victim.txt"
    ws = tmp_path / "ws"
    ws.mkdir()
    data = (HOSTILE / "journal-outside-path.jsonl").read_bytes().replace(
        b"@OUTSIDE@", str(outside).encode())
    folder, _journal = planted(ws, data)
    j = Journal(folder, ws)
    assert j.pending() == []
    assert "outside the workspace" in j.problems[0]


def test_a_symlink_at_the_journals_name_is_never_written_through(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    j = Journal(tmp_path / "journal", tmp_path)
    j.path_for("a.txt").symlink_to(victim)  # planted where the next record goes
    j.record("a.txt", tmp_path / "a.txt", None, "//\nsecret edits\n", None)
    assert victim.read_text() == "precious\n"
    assert j.error is not None and "cannot write the journal" in j.error


def test_the_journal_folder_is_private(tmp_path):
    j = Journal(tmp_path / "journal", tmp_path)
    assert stat.S_IMODE(os.stat(tmp_path / "journal").st_mode) == 0o700
    assert stat.S_IMODE(os.stat(j.mine).st_mode) == 0o700
    j.record("a.txt", tmp_path / "a.txt", None, "//\n", None)
    assert stat.S_IMODE(os.stat(j.path_for("a.txt")).st_mode) == 0o600


def test_a_planted_fifo_or_symlink_journal_is_not_read(tmp_path):
    target = tmp_path / "secret.txt"
    target.write_text('{"v": 1}\n')
    folder, journal = planted(tmp_path, b"")
    journal.unlink()
    journal.symlink_to(target)
    os.mkfifo(journal.with_name("y.jsonl"))
    j = Journal(folder, tmp_path)
    assert j.pending() == []  # returns at once: no read blocks on the FIFO
    assert len(j.problems) == 2 and target.read_text() == '{"v": 1}\n'


def test_draft_round_trip_keeps_the_unit_being_edited():
    unit = parse_text("//\nO1\tegg\t1\nS1\twhole\nM1\tcrack\t0:01\t0:02\nO1\tegg\t0\nS2\tcracked\n"
                      "//\n").subgraph.units[0]
    draft = UnitDraft(inputs=[ObjectDraft("egg", True, [StateDraft("whole", "")])],
                      motion="crack", start="0:01", end="0:0x",
                      outputs=[ObjectDraft("egg", False, [StateDraft("cracked", "[bowl")])])
    data = json.loads(json.dumps(draft_to_json(draft, 0, None)))
    assert data["index"] == 0 and data["end"] == "0:0x"
    back = draft_from_json(data, unit)
    assert back.like is unit and back.inputs[0].like is unit.inputs[0]
    assert back.outputs[0].states[0].relation == "[bowl"
    assert (back.motion, back.start, back.end) == ("crack", "0:01", "0:0x")
