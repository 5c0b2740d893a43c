"""Small hand-written FOONs where each algorithm's choice is known.

Every expected figure below is worked out by hand in the comment next to it.
"""

from __future__ import annotations

import json

import pytest

from foon_tui.index import UniversalIndex
from foon_tui.search import ALGORITHMS, Kitchen, PreparedFoon, search
from tests.helpers.fixtures import foon_text
from tests.helpers.search import checked, motions, obj, run, units_of

# --- each algorithm's choice, and ties ------------------------------------------------
SALAD = """\
//
O\ttomato
S\twhole
O\tknife
O\tcutting board
M\tchop
O\tsalad
S\tmixed
//
O\ttomato
S\tsliced
O\tbowl
S\tcontains\t{oil,salt}
O\tspoon
M\tpour
O\tsalad
S\tmixed
//
O\ttomato
S\twhole
O\tcucumber
S\twhole
M\tmix
O\tsalad
S\tmixed
//
O\ttomato
S\twhole
O\tlettuce
S\twhole
M\ttoss
O\tsalad
S\tmixed
//
"""
SALAD_KITCHEN = [obj("tomato", "whole"), obj("tomato", "sliced"), obj("knife"),
                 obj("cutting board"), obj("bowl", ingredients=["oil", "salt"]), obj("spoon"),
                 obj("cucumber", "whole"), obj("lettuce", "whole")]
SALAD_RATES = {"chop": 0.2, "pour": 0.9, "mix": 0.9, "toss": 0.5}


@pytest.mark.parametrize("algorithm, motion, rate", [
    ("bfs", "chop", 0.2),           # the first producer
    ("ids", "chop", 0.2),           # depth 1 is enough, and chop is tried first
    ("gbfs-success", "pour", 0.9),  # pour and mix tie at 0.9: the first, pour, wins
    # input counts: chop 3 (tomato, knife, board); pour 1 + 2 (the bowl holds oil and
    # salt) + 1 = 4; mix 2; toss 2: mix and toss tie, the first, mix, wins
    ("gbfs-inputs", "mix", 0.9),
])
def test_each_algorithm_picks_its_candidate(algorithm, motion, rate):
    goal = obj("salad", "mixed")
    r = checked(run(SALAD, goal, SALAD_KITCHEN, algorithm, rates=SALAD_RATES), SALAD,
                SALAD_KITCHEN, rates=SALAD_RATES)
    assert r.found and motions(r) == [motion]
    assert (r.unit_count, r.depth, r.average_success_rate) == (1, 1, rate)
    assert r.expanded == 1  # only the salad is looked up; every input is in the kitchen


def test_unknown_rates_rank_below_known_ones_and_are_not_averaged():
    # chop has no rate, toss has 0.0: gbfs-success takes toss, never the unknown.
    rates = {"toss": 0.0}
    r = run(SALAD, obj("salad", "mixed"), SALAD_KITCHEN, "gbfs-success", rates=rates)
    assert motions(r) == ["toss"] and r.average_success_rate == 0.0
    b = run(SALAD, obj("salad", "mixed"), SALAD_KITCHEN, "bfs", rates=rates)
    assert b.units[0].success_rate is None and b.average_success_rate is None
    assert b.unknown_motions == ["chop"]


# --- IDS finds a shallower tree than BFS --------------------------------------------------
SOUP = foon_text("soup.txt")
SOUP_KITCHEN = [obj("broth", "cold", container="pot"), obj("stove", "off"),
                obj("stock", "ready"), obj("pot", "empty")]
SOUP_GOAL = obj("soup", "cooked", container="pot")


def test_bfs_takes_the_first_producer_and_goes_deep():
    # soup <- boil (first) <- broth hot <- heat <- stove on <- turn on <- stove off (kitchen).
    # Expanded: soup, broth hot, stove on = 3; depth 3; run order: turn on, heat, boil.
    r = checked(run(SOUP, SOUP_GOAL, SOUP_KITCHEN, "bfs"), SOUP, SOUP_KITCHEN)
    assert motions(r) == ["turn on", "heat", "boil"]
    assert (r.unit_count, r.depth, r.expanded) == (3, 3, 3)


def test_ids_finds_the_shallower_tree():
    # Limit 1: boil needs broth hot, which needs at least 2 units, so it cannot fit;
    # simmer needs only kitchen items: one unit, depth 1, one object expanded.
    r = checked(run(SOUP, SOUP_GOAL, SOUP_KITCHEN, "ids"), SOUP, SOUP_KITCHEN)
    assert motions(r) == ["simmer"]
    assert (r.unit_count, r.depth, r.expanded) == (1, 1, 1)


