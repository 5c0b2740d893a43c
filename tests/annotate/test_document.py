"""Documents: read-only rules, undo/redo, ids, atomic saves that touch only edited lines,
conflicts detected by mtime, size and hash; live merges into the universal FOON."""

from __future__ import annotations

import os

import pytest

from foon_tui.annotate.document import (
    ConflictError,
    Document,
    Fingerprint,
    IdAllocator,
    ReadOnlyError,
    changed_on_disk,
    conflict_copy_path,
)
from foon_tui.annotate.editing import draft_from_unit
from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import open_workspace
from foon_tui.parse import parse_text
from foon_tui.validate import validate
from tests.helpers.app import demo_copy


def test_save_after_editing_one_unit_leaves_every_other_line_byte_identical(foon111, tmp_path):
    src = foon111 / "0001-whipped_cream.txt"  # CRLF, '# Source:' headers, Assumed times
    path = tmp_path / src.name
    data = src.read_bytes()
    path.write_bytes(data)
    doc = Document.open(path, src.name)
    assert not doc.read_only
    i = 3
    unit = doc.units[i]
    m = unit.motion
    span = m.spans[0]
    new_span = span.model_copy(update={"end": span.end.model_copy(update={"text": "9:59"})})
    doc.replace_unit(i, unit.model_copy(update={"motion": m.model_copy(
        update={"spans": (new_span,) + m.spans[1:]})}))
    doc.save()
    old_lines = data.split(b"\r\n")
    new_lines = path.read_bytes().split(b"\r\n")
    assert len(old_lines) == len(new_lines)
    changed = [n for n, (a, b) in enumerate(zip(old_lines, new_lines)) if a != b]
    assert len(changed) == 1
    assert new_lines[changed[0]].endswith(b"\t9:59")
    assert not doc.dirty and doc.fingerprint == Fingerprint.of(path)


def test_adding_and_removing_units_keeps_the_layout(foon111, tmp_path):
    src = foon111 / "0001-whipped_cream.txt"
    path = tmp_path / src.name
    data = src.read_bytes()
    path.write_bytes(data)
    doc = Document.open(path, src.name)
    n = len(doc.units)
    doc.add_unit(doc.units[0], 1)
    doc.remove_unit(1)
    assert doc.text().encode() == data
    doc.undo()
    assert len(doc.units) == n + 1
    doc.redo()
    doc.save()
    assert path.read_bytes() == data


@pytest.mark.parametrize("text, code", [
    (b"//\nO1\tegg\t1\nthis is not FOON\nM1\tcrack\t0:01\t0:02\nO1\tegg\t0\n//\n", "FOON101"),
    (b"//\nO1\tegg\t1\nM1\tcrack\nM2\tbeat\nO1\tegg\t0\n//\n", "FOON204"),
    (b"//\nO1\t\xff\t1\n", "UTF-8"),
])
def test_a_file_that_cannot_be_parsed_opens_read_only(tmp_path, text, code):
    path = tmp_path / "bad.txt"
    path.write_bytes(text)
    doc = Document.open(path, "bad.txt")
    assert doc.read_only and code in doc.read_only_reason
    with pytest.raises(ReadOnlyError):
        doc.remove_unit(0)
    with pytest.raises(ReadOnlyError):
        doc.save()
    assert path.read_bytes() == text


def test_real_defects_stay_editable(foon111, tmp_path):
    # 3:0s7 is a time error inside a line the editor keeps: the file can be fixed in the app
    path = tmp_path / "omelette.txt"
    path.write_bytes((foon111 / "0042-perfect_omelette.txt").read_bytes())
    assert not Document.open(path, "omelette.txt").read_only


