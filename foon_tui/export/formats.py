"""One entry point for every export format: units in, bytes (or PDDL files) out."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from ..model import FunctionalUnit, KitchenItem
from ..search.identity import Identity
from . import FORMATS, RENDERED

PDDL_FILES = ("domain.pddl", "problem.pddl")


@dataclass
class Exported:
    data: bytes = b""  # every format but pddl
    files: dict[str, bytes] = field(default_factory=dict)  # pddl: domain.pddl, problem.pddl
    notes: list[str] = field(default_factory=list)  # for stderr

    def joined(self) -> bytes:
        """What goes to stdout: the data, or the PDDL files one after the other."""
        if not self.files:
            return self.data
        parts = [f";;;; {name}\n".encode() + text for name, text in self.files.items()]
        return b"\n".join(parts)


def marked_goals(units: Iterable[FunctionalUnit]) -> list[Identity]:
    """Search identities of the objects marked '!' (the indexed dialect's goal mark)."""
    from ..search.identity import identity_of

    seen: dict[Identity, None] = {}
    for u in units:
        for o in (*u.inputs, *u.outputs):
            if o.marked:
                seen.setdefault(identity_of(o), None)
    return list(seen)


def export(units: Sequence[FunctionalUnit], fmt: str, *, goals: Iterable[Identity] = (),
           rates: Mapping[str, float] | None = None, title: str = "FOON",
           clusters: bool = False, kitchen: Iterable[KitchenItem] = (),
           utensils: Iterable[str] = (), pddl_style: str = "availability",
           prune: bool = False) -> Exported:
    """``units`` (with provenance) in format ``fmt`` (one of :data:`FORMATS`)."""
    if fmt not in FORMATS:
        raise ValueError(f"unknown format {fmt!r}; choose from {', '.join(FORMATS)}")
    goals = list(goals)
    if fmt == "pddl":
        from .pddl import to_pddl

        task = to_pddl(units, kitchen, goals, utensils, style=pddl_style, prune=prune)
        skipped = len(units) - len(task.actions)
        notes = [f"pddl: {len(task.actions)} actions ({pddl_style} style)"
                 + (f"; {skipped} units left out (they make nothing"
                    + (" or cannot help make the goal)" if prune else ")") if skipped else "")]
        return Exported(files={"domain.pddl": task.domain.encode(),
                               "problem.pddl": task.problem.encode()}, notes=notes)
    from .graph import build

    graph = build(units, goals=goals, rates=rates)
    if fmt == "graphml":
        from .networks import to_graphml

        return Exported(to_graphml(graph))
    if fmt == "json-graph":
        from .networks import to_json_graph

        return Exported(to_json_graph(graph).encode())
    from .dot import to_dot

    source = to_dot(graph, title=title, clusters=clusters)
    if fmt in RENDERED:
        from .render import render

        return Exported(render(source, fmt))
    return Exported(source.encode())


EXTENSIONS = {"dot": ".dot", "svg": ".svg", "png": ".png", "pdf": ".pdf",
              "graphml": ".graphml", "json-graph": ".json"}


def save_new(exported: Exported, folder, stem: str, fmt: str) -> list:
    """Write ``exported`` under ``folder`` as ``stem.<ext>`` (pddl: a ``stem-pddl/`` folder),
    never over an existing file: ``stem-2``, ``stem-3``... Returns the paths written."""
    import os
    from pathlib import Path

    from ..atomic import write_atomic

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    suffix = "-pddl" if fmt == "pddl" else EXTENSIONS[fmt]
    n = 1
    while True:
        target = folder / f"{stem}{'' if n == 1 else f'-{n}'}{suffix}"
        if not os.path.lexists(target):
            break
        n += 1
    if fmt != "pddl":
        write_atomic(target, exported.data)
        return [target]
    target.mkdir()
    written = []
    for name, data in exported.files.items():
        write_atomic(target / name, data)
        written.append(target / name)
    return written
