"""Graphviz source for a FOON, in the FOON papers' conventions.

Objects are ellipses (label in bold, then plain states, container and contents);
motions are boxes (motion label and time span); edges run from the inputs to the
motion and from the motion to the outputs. An object that moves in a unit (the
indexed dialect's flag 1) has a bold edge to or from that motion and a double border;
the goal is filled gold with a thick border. ``clusters=True`` boxes each source
file's motions (and the objects only that file uses).

Labels are untrusted text: they go into HTML-like labels with every character
escaped (``&<>"'`` as entities, backslashes doubled so that Graphviz's ``\\N``-style
escapes stay text, control characters dropped), and vertex names are
our own ids, so nothing in a file can end a string, add attributes or name a file
for Graphviz to read.
"""

from __future__ import annotations

import html
import re

from .graph import FoonGraph, MotionVertex, ObjectVertex

_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


def escape(text: str) -> str:
    """Text for an HTML-like Graphviz label: entities for markup, no control characters."""
    clean = html.escape(_CONTROL.sub("", text.replace("\t", " ").replace("\n", " ")), quote=True)
    return clean.replace("\\", "\\\\")  # Graphviz expands \N, \G ... even in HTML labels


def _quoted(text: str) -> str:
    """A DOT double-quoted string (for cluster titles): quotes and backslashes escaped."""
    clean = _CONTROL.sub("", text.replace("\t", " ").replace("\n", " "))
    return '"' + clean.replace("\\", "\\\\").replace('"', '\\"') + '"'


def object_label(v: ObjectVertex) -> str:
    """Label in bold, the plain states on one line, then one line per relation
    (``in bowl``, ``contains salt, pepper``), all as written in the file."""
    rows = [f"<B>{escape(v.label)}</B>"]
    plain = [s.label for s in v.node_states if s.related is None and s.ingredients is None]
    if plain:
        rows.append(escape(", ".join(plain)))
    for s in v.node_states:
        items = s.related if s.related is not None else s.ingredients
        if items is not None:
            rows.append(f"<I>{escape(s.label)}</I> {escape(', '.join(items))}")
    return "<" + "<BR/>".join(rows) + ">"


def motion_label(m: MotionVertex) -> str:
    rows = [f"<B>{escape(m.label + ('*' if m.composite else ''))}</B>"]
    time = m.time_text()
    if time:
        rows.append(escape(time))
    if m.success_rate is not None:
        rows.append(f"<FONT POINT-SIZE=\"9\">p={m.success_rate:.2f}</FONT>")
    return "<" + "<BR/>".join(rows) + ">"


def _object_line(v: ObjectVertex) -> str:
    attrs = [f"label={object_label(v)}"]
    if v.goal:
        attrs += ['style="filled,bold"', 'fillcolor="gold"', "penwidth=3"]
    if v.moved:
        attrs.append("peripheries=2")
    return f"  {v.id} [{', '.join(attrs)}];"


def _motion_line(m: MotionVertex) -> str:
    return f"  {m.id} [label={motion_label(m)}];"


def to_dot(graph: FoonGraph, *, title: str = "FOON", clusters: bool = False) -> str:
    out = [
        "digraph foon {",
        f"  graph [rankdir=TB, label={_quoted(title)}, labelloc=t, fontname=\"Helvetica\"];",
        ('  node [shape=ellipse, fontname="Helvetica", fontsize=11, style=filled, '
         'fillcolor="#e8f1fb", color="#2b5d8a"];'),
        '  edge [color="#555555", arrowsize=0.7];',
    ]
    objects = list(graph.objects.values())
    motion_style = ('    node [shape=box, style="rounded,filled", fillcolor="#fde9d9", '
                    'color="#a0461b"];')
    if clusters:
        files = graph.files()
        by_file = {f: [] for f in files}
        loose = []
        for m in graph.motions:
            first = next((p.file for p in m.provenance if p.file), None)
            by_file.get(first, loose).append(m)
        placed = set()
        for n, f in enumerate(files):
            own = [v for v in objects if v.files == [f]]
            placed.update(v.id for v in own)
            out.append(f"  subgraph cluster_{n} {{")
            out.append(f"    label={_quoted(f)}; style=dashed; color=\"#888888\";")
            out += ["  " + _object_line(v) for v in own]
            out.append(motion_style)
            out += ["  " + _motion_line(m) for m in by_file[f]]
            out.append("  }")
        out += [_object_line(v) for v in objects if v.id not in placed]
        if loose:
            out.append("  {")
            out.append(motion_style)
            out += ["  " + _motion_line(m) for m in loose]
            out.append("  }")
    else:
        out += [_object_line(v) for v in objects]
        out.append("  {")
        out.append(motion_style)
        out += ["  " + _motion_line(m) for m in graph.motions]
        out.append("  }")
    for e in graph.edges:
        attrs = ['penwidth=2.2', 'color="#1f1f1f"'] if e.moved else []
        out.append(f"  {e.source} -> {e.target}" + (f" [{', '.join(attrs)}]" if attrs else "")
                   + ";")
    out.append("}")
    return "\n".join(out) + "\n"
