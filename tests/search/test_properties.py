"""Random small FOONs: the fast algorithms agree with plain reference versions.

The references below follow the definitions word for word, with no memo, no depth
bounds and no interning, on the checker's own object keys; on small FOONs they are
quick enough. IDS must return exactly the tree a plain depth-limited DFS with a
path check returns at the smallest limit, and its depth must be the independent
minimum.
"""

from __future__ import annotations

import random
from collections import deque

from hypothesis import given, settings
from hypothesis import strategies as st

from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import Kitchen, PreparedFoon, search
from tests.helpers.checker import (
    INF,
    check_tree,
    exception_inputs,
    foon_units,
    min_depths,
    node_key,
    unit_key,
)

POOL = [  # (lines, KitchenItem)
    ("O\ta\nS\ts", KitchenItem(label="a", states=["s"])),
    ("O\tb\nS\ts", KitchenItem(label="b", states=["s"])),
    ("O\tc\nS\ts", KitchenItem(label="c", states=["s"])),
    ("O\td\nS\tt", KitchenItem(label="d", states=["t"])),
    ("O\te\nS\ts", KitchenItem(label="e", states=["s"])),
    ("O\tf\nS\ts", KitchenItem(label="f", states=["s"])),
    ("O\tbowl\nS\tcontains\t{a}", KitchenItem(label="bowl", ingredients=["a"])),
    ("O\ta\nS\tin\t[bowl]", KitchenItem(label="a", container="bowl")),
    ("O\ttool", KitchenItem(label="tool")),  # no states: never counts as made
]
MOTIONS = ["m1", "m2", "m3", "m4"]
RATES = {"m1": 0.5, "m2": 0.9, "m3": 0.5}  # m4 has no rate
UTENSILS = {"bowl"}

unit_st = st.tuples(st.lists(st.integers(0, len(POOL) - 1), min_size=1, max_size=3),
                    st.sampled_from(MOTIONS),
                    st.lists(st.integers(0, len(POOL) - 1), min_size=1, max_size=2))
foon_st = st.lists(unit_st, min_size=1, max_size=14)
kitchen_st = st.sets(st.integers(0, len(POOL) - 1), max_size=4)


@st.composite
def layered_st(draw):
    """Deeper FOONs: object i is mostly made from lower objects, with some back edges
    (cycles) and several producers per object, so that depth limits leave slack."""
    n = draw(st.integers(4, 9))
    units = []
    for i in range(1, n):
        for _ in range(draw(st.integers(1, 4))):
            ins = draw(st.lists(st.one_of(st.integers(0, i - 1), st.integers(0, n - 1)),
                                min_size=1, max_size=3))
            units.append((ins, draw(st.sampled_from(MOTIONS)), [i]))
    order = draw(st.permutations(range(len(units))))
    kitchen = draw(st.sets(st.integers(0, 1), min_size=1))
    return [units[k] for k in order], kitchen, n


def layered_text(units) -> str:
    out = ["//"]
    for ins, motion, outs in units:
        out += [f"O\tx{i}\nS\ts" for i in ins] + [f"M\t{motion}"]
        out += [f"O\tx{o}\nS\ts" for o in outs] + ["//"]
    return "\n".join(out) + "\n"


def foon_text(units) -> str:
    out = ["//"]
    for ins, motion, outs in units:
        out += [POOL[i][0] for i in ins] + [f"M\t{motion}"] + [POOL[o][0] for o in outs] + ["//"]
    return "\n".join(out) + "\n"


class Reference:
    """The definitions, plainly, on parsed units and the checker's keys."""

    def __init__(self, text: str, kitchen: set[tuple]) -> None:
        seen = set()
        self.units = []  # (key, inputs, outputs, motion), deduplicated, in file order
        for u in parse_text(text, "r.txt").subgraph.units:
            ins = [node_key(o) for o in u.inputs]
            outs = [node_key(o) for o in u.outputs]
            key = unit_key(u.motion.label, ins, outs)
            if key not in seen:
                seen.add(key)
                self.units.append((key, ins, outs, u.motion.label))
        self.kitchen = kitchen

    def candidates(self, o):
        return [u for u in self.units if o in u[2] and (o[1] or o[2] or o[3])]

    def queued(self, u):
        skip = exception_inputs(u[1], UTENSILS)
        return [o for k, o in enumerate(u[1]) if k not in skip]

    def greedy(self, goal, policy):
        def weight(u):
            return sum(len(o[2]) or 1 for o in u[1])

        def rate(u):
            return RATES.get(u[3], -1.0)

        queue, visited, tree, missing, expanded = deque([goal]), [], [], [], 0
        while queue:
            o = queue.popleft()
            if o in visited:
                continue
            visited.append(o)
            if o in self.kitchen:
                continue
            expanded += 1
            cands = self.candidates(o)
            if not cands:
                missing.append(o)
                continue
            best = cands[0]
            for c in cands[1:]:  # strictly better only: ties keep the first
                if policy == "gbfs-success" and rate(c) > rate(best):
                    best = c
                if policy == "gbfs-inputs" and weight(c) < weight(best):
                    best = c
            if best in tree:
                continue
            tree.append(best)
            queue.extend(self.queued(best))
        return tree, missing, expanded

    def ids(self, goal):
        if goal in self.kitchen:
            return [], 0

        def solve(o, b, path):
            if o in self.kitchen:
                return []
            if o in path or b == 0:
                return None
            for u in self.candidates(o):
                chosen = [u]
                for i in self.queued(u):
                    sub = solve(i, b - 1, path | {o})
                    if sub is None:
                        break
                    chosen += sub
                else:
                    return chosen
            return None

        n_objects = len({o for u in self.units for o in u[1] + u[2]})
        for limit in range(1, n_objects + 2):
            found = solve(goal, limit, frozenset())
            if found is not None:
                return list({u[0]: u for u in found}.values()), limit
        return None, None


