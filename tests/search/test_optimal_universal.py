"""Optimal retrieval on the shared universal FOON: the issue's figures, every tree checked
by the independent checker (tests/helpers/checker.py), and the shopping lists."""

from __future__ import annotations

import json
import math

from foon_tui.search import (
    PAPER_ALGORITHMS,
    alternatives,
    search,
    suggest_items,
)
from tests.helpers.checker import INF, check_tree, min_depths, obj_key

EXPECTED = {"macaroni": 5, "greek salad": 25, "beef stroganoff": 46}
NO_TREE = {"whipped cream", "fried rice"}


def run(world, goal, algorithm="optimal", **kw):
    return search(world["prepared"], goal, world["kitchen"], world["utensils"], world["rates"],
                  algorithm, **kw)


def checked(world, r, kitchen_keys=None) -> dict:
    data = r.to_json()
    problems = check_tree(data, world["universal"], kitchen_keys or world["kitchen_keys"],
                          world["utensils"], world["rates"])
    assert problems == [], (data["goal"]["label"], problems)
    assert r.blocked_steps == [] and data["executable"]
    return data


def _cost(data) -> tuple[float, int]:
    """Sum of -ln(rate) over the known rates, and how many steps have none."""
    rates = [s["success_rate"] for s in data["units"]]
    return sum(-math.log(r) for r in rates if r is not None), sum(r is None for r in rates)


def test_fewest_units_match_the_issue_and_total_433(world, universal_dir):
    depths = min_depths(world["universal"], world["kitchen_keys"], world["utensils"])
    total = 0
    best_of_four = 0
    for goal in world["goals"]:
        r = run(world, goal)
        key = obj_key(r.goal.model_dump())
        if goal.label in NO_TREE:
            assert depths.get(key, INF) == INF  # the independent closure agrees
            assert not r.found and not r.executable and r.optimal is True and r.units == []
            assert r.missing  # the blockers
            continue
        assert r.optimal is True and r.gap == 0.0
        assert r.objective_value == r.lower_bound == r.unit_count
        data = checked(world, r)
        total += data["unit_count"]
        if goal.label in EXPECTED:
            assert data["unit_count"] == EXPECTED[goal.label], goal.label
        # Never more units than an executable tree of the paper's four algorithms.
        paper = [run(world, goal, a) for a in PAPER_ALGORITHMS]
        counts = [p.unit_count for p in paper if p.executable]
        assert r.unit_count <= min(counts), goal.label
        best_of_four += r.unit_count == min(counts)
    assert total == 433
    assert best_of_four == 12  # the best of the four is optimal on only 12 of 23 goals


def test_success_objective_beats_every_executable_tree_of_the_others(world):
    for goal in world["goals"]:
        if goal.label in NO_TREE:
            continue
        r = run(world, goal, objective="success")
        assert r.optimal is True
        data = checked(world, r)
        cost, unknown = _cost(data)
        assert unknown == 0 or min(world["rates"].values()) > 0
        units_tree = checked(world, run(world, goal))
        for other in [units_tree] + [run(world, goal, a).to_json() for a in PAPER_ALGORITHMS]:
            if other["executable"]:
                assert cost <= _cost(other)[0] + 1e-9 or _cost(other)[1], goal.label
        lex = run(world, goal, objective="lex")
        lex_data = checked(world, lex)
        # lex: the fewest units, and among those the likeliest.
        assert lex_data["unit_count"] == units_tree["unit_count"], goal.label
        assert _cost(lex_data)[0] <= _cost(units_tree)[0] + 1e-9, goal.label


def test_shopping_lists(world):
    goals = {g.label: g for g in world["goals"]}
    p, k, u, rates = world["prepared"], world["kitchen"], world["utensils"], world["rates"]
    whipped = suggest_items(p, goals["whipped cream"], k, u, rates)
    assert whipped.optimal and [o.describe() for o in whipped.extra_items] == [
        "mixing bowl (with pudding)"]
    fried = suggest_items(p, goals["fried rice"], k, u, rates)
    assert fried.optimal and len(fried.extra_items) == 2
    for r in (whipped, fried):
        extra = {obj_key(o.model_dump()) for o in r.extra_items}
        checked(world, r, world["kitchen_keys"] | extra)
        # The independent closure: with these items the goal can be made.
        depths = min_depths(world["universal"], world["kitchen_keys"] | extra, world["utensils"])
        assert depths.get(obj_key(r.goal.model_dump()), INF) < INF
    macaroni = suggest_items(p, goals["macaroni"], k, u, rates)
    assert macaroni.extra_items == [] and macaroni.unit_count == 5


def test_fried_rice_needs_two_items_not_one(world):
    """No single object (other than the finished dish: its label and states) lets the
    independent closure reach fried rice: the shopping list's two items are the fewest."""
    goal = next(g for g in world["goals"] if g.label == "fried rice")
    key = obj_key(json.loads(json.dumps(
        {"label": goal.label, "states": goal.states, "ingredients": goal.ingredients,
         "container": goal.container})))
    # Candidates: every object in the goal's backward closure over the universal units.
    producers: dict = {}
    for ins, outs in world["universal"].values():
        for o in outs:
            producers.setdefault(o, []).append(ins)
    seen, stack = {key}, [key]
    while stack:
        for ins in producers.get(stack.pop(), ()):
            for i in ins:
                if i not in seen and i not in world["kitchen_keys"]:
                    seen.add(i)
                    stack.append(i)
    relevant = {k: v for k, v in world["universal"].items()
                if any(o in seen for o in v[1])}
    for item in seen:
        if item[0] == goal.label and item[1] >= key[1]:
            continue
        depths = min_depths(relevant, world["kitchen_keys"] | {item}, world["utensils"])
        assert depths.get(key, INF) == INF, item


def test_alternatives_are_distinct_executable_and_in_order(world):
    goal = next(g for g in world["goals"] if g.label == "macaroni")
    trees = alternatives(world["prepared"], goal, world["kitchen"], world["utensils"],
                         world["rates"], 5)
    assert len(trees) == 5 and trees[0].unit_count == 5
    values = [t.objective_value for t in trees]
    assert values == sorted(values) and all(t.optimal for t in trees)
    sets = [frozenset((s.motion, s.source.line) for s in t.units) for t in trees]
    assert len(set(sets)) == 5
    for t in trees:
        checked(world, t)
