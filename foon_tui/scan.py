"""The fast reader: whole unit blocks of a well-formed FOON file at a time.

Most files (every universal FOON, the FOON-111 subgraphs) are plain: ``#`` headers,
then units between ``//`` lines (the first ``//`` may be left out, and two may follow
each other), each unit optionally preceded by ``# Provenance:`` lines or blank lines.
For those, :func:`scan` splits the text into units and each unit into object blocks
with ``str.split`` (in C) and looks each block up whole, instead of classifying
every line in Python. The commonest lines are built here directly, the others by the
full parser's own methods (:class:`foon_tui.parse._Parser`); the nodes are the same
values either way (tests/core/test_scan.py).

Anything unusual between two ``//`` lines (a blank or odd line inside a unit, a
comment inside a unit, a second motion, any line the parser has something to say
about) hands those lines to the full parser, which reads them with its exact
diagnostics, and the fast reader goes on after the next ``//``. So the fast path never
has to know a diagnostic: it only ever builds what reads cleanly. A file the fast
reader cannot split into units at all (a lone carriage return or mixed line endings,
a line that starts with ``//`` and says more, no ``//`` at the end) makes :func:`scan`
return None, and the caller runs the full parser on all of it.
"""

from __future__ import annotations

from .model import FunctionalUnit, Motion, ObjectNode, Provenance, State, TimeSpan
from .parse import (
    _MOTIONS,
    _OBJECTS,
    ParseResult,
    _good_id,
    _Parser,
    clean_point,
    motion_label,
)
from .times import Reading


class _Unusual(Exception):
    """Hand the lines from ``line`` (1-based) to the next '//' to the full parser; the
    whole file when raised without one."""

    def __init__(self, line: int = 0) -> None:
        self.line = line


def scan(text: str, path: str, reading: Reading | None = None) -> ParseResult | None:
    """The parse of a plain file, the same as the full parser's; None when not plain."""
    plain, newline = text, "\n"
    if "\r" in text:
        plain, newline = text.replace("\r\n", "\n"), "\r\n"  # the lines the parser reads
        if "\r" in plain or len(text) - len(plain) != plain.count("\n"):
            return None  # a lone carriage return, or mixed endings (each line keeps its \r)
    if not plain.endswith("\n//\n"):
        return None
    p = _Parser(text, path, reading, newline)
    try:
        _scan(p, plain)
    except _Unusual:
        return None
    return p.finish()


def _scan(p: _Parser, text: str) -> None:
    # Every line is "\n" + its text here, so "\n//" starts each '//' line: the pieces
    # between them are "" (two '//' in a row, or one first) or "\n" + the lines between.
    # The first line has its "\n" put before it alone (not a copy of the whole text).
    # The text ends in "\n//\n", so the last piece is the "\n" after the last '//'.
    pieces = text.split("\n//")
    pieces[:1] = ("\n" + pieces[0]).split("\n//")
    if pieces[-1] != "\n":
        raise _Unusual
    ln = 0  # 0-based index of the line being read
    layout = p.layout
    for piece in pieces[:-1]:
        if piece:
            if piece[0] != "\n":
                raise _Unusual  # a line starting with '//' that is not '//'
            try:
                ln = _between(p, piece, ln)
            except _Unusual as unusual:
                if not unusual.line:
                    raise
                last = ln + piece.count("\n")  # the piece's last line, before its '//'
                p._reset_unit()  # no unit open, as after a '//' (the fast path leaves its motion)
                p.read(unusual.line, last)
                p._close_unit(last)  # as the parser does at the '//' line
                ln = last
        layout.append("//")
        ln += 1  # the '//' line


def _between(p: _Parser, body: str, ln: int) -> int:
    """The lines between two '//' lines ("\n" before each): comments and blank lines,
    then at most one unit."""
    first = body[1:2]
    if first != "O" and first != "M":
        chunk = body[1:]
        while first != "O" and first != "M":  # '# Provenance:' (or other) comments, blanks
            nl = chunk.find("\n")
            line = chunk if nl < 0 else chunk[:nl]
            if first == "#":
                p._comment_line(ln + 1, line)
            elif not line:
                p.layout.append(line)  # a blank line outside a unit is kept where it is
            else:
                raise _Unusual(ln + 1)  # a state first, an indented line, junk
            ln += 1
            if nl < 0:
                return ln  # no unit here
            chunk = chunk[nl + 1:]
            first = chunk[:1]
        body = "\n" + chunk
    start = ln + 1
    # The unit's own lines: anything unusual in them leaves the parser as it found it
    # (a unit is added only at the end) and hands them to the full parser. The parser's
    # methods report into an empty list meanwhile, so "a diagnostic" means one of these.
    diags, dialect = p.diags, p.dialect
    kept = len(diags)  # the file's diagnostics so far, from units the parser read
    if kept:
        p.diags = []
    try:
        if dialect is None:
            head = body[1:].split("\t", 1)[0]
            p.dialect = "indexed" if len(head) > 1 else "unindexed"
        # Split at the motion line: there is at most one.
        at = body.find("\nM")
        if at >= 0:
            if body.find("\nM", at + 2) >= 0:
                raise _Unusual
            eol = body.find("\n", at + 1)
            motion_raw = body[at + 1:] if eol < 0 else body[at + 1:eol]
            # A line cached as a motion was a clean M line (three-part times are cached per
            # reading, and such a line has two colons).
            motion = _MOTIONS.get(motion_raw) if motion_raw.count(":") < 2 else None
            if motion is None:
                _ident(motion_raw.split("\t", 1)[0], "M")  # an M line with a good id
                motion = _plain_motion(motion_raw)
            if motion is None:
                p.motion = None
                p._motion_line(start + body.count("\n", 0, at), motion_raw)
                if p.diags:
                    raise _Unusual
                motion = p.motion
            inputs = _objects(p, body[:at]) if at else ()
            outputs = _objects(p, body[eol:]) if eol >= 0 else ()
        else:
            inputs, motion, outputs = _objects(p, body), None, ()
        if p.pending_prov:
            prov = tuple(p.pending_prov)
            p.pending_prov = []
        else:
            prov = (Provenance(p.path, start, p.source),)
        p.units.append(FunctionalUnit(inputs, motion, outputs, prov))
        end = ln + body.count("\n")
        p.unit_spans.append((start, end))
        p.layout.append("U")
    except _Unusual:
        del diags[kept:]
        p.diags = diags
        p.dialect = dialect
        raise _Unusual(start) from None
    if kept:
        p.diags = diags
    return end


