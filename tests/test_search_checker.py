"""An independent checker for task trees, and tests that it rejects bad trees.

It works from the JSON form of a result (the CLI contract) and the universal FOON as
parsed by the core, and re-derives everything on its own: the un-indexed object view
(``in [x]`` is the container, ``contains {..}`` the ingredients, other states plain),
unit identity, kitchen matching and the utensil exception. It shares no code with
``foon_tui.search``.
"""

from __future__ import annotations

from collections import Counter

import pytest

from foon_tui.parse import parse_text

INF = float("inf")


def obj_key(o: dict) -> tuple:
    return (o["label"], frozenset(o["states"]), tuple(sorted(o["ingredients"])),
            o["container"] or None)


def node_key(node) -> tuple:
    """A parsed un-indexed object node as an OBJ key."""
    plain, ingredients, container = [], [], None
    for s in node.states:
        if s.label == "contains" and s.ingredients:
            ingredients += list(s.ingredients)
        elif s.label == "in" and s.related and container is None:
            container = s.related[0]
        else:
            plain.append(s.label)
    return (node.label, frozenset(plain), tuple(sorted(ingredients)), container)


def unit_key(motion: str, inputs, outputs) -> tuple:
    return (motion, frozenset(Counter(inputs).items()), frozenset(Counter(outputs).items()))


def foon_units(units) -> dict[tuple, list]:
    """Universal units by key -> (inputs, outputs) as OBJ keys, for an un-indexed FOON."""
    out = {}
    for u in units:
        ins = [node_key(o) for o in u.inputs]
        outs = [node_key(o) for o in u.outputs]
        out.setdefault(unit_key(u.motion.label, ins, outs), (ins, outs))
    return out


def exception_inputs(inputs: list[tuple], utensils: set[str]) -> set[int]:
    """Positions of utensil inputs holding one ingredient X beside an input X in it."""
    skip = set()
    for k, (label, _, ingredients, _) in enumerate(inputs):
        if label in utensils and len(ingredients) == 1 and any(
                m != k and o[0] == ingredients[0] and o[3] == label
                for m, o in enumerate(inputs)):
            skip.add(k)
    return skip


def check_tree(result: dict, universal: dict, kitchen: set[tuple], utensils: set[str],
               rates: dict[str, float]) -> list[str]:
    """Problems with a found tree; [] when it passes."""
    problems = []
    steps = result["units"]
    made = set()
    for s in steps:
        made.update(obj_key(o) for o in s["outputs"])
    for n, s in enumerate(steps, 1):
        ins = [obj_key(o) for o in s["inputs"]]
        outs = [obj_key(o) for o in s["outputs"]]
        if unit_key(s["motion"], ins, outs) not in universal:
            problems.append(f"step {n} ({s['motion']}) is not a unit of the universal FOON")
        skip = exception_inputs(ins, utensils)
        for k, o in enumerate(ins):
            if k not in skip and o not in kitchen and o not in made:
                problems.append(f"step {n}: input {o} is neither in the kitchen nor made")
        expected = rates.get(s["motion"])
        if s["success_rate"] != expected:
            problems.append(f"step {n}: rate {s['success_rate']} != table {expected}")
    goal = obj_key(result["goal"])
    if goal not in made and goal not in kitchen:
        problems.append("the goal is not made")
    if result["unit_count"] != len(steps):
        problems.append("unit_count does not count the steps")
    known = [rates[s["motion"]] for s in steps if s["motion"] in rates]
    avg = sum(known) / len(known) if known else None
    if (avg is None) != (result["average_success_rate"] is None) or (
            avg is not None and abs(avg - result["average_success_rate"]) > 1e-9):
        problems.append(f"average success rate {result['average_success_rate']} != {avg}")
    problems += check_order(steps, kitchen, utensils)
    return problems


def check_order(steps: list[dict], kitchen: set[tuple], utensils: set[str]) -> list[str]:
    """Steps run in order except the marked ones, and exactly those are marked."""
    problems = []
    have = set(kitchen)
    for n, s in enumerate(steps, 1):
        ins = [obj_key(o) for o in s["inputs"]]
        skip = exception_inputs(ins, utensils)
        unmet = {o for k, o in enumerate(ins) if k not in skip and o not in have}
        marked = {obj_key(o) for o in s["source"]["unmet"]}
        if unmet != marked:
            problems.append(f"step {n}: unmet inputs {unmet} but marked {marked}")
        have.update(obj_key(o) for o in s["outputs"])
    return problems


def min_depths(universal: dict, kitchen: set[tuple], utensils: set[str]) -> dict:
    """Shallowest derivation depth of every object (Bellman-Ford style fixpoint)."""
    depth = {k: 0 for k in kitchen}
    changed = True
    while changed:
        changed = False
        for ins, outs in universal.values():
            skip = exception_inputs(ins, utensils)
            need = max((depth.get(o, INF) for k, o in enumerate(ins) if k not in skip),
                       default=0)
            if need == INF:
                continue
            for o in outs:
                if (o[1] or o[2] or o[3]) and depth.get(o, INF) > need + 1:
                    depth[o] = need + 1
                    changed = True
    return depth


# --- the checker itself must fail bad trees ---------------------------------------------
FOON = """\
//
O\tbowl
S\tcontains\t{salt}
O\tsalt
S\tin\t[bowl]
O\tpot
S\tempty
M\tpour
O\tpot
S\tcontains\t{salt}
//
O\tpot
S\tcontains\t{salt}
O\tspoon
M\tstir
O\tpot
S\tstirred
S\tcontains\t{salt}
//
"""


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
