"""The retrieval algorithms, on object and unit numbers of a :class:`PreparedFoon`.

Greedy family (``bfs``, ``gbfs-success``, ``gbfs-inputs``) share one skeleton: a FIFO
queue of objects starting with the goal; an object already visited is skipped, one in
the kitchen needs nothing; otherwise one candidate producer is chosen (universal order
decides ties) and its queued inputs are queued.

``ids`` is a true iterative deepening search over derivations: a depth-limited,
backtracking depth-first search with limits 1, 2, 3, ..., where the depth is the number
of units on the longest chain from the goal to a leaf. An object on the current path
is never expanded again (no loops on cycles). Two things make it fast without
changing what it returns: results for (object, remaining depth) that do not depend on
the path are remembered across limits, and a branch is cut at once when a lower bound
on the depth it needs (the depth of the shallowest derivation ignoring the path,
computed once per kitchen) exceeds the depth left.
"""

from __future__ import annotations

import sys
from collections import deque
from collections.abc import Callable, Mapping, Sequence

from .names import ALGORITHMS, GREEDY, PAPER  # noqa: F401  (re-exported)
from .prepared import INF, PreparedFoon

Queued = list[tuple[int, ...]]  # per unit, its queued inputs (PreparedFoon.queued)


class RawTree:
    """What an algorithm found, before presentation (a plain class: the search's import
    path has no dataclasses)."""

    __slots__ = ("chosen", "depth", "expanded", "found", "missing", "producer_of")

    def __init__(self, chosen: list[int], found: bool, depth: int, expanded: int,
                 missing: list[int] | None = None,
                 producer_of: dict[int, int] | None = None) -> None:
        self.chosen = chosen  # units in the order chosen (no repeats)
        self.found = found
        self.depth = depth  # -1: work it out from producer_of once the steps are in order
        self.expanded = expanded
        self.missing = [] if missing is None else missing
        self.producer_of = {} if producer_of is None else producer_of  # object -> its unit


def greedy(p: PreparedFoon, goal: int, kitchen: frozenset[int], queued: Queued,
           algorithm: str, rates: Mapping[str, float],
           weights: Sequence[int] | None = None) -> RawTree:
    """``weights``: per unit, what gbfs-inputs minimises (default: its inputs with each
    ingredient counted, ``PreparedFoon.weight``)."""
    producers = p.producers
    choose: Callable[[list[int]], int]
    if algorithm == "bfs":
        def choose(c: list[int]) -> int:
            return c[0]
    elif algorithm == "gbfs-success":
        motion = p.motion
        get = rates.get

        def rate(u: int) -> float:  # an unknown rate ranks below every known one
            r = get(motion[u])
            return -1.0 if r is None else r

        def choose(c: list[int]) -> int:
            return c[0] if len(c) == 1 else max(c, key=rate)  # max keeps the first of ties
    elif algorithm == "gbfs-inputs":
        weight = (p.weight if weights is None else weights).__getitem__

        def choose(c: list[int]) -> int:
            return c[0] if len(c) == 1 else min(c, key=weight)
    else:
        raise ValueError(f"unknown greedy algorithm {algorithm!r}")

    visited: set[int] = set()
    in_tree: set[int] = set()
    chosen: list[int] = []
    producer_of: dict[int, int] = {}
    missing: list[int] = []
    queue = deque((goal,))
    pop, push = queue.popleft, queue.extend
    expanded = 0
    while queue:
        o = pop()
        if o in visited:
            continue
        visited.add(o)
        if o in kitchen:
            continue
        expanded += 1
        cands = producers[o]
        if not cands:
            missing.append(o)
            continue
        u = choose(cands)
        producer_of[o] = u
        if u in in_tree:
            continue
        in_tree.add(u)
        chosen.append(u)
        push(queued[u])
    return RawTree(chosen, not missing, -1, expanded, missing, producer_of)


