"""The instant tree: a generalized Dijkstra pass (Knuth 1977) over the FOON.

Each object gets the cost of its cheapest derivation counted as a tree (an object used
twice is paid twice): a unit costs its weight plus the costs of its distinct queued
inputs, an object the cheapest unit making it, a kitchen object nothing. The pass runs
once per kitchen, utensil list and weights, over the whole FOON; the tree for a goal is
then read off in O(its size) by following each object's cheapest unit, with a unit that
serves several objects kept once. Weights are positive, so the tree has no cycle.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence

from .prepared import PreparedFoon

Queued = Sequence[tuple[int, ...]]


def consumers(p: PreparedFoon, utensils: frozenset[str]) -> list[list[int]]:
    """Per object, the units that have it among their distinct queued inputs."""
    def build() -> list[list[int]]:
        out: list[list[int]] = [[] for _ in p.views]
        for u, ins in enumerate(p.queued(utensils)):
            for o in dict.fromkeys(ins):
                out[o].append(u)
        return out

    return p.cache(("consumers", utensils), build)


def cheapest(p: PreparedFoon, kitchen: frozenset[int], utensils: frozenset[str],
             weight: Sequence[float]) -> list[int]:
    """Per object, the unit of its cheapest tree derivation (-1: kitchen or unreachable)."""
    queued = p.queued(utensils)
    makes = p.unit_makes
    used_by = consumers(p, utensils)
    n = len(p.views)
    inf = float("inf")
    cost = [inf] * n
    via = [-1] * n
    done = [False] * n
    remaining = [0] * len(queued)
    acc = [0.0] * len(queued)
    heap: list[tuple[float, int]] = []
    push, pop = heapq.heappush, heapq.heappop

    def offer(u: int, c: float) -> None:
        for m in makes[u]:
            if c < cost[m]:
                cost[m] = c
                via[m] = u
                push(heap, (c, m))

    for o in kitchen:
        cost[o] = 0.0
        done[o] = True
    for u, ins in enumerate(queued):
        r = len({o for o in ins if o not in kitchen})
        remaining[u] = r
        if not r:
            offer(u, weight[u])
    while heap:
        c, o = pop(heap)
        if done[o]:
            continue
        done[o] = True
        for u in used_by[o]:
            acc[u] += c
            remaining[u] -= 1
            if not remaining[u]:
                offer(u, weight[u] + acc[u])
    for o in kitchen:
        via[o] = -1
    return via


def tree_of(goal: int, via: Sequence[int], kitchen: frozenset[int], queued: Queued) -> list[int] | None:
    """The goal's tree from :func:`cheapest`, parents before children, or None."""
    if goal in kitchen:
        return []
    if via[goal] < 0:
        return None
    units: dict[int, None] = {}
    stack = [goal]
    seen = {goal}
    while stack:
        u = via[stack.pop()]
        if u in units:
            continue
        units[u] = None
        for i in queued[u]:
            if i not in kitchen and i not in seen:
                seen.add(i)
                stack.append(i)
    return list(units)
