"""``optimal``: the best executable task tree, proved, by a 0-1 program and a solver.

The fewest units is NP-hard (set cover reduces to it), so a solver does the work:

1. the forward closure from the kitchen (:mod:`.closure`) tells an infeasible goal at once;
2. the goal's backward subgraph, restricted to units that can run (:mod:`.closure`);
   the instant tree (:mod:`.heuristic`) on it is the first answer and the warm start;
3. the 0-1 program on that subgraph (for units and lex, only the units that fit in a tree
   no larger than the instant one: :func:`.closure.within_size`):
   a variable ``x_u`` per unit (in the tree) and ``y_o`` per object (needed), with
   ``y_goal = 1``, ``x_u <= y_i`` for each queued input ``i`` of ``u`` that the kitchen
   lacks, and ``y_o <= sum of x_u over the units making o``;
4. cycles are ruled out by cuts: when the solver's units cannot all run (some needed
   objects S are made only inside S), the cut ``y_o <= sum of x_u over the units making
   something in S from nothing in S`` (for each o in S) is added and the program solved
   again. The cuts hold for every executable tree, so every bound is a true lower bound;
   the loop ends with an executable tree whose cost meets the bound (proved optimal) or at
   the time limit with the best tree found and its gap.

Objectives: ``units`` (fewest units), ``success`` (highest product of motion success
rates: the sum of -ln(rate) is minimised) and ``lex`` (fewest units, then the highest
product; its value is the unit count plus that sum divided by one more than the sum over
the whole subgraph, so the fraction only breaks ties). A motion with no known rate counts
as the lowest rate in the table (as gbfs-success ranks it below every known one); with an
empty table every rate counts as 1.

``alternatives``: after each proved tree a no-good cut (not all of this tree's units)
asks for the next best distinct tree. The shopping list (:mod:`.shopping`) adds one
variable per object the kitchen could be given.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from .algorithms import strong_components
from .closure import Subgraph, backward, closure, within_size
from .executable import run_order, tree_within
from .heuristic import cheapest, shallowest, tree_of
from .names import OBJECTIVES
from .prepared import Kitchen, PreparedFoon

DEFAULT_TIME_LIMIT = 10.0  # seconds, for the CLI
INTERACTIVE_TIME_LIMIT = 0.2  # the TUI's search pane
TOLERANCE = 1e-9


@dataclass(slots=True)
class Tree:
    units: list[int]  # in run order
    value: float  # the objective's value
    optimal: bool  # proved best (the k-th best, for an alternative)
    lower_bound: float


@dataclass(slots=True)
class Answer:
    trees: list[Tree]  # best first; empty when there is none
    reachable: bool  # the forward closure reaches the goal
    proved: bool  # the list is complete or each tree proved (no tree: proved infeasible)
    lower_bound: float  # on the best tree's value
    first_seconds: float | None  # when the instant tree was ready
    subgraph_units: int
    subgraph_objects: int = 0
    cuts: int = 0
    solves: int = 0
    items: list[int] = field(default_factory=list)  # shopping list: objects to add


def unknown_rate(table: Mapping[str, float]) -> float:
    """The rate a motion without one counts as: the lowest in the table (1 if empty)."""
    return min(table.values(), default=1.0)


def motion_costs(p: PreparedFoon, table: Mapping[str, float]) -> list[float]:
    """-ln(success rate) per unit, with :func:`unknown_rate` for unknown motions."""
    key = ("motion-costs", tuple(sorted(table.items())))

    def build() -> list[float]:
        fallback = unknown_rate(table)
        memo: dict[str, float] = {}
        out = []
        for m in p.motion:
            c = memo.get(m)
            if c is None:
                r = min(max(table.get(m, fallback), 1e-12), 1.0)
                c = memo[m] = -math.log(r)
            out.append(c)
        return out

    return p.cache(key, build)


def unit_weights(p: PreparedFoon, objective: str, table: Mapping[str, float]) -> Sequence[float]:
    """Per unit, its weight in the instant tree's pass (any order-preserving stand-in)."""
    if objective == "units":
        return _Ones(len(p.units))
    costs = motion_costs(p, table)
    if objective == "success":
        return costs
    return p.cache(("lex-weights", id(costs)), lambda: [1.0 + c * 1e-6 for c in costs])


class _Ones(Sequence[float]):
    def __init__(self, n: int) -> None:
        self.n = n

    def __getitem__(self, i):  # type: ignore[override]
        return 1.0

    def __len__(self) -> int:
        return self.n