# --- cycles ---------------------------------------------------------------------------
CYCLE = """\
//
O\tdough
S\tmixed
S\tin\t[bowl]
O\tspoon
M\tstir
O\tdough
S\tmixed
S\tin\t[bowl]
//
O\tflour
S\tin\t[bowl]
O\tspoon
M\tmix
O\tdough
S\tmixed
S\tin\t[bowl]
//
"""
CYCLE_KITCHEN = [obj("flour", container="bowl"), obj("spoon")]
DOUGH = obj("dough", "mixed", container="bowl")


def test_bfs_takes_a_unit_that_consumes_its_own_output_and_marks_it():
    # stir comes first and needs the dough itself, already visited: skipped, so BFS
    # "finds" a one-step tree that cannot run; the step is marked with the dough.
    r = run(CYCLE, DOUGH, CYCLE_KITCHEN, "bfs")
    assert r.found and motions(r) == ["stir"]
    assert r.blocked_steps == [1]
    assert [o.label for o in r.units[0].source.unmet] == ["dough"]
    assert r.depth == 1  # the chain is cut where the cycle closes


def test_ids_never_follows_the_cycle():
    # stir needs the dough, which is on the path: refused; mix needs kitchen items.
    r = checked(run(CYCLE, DOUGH, CYCLE_KITCHEN, "ids"), CYCLE, CYCLE_KITCHEN)
    assert motions(r) == ["mix"] and r.blocked_steps == [] and r.depth == 1


TWO_CYCLE = """\
//
O\tcream
S\twhipped
O\twhisk
M\twhisk
O\tbutter
S\tsoft
//
O\tbutter
S\tsoft
O\twhisk
M\tbeat
O\tcream
S\twhipped
//
"""


def test_a_pure_cycle_does_not_loop():
    kitchen = [obj("whisk")]
    goal = obj("cream", "whipped")
    # IDS: cream needs butter needs cream: no tree at any depth, and no depth was cut off,
    # so it stops at once. Both objects are reported: they can only be made from each other.
    r = run(TWO_CYCLE, goal, kitchen, "ids")
    assert not r.found and [m.label for m in r.missing] == ["cream", "butter"]
    # BFS skips the visited cream: a two-step tree that cannot run (step 1 marked).
    b = run(TWO_CYCLE, goal, kitchen, "bfs")
    assert b.found and motions(b) == ["whisk", "beat"] and b.blocked_steps == [1]


PATH_CHECK = """\
//
O\tjam
S\tcooked
O\tbread
S\ttoasted
M\tspread
O\ttoast
S\tready
//
O\tsyrup
S\tthick
M\tboil
O\tjam
S\tcooked
//
O\tjam
S\tcooked
M\tmelt
O\tsyrup
S\tthick
//
O\tfruit
S\tripe
M\tcook
O\tjam
S\tcooked
//
O\tbread
S\tcut
M\ttoast
O\tbread
S\ttoasted
//
O\tbread
S\tsliced
M\tcut
O\tbread
S\tcut
//
O\tbread
S\twhole
M\tslice
O\tbread
S\tsliced
//
"""


def test_ids_refuses_a_candidate_whose_inputs_need_an_ancestor():
    # Shallowest depths: jam 1 (cook), syrup 2 (melt jam), bread toasted 3 (slice, cut,
    # toast), toast 4. At limit 4 the jam has 3 units of depth left: its first producer,
    # boil, fits by depth (syrup 2 <= 2) but syrup's only producer needs the jam, which is
    # on the path: refused, so the jam is cooked from fruit. 5 units, depth 4.
    kitchen = [obj("fruit", "ripe"), obj("bread", "whole")]
    r = checked(run(PATH_CHECK, obj("toast", "ready"), kitchen, "ids"), PATH_CHECK, kitchen)
    assert sorted(motions(r)) == ["cook", "cut", "slice", "spread", "toast"]
    assert r.depth == 4 and r.blocked_steps == []


# --- the utensil exception ------------------------------------------------------------
SALTED = foon_text("salted.txt")
SALTED_KITCHEN = [obj("salt", container="bowl"), obj("pot", "empty")]


def test_a_utensil_holding_one_ingredient_comes_with_it():
    # The bowl holds exactly salt, and salt in [bowl] is another input: only salt is
    # queued, so the tree is the pour alone (expanded: the pot of salt).
    goal = obj("pot", ingredients=["salt"])
    r = checked(run(SALTED, goal, SALTED_KITCHEN, "bfs", utensils=["bowl"]), SALTED,
                SALTED_KITCHEN, utensils=["bowl"])
    assert r.found and motions(r) == ["pour"] and r.expanded == 1


