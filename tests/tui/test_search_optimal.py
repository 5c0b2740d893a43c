"""The search pane with optimal retrieval: the proof, and the shopping list it offers."""

from __future__ import annotations

from tests.helpers.app import build, demo_copy, settle

BREAKFAST = "kitchens/breakfast-only.json"  # sliced bread, a toaster, butter, a knife


async def run_search(pilot, app, goal: str) -> object:
    pane = app.main_screen.search_pane
    pane.set_goal(goal)
    pane.algorithm = "optimal"
    pane.kitchen = BREAKFAST
    await pilot.press("f5")
    await settle(pilot)
    return pane.result


async def test_optimal_shows_its_proof(tmp_path):
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        result = await run_search(pilot, app, "bread (toasted, buttered)")
        assert result.found and result.optimal and result.unit_count == 2
        summary = str(app.query_one("#search-summary").render())
        assert "optimal ✓" in summary
        assert not app.query_one("#suggest").display  # something can be made


async def test_nothing_to_make_offers_the_shopping_list(tmp_path):
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        result = await run_search(pilot, app, "egg (boiled; in pot)")
        assert not result.found and result.optimal  # proved: no tree from this kitchen
        assert "no executable tree ✓" in str(app.query_one("#search-summary").render())
        suggest = app.query_one("#suggest")
        assert suggest.display
        await pilot.click("#suggest")
        await settle(pilot)
        result = app.main_screen.search_pane.result
        assert result.found and result.executable
        assert [o.describe() for o in result.extra_items] == ["egg (whole)", "pot (with water)"]
        summary = str(app.query_one("#search-summary").render())
        assert "add to the kitchen: egg (whole); pot (with water)" in summary
        assert not suggest.display  # asked and answered
