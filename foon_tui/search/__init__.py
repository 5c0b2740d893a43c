"""Task-tree retrieval from a universal FOON.

    from foon_tui.search import PreparedFoon, Kitchen, search

    prepared = PreparedFoon(index)          # once; follows the index as units are added
    kitchen = Kitchen(items)                # once per kitchen
    result = search(prepared, goal, kitchen, utensils, rates, "ids")
    result.found, result.unit_count, result.depth, result.to_json()

``search`` also takes the :class:`~foon_tui.index.UniversalIndex` itself (a
PreparedFoon is kept per index) and a plain list of kitchen items. Objects are
compared by their search identity (:mod:`foon_tui.search.identity`).
"""

from .algorithms import ALGORITHMS
from .identity import Identity, identity_of, item_identity, view_of
from .prepared import Kitchen, PreparedFoon
from .result import Obj, SearchResult, Source, Step
from .retrieve import goal_identity, prepare, prepare_kitchen, search

__all__ = [
    "ALGORITHMS",
    "Identity",
    "Kitchen",
    "Obj",
    "PreparedFoon",
    "SearchResult",
    "Source",
    "Step",
    "goal_identity",
    "identity_of",
    "item_identity",
    "prepare",
    "prepare_kitchen",
    "search",
    "view_of",
]