def test_without_the_utensil_list_the_bowl_is_missing():
    goal = obj("pot", ingredients=["salt"])
    r = run(SALTED, goal, SALTED_KITCHEN, "bfs")
    assert not r.found
    assert [(m.label, m.ingredients) for m in r.missing] == [("bowl", ["salt"])]
    assert r.expanded == 2  # the pot of salt, then the bowl of salt (no producer)


def test_the_exception_needs_exactly_one_ingredient():
    # The bowl holds salt and pepper: not the exception, and no unit makes that bowl.
    goal = obj("pot", ingredients=["salt", "pepper"])
    r = run(SALTED, goal, SALTED_KITCHEN, "bfs", utensils=["bowl"])
    assert not r.found and [m.ingredients for m in r.missing] == [["salt", "pepper"]]


def test_inputs_count_ingredients_one_by_one():
    # gbfs-inputs: pour counts bowl{salt} 1 + salt 1 + pot 1 = 3.
    p = PreparedFoon(units_of(SALTED))
    assert p.weight == [3, 3]  # shake: bowl{salt,pepper} 2 + pot 1 = 3


# --- not found, identity, producers ---------------------------------------------------
MISSING = """\
//
O\tgarlic
S\tminced
O\tonion
S\tfried
M\tmix
O\tsauce
S\tmixed
//
O\tonion
S\tpeeled
O\tpan
S\thot
M\tfry
O\tonion
S\tfried
//
O\tonion
S\twhole
O\tknife
M\tpeel
O\tonion
S\tpeeled
O\tknife
//
"""


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_unreachable_items_are_listed(algorithm):
    # Kitchen: onion whole and a hot pan, but no knife and no minced garlic.
    # BFS order: sauce -> garlic minced (no producer: missing), onion fried -> fry ->
    # onion peeled -> peel -> onion whole (kitchen), knife (missing: 'knife' without
    # states is not counted as made by peel).
    kitchen = [obj("onion", "whole"), obj("pan", "hot")]
    r = run(MISSING, obj("sauce", "mixed"), kitchen, algorithm)
    assert not r.found
    assert [m.label for m in r.missing] == ["garlic", "knife"]


def test_a_kitchen_item_must_match_all_four_fields():
    # An onion whole *in a bowl* is not an onion whole.
    kitchen = [obj("onion", "whole", container="bowl"), obj("knife")]
    r = run(MISSING, obj("onion", "peeled"), kitchen, "bfs")
    assert not r.found and [(m.label, m.states, m.container) for m in r.missing] == [
        ("onion", ["whole"], None)]


def test_a_goal_in_the_kitchen_needs_nothing():
    r = run(MISSING, obj("onion", "whole"), [obj("onion", "whole")], "ids")
    assert r.found and r.units == [] and (r.unit_count, r.depth, r.expanded) == (0, 0, 0)


def test_a_goal_in_no_unit_is_not_found():
    r = run(MISSING, obj("cake", "baked"), [], "bfs")
    assert not r.found and [m.label for m in r.missing] == ["cake"]


# --- run order ------------------------------------------------------------------------
DIAMOND = """\
//
O\tB
S\tready
O\tA
S\tready
M\tjoin
O\tG
S\tdone
//
O\tK
S\tx
M\tmake b
O\tB
S\tready
//
O\tB
S\tready
M\tmake a
O\tA
S\tready
//
"""


def test_steps_are_reordered_when_the_reverse_choice_order_cannot_run():
    # BFS chooses join, make b (B is queued before A), make a. Reversed: make a, make b,
    # join; but make a needs B. Runnable first, leaves first: make b, make a, join.
    # Depth: join <- make a <- make b = 3.
    kitchen = [obj("K", "x")]
    r = checked(run(DIAMOND, obj("G", "done"), kitchen, "bfs"), DIAMOND, kitchen)
    assert motions(r) == ["make b", "make a", "join"]
    assert r.depth == 3 and r.blocked_steps == []


