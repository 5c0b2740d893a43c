"""Units as one graph: shared object vertices, one motion vertex per unit, edges.

Object vertices are shared by FOON identity (:attr:`ObjectNode.key`: label and states
as written), the way a FOON drawing shows one circle per object. A motion vertex is
one functional unit; its edges come from its inputs and go to its outputs. Every
attribute a format may want (ids, states, ingredients, container, times, success
rates, provenance) is collected here once.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from ..model import FunctionalUnit, ObjectKey, ObjectNode, Provenance, State, state_text
from ..search.identity import Identity, view_of


@dataclass(slots=True)
class ObjectVertex:
    id: str
    label: str
    states: list[str]  # as written in the file
    node_states: tuple[State, ...]
    plain_states: list[str]  # the search view: plain states, ingredients, container
    ingredients: list[str]
    container: str | None
    identity: Identity
    object_ids: list[int] = field(default_factory=list)  # O<id>s of the indexed dialect
    files: list[str] = field(default_factory=list)
    moved: bool = False  # moves in at least one unit
    goal: bool = False


@dataclass(slots=True)
class Span:
    start: str
    end: str
    start_seconds: float | None
    end_seconds: float | None


@dataclass(slots=True)
class MotionVertex:
    id: str
    number: int  # 1-based, in the order the units were given
    label: str
    motion_id: int | None
    composite: bool
    spans: list[Span]
    success_rate: float | None
    provenance: list[Provenance]
    unit: FunctionalUnit

    def time_text(self) -> str:
        """``1:10-1:11`` (several spans joined by ``, ``), or '' when none is known."""
        return ", ".join(f"{s.start}-{s.end}" if s.end != s.start else s.start
                         for s in self.spans)


@dataclass(slots=True)
class Edge:
    source: str
    target: str
    role: str  # "input" (object -> motion) or "output" (motion -> object)
    position: int  # the object's place among the unit's inputs or outputs
    moved: bool | None  # the indexed dialect's motion flag for this slot


@dataclass
class FoonGraph:
    objects: dict[ObjectKey, ObjectVertex]
    motions: list[MotionVertex]
    edges: list[Edge]

    def files(self) -> list[str]:
        """Source files in the order first seen."""
        seen: dict[str, None] = {}
        for m in self.motions:
            for p in m.provenance:
                if p.file:
                    seen.setdefault(p.file, None)
        return list(seen)


def build(units: Iterable[FunctionalUnit], *, goals: Iterable[Identity] = (),
          rates: Mapping[str, float] | None = None) -> FoonGraph:
    """The graph of ``units`` (each with the provenance of all its copies).

    ``goals`` are search identities to highlight; without any, the objects marked ``!``
    in the file are the goals.
    """
    goal_set = frozenset(goals)
    rates = rates or {}
    objects: dict[ObjectKey, ObjectVertex] = {}
    motions: list[MotionVertex] = []
    edges: list[Edge] = []

    def vertex(o: ObjectNode, files: list[str]) -> ObjectVertex:
        v = objects.get(o.key)
        if v is None:
            view = view_of(o)
            v = objects[o.key] = ObjectVertex(
                id=f"o{len(objects) + 1}", label=o.label,
                states=[state_text(s) for s in o.states], node_states=o.states,
                plain_states=list(view.states),
                ingredients=list(view.ingredients), container=view.identity.container,
                identity=view.identity)
            v.goal = view.identity in goal_set if goal_set else o.marked
        elif not goal_set and o.marked:
            v.goal = True
        if o.id is not None and o.id not in v.object_ids:
            v.object_ids.append(o.id)
        for f in files:
            if f not in v.files:
                v.files.append(f)
        return v

    for n, u in enumerate(units, 1):
        files = list(dict.fromkeys(p.file for p in u.provenance if p.file))
        m = u.motion
        label = m.label if m is not None else ""
        mv = MotionVertex(
            id=f"m{n}", number=n, label=label, motion_id=m.id if m else None,
            composite=bool(m and m.composite),
            spans=[Span(s.start.text, s.end.text, s.start.seconds, s.end.seconds)
                   for s in (m.spans if m else ())],
            success_rate=rates.get(label), provenance=list(u.provenance), unit=u)
        motions.append(mv)
        for k, o in enumerate(u.inputs):
            v = vertex(o, files)
            v.moved = v.moved or bool(o.motion_flag)
            edges.append(Edge(v.id, mv.id, "input", k, o.motion_flag))
        for k, o in enumerate(u.outputs):
            v = vertex(o, files)
            v.moved = v.moved or bool(o.motion_flag)
            edges.append(Edge(mv.id, v.id, "output", k, o.motion_flag))
    return FoonGraph(objects, motions, edges)
