"""All 25 goals of goal_nodes.json x all algorithms on the shared universal FOON.

Every tree is checked by the independent checker (tests/search/test_checker.py).
Two goals have no tree without a cycle, so IDS, which never follows a cycle, reports
them as not found, while the greedy algorithms (the published definitions: a visited
object is skipped) return trees whose marked steps consume what they make:

- whipped cream: every derivation needs the mixing bowl holding condensed milk, cream
  cheese and pudding mix in the mixer, and the only unit making it ('pour and blend',
  FOON.txt line 4827) lists that very bowl among its inputs;
- fried rice: the packet of carrot, corn and green pea is made only by a 'pour' that
  needs it (line 35333), and the bottle of water is made only from the opened bottle of
  water, which is made only from the bottle (lines 35219 and 35226).
"""

from __future__ import annotations

import pytest

from foon_tui.search import ALGORITHMS, search
from tests.helpers.checker import INF, check_tree, min_depths, obj_key

NO_ACYCLIC_TREE = {
    "whipped cream": [("mixing bowl", (), ("condensed milk", "cream cheese", "pudding mix"),
                       "mixer")],
    "fried rice": [("packet", (), ("carrot", "corn", "green pea"), None),
                   ("bottle", (), ("water",), None),
                   ("bottle", ("opened",), ("water",), None)],
}


@pytest.fixture(scope="module")
def depths(world):
    return min_depths(world["universal"], world["kitchen_keys"], world["utensils"])


def test_there_are_25_goals(world):
    assert len(world["goals"]) == 25


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_every_goal_gives_a_checked_tree(world, depths, algorithm):
    for goal in world["goals"]:
        r = search(world["prepared"], goal, world["kitchen"], world["utensils"],
                   world["rates"], algorithm)
        data = r.to_json()
        key = obj_key(data["goal"])
        if algorithm in ("ids", "optimal") and goal.label in NO_ACYCLIC_TREE:
            assert depths.get(key, INF) == INF, goal.label  # confirmed independently
            assert not data["found"] and not data["executable"] and data["units"] == []
            assert [obj_key(m) for m in data["missing"]] == [
                (lab, frozenset(st), ing, c) for lab, st, ing, c in NO_ACYCLIC_TREE[goal.label]]
            continue
        assert data["found"], (goal.label, algorithm, data["missing"])
        problems = check_tree(data, world["universal"], world["kitchen_keys"],
                              world["utensils"], world["rates"])
        assert problems == [], (goal.label, algorithm, problems)
        assert data["executable"] == (r.blocked_steps == []), (goal.label, algorithm)
        if algorithm == "optimal":
            assert data["executable"] and data["optimal"], goal.label
        if algorithm == "ids":
            # The shallowest tree: its depth is the independent minimum, and it runs in order.
            assert data["depth"] == depths[key], goal.label
            assert r.blocked_steps == []
        elif not r.blocked_steps:  # a tree with a cycle can look shallower than it is
            assert data["depth"] >= depths[key], (goal.label, algorithm)


def test_greedy_trees_of_cyclic_goals_mark_their_steps(world):
    goal = next(g for g in world["goals"] if g.label == "whipped cream")
    r = search(world["prepared"], goal, world["kitchen"], world["utensils"], world["rates"],
               "bfs")
    assert r.found and r.blocked_steps
    step = r.units[r.blocked_steps[0] - 1]
    assert step.motion == "pour and blend" and step.source.line == 4827
    # The unmet input is one of the step's own outputs.
    assert {obj_key(o.model_dump()) for o in step.source.unmet} <= {
        obj_key(o.model_dump()) for o in step.outputs}


def test_ids_is_never_deeper_than_an_executable_greedy_tree(world):
    for goal in world["goals"]:
        if goal.label in NO_ACYCLIC_TREE:
            continue
        res = {a: search(world["prepared"], goal, world["kitchen"], world["utensils"],
                         world["rates"], a) for a in ALGORITHMS}
        assert all(res["ids"].depth <= r.depth for r in res.values() if not r.blocked_steps), \
            goal.label
