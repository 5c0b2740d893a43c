"""Snapshots of the main layouts at 80x24 and 160x48 (pytest-textual-snapshot).

Regenerate after an intended change with: pytest tests/tui/test_snapshots.py --snapshot-update
"""

from __future__ import annotations

import pytest

from tests.helpers.app import build, demo_copy, settle


@pytest.fixture
def demo(tmp_path):
    return demo_copy(tmp_path)


async def _loaded(pilot) -> None:
    await settle(pilot)


@pytest.mark.parametrize("size", [(80, 24), (160, 48)])
def test_main_layout(snap_compare, demo, size):
    assert snap_compare(build(demo), terminal_size=size, run_before=_loaded)


@pytest.mark.parametrize("size", [(80, 24), (160, 48)])
def test_editor_with_a_validation_error(snap_compare, demo, size):
    async def run_before(pilot) -> None:
        await settle(pilot)
        field = pilot.app.main_screen.editor._field(("motion", "end"))
        field.focus()
        await pilot.press("ctrl+u", *"0:0x")
        await settle(pilot)

    assert snap_compare(build(demo), terminal_size=size, run_before=run_before)


def test_search_pane_at_80x24(snap_compare, demo):
    async def run_before(pilot) -> None:
        await settle(pilot)
        await pilot.press("f4", *"egg (scr")
        await settle(pilot)

    assert snap_compare(build(demo), terminal_size=(80, 24), run_before=run_before)


def test_help_screen_at_80x24(snap_compare, demo):
    async def run_before(pilot) -> None:
        await settle(pilot)
        await pilot.press("f3", "f1")
        await settle(pilot)

    assert snap_compare(build(demo), terminal_size=(80, 24), run_before=run_before)


def test_conflict_dialog_at_80x24(snap_compare, demo, monkeypatch):
    import foon_tui.tui.screens.annotate

    monkeypatch.setattr(foon_tui.tui.screens.annotate, "conflict_stamp",
                        lambda: "20260101-120000")

    async def run_before(pilot) -> None:
        await settle(pilot)
        path = demo / "subgraphs" / "green_tea.txt"
        path.write_bytes(path.read_bytes() + b"# changed by someone else\n")
        field = pilot.app.main_screen.editor._field(("motion", "end"))
        field.focus()
        await pilot.press("ctrl+u", *"0:08", "ctrl+s")
        await settle(pilot)

    assert snap_compare(build(demo), terminal_size=(80, 24), run_before=run_before)
