"""Moving without counting Tabs: jump keys, Up/Down between rows, and where the cursor
lands after each action (issue 9). Also the editor header after undo and a file switch."""

from __future__ import annotations

from foon_tui.tui.terminal import AltKeyParser
from tests.helpers.app import build, demo_copy, settle

EGGS = "subgraphs/scrambled_eggs.txt"


def focused(app):
    return getattr(app.focused, "path", None)


async def test_jump_keys_reach_inputs_motion_start_end_outputs_from_anywhere(tmp_path):
    app = build(demo_copy(tmp_path), video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        app.main_screen.units_pane.units_list.focus()  # not even in the editor
        await pilot.pause()
        for key, path in [("alt+shift+e", ("motion", "end")),
                          ("alt+shift+w", ("motion", "start")),
                          ("alt+shift+u", ("out", 0, None, "label")),
                          ("alt+shift+m", ("motion", "label")),
                          ("alt+shift+i", ("in", 0, None, "label"))]:
            await pilot.press(key)
            assert focused(app) == path, key
        # typed where it jumped, in the same turn; the field's text is selected, so
        # typing replaces it
        await pilot.press("alt+shift+e", *"1:00")
        await pilot.pause()
        assert app.main_screen.editor.draft.end == "1:00"


async def test_up_down_move_between_rows_and_in_an_open_list(tmp_path):
    app = build(demo_copy(tmp_path), video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        ed = app.main_screen.editor
        app.screen.set_focus(ed._field(("in", 0, 0, "relation")))
        await pilot.pause()
        await pilot.press("up")  # kettle's label row: the only field there
        assert focused(app) == ("in", 0, None, "label")
        await pilot.press("up")  # the first row: stays
        assert focused(app) == ("in", 0, None, "label")
        for path in [("in", 0, 0, "state"), ("in", 1, None, "label"), ("in", 1, 0, "state"),
                     ("motion", "label")]:
            await pilot.press("down")
            assert focused(app) == path
        await pilot.press("tab", "tab")  # to the end time: the third column
        assert focused(app) == ("motion", "end")
        await pilot.press("up")  # water's state row has two: its last
        assert focused(app) == ("in", 1, 0, "relation")
        await pilot.press("down", "down")
        assert focused(app) == ("out", 0, None, "label")
        # with the suggestions open, Up/Down move in the list and the cursor stays
        await pilot.press("ctrl+u", "p")
        await pilot.pause()
        box = app.query_one("#suggestions")
        assert box.open and box.highlighted == 0 and box.option_count > 1
        await pilot.press("down")
        assert focused(app) == ("out", 0, None, "label") and box.highlighted == 1
        await pilot.press("escape", "down")  # closed: the row below again
        assert focused(app) == ("out", 0, 0, "state")
        await pilot.press("ctrl+space")  # opens the list without typing
        await pilot.pause()
        assert box.open and box.owner is app.focused


async def test_focus_after_each_action(tmp_path):
    app = build(demo_copy(tmp_path), video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        ed = app.main_screen.editor
        app.screen.set_focus(ed._field(("in", 1, 0, "state")))
        await pilot.press("alt+i")  # a new object: the cursor in its label
        assert focused(app) == ("in", 2, None, "label")
        await pilot.press("alt+o")
        assert focused(app) == ("out", 2, None, "label")
        await pilot.press("alt+s")  # a new state: in it
        assert focused(app) == ("out", 2, 1, "state")
        await pilot.press("alt+x")  # removed: the row above
        assert focused(app) == ("out", 2, 0, "state")
        await pilot.press("alt+r")  # back as loaded
        await settle(pilot)
        await pilot.press("ctrl+n")  # a new unit: its first input's label
        assert focused(app) == ("in", 0, None, "label")
        app.main_screen.units_pane.units_list.focus()
        await pilot.press("end", "alt+p")  # chained: the first empty field (the motion)
        assert focused(app) == ("motion", "label") and ed.draft.motion == ""
        await pilot.press(*"stir", "alt+shift+f")  # the next empty one: the start time
        assert focused(app) == ("motion", "start")


async def test_header_follows_the_draft_after_undo(tmp_path):
    app = build(demo_copy(tmp_path), video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        main, ed = app.main_screen, app.main_screen.editor
        main.units_pane.units_list.focus()
        await pilot.press("end", "delete")  # a change to undo later
        await pilot.press("home", "enter")  # unit 1 (fill) in the editor
        await settle(pilot)
        await pilot.press("down", "down")
        assert focused(app) == ("in", 1, None, "label")
        await pilot.press("ctrl+z", "ctrl+y")  # the rows are rebuilt; the cursor stays
        await settle(pilot)
        assert focused(app) == ("in", 1, None, "label") and len(main.doc.units) == 3
        await pilot.press("alt+shift+m", "ctrl+u", *"slise")
        await pilot.press("ctrl+z")  # undoes the delete; the typed motion stays
        await settle(pilot)
        assert len(main.doc.units) == 4 and ed.draft.motion == "slise"
        title = str(ed.query_one("#editor-title").render())
        assert "slise" in title and "fill" not in title, title
        assert "slise" in str(ed.query_one("#raw").render())


async def test_switching_files_opens_the_new_files_first_unit(tmp_path):
    app = build(demo_copy(tmp_path), video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        main = app.main_screen
        main.units_pane.units_list.focus()
        await pilot.press("end", "enter")  # green tea's last unit
        await settle(pilot)
        assert main.editor.index == 3
        await pilot.press("ctrl+o", *"scram", "enter")
        await settle(pilot)
        assert main.doc.display == EGGS and main.editor.index == 0
        n = len(main.doc.units)
        assert str(main.editor.query_one("#editor-title").render()).startswith(f"Unit 1 of {n}")


def test_alt_letters_read_at_once_with_keys_right_behind():
    # ESC i k ... arriving in one read: alt+i, then the letters (Textual alone: ^ik...)
    keys = [e.key for e in AltKeyParser().feed("\x1biknife\x1bWx\x1b[A\x1bOP")]
    assert keys == ["alt+i", "k", "n", "i", "f", "e", "alt+shift+w", "x", "up", "f1"]
