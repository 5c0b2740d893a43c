"""Task-tree retrieval from a universal FOON.

    from foon_tui.search import PreparedFoon, Kitchen, search

    prepared = PreparedFoon(index)          # once; follows the index as units are added
    kitchen = Kitchen(items)                # once per kitchen
    result = search(prepared, goal, kitchen, utensils, rates, "ids")
    result.found, result.unit_count, result.depth, result.to_json()

``search(..., "optimal", objective=..., time_limit=...)`` proves the best executable
tree (:mod:`foon_tui.search.optimal`); ``alternatives`` gives the K best and
``suggest_items`` the shopping list for a goal the kitchen cannot make.

``search`` also takes the :class:`~foon_tui.index.UniversalIndex` itself (a
PreparedFoon is kept per index) and a plain list of kitchen items. Objects are
compared by their search identity (:mod:`foon_tui.search.identity`).
"""

from importlib import import_module
from typing import TYPE_CHECKING

from .names import ALGORITHMS, OBJECTIVES
from .names import PAPER as PAPER_ALGORITHMS

# The rest is imported on first use, so `foon --help` and the CLI's parser (which need the
# names only) do not load the search and its solvers.
_LAZY = {
    "Identity": "identity", "identity_of": "identity", "item_identity": "identity",
    "view_of": "identity", "Kitchen": "prepared", "PreparedFoon": "prepared",
    "Obj": "result", "SearchResult": "result", "Source": "result", "Step": "result",
    "alternatives": "retrieve", "goal_identity": "retrieve", "makeable": "retrieve",
    "prepare": "retrieve", "prepare_kitchen": "retrieve", "search": "retrieve",
    "suggest_items": "retrieve",
}

if TYPE_CHECKING:
    from .identity import Identity, identity_of, item_identity, view_of
    from .prepared import Kitchen, PreparedFoon
    from .result import Obj, SearchResult, Source, Step
    from .retrieve import (
        alternatives,
        goal_identity,
        makeable,
        prepare,
        prepare_kitchen,
        search,
        suggest_items,
    )


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


__all__ = [
    "ALGORITHMS",
    "OBJECTIVES",
    "PAPER_ALGORITHMS",
    "Identity",
    "Kitchen",
    "Obj",
    "PreparedFoon",
    "SearchResult",
    "Source",
    "Step",
    "alternatives",
    "goal_identity",
    "identity_of",
    "item_identity",
    "makeable",
    "prepare",
    "prepare_kitchen",
    "search",
    "suggest_items",
    "view_of",
]
