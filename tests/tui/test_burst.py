"""Keys typed as one burst, with no pause between them, give the same file as typed slowly.

The burst goes through the same door as a terminal's keys (the driver), all of it queued
before the app reads the first key: opening a file, chaining a unit, rebuilding the form
(alt+o, alt+i) and moving with Tab all happen while later keys wait.
"""

from __future__ import annotations

import re

from tests.helpers.app import build, demo_copy, send_burst, settle, until

EGGS = "subgraphs/scrambled_eggs.txt"

# Open scrambled_eggs.txt, chain a unit from its last one, and type it whole.
KEYS = ["ctrl+o", *"scram", "enter", "f2", "end", "alt+p",
        *"spri", "enter", "tab", *"2:28", "tab", *"2:3x", "backspace", "5",
        "alt+o", *"egg", "escape", "tab", "tab", *"garnished",
        "alt+i", *"knife", "escape", "tab", "space", "tab", *"clean",
        "ctrl+s"]


async def typed(tmp_path, name: str, burst: bool) -> str:
    root = demo_copy(tmp_path, name)
    path = root / EGGS
    before = path.read_text()
    app = build(root, video=False)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        if burst:
            send_burst(app, KEYS)  # all queued before the first is read
        else:
            for key in KEYS:
                await pilot.press(key)
                await settle(pilot)
        await until(pilot, lambda: path.read_text() != before, "the save")
        await settle(pilot)
    return path.read_text()


async def test_a_burst_of_keys_gives_the_same_file_as_slow_typing(tmp_path):
    slow = await typed(tmp_path, "slow", burst=False)
    assert re.search(r"\nM\d+\tsprinkle\t2:28\t2:35\n", slow), slow
    assert re.search(r"\nO\d+\tegg\t0\nS\d+\tgarnished\n", slow), slow
    assert re.search(r"\nO\d+\tknife\t1\nS\d+\tclean\n", slow), slow  # space toggled
    for run in range(2):  # the same keys always give the same file
        assert await typed(tmp_path, f"burst{run}", burst=True) == slow