def _setup(units, kitchen_idx):
    text = foon_text(units)
    items = [POOL[i][1] for i in sorted(kitchen_idx)]
    kitchen_keys = {(k.label, frozenset(k.states), tuple(sorted(k.ingredients)), k.container)
                    for k in items}
    return text, items, kitchen_keys, Reference(text, kitchen_keys)


def _goal_items(ref):
    outs = {o for u in ref.units for o in u[2]}
    return [it for _, it in POOL if (it.label, frozenset(it.states), tuple(it.ingredients),
                                     it.container) in outs]


def _key(item):
    return (item.label, frozenset(item.states), tuple(sorted(item.ingredients)), item.container)


def _step_keys(result):
    return sorted(repr(unit_key(s.motion, [_key(KitchenItem(**o.model_dump())) for o in s.inputs],
                                [_key(KitchenItem(**o.model_dump())) for o in s.outputs]))
                  for s in result.units)


@settings(max_examples=150, deadline=None)
@given(foon_st, kitchen_st)
def test_greedy_algorithms_match_the_reference(units, kitchen_idx):
    text, items, kitchen_keys, ref = _setup(units, kitchen_idx)
    prepared = PreparedFoon(parse_text(text, "r.txt").subgraph.units)
    universal = foon_units(parse_text(text, "r.txt").subgraph.units)
    for goal in _goal_items(ref):
        for alg in ("bfs", "gbfs-success", "gbfs-inputs"):
            r = search(prepared, goal, Kitchen(items), UTENSILS, RATES, alg)
            tree, missing, expanded = ref.greedy(_key(goal), alg)
            assert _step_keys(r) == sorted(repr(u[0]) for u in tree)
            assert [_key(KitchenItem(**m.model_dump())) for m in r.missing] == missing
            assert r.expanded == expanded and r.found == (not missing)
            if r.found:
                assert check_tree(r.to_json(), universal, kitchen_keys, UTENSILS, RATES) == []


@settings(max_examples=150, deadline=None)
@given(foon_st, kitchen_st)
def test_ids_matches_the_plain_depth_limited_search(units, kitchen_idx):
    text, items, kitchen_keys, ref = _setup(units, kitchen_idx)
    prepared = PreparedFoon(parse_text(text, "r.txt").subgraph.units)
    universal = foon_units(parse_text(text, "r.txt").subgraph.units)
    depths = min_depths(universal, kitchen_keys, UTENSILS)
    for goal in _goal_items(ref):
        r = search(prepared, goal, Kitchen(items), UTENSILS, RATES, "ids")
        tree, limit = ref.ids(_key(goal))
        if tree is None:
            assert not r.found and r.missing and depths.get(_key(goal), INF) == INF
            continue
        assert r.found and r.depth == limit == depths[_key(goal)]
        assert _step_keys(r) == sorted(repr(u[0]) for u in tree)
        assert r.blocked_steps == []
        assert check_tree(r.to_json(), universal, kitchen_keys, UTENSILS, RATES) == []


def _check_layered(units, kitchen_idx, n):
    text = layered_text(units)
    items = [KitchenItem(label=f"x{i}", states=["s"]) for i in sorted(kitchen_idx)]
    kitchen_keys = {_key(k) for k in items}
    ref = Reference(text, kitchen_keys)
    parsed = parse_text(text, "r.txt").subgraph.units
    prepared = PreparedFoon(parsed)
    depths = min_depths(foon_units(parsed), kitchen_keys, UTENSILS)
    for i in range(n):
        goal = KitchenItem(label=f"x{i}", states=["s"])
        r = search(prepared, goal, Kitchen(items), UTENSILS, RATES, "ids")
        tree, limit = ref.ids(_key(goal))
        if tree is None:
            assert not r.found and depths.get(_key(goal), INF) == INF
            continue
        assert r.found and r.depth == limit == depths[_key(goal)]
        assert _step_keys(r) == sorted(repr(u[0]) for u in tree)


@settings(max_examples=150, deadline=None)
@given(layered_st())
def test_ids_matches_the_plain_search_on_deeper_foons(case):
    _check_layered(*case)


def test_ids_matches_the_plain_search_on_2000_seeded_foons():
    # Cases where the path check, or the reuse of remembered results under another path,
    # changes the answer are rare (about 1 search in 2000 here), so sweep many.
    rng = random.Random(20211021)
    for _ in range(2000):
        n = rng.randint(4, 9)
        units = []
        for i in range(1, n):
            for _ in range(rng.randint(1, 4)):
                ins = [rng.choice((rng.randint(0, i - 1), rng.randint(0, n - 1)))
                       for _ in range(rng.randint(1, 3))]
                units.append((ins, rng.choice(MOTIONS), [i]))
        rng.shuffle(units)
        _check_layered(units, {0} | ({1} if rng.random() < 0.5 else set()), n)
