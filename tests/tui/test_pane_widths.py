"""Pane widths set with F7/F8 are kept in .foon/state.json and come back on restart."""

from __future__ import annotations

import json
from pathlib import Path

from tests.helpers.app import build, demo_copy, settle


async def test_pane_widths_survive_a_restart(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)
    app = build(root)
    async with app.run_test(size=(160, 48)) as pilot:
        await settle(pilot)
        side = app.query_one("#side")
        before = side.outer_size.width
        app.query_one("#goal").focus()  # in the side pane
        await pilot.press("f8", "f8")
        await settle(pilot)
        assert side.outer_size.width == before + 8
    saved = json.loads((root / ".foon" / "state.json").read_text())
    assert saved["panes"]["side"] == before + 8
    app = build(root)
    async with app.run_test(size=(160, 48)) as pilot:
        await settle(pilot)
        assert app.query_one("#side").outer_size.width == before + 8
