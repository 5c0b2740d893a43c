"""The universal FOON as search sees it: interned identities and a producer map.

:class:`PreparedFoon` numbers every distinct search identity and every unit (in
universal order) and keeps, per object, the units that produce it. Built once, it
serves any number of searches; built from a :class:`~foon_tui.index.UniversalIndex`
it follows the index: :meth:`PreparedFoon.sync` (called by every search) appends
units added since, in O(new units), and rebuilds after a removal.

:class:`Kitchen` holds the identities of a kitchen's items, so that many searches
against one kitchen do not map its items again. What searches derive from the FOON
(queued inputs per utensil list, the kitchen's objects, IDS depth bounds) is cached on
the PreparedFoon until the FOON changes; values for a kitchen go when the Kitchen goes.
"""

from __future__ import annotations

import operator
import threading
import weakref
from collections.abc import Callable, Iterable, Sequence
from itertools import chain, islice, repeat
from typing import TYPE_CHECKING

from ..errors import paused_gc
from ..shapes import all_below, all_of, rows_below
from .identity import Identity, View, has_identity_beyond_label, item_identity, states_part

if TYPE_CHECKING:  # the index is imported when one is used: a parse cache hit needs none
    from ..index import UniversalIndex
    from ..model import FunctionalUnit, KitchenItem, ObjectNode, Provenance

INF = 1 << 30  # "cannot be made" in depth bounds
# tuple.__new__ makes the named tuples without their Python-level __new__ (in C: at a
# million objects every pass counts).
_new = tuple.__new__

# index -> (its version, a PreparedFoon built or read for it), taken by the next
# PreparedFoon(index): see PreparedFoon.from_data and keep_for.
_SAVED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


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


def _objects_from(columns: dict) -> tuple[list[Identity], list[tuple], dict[Identity, int]]:
    """The objects' identities, what their views show, and their numbers, from the entry's
    columns (emptied as read)."""
    labels, states, ingredients, containers = (
        all_of(columns.pop(name), *kinds) for name, kinds in (
            ("label", (str,)), ("states", (list,)), ("ingredients", (list,)),
            ("container", (str, type(None)))))
    if not len(labels) == len(states) == len(ingredients) == len(containers):
        raise ValueError("columns of different lengths")
    for lists in (states, ingredients):
        all_of(chain.from_iterable(lists), str)
    states = list(map(tuple, states))
    ingredients = list(map(tuple, ingredients))
    # Objects share a few state sets: one frozenset each (hashed once, not per object).
    sets: dict[tuple[str, ...], frozenset[str]] = {}
    identities = list(map(_new, repeat(Identity), zip(
        labels, [sets.get(st) or sets.setdefault(st, frozenset(st)) for st in states],
        map(tuple, map(sorted, ingredients)), containers)))
    ids = dict(zip(identities, range(len(identities))))
    if len(ids) != len(identities):
        raise ValueError("two objects with one identity")
    return identities, list(zip(states, ingredients)), ids


def _bundles_from(bundles: list) -> list[tuple]:
    """Per unit, its (input position, label) pairs."""
    pairs = list(chain.from_iterable(bundles))
    if not set(map(len, pairs)) <= {2}:
        raise ValueError("not a list of pairs")
    all_below([k for k, _ in pairs], INF)
    all_of([label for _, label in pairs], str)
    return [tuple(map(tuple, b)) if b else () for b in bundles]


class Views(Sequence):
    """Each object's :class:`View`, by number, made when asked for: a search needs only
    the identities, and a million objects' views cost seconds to make and keep."""

    __slots__ = ("_identities", "_shown")

    def __init__(self, identities: list[Identity], shown: list[tuple]) -> None:
        self._identities, self._shown = identities, shown

    def __len__(self) -> int:
        return len(self._identities)

    def __getitem__(self, n):
        if isinstance(n, slice):
            return [self[k] for k in range(*n.indices(len(self)))]
        return _new(View, (self._identities[n], *self._shown[n]))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Views):
            return self._identities == other._identities and self._shown == other._shown
        if isinstance(other, list):
            return list(self) == other
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]  # like the list it stands for


def _bundles(ins: tuple[int, ...], identities: list[Identity]) -> tuple[tuple[int, str], ...]:
    """(position, label) of each input that holds one ingredient X beside another input X
    in [that label]."""
    bundles = []
    for k, o in enumerate(ins):
        ident = identities[o]
        if len(ident.ingredients) == 1:
            x = ident.ingredients[0]
            for m, other in enumerate(ins):
                oi = identities[other]
                if m != k and oi.label == x and oi.container == ident.label:
                    bundles.append((k, ident.label))
                    break
    return tuple(bundles)