def _objects(p: _Parser, text: str) -> tuple[ObjectNode, ...]:
    """Object nodes of ``text``: object blocks each starting with "\\nO"."""
    pieces = text.split("\nO")
    if pieces[0]:
        raise _Unusual  # something before the first object line
    out = []
    get = _OBJECTS.get  # object block text without its "O" -> node (parse._OBJECTS)
    for piece in pieces[1:]:
        node = get(piece)
        if node is None:
            node = _read_block(p, piece)
        out.append(node)
    return tuple(out)


def _read_block(p: _Parser, piece: str) -> ObjectNode:
    """One object block, read by the full parser's methods; unusual blocks are refused.

    The commonest lines (``O<TAB>label``, ``O12<TAB>label<TAB>0``, ``S<TAB>state`` with
    or without a list) are built here directly: the parser's methods would give the same
    node, no diagnostic.
    """
    lines = ("O" + piece).split("\n")
    states = []
    if len(lines) > 1:
        cache = p._state_cache
        for raw in lines[1:]:
            state = cache.get(raw)  # a cached line read cleanly: an S line with a good id
            if state is None:
                fields = raw.split("\t")
                ident = _ident(fields[0], "S")
                state = _plain_state(fields, ident, raw)
                if state is None:
                    state = p._make_state(0, raw, fields, ident)
                    if p.diags:
                        raise _Unusual
                cache[raw] = state
            states.append(state)
    raw = lines[0]
    fields = raw.split("\t")
    ident = _ident(fields[0], "O")
    n = len(fields)
    label = fields[1].strip() if n > 1 else ""
    if n == 2 and ident is None and label:
        node = ObjectNode(label, None, None, None, False, tuple(states), raw)
    elif n == 3 and ident is not None and label and fields[2] in ("0", "1"):
        node = ObjectNode(label, ident, fields[2] == "1", None, False, tuple(states), raw)
    else:
        node = p._make_object(0, raw, fields, ident, tuple(states))
        if p.diags:
            raise _Unusual
    _OBJECTS[piece] = node
    return node


def _ident(head: str, kind: str) -> int | None:
    """The id of a node line's head (``O``, ``O12``), which the parser takes
    (:func:`~foon_tui.parse._good_id`); another kind of line, or a bad id, is unusual."""
    if head == kind:
        return None
    if head[:1] != kind or not _good_id(head):
        raise _Unusual
    return int(head[1:])


def _plain_motion(raw: str) -> Motion | None:
    """``M<id><TAB>label<TAB>start<TAB>end`` with two clean times (not a:b:c, which read
    per file), as the parser reads it; None for anything else. Most motion lines of
    annotated files are unique, by their times, so the line cache seldom has them."""
    fields = raw.split("\t")
    if len(fields) != 4:
        return None
    head, field, a, b = fields
    label, composite = motion_label(field)
    if not label or a.count(":") == 2 or b.count(":") == 2:
        return None
    start, end = clean_point(a), clean_point(b)
    if start is None or end is None:
        return None
    return Motion(label, int(head[1:]) if len(head) > 1 else None, composite,
                  (TimeSpan(start, end),), "columns", raw)


def _plain_state(fields: list[str], ident: int | None, raw: str) -> State | None:
    """``S<TAB>label``, ``S<TAB>label<TAB>[a,b]`` or ``S<TAB>label<TAB>{a,b}`` as the
    parser reads it when it has nothing to say; None for anything else."""
    label = fields[1].strip() if len(fields) > 1 else ""
    if not label:
        return None
    if len(fields) == 2:
        return State(label, ident, None, None, raw)
    text = fields[2].strip() if len(fields) == 3 else ""
    if len(text) < 3:
        return None
    opener, closer = text[0], text[-1]
    if not ((opener == "[" and closer == "]") or (opener == "{" and closer == "}")):
        return None
    items = tuple([i.strip() for i in text[1:-1].split(",")])
    if "" in items:
        return None  # an empty list or item: the parser says which
    if opener == "{":
        return State(label, ident, None, items, raw)
    if len(set(items)) != len(items):
        return None  # a related object twice
    return State(label, ident, items, None, raw)
