"""Pilot: the suggestion list is ordered by what it shows, its top row highlighted."""

from __future__ import annotations

import pytest

from foon_tui.tui.widgets.editor.unit_editor import _height
from tests.helpers.app import build, demo_copy, edit_config, settle

pytestmark = pytest.mark.asyncio


def refreshes(widget) -> list[bool]:
    """From now on, whether each refresh of ``widget`` asks for a layout."""
    layouts: list[bool] = []
    original = widget.refresh

    def counted(*regions, layout=False, **kwargs):
        layouts.append(layout)
        return original(*regions, layout=layout, **kwargs)

    widget.refresh = counted
    return layouts


async def test_relation_list_is_match_then_count_with_the_top_row_highlighted(tmp_path):
    # issue 9: '[pla' in an output's 'in' state offered the unit's 'plastic bag' (rare)
    # above 'plate' (used more), so the shown counts and the order disagreed
    root = demo_copy(tmp_path)
    # the universal FOON knows both words; 'plate' is the one used more
    units = [f"//\nO\t{food}\nS\twhole\nO\tplate\nS\tempty\nM\tplace\n"
             f"O\tplate\nS\tcontains\t{{{food}}}\n" for food in ("apple", "pear", "plum")]
    (root / "universal/plates.txt").write_text("".join(units) + "//\n")
    (root / "universal/bag.txt").write_text(
        "//\nO\tplastic bag\nS\tempty\nM\topen\nO\tplastic bag\nS\topen\n//\n")
    edit_config(root, 'universal = ["universal/pantry.txt"]', 'universal = ["universal"]')
    app = build(root)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        editor = app.main_screen.editor
        label = editor._field(("in", 0, None, "label"))
        label.focus()
        await pilot.press("end", "ctrl+u", *"plastic bag")
        relation = editor._field(("out", 0, 0, "relation"))
        relation.focus()
        await pilot.press("end", "ctrl+u", *"[pla")
        await pilot.pause()
        box = app.query_one("#suggestions")
        assert box.open and box._items[:2] == ["plate", "plastic bag"]
        counts = app.main_screen.editor.candidates("relation")[0]
        assert counts["plate"] > counts["plastic bag"]
        assert box.highlighted == 0 and box.current() == "plate"
        painted = box.content  # the Text painted into the box
        assert painted.plain.split("\n")[0].startswith("plate")
        lit = [s for s in painted.spans if "reverse" in str(s.style)]
        assert [painted.plain[s.start:s.end] for s in lit] == ["plate"]  # the top row
        await pilot.press("enter")
        await pilot.pause()
        assert editor.draft.outputs[0].states[0].relation == "[plate]"
        # nothing typed: the unit's own objects lead, marked "here"
        await pilot.press("end", "ctrl+u")
        await pilot.pause()
        assert box.open and box._items[:3] == ["plastic bag", "water", "kettle"]
        assert "here" in box.content.plain.split("\n")[0]



async def test_the_box_only_grows_while_one_field_is_typed_in(tmp_path):
    # A new size lays out the whole screen: typing that narrows the list keeps the box's
    # size (and asks for no layout); the list opened again is sized afresh.
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        editor = app.main_screen.editor
        editor._field(("in", 0, None, "label")).focus()
        await pilot.press("end", "ctrl+u")  # nothing typed: the unit's objects first
        await pilot.pause()
        box = app.query_one("#suggestions")
        first = box.region.size
        assert box.open and len(box._items) + 2 == first.height
        layouts = refreshes(box)
        await pilot.press("b")  # fewer items: the same box, repainted with no layout
        await pilot.pause()
        assert box.open and len(box._items) + 2 < first.height
        assert box.region.size == first and layouts and not any(layouts)
        await pilot.press("escape", "o")  # closed, then opened again by typing
        await pilot.pause()
        assert box.open and box.region.height == len(box._items) + 2 < first.height


async def test_the_diagnostics_only_grow_while_one_field_is_typed_in(tmp_path):
    # The diagnostics box shrinking lays out the whole form: while one field is typed in,
    # it keeps its rows (blank ones at the end); typing in another field sizes it afresh.
    app = build(demo_copy(tmp_path))
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        editor = app.main_screen.editor
        await pilot.press("ctrl+n")  # a new unit: the cursor in its first input's label
        await pilot.pause()
        box = editor.query_one("#diagnostics")
        empty = box.region.height
        assert "Empty unit" in box.content.plain and empty == _height(box, box.content)
        await pilot.press("x")  # one letter: what the unit still lacks
        await pilot.pause()
        grown = box.region.height
        assert grown > empty and "Empty unit" not in box.content.plain
        layouts = refreshes(box)
        await pilot.press("backspace")  # empty again: one line of text, the rows kept
        await pilot.pause()
        assert box.content.plain.startswith("Empty unit")
        assert box.region.height == grown and layouts and not any(layouts)
        del box.refresh  # the class's own again
        editor._field(("motion", "label")).focus()
        await pilot.press("c")  # another field: sized for what it shows now
        await pilot.pause()
        assert not box.content.plain.endswith("\n")  # no rows held for it
        assert box.region.height == _height(box, box.content)
