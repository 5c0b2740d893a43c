"""The task tree as a tree (the TUI's folding view) from real search results."""

from __future__ import annotations

from foon_tui.export.tree import task_tree
from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.search import search
from foon_tui.search.identity import Identity
from tests.helpers.fixtures import foon_text

DETOUR = foon_text("detour.txt")


def _units():
    return parse_text(DETOUR, "detour.txt").subgraph.units


KITCHEN = [KitchenItem(label="flour", container="bag"), KitchenItem(label="bowl"),
           KitchenItem(label="water", container="jug")]
DOUGH = Identity("dough", frozenset({"mixed"}), (), "bowl")


def test_goal_unit_inputs_down_to_the_kitchen():
    result = search(_units(), DOUGH, KITCHEN, algorithm="bfs")
    assert task_tree(result).lines() == [
        "dough (mixed; in bowl)",
        "  4. mix",
        "    bowl (with flour)",
        "      3. pour",
        "        flour (weighed)",
        "          2. weigh",
        "            flour (sifted)",
        "              1. sift",
        "                flour (in bag)  [kitchen]",
        "        bowl  [kitchen]",
        "    water (in jug)  [kitchen]",
    ]


def test_missing_leaves_and_cycles_are_marked():
    result = search(_units(), DOUGH, KITCHEN[1:], algorithm="bfs")
    assert not result.found
    lines = task_tree(result).lines()
    assert "flour (in bag)  [missing]" in [x.strip() for x in lines]
    loop = """//\nO\tice\nS\tcrushed\nM\tfreeze\nO\tice\nS\tcubed\n//\nO\tice\nS\tcubed
M\tcrush\nO\tice\nS\tcrushed\n//\n"""
    units = parse_text(loop, "loop.txt").subgraph.units
    result = search(units, Identity("ice", frozenset({"crushed"}), (), None), [], algorithm="bfs")
    lines = [x.strip() for x in task_tree(result).lines()]
    assert lines[-1] == "ice (crushed)  [cycle]"
