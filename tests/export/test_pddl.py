"""PDDL: names that round-trip, files a maintained parser reads, plans a real planner finds.

The planner is pyperplan (A* with the admissible LM-cut heuristic, so its plans are
shortest); the domain is pruned to the goal's backward subgraph so each search stays
small. Plans are checked with the independent checker in tests/helpers/checker.py.
"""

from __future__ import annotations

import itertools
import logging
import re
from pathlib import Path

import pddl
import pytest
from hypothesis import given
from hypothesis import strategies as st

from foon_tui.export.pddl import (
    decode_name,
    encode_name,
    to_pddl,
    unit_number,
)
from foon_tui.files import load
from foon_tui.parse import parse_text
from foon_tui.search import Kitchen, search
from foon_tui.search.identity import Identity, item_identity
from foon_tui.search.result import Obj
from foon_tui.tables import load_object_list, load_utensils
from tests.helpers.checker import check_tree, foon_units, obj_key
from tests.helpers.fixtures import foon_text

NAME = re.compile(r"^[a-z][-_a-z0-9]*$")

# --- names --------------------------------------------------------------------------
text = st.text(min_size=0, max_size=12)
identities = st.builds(
    Identity, st.text(min_size=1, max_size=12), st.frozensets(text, max_size=3),
    st.lists(text, max_size=3).map(lambda xs: tuple(sorted(xs))), st.none() | text)


@given(identities)
def test_names_are_pddl_names_and_decode_back(ident):
    name = encode_name(ident)
    assert NAME.match(name), name
    assert decode_name(name) == ident
    assert decode_name(name.upper()) == ident  # PDDL ignores case


@given(identities, identities)
def test_different_objects_get_different_names(a, b):
    if a != b:
        assert encode_name(a) != encode_name(b)


def test_names_read_like_the_object():
    ident = Identity("whipped cream", frozenset({"whipped", "creamy"}), (), "mixing bowl")
    assert encode_name(ident) == "whipped-cream__is-creamy__is-whipped__in-mixing-bowl"
    odd = Identity("7-Up", frozenset({"off (ready)"}), ("salt", "salt"), None)
    assert encode_name(odd) == "x__37__2d__55_p__is-off-_28_ready_29___has-salt__has-salt"
    assert decode_name(encode_name(odd)) == odd


# --- a planner over the files as written ------------------------------------------------
def solve(domain: str, problem: str, tmp: Path):
    """Parse both files with the pddl package, then plan with pyperplan: action names."""
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.planner import search_plan
    from pyperplan.search import astar_search

    d, p = tmp / "domain.pddl", tmp / "problem.pddl"
    d.write_text(domain)
    p.write_text(problem)
    parsed = pddl.parse_domain(d)
    problem_ = pddl.parse_problem(p)
    assert problem_.domain_name == parsed.name
    logging.getLogger().setLevel(logging.WARNING)  # pyperplan logs every step at INFO
    plan = search_plan(str(d), str(p), astar_search, LmCutHeuristic)
    return None if plan is None else [op.name.strip("()") for op in plan], parsed


def as_result(task, plan: list[str], goal: Identity, rates: dict) -> dict:
    """A plan as a search result dict, for the independent checker."""
    from foon_tui.search.identity import view_of

    steps = []
    for action in plan:
        unit = task.units[unit_number(action) - 1]
        steps.append({
            "motion": unit.motion.label, "success_rate": rates.get(unit.motion.label),
            "inputs": [Obj.of_view(view_of(o)).model_dump() for o in unit.inputs],
            "outputs": [Obj.of_view(view_of(o)).model_dump() for o in unit.outputs],
            "source": {"unmet": []}})
    known = [s["success_rate"] for s in steps if s["success_rate"] is not None]
    return {"goal": Obj.of_identity(goal).model_dump(), "units": steps,
            "unit_count": len(steps),
            "average_success_rate": sum(known) / len(known) if known else None}


def minimal_units(universal: dict, kitchen: set, goal: tuple, utensils: set,
                  candidates: list) -> int | None:
    """Brute force: the fewest units (a subset of ``candidates``) that make the goal."""
    from tests.helpers.checker import exception_inputs

    def makes(units) -> bool:
        have = set(kitchen)
        changed = True
        while changed:
            changed = False
            for ins, outs in units:
                skip = exception_inputs(ins, utensils)
                if all(o in have for k, o in enumerate(ins) if k not in skip):
                    new = {o for o in outs if (o[1] or o[2] or o[3])} - have
                    if new:
                        have |= new
                        changed = True
        return goal in have

    if goal in kitchen:
        return 0
    for size in range(1, len(candidates) + 1):
        if any(makes(c) for c in itertools.combinations(candidates, size)):
            return size
    return None


# A FOON where breadth-first search takes a long route (the first producer listed) and a
# shorter one exists: the planner must find the short one.
DETOUR = foon_text("detour.txt")

def _kitchen(items):
    from foon_tui.model import KitchenItem

    return [KitchenItem(**i) for i in items]


