"""An independent checker for task trees, and tests that it rejects bad trees.

It works from the JSON form of a result (the CLI contract) and the universal FOON as
parsed by the core, and re-derives everything on its own: the un-indexed object view
(``in [x]`` is the container, ``contains {..}`` the ingredients, other states plain),
unit identity, kitchen matching and the utensil exception. It shares no code with
``foon_tui.search``.
"""

from __future__ import annotations

import pytest

from foon_tui.parse import parse_text
from tests.helpers.checker import check_tree, foon_units, min_depths, obj_key
from tests.helpers.fixtures import foon_text

FOON = foon_text("salted-stirred.txt")


def _obj(label, states=(), ingredients=(), container=None) -> dict:
    return {"label": label, "states": list(states), "ingredients": list(ingredients),
            "container": container}


def _good() -> dict:
    pour = {"motion": "pour", "success_rate": 0.9,
            "inputs": [_obj("bowl", (), ["salt"]), _obj("salt", (), (), "bowl"),
                       _obj("pot", ["empty"])],
            "outputs": [_obj("pot", (), ["salt"])], "source": {"unmet": []}}
    stir = {"motion": "stir", "success_rate": 0.5,
            "inputs": [_obj("pot", (), ["salt"]), _obj("spoon")],
            "outputs": [_obj("pot", ["stirred"], ["salt"])], "source": {"unmet": []}}
    return {"goal": _obj("pot", ["stirred"], ["salt"]), "units": [pour, stir], "unit_count": 2,
            "average_success_rate": 0.7}


@pytest.fixture()
def world():
    universal = foon_units(parse_text(FOON, "t.txt").subgraph.units)
    kitchen = {obj_key(_obj("salt", (), (), "bowl")), obj_key(_obj("pot", ["empty"])),
               obj_key(_obj("spoon"))}
    return universal, kitchen, {"bowl"}, {"pour": 0.9, "stir": 0.5}


def test_checker_accepts_a_good_tree(world):
    assert check_tree(_good(), *world) == []


def test_checker_rejects_a_unit_not_in_the_foon(world):
    bad = _good()
    bad["units"][1]["motion"] = "shake"
    assert any("not a unit" in p for p in check_tree(bad, *world))


def test_checker_rejects_an_input_nobody_provides(world):
    universal, kitchen, utensils, rates = world
    kitchen = kitchen - {obj_key(_obj("spoon"))}
    assert any("neither in the kitchen" in p for p in check_tree(_good(), universal, kitchen,
                                                                 utensils, rates))


def test_checker_needs_the_utensil_exception_for_the_bowl(world):
    universal, kitchen, _, rates = world
    # Without 'bowl' as a utensil, the bowl of salt must come from the kitchen.
    assert any("bowl" in p for p in check_tree(_good(), universal, kitchen, set(), rates))


def test_checker_rejects_a_missing_goal_wrong_figures_and_order(world):
    bad = _good()
    bad["goal"] = _obj("pot", ["boiled"])
    bad["unit_count"] = 3
    bad["average_success_rate"] = 0.5
    bad["units"].reverse()
    problems = check_tree(bad, *world)
    assert any("goal is not made" in p for p in problems)
    assert any("unit_count" in p for p in problems)
    assert any("average success rate" in p for p in problems)
    assert any("unmet inputs" in p for p in problems)


def test_min_depths_by_hand(world):
    universal, kitchen, utensils, _ = world
    d = min_depths(universal, kitchen, utensils)
    # pour needs salt (kitchen) and pot (kitchen), the bowl is the exception: depth 1;
    # stir needs that pot: depth 2.
    assert d[obj_key(_obj("pot", (), ["salt"]))] == 1
    assert d[obj_key(_obj("pot", ["stirred"], ["salt"]))] == 2
