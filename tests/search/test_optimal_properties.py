"""Random small FOONs: optimal retrieval against brute-force enumeration.

The reference enumerates every set of (distinct) units, keeps the executable ones by
the definition (all units run, in some order, each queued input in the kitchen or made
by an earlier unit; "made" as the search counts it: an output with states, ingredients
or a container), and takes the best. It shares nothing with the solver but the parser.
"""

from __future__ import annotations

import math
from itertools import combinations

from hypothesis import given, settings
from hypothesis import strategies as st

from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import (
    PAPER_ALGORITHMS,
    Kitchen,
    PreparedFoon,
    alternatives,
    search,
    suggest_items,
)
from tests.helpers.checker import check_tree, foon_units, unit_key
from tests.search.test_properties import (
    RATES,
    UTENSILS,
    _goal_items,
    _key,
    _setup,
    foon_st,
    kitchen_st,
)

LOW = min(RATES.values())  # what an unknown rate counts as
MAX_UNITS = 10  # 2**10 sets per goal


def made(u) -> list[tuple]:
    return [o for o in u[2] if o[1] or o[2] or o[3]]


def runs(ref, units, kitchen) -> set | None:
    """What the kitchen holds after all ``units`` ran, or None if some cannot run."""
    have = set(kitchen)
    left = list(units)
    while left:
        ready = [u for u in left if all(o in have for o in ref.queued(u))]
        if not ready:
            return None
        for u in ready:
            have.update(made(u))
            left.remove(u)
    return have


def cost(units) -> float:
    return sum(-math.log(RATES.get(u[3], LOW)) for u in units)


def executable_sets(ref, goal, kitchen):
    for r in range(len(ref.units) + 1):
        for s in combinations(ref.units, r):
            have = runs(ref, s, kitchen)
            if have is not None and goal in have:
                yield s


def tree_keys(result) -> frozenset:
    return frozenset(unit_key(s.motion, [_key(KitchenItem(**o.model_dump())) for o in s.inputs],
                              [_key(KitchenItem(**o.model_dump())) for o in s.outputs])
                     for s in result.units)


def step_cost(result) -> float:
    return sum(-math.log(s.success_rate if s.success_rate is not None else LOW)
               for s in result.units)


small_foon = foon_st.filter(lambda units: len(units) <= MAX_UNITS)


@settings(max_examples=40, deadline=None)
@given(small_foon, kitchen_st)
def test_optimal_matches_brute_force(units, kitchen_idx):
    text, items, kitchen_keys, ref = _setup(units, kitchen_idx)
    parsed = parse_text(text, "r.txt").subgraph.units
    prepared, universal = PreparedFoon(parsed), foon_units(parsed)
    for goal in _goal_items(ref):
        key = _key(goal)
        sets = list(executable_sets(ref, key, kitchen_keys))
        results = {obj: search(prepared, goal, Kitchen(items), UTENSILS, RATES, "optimal",
                               objective=obj) for obj in ("units", "success", "lex")}
        for obj, r in results.items():
            assert r.optimal is True, obj
            assert r.found == r.executable == bool(sets), obj
            if not sets:
                assert r.units == [] and r.missing
                continue
            assert check_tree(r.to_json(), universal, kitchen_keys, UTENSILS, RATES) == []
            assert r.blocked_steps == []
            assert tree_keys(r) in {frozenset(u[0] for u in s) for s in sets}
        for alg in PAPER_ALGORITHMS:  # executable: exactly when all its units can run
            r = search(prepared, goal, Kitchen(items), UTENSILS, RATES, alg)
            tree = [u for u in ref.units if u[0] in tree_keys(r)]
            have = runs(ref, tree, kitchen_keys) if r.found else None
            assert r.executable == (have is not None and key in have), alg
        if not sets:
            continue
        assert results["units"].unit_count == min(len(s) for s in sets)
        best = min(cost(s) for s in sets)
        assert math.isclose(results["success"].objective_value, best, abs_tol=1e-7)
        assert math.isclose(step_cost(results["success"]), best, abs_tol=1e-7)
        lex = min((len(s), cost(s)) for s in sets)
        r = results["lex"]
        assert r.unit_count == lex[0] and math.isclose(step_cost(r), lex[1], abs_tol=1e-7)


@settings(max_examples=30, deadline=None)
@given(small_foon, kitchen_st, st.sampled_from(["units", "success"]))
def test_alternatives_are_the_next_best_distinct_trees(units, kitchen_idx, objective):
    text, items, kitchen_keys, ref = _setup(units, kitchen_idx)
    prepared = PreparedFoon(parse_text(text, "r.txt").subgraph.units)
    value = len if objective == "units" else cost
    for goal in _goal_items(ref):
        sets = list(executable_sets(ref, _key(goal), kitchen_keys))
        trees = alternatives(prepared, goal, Kitchen(items), UTENSILS, RATES, 3,
                             objective=objective)
        if not sets:
            assert len(trees) == 1 and not trees[0].found
            continue
        earlier: list[frozenset] = []
        for t in trees:
            # The best executable set that contains no earlier tree (a no-good cut each).
            allowed = [s for s in sets
                       if not any(e <= frozenset(u[0] for u in s) for e in earlier)]
            assert allowed and t.optimal
            mine = tree_keys(t)
            assert mine in {frozenset(u[0] for u in s) for s in allowed}
            expected = min(value(s) for s in allowed)
            got = t.unit_count if objective == "units" else step_cost(t)
            assert math.isclose(got, expected, abs_tol=1e-7)
            earlier.append(mine)
        if len(trees) < 3:  # no further tree exists
            assert not [s for s in sets
                        if not any(e <= frozenset(u[0] for u in s) for e in earlier)]


@settings(max_examples=25, deadline=None)
@given(foon_st.filter(lambda units: len(units) <= 7), kitchen_st)
def test_shopping_list_is_the_fewest_items_then_units(units, kitchen_idx):
    text, items, kitchen_keys, ref = _setup(units, kitchen_idx)
    parsed = parse_text(text, "r.txt").subgraph.units
    prepared, universal = PreparedFoon(parsed), foon_units(parsed)
    objects = sorted({o for u in ref.units for o in u[1] + u[2]} - kitchen_keys, key=repr)
    for goal in _goal_items(ref):
        key = _key(goal)
        buyable = [o for o in objects if not (o[0] == key[0] and o[1] >= key[1])]
        r = suggest_items(prepared, goal, Kitchen(items), UTENSILS, RATES)
        expected = None
        for n in range(len(buyable) + 1):
            options = []
            for extra in combinations(buyable, n):
                sizes = [len(s) for s in executable_sets(ref, key, kitchen_keys | set(extra))]
                if sizes:
                    options.append(min(sizes))
            if options:
                expected = (n, min(options))
                break
        if expected is None:
            assert not r.found and r.optimal
            continue
        assert r.found and r.optimal and r.executable
        assert (len(r.extra_items), r.unit_count) == expected
        extra = {_key(KitchenItem(**o.model_dump())) for o in r.extra_items}
        assert not any(o[0] == key[0] and o[1] >= key[1] for o in extra)
        assert check_tree(r.to_json(), universal, kitchen_keys | extra, UTENSILS, RATES) == []
