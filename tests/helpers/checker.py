"""An executability checker written apart from the search, to verify every task tree."""

from __future__ import annotations

from collections import Counter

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
