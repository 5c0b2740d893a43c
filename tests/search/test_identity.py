"""The search identity of objects in both dialects (foon_tui.search.identity)."""

from __future__ import annotations

import pytest

from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import Identity, Kitchen, PreparedFoon, search, view_of


def node(lines: str):
    """The first input object of a one-unit file whose inputs are ``lines``."""
    rest = "M\tmove\nO\tdone" if lines.startswith("O\t") else "M1\tmove\t0:01\t0:02\nO9\tdone\t0"
    result = parse_text(f"//\n{lines}\n{rest}\n//\n", "t.txt")
    assert result.ok, result.diagnostics
    return result.subgraph.units[0].inputs[0]


def ident(label, states=(), ingredients=(), container=None) -> Identity:
    return Identity(label, frozenset(states), tuple(sorted(ingredients)), container)


@pytest.mark.parametrize("lines, expected", [
    # un-indexed forms
    ("O\tbowl\nS\tcontains\t{salt,pepper}", ident("bowl", (), ["pepper", "salt"])),
    ("O\tsalt\nS\tgranulated\nS\tin\t[shaker]", ident("salt", ["granulated"], (), "shaker")),
    ("O\tpot\nS\tunder [cooking pan]", ident("pot", ["under [cooking pan]"])),
    # indexed relations
    ("O1\tpot\t0\nS1\tcontains\t{water}\nS2\ton\t[stove]", ident("pot", (), ["water"], "stove")),
    ("O1\tstove\t0\nS1\toff\nS2\twith\t[pot]", ident("stove", ["off"], (), "pot")),
    ("O1\tjar\t0\nS1\tempty\nS2\tattached to\t[blender]", ident("jar", ["empty"], (), "blender")),
    ("O1\tcheese\t1\nS1\twith\t[rind]\nS2\ton\t[cutting board]",
     ident("cheese", ["on [cutting board]"], (), "rind")),
    ("O1\twater\t0\nS1\twarm\nS2\tfrom\t[faucet]\nS3\tin\t[cup]",
     ident("water", ["warm", "from [faucet]"], (), "cup")),
    ("O1\tpot\t0\nS1\tcovered\t[pot lid]\nS2\ton\t[stove]", ident("pot", ["covered"], (), "stove")),
    ("O1\tbread\t0\nS1\twrapped\t[foil]", ident("bread", ["wrapped"])),
    ("O1\trib\t1\nS1\traw\nS2\tseasoned\t{salt,black pepper}\nS3\ton\t[tray]",
     ident("rib", ["raw", "seasoned"], ["black pepper", "salt"], "tray")),
    ("O1\tchicken\t1\nS1\tcoated\t[olive oil,garlic]\nS2\tin\t[bowl]",
     ident("chicken", ["coated"], ["garlic", "olive oil"], "bowl")),
    ("O1\tchicken\t1\nS1\tcoated\t[breadcrumbs]\nS2\ton\t[tray]",
     ident("chicken", ["coated"], ["breadcrumbs"], "tray")),
    ("O1\tpot\t0\nS1\tcontains\t{water,salt}\nS2\tseasoned\t{salt}",
     ident("pot", ["seasoned"], ["salt", "salt", "water"])),  # a multiset
    ("O1\tpot\t0\nS1\tcontains\t[water]", ident("pot", (), ["water"])),  # wrong brackets
])
def test_identity_mapping(lines, expected):
    assert view_of(node(lines)).identity == expected
    memo: dict = {}  # what the prepared form passes: a second object with these states hits it
    again = node(lines.replace("\t", "\tother ", 1))
    assert view_of(node(lines), memo).identity == expected
    assert view_of(again, memo) == view_of(again) and len(memo) == 1


def test_the_states_memo_gives_every_shared_object_its_own_view(universal_dir, foon111):
    from foon_tui.files import load

    index, _, _ = load([universal_dir / "FOON.txt", foon111])
    memo: dict = {}
    nodes = {id(o): o for u in index for o in (*u.inputs, *u.outputs)}.values()
    assert [view_of(o, memo) for o in nodes] == [view_of(o) for o in nodes]
    assert len(memo) < len(nodes) * 0.7  # 5,288 sets of states for 8,974 objects


def test_states_and_ingredients_keep_their_written_order_for_display():
    v = view_of(node("O1\trib\t1\nS1\traw\nS2\tseasoned\t{salt,black pepper}"))
    assert v.states == ("raw", "seasoned") and v.ingredients == ("salt", "black pepper")


def test_an_indexed_foon_searches_with_the_mapped_identities():
    text = """\
//
O1\tpot\t1
S1\tempty
S2\ton\t[stove]
O2\tcarton\t1
S3\tcontains\t{water}
O3\twater\t1
S4\tin\t[carton]
M1\tpour\t0:01\t0:05
O1\tpot\t0
S5\tcontains\t{water}
S2\ton\t[stove]
O3\twater\t0
S4\tin\t[pot]
//
"""
    units = parse_text(text, "indexed.txt").subgraph.units
    kitchen = Kitchen([KitchenItem(label="pot", states=["empty"], container="stove"),
                       KitchenItem(label="water", container="carton")])
    goal = KitchenItem(label="pot", ingredients=["water"], container="stove")
    r = search(PreparedFoon(units), goal, kitchen, ["carton"], {"pour": 0.9}, "bfs")
    assert r.found and [s.motion for s in r.units] == ["pour"]
    # The carton holds only water and water is in [carton] beside it: the exception.
    assert r.units[0].inputs[1].ingredients == ["water"]
