"""The unit editor's draft: form fields -> FOON lines -> a checked unit.

The editor never builds a unit by hand. It writes the fields as the lines of the
file's dialect (ids from :class:`~foon_tui.annotate.document.IdAllocator`), parses them
with the core parser, puts the unit in its place in the file and validates the
whole file with :func:`foon_tui.validate.validate`. So the editor shows exactly
what ``foon validate`` would say about the file once the unit is saved, and what
is saved is exactly what was checked: a typed line keeps its text (the writer
keeps a node's ``raw`` line while it says the same thing).

Unchanged nodes of the unit being edited keep their original line byte for byte.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from ..diagnostics import Diagnostic
from ..model import Dialect, FunctionalUnit, ObjectNode, State, Subgraph
from ..parse import ParseResult, parse_text
from ..times import is_assumed
from ..write import render_object_line, render_state, write_text

Side = Literal["in", "out"]
# Files larger than this are checked one unit at a time while typing (see check_draft).
FULL_CHECK_LIMIT = 600


@dataclass
class StateDraft:
    label: str = ""
    relation: str = ""  # "", "[bowl]", "[a,b]" or "{salt,pepper}" as typed
    like: State | None = None


@dataclass
class ObjectDraft:
    label: str = ""
    moved: bool = False
    states: list[StateDraft] = field(default_factory=list)
    like: ObjectNode | None = None

    def copy(self) -> ObjectDraft:
        return ObjectDraft(self.label, self.moved,
                           [StateDraft(s.label, s.relation, s.like) for s in self.states],
                           self.like)

    @property
    def blank(self) -> bool:
        return not self.label.strip() and all(
            not s.label.strip() and not s.relation.strip() for s in self.states)


@dataclass
class UnitDraft:
    inputs: list[ObjectDraft] = field(default_factory=list)
    motion: str = ""  # the label, with a trailing '*' when composite
    start: str = ""
    end: str = ""
    outputs: list[ObjectDraft] = field(default_factory=list)
    like: FunctionalUnit | None = None  # the unit being edited; None for a new one

    @property
    def blank(self) -> bool:
        return (not self.motion.strip() and not self.start.strip() and not self.end.strip()
                and all(o.blank for o in (*self.inputs, *self.outputs)))


def relation_text(s: State) -> str:
    if s.related is not None:
        return "[" + ",".join(s.related) + "]"
    if s.ingredients is not None:
        return "{" + ",".join(s.ingredients) + "}"
    return ""


def object_draft(o: ObjectNode, keep: bool = True) -> ObjectDraft:
    return ObjectDraft(
        label=o.label,
        moved=bool(o.motion_flag),
        states=[StateDraft(s.label, relation_text(s), s if keep else None) for s in o.states],
        like=o if keep else None,
    )


def unit_times(u: FunctionalUnit) -> tuple[str, str]:
    """The unit's motion start and end as written ("" when it has none)."""
    m = u.motion
    if m is None or not m.spans:
        return "", ""
    return m.spans[0].start.text, m.spans[0].end.text


def draft_from_unit(u: FunctionalUnit) -> UnitDraft:
    m = u.motion
    label = m.label + ("*" if m.composite else "") if m is not None else ""
    start, end = unit_times(u)
    return UnitDraft(
        inputs=[object_draft(o) for o in u.inputs],
        motion=label,
        start=start,
        end=end,
        outputs=[object_draft(o) for o in u.outputs],
        like=u,
    )


def chain_draft(previous: FunctionalUnit) -> UnitDraft:
    """A new unit whose inputs are the previous unit's outputs (annotators chain units)."""
    return UnitDraft(inputs=[object_draft(o, keep=False) for o in previous.outputs],
                     outputs=[])


def _clean(text: str) -> str:
    # A tab would start a new field and a newline a new line: neither belongs in a label.
    return " ".join(text.replace("\t", " ").split())


# Where each draft line came from: ("in"|"out", object index, state index or None),
# or ("motion",).
Role = tuple


def draft_lines(d: UnitDraft, dialect: Dialect, alloc) -> tuple[list[str], list[Role]]:
    """The draft as lines of ``dialect`` with consistent ids, and each line's field."""
    lines: list[str] = []
    roles: list[Role] = []
    indexed = dialect == "indexed"

    def ident(kind: str, label: str, like_label: str | None, like_id: int | None) -> str:
        if not indexed:
            return ""
        if like_id is not None and like_label == label:
            return str(like_id)
        if not label or alloc is None:
            return "" if alloc is None else str(max(alloc.used[kind], default=0) + 1)
        return str(alloc.get(kind, label))

    def add_object(o: ObjectDraft, side: Side, j: int) -> None:
        label = _clean(o.label)
        like = o.like
        if like is not None and like.label == label and bool(like.motion_flag) == o.moved:
            lines.append(like.raw if like.raw is not None and _raw_fits(like.raw, dialect)
                         else render_object_line(like, dialect))
        elif indexed:
            line = f"O{ident('O', label, like.label if like else None, like.id if like else None)}"
            line += f"\t{label}\t{1 if o.moved else 0}"
            if like is not None and like.category:
                line += f"\t{like.category}"
            if like is not None and like.marked:
                line += "\t!"
            lines.append(line)
        else:
            lines.append(f"O\t{label}")
        roles.append((side, j, None))
        for k, s in enumerate(o.states):
            slabel, rel = _clean(s.label), s.relation.strip().replace("\t", " ")
            if not slabel and not rel:
                continue  # an empty row the annotator has not filled in
            sl = s.like
            if sl is not None and sl.label == slabel and relation_text(sl) == rel:
                lines.append(sl.raw if sl.raw is not None and _raw_fits(sl.raw, dialect)
                             else render_state(sl, dialect))
            else:
                line = f"S{ident('S', slabel, sl.label if sl else None, sl.id if sl else None)}"
                line += f"\t{slabel}" + (f"\t{rel}" if rel else "")
                lines.append(line)
            roles.append((side, j, k))

    for j, o in enumerate(d.inputs):
        if not o.blank:
            add_object(o, "in", j)
    motion_line = _motion_line(d, dialect, ident)
    if motion_line is not None:
        lines.append(motion_line)
        roles.append(("motion",))
    for j, o in enumerate(d.outputs):
        if not o.blank:
            add_object(o, "out", j)
    return lines, roles


