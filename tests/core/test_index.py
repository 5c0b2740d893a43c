"""The in-memory universal index: identity, dedup, O(1) add/remove, lookups."""

from __future__ import annotations

from foon_tui.index import UniversalIndex
from foon_tui.model import FunctionalUnit, Motion, ObjectNode, Provenance, State
from foon_tui.parse import parse_text, read_file


def obj(label, *states):
    return ObjectNode(label=label, states=tuple(states))


def unit(motion, ins, outs, file="a.txt", line=1):
    return FunctionalUnit(inputs=tuple(ins), motion=Motion(label=motion), outputs=tuple(outs),
                          provenance=(Provenance(file=file, line=line),))


def test_identity_ignores_order_ids_flags_times_and_provenance():
    a = parse_text("O1\tbowl\t1\nS2\tcontains\t{salt,pepper}\nS3\tclean\nO4\tspoon\t0\n"
                   "M5\tmix\t0:01\t0:02\nO1\tbowl\t1\nS6\tmixed\n").subgraph.units[0]
    b = parse_text("O\tspoon\nO\tbowl\nS\tclean\nS\tcontains\t{pepper,salt}\nM\tmix\n"
                   "O\tbowl\nS\tmixed\n").subgraph.units[0]
    assert a.key == b.key


def test_ingredients_are_a_multiset():
    one = obj("bowl", State(label="contains", ingredients=("sugar",)))
    two = obj("bowl", State(label="contains", ingredients=("sugar", "sugar")))
    assert one.key != two.key


def test_related_and_ingredients_differ():
    assert obj("x", State(label="in", related=("bowl",))).key != \
        obj("x", State(label="in", ingredients=("bowl",))).key


def test_add_deduplicates_and_keeps_every_copy():
    ix = UniversalIndex()
    u1 = unit("chop", [obj("onion", State(label="whole"))], [obj("onion", State(label="chopped"))])
    u2 = u1.model_copy(update={"provenance": (Provenance(file="b.txt", line=9),)})
    assert ix.add(u1).added
    r = ix.add(u2)
    assert not r.added and [str(p) for p in r.provenance] == ["a.txt:1", "b.txt:9"]
    assert len(ix) == 1


def test_remove_one_copy_then_the_unit_and_lookups_follow():
    ix = UniversalIndex()
    onion = obj("onion", State(label="chopped"))
    u1 = unit("chop", [obj("onion")], [onion])
    u2 = u1.model_copy(update={"provenance": (Provenance(file="b.txt", line=2),)})
    ix.add(u1)
    ix.add(u2)
    assert [u.key for u in ix.producers(onion)] == [u1.key]
    assert ix.motions["chop"] == 1 and ix.labels["onion"] == 2
    assert ix.remove(u1, Provenance(file="a.txt", line=1))
    assert len(ix) == 1 and ix.provenance(u1) == (Provenance(file="b.txt", line=2),)
    assert ix.remove_file("b.txt") == 1
    assert len(ix) == 0 and ix.producers(onion) == [] and "chop" not in ix.motions
    assert ix.labels["onion"] == 0


def test_an_index_of_distinct_units_keys_them_only_when_a_lookup_needs_it():
    onion = obj("onion", State(label="chopped"))
    u1 = unit("chop", [obj("onion")], [onion])
    u2 = unit("fry", [onion], [obj("onion", State(label="fried"))], file="b.txt", line=4)
    copies = [(*u1.provenance, Provenance(file="c.txt", line=7)), u2.provenance]
    ix = UniversalIndex.of_distinct([u1, u2], copies)
    built = UniversalIndex()
    for u, c in zip([u1, u2], copies):
        for p in c:
            built.add(u.model_copy(update={"provenance": (p,)}))
    assert len(ix) == 2 and list(ix) == [u1, u2]
    assert ix.provenance(u1) == copies[0] and ix.provenance(u2) == copies[1]
    assert u1._key is None and u2._key is None  # nothing was keyed so far
    assert [ix.provenance(u) for u in ix] == [built.provenance(u) for u in built]
    assert ix.producers(onion) == [u1] and ix.consumers(onion) == [u2]
    assert ix.units() == built.units()
    assert not ix.add(u1.model_copy(update={"provenance": (Provenance(file="d.txt"),)})).added
    assert ix.remove_file("c.txt") == 1 and ix.remove_file("b.txt") == 1
    assert list(ix) == [u1] and ix.provenance(u1) == (*u1.provenance, Provenance(file="d.txt"))


def test_lookups_built_lazily_stay_in_sync_with_later_adds():
    ix = UniversalIndex()
    bowl = obj("bowl", State(label="contains", ingredients=("salt",)))
    ix.add(unit("pour", [obj("bowl"), obj("salt")], [bowl]))
    assert ix.stats().objects == 3  # builds the lookups
    ix.add(unit("mix", [bowl], [obj("bowl", State(label="mixed"))]))
    assert [u.motion.label for u in ix.consumers(bowl)] == ["mix"]
    assert ix.stats().units == 2 and ix.stats().objects == 4


def test_shared_universal_loads_as_exactly_2376_units(universal_file):
    r = read_file(universal_file)
    ix = UniversalIndex(r.subgraph.units)
    assert len(r.subgraph.units) == 2376
    assert len(ix) == 2376  # no duplicates in FOON.txt
    assert sum(1 for u in ix if not u.outputs) == 1
    st = ix.stats()
    assert st.motions == 129 and st.units == 2376


