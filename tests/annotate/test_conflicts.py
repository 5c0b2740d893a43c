"""A file changed on disk while edited: keep-both copies, the diff, the three-way merge."""

from __future__ import annotations

from pathlib import Path

import pytest

from foon_tui.annotate.conflicts import (
    adopt_merge,
    diff_text,
    keep_both,
    merge_texts,
    three_way,
)
from foon_tui.annotate.document import ConflictError, Document, conflict_copy_path
from foon_tui.annotate.private import PrivateError
from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import init_workspace, open_workspace
from foon_tui.parse import parse_text

UNIT = "O{n}\tbowl\t0\nS1\tempty\nM{n}\t{motion}\t0:0{n}\t0:0{m}\nO{n}\tbowl\t0\nS2\tfull\n//\n"


def subgraph(*motions: str) -> str:
    return "# Source:\tclip.mp4\n//\n" + "".join(
        UNIT.format(n=i + 1, m=i + 2, motion=m) for i, m in enumerate(motions))


@pytest.fixture
def doc(tmp_path: Path) -> Document:
    init_workspace(tmp_path)
    path = tmp_path / "subgraphs" / "0001-soup.txt"
    path.write_text(subgraph("pour", "stir", "heat"))
    return Document.open(path, "subgraphs/0001-soup.txt")


def edit_motion(doc: Document, index: int, motion: str) -> None:
    text = UNIT.format(n=index + 1, m=index + 2, motion=motion)
    doc.replace_unit(index, parse_text("//\n" + text).subgraph.units[0])


def test_keep_both_goes_to_the_conflicts_folder_outside_the_workspace_files(
        doc: Document, tmp_path: Path) -> None:
    copy = conflict_copy_path(doc.path, "20261216-011226")
    assert copy == tmp_path / ".foon" / "conflicts" / "0001-soup.mine-20261216-011226.txt"
    doc.save_copy(copy)
    ws = open_workspace(tmp_path)
    assert ws.conflicts_dir == copy.parent
    # Even with the whole workspace as the subgraph folder, .foon/ is not a subgraph.
    (tmp_path / "foon.toml").write_text('[workspace]\nsubgraphs = ["."]\n')
    ws = open_workspace(tmp_path)
    assert [ws.rel(p) for p in ws.subgraph_files()] == ["subgraphs/0001-soup.txt"]
    session = Session(ws)
    session.load()
    assert list(session.results) == ["subgraphs/0001-soup.txt"]
    # Outside any workspace, the copy stays beside the file; an explicit folder wins.
    loose = tmp_path.parent / f"{tmp_path.name}-loose"
    loose.mkdir()
    assert conflict_copy_path(loose / "x.foon.json", "1") == loose / "x.mine-1.foon.json"
    assert conflict_copy_path(loose / "x.txt", "1", tmp_path) == tmp_path / "x.mine-1.txt"


def test_the_diff_shows_both_versions(doc: Document) -> None:
    edit_motion(doc, 1, "whisk")
    disk = doc.path.read_text().replace("heat", "boil")
    diff = diff_text(disk, doc.text(), doc.display)
    assert diff.startswith("--- subgraphs/0001-soup.txt (on disk)\n"
                           "+++ subgraphs/0001-soup.txt (yours)\n")
    assert "-M2\tstir\t0:02\t0:03\n+M2\twhisk\t0:02\t0:03\n" in diff
    assert "-M3\tboil\t0:03\t0:04\n+M3\theat\t0:03\t0:04\n" in diff
    assert diff_text(disk, disk, doc.display) == ""


def test_changes_to_different_units_merge(doc: Document) -> None:
    edit_motion(doc, 0, "ladle")  # the annotator's change
    doc.path.write_text(subgraph("pour", "stir", "boil"))  # someone else's, saved meanwhile
    assert doc.changed_on_disk()
    merged = three_way(doc)
    assert merged.clean and merged.overlaps == ()
    assert merged.text == subgraph("ladle", "stir", "boil")
    adopt_merge(doc, merged)
    assert doc.text() == subgraph("ladle", "stir", "boil") and doc.dirty
    doc.save()  # no conflict now: the merge was made on top of the disk version
    assert doc.path.read_text() == subgraph("ladle", "stir", "boil")


