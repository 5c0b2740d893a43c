"""The autosave journal: records survive a kill, torn lines are skipped, saves clear it."""

from __future__ import annotations

import json

from foon_tui.annotate.document import Fingerprint
from foon_tui.annotate.editing import ObjectDraft, StateDraft, UnitDraft
from foon_tui.annotate.journal import Journal, draft_from_json, draft_to_json
from foon_tui.parse import parse_text


def test_last_complete_record_wins_and_a_torn_line_is_skipped(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("//\n")
    j = Journal(tmp_path / "journal")
    fp = Fingerprint.of(path)
    j.record("a.txt", path, fp, "//\nO1\tegg\t1\n", None)
    j.record("a.txt", path, fp, "//\nO1\tegg\t0\n", {"motion": "crack"}, durable=False)
    with j.path_for("a.txt").open("ab") as f:
        f.write(b'{"v": 1, "time": 3, "display": "a.txt", "text": "half a li')  # kill -9 here
    [entry] = j.pending()
    assert entry.text == "//\nO1\tegg\t0\n" and entry.draft == {"motion": "crack"}
    assert entry.base == fp and entry.path == path
    j.clear("a.txt")
    assert j.pending() == []


def test_edits_that_reached_the_file_are_not_offered(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("//\nsaved\n")
    j = Journal(tmp_path / "journal")
    j.record("a.txt", path, None, "//\nsaved\n", None)
    assert j.pending() == []
    j.record("b.txt", tmp_path / "b.txt", None, "//\nnew file\n", None)
    assert [e.display for e in j.pending()] == ["b.txt"]


def test_big_journals_are_compacted_to_their_last_record(tmp_path, monkeypatch):
    from foon_tui.annotate import journal

    monkeypatch.setattr(journal, "COMPACT_BYTES", 200)
    j = Journal(tmp_path / "journal")
    for n in range(10):
        j.record("a.txt", tmp_path / "a.txt", None, f"//\nedit {n}\n" * 3, None)
    lines = j.path_for("a.txt").read_bytes().splitlines()
    assert len(lines) < 10
    assert json.loads(lines[-1])["text"] == "//\nedit 9\n" * 3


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