class TreeProgram:
    """The 0-1 program of a goal's backward subgraph (see the module docstring).

    ``items``: objects the kitchen could be given, each with ``item_cost`` (a variable
    ``k_o``, and ``y_o <= k_o + producers``).
    """

    def __init__(self, p: PreparedFoon, goal: int, kitchen: frozenset[int], queued,
                 sub: Subgraph, cost: Callable[[int], float], items: Sequence[int] = (),
                 item_cost: float = 0.0, solver=None, abs_gap: float = 1e-9) -> None:
        self.goal, self.kitchen, self.queued, self.makes = goal, kitchen, queued, p.unit_makes
        self.sub = sub
        self.units = sub.units
        nu, no = len(sub.units), len(sub.objects)
        self.ucol = {u: c for c, u in enumerate(sub.units)}
        self.ocol = {o: nu + j for j, o in enumerate(sub.objects)}
        self.kcol = {o: nu + no + j for j, o in enumerate(items)}
        self.items = list(items)
        self.ucost = [cost(u) for u in sub.units]
        n = nu + no + len(self.items)
        costs = self.ucost + [0.0] * no + [item_cost] * len(self.items)
        lower = [0.0] * n
        lower[self.ocol[goal]] = 1.0
        ninf = float("-inf")
        rows = []
        ocol, ucol, kcol = self.ocol, self.ucol, self.kcol
        self.prod: dict[int, list[int]] = {o: [] for o in sub.objects}
        for u in sub.units:
            cu = ucol[u]
            for i in dict.fromkeys(queued[u]):
                if i not in kitchen:
                    rows.append(((cu, ocol[i]), (1.0, -1.0), ninf, 0.0))
            for o in self.makes[u]:
                lst = self.prod.get(o)
                if lst is not None:
                    lst.append(u)
        for o in sub.objects:
            cols = [ocol[o], *(ucol[u] for u in self.prod[o])]
            if o in kcol:
                cols.append(kcol[o])
            rows.append((cols, (1.0,) + (-1.0,) * (len(cols) - 1), ninf, 0.0))
        if solver is None:
            from .solver import HighsProgram as solver
        self.program = solver(costs, lower, rows, abs_gap)
        self.program.add_rows(self.initial_cuts())
        self.n = n

    def assignment(self, units: Sequence[int], items: Sequence[int] = ()) -> list[bool]:
        values = [False] * self.n
        for u in units:
            values[self.ucol[u]] = True
            for i in self.queued[u]:
                if i not in self.kitchen and i not in items:
                    values[self.ocol[i]] = True
        values[self.ocol[self.goal]] = True
        for o in items:
            values[self.kcol[o]] = True
        return values

    def decode(self, values: Sequence[bool]) -> tuple[list[int], list[int]]:
        units = [u for c, u in enumerate(self.units) if values[c]]
        items = [o for o in self.items if values[self.kcol[o]]]
        return units, items

    def tree(self, values: Sequence[bool]) -> tuple[list[int] | None, list[int]]:
        units, items = self.decode(values)
        kitchen = self.kitchen | frozenset(items) if items else self.kitchen
        return tree_within(units, self.goal, kitchen, self.queued, self.makes), items

    def cuts(self, values: Sequence[bool]) -> list:
        """Rows ruling out the cycles in an assignment whose units cannot all run.

        The needed objects that the chosen units cannot make point to the stuck inputs of
        the chosen units making them; each bottom component S of that graph is made only
        from inside S, so the cut for S is violated.
        """
        units, items = self.decode(values)
        kitchen = self.kitchen | frozenset(items) if items else self.kitchen
        _, made = run_order(units, kitchen, self.queued, self.makes)
        ocol, queued = self.ocol, self.queued
        stuck = {o for o in self.sub.objects
                 if values[ocol[o]] and o not in made and o not in kitchen}
        chosen = set(units)

        def succ(o: int) -> list[int]:
            return list(dict.fromkeys(i for u in self.prod[o] if u in chosen
                                      for i in queued[u] if i in stuck))

        return [row for comp, bottom in strong_components(sorted(stuck, key=ocol.__getitem__),
                                                           succ) if bottom
                for row in self.cycle_cut(comp)]

    def cycle_cut(self, comp: Sequence[int]) -> list:
        """``y_o <= x of the units making something in comp from nothing in it`` (and the
        items of comp), for each o in comp: holds for every executable tree."""
        s = set(comp)
        queued, ucol, ocol = self.queued, self.ucol, self.ocol
        entering = dict.fromkeys(u for o in comp for u in self.prod[o]
                                 if not any(i in s for i in queued[u]))
        tail = [ucol[u] for u in entering] + [self.kcol[o] for o in comp if o in self.kcol]
        coefs = (1.0,) + (-1.0,) * len(tail)
        return [((ocol[o], *tail), coefs, float("-inf"), 0.0) for o in comp]

    def initial_cuts(self) -> list:
        """Cycle cuts for the subgraph's own cycles: each strongly connected set of objects
        (an object points to the inputs of every unit making it)."""
        queued, kitchen = self.queued, self.kitchen

        def succ(o: int) -> list[int]:
            return list(dict.fromkeys(i for u in self.prod[o] for i in queued[u]
                                      if i not in kitchen))

        rows = []
        for comp, _ in strong_components((self.goal,), succ):
            if len(comp) > 1 or comp[0] in succ(comp[0]):
                rows += self.cycle_cut(comp)
        return rows

    def no_good(self, units: Sequence[int], items: Sequence[int] = ()) -> list:
        cols = [self.ucol[u] for u in units] + [self.kcol[o] for o in items]
        return [(cols, (1.0,) * len(cols), float("-inf"), len(cols) - 1.0)]

    def cost_of(self, units: Sequence[int]) -> float:
        ucol, ucost = self.ucol, self.ucost
        return sum(ucost[ucol[u]] for u in units)


