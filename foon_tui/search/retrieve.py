"""``search()``: run one retrieval algorithm and present its tree as a SearchResult."""

from __future__ import annotations

import threading
import time
import weakref
from collections.abc import Iterable, Mapping

from ..errors import paused_gc
from ..index import UniversalIndex
from ..model import KitchenItem, MotionRates, ObjectNode
from . import algorithms
from .identity import Identity, item_identity, view_of
from .order import execution_order
from .prepared import Kitchen, PreparedFoon
from .result import Obj, SearchResult, Source, Step


Goal = KitchenItem | Identity | ObjectNode

_prepared: weakref.WeakKeyDictionary[UniversalIndex, PreparedFoon] = weakref.WeakKeyDictionary()
_prepared_lock = threading.Lock()


def prepare(source: UniversalIndex | PreparedFoon | Iterable) -> PreparedFoon:
    """The PreparedFoon for ``source``: itself, the one kept for an index, or a new one."""
    if isinstance(source, PreparedFoon):
        return source
    if isinstance(source, UniversalIndex):
        with _prepared_lock:
            p = _prepared.get(source)
            if p is None:
                p = _prepared[source] = PreparedFoon(source)
        return p
    return PreparedFoon(source)


def prepare_kitchen(foon: UniversalIndex | PreparedFoon, kitchen: Kitchen,
                    utensils: Iterable[str] = ()) -> None:
    """Build now what searches against this kitchen would build on first use: its objects,
    the queued inputs for these utensils and the depth bounds of ``ids`` (e.g. right after
    a kitchen is loaded, so that the first search is as fast as the others)."""
    p = prepare(foon)
    utensils = frozenset(utensils)
    with p.lock:
        p.sync()
        k = p.kitchen_objects(kitchen)
        queued = p.queued(utensils)
        p.kitchen_cache(kitchen, ("bounds", utensils),
                        lambda: algorithms.depth_bounds(p, k, queued))


def goal_identity(goal: Goal) -> Identity:
    if isinstance(goal, Identity):
        return goal
    if isinstance(goal, ObjectNode):
        return view_of(goal).identity
    return item_identity(goal)


def search(
    foon: UniversalIndex | PreparedFoon,
    goal: Goal,
    kitchen: Kitchen | Iterable[KitchenItem],
    utensils: Iterable[str] = (),
    rates: MotionRates | Mapping[str, float] | None = None,
    algorithm: str = "bfs",
) -> SearchResult:
    """Retrieve a task tree for ``goal``; never raises for a goal that cannot be made.

    ``foon`` is a PreparedFoon or a UniversalIndex; either way units added to the index
    since the last search are seen. Searches on one PreparedFoon run one at a time (a
    lock), so a TUI worker may search while another thread waits; the index itself must
    not be changed while a search runs.
    """
    if algorithm not in algorithms.ALGORITHMS:
        raise ValueError(f"unknown algorithm {algorithm!r}; "
                         f"choose from {', '.join(algorithms.ALGORITHMS)}")
    # A search makes small objects and no cycles; after a large FOON is loaded, a full
    # collection in the middle of it would cost more than the search itself.
    started = time.perf_counter()
    p = prepare(foon)
    with p.lock, paused_gc():
        p.sync()
        return _search(p, goal, kitchen, utensils, rates, algorithm, started)


def _search(p: PreparedFoon, goal, kitchen, utensils, rates, algorithm,
            started: float) -> SearchResult:
    if not isinstance(kitchen, Kitchen):
        kitchen = Kitchen(kitchen)
    if not isinstance(utensils, frozenset):
        utensils = frozenset(utensils)
    table: Mapping[str, float] = (
        rates.rates if isinstance(rates, MotionRates) else (rates if rates is not None else {}))
    ident = goal_identity(goal)
    g = p.lookup(ident)
    k = p.kitchen_objects(kitchen)
    queued = p.queued(utensils)
    if g is None:  # an object no unit mentions: only the kitchen can hold it
        found = ident in kitchen
        raw = algorithms.RawTree([], found, 0, 0)
        return _present(p, ident, algorithm, raw, k, queued, table, started,
                        missing=[] if found else [Obj.of_identity(ident)])
    if algorithm == "ids":
        bounds = p.kitchen_cache(kitchen, ("bounds", utensils),
                                 lambda: algorithms.depth_bounds(p, k, queued))
        raw = algorithms.ids(p, g, k, queued, bounds)
    else:
        raw = algorithms.greedy(p, g, k, queued, algorithm, table)
    return _present(p, ident, algorithm, raw, k, queued, table, started)


class _Presenter:
    """Obj and Step models per object and unit, shared by results for one rates table."""

    def __init__(self, p: PreparedFoon, table: Mapping[str, float]) -> None:
        # The lists of this numbering: a rebuild makes new lists, an append extends these,
        # so results keep showing what they found.
        self.views, self.units, self.motion = p.views, p.units, p.motion
        self.unit_in, self.unit_out = p.unit_in, p.unit_out
        self.index = p.index  # its provenance lists are current; a unit's own is its first
        self.table = table
        self.objs: dict[int, Obj] = {}
        self.steps: dict[int, Step] = {}

    def obj(self, o: int) -> Obj:
        hit = self.objs.get(o)
        if hit is None:
            hit = self.objs[o] = Obj.of_view(self.views[o])
        return hit

    def step(self, u: int, unmet: tuple[int, ...]) -> Step:
        hit = self.steps.get(u) if not unmet else None
        if hit is None:
            obj = self.obj
            unit = self.units[u]
            provs = self.index.provenance(unit) if self.index is not None else unit.provenance
            prov = provs[0] if provs else (unit.provenance[0] if unit.provenance else None)
            hit = Step(
                motion=self.motion[u], success_rate=self.table.get(self.motion[u]),
                inputs=[obj(o) for o in self.unit_in[u]],
                outputs=[obj(o) for o in self.unit_out[u]],
                source=Source(file=prov.file if prov else None, line=prov.line if prov else None,
                              video=prov.source if prov else None,
                              unmet=[obj(o) for o in unmet]),
            )
            if not unmet:
                self.steps[u] = hit
        return hit


def _presenter(p: PreparedFoon, table: Mapping[str, float]) -> _Presenter:
    pres = p.cache(("present", id(table)), lambda: _Presenter(p, table))
    if pres.table is not table:  # another table now lives at that id
        pres = p._caches[("present", id(table))] = _Presenter(p, table)
    return pres


def _present(p: PreparedFoon, goal: Identity, algorithm: str, raw: algorithms.RawTree,
             kitchen: frozenset[int], queued, table: Mapping[str, float], started: float,
             missing: list[Obj] | None = None) -> SearchResult:
    pres = _presenter(p, table)
    order = execution_order(raw.chosen[::-1], kitchen, queued.__getitem__,
                            p.unit_out.__getitem__)
    motion, get = p.motion, table.get
    rated = [r for r in (get(motion[u]) for u, _ in order) if r is not None]
    depth = raw.depth
    g = p.lookup(goal)
    if depth < 0:
        depth = algorithms.longest_chain(g, raw.producer_of, queued)
    result = SearchResult(
        goal=pres.obj(g) if g is not None else Obj.of_identity(goal),
        algorithm=algorithm,
        found=raw.found,
        unit_count=len(order),
        depth=depth,
        average_success_rate=sum(rated) / len(rated) if rated else None,
        expanded=raw.expanded,
        missing=missing if missing is not None else [pres.obj(o) for o in raw.missing],
        seconds=0.0,
    )
    result._plan = tuple(order)
    result._presenter = pres
    result.seconds = time.perf_counter() - started
    return result
