"""The session's searches: optimal within the TUI's time cap, and the shopping list."""

from __future__ import annotations

import json
from pathlib import Path

from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import open_workspace
from tests.helpers.sandwich import GOAL, KITCHEN, RECIPE


def session_with(tmp_path: Path, kitchen: list[dict]) -> Session:
    (tmp_path / "universal").mkdir()
    (tmp_path / "universal" / "FOON.txt").write_text(RECIPE)  # two units: plate, sandwich
    (tmp_path / "kitchen.json").write_text(json.dumps(kitchen))
    (tmp_path / "foon.toml").write_text('[workspace]\nuniversal = ["universal/FOON.txt"]\n')
    s = Session(open_workspace(tmp_path))
    s.load()
    return s


def test_optimal_then_the_shopping_list(tmp_path: Path) -> None:
    no_cheese = [k for k in KITCHEN if k["label"] != "cheese"]
    session = session_with(tmp_path, no_cheese)
    r = session.search(GOAL, "optimal", "kitchen.json")
    assert not r.found and r.optimal is True  # proved: no tree without cheese
    shop = session.suggest_items(GOAL, "kitchen.json")
    assert shop.found and shop.optimal and shop.executable
    assert [o.describe() for o in shop.extra_items] == ["cheese (in packet)"]
    assert [s.motion for s in shop.units] == ["place", "place"]


def test_optimal_with_the_whole_kitchen_is_proved(tmp_path: Path) -> None:
    session = session_with(tmp_path, KITCHEN)
    r = session.search(GOAL, "optimal", "kitchen.json")
    assert r.found and r.executable and r.optimal and r.unit_count == 2
