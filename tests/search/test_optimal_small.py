"""Small hand-written cases: gbfs-inputs' two counts, a greedy tree that cannot run, and
optimal retrieval that runs out of time (best tree, bound and gap)."""

from __future__ import annotations

import math

from foon_tui.search import Kitchen, PreparedFoon, search
from foon_tui.search.identity import item_identity
from foon_tui.search.optimal import optimal_trees
from foon_tui.search.solver import HighsProgram, Outcome
from tests.helpers.search import checked, obj, run, units_of

# Two ways to the dressing: 'whisk' takes one bowl holding three ingredients (1 input
# object, 3 counted one by one), 'shake' takes two plain inputs (2 and 2).
DRESSING = """\
//
O\tbowl
S\tcontains\t{oil,vinegar,salt}
M\twhisk
O\tdressing
S\tmixed
//
O\toil
S\tcold
O\tvinegar
S\tcold
M\tshake
O\tdressing
S\tmixed
//
"""
DRESSING_KITCHEN = [obj("bowl", ingredients=["oil", "vinegar", "salt"]), obj("oil", "cold"),
                    obj("vinegar", "cold")]


def test_inputs_count_ingredients_or_nodes():
    goal = obj("dressing", "mixed")
    prepared = PreparedFoon(units_of(DRESSING))
    by_ingredients = search(prepared, goal, Kitchen(DRESSING_KITCHEN), (), {}, "gbfs-inputs")
    by_nodes = search(prepared, goal, Kitchen(DRESSING_KITCHEN), (), {}, "gbfs-inputs",
                      inputs_count="nodes")
    assert [s.motion for s in by_ingredients.units] == ["shake"]  # 2 < 3 ingredients
    assert [s.motion for s in by_nodes.units] == ["whisk"]  # 1 < 2 input objects


# 'toast' needs the buttered bread, which only 'butter' makes, from the toast: the first
# producer of the goal leads into that cycle. 'grill' makes the toast from the bread.
CYCLE = """\
//
O\tbread
S\tbuttered
M\ttoast
O\ttoast
S\tcrisp
//
O\ttoast
S\tcrisp
M\tbutter
O\tbread
S\tbuttered
//
O\tbread
S\tsliced
M\tgrill
O\ttoast
S\tcrisp
//
"""


def test_found_is_not_executable_when_the_tree_has_a_cycle():
    goal = obj("toast", "crisp")
    kitchen = [obj("bread", "sliced")]
    bfs = run(CYCLE, goal, kitchen, "bfs")
    assert bfs.found and not bfs.executable and bfs.blocked_steps  # toast <- butter <- toast
    best = checked(run(CYCLE, goal, kitchen, "optimal"), CYCLE, kitchen)
    assert best.executable and best.optimal and [s.motion for s in best.units] == ["grill"]
    ids = run(CYCLE, goal, kitchen, "ids")
    assert ids.found and ids.executable


CHAIN = """\
//
O\ta
S\tx
M\tstep
O\tb
S\tx
//
O\tb
S\tx
M\tstep
O\tc
S\tx
//
"""


def test_no_time_left_gives_the_instant_tree_unproved():
    r = search(PreparedFoon(units_of(CHAIN)), obj("c", "x"), Kitchen([obj("a", "x")]), (), {},
               "optimal", time_limit=1e-9)
    assert r.found and r.executable and r.unit_count == 2
    assert r.optimal is False and r.lower_bound is None and r.gap is None
    assert r.first_seconds is not None


class StopsAtOnce(HighsProgram):
    """HiGHS that stops as a time limit would: with the warm start and a weak bound."""

    def hint(self, values):
        self.hinted = list(values)
        super().hint(values)

    def solve(self, seconds: float) -> Outcome:
        return Outcome("feasible", self.hinted, float(sum(self.hinted)), 1.0)


def test_a_solver_stopped_early_gives_the_best_tree_its_bound_and_gap():
    prepared = PreparedFoon(units_of(CHAIN))
    kitchen = Kitchen([obj("a", "x")])
    g = prepared.lookup(item_identity(obj("c", "x")))
    ans = optimal_trees(prepared, g, kitchen, frozenset(), {}, "units", 5.0, solver=StopsAtOnce)
    (tree,) = ans.trees
    assert len(tree.units) == 2 and not tree.optimal and not ans.proved
    assert tree.lower_bound == 1 and tree.value == 2
    assert math.isclose((tree.value - tree.lower_bound) / tree.value, 0.5)
