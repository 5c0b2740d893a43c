"""Forward closure from the kitchen and the goal's backward subgraph.

The forward closure is what the kitchen can ever make: an object is reachable once some
unit whose queued inputs are all reachable makes it; such a unit *can run*. It is the
level-by-level pass of :func:`~foon_tui.search.algorithms.depth_bounds` (O(units), kept
per kitchen), so a goal outside it is known at once to have no executable tree.

The backward subgraph of a goal is every unit that could take part in its tree: the
producers of the goal, the producers of their inputs, and so on, keeping only units that
can run (or all units, for the shopping list, where bought items make more units run).
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass

from .prepared import INF, Kitchen, PreparedFoon


@dataclass(frozen=True, slots=True)
class Closure:
    reachable: list[bool]  # per object
    runnable: list[bool]  # per unit


def closure(p: PreparedFoon, kitchen: Kitchen, utensils: frozenset[str]) -> Closure:
    """The forward closure for this kitchen, kept until the FOON or the kitchen changes."""
    from .algorithms import depth_bounds

    k = p.kitchen_objects(kitchen)
    queued = p.queued(utensils)
    bounds = p.kitchen_cache(kitchen, ("bounds", utensils),
                             lambda: depth_bounds(p, k, queued))

    def build() -> Closure:
        bound, need = bounds
        return Closure([b != INF for b in bound], [n != INF for n in need])

    return p.kitchen_cache(kitchen, ("closure", utensils), build)


@dataclass(frozen=True, slots=True)
class Subgraph:
    units: list[int]  # in the order found (breadth first from the goal)
    objects: list[int]  # objects not in the kitchen that some unit here needs, or the goal


def backward(p: PreparedFoon, goal: int, kitchen: Collection[int],
             queued: Sequence[tuple[int, ...]], runnable: Sequence[bool] | None) -> Subgraph:
    """The units that can take part in a tree for ``goal`` (``runnable=None``: all)."""
    producers = p.producers
    units: list[int] = []
    objects = [goal]
    seen_o = {goal}
    seen_u: set[int] = set()
    at = 0
    while at < len(objects):
        o = objects[at]
        at += 1
        for u in producers[o]:
            if u in seen_u or (runnable is not None and not runnable[u]):
                continue
            seen_u.add(u)
            units.append(u)
            for i in queued[u]:
                if i not in seen_o and i not in kitchen:
                    seen_o.add(i)
                    objects.append(i)
    return Subgraph(units, objects)
