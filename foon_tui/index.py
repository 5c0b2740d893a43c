"""The universal FOON in memory: deduplicated units with O(1) add and remove.

Units are keyed by identity (:attr:`FunctionalUnit.key`). A unit seen in several
files is stored once, with the provenance of every copy. The index answers the
lookups the search and the TUI need: producers and consumers of an object, and
the vocabulary (labels, states, motions) with counts.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Iterable, Iterator

from .model import (
    Dialect,
    FunctionalUnit,
    ObjectKey,
    ObjectNode,
    Provenance,
    Subgraph,
    UnitKey,
)


@dataclass(frozen=True, slots=True)
class AddResult:
    added: bool  # False when an identical unit was already there
    unit: FunctionalUnit  # the stored unit (the first copy seen)
    provenance: tuple[Provenance, ...]  # every known copy, the first one first


@dataclass(frozen=True, slots=True)
class Stats:
    units: int
    objects: int
    motions: int
    labels: int
    states: int


class UniversalIndex:
    def __init__(self, units: Iterable[FunctionalUnit] = ()) -> None:
        self._units: dict[UnitKey, FunctionalUnit] = {}
        self._prov: dict[UnitKey, list[Provenance]] = {}
        self._by_file: dict[str, dict[UnitKey, None]] = {}
        self._producers: dict[ObjectKey, dict[UnitKey, None]] = {}
        self._consumers: dict[ObjectKey, dict[UnitKey, None]] = {}
        self._objects: dict[ObjectKey, ObjectNode] = {}
        self._object_refs: Counter[ObjectKey] = Counter()
        self.labels: Counter[str] = Counter()
        self.states: Counter[str] = Counter()
        self.motions: Counter[str] = Counter()
        for u in units:
            self.add(u)

    # --- mutation ----------------------------------------------------------
    def add(self, unit: FunctionalUnit) -> AddResult:
        """Add one unit; O(1) expected in the number of units already stored."""
        key = unit.key
        prov = self._prov.get(key)
        if prov is not None:
            for p in unit.provenance:
                if p not in prov:
                    prov.append(p)
                    if p.file is not None:
                        self._by_file.setdefault(p.file, {})[key] = None
            return AddResult(False, self._units[key], tuple(prov))
        self._units[key] = unit
        self._prov[key] = list(unit.provenance)
        for p in unit.provenance:
            if p.file is not None:
                self._by_file.setdefault(p.file, {})[key] = None
        self._count(unit, +1)
        return AddResult(True, unit, tuple(unit.provenance))

    def remove(self, unit: FunctionalUnit | UnitKey, provenance: Provenance | None = None) -> bool:
        """Drop one copy (``provenance``) or the whole unit; the unit goes once no copy is left."""
        key = unit if isinstance(unit, tuple) else unit.key
        prov = self._prov.get(key)
        if prov is None:
            return False
        gone = [p for p in prov if provenance is None or p == provenance]
        if not gone:
            return False
        for p in gone:
            prov.remove(p)
            if p.file is not None and not any(q.file == p.file for q in prov):
                self._by_file.get(p.file, {}).pop(key, None)
        if not prov:
            stored = self._units.pop(key)
            del self._prov[key]
            self._count(stored, -1)
        return True

    def remove_file(self, file: str) -> int:
        """Drop every copy that came from ``file`` (before re-adding its new contents)."""
        keys = list(self._by_file.pop(file, {}))
        for key in keys:
            for p in [p for p in self._prov.get(key, []) if p.file == file]:
                self.remove(key, p)
        return len(keys)

    def _count(self, unit: FunctionalUnit, sign: int) -> None:
        key = unit.key
        if unit.motion is not None:
            self._bump(self.motions, unit.motion.label, sign)
        for objs, links in ((unit.inputs, self._consumers), (unit.outputs, self._producers)):
            for o in objs:
                ok = o.key
                if sign > 0:
                    links.setdefault(ok, {})[key] = None
                    if ok not in self._objects:
                        self._objects[ok] = o
                else:
                    bucket = links.get(ok)
                    if bucket is not None:
                        bucket.pop(key, None)
                        if not bucket:
                            del links[ok]
                self._object_refs[ok] += sign
                if self._object_refs[ok] <= 0:
                    del self._object_refs[ok]
                    self._objects.pop(ok, None)
                self._bump(self.labels, o.label, sign)
                for s in o.states:
                    self._bump(self.states, s.label, sign)

    @staticmethod
    def _bump(counter: Counter[str], label: str, sign: int) -> None:
        counter[label] += sign
        if counter[label] <= 0:
            del counter[label]

    # --- lookups -----------------------------------------------------------
    def __len__(self) -> int:
        return len(self._units)

    def __iter__(self) -> Iterator[FunctionalUnit]:
        return iter(self._units.values())

    def __contains__(self, unit: FunctionalUnit | UnitKey) -> bool:
        key = unit if isinstance(unit, tuple) else unit.key
        return key in self._units

    def get(self, unit: FunctionalUnit | UnitKey) -> FunctionalUnit | None:
        key = unit if isinstance(unit, tuple) else unit.key
        return self._units.get(key)

    def provenance(self, unit: FunctionalUnit | UnitKey) -> tuple[Provenance, ...]:
        key = unit if isinstance(unit, tuple) else unit.key
        return tuple(self._prov.get(key, ()))

    def units(self) -> list[FunctionalUnit]:
        """Units in insertion order, each with the provenance of all its copies."""
        return [u.model_copy(update={"provenance": tuple(self._prov[k])})
                for k, u in self._units.items()]

    def producers(self, obj: ObjectNode | ObjectKey) -> list[FunctionalUnit]:
        key = obj if isinstance(obj, tuple) else obj.key
        return [self._units[k] for k in self._producers.get(key, ())]

    def consumers(self, obj: ObjectNode | ObjectKey) -> list[FunctionalUnit]:
        key = obj if isinstance(obj, tuple) else obj.key
        return [self._units[k] for k in self._consumers.get(key, ())]

    def objects(self) -> list[ObjectNode]:
        """One representative per distinct object, in first-seen order."""
        return list(self._objects.values())

    def object_count(self, obj: ObjectNode | ObjectKey) -> int:
        key = obj if isinstance(obj, tuple) else obj.key
        return self._object_refs.get(key, 0)

    def stats(self) -> Stats:
        return Stats(
            units=len(self._units),
            objects=len(self._objects),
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
    if not u.provenance:
        return ("", 0)
    return min((p.file or "", p.line or 0) for p in u.provenance)