def test_conflicts_are_found_by_size_mtime_and_hash(tmp_path):
    path = tmp_path / "a.txt"
    path.write_bytes(b"//\nO1\tegg\t1\nM1\tcrack\nO1\tegg\t0\n//\n")
    doc = Document.open(path, "a.txt")
    seen = doc.fingerprint
    assert not changed_on_disk(path, seen)
    os.utime(path, ns=(5, 5))  # touched, same bytes: not a change
    assert not changed_on_disk(path, seen)
    path.write_bytes(path.read_bytes().replace(b"crack", b"break"))  # same size, new bytes
    assert changed_on_disk(path, seen)
    doc.remove_unit(0)
    with pytest.raises(ConflictError):
        doc.save()
    assert b"break" in path.read_bytes()
    doc.save(force=True)
    assert path.read_bytes() == b"//\n"
    path.unlink()
    assert changed_on_disk(path, doc.fingerprint)


def test_a_same_size_rewrite_with_the_old_mtime_is_a_conflict(tmp_path):
    """``cp -p`` or rsync: new bytes, same size, the old mtime put back."""
    path = tmp_path / "a.txt"
    path.write_bytes(b"//\nO1\tegg\t1\nM1\tcrack\nO1\tegg\t0\n//\n")
    doc = Document.open(path, "a.txt")
    st = path.stat()
    path.write_bytes(path.read_bytes().replace(b"crack", b"break"))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert path.stat().st_mtime_ns == doc.fingerprint.mtime_ns
    assert changed_on_disk(path, doc.fingerprint, content=True)
    assert doc.changed_on_disk(content=True)
    doc.remove_unit(0)
    with pytest.raises(ConflictError):
        doc.save()
    assert b"break" in path.read_bytes()


def test_keep_both_copy_names():
    from pathlib import Path

    assert conflict_copy_path(Path("s/0001-x.txt"), "20260101-1200").name == \
        "0001-x.mine-20260101-1200.txt"
    assert conflict_copy_path(Path("s/x.foon.json"), "1").name == "x.mine-1.foon.json"


def test_ids_follow_the_file_then_the_workspace(tmp_path):
    sub = parse_text("//\nO4\tbowl\t0\nS2\tempty\nM3\tpour\nO4\tbowl\t0\nS9\tfull\n//\n").subgraph
    alloc = IdAllocator(sub, hints={"O": {"cup": 2, "egg": 4, "salt": 11}, "S": {}, "M": {}})
    assert alloc.get("O", "bowl") == 4  # the file's own id
    assert alloc.get("O", "cup") == 2  # the workspace's id, free here
    assert alloc.get("O", "egg") == 12  # the workspace's id is taken here: a new one
    assert alloc.get("O", "egg") == 12
    assert alloc.get("S", "hot") == 10
    assert alloc.get("M", "stir") == 4


def test_session_save_merges_live_and_reports_duplicates(tmp_path):
    root = demo_copy(tmp_path)
    s = Session(open_workspace(root))
    s.load()
    assert len(s.index) == 19
    tea = s.open(root / "subgraphs/green_tea.txt")
    pantry_toast = next(u for u in s.index if u.motion.label == "toast")
    report_dup = None
    tea.add_unit(pantry_toast.model_copy(update={"provenance": ()}))
    report_dup = s.save(tea)
    assert [d.message() for d in report_dup.duplicates] == [
        "Duplicate of a unit from universal/pantry.txt:3"]
    assert report_dup.added == 0 and len(s.index) == 19
    assert {p.file for p in s.provenance(pantry_toast)} == {
        "universal/pantry.txt", "subgraphs/green_tea.txt"}
    # editing a unit replaces it in the universal FOON: counts follow
    steep = tea.units[3]
    draft = draft_from_unit(steep)
    draft.motion = "brew"
    check = s.check(tea, draft, 3)
    tea.replace_unit(3, check.unit)
    report = s.save(tea)
    assert report.added == 1 and report.removed == 1
    assert "steep" not in s.index.motions and "brew" in s.index.motions
    # what the editor showed for the unit is what validation says of the saved file
    assert [str(d) for d in check.diagnostics] == [
        str(d) for d in validate(tea.result, s.context) if d.line >= check.first_line]
    assert [d.code for d in check.diagnostics] == ["FOON301"]  # brew has no success rate
