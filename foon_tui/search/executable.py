"""Whether a set of units is an executable task tree, and the tree inside a set that is.

A set of units is *executable* for a goal when the units can be put in an order in which
each queued input (the utensil rule applied) is in the kitchen or made by an earlier
unit, and the goal is in the kitchen or made. "Made" means what the search counts as
producing (``PreparedFoon.unit_makes``: outputs with states, ingredients or a container).

:func:`run_order` is the forward closure over the set; the other functions build on it.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Collection, Iterable, Sequence

Queued = Sequence[tuple[int, ...]]


def run_order(units: Iterable[int], kitchen: Collection[int], queued: Queued,
              makes: Queued) -> tuple[list[int], set[int]]:
    """The units that can run, in an order they can run in, and the objects they make.

    Units run first come, first served (in the order given) once their inputs are there.
    """
    need: dict[int, int] = {}
    waiting: dict[int, list[int]] = {}
    ready: deque[int] = deque()
    for u in dict.fromkeys(units):
        missing = {o for o in queued[u] if o not in kitchen}
        if missing:
            need[u] = len(missing)
            for o in missing:
                waiting.setdefault(o, []).append(u)
        else:
            ready.append(u)
    made: set[int] = set()
    order: list[int] = []
    while ready:
        u = ready.popleft()
        order.append(u)
        for o in makes[u]:
            if o in made or o in kitchen:
                continue
            made.add(o)
            for w in waiting.pop(o, ()):
                need[w] -= 1
                if not need[w]:
                    ready.append(w)
    return order, made


def is_executable(units: Iterable[int], goal: int, kitchen: Collection[int], queued: Queued,
                  makes: Queued) -> bool:
    """Whether all of ``units`` can run, in some order, and the goal is there after."""
    units = list(dict.fromkeys(units))
    order, made = run_order(units, kitchen, queued, makes)
    return len(order) == len(units) and (goal in kitchen or goal in made)


def tree_within(units: Iterable[int], goal: int, kitchen: Collection[int], queued: Queued,
                makes: Queued) -> list[int] | None:
    """An executable tree made of some of ``units``, in run order, or None if there is none.

    Each object the goal needs is made by the first unit (in run order) that makes it, so
    the tree has no unit that nothing needs and no cycle.
    """
    if goal in kitchen:
        return []
    order, made = run_order(units, kitchen, queued, makes)
    if goal not in made:
        return None
    first: dict[int, int] = {}
    for u in order:
        for o in makes[u]:
            first.setdefault(o, u)
    keep = set(tree_from(goal, first.__getitem__, kitchen, queued))
    return [u for u in order if u in keep]


def tree_from(goal: int, maker: Callable[[int], int], kitchen: Collection[int],
              queued: Queued) -> list[int]:
    """The units reached from the goal when each object needed is made by ``maker(o)``,
    each unit once, parents before children."""
    units: dict[int, None] = {}
    stack = [goal]
    seen = {goal}
    while stack:
        u = maker(stack.pop())
        if u in units:
            continue
        units[u] = None
        for i in queued[u]:
            if i not in kitchen and i not in seen:
                seen.add(i)
                stack.append(i)
    return list(units)
