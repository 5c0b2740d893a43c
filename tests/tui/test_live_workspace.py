"""The app picks up a new kitchen and a new subgraph file while it runs (watchfiles)."""

from __future__ import annotations

import json
import time
from pathlib import Path

from tests.helpers.app import build, demo_copy, until

TIMEOUT = 30.0



async def test_a_new_kitchen_and_a_new_subgraph_are_picked_up(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)
    app = build(root, watch_interval=2.0)  # the live workspace on, as 'foon tui' runs it
    async with app.run_test(size=(120, 40)) as pilot:
        screen = app.main_screen
        await until(pilot, lambda: app.session.loaded and screen._watch_stop is not None,
                    "the workspace to load", timeout=TIMEOUT)
        kitchen = root / "kitchens" / "late.json"
        kitchen.parent.mkdir(exist_ok=True)
        shown = "kitchens/late.json"
        # Until the watcher is up a write may go unseen: write again until it is picked up.
        deadline = time.monotonic() + TIMEOUT
        n = 0
        while shown not in app.session.kitchen_names:
            assert time.monotonic() < deadline, "the new kitchen was never picked up"
            kitchen.write_text(json.dumps([{"label": "egg", "states": [str(n)]}]))
            n += 1
            await pilot.pause(0.5)
        await until(pilot, lambda: any("Picked up" in str(n.message) and shown in str(n.message)
                                       for n in app._notifications), "the notice", timeout=TIMEOUT)
        screen.search_pane.kitchen = shown  # offered by the search pane now
        new = root / "subgraphs" / "zz-toast.txt"
        new.write_text("//\nO1\tbread\t1\nS1\twhole\nM1\ttoast\t0:01\t0:02\n"
                       "O1\tbread\t1\nS2\ttoasted\n//\n")
        await until(pilot, lambda: "subgraphs/zz-toast.txt" in app.session.results,
                    "the new subgraph", timeout=TIMEOUT)
        assert app.session.in_universal("subgraphs/zz-toast.txt")
        assert "toasted" in app.session.vocabulary("states")