def test_undoing_a_merge_gives_back_your_version(doc: Document) -> None:
    edit_motion(doc, 0, "ladle")
    doc.path.write_text(subgraph("pour", "stir", "boil"))
    adopt_merge(doc, three_way(doc))
    doc.undo()
    assert doc.text() == subgraph("ladle", "stir", "heat")


def test_overlapping_changes_are_a_conflict(doc: Document) -> None:
    edit_motion(doc, 1, "whisk")
    doc.path.write_text(subgraph("pour", "fold", "heat"))
    merged = three_way(doc)
    assert not merged.clean and merged.text is None
    (overlap,) = merged.overlaps
    assert overlap.describe() == "your line 11 and the disk's line 11 both changed"
    with pytest.raises(ConflictError, match="the changes overlap; your line 11"):
        adopt_merge(doc, merged)
    assert doc.text() == subgraph("pour", "whisk", "heat")  # nothing was lost


def test_a_disk_that_changes_again_is_not_overwritten(doc: Document) -> None:
    edit_motion(doc, 0, "ladle")
    doc.path.write_text(subgraph("pour", "stir", "boil"))
    merged = three_way(doc)
    doc.path.write_text(subgraph("pour", "stir", "simmer"))
    with pytest.raises(ConflictError, match="changed on disk again"):
        adopt_merge(doc, merged)
    assert doc.text() == subgraph("ladle", "stir", "heat")


def test_merge_texts_both_sides_and_identical_edits() -> None:
    base = "a\nb\nc\nd\ne\n"
    assert merge_texts(base, "A\nb\nc\nd\ne\n", "a\nb\nc\nd\nE\n").text == "A\nb\nc\nd\nE\n"
    assert merge_texts(base, "a\nB\nc\nd\ne\n", "a\nB\nc\nd\ne\n").text == "a\nB\nc\nd\ne\n"
    added = merge_texts(base, "a\nb\nc\nd\ne\nf\n", "z\na\nb\nc\nd\ne\n")
    assert added.text == "z\na\nb\nc\nd\ne\nf\n"
    clash = merge_texts(base, "a\nX\nc\nd\ne\n", "a\nb\nY\nd\ne\n")  # adjacent: overlap
    assert not clash.clean


def test_an_unreadable_disk_version_is_a_conflict(doc: Document) -> None:
    doc.path.write_bytes(b"\xff\xfe//\n")
    with pytest.raises(ConflictError, match="not UTF-8 text; keep both"):
        three_way(doc)
    doc.path.unlink()
    with pytest.raises(ConflictError, match="cannot read the disk version"):
        three_way(doc)


def test_keep_both_writes_a_private_copy_inside_the_workspace(doc: Document,
                                                              tmp_path: Path) -> None:
    edit_motion(doc, 0, "ladle")
    copy = keep_both(doc, conflict_copy_path(doc.path, "20261216-011226"), tmp_path)
    assert copy == tmp_path / ".foon" / "conflicts" / "0001-soup.mine-20261216-011226.txt"
    assert copy.read_text() == subgraph("ladle", "stir", "heat")
    assert doc.path.read_text() == subgraph("pour", "stir", "heat")  # theirs untouched
    # A conflicts folder planted as a symlink out of the workspace is refused.
    elsewhere = tmp_path.parent / f"{tmp_path.name}-elsewhere"
    elsewhere.mkdir()
    (tmp_path / ".foon" / "conflicts").rename(tmp_path / "old-conflicts")
    (tmp_path / ".foon" / "conflicts").symlink_to(elsewhere)
    with pytest.raises(PrivateError, match="outside the workspace"):
        keep_both(doc, conflict_copy_path(doc.path, "2"), tmp_path)
    assert list(elsewhere.iterdir()) == []
