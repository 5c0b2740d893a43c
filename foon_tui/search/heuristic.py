"""Instant trees: generalized Dijkstra passes (Knuth 1977).

:func:`shallowest` reads a tree off the forward closure's levels (the max-plus-one pass
that :func:`~foon_tui.search.algorithms.depth_bounds` keeps per kitchen): each object is
made by a unit one level below it, so it takes O(tree) and has no cycle. It is the first
answer.

:func:`cheapest` is the sum pass over the goal's subgraph, usually a smaller tree:
Each object gets the cost of its cheapest derivation counted as a tree (an object used
twice is paid twice): a unit costs its weight plus the costs of its distinct queued
inputs, an object the cheapest unit making it, a kitchen object nothing. The goal's tree
is then read off by following each object's cheapest unit, with a unit that serves
several objects kept once (duplicates removed). A unit is offered only once all its
inputs are settled, so following the chosen units always reaches settled objects first:
the tree has no cycle. O(subgraph log subgraph).
"""

from __future__ import annotations

import heapq
from collections.abc import Collection, Sequence

from .executable import tree_from

Queued = Sequence[tuple[int, ...]]


def cheapest(units: Sequence[int], kitchen: Collection[int], queued: Queued, makes: Queued,
             weight: Sequence[float]) -> dict[int, int]:
    """Object -> the unit of its cheapest tree derivation, over ``units`` only."""
    used_by: dict[int, list[int]] = {}
    remaining: dict[int, int] = {}
    acc: dict[int, float] = {}
    cost: dict[int, float] = {}
    via: dict[int, int] = {}
    heap: list[tuple[float, int]] = []
    push, pop = heapq.heappush, heapq.heappop

    def offer(u: int, c: float) -> None:
        for m in makes[u]:
            if m not in kitchen and c < cost.get(m, float("inf")):
                cost[m] = c
                via[m] = u
                push(heap, (c, m))

    for u in units:
        ins = {o for o in queued[u] if o not in kitchen}
        remaining[u] = len(ins)
        acc[u] = 0.0
        for o in ins:
            used_by.setdefault(o, []).append(u)
        if not ins:
            offer(u, weight[u])
    done: set[int] = set()
    while heap:
        c, o = pop(heap)
        if o in done:
            continue
        done.add(o)
        for u in used_by.get(o, ()):
            acc[u] += c
            remaining[u] -= 1
            if not remaining[u]:
                offer(u, weight[u] + acc[u])
    return via


def shallowest(producers: Sequence[Sequence[int]], goal: int, kitchen: Collection[int],
               queued: Queued, bound: Sequence[int], need: Sequence[int]) -> list[int] | None:
    """A tree whose every object is made by the first unit one level below it (``bound``:
    per object its level, ``need``: per unit the deepest level of its inputs), parents
    before children, or None when the goal is out of reach."""
    if goal in kitchen:
        return []
    if goal >= len(bound) or bound[goal] >= 1 << 30:
        return None

    def maker(o: int) -> int:
        return next(u for u in producers[o] if need[u] == bound[o] - 1)

    return tree_from(goal, maker, kitchen, queued)


def tree_of(goal: int, via: dict[int, int], kitchen: Collection[int],
            queued: Queued) -> list[int] | None:
    """The goal's tree from :func:`cheapest`, parents before children, or None."""
    if goal in kitchen:
        return []
    if goal not in via:
        return None
    return tree_from(goal, via.__getitem__, kitchen, queued)
