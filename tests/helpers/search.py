"""Searching hand-written FOONs in tests: parse, search, and check the tree found with
the independent checker (tests/helpers/checker.py)."""

from __future__ import annotations

from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import Kitchen, PreparedFoon, search
from tests.helpers.checker import check_tree, foon_units, obj_key


def units_of(text: str):
    result = parse_text(text, "hand.txt")
    assert result.ok, result.diagnostics
    return list(result.subgraph.units)


def obj(label, *states, ingredients=(), container=None) -> KitchenItem:
    return KitchenItem(label=label, states=list(states), ingredients=list(ingredients),
                       container=container)


def run(text, goal, kitchen, algorithm, utensils=(), rates=None):
    return search(PreparedFoon(units_of(text)), goal, Kitchen(kitchen), utensils, rates or {},
                  algorithm)


def motions(result) -> list[str]:
    return [s.motion for s in result.units]


def checked(result, text, kitchen, utensils=(), rates=None):
    problems = check_tree(result.to_json(), foon_units(units_of(text)),
                          {obj_key(k.model_dump()) for k in kitchen}, set(utensils), rates or {})
    assert problems == []
    return result