def longest_chain(goal: int, producer_of: dict[int, int], queued: Queued) -> int:
    """Units on the longest chain from the goal to a leaf of the tree.

    Each object is made by the unit chosen for it; a depth-first walk from the goal cuts
    each cycle where it closes (an input already on the chain counts as a leaf).
    """
    get = producer_of.get
    depth: dict[int, int] = {}
    on_chain: set[int] = set()

    def walk(o: int) -> int:
        u = get(o)
        if u is None:  # from the kitchen, or missing
            return 0
        on_chain.add(o)
        d = 0
        for i in queued[u]:
            if i not in on_chain:
                di = depth.get(i)
                if di is None:
                    di = walk(i)
                d = max(d, di)
        on_chain.discard(o)
        depth[o] = d + 1
        return d + 1

    old = sys.getrecursionlimit()  # one frame per unit on the chain
    if len(producer_of) + 100 > old:
        sys.setrecursionlimit(len(producer_of) + 100)
    try:
        return walk(goal)
    finally:
        sys.setrecursionlimit(old)


# --- iterative deepening ------------------------------------------------------------
def depth_bounds(p: PreparedFoon, kitchen: frozenset[int],
                 queued: Queued) -> tuple[list[int], list[int]]:
    """Per object, the depth of its shallowest derivation ignoring cycles (INF: none);
    per unit, the deepest such depth among its queued inputs.

    A level-by-level pass from the kitchen: a unit is ready once all its queued inputs
    have a depth, and then its outputs get one more than the deepest of them. O(units).
    """
    n_units = len(p.units)
    bound = [INF] * len(p.identities)
    for o in kitchen:
        bound[o] = 0
    ins_of = queued
    waiting: dict[int, list[int]] = {}
    remaining = [0] * n_units
    makes = p.unit_makes
    ready: list[int] = []
    for u, ins in enumerate(ins_of):
        need = 0
        for o in ins:  # an input listed twice waits twice and is counted twice
            if bound[o]:
                w = waiting.get(o)
                if w is None:
                    waiting[o] = [u]
                else:
                    w.append(u)
                need += 1
        if need:
            remaining[u] = need
        else:
            ready.append(u)
    level = 1
    while ready:
        frontier = []
        for u in ready:
            for o in makes[u]:
                if bound[o] == INF:
                    bound[o] = level
                    frontier.append(o)
        ready = []
        for o in frontier:
            for u in waiting.get(o, ()):
                remaining[u] -= 1
                if not remaining[u]:
                    ready.append(u)
        level += 1
    get = bound.__getitem__
    need_of = [max(map(get, ins)) if ins else 0 for ins in ins_of]
    return bound, need_of


# A derivation result: None for failure, or (object, unit, children); a kitchen leaf is
# (-1, -1, ()). Failures keep (cut, dep): whether the depth limit cut something, and the
# shallowest path position whose presence on the path caused a refusal.
_LEAF = (-1, -1, ())


class _IDS:
    def __init__(self, p: PreparedFoon, kitchen: frozenset[int], queued: Queued,
                 bounds: tuple[list[int], list[int]]) -> None:
        self.producers = p.producers
        self.kitchen = kitchen
        self.queued = queued
        self.bound, self.need = bounds
        self.memo: dict[tuple[int, int], tuple] = {}
        self.pos: dict[int, int] = {}  # object on the current path -> its position
        self.expanded = 0

    def solve(self, o: int, b: int) -> tuple:
        """(result, cut, dep); result None on failure. Path-independent results are memoised."""
        if o in self.kitchen:
            return _LEAF, False, INF
        at = self.pos.get(o)
        if at is not None:
            return None, False, at
        lb = self.bound[o]
        if lb > b:
            return None, lb != INF, INF
        key = (o, b)
        hit = self.memo.get(key)
        if hit is not None and (hit[0] is None or self._off_path(hit[0])):
            return hit
        q = len(self.pos)
        self.pos[o] = q
        self.expanded += 1
        cut = False
        dep = INF
        found = None
        queued, unit_need, solve, kitchen = self.queued, self.need, self.solve, self.kitchen
        for u in self.producers[o]:
            need = unit_need[u]
            if need >= b:  # cannot fit in the depth left: skip without expanding
                cut = cut or need != INF
                continue
            children = []
            ok = True
            for i in queued[u]:
                if i in kitchen:
                    children.append(_LEAF)
                    continue
                res, c, d = solve(i, b - 1)
                cut = cut or c
                dep = min(dep, d)
                if res is None:
                    ok = False
                    break
                children.append(res)
            if ok:
                found = (o, u, tuple(children))
                break
        del self.pos[o]
        if dep < q:  # refused because of an ancestor: the result holds for this path only
            return found, cut, dep
        out = (found, cut, INF)
        self.memo[key] = out
        return out


    def _off_path(self, res: tuple) -> bool:
        """Whether no object of a remembered derivation is on the current path (then the
        search would find it again here)."""
        pos = self.pos
        stack = [res]
        seen: set[int] = set()
        while stack:
            o, _, children = stack.pop()
            if o in pos:
                return False
            for c in children:
                if c[0] >= 0 and id(c) not in seen:
                    seen.add(id(c))
                    stack.append(c)
        return True