def _raw_fits(raw: str, dialect: Dialect) -> bool:
    indexed_raw = len(raw) > 1 and raw[1].isdigit()
    return indexed_raw == (dialect == "indexed")


def _motion_line(d: UnitDraft, dialect: Dialect, ident) -> str | None:
    text = _clean(d.motion)
    start, end = d.start.strip(), d.end.strip()
    if not text and not start and not end:
        return None
    composite = text.endswith("*")
    label = text[:-1].rstrip() if composite else text
    like = d.like.motion if d.like is not None else None
    if like is not None:
        like_text = like.label + ("*" if like.composite else "")
        old = (like.spans[0].start.text, like.spans[0].end.text) if like.spans else ("", "")
        if like_text == text and old == (start, end) and like.raw is not None \
                and _raw_fits(like.raw, dialect):
            return like.raw
    if dialect == "unindexed":
        return f"M\t{text}"
    line = f"M{ident('M', label, like.label if like else None, like.id if like else None)}"
    line += f"\t{text}"
    if not start and not end:
        return line
    form = like.time_form if like is not None else "columns"
    if form == "angle" and like is not None and like.spans:
        sep = like.spans[0].separator
        spans = [f"<{start}{sep}{end}>"] + [
            f"<{s.start.text}{s.separator}{s.end.text}>" for s in like.spans[1:]]
        return line + "\t" + "\t".join(spans)
    if form == "assumed" and start == end and is_assumed(start):
        return line + f"\t{start}"
    return line + f"\t{start}\t{end}"


@dataclass
class DraftCheck:
    """A checked draft: the unit to store, its lines and exactly its diagnostics."""

    unit: FunctionalUnit | None  # None when the draft is empty
    lines: list[str]
    roles: list[Role]
    diagnostics: list[Diagnostic]  # the unit's own, as ``foon validate`` reports them
    first_line: int  # the unit's first line in the file once stored
    file_result: ParseResult | None = None  # the whole file with the draft in place
    file_diagnostics: list[Diagnostic] | None = None

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error]

    def role_of(self, d: Diagnostic) -> Role | None:
        i = d.line - self.first_line
        return self.roles[i] if 0 <= i < len(self.roles) else None


def _validate(result: ParseResult, context) -> list[Diagnostic]:
    from ..validate import validate

    return validate(result, context)


def check_draft(sub: Subgraph, display: str, draft: UnitDraft, index: int | None,
                alloc, context, *, reading=None, insert_at: int | None = None) -> DraftCheck:
    """Validate ``draft`` as unit ``index`` of ``sub`` (or as a new unit at ``insert_at``)."""
    lines, roles = draft_lines(draft, sub.dialect, alloc)
    if not lines:
        return DraftCheck(None, [], [], [], 0)
    unit_text = "\n".join(lines) + "\n"
    alone = parse_text(unit_text, display, reading)
    if not alone.subgraph.units:
        return DraftCheck(None, lines, roles, list(alone.diagnostics), 0)
    unit = alone.subgraph.units[0]
    at = index if index is not None else (len(sub.units) if insert_at is None else insert_at)
    candidate = sub.with_unit(at, unit) if index is not None else sub.with_unit_added(unit, at)
    if len(sub.units) > FULL_CHECK_LIMIT:
        # A huge file (a universal FOON opened as a subgraph): checks across units would
        # re-read the whole file per keystroke, so only this unit is checked.
        from ..validate import validate_unit_text

        first = _first_line_guess(sub, at, index is not None)
        diags = validate_unit_text(unit_text, context, path=display, first_line=first,
                                   reading=reading)
        return DraftCheck(unit, lines, roles, diags, first)
    text = write_text(candidate)
    result = parse_text(text, display)
    diags = _validate(result, context)
    first, last = result.unit_spans[at]
    mine = [d for d in diags if first <= d.line <= last]
    return DraftCheck(result.subgraph.units[at], lines, roles, mine, first, result, diags)


def _first_line_guess(sub: Subgraph, at: int, editing: bool) -> int:
    units = sub.units
    if editing and units[at].provenance and units[at].provenance[0].line:
        return units[at].provenance[0].line
    prev = units[at - 1] if at > 0 and at - 1 < len(units) else None
    if prev is not None and prev.provenance and prev.provenance[0].line:
        n = prev.provenance[0].line + sum(1 + len(o.states) for o in (*prev.inputs, *prev.outputs))
        return n + 2
    return 1
