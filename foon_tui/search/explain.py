"""Why a search found no tree: the first object that blocked it, and the units it tried.

For the greedy algorithms the walk follows the units they chose, from the goal down,
in the order they queued objects, to the first object they could not get: the chain
says which unit was chosen for each object on the way and how many other units make
that object, so the annotator sees where another choice (another algorithm, or
searching the open file alone) could have led elsewhere. For ``ids``, which tries
every producer, the walk goes through all producers to the first object at the bottom
of what blocks the goal, and ``tried`` lists the units that make it (each needs
something that cannot be made).
"""

from __future__ import annotations

from collections import deque

from .algorithms import Queued, RawTree
from .prepared import PreparedFoon
from .result import Blocked, BlockedLink, UnitRef


def _ref(pres, u: int) -> UnitRef:
    source = pres.step(u, ()).source
    return UnitRef(motion=pres.motion[u], file=source.file, line=source.line)


def blocked_by(p: PreparedFoon, raw: RawTree, goal: int, kitchen: frozenset[int],
               queued: Queued, pres) -> Blocked | None:
    """The explanation for a tree that was not found (None when there is nothing to say)."""
    if raw.found or not raw.missing:
        return None
    target = raw.missing[0]
    greedy = bool(raw.producer_of)

    def links(o: int):
        if greedy:
            u = raw.producer_of.get(o)
            return ((u, i) for i in queued[u]) if u is not None else ()
        return ((u, i) for u in p.producers[o] for i in queued[u])

    # Breadth first from the goal, as the search queued objects: the first path found.
    parent: dict[int, tuple[int, int]] = {}
    seen = {goal}
    queue = deque((goal,))
    while queue and target not in seen:
        o = queue.popleft()
        for u, i in links(o):
            if i not in seen and i not in kitchen:
                seen.add(i)
                parent[i] = (o, u)
                queue.append(i)
    chain: list[BlockedLink] = []
    o = target
    while o in parent:
        up, u = parent[o]
        chain.append(BlockedLink(object=pres.obj(up), unit=_ref(pres, u),
                                 others=len(p.producers[up]) - 1))
        o = up
    chain.reverse()
    return Blocked(object=pres.obj(target), chain=chain,
                   tried=[_ref(pres, u) for u in p.producers[target]])