def ids(p: PreparedFoon, goal: int, kitchen: frozenset[int], queued: Queued,
        bounds: tuple[list[int], list[int]]) -> RawTree:
    if goal in kitchen:
        return RawTree([], True, 0, 0)
    search = _IDS(p, kitchen, queued, bounds)
    limit = 1
    cap = len(p.identities) + 1  # a derivation never repeats an object along a chain
    old_limit = sys.getrecursionlimit()  # solve() recurses once per unit of depth
    try:
        while limit <= cap:
            if limit + 100 > sys.getrecursionlimit():
                sys.setrecursionlimit(limit + 100)
            res, cut, _ = search.solve(goal, limit)
            if res is not None:
                return RawTree(_units_of(res), True, limit, search.expanded)
            if not cut:
                break
            limit += 1
    finally:
        sys.setrecursionlimit(old_limit)
    return RawTree([], False, 0, search.expanded,
                   blockers(p, goal, kitchen, queued, bounds[0]))


def _units_of(res: tuple) -> list[int]:
    """Units of a derivation in the order chosen (parents before children), once each."""
    seen: dict[int, None] = {}
    visited: set[int] = set()  # results are shared between occurrences: walk each once
    stack = [res]
    while stack:
        r = stack.pop()
        if id(r) in visited:
            continue
        visited.add(id(r))
        _, u, children = r
        if u >= 0:
            seen.setdefault(u, None)
            stack.extend(reversed(children))
    return list(seen)


def blockers(p: PreparedFoon, goal: int, kitchen: frozenset[int], queued: Queued,
             bound: list[int]) -> list[int]:
    """Why a goal cannot be made: the objects at the bottom of what it needs.

    Among the objects the goal needs (through any producer) that cannot be made, an
    object points to the unmakeable inputs of its producers. The bottom strongly
    connected components are what blocks the goal: an object nothing makes, or objects
    that can only be made from each other (e.g. a unit that needs its own output).
    """
    def succ(o: int) -> list[int]:
        return list(dict.fromkeys(
            i for u in p.producers[o] for i in queued[u]
            if bound[i] == INF and i not in kitchen))

    out = []
    for members, bottom in strong_components((goal,), succ):
        if bottom:
            out.extend(members)
    return out


def strong_components(roots, succ: Callable[[int], list[int]]) -> list[tuple[list[int], bool]]:
    """The strongly connected components reachable from ``roots`` (Tarjan's algorithm,
    iterative), each with its members in the order first reached and whether no edge
    leaves it (a bottom component)."""
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    comp: dict[int, int] = {}
    stack: list[int] = []
    on_stack: set[int] = set()
    comps: list[list[int]] = []
    edges: dict[int, list[int]] = {}
    for root in roots:
        if root in index:
            continue
        edges[root] = succ(root)
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    edges[w] = succ(w)
                    work.append((w, iter(edges[w])))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                members = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp[w] = len(comps)
                    members.append(w)
                    if w == v:
                        break
                comps.append(members)
    return [(sorted(members, key=index.__getitem__),
             all(comp[w] == c for m in members for w in edges[m]))
            for c, members in enumerate(comps)]
