"""Why nothing was found, and searching the open file alone (issue 10's example shape)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import open_workspace
from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import Kitchen, PreparedFoon, search
from tests.helpers.sandwich import BASE, GOAL, KITCHEN, RECIPE


@pytest.fixture
def session(tmp_path: Path) -> Session:
    (tmp_path / "universal").mkdir()
    (tmp_path / "subgraphs").mkdir()
    (tmp_path / "universal" / "FOON.txt").write_text(BASE)
    (tmp_path / "subgraphs" / "0200-cheese_sandwich.txt").write_text(RECIPE)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    (tmp_path / "foon.toml").write_text('[workspace]\nuniversal = ["universal/FOON.txt"]\n')
    s = Session(open_workspace(tmp_path))
    report = s.load()
    assert report.problems == []
    return s


def test_bfs_names_the_object_that_blocked_it_and_the_unit_chosen(session: Session) -> None:
    result = session.search(GOAL, "bfs", "kitchen.json")
    assert not result.found
    assert [m.describe() for m in result.missing] == ["bread (sliced)"]
    blocked = result.blocked_by
    assert blocked is not None and blocked.object.describe() == "bread (sliced)"
    assert blocked.tried == []  # nothing makes sliced bread
    assert [(link.object.describe(), link.unit.file, link.unit.line, link.others)
            for link in blocked.chain] == [
        ("sandwich (with bread, cheese)", "subgraphs/0200-cheese_sandwich.txt", 11, 0),
        ("plate (with bread)", "universal/FOON.txt", 2, 1),
    ]
    assert blocked.describe() == (
        "blocked by bread (sliced): no unit makes it and the kitchen lacks it; needed by "
        "place (universal/FOON.txt:2) for plate (with bread) (1 other unit makes it)")
    data = result.to_json()
    assert list(data)[-2:] == ["blocked_by", "seconds"]
    assert data["blocked_by"]["object"] == {"label": "bread", "states": ["sliced"],
                                            "ingredients": [], "container": None}


def test_the_open_file_alone_finds_the_recipe(session: Session) -> None:
    doc = session.open(session.ws.root / "subgraphs" / "0200-cheese_sandwich.txt")
    result = session.search(GOAL, "bfs", "kitchen.json", only=doc)
    assert result.found and result.unit_count == 2 and result.blocked_by is None
    assert {s.source.file for s in result.units} == {"subgraphs/0200-cheese_sandwich.txt"}
    assert session.file_foon(doc) is session.file_foon(doc)  # kept while the file is unchanged
    # ids over the whole universal FOON finds it too; bfs there still does not.
    assert session.search(GOAL, "ids", "kitchen.json").found
    assert not session.search(GOAL, "bfs", "kitchen.json").found
    # An edit to the open file is searched as it is now, saved or not.
    doc.remove_unit(0)
    unsaved = session.search(GOAL, "bfs", "kitchen.json", only=doc)
    assert not unsaved.found
    assert unsaved.blocked_by.object.describe() == "plate (with bread)"
    assert unsaved.blocked_by.chain[0].unit.motion == "place"


CYCLE = """\
//
O\tdough
S\tkneaded
M\trest
O\tstarter
S\tactive
//
O\tstarter
S\tactive
M\tmix
O\tdough
S\tkneaded
//
O\tdough
S\tkneaded
M\tbake
O\tbread
S\tbaked
//
"""


def test_ids_names_the_units_it_tried_for_the_blocking_object() -> None:
    units = list(parse_text(CYCLE, "cycle.txt").subgraph.units)
    goal = KitchenItem(label="bread", states=["baked"])
    result = search(PreparedFoon(units), goal, Kitchen([]), (), {}, "ids")
    assert not result.found
    blocked = result.blocked_by
    assert blocked.object.describe() == "dough (kneaded)"
    assert [(u.motion, u.line) for u in blocked.tried] == [("mix", 8)]
    assert [(link.object.label, link.unit.motion) for link in blocked.chain] == \
        [("bread", "bake")]
    assert blocked.describe().startswith("blocked by dough (kneaded): tried mix (cycle.txt:8)")


def test_a_goal_nothing_makes_is_its_own_blocker() -> None:
    units = list(parse_text(BASE, "FOON.txt").subgraph.units)
    result = search(PreparedFoon(units), KitchenItem(label="bread", states=["sliced"]),
                    Kitchen([]), (), {}, "bfs")
    assert result.blocked_by.object.describe() == "bread (sliced)"
    assert result.blocked_by.chain == [] and result.blocked_by.tried == []
