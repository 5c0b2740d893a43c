"""The TUI half of issue 13: tree view in the search pane, exports from the palette,
the statistics view (Textual Pilot on a copy of the demo workspace)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pddl

from foon_tui.tui.screens.stats import StatsScreen
from tests.helpers.app import build, demo_copy, settle, until
from tests.helpers.binaries import require_binary


async def _search(pilot, app, goal: str = "tomato salad") -> None:
    await pilot.press("f4")
    await pilot.pause()
    app.main_screen.search_pane.set_goal(goal)
    await pilot.press("f5")
    await settle(pilot)
    await until(pilot, lambda: app.main_screen.search_pane.result is not None, "a result")


async def _palette(pilot, title: str) -> None:
    await pilot.press("ctrl+p")
    await pilot.pause()
    await pilot.press(*title)
    await pilot.pause(0.3)
    await pilot.press("enter")
    await settle(pilot)


async def test_tree_view_folds_goal_unit_inputs(tmp_path):
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(140, 44)) as pilot:
        await settle(pilot)
        await _search(pilot, app)
        pane = app.main_screen.search_pane
        assert pane.result.found and not pane.showing_tree
        await _palette(pilot, "task tree as a tree")
        await until(pilot, lambda: pane.showing_tree, "the tree view")
        tree = app.query_one("#tree")
        root = tree.root
        assert str(root.label) == "tomato salad (mixed; in salad bowl)"
        (mix,) = root.children
        assert str(mix.label).startswith("6. mix")
        assert sorted(str(c.label) for c in mix.children) == [
            "salad bowl (with tomato, cucumber, olive oil)", "spoon  [kitchen]"]
        # folding: collapse the unit, its inputs go out of view
        lines_open = tree.last_line
        mix.collapse()
        await pilot.pause()
        assert tree.last_line < lines_open
        await _palette(pilot, "task tree as steps")
        assert not pane.showing_tree


async def test_palette_exports_tree_and_subgraph_into_exports(tmp_path):
    require_binary("dot")
    root = demo_copy(tmp_path)
    app = build(root)
    async with app.run_test(size=(140, 44)) as pilot:
        await settle(pilot)
        await _search(pilot, app)
        await _palette(pilot, "Export: task tree as svg")
        svg = root / "exports" / "tree-tomato salad.svg"
        await until(pilot, svg.exists, "the svg")
        texts = ["".join(t.itertext()) for t in ET.fromstring(svg.read_bytes()).iter(
            "{http://www.w3.org/2000/svg}text")]
        assert "tomato salad" in texts and texts.count("slice") == 2
        await _palette(pilot, "Export: task tree as pddl")
        domain = root / "exports" / "tree-tomato salad-pddl" / "domain.pddl"
        await until(pilot, domain.exists, "the pddl folder")
        assert len(pddl.parse_domain(domain).actions) == 6
        await _palette(pilot, "Export: task tree as svg")  # again: a new name, never over
        await until(pilot, (root / "exports" / "tree-tomato salad-2.svg").exists, "svg -2")
        assert svg.read_bytes().startswith(b"<?xml")
        await _palette(pilot, "Export: open subgraph as graphml")
        await until(pilot, lambda: any((root / "exports").glob("*.graphml")), "graphml")


async def test_stats_view_shows_counts_tops_and_the_files_coverage(tmp_path):
    import io

    from rich.console import Console

    from foon_tui.tui.screens.stats import render_stats

    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(140, 44)) as pilot:
        await settle(pilot)
        screen = app.main_screen
        assert screen.doc is not None and screen.doc.units
        await _palette(pilot, "Workspace statistics")
        await until(pilot, lambda: isinstance(app.screen, StatsScreen), "the stats view")
        out = io.StringIO()
        Console(file=out, width=120).print(render_stats(screen.session, screen.doc))
        text = out.getvalue()
        index = screen.session.index
        assert any(line.split() == ["units", str(len(index))] for line in text.splitlines())
        top_motion, n = index.motions.most_common(1)[0]
        assert any(line.split()[:2] == [top_motion, str(n)] and "█" in line
                   for line in text.splitlines())
        assert f"Video coverage of {screen.doc.display}" in text
        from foon_tui.stats import known_spans, timeline

        spans = [sp for u in screen.doc.units for sp in known_spans(u)]
        end = max(b for _, b in spans)
        bar = next(line for line in text.splitlines() if line.startswith("0:00 "))
        assert bar.split()[1] == timeline(spans, end, 56) and "█" in bar
        assert f"{sum(1 for u in screen.doc.units if not known_spans(u))} units without" in text
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, StatsScreen)
