"""Enter on a search step: the workspace file and unit it came from."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from foon_tui.annotate.session import Session
from foon_tui.annotate.step_unit import StepNotFound, step_unit
from foon_tui.annotate.workspace import open_workspace
from tests.helpers.sandwich import BASE, GOAL, KITCHEN, RECIPE


@pytest.fixture
def session(tmp_path: Path) -> Session:
    (tmp_path / "subgraphs" / "mine").mkdir(parents=True)
    (tmp_path / "universal").mkdir()
    # A merged universal FOON naming the recipe by its bare file name, as FOON.txt does.
    (tmp_path / "universal" / "FOON.txt").write_text(
        BASE + "# Provenance:\t0200-cheese_sandwich.txt:11\tsandwich.mp4\n"
        + RECIPE.split("//\n", 2)[2])
    (tmp_path / "subgraphs" / "mine" / "0200-cheese_sandwich.txt").write_text(RECIPE)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    (tmp_path / "foon.toml").write_text('[workspace]\nuniversal = ["universal/FOON.txt"]\n')
    s = Session(open_workspace(tmp_path))
    s.load()
    return s


def test_each_step_leads_to_its_unit_and_start(session: Session) -> None:
    doc = session.open(session.ws.root / "subgraphs" / "mine" / "0200-cheese_sandwich.txt")
    result = session.search(GOAL, "bfs", "kitchen.json", only=doc)
    found = [step_unit(s.source.file, s.source.line, session.results) for s in result.units]
    display = "subgraphs/mine/0200-cheese_sandwich.txt"
    assert [(f.display, f.unit, f.start) for f in found] == [(display, 0, 1.0),
                                                             (display, 1, 4.0)]


def test_a_bare_file_name_from_a_merged_foon_finds_the_workspace_file(session: Session) -> None:
    target = step_unit("0200-cheese_sandwich.txt", 11, session.results)
    assert (target.display, target.unit) == ("subgraphs/mine/0200-cheese_sandwich.txt", 1)
    # A line inside the unit (not its first) still finds it.
    assert step_unit("0200-cheese_sandwich.txt", 13, session.results).unit == 1


def test_steps_that_lead_nowhere_say_why(session: Session) -> None:
    with pytest.raises(StepNotFound, match="universal/FOON.txt is not a subgraph file"):
        step_unit("universal/FOON.txt", 2, session.results)
    with pytest.raises(StepNotFound, match="does not say which file"):
        step_unit(None, 3, session.results)
    with pytest.raises(StepNotFound, match=r"0200-cheese_sandwich.txt:99: no unit there"):
        step_unit("subgraphs/mine/0200-cheese_sandwich.txt", 99, session.results)
    two = dict(session.results)
    two["subgraphs/other/0200-cheese_sandwich.txt"] = two[
        "subgraphs/mine/0200-cheese_sandwich.txt"]
    with pytest.raises(StepNotFound, match="2 subgraph files have that name"):
        step_unit("0200-cheese_sandwich.txt", 11, two)
