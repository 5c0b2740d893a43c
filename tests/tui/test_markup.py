"""User text is shown as text, never parsed as Rich markup (issue 14, item 7).

A motion label with ``[/]`` passes ``foon validate``; opening it must not raise
MarkupError, and ``[bold]`` must show as typed, not as a style.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from textual.widgets._toast import Toast

from tests.helpers.app import build, demo_copy, settle, shown

pytestmark = pytest.mark.asyncio

FIXTURE = Path(__file__).parents[1] / "fixtures" / "hostile" / "markup_motion.txt"


async def test_labels_with_markup_open_and_show_literally(tmp_path):
    root = demo_copy(tmp_path)
    shutil.copy(FIXTURE, root / "subgraphs" / "markup_motion.txt")
    app = build(root, video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        main = app.main_screen
        main.open_path(root / "subgraphs" / "markup_motion.txt")
        await settle(pilot)
        assert main.doc.display == "subgraphs/markup_motion.txt"
        title = main.editor.query_one("#editor-title")
        assert shown(title) == "Unit 1 of 2: pour [/] slowly"
        units = main.units_pane.units_list
        prompts = [str(units.get_option_at_index(i).prompt) for i in range(units.option_count)]
        assert "pour [/] slowly" in prompts[0] and "[bold]whisk" in prompts[1]
        await main.editor.load_unit(1)
        await settle(pilot)
        assert shown(title) == "Unit 2 of 2: [bold]whisk"
        assert main.editor._field(("motion", "label")).value == "[bold]whisk"
        assert "S3  beaten [red]" in shown(main.editor.query_one("#raw"))


async def test_file_names_with_markup_in_notifications(tmp_path):
    root = demo_copy(tmp_path)
    name = "[bold]eggs[@click=app.quit]x.txt"  # a style and an action, as markup
    shutil.copy(FIXTURE, root / "subgraphs" / name)
    app = build(root, video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        main = app.main_screen
        main.open_path(root / "subgraphs" / name)
        await settle(pilot)
        assert f"subgraphs/{name}" in shown(main.query_one("#title-bar"))
        await pilot.press("ctrl+s")  # nothing to save: a notification naming the file
        await settle(pilot)
        [note] = [n for n in app._notifications if "no changes to save" in n.message]
        # the toast shows it as typed: no bold, no click action
        assert str(Toast(note).render()) == f"subgraphs/{name}: no changes to save"
