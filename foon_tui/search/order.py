"""Put a task tree's units in an order a robot can execute.

A unit can run once each of its queued inputs is in the kitchen or made by a unit
that ran before it. The units are taken leaves first (the reverse of the order in
which the search chose them); before a unit runs, the units of the tree that make
its missing inputs run first (depth first, in the same order). A tree that is
already in executable order comes out as the search wrote it.

Some trees have no such order, e.g. when a unit consumes its own output: an input
whose maker is still waiting for this very unit is left unmet, the unit runs where
it stands and is marked with the inputs nothing has made yet.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence


def execution_order(
    units: Sequence[int],
    kitchen: frozenset[int],
    inputs: Callable[[int], tuple[int, ...]],
    outputs: Callable[[int], tuple[int, ...]],
) -> list[tuple[int, tuple[int, ...]]]:
    """``units`` leaves first; returns (unit, inputs not yet available) in run order."""
    made: set[int] = set()
    for u in units:  # most trees already run in this order
        for o in inputs(u):
            if o not in kitchen and o not in made:
                break
        else:
            made.update(outputs(u))
            continue
        break
    else:
        return [(u, ()) for u in units]

    makers: dict[int, int] = {}  # object -> the first unit (leaves first) making it
    for u in units:
        for o in outputs(u):
            makers.setdefault(o, u)
    made = set()
    started: set[int] = set()
    out: list[tuple[int, tuple[int, ...]]] = []
    for root in units:
        if root in started:
            continue
        started.add(root)
        stack = [root]
        while stack:
            u = stack[-1]
            # Run first the maker of the first input still missing, if it has not started.
            for o in inputs(u):
                if o not in kitchen and o not in made:
                    m = makers.get(o)
                    if m is not None and m not in started:
                        started.add(m)
                        stack.append(m)
                        break
            else:
                stack.pop()
                unmet = tuple(dict.fromkeys(
                    o for o in inputs(u) if o not in kitchen and o not in made))
                out.append((u, unmet))
                made.update(outputs(u))
    return out
