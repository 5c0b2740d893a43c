"""The universal FOON as search sees it: interned identities and a producer map.

:class:`PreparedFoon` numbers every distinct search identity and every unit (in
universal order) and keeps, per object, the units that produce it. Built once, it
serves any number of searches; built from a :class:`~foon_tui.index.UniversalIndex`
it follows the index: :meth:`PreparedFoon.sync` (called by every search) appends
units added since, in O(new units), and rebuilds after a removal.

:class:`Kitchen` holds the identities of a kitchen's items, so that many searches
against one kitchen do not map its items again.
"""

from __future__ import annotations

import gc
import operator
import threading
import weakref
from collections.abc import Iterable
from itertools import islice

from ..index import UniversalIndex
from ..model import FunctionalUnit, KitchenItem, ObjectNode
from .identity import Identity, View, item_identity, view_of

INF = 1 << 30  # "cannot be made" in depth bounds


class Kitchen:
    """A kitchen's items as search identities (immutable)."""

    __slots__ = ("__weakref__", "identities", "items")

    def __init__(self, items: Iterable[KitchenItem | Identity]) -> None:
        self.items = tuple(items)
        self.identities = frozenset(
            i if isinstance(i, Identity) else item_identity(i) for i in self.items
        )

    def __contains__(self, ident: Identity) -> bool:
        return ident in self.identities

    def __len__(self) -> int:
        return len(self.identities)


