"""The universal FOON in memory: deduplicated units with O(1) add and remove.

Units are keyed by identity (:attr:`FunctionalUnit.key`). A unit seen in several
files is stored once, with the provenance of every copy. The index answers the
lookups the search and the TUI need: producers and consumers of an object, and
the vocabulary (labels, states, motions) with counts.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Iterator

from .errors import paused_gc
from .model import (
    Dialect,
    FunctionalUnit,
    ObjectKey,
    ObjectNode,
    Provenance,
    Subgraph,
    UnitKey,
    unit_key,
)
from .records import FrozenRecord, _set


class AddResult:
    """What :meth:`UniversalIndex.add` did: ``added`` is False for a duplicate."""

    __slots__ = ("_copies", "added", "unit")

    def __init__(self, added: bool, unit: FunctionalUnit, copies) -> None:
        self.added = added  # False when an identical unit was already there
        self.unit = unit  # the stored unit (the first copy seen)
        self._copies = copies

    @property
    def provenance(self) -> tuple[Provenance, ...]:
        """Every known copy, the first one first (made on demand: O(copies))."""
        return tuple(self._copies)


class Stats(FrozenRecord):
    FIELDS = ("units", "objects", "motions", "labels", "states")
    __slots__ = FIELDS

    def __init__(self, units: int, objects: int, motions: int, labels: int,
                 states: int) -> None:
        _set(self, "units", units)
        _set(self, "objects", objects)
        _set(self, "motions", motions)
        _set(self, "labels", labels)
        _set(self, "states", states)


class _Lookups:
    """Producers, consumers, distinct objects and vocabulary counts of a set of units."""

    def __init__(self) -> None:
        self.producers: dict[ObjectKey, dict[UnitKey, None]] = {}
        self.consumers: dict[ObjectKey, dict[UnitKey, None]] = {}
        self.objects: dict[ObjectKey, ObjectNode] = {}
        self.refs: dict[ObjectKey, int] = {}
        self.labels: Counter[str] = Counter()
        self.states: Counter[str] = Counter()
        self.motions: Counter[str] = Counter()

    def count(self, key: UnitKey, unit: FunctionalUnit, sign: int) -> None:
        if unit.motion is not None:
            _bump(self.motions, unit.motion.label, sign)
        for objs, links in ((unit.inputs, self.consumers), (unit.outputs, self.producers)):
            for o in objs:
                ok = o.key
                if sign > 0:
                    links.setdefault(ok, {})[key] = None
                    n = self.refs.get(ok, 0)
                    if n == 0:
                        self.objects[ok] = o
                    self.refs[ok] = n + 1
                else:
                    bucket = links.get(ok)
                    if bucket is not None:
                        bucket.pop(key, None)
                        if not bucket:
                            del links[ok]
                    self.refs[ok] -= 1
                    if self.refs[ok] <= 0:
                        del self.refs[ok]
                        del self.objects[ok]
                _bump(self.labels, o.label, sign)
                for st in o.states:
                    _bump(self.states, st.label, sign)


def _bump(counter: Counter[str], label: str, sign: int) -> None:
    n = counter[label] + sign
    if n > 0:
        counter[label] = n
    else:
        del counter[label]


class _Copies:
    """A stored unit whose copies are not just its own provenance (a duplicate was added,
    a copy removed, or it came with several): its first copy and the ordered set of all."""

    __slots__ = ("copies", "unit")

    def __init__(self, unit: FunctionalUnit, copies: Iterable[Provenance]) -> None:
        self.unit = unit
        self.copies: dict[Provenance, None] = dict.fromkeys(copies)


def _unit_of(v: FunctionalUnit | _Copies) -> FunctionalUnit:
    return v.unit if type(v) is _Copies else v


def _copies(v: FunctionalUnit | _Copies) -> dict[Provenance, None] | tuple[Provenance, ...]:
    return v.copies if type(v) is _Copies else v.provenance


class UniversalIndex:
    def __init__(self, units: Iterable[FunctionalUnit] = ()) -> None:
        # Key -> the stored unit. Its copies are its own provenance, so nearly every unit
        # is stored as it is: one table, one hash of its key; the others are wrapped in a
        # _Copies (counted, so that iterating an index without any unwraps nothing).
        self._units: dict[UnitKey, FunctionalUnit | _Copies] = {}
        self._wrapped = 0
        # File -> keys of its units; None after a bulk load until something needs it (a
        # merge or a search never does): see _files.
        self._by_file: dict[str, dict[UnitKey, None]] | None = {}
        # Built on the first lookup, then kept up to date by add/remove: loading a
        # FOON to merge it never pays for them.
        self._lookups: _Lookups | None = None
        # Bumped by every change, so caches built on the index (the search's) can tell
        # in O(1) whether they are stale.
        self.version = 0
        # (units, their copies) of an index made by of_distinct, until a lookup needs keys.
        self._pending: tuple[list[FunctionalUnit], list[tuple[Provenance, ...]]] | None = None
        self.extend(units)

    @classmethod
    def of_distinct(cls, units: list[FunctionalUnit],
                    copies: list[tuple[Provenance, ...]]) -> UniversalIndex:
        """The index that holds ``units`` (distinct, in this order) with the provenance of
        every unit's copies, as an index writes them out (the parse cache).

        Nothing is keyed until something needs a key: iterating, counting and asking a
        stored unit's provenance (all that a search does) cost no identity key at all.
        """
        self = cls()
        del self._units, self._by_file  # made by __getattr__ on first need
        self._pending = (units, copies)
        return self

    def __getattr__(self, name: str):
        # Only reached when a table is missing: an of_distinct index, keyed on first need.
        pending = self.__dict__.get("_pending")
        if pending is None or name not in ("_units", "_by_file"):
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        stored: dict[UnitKey, FunctionalUnit | _Copies] = {}
        wrapped = 0
        with paused_gc():
            for unit, copies in zip(*pending):
                copies = tuple(copies)
                if copies == unit.provenance and len(copies) <= 1:
                    stored[unit.key] = unit
                else:
                    stored[unit.key] = _Copies(unit, copies)
                    wrapped += 1
        self._units, self._by_file, self._wrapped = stored, None, wrapped  # see _files
        self._pending = None
        return getattr(self, name)

    def extend(self, units: Iterable[FunctionalUnit]) -> None:
        """Add many units (bulk load: the cyclic GC is paused, nothing here makes cycles).

        The same as :meth:`add` for each, without its result; a unit key is hashed
        again by every dict it meets (tuples keep no hash), so each is looked up once.
        """
        if self._lookups is not None or self._pending is not None:
            with paused_gc():
                for u in units:
                    self.add(u)
            return
        stored = self._units
        setdefault = stored.setdefault
        n = 0
        with paused_gc():
            for u in units:
                n += 1
                key = u._key or unit_key(u)
                before = len(stored)
                have = setdefault(key, u)
                if len(stored) != before:  # a new unit
                    if len(u.provenance) > 1:
                        self._wrap(key, u)
                    continue
                known = _copies(have)
                copies = [p for p in u.provenance if p not in known]
                if copies:
                    self._copies_of(key).update(dict.fromkeys(copies))
        if n:
            self._by_file = None
        self.version += n

    # --- mutation ----------------------------------------------------------
    def add(self, unit: FunctionalUnit) -> AddResult:
        """Add one unit; O(1) expected in the number of units already stored (and copies)."""
        key = unit.key
        by_file = self._by_file  # kept up to date only once it is made
        have = self._units.get(key)
        if have is not None:
            prov = self._copies_of(key)
            for p in unit.provenance:
                if p not in prov:  # a dict used as an ordered set: O(1) for duplicates
                    prov[p] = None
                    if p.file is not None and by_file is not None:
                        by_file.setdefault(p.file, {})[key] = None
            self.version += 1
            return AddResult(False, _unit_of(have), prov)
        self.version += 1
        if len(unit.provenance) > 1:
            self._wrap(key, unit)
        else:
            self._units[key] = unit
        for p in unit.provenance:
            if p.file is not None and by_file is not None:
                by_file.setdefault(p.file, {})[key] = None
        if self._lookups is not None:
            self._lookups.count(key, unit, +1)
        return AddResult(True, unit, unit.provenance)

    def remove(self, unit: FunctionalUnit | UnitKey, provenance: Provenance | None = None) -> bool:
        """Drop one copy (``provenance``) or the whole unit; the unit goes once no copy is left."""
        key = unit if isinstance(unit, tuple) else unit.key
        if key not in self._units:
            return False
        prov = self._copies_of(key)
        if provenance is None:
            gone = list(prov)
        elif provenance in prov:
            gone = [provenance]
        else:
            return False
        self.version += 1
        for p in gone:
            del prov[p]
        for file in {p.file for p in gone if p.file is not None}:
            if not any(q.file == file for q in prov):
                self._files().get(file, {}).pop(key, None)
        self._drop_if_gone(key, prov)
        return True

    def remove_file(self, file: str) -> int:
        """Drop every copy that came from ``file`` (before re-adding its new contents)."""
        keys = list(self._files().pop(file, {}))
        for key in keys:
            if key not in self._units:
                continue
            prov = self._copies_of(key)
            for p in [p for p in prov if p.file == file]:
                del prov[p]
            self.version += 1
            self._drop_if_gone(key, prov)
        return len(keys)

    def _files(self) -> dict[str, dict[UnitKey, None]]:
        """File -> keys of its units, made from the copies on first need."""
        by_file = self._by_file
        if by_file is None:
            by_file = {}
            for key, v in self._units.items():
                for p in _copies(v):
                    if p.file is not None:
                        by_file.setdefault(p.file, {})[key] = None
            self._by_file = by_file
        return by_file

    def _copies_of(self, key: UnitKey) -> dict[Provenance, None]:
        """The ordered set of a stored unit's copies, to change: the unit is wrapped first
        if it was stored as it is."""
        v = self._units[key]
        return v.copies if type(v) is _Copies else self._wrap(key, v).copies

    def _wrap(self, key: UnitKey, unit: FunctionalUnit) -> _Copies:
        """Store ``unit`` with its copies as a set of their own (see __init__)."""
        wrapped = self._units[key] = _Copies(unit, unit.provenance)
        self._wrapped += 1
        return wrapped

    def _drop_if_gone(self, key: UnitKey, prov: dict[Provenance, None]) -> None:
        if not prov:
            v = self._units.pop(key)
            if type(v) is _Copies:
                self._wrapped -= 1
            if self._lookups is not None:
                self._lookups.count(key, _unit_of(v), -1)

    def _look(self) -> _Lookups:
        if self._lookups is None:
            lookups = _Lookups()
            for key, v in self._units.items():
                lookups.count(key, _unit_of(v), +1)
            self._lookups = lookups
        return self._lookups

    @property
    def labels(self) -> Counter[str]:
        """How often each object label occurs across the units."""
        return self._look().labels

    @property
    def states(self) -> Counter[str]:
        """How often each state label occurs across the units' objects."""
        return self._look().states

    @property
    def motions(self) -> Counter[str]:
        """How many units use each motion label."""
        return self._look().motions

    # --- lookups -----------------------------------------------------------
    def __len__(self) -> int:
        pending = self._pending
        return len(pending[0]) if pending is not None else len(self._units)

    def __iter__(self) -> Iterator[FunctionalUnit]:
        pending = self._pending
        if pending is not None:
            return iter(pending[0])
        values = self._units.values()
        return iter(values) if not self._wrapped else map(_unit_of, values)

    def __contains__(self, unit: FunctionalUnit | UnitKey) -> bool:
        key = unit if isinstance(unit, tuple) else unit.key
        return key in self._units

    def get(self, unit: FunctionalUnit | UnitKey) -> FunctionalUnit | None:
        key = unit if isinstance(unit, tuple) else unit.key
        v = self._units.get(key)
        return None if v is None else _unit_of(v)

    def provenance(self, unit: FunctionalUnit | UnitKey) -> tuple[Provenance, ...]:
        pending = self._pending
        if pending is not None and not isinstance(unit, tuple):
            at = self._pending_at().get(id(unit))
            if at is not None and pending[0][at] is unit:
                return tuple(pending[1][at])
        key = unit if isinstance(unit, tuple) else unit.key
        v = self._units.get(key)
        return () if v is None else tuple(_copies(v))

    def with_copies(self) -> Iterator[tuple[FunctionalUnit, tuple[Provenance, ...]]]:
        """Each stored unit with the provenance of every copy, in order, as
        :meth:`provenance` gives it; no key is hashed."""
        pending = self._pending
        if pending is not None:
            return zip(pending[0], map(tuple, pending[1]))
        return ((_unit_of(v), tuple(_copies(v))) for v in self._units.values())

    def _pending_at(self) -> dict[int, int]:
        """id() of each unit of an unkeyed index -> its place (the units are kept alive)."""
        at = self.__dict__.get("_at")
        if at is None:
            at = self._at = {id(u): k for k, u in enumerate(self._pending[0])}
        return at

    def units(self) -> list[FunctionalUnit]:
        """Units in insertion order, each with the provenance of all its copies."""
        values = self._units.values()
        if not self._wrapped:
            return list(values)
        out = []
        for v in values:
            if type(v) is _Copies:
                u, p = v.unit, tuple(v.copies)
                v = u if p == u.provenance else u.model_copy(update={"provenance": p})
            out.append(v)
        return out

    def producers(self, obj: ObjectNode | ObjectKey) -> list[FunctionalUnit]:
        key = obj if isinstance(obj, tuple) else obj.key
        return [_unit_of(self._units[k]) for k in self._look().producers.get(key, ())]

    def consumers(self, obj: ObjectNode | ObjectKey) -> list[FunctionalUnit]:
        key = obj if isinstance(obj, tuple) else obj.key
        return [_unit_of(self._units[k]) for k in self._look().consumers.get(key, ())]

    def objects(self) -> list[ObjectNode]:
        """One representative per distinct object, in first-seen order."""
        return list(self._look().objects.values())

    def object_count(self, obj: ObjectNode | ObjectKey) -> int:
        key = obj if isinstance(obj, tuple) else obj.key
        return self._look().refs.get(key, 0)

    def distinct(self) -> tuple[int, int]:
        """(distinct objects, distinct motion labels): what ``stats()`` counts, in one pass
        over the units' cached keys when the lookups are not built (a merge never needs them)."""
        if self._lookups is not None:
            return len(self._lookups.objects), len(self._lookups.motions)
        objects: set = set()
        add = objects.add
        motions = set()
        for u in self:
            for o in u.inputs:
                add(o.key)
            for o in u.outputs:
                add(o.key)
            if u.motion is not None:
                motions.add(u.motion.label)
        return len(objects), len(motions)

    def stats(self) -> Stats:
        return Stats(
            units=len(self),
            objects=len(self._look().objects),
            motions=len(self.motions),
            labels=len(self.labels),
            states=len(self.states),
        )

    def to_subgraph(self, dialect: Dialect = "unindexed", *, provenance: bool = True,
                    headers: tuple = ()) -> Subgraph:
        """The index as one universal FOON file, in a stable order (first copy's file and line)."""
        units = self.units()
        units.sort(key=_order_key)
        return Subgraph(dialect=dialect, headers=headers, units=tuple(units),
                        provenance_comments=provenance)


def _order_key(u: FunctionalUnit) -> tuple:
    copies = u.provenance
    if len(copies) == 1:  # nearly every unit
        p = copies[0]
        return (p.file or "", p.line or 0)
    if not copies:
        return ("", 0)
    return min((p.file or "", p.line or 0) for p in copies)