class PreparedFoon:
    """Search structures of a universal FOON; see the module docstring."""

    def __init__(self, source: UniversalIndex | Iterable[FunctionalUnit] = ()) -> None:
        from ..index import UniversalIndex

        self._index = source if isinstance(source, UniversalIndex) else None
        self.lock = threading.RLock()  # search() holds it: one search at a time
        self._index_version = getattr(self._index, "version", None)
        self.version = 0
        self._reset()
        saved = _SAVED.pop(self._index, None) if self._index is not None else None
        if saved is not None and saved[0] == self._index_version:
            self._adopt(saved[1])  # the parse cache's, or the one it built to save
        else:
            self._append(list(source))

    @property
    def views(self) -> Views:
        """Object number -> its :class:`View`: its identity and, for display, its states
        and ingredients in the order written (of the first node seen with it)."""
        return Views(self.identities, self._shown)

    # --- kept between runs (the parse cache, as JSON) ---------------------------
    def to_data(self) -> dict:
        """What building found, as JSON-able data (see :meth:`from_data`)."""
        motions: dict[str, int] = {}
        return {
            "views": {  # column by column: no row lists to make and take apart
                "label": [i.label for i in self.identities],
                "states": [shown[0] for shown in self._shown],
                "ingredients": [shown[1] for shown in self._shown],
                "container": [i.container for i in self.identities],
            },
            "producers": self.producers,
            "unit_in": self.unit_in,
            "unit_out": self.unit_out,
            # Most FOONs count every output as made: then it is not written twice.
            "unit_makes": None if self.unit_makes == self.unit_out else self.unit_makes,
            "motion": [motions.setdefault(m, len(motions)) for m in self.motion],
            "motions": list(motions),
            "weight": self.weight,
            "bundles": self.bundles,
        }

    @classmethod
    def from_data(cls, data: dict, units: Sequence[FunctionalUnit],
                  sources: Callable[[int], Provenance | None] | None = None) -> PreparedFoon:
        """The PreparedFoon that :meth:`to_data` gave, over ``units`` (in its order).

        ``units`` may be a :class:`LazyUnits` (a parse cache hit: the search needs its
        units' numbers, not the units), with ``sources`` saying where each was written
        until they are read. Call :meth:`keep_for` to tie it to an index. Data of the
        wrong shape raises (TypeError, ValueError, KeyError, IndexError), which makes a
        cache entry a miss.
        """
        p = cls.__new__(cls)
        p._index = None
        p.lock = threading.RLock()
        p._index_version = None
        p.version = 0
        p._reset()
        p.identities, p._shown, p.ids = _objects_from(data.pop("views"))  # each part goes once
        n_views = len(p.identities)
        p._by_label = None  # made on first use: a goal given as JSON needs none
        n_units = len(units)
        p.producers = rows_below(data.pop("producers"), n_units, list)
        p.unit_in, p.unit_out = (rows_below(data.pop(f), n_views) for f in ("unit_in", "unit_out"))
        makes = data.pop("unit_makes")
        p.unit_makes = list(p.unit_out) if makes is None else rows_below(makes, n_views)
        motions = [*all_of(data.pop("motions"), str), ""]  # [-1]: no motion
        p.motion = list(map(motions.__getitem__,
                            all_below(data.pop("motion"), len(motions), offset=1)))
        (p.weight,) = rows_below([data.pop("weight")], INF, list)
        p.bundles = _bundles_from(data.pop("bundles"))
        p.units = units
        p._sources = sources
        if len(p.producers) != n_views or not all(
                len(x) == n_units for x in (p.unit_in, p.unit_out, p.unit_makes, p.weight,
                                            p.bundles, p.motion)):
            raise ValueError("not the prepared form of these units")
        return p

    def keep_for(self, index: UniversalIndex) -> None:
        """Let the next ``PreparedFoon(index)`` take this one's structures (built already)."""
        _SAVED[index] = (index.version, self)

    def _adopt(self, other: PreparedFoon) -> None:
        for name in ("ids", "identities", "_shown", "producers", "_by_label", "units",
                     "unit_in", "unit_out", "unit_makes", "motion", "weight", "bundles",
                     "_node_memo", "_states_memo", "_object_facts"):
            setattr(self, name, getattr(other, name))
        self.version += 1

    @property
    def index(self) -> UniversalIndex | None:
        """The index this follows; on a parse cache hit, read from the entry on first use."""
        if isinstance(self.units, LazyUnits):
            self._read_units()
        return self._index

    def _read_units(self) -> None:
        index = self.units.index()  # its units are the ones numbered here, in this order
        self.units = self.units.units()
        self._index, self._index_version = index, index.version
        self._sources = None
        self._caches = {}  # presenters read provenance from the index from now on

    @property
    def by_label(self) -> dict[str, list[int]]:
        """Label -> numbers of the objects with it, in number order."""
        if self._by_label is None:
            by_label: dict[str, list[int]] = {}
            for n, ident in enumerate(self.identities):
                hit = by_label.get(ident.label)
                if hit is None:
                    by_label[ident.label] = [n]
                else:
                    hit.append(n)
            self._by_label = by_label
        return self._by_label

    def sources(self) -> Callable[[int], Provenance | None]:
        """Where each unit (by number, in this numbering) was written: its first copy."""
        if self._sources is not None:
            return self._sources
        index, units = self._index, self.units
        return lambda u: first_copy(index, units[u])

    # --- building -------------------------------------------------------------
    def _reset(self) -> None:
        self.ids: dict[Identity, int] = {}  # identity -> object number
        self.identities: list[Identity] = []  # object number -> identity
        # Object number -> what its view shows (the first node seen with the identity).
        self._shown: list[tuple[tuple[str, ...], tuple[str, ...]]] = []
        self.producers: list[list[int]] = []  # object -> units making it, universal order
        self._by_label: dict[str, list[int]] | None = None  # see by_label: made on first use
        self.units: list[FunctionalUnit] = []
        self.unit_in: list[tuple[int, ...]] = []
        self.unit_out: list[tuple[int, ...]] = []
        self.unit_makes: list[tuple[int, ...]] = []  # outputs this unit counts as producing
        self.motion: list[str] = []
        self.weight: list[int] = []  # gbfs-inputs: inputs, ingredients counted one by one
        # Per unit, (input position, its label) of inputs that hold one ingredient X beside
        # another input X in [that label]: left out when the label is a utensil.
        self.bundles: list[tuple[tuple[int, str], ...]] = []
        # id(node) -> its object number; self.units hold the nodes, so no id is reused.
        self._node_memo: dict[int, int] = {}
        self._states_memo: dict = {}  # see states_part
        self._object_facts: tuple[list[int], list[bool], list[bool]] = ([], [], [])
        self._sources: Callable[[int], Provenance | None] | None = None  # see from_data
        self._caches: dict = {}
        self._by_kitchen: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
        self.version += 1

    def _object(self, o: ObjectNode) -> int:
        """The number of a node not in the memo yet (its unit is kept already)."""
        as_set, ingredients, container, shown = states_part(o.states, self._states_memo)
        ident = _new(Identity, (o.label, as_set, ingredients, container))
        new = len(self.identities)
        n = self.ids.setdefault(ident, new)  # an identity is hashed once
        if n == new:
            self.identities.append(ident)
            self._shown.append(shown)
            self._note(ident)
            self.producers.append([])
            by_label = self._by_label
            if by_label is not None:  # else made on first use, this one too
                same = by_label.get(o.label)
                if same is None:
                    by_label[o.label] = [n]
                else:
                    same.append(n)
        self._node_memo[id(o)] = n
        return n

    def _note(self, ident: Identity) -> None:
        """Keep what the units' rows need of a new object: its weight (its ingredients
        counted one by one, or 1), whether it has one ingredient (a bundle may hold it),
        and whether a unit that makes it counts as its producer."""
        weight_of, single_of, made_of = self._object_facts
        n_ing = len(ident.ingredients)
        weight_of.append(n_ing or 1)
        single_of.append(n_ing == 1)
        made_of.append(has_identity_beyond_label(ident))

    def _facts(self) -> tuple[list[int], list[bool], list[bool]]:
        """:meth:`_note`'s lists, for every object (those read back are noted now)."""
        for ident in self.identities[len(self._object_facts[0]):]:
            self._note(ident)
        return self._object_facts

    def _append(self, units: Iterable[FunctionalUnit]) -> int:
        # Many small objects and no cycles: the cyclic GC would only rescan them.
        with paused_gc():
            return self._append_units(units)

    def _append_units(self, units: Iterable[FunctionalUnit]) -> int:
        memo_get = self._node_memo.get
        obj = self._object
        identities, producers = self.identities, self.producers
        unit_in, unit_out, unit_makes = self.unit_in, self.unit_out, self.unit_makes
        motion, weights, all_bundles = self.motion, self.weight, self.bundles
        keep = self.units.append
        start = len(self.units)
        weight_of, single_of, made_of = self._facts()
        for j, u in enumerate(units, start):
            keep(u)
            ins = tuple([n if (n := memo_get(id(o))) is not None else obj(o) for o in u.inputs])
            outs = tuple([n if (n := memo_get(id(o))) is not None else obj(o)
                          for o in u.outputs])
            weights.append(sum(map(weight_of.__getitem__, ins)))
            all_bundles.append(_bundles(ins, identities) if any(map(single_of.__getitem__, ins))
                               else ())
            if len(outs) == 1:
                makes = outs if made_of[outs[0]] else ()
            else:
                makes = tuple(dict.fromkeys([o for o in outs if made_of[o]]))
            for o in makes:
                producers[o].append(j)
            unit_in.append(ins)
            unit_out.append(outs)
            unit_makes.append(makes)
            motion.append(u.motion.label if u.motion is not None else "")
        added = len(unit_in) - start
        if added:
            self.version += 1
            self._caches = {}
            self._by_kitchen = weakref.WeakKeyDictionary()
        return added

    def add(self, unit: FunctionalUnit) -> None:
        """Append one unit (for a PreparedFoon built from a list rather than an index)."""
        self._append((unit,))

    def sync(self) -> bool:
        """Catch up with the index; True when something changed.

        An index with a ``version`` counter (bumped by every add and remove) is checked in
        O(1); otherwise the units are compared by identity, O(units) but in C.
        """
        if isinstance(self.units, LazyUnits):
            return False  # its index is not read yet, so nothing can have changed it
        index = self._index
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
            if len(self._caches) > 64:  # keys made from short-lived tables: start again
                self._caches.clear()
            hit = self._caches[key] = build()
        return hit

    def kitchen_cache(self, kitchen: Kitchen, key, build):
        """Like :meth:`cache`, for values that also depend on a kitchen; they go with it."""
        per = self._by_kitchen.get(kitchen)
        if per is None:
            per = self._by_kitchen[kitchen] = {}
        hit = per.get(key)
        if hit is None:
            hit = per[key] = build()
        return hit

    def kitchen_objects(self, kitchen: Kitchen) -> frozenset[int]:
        """Numbers of the FOON objects that the kitchen holds."""
        def build() -> frozenset[int]:
            found = set(map(self.ids.get, kitchen.identities))
            found.discard(None)
            return frozenset(found)

        return self.kitchen_cache(kitchen, "objects", build)

    def queued(self, utensils: frozenset[str]) -> list[tuple[int, ...]]:
        """:func:`queued_inputs` for these utensils, indexed by unit number."""
        return self.cache(("queued", utensils), lambda: queued_inputs(self, utensils))

    def lookup(self, ident: Identity) -> int | None:
        return self.ids.get(ident)

    def __len__(self) -> int:
        return len(self.units)


