"""What the app shows and keeps around the work: the unit open last comes back on restart,
a widened side pane stays on the screen, and toasts are drawn over every pane."""

from __future__ import annotations

import json
from pathlib import Path

from tests.helpers.app import build, demo_copy, settle, until

EGGS = "subgraphs/scrambled_eggs.txt"


def saved_state(root: Path) -> dict:
    path = root / ".foon" / "state.json"
    return json.loads(path.read_text()) if path.exists() else {}


async def test_the_last_unit_comes_back_on_reopen(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)
    app = build(root)
    async with app.run_test(size=(140, 40)) as pilot:
        await settle(pilot)
        app.main_screen.open_path(root / EGGS)
        await until(pilot, lambda: app.main_screen.doc.display == EGGS, "the file")
        app.main_screen.set_focus(app.main_screen.units_pane.units_list)
        await pilot.press("down", "down", "enter")
        await until(pilot, lambda: app.main_screen.editor.index == 2, "unit 3 in the editor")
        await until(pilot, lambda: saved_state(root).get("last_unit") == 2, "the state")
    assert saved_state(root)["last_file"] == EGGS
    app = build(root)
    async with app.run_test(size=(140, 40)) as pilot:
        await settle(pilot)
        screen = app.main_screen
        assert screen.doc.display == EGGS
        assert screen.editor.index == 2 and screen.selected == 2
        assert screen.units_pane.units_list.highlighted == 2


async def test_toasts_are_drawn_over_a_widened_side_pane(tmp_path: Path) -> None:
    from textual.widgets._toast import Toast

    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(120, 40), notifications=True) as pilot:
        await settle(pilot)
        await pilot.press("f4", *["f8"] * 20)  # as wide as it goes
        await settle(pilot)
        side = app.query_one("#side").region
        assert side.right <= 120  # never past the screen's edge
        assert app.query_one("#center").region.width >= 30  # the editor keeps its room
        app.notify("a toast over the panes", timeout=30)
        await until(pilot, lambda: app.screen.query(Toast), "the toast")
        await settle(pilot)
        toast = app.screen.query(Toast).first()
        region = toast.region
        assert region.overlaps(side)
        for x in range(region.x, region.right):  # every cell of it is the toast's
            for y in range(region.y, region.bottom):
                widget, _ = app.screen.get_widget_at(x, y)
                assert toast in widget.ancestors_with_self, (x, y, widget)