Found = tuple[list[int], list[int], float, bool, float]  # units, items, value, proved, bound


def solve_loop(prog: TreeProgram, deadline: float, incumbent: tuple[list[int], list[int]] | None,
               value_of: Callable[[list[int], list[int]], float], integral: bool,
               answers: int = 1) -> tuple[list[Found], bool, int, int]:
    """Run the cut loop for up to ``answers`` trees, best first; returns them, whether the
    search finished (each tree proved, or no more trees), and the cuts and solves made."""
    out: list[Found] = []
    cuts = solves = 0
    best = incumbent
    best_value = value_of(*best) if best is not None else float("inf")
    bound = float("-inf")
    if best is not None:
        prog.program.hint(prog.assignment(*best))
    while time.perf_counter() < deadline:
        res = prog.program.solve(deadline - time.perf_counter())
        solves += 1
        if res.status == "unknown":
            break
        if res.status == "infeasible":  # no tree (beyond those already listed)
            if best is None:
                return out, True, cuts, solves
            bound = float("inf")
        else:
            bound = max(bound, math.ceil(res.bound - 1e-6) if integral else res.bound)
            tree, items = prog.tree(res.values)
            if tree is not None:
                v = value_of(tree, items)
                if v < best_value - TOLERANCE:
                    best, best_value = (tree, items), v
            elif res.status == "optimal":  # its units cannot all run: cut the cycle off
                rows = prog.cuts(res.values)
                cuts += len(rows)
                prog.program.add_rows(rows)
                continue
        if best is None or bound < best_value - max(TOLERANCE, 1e-9 * abs(best_value)):
            break  # time ran out before the best tree was proved
        out.append((best[0], best[1], best_value, True, best_value))
        if len(out) >= answers:
            return out, True, cuts, solves
        prog.program.add_rows(prog.no_good(*best))  # the next best distinct tree
        best, best_value, bound = None, float("inf"), float("-inf")
    if best is not None:
        out.append((best[0], best[1], best_value, False, bound))
    return out, False, cuts, solves


def optimal_trees(p: PreparedFoon, goal: int, kitchen: Kitchen, utensils: frozenset[str],
                  table: Mapping[str, float], objective: str = "units",
                  time_limit: float = DEFAULT_TIME_LIMIT, alternatives: int = 1,
                  solver=None) -> Answer:
    """The ``alternatives`` best executable trees for ``goal``; see the module docstring."""
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; choose from {', '.join(OBJECTIVES)}")
    started = time.perf_counter()
    deadline = started + time_limit
    k = p.kitchen_objects(kitchen)
    if goal in k:
        return Answer([Tree([], 0.0, True, 0.0)], True, True, 0.0, 0.0, 0, 0)
    cl = closure(p, kitchen, utensils)
    if not cl.reachable[goal]:
        return Answer([], False, True, float("inf"), None, 0, 0)
    queued = p.queued(utensils)
    makes = p.unit_makes
    bound, need = cl.bounds
    first = tree_within(shallowest(p.producers, goal, k, queued, bound, need) or (), goal, k,
                        queued, makes)
    first_seconds = time.perf_counter() - started
    sub = backward(p, goal, k, queued, cl.runnable)
    weigh = unit_weights(p, objective, table)
    via = cheapest(sub.units, k, queued, makes, weigh)
    better = tree_within(tree_of(goal, via, k, queued) or (), goal, k, queued, makes)
    if better is not None and (first is None or sum(map(weigh.__getitem__, better))
                               < sum(map(weigh.__getitem__, first))):
        first = better
    if objective != "success" and alternatives == 1 and first is not None:
        # Only units that fit in a tree no larger than the instant one (for units and
        # lex, whose first concern is the unit count; not for the k-th best trees).
        sub = backward(p, goal, k, queued,
                       within_size(p, sub, goal, k, queued, need, len(first)))
    if objective == "units":
        def cost(u: int) -> float:
            return 1.0
    else:
        costs = motion_costs(p, table)
        if objective == "success":
            cost = costs.__getitem__
        else:
            scale = 1.0 + sum(costs[u] for u in sub.units)

            def cost(u: int) -> float:
                return 1.0 + costs[u] / scale
    integral = objective == "units"
    prog = TreeProgram(p, goal, k, queued, sub, cost, solver=solver,
                       abs_gap=0.999 if integral else 1e-9)

    def value_of(units: list[int], items: list[int]) -> float:
        return prog.cost_of(units)

    found, finished, cuts, solves = solve_loop(
        prog, deadline, (first, []) if first is not None else None, value_of, integral,
        alternatives)
    trees = [Tree(units, value, proved, b) for units, _, value, proved, b in found]
    bound = trees[0].lower_bound if trees else float("inf")
    return Answer(trees, True, finished, bound, first_seconds, len(sub.units),
                  len(sub.objects), cuts, solves)
