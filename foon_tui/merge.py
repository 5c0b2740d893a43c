"""Merge subgraphs and universal FOONs into one universal FOON.

The result depends only on the set of input files, not on their order: files
are read in path order, units are deduplicated by identity, and the output is
ordered by each unit's first source (file, line). Every copy's source is kept as
``# Provenance:`` lines, which the reader turns back into provenance, so merging
the output again gives the same bytes.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from .files import load
from .index import UniversalIndex
from .model import Dialect, FunctionalUnit, Header, Motion, ObjectNode, State, Subgraph
from .parse import ParseResult

MERGED_HEADER = Header(
    text="# Universal FOON merged by foon-tui; '# Provenance:' lines name each unit's sources",
)


@dataclass(frozen=True)
class MergeStats:
    files: int
    units_read: int
    duplicates: int
    units: int
    objects: int
    motions: int
    files_with_errors: int

    def lines(self) -> list[str]:
        return [
            f"files read:      {self.files}",
            f"units read:      {self.units_read}",
            f"duplicates:      {self.duplicates}",
            f"units written:   {self.units}",
            f"objects:         {self.objects}",
            f"motions:         {self.motions}",
        ]


@dataclass
class MergeResult:
    index: UniversalIndex
    results: list[ParseResult]
    missing: list[str]
    stats: MergeStats


def merge_paths(paths: Iterable[str | Path]) -> MergeResult:
    index, results, missing = load(paths)
    read = sum(len(r.subgraph.units) for r in results)
    st = index.stats()
    stats = MergeStats(
        files=len(results),
        units_read=read,
        duplicates=read - len(index),
        units=len(index),
        objects=st.objects,
        motions=st.motions,
        files_with_errors=sum(1 for r in results if not r.ok),
    )
    return MergeResult(index, results, missing, stats)


def merged_subgraph(index: UniversalIndex, dialect: Dialect = "unindexed") -> Subgraph:
    sub = index.to_subgraph(dialect, provenance=True, headers=(MERGED_HEADER,))
    if dialect == "indexed":
        sub = renumber(sub)
    return sub


def renumber(sub: Subgraph) -> Subgraph:
    """Give objects, states and motions one id per label across the whole file.

    Ids in subgraphs are local to each annotator's file; a merged indexed FOON
    needs them consistent. Ids follow first appearance, so the result is stable.
    """
    ids: dict[str, dict[str, int]] = {"O": {}, "S": {}, "M": {}}

    def ident(kind: str, label: str) -> int:
        table = ids[kind]
        return table.setdefault(label, len(table))

    def state(s: State) -> State:
        return s.model_copy(update={"id": ident("S", s.label), "raw": None})

    def obj(o: ObjectNode) -> ObjectNode:
        return o.model_copy(update={
            "id": ident("O", o.label),
            "motion_flag": bool(o.motion_flag),
            "states": tuple(state(s) for s in o.states),
            "raw": None,
        })

    def motion(m: Motion | None) -> Motion | None:
        return None if m is None else m.model_copy(update={"id": ident("M", m.label), "raw": None})

    units = tuple(
        FunctionalUnit(
            inputs=tuple(obj(o) for o in u.inputs),
            motion=motion(u.motion),
            outputs=tuple(obj(o) for o in u.outputs),
            provenance=u.provenance,
        )
        for u in sub.units
    )
    return sub.model_copy(update={"units": units, "dialect": "indexed"})
