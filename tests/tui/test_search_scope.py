"""The search pane searches the whole universal FOON, or the open file alone (+ kitchen)."""

from __future__ import annotations

from pathlib import Path

from textual.widgets import Select

from tests.helpers.app import build, demo_copy, settle, shown, until

EGGS = "egg (scrambled; in plate)"


async def search(pilot, goal: str):
    pane = pilot.app.main_screen.search_pane
    pane.result = None
    pane.set_goal(goal)
    await pilot.press("f5")
    await until(pilot, lambda: pane.result is not None, "the search")
    return pane.result, shown(pane.query_one("#search-summary"))


async def test_search_the_open_file_alone(tmp_path: Path) -> None:
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(140, 40)) as pilot:
        await settle(pilot)
        screen = app.main_screen
        assert screen.doc.display == "subgraphs/green_tea.txt"
        result, summary = await search(pilot, EGGS)
        assert result.found and result.unit_count == 6 and summary.startswith("✓ found")
        # The scope choice, by keyboard: open the list, one down, take it.
        scope = screen.search_pane.query_one("#scope", Select)
        screen.set_focus(scope)
        await pilot.press("enter")
        await pilot.pause()
        await pilot.press("down", "enter")
        await until(pilot, lambda: scope.value == "file", "the scope")
        result, summary = await search(pilot, EGGS)  # green tea's units cannot make eggs
        assert not result.found
        assert summary.startswith("in subgraphs/green_tea.txt alone: ✗ not found")
        result, summary = await search(pilot, "green tea (brewed; in cup)")
        assert result.found and result.unit_count == 4
        assert {s.source.file for s in result.units} == {"subgraphs/green_tea.txt"}