def first_copy(index: UniversalIndex | None, unit: FunctionalUnit) -> Provenance | None:
    """Where ``unit`` was first written: the first of its copies in ``index``."""
    return first_of(unit, index.provenance(unit) if index is not None else unit.provenance)


def first_of(unit: FunctionalUnit, copies: Sequence[Provenance]) -> Provenance | None:
    """The first of ``copies`` (a unit's, in an index), or else the unit's own first."""
    return copies[0] if copies else (unit.provenance[0] if unit.provenance else None)


class LazyUnits(Sequence):
    """The units of a parse cache hit: counted at once, read from the entry on first use
    (a search needs their numbers, and the few it presents are read then)."""

    def __init__(self, count: int, read: Callable[[], UniversalIndex]) -> None:
        self._count = count
        self._read: Callable[[], UniversalIndex] | None = read
        self._index: UniversalIndex | None = None
        self._units: list[FunctionalUnit] | None = None

    def index(self) -> UniversalIndex:
        """The index of these units (read once; it holds ``count`` units, in this order)."""
        if self._index is None:
            index = self._read()
            if len(index) != self._count:
                raise ValueError("the entry's units are not the ones it numbers")
            self._index, self._read = index, None
        return self._index

    def units(self) -> list[FunctionalUnit]:
        if self._units is None:
            self._units = list(self.index())
        return self._units

    def __len__(self) -> int:
        return self._count

    def __getitem__(self, i):
        return self.units()[i]

    def __iter__(self):
        return iter(self.units())


def queued_inputs(prepared: PreparedFoon, utensils: frozenset[str]) -> list[tuple[int, ...]]:
    """Per unit, the inputs that search must still find (the utensil exception applied).

    A utensil input holding exactly one ingredient X is not queued when another input
    of the unit is X in that utensil: only X is queued (the bowl comes with it).
    """
    out = []
    for ins, bundles in zip(prepared.unit_in, prepared.bundles):
        if bundles:
            skip = {k for k, label in bundles if label in utensils}
            if skip:
                ins = tuple(o for k, o in enumerate(ins) if k not in skip)
        out.append(ins)
    return out