def test_planner_finds_the_shortest_plan_on_a_small_foon(tmp_path):
    units = parse_text(DETOUR, "detour.txt").subgraph.units
    kitchen = _kitchen([{"label": "flour", "container": "bag"}, {"label": "bowl"},
                        {"label": "water", "container": "jug"}])
    goal = Identity("dough", frozenset({"mixed"}), (), "bowl")
    task = to_pddl(units, kitchen, [goal])
    assert "(not " not in task.domain  # delete-free
    plan, _ = solve(task.domain, task.problem, tmp_path)
    assert plan == ["u4-pour", "u5-mix"]
    bfs = search(units, goal, kitchen, algorithm="bfs")
    assert bfs.found and bfs.unit_count == 4  # the detour: sift, weigh, pour, mix
    universal = foon_units(units)
    brute = minimal_units(universal,
                          {obj_key(Obj.of_identity(item_identity(k)).model_dump())
                           for k in kitchen},
                          obj_key(Obj.of_identity(goal).model_dump()), set(),
                          list(universal.values()))
    assert brute == len(plan) == 2


def test_unreachable_goal_has_no_plan(tmp_path):
    units = parse_text(DETOUR, "detour.txt").subgraph.units
    kitchen = _kitchen([{"label": "bowl"}, {"label": "water", "container": "jug"}])
    goal = Identity("dough", frozenset({"mixed"}), (), "bowl")
    task = to_pddl(units, kitchen, [goal], prune=True)
    plan, _ = solve(task.domain, task.problem, tmp_path)
    assert plan is None
    assert not search(units, goal, kitchen, algorithm="ids").found


def test_object_centred_style_parses_and_plans(tmp_path):
    units = parse_text(DETOUR, "detour.txt").subgraph.units
    kitchen = _kitchen([{"label": "flour", "container": "bag"}, {"label": "bowl"},
                        {"label": "water", "container": "jug"}])
    goal = Identity("dough", frozenset({"mixed"}), (), "bowl")
    task = to_pddl(units, kitchen, [goal], style="objects")
    assert "(in flour bag)" in task.domain and "(is-sifted flour)" in task.domain
    assert "(not (in flour bag))" in task.domain  # sifting takes the flour out of the bag
    plan, parsed = solve(task.domain, task.problem, tmp_path)
    assert {str(p.name) for p in parsed.predicates} >= {"in", "on", "under", "is-mixed"}
    assert plan is not None and plan[-1] == "u5-mix"


# --- the course goals on the shared universal FOON -------------------------------------
# Goals whose pruned domains pyperplan solves in well under a second each; whipped cream
# and fried rice have no executable tree (bfs finds one only through units that need
# their own outputs), and the planner must agree.
SOLVABLE = ["macaroni", "sweet potato", "ice", "vinaigrette", "breakfast muffin",
            "cocktail", "rib", "salmon", "onigiri", "club sandwich"]
UNSOLVABLE = ["whipped cream", "fried rice"]
BRUTE_FORCE = {"ice", "sweet potato", "macaroni", "club sandwich", "rib", "cocktail",
               "breakfast muffin"}  # pruned domains small enough to enumerate subsets


@pytest.fixture(scope="module")
def course(universal_dir):
    index, _, _ = load([universal_dir / "FOON.txt"])
    kitchen = load_object_list(universal_dir / "kitchen.json")
    utensils = load_utensils(universal_dir / "utensils.txt")
    from foon_tui.tables import load_motion_rates

    rates = load_motion_rates(universal_dir / "motion.txt").rates
    goals = {g.label: g for g in load_object_list(universal_dir / "goal_nodes.json")}
    units = index.units()
    return index, units, kitchen, utensils, rates, goals, foon_units(units)


@pytest.mark.parametrize("label", SOLVABLE)
def test_course_goal_plan_is_an_executable_tree_of_the_foon(label, course, tmp_path):
    index, units, kitchen, utensils, rates, goals, universal = course
    goal = item_identity(goals[label])
    task = to_pddl(units, kitchen, [goal], utensils, prune=True)
    assert "(not " not in task.domain
    plan, _ = solve(task.domain, task.problem, tmp_path)
    assert plan, f"no plan for {label}"
    result = as_result(task, plan, goal, rates)
    k = {obj_key(Obj.of_identity(item_identity(i)).model_dump()) for i in kitchen}
    assert check_tree(result, universal, k, set(utensils), rates) == []
    # Delete-free and shortest: no task tree of the search has fewer units.
    for alg in ("bfs", "ids", "gbfs-success", "gbfs-inputs"):
        r = search(index, goal, Kitchen(kitchen), utensils, rates, alg)
        if r.found and not r.blocked_steps:
            assert len(plan) <= r.unit_count, alg
    # Where the optimal retrieval proves its tree best, the shortest plan has its size.
    best = search(index, goal, Kitchen(kitchen), utensils, rates, "optimal", objective="units",
                  time_limit=30)
    assert best.found
    if best.optimal:
        assert best.unit_count == len(plan), (best.unit_count, plan)
    else:
        assert len(plan) <= best.unit_count
    if label in BRUTE_FORCE:
        candidates = [universal_unit(task.units[n - 1]) for n in task.actions]
        brute = minimal_units(universal, k, obj_key(result["goal"]), set(utensils),
                              candidates)
        assert brute == len(plan)


def universal_unit(unit):
    from tests.helpers.checker import node_key

    return ([node_key(o) for o in unit.inputs], [node_key(o) for o in unit.outputs])


@pytest.mark.parametrize("label", UNSOLVABLE)
def test_course_goal_without_executable_tree_has_no_plan(label, course, tmp_path):
    index, units, kitchen, utensils, rates, goals, _ = course
    goal = item_identity(goals[label])
    task = to_pddl(units, kitchen, [goal], utensils, prune=True)
    plan, _ = solve(task.domain, task.problem, tmp_path)
    assert plan is None
    for alg in ("ids", "optimal"):
        assert not search(index, goal, Kitchen(kitchen), utensils, rates, alg).found
