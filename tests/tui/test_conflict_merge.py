"""The conflict dialog: the diff of the two versions, and the three-way merge.

Another annotator saves the open file while it is edited; ctrl+s finds the change.
Changes to different lines merge (and the merge saves both); changes to the same line
are refused with the lines named, and nothing is lost."""

from __future__ import annotations

from pathlib import Path

from foon_tui.tui.screens.conflict import ConflictDialog
from tests.helpers.app import build, demo_copy, settle, shown, type_in, until

TEA = "subgraphs/green_tea.txt"


async def conflict(pilot, root: Path, theirs: bytes, unit: int, end: str) -> ConflictDialog:
    """Edit unit ``unit``'s end, let the disk change to ``theirs`` meanwhile, then save."""
    app = pilot.app
    await settle(pilot)
    app.main_screen.editor.load_unit(unit)
    await settle(pilot)
    await type_in(pilot, ("motion", "end"), end)
    (root / TEA).write_bytes(theirs)
    await pilot.press("ctrl+s")
    await until(pilot, lambda: app.screen.id == "conflict-dialog", "the conflict dialog")
    assert isinstance(app.screen, ConflictDialog)
    return app.screen


async def test_changes_to_different_lines_merge(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)
    path = root / TEA
    theirs = path.read_bytes().replace(b"M11\tfill\t0:02\t0:09", b"M11\tfill\t0:03\t0:09")
    app = build(root)
    async with app.run_test(size=(120, 40)) as pilot:
        dialog = await conflict(pilot, root, theirs, 1, "1:31")
        diff = shown(dialog.query_one("#conflict-diff Static"))
        assert "-M11\tfill\t0:03\t0:09" in diff and "+M11\tfill\t0:02\t0:09" in diff
        assert "-M12\tboil\t0:10\t1:30" in diff and "+M12\tboil\t0:10\t1:31" in diff
        assert path.read_bytes() == theirs  # nothing written yet
        await pilot.click("#choice-merge")
        screen = app.main_screen
        await until(pilot, lambda: "M11\tfill\t0:03\t0:09" in screen.doc.text(), "the merge")
        assert "M12\tboil\t0:10\t1:31" in screen.doc.text() and screen.doc.dirty
        assert path.read_bytes() == theirs
        await pilot.press("ctrl+s")  # no second question: the merge is on top of theirs
        await until(pilot, lambda: not screen.doc.dirty, "the save")
        assert app.screen is screen
    data = path.read_text()
    assert "M11\tfill\t0:03\t0:09" in data and "M12\tboil\t0:10\t1:31" in data


async def test_overlapping_changes_are_refused_and_nothing_is_lost(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)
    path = root / TEA
    theirs = path.read_bytes().replace(b"M12\tboil\t0:10\t1:30", b"M12\tboil\t0:11\t1:30")
    app = build(root)
    async with app.run_test(size=(120, 40)) as pilot:
        dialog = await conflict(pilot, root, theirs, 1, "1:31")
        assert not dialog.query("#choice-merge")  # no merge offered
        body = shown(dialog.query_one(".dialog-body"))
        assert "No merge: your line 15 and the disk's line 15 both changed" in body
        diff = shown(dialog.query_one("#conflict-diff Static"))
        assert "-M12\tboil\t0:11\t1:30" in diff and "+M12\tboil\t0:10\t1:31" in diff
        await pilot.click("#choice-cancel")
        await settle(pilot)
        screen = app.main_screen
        assert "M12\tboil\t0:10\t1:31" in screen.doc.text() and screen.doc.dirty  # kept
    assert path.read_bytes() == theirs  # and theirs untouched
