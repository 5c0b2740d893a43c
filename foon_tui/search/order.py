"""Put a task tree's units in an order a robot can execute.

A unit can run once each of its queued inputs is in the kitchen or made by a unit
that ran before it. Among the units that can run, the one closest to the leaves
goes first (the reverse of the order in which the search chose them), so a tree
that is already in executable order comes out as the search wrote it, leaves first.

Some trees have no such order, e.g. when a unit consumes its own output. Then the
first unit left (again leaves first) runs anyway and is marked with the inputs
nothing has made yet; what it makes is available to the steps after it.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence


def _runnable_prefix(units: Sequence[int], kitchen: frozenset[int],
                     inputs: Callable[[int], tuple[int, ...]],
                     outputs: Callable[[int], tuple[int, ...]], made: set[int]) -> int:
    """How many of ``units`` run in the order given; their outputs go into ``made``.
    Most trees, or a long prefix of them, already run in this order."""
    for start, u in enumerate(units):
        if any(o not in kitchen and o not in made for o in inputs(u)):
            return start
        made.update(outputs(u))
    return len(units)


def execution_order(
    units: Sequence[int],
    kitchen: frozenset[int],
    inputs: Callable[[int], tuple[int, ...]],
    outputs: Callable[[int], tuple[int, ...]],
) -> list[tuple[int, tuple[int, ...]]]:
    """``units`` leaves first; returns (unit, inputs not yet available) in run order."""
    made: set[int] = set()
    start = _runnable_prefix(units, kitchen, inputs, outputs, made)
    out: list[tuple[int, tuple[int, ...]]] = [(u, ()) for u in units[:start]]
    if start == len(units):
        return out
    # The rest: whenever units can run, the one closest to the leaves runs first (a heap
    # of ranks); the prefix above is what this rule gives too.
    rest = units[start:]
    need: list[set[int]] = []
    waiting: dict[int, list[int]] = {}
    ready: list[int] = []
    for r, u in enumerate(rest):
        missing = {o for o in inputs(u) if o not in kitchen and o not in made}
        need.append(missing)
        for o in missing:
            w = waiting.get(o)
            if w is None:
                waiting[o] = [r]
            else:
                w.append(r)
        if not missing:
            ready.append(r)  # in rank order: already a heap
    done = [False] * len(rest)
    next_forced = 0
    while len(out) < len(units):
        if ready:
            r = heapq.heappop(ready)
            if done[r]:
                continue
            unmet: tuple[int, ...] = ()
        else:  # no unit can run: take the first one left and mark it
            while done[next_forced]:
                next_forced += 1
            r = next_forced
            unmet = tuple(dict.fromkeys(o for o in inputs(rest[r]) if o in need[r]))
        done[r] = True
        out.append((rest[r], unmet))
        for o in outputs(rest[r]):
            if o in made or o in kitchen:
                continue
            made.add(o)
            for w in waiting.pop(o, ()):
                need[w].discard(o)
                if not need[w] and not done[w]:
                    heapq.heappush(ready, w)
    return out