# --- the search follows the universal index -------------------------------------------
def test_a_unit_added_to_the_index_is_seen_at_once():
    units = units_of(SOUP)
    index = UniversalIndex(units[:3])  # without simmer
    prepared = PreparedFoon(index)
    kitchen = Kitchen([obj("stock", "ready"), obj("pot", "empty")])
    assert not search(prepared, SOUP_GOAL, kitchen, (), {}, "ids").found
    index.add(units[3])
    r = search(prepared, SOUP_GOAL, kitchen, (), {}, "ids")
    assert r.found and motions(r) == ["simmer"]
    index.remove(units[3])
    assert not search(prepared, SOUP_GOAL, kitchen, (), {}, "ids").found
    # The index itself can be given: a PreparedFoon is kept for it.
    index.add(units[3])
    assert search(index, SOUP_GOAL, kitchen, (), {}, "ids").found


def test_the_index_version_counter_tells_the_search_what_changed():
    units = units_of(SOUP)
    index = UniversalIndex(units[:3])
    prepared = PreparedFoon(index)
    assert prepared.sync() is False and len(prepared) == 3
    before = index.version
    index.add(units[3])
    assert index.version == before + 1
    assert prepared.sync() is True and len(prepared) == 4
    assert prepared.sync() is False  # nothing changed: the counter says so, no scan


def test_a_prepared_form_read_back_counts_a_new_object_once_by_its_label():
    """Read back (the parse cache's form), it makes its label table on first use; a unit
    added before that must not put its new object in twice."""
    units = units_of(SOUP)
    index = UniversalIndex(units[:3])
    data = json.loads(json.dumps(PreparedFoon(index).to_data()))  # as the cache keeps it
    read = PreparedFoon.from_data(data, list(index), lambda u: None)
    read.keep_for(index)
    prepared = PreparedFoon(index)
    assert prepared._by_label is None  # not made yet
    index.add(units[3])
    assert prepared.sync() is True
    assert prepared.by_label == PreparedFoon(UniversalIndex(units)).by_label
    assert all(len(set(ns)) == len(ns) for ns in prepared.by_label.values())


@pytest.mark.parametrize("read_first", [False, True])
def test_the_label_table_is_made_on_first_use_and_then_kept_up_to_date(read_first):
    units = units_of(SOUP)
    index = UniversalIndex(units[:2])
    prepared = PreparedFoon(index)
    assert prepared._by_label is None  # a search for a goal given in full needs none
    if read_first:
        assert prepared.by_label  # made now, then kept up to date by the next sync
    for unit in units[2:]:
        index.add(unit)
        assert prepared.sync() is True
    whole = PreparedFoon(UniversalIndex(units))
    assert prepared.by_label == whole.by_label
    assert sorted(n for ns in whole.by_label.values() for n in ns) == list(range(len(whole.views)))


def test_views_are_made_from_the_identities_and_the_first_node_seen():
    from foon_tui.search import view_of

    units = units_of(SOUP)
    prepared = PreparedFoon(UniversalIndex(units))
    views = prepared.views
    first: dict = {}  # identity -> the view of the first node with it, inputs then outputs
    for u in units:
        for o in (*u.inputs, *u.outputs):
            first.setdefault(view_of(o).identity, view_of(o))
    assert len(views) == len(prepared.identities) == len(first)
    assert list(views) == list(first.values()) == views[:] and views == list(first.values())
    assert [v.identity for v in views] == prepared.identities
    assert views[-1] == list(first.values())[-1]
    assert views == PreparedFoon(UniversalIndex(units)).views and views != views[:-1]


def test_a_result_keeps_its_steps_after_the_foon_is_rebuilt():
    units = units_of(SOUP)
    index = UniversalIndex(units)
    prepared = PreparedFoon(index)
    kitchen = Kitchen(SOUP_KITCHEN)
    before = search(prepared, SOUP_GOAL, kitchen, (), {}, "bfs")  # steps not built yet
    index.remove(units[0])  # numbers change on the next search
    after = search(prepared, SOUP_GOAL, kitchen, (), {}, "bfs")
    assert motions(after) == ["simmer"]
    assert motions(before) == ["turn on", "heat", "boil"]
    assert [u.motion.label for u in before.functional_units] == ["turn on", "heat", "boil"]


def test_prepare_kitchen_builds_the_caches_and_changes_no_result():
    from foon_tui.search import prepare_kitchen

    prepared = PreparedFoon(units_of(SOUP))
    kitchen = Kitchen(SOUP_KITCHEN)
    prepare_kitchen(prepared, kitchen, ["pot"])
    assert prepared._by_kitchen[kitchen].keys() == {
        "objects", ("bounds", frozenset({"pot"})), ("closure", frozenset({"pot"}))}
    r = search(prepared, SOUP_GOAL, kitchen, ["pot"], {}, "ids")
    assert motions(r) == ["simmer"]
