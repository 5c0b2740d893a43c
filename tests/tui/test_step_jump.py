"""Enter on a search step opens its subgraph file at that unit and seeks mpv to its start."""

from __future__ import annotations

from pathlib import Path

import pytest

from foon_tui.tui.widgets.video.pane import VideoPane
from tests.helpers.app import build, demo_copy, settle, until
from tests.helpers.binaries import make_clip, require_binary

TIMEOUT = 30.0
EGGS = "subgraphs/scrambled_eggs.txt"



@pytest.mark.mpv
async def test_enter_on_a_step_opens_its_unit_and_seeks_the_video(tmp_path: Path) -> None:
    require_binary("mpv")
    root = demo_copy(tmp_path)
    make_clip(root / "videos" / "scrambled_eggs.mp4", seconds=150)  # its '# Source:'
    app = build(root, video=True, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        screen = app.main_screen
        goal = next(t for t in app.session.goal_choices()
                    if t.startswith("egg (scrambled") and "in plate" in t
                    and "garnished" not in t)
        screen.search_pane.set_goal(goal)
        await pilot.press("f5")
        await settle(pilot)
        result = screen.search_pane.result
        assert result is not None and result.found
        last = result.units[-1]
        assert last.source.file == EGGS and last.motion == "scoop"
        steps = app.query_one("#steps")
        steps.focus()
        await pilot.press("end", "enter")
        await until(pilot, lambda: screen.doc is not None and screen.doc.display == EGGS,
                    "the step's file", timeout=TIMEOUT)
        unit = screen.doc.units[screen.editor.index]
        assert unit.motion.label == "scoop" and screen.selected == screen.editor.index
        pane = app.query_one(VideoPane)
        await until(pilot, lambda: pane.state.loaded is not None
                    and pane.state.time_pos is not None
                    and abs(pane.state.time_pos - unit.motion.spans[0].start.seconds) < 0.5,
                    "mpv at the unit's start", timeout=TIMEOUT)