def test_an_edited_copy_gets_its_own_identity():
    # keys are cached on the value; an edited copy must not inherit the old one
    from foon_tui.write import render_object

    o = obj("onion", State(label="whole"))
    assert o.key == ("onion", (("whole", "", ()),))
    render_object(o, "unindexed")
    edited = o.model_copy(update={"label": "leek"})
    assert edited.key[0] == "leek"
    assert render_object(edited, "unindexed") == ["O\tleek", "S\twhole"]
    u = unit("chop", [o], [o])
    assert u.key != u.model_copy(update={"motion": Motion(label="dice")}).key


def test_thousands_of_identical_units_keep_one_copy_each_in_order():
    # Issue 14 item 10: copies are an ordered set, so each duplicate costs O(1).
    n = 4000
    text = "".join("//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n"
                   for i in range(n)) + "//\n"
    units = parse_text(text, "same.txt").subgraph.units
    index = UniversalIndex(units)
    index.extend(units)  # the same copies again change nothing
    assert len(index) == 1
    prov = index.provenance(units[0])
    assert [p.line for p in prov] == [2 + 6 * i for i in range(n)]
    assert index.remove(units[0], prov[1]) and len(index.provenance(units[0])) == n - 1
    assert index.remove_file("same.txt") == 1 and len(index) == 0
    assert index.distinct() == (0, 0)


def test_distinct_counts_agree_with_the_lookups(universal_file):
    index = UniversalIndex(read_file(universal_file).subgraph.units)
    objects, motions = index.distinct()
    stats = index.stats()
    assert (objects, motions) == (stats.objects, stats.motions)
    assert index.distinct() == (objects, motions)  # now answered from the lookups


def _state_of(ix: UniversalIndex) -> tuple:
    return ([(u.key, ix.provenance(u)) for u in ix.units()],
            {f: set(keys) for f, keys in ix._files().items()})  # in no particular order


def test_bulk_loaded_units_change_as_units_added_one_by_one():
    """extend() keeps a unit of one copy as its own tuple; every later change sees a set."""
    onion, chopped = obj("onion", State(label="whole")), obj("onion", State(label="chopped"))
    egg = obj("egg")
    units = [unit("chop", [onion], [chopped], "a.txt", 1), unit("crack", [egg], [egg], "a.txt", 5),
             unit("boil", [egg], [chopped], "b.txt", 2)]
    twice = FunctionalUnit(inputs=(egg,), motion=Motion(label="fry"), outputs=(egg,),
                           provenance=(Provenance(file="c.txt", line=1),) * 2)
    again = [unit("chop", [onion], [chopped], "b.txt", 9), unit("crack", [egg], [egg], "a.txt", 5)]
    bulk, one_by_one = UniversalIndex(), UniversalIndex()
    bulk.extend([*units, twice, *again])
    assert bulk._by_file is None  # a bulk load makes the file table on first need
    for u in [*units, twice, *again]:
        one_by_one.add(u)
    assert _state_of(bulk) == _state_of(one_by_one)
    assert bulk.provenance(twice) == (Provenance(file="c.txt", line=1),)
    added = bulk.add(unit("boil", [egg], [chopped], "c.txt", 4))
    assert not added.added and len(added.provenance) == 2
    bulk.add(unit("boil", [egg], [chopped], "e.txt", 1))
    assert len(added.provenance) == 3  # the result sees later copies
    one_by_one.add(unit("boil", [egg], [chopped], "c.txt", 4))
    one_by_one.add(unit("boil", [egg], [chopped], "e.txt", 1))
    for ix in (bulk, one_by_one):
        ix.add(unit("crack", [egg], [egg], "d.txt", 3))
        assert ix.remove(units[0], Provenance(file="b.txt", line=9))
        assert ix.remove_file("a.txt") == 2
    assert _state_of(bulk) == _state_of(one_by_one)
    assert [ix.provenance(units[1]) for ix in (bulk, one_by_one)] == \
        [(Provenance(file="d.txt", line=3),)] * 2
    assert bulk.remove(units[2]) and units[2] not in bulk


def test_every_unit_with_its_copies_in_order_as_provenance_gives_them():
    def pairs(ix):
        return [(u, ix.provenance(u)) for u in ix]

    onion = obj("onion", State(label="chopped"))
    units = [unit("chop", [obj("onion")], [onion]),
             unit("fry", [onion], [obj("onion", State(label="fried"))], file="b.txt", line=4),
             unit("boil", [onion], [obj("onion", State(label="boiled"))], file="b.txt", line=9)]
    copies = [(*units[0].provenance, Provenance(file="c.txt", line=7)), units[1].provenance,
              units[2].provenance]
    ix = UniversalIndex.of_distinct(units, copies)  # not keyed yet
    assert list(ix.with_copies()) == list(zip(units, copies)) == pairs(ix)
    built = UniversalIndex(units)
    again = units[1].model_copy(update={"provenance": (Provenance(file="d.txt"),)})
    assert not built.add(again).added
    assert built.remove(units[0], units[0].provenance[0])  # its only copy: it goes
    built.add(units[0])  # back, now last
    assert [u for u, _ in built.with_copies()] == [units[1], units[2], units[0]]
    assert list(built.with_copies()) == pairs(built)
    assert dict(built.with_copies())[units[1]] == (units[1].provenance[0], Provenance("d.txt"))
