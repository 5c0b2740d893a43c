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
    bounds: tuple[list[int], list[int]]  # depth_bounds: level per object, need per unit


def closure(p: PreparedFoon, kitchen: Kitchen, utensils: frozenset[str]) -> Closure:
    """The forward closure for this kitchen, kept until the FOON or the kitchen changes."""
    from .algorithms import depth_bounds

    k = p.kitchen_objects(kitchen)
    queued = p.queued(utensils)
    bounds = p.kitchen_cache(kitchen, ("bounds", utensils),
                             lambda: depth_bounds(p, k, queued))

    def build() -> Closure:
        bound, need = bounds
        return Closure([b != INF for b in bound], [n != INF for n in need], bounds)

    return p.kitchen_cache(kitchen, ("closure", utensils), build)


@dataclass(frozen=True, slots=True)
class Subgraph:
    units: list[int]  # in the order found (breadth first from the goal)
    objects: list[int]  # objects not in the kitchen that some unit here needs, or the goal


def backward(p: PreparedFoon, goal: int, kitchen: Collection[int],
             queued: Sequence[tuple[int, ...]], runnable: Sequence[bool] | None) -> Subgraph:
    """The units that can take part in a tree for ``goal`` (``runnable=None``: all);
    ``objects`` in breadth-first order from the goal. A unit identical to one already
    taken (same motion, inputs and outputs: a FOON built from a list may repeat one) is
    left out, so that alternatives differ in what they do."""
    producers, motion, unit_in, unit_out = p.producers, p.motion, p.unit_in, p.unit_out
    units: list[int] = []
    objects = [goal]
    seen_o = {goal}
    seen_u: set[int] = set()
    same: set[tuple] = set()
    at = 0
    while at < len(objects):
        o = objects[at]
        at += 1
        for u in producers[o]:
            if u in seen_u or (runnable is not None and not runnable[u]):
                continue
            seen_u.add(u)
            key = (motion[u], tuple(sorted(unit_in[u])), tuple(sorted(unit_out[u])))
            if key in same:
                continue
            same.add(key)
            units.append(u)
            for i in queued[u]:
                if i not in seen_o and i not in kitchen:
                    seen_o.add(i)
                    objects.append(i)
    return Subgraph(units, objects)


def within_size(p: PreparedFoon, sub: Subgraph, goal: int, kitchen: Collection[int],
                queued: Sequence[tuple[int, ...]], need: Sequence[int],
                limit: int) -> list[bool]:
    """Per unit, whether it can be in a tree of at most ``limit`` units (a unit mask).

    In a tree with no unit to spare, a unit ``u`` lies on a chain from the goal: the
    units above it make what it is needed for, and they differ from the units below it,
    which include a chain as deep as its deepest input's shallowest derivation
    (``need[u]``). So such a tree has at least ``above + 1 + need[u]`` units, where
    ``above`` is the fewest units on any chain from the goal to an output of ``u``.
    """
    above = {goal: 0}  # object -> fewest units on a chain from the goal down to it
    for o in sub.objects:  # breadth first: each object comes after the ones it is made for
        d = above[o]
        for u in p.producers[o]:
            for i in queued[u]:
                if i not in above and i not in kitchen:
                    above[i] = d + 1
    keep = [False] * len(p.units)
    makes = p.unit_makes
    for u in sub.units:
        up = min((above[o] for o in makes[u] if o in above), default=limit)
        keep[u] = up + 1 + need[u] <= limit
    return keep