class PreparedFoon:
    """Search structures of a universal FOON; see the module docstring."""

    def __init__(self, source: UniversalIndex | Iterable[FunctionalUnit] = ()) -> None:
        self.index = source if isinstance(source, UniversalIndex) else None
        self.lock = threading.RLock()  # search() holds it: one search at a time
        self._index_version = getattr(self.index, "version", None)
        self.version = 0
        self._reset()
        self._append(list(source))

    # --- building -------------------------------------------------------------
    def _reset(self) -> None:
        self.ids: dict[Identity, int] = {}  # identity -> object number
        self.views: list[View] = []  # first view seen, for display
        self.producers: list[list[int]] = []  # object -> units making it, universal order
        self.by_label: dict[str, list[int]] = {}
        self.units: list[FunctionalUnit] = []
        self.unit_in: list[tuple[int, ...]] = []
        self.unit_out: list[tuple[int, ...]] = []
        self.unit_makes: list[tuple[int, ...]] = []  # outputs this unit counts as producing
        self.motion: list[str] = []
        self.weight: list[int] = []  # gbfs-inputs: inputs, ingredients counted one by one
        # Per unit, (input position, its label) of inputs that hold one ingredient X beside
        # another input X in [that label]: left out when the label is a utensil.
        self.bundles: list[tuple[tuple[int, str], ...]] = []
        self._node_memo: dict[int, tuple[ObjectNode, int]] = {}
        self._caches: dict = {}
        self.version += 1

    def _object(self, o: ObjectNode) -> int:
        hit = self._node_memo.get(id(o))
        if hit is not None and hit[0] is o:
            return hit[1]
        view = view_of(o)
        n = self.ids.get(view.identity)
        if n is None:
            n = len(self.views)
            self.ids[view.identity] = n
            self.views.append(view)
            self.producers.append([])
            self.by_label.setdefault(o.label, []).append(n)
        self._node_memo[id(o)] = (o, n)  # the node is kept alive, so its id stays unique
        return n

    def _append(self, units: Iterable[FunctionalUnit]) -> int:
        # Many small objects and no cycles: the cyclic GC would only rescan them.
        was_enabled = gc.isenabled()
        gc.disable()
        try:
            return self._append_units(units)
        finally:
            if was_enabled:
                gc.enable()

    def _append_units(self, units: Iterable[FunctionalUnit]) -> int:
        memo_get = self._node_memo.get
        obj = self._object
        views, producers = self.views, self.producers
        start = len(self.units)
        for j, u in enumerate(units, start):
            ins = []
            for o in u.inputs:
                hit = memo_get(id(o))
                ins.append(hit[1] if hit is not None and hit[0] is o else obj(o))
            outs = []
            for o in u.outputs:
                hit = memo_get(id(o))
                outs.append(hit[1] if hit is not None and hit[0] is o else obj(o))
            makes = []
            weight = 0
            bundles = []
            for k, o in enumerate(ins):
                ident = views[o].identity
                weight += len(ident.ingredients) or 1
                if len(ident.ingredients) == 1:
                    x = ident.ingredients[0]
                    for m, other in enumerate(ins):
                        oi = views[other].identity
                        if m != k and oi.label == x and oi.container == ident.label:
                            bundles.append((k, ident.label))
                            break
            for o in outs:
                ident = views[o].identity
                if (ident.states or ident.ingredients or ident.container) and o not in makes:
                    makes.append(o)
                    producers[o].append(j)
            self.units.append(u)
            self.unit_in.append(tuple(ins))
            self.unit_out.append(tuple(outs))
            self.unit_makes.append(tuple(makes))
            self.motion.append(u.motion.label if u.motion is not None else "")
            self.weight.append(weight)
            self.bundles.append(tuple(bundles))
        added = len(self.units) - start
        if added:
            self.version += 1
            self._caches = {}
        return added

    def add(self, unit: FunctionalUnit) -> None:
        """Append one unit (for a PreparedFoon built from a list rather than an index)."""
        self._append((unit,))

    def sync(self) -> bool:
        """Catch up with the index; True when something changed.

        An index with a ``version`` counter (bumped by every add and remove) is checked in
        O(1); otherwise the units are compared by identity, O(units) but in C.
        """
        index = self.index
        if index is None:
            return False
        version = getattr(index, "version", None)
        if version is not None and version == self._index_version:
            return False
        self._index_version = version
        n = len(self.units)
        if len(index) == n and all(map(operator.is_, index, self.units)):
            return False
        if len(index) > n and all(map(operator.is_, index, self.units)):
            self._append(islice(iter(index), n, None))
            return True
        self._reset()  # a unit was removed or replaced: numbers change
        self._append(list(index))
        return True

    # --- per-search inputs, cached until the FOON changes ----------------------
    def cache(self, key, build):
        """A value derived from the FOON (and ``key``), rebuilt after any change."""
        hit = self._caches.get(key)
        if hit is None:
            hit = self._caches[key] = build()
        return hit

    def kitchen_objects(self, kitchen: Kitchen) -> frozenset[int]:
        """Numbers of the FOON objects that the kitchen holds."""
        ref = weakref.ref(kitchen)

        def build() -> frozenset[int]:
            ids = self.ids
            return frozenset(ids[i] for i in ids.keys() & kitchen.identities)

        return self.cache(("kitchen", ref), build)

    def queued(self, utensils: frozenset[str]) -> QueuedInputs:
        return self.cache(("queued", utensils), lambda: QueuedInputs(self, utensils))

    def lookup(self, ident: Identity) -> int | None:
        return self.ids.get(ident)

    def __len__(self) -> int:
        return len(self.units)


class QueuedInputs:
    """Per unit, the inputs that search must still find (the utensil exception applied).

    A utensil input holding exactly one ingredient X is not queued when another input
    of the unit is X in that utensil: only X is queued (the bowl comes with it).
    """

    __slots__ = ("_memo", "_p", "_utensils")

    def __init__(self, prepared: PreparedFoon, utensils: frozenset[str]) -> None:
        self._p = prepared
        self._utensils = utensils
        self._memo: dict[int, tuple[int, ...]] = {}

    def __call__(self, u: int) -> tuple[int, ...]:
        p = self._p
        bundles = p.bundles[u]
        if not bundles:
            return p.unit_in[u]
        hit = self._memo.get(u)
        if hit is None:
            skip = {k for k, label in bundles if label in self._utensils}
            ins = p.unit_in[u]
            hit = tuple(o for k, o in enumerate(ins) if k not in skip) if skip else ins
            self._memo[u] = hit
        return hit

    def skipped(self, u: int) -> tuple[int, ...]:
        """Inputs left out by the utensil exception."""
        skip = {k for k, label in self._p.bundles[u] if label in self._utensils}
        return tuple(o for k, o in enumerate(self._p.unit_in[u]) if k in skip)
