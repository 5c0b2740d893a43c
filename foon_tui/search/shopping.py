"""The shopping list: the fewest objects to add to the kitchen so that a goal can be made.

The 0-1 program of :mod:`.optimal` on the goal's whole backward subgraph (every unit,
since added objects let more units run), with one more variable ``k_o`` per object there
that could be bought: ``k_o = 1`` puts ``o`` in the kitchen. Any object the goal's tree
could use can be bought, raw or prepared (a bowl already holding pudding), except the
finished dish: no object with the goal's label and all of the goal's states, in any
container (a raw egg may be bought for a boiled egg; fried rice in the pan may not be
bought for fried rice in a bowl). It minimises the number of
added objects, then the number of units, exactly (the same cycle cuts, with the added
objects of a cycle counting as a way into it).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from .closure import backward
from .identity import Identity
from .optimal import DEFAULT_TIME_LIMIT, TreeProgram, solve_loop
from .prepared import Kitchen, PreparedFoon


@dataclass(slots=True)
class Shopping:
    items: list[int]  # objects to add
    units: list[int] | None  # the tree they allow, in run order; None: no list found
    optimal: bool
    value: float  # items + units / scale
    lower_bound: float
    scale: int  # one more than the units of the subgraph
    subgraph_objects: int


def finished_dish(ident: Identity, goal: Identity) -> bool:
    """Whether buying ``ident`` would be buying the goal: its label and all its states."""
    return ident.label == goal.label and goal.states <= ident.states


def shopping_list(p: PreparedFoon, goal: int, kitchen: Kitchen, utensils: frozenset[str],
                  time_limit: float = DEFAULT_TIME_LIMIT, solver=None) -> Shopping:
    deadline = time.perf_counter() + time_limit
    k = p.kitchen_objects(kitchen)
    if goal in k:
        return Shopping([], [], True, 0.0, 0.0, 1, 0)
    queued = p.queued(utensils)
    sub = backward(p, goal, k, queued, None)
    items = [o for o in sub.objects if not finished_dish(p.identities[o],
                                                         p.identities[goal])]
    scale = len(sub.units) + 1
    prog = TreeProgram(p, goal, k, queued, sub, lambda u: 1.0, items, float(scale),
                       solver=solver, abs_gap=0.999)

    def value_of(units: list[int], bought: list[int]) -> float:
        return scale * len(bought) + len(units)

    found, finished, _, _ = solve_loop(prog, deadline, None, value_of, True)
    if not found:
        return Shopping([], None, finished, float("inf"), float("inf"), scale, len(sub.objects))
    units, bought, value, proved, bound = found[0]
    return Shopping(bought, units, proved, value / scale, bound / scale, scale,
                    len(sub.objects))
