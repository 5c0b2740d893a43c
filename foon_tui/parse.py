"""Read FOON text, in either dialect, into a :class:`~foon_tui.model.Subgraph`.

The parser never raises on bad input: it returns what it could read plus
diagnostics with exact line and column. It also returns the line of every node
(:class:`UnitLines`), so checks that run later on the models can point at the
right place.

Dialects (see README): *indexed* lines carry ids (``O12``, ``S3``, ``M7``), a
motion flag and times; *un-indexed* lines do not (``O``, ``S``, ``M``). Both
separate units with ``//``.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

from . import model
from .diagnostics import Diagnostic
from .errors import FoonError, os_reason, paused_gc
from .limits import MAX_ID_DIGITS, is_ascii_digits, read_input
from .model import (
    FunctionalUnit,
    Header,
    Motion,
    ObjectNode,
    Provenance,
    State,
    Subgraph,
    TimePoint,
    TimeSpan,
)
from .records import Record
from .times import (
    ANY_TIME,
    FORMAT_READING,
    TIMES_HEADER,
    Reading,
    TimeFormat,
    declared_format,
    expected,
    infer_format,
    infer_reading,
    is_assumed,
    parse_time,
)

_ANGLE = re.compile(r"<([^<>]*)>")
PROVENANCE_KEY = "provenance"
_THREE_PART = re.compile(r"\d:\d+:\d")
_MOTION_LINES = re.compile(r"^M[^\n]*", re.M)
_TIME_SPLIT = re.compile(r"[<>,\-\s]+")

# Nodes are immutable values, so identical lines share one node across every file
# parsed in this process (most objects recur: 11,625 object blocks in the shared
# universal FOON are 4,361 distinct ones). Only lines that parsed cleanly are
# cached, so a cache hit never skips a diagnostic.
_STATES: dict[str, State] = {}
# Keyed by the block's lines joined by "\n", without the "O" they start with: the text
# the fast reader (scan.py) splits out of a unit, so both share one table.
_OBJECTS: dict[str, ObjectNode] = {}
_MOTIONS: dict[object, Motion] = {}
_POINTS: dict[object, TimePoint] = {}  # a time field's text (and reading, for a:b:c)
_CACHES = (_STATES, _OBJECTS, _MOTIONS, _POINTS)
_CACHE_LIMIT = 200_000
# Past this, a file's own lines are dropped as soon as it is read (near a million units:
# freeing them costs less than the fresh memory the search would take instead).
_TRIM_AFTER_PARSE = 500_000

# What an empty label reads as (after its FOON102), so the unit still has a node.
MISSING_LABEL = "?"


def _trim_caches(limit: int = _CACHE_LIMIT) -> None:
    for cache in _CACHES:
        if len(cache) > limit:
            cache.clear()


def clear_caches() -> None:
    """Forget every node read so far, and the interned keys (benchmarks: to time reading
    as a new process does, not looking up)."""
    for cache in _CACHES:
        cache.clear()
    model.forget_interned_keys()


class ObjectLines(Record):
    FIELDS = ("line", "state_lines")
    __slots__ = FIELDS

    def __init__(self, line: int, state_lines: list[int] | None = None) -> None:
        self.line = line
        self.state_lines = [] if state_lines is None else state_lines


class UnitLines(Record):
    """Line numbers (1-based) of one unit's nodes, in file order."""

    FIELDS = ("start", "inputs", "motion", "outputs", "end")
    __slots__ = FIELDS

    def __init__(self, start: int, inputs: list[ObjectLines] | None = None,
                 motion: int | None = None, outputs: list[ObjectLines] | None = None,
                 end: int = 0) -> None:
        self.start = start
        self.inputs = [] if inputs is None else inputs
        self.motion = motion
        self.outputs = [] if outputs is None else outputs
        self.end = end


class ParseResult(Record):
    FIELDS = ("path", "subgraph", "diagnostics", "unit_spans")
    __slots__ = (*FIELDS, "_text", "_lines", "_some")

    def __init__(self, path: str, subgraph: Subgraph, diagnostics: list[Diagnostic],
                 unit_spans: list[tuple[int, int]], _text: list[str] | str,
                 _lines: list[UnitLines] | None = None) -> None:
        self.path = path
        self.subgraph = subgraph
        self.diagnostics = diagnostics
        self.unit_spans = unit_spans  # (first, last) line of each unit, parallel to units
        # The file's lines without line endings (text_lines), or the text they are split
        # from on first use: the fast reader and the parse cache never need them, and at
        # a million units they are millions of strings.
        self._text = _text
        self._lines = _lines  # every unit's node lines, worked out on demand
        self._some: dict[int, UnitLines] | None = None  # some units' node lines

    @property
    def text_lines(self) -> list[str]:
        """The file's lines without line endings."""
        text = self._text
        if type(text) is str:
            text = self._text = file_lines(text)[0]
        return text

    def reads_as(self, text: str) -> bool:
        """Whether the file's lines are those of ``text``: compared as texts while the
        lines are not split yet (at a million units, millions of strings each way)."""
        own = self._text
        if type(own) is str and own == text:
            return True
        return self.text_lines == file_lines(text)[0]

    @property
    def lines(self) -> list[UnitLines]:
        """Line numbers of every node, worked out on demand (loading skips this)."""
        if self._lines is None:
            self._lines = [_node_lines(self.text_lines, a, b) for a, b in self.unit_spans]
        return self._lines

    def unit_lines(self, i: int) -> UnitLines | None:
        """Line numbers of unit ``i``'s nodes, working out that unit's alone (a few
        diagnostics in a large file need a few units, not all of them)."""
        if self._lines is not None:
            return self._lines[i] if 0 <= i < len(self._lines) else None
        if not 0 <= i < len(self.unit_spans):
            return None
        some = self._some
        if some is None:
            some = self._some = {}
        ul = some.get(i)
        if ul is None:
            ul = some[i] = _node_lines(self.text_lines, *self.unit_spans[i])
        return ul

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)

    def col_of(self, line: int, needle: str, field_index: int | None = None) -> int:
        """1-based column of a tab field (or of ``needle``) on ``line``, for diagnostics."""
        if not 1 <= line <= len(self.text_lines):
            return 1
        text = self.text_lines[line - 1]
        if field_index is not None:
            parts = text.split("\t")
            if field_index < len(parts):
                return sum(len(p) + 1 for p in parts[:field_index]) + 1
        pos = text.find(needle) if needle else -1
        return pos + 1 if pos >= 0 else 1


def _is_node_line(head: str) -> bool:
    return head[:1] in ("O", "S", "M") and _good_id(head)


def _good_id(head: str) -> bool:
    """``O``, or ``O`` and at most MAX_ID_DIGITS ASCII digits."""
    return len(head) == 1 or (len(head) <= MAX_ID_DIGITS + 1 and is_ascii_digits(head[1:]))


def header_fields(text: str) -> tuple[str | None, str | None]:
    """``# Key: value`` -> ("Key", "value"); (None, None) for other comments.

    Hand-written rather than a regex: a backtracking pattern is quadratic on a long
    run of spaces, and these lines come from untrusted files.
    """
    text = text.strip()
    colon = text.find(":")
    if not text.startswith("#") or colon < 0:
        return None, None
    key = text[1:colon].strip()
    if not key or not ("A" <= key[0] <= "Z" or "a" <= key[0] <= "z"):
        return None, None
    if not all(c.isalnum() or c in "_ -" for c in key):
        return None, None
    return key, text[colon + 1:].strip()


def _node_lines(text_lines: list[str], first: int, last: int) -> UnitLines:
    """Mirror of the parser's unit assembly, recording only line numbers."""
    ul = UnitLines(start=first, end=last)
    current: ObjectLines | None = None
    for ln in range(first, last + 1):
        head = text_lines[ln - 1].split("\t", 1)[0]
        if not _is_node_line(head):
            continue
        kind = head[0]
        if kind == "M":
            if ul.motion is None:
                ul.motion = ln
            current = None
        elif kind == "O":
            current = ObjectLines(ln)
            (ul.outputs if ul.motion is not None else ul.inputs).append(current)
        elif current is not None:
            current.state_lines.append(ln)
    return ul


def read_file(path: str | Path, display: str | None = None) -> ParseResult:
    """Parse a file; IO problems become a FOON100 diagnostic, never an exception."""
    shown = display or str(path)
    try:
        data = read_input(path)
    except (OSError, FoonError) as exc:
        what = "folder" if Path(path).is_dir() else "file"
        reason = exc.message if isinstance(exc, FoonError) else os_reason(exc)
        diag = Diagnostic(path=shown, line=1, col=1, code="FOON100",
                          message=f"cannot read {what}: {reason}")
        return ParseResult(shown, Subgraph(), [diag], [], [])
    return parse_data(data, shown)


def parse_data(data: bytes, path: str) -> ParseResult:
    """Parse a file's bytes already read, in the form its name says (JSON or text)."""
    if path.endswith(".json"):
        return _parse_json(data, path)
    return parse_bytes(data, path)


def _parse_json(data: bytes, path: str) -> ParseResult:
    from .jsonform import from_json

    sub, diags = from_json(data.decode("utf-8", errors="replace"), path)
    if sub is None:
        return ParseResult(path, Subgraph(), diags, [], [])
    units = tuple(
        u if u.provenance else u.model_copy(update={"provenance": (Provenance(file=path),)})
        for u in sub.units
    )
    sub = sub.model_copy(update={"units": units})
    return ParseResult(path, sub, diags, [(0, 0)] * len(units), [])


def parse_bytes(data: bytes, path: str = "<bytes>") -> ParseResult:
    if b"\x00" in data:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        diag = Diagnostic(
            path=path,
            line=line,
            col=1,
            code="FOON112",
            message="file contains NUL bytes and looks binary; a FOON file is plain text",
        )
        return ParseResult(path, Subgraph(), [diag], [], [])
    diags: list[Diagnostic] = []
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        col = exc.start - (before.rfind(b"\n") + 1) + 1
        diags.append(
            Diagnostic(
                path=path,
                line=line,
                col=col,
                code="FOON111",
                message=f"byte 0x{data[exc.start]:02x} is not valid UTF-8; "
                "re-save the file as UTF-8",
            )
        )
        text = data.decode("utf-8", errors="replace")
    text = text.removeprefix("\ufeff")  # as decoded() reads it
    result = parse_text(text, path)
    result.diagnostics[:0] = diags
    return result


def parse_text(text: str, path: str = "<string>", reading: Reading | None = None) -> ParseResult:
    """``reading`` fixes how ``a:b:c`` times read, e.g. for one unit cut out of a larger file."""
    # Parsing allocates many small objects and no cycles: the cyclic GC would only
    # rescan them again and again (it doubles the time on the universal FOON).
    with paused_gc():
        from .scan import scan  # the fast path for plain files; None hands over to the parser

        result = scan(text, path, reading) or _Parser(text, path, reading).run()
    # A very large file's lines go now, not at the next parse: what comes next (the index,
    # the search) reuses their memory instead of asking the system for more.
    _trim_caches(_TRIM_AFTER_PARSE)
    return result


def newline_of(text: str) -> str:
    # CRLF only when every line ends so: in a file of mixed endings each line keeps
    # its own '\r', so the file still writes back byte for byte.
    if "\r" not in text:  # one quick pass for most files, not two counts
        return "\n"
    crlf = text.count("\r\n")
    return "\r\n" if crlf and crlf == text.count("\n") else "\n"


def file_lines(text: str) -> tuple[list[str], str, bool]:
    """The lines the parser reads in ``text`` (without their endings), the file's newline
    and whether its last line ends in one."""
    newline = newline_of(text)
    final_newline = text.endswith("\n")
    body = text[:-1] if final_newline else text
    lines = body.split("\n")
    if newline == "\r\n":
        last = lines[-1][:-1] if final_newline else lines[-1]
        lines = [ln[:-1] for ln in lines[:-1]] + [last]
    if text == "":
        lines = []
    return lines, newline, final_newline


def decoded(data: bytes) -> str:
    """The text the parser reads in a file's bytes (bad UTF-8 replaced, no BOM)."""
    return data.decode("utf-8", errors="replace").removeprefix("\ufeff")


class _Parser:
    def __init__(self, text: str, path: str, reading: Reading | None = None,
                 newline: str | None = None) -> None:
        self.path = path
        self.text = text
        self.newline = newline or newline_of(text)  # the fast reader knows it already
        self.final_newline = text.endswith("\n")
        self.diags: list[Diagnostic] = []
        self.headers: list[Header] = []
        self.layout: list[str] = []
        self.units: list[FunctionalUnit] = []
        self.unit_spans: list[tuple[int, int]] = []
        self.dialect: str | None = None
        self.source: str | None = None
        self.pending_prov: list[Provenance] = []
        self.saw_prov = False
        self._reading: Reading | None = reading  # else worked out on the first time field
        self.declared: TimeFormat | None = None  # what a '# Times:' header says
        self._expect: str | None = None  # what messages say a time looks like here
        _trim_caches()
        self._state_cache = _STATES
        self._object_cache = _OBJECTS
        self._motion_cache = _MOTIONS
        self._reset_unit()

    @functools.cached_property
    def lines(self) -> list[str]:
        """The file's lines (the full parser reads them; the fast reader does not)."""
        return file_lines(self.text)[0]

    @property
    def reading(self) -> Reading:
        if self._reading is None:
            self._reading = infer_reading(self._time_texts())
        return self._reading

    def _time_texts(self) -> list[str]:
        out: list[str] = []
        # The M lines of the text itself: the fast reader never splits the whole file into
        # lines (a line's '\r' only adds an empty text, which no reading counts).
        for ln in _MOTION_LINES.findall(self.text):
            for f in ln.split("\t")[2:]:
                out.extend(_TIME_SPLIT.split(f))
        return out

    # --- unit assembly -------------------------------------------------
    def _reset_unit(self) -> None:
        self.open = False
        self.inputs: list[ObjectNode] = []
        self.outputs: list[ObjectNode] = []
        self.motion: Motion | None = None
        self.start_line = 0
        self.motion_line = 0
        # (line, raw) of the O line and S lines of the object being read
        self.obj_block: list[tuple[int, str]] = []

    def _error(self, line: int, col: int, code: str, message: str) -> None:
        self.diags.append(Diagnostic(path=self.path, line=line, col=col, code=code, message=message))

    def _flush_object(self) -> None:
        block = self.obj_block
        if not block:
            return
        self.obj_block = []
        key = "\n".join([raw for _, raw in block])[1:]
        obj = self._object_cache.get(key)
        if obj is None:
            n_before = len(self.diags)
            ln, raw = block[0]
            fields, ident = _split(raw)
            states = []
            for s_ln, s_raw in block[1:]:
                state = self._state_cache.get(s_raw)
                if state is None:
                    n_state = len(self.diags)
                    s_fields, s_ident = _split(s_raw)
                    state = self._make_state(s_ln, s_raw, s_fields, s_ident)
                    if len(self.diags) == n_state:
                        self._state_cache[s_raw] = state
                states.append(state)
            obj = self._make_object(ln, raw, fields, ident, tuple(states))
            if len(self.diags) == n_before:  # only clean blocks are shared: a hit skips checks
                self._object_cache[key] = obj
        (self.outputs if self.motion is not None else self.inputs).append(obj)

    def _close_unit(self, end_line: int) -> None:
        if not self.open:
            return
        self._flush_object()
        prov = tuple(self.pending_prov) or (
            Provenance(file=self.path, line=self.start_line, source=self.source),
        )
        self.units.append(
            FunctionalUnit(
                inputs=tuple(self.inputs),
                motion=self.motion,
                outputs=tuple(self.outputs),
                provenance=prov,
            )
        )
        self.unit_spans.append((self.start_line, end_line))
        self.pending_prov = []
        self._reset_unit()

    def _open_unit(self, ln: int) -> None:
        if not self.open:
            self.open = True
            self.start_line = ln
            self.layout.append("U")

    # --- main loop -------------------------------------------------------
    def run(self) -> ParseResult:
        self.read(1, len(self.lines))
        self._close_unit(len(self.lines))
        return self.finish()

    def read(self, first: int, last: int) -> None:
        """Read lines ``first`` to ``last`` (1-based): the whole file, or the part of it
        that the fast reader hands over (it starts where no unit is open)."""
        state_line, motion_line = self._state_line, self._motion_line
        lines = self.lines
        for ln, raw in enumerate(lines if first == 1 and last == len(lines)
                                 else lines[first - 1:last], start=first):
            kind = raw[:1]
            if kind == "S" or kind == "O" or kind == "M":
                tab = raw.find("\t")
                head = raw if tab < 0 else raw[:tab]
                if _good_id(head):
                    if self.dialect is None:
                        self.dialect = "indexed" if len(head) > 1 else "unindexed"
                    if not self.open:
                        self._open_unit(ln)
                    # Lines are split into fields only when their node is not cached.
                    if kind == "S":
                        if self.obj_block:
                            self.obj_block.append((ln, raw))
                        else:
                            state_line(ln, raw)
                    elif kind == "O":
                        if self.obj_block:
                            self._flush_object()
                        self.obj_block = [(ln, raw)]
                    else:
                        motion_line(ln, raw)
                    continue
            else:
                head = raw.split("\t", 1)[0]
            stripped = raw.strip()
            if stripped == "//":
                self._close_unit(ln - 1)
                self.layout.append(raw)
            elif not stripped:
                if not self.open:
                    self.layout.append(raw)
            elif stripped.startswith("#"):
                self._comment_line(ln, raw)
            else:
                self._bad_kind(ln, raw, head.strip())

    def finish(self) -> ParseResult:
        sub = Subgraph.model_construct(
            dialect=self.dialect or "indexed",
            headers=tuple(self.headers),
            units=tuple(self.units),
            layout=tuple(self.layout),
            newline=self.newline,
            final_newline=self.final_newline,
            provenance_comments=self.saw_prov,
        )
        return ParseResult(self.path, sub, self.diags, self.unit_spans,
                           self.__dict__.get("lines", self.text))

    def _bad_kind(self, ln: int, raw: str, head: str) -> None:
        if head[:1] in ("O", "S", "M") and len(head) > 1:
            self._open_unit(ln)
            ident = head[1:]
            if is_ascii_digits(ident):
                self._error(ln, 2, "FOON113", f"id of this {head[0]} line has {len(ident)} "
                            f"digits; ids have at most {MAX_ID_DIGITS}")
                return
            shown = ident if len(ident) <= 30 else ident[:27] + "..."
            self._error(
                ln, 2, "FOON103", f"id '{shown}' of this {head[0]} line is not a number "
                f"(write {head[0]}<digits>, e.g. {head[0]}12, or {head[0]} alone without ids)"
            )
            return
        shown = raw if len(raw) <= 30 else raw[:27] + "..."
        self._error(
            ln,
            1,
            "FOON101",
            f"unknown line '{shown}' (lines start with O, S, M, // or #; fields are tab-separated)",
        )

    def _comment_line(self, ln: int, raw: str) -> None:
        key, value = header_fields(raw)
        if key and key.lower() == PROVENANCE_KEY:
            self.saw_prov = True
            self.pending_prov.append(_parse_provenance(value or ""))
            return
        if key and key.lower() == "source" and self.source is None:
            self.source = value
        if key and key.lower() == TIMES_HEADER.lower() and self.declared is None \
                and not self.units and not self.open:  # a header: before the first unit
            self.declared = declared_format(value)
            if self.declared is not None and self._reading is None:
                self._reading = FORMAT_READING[self.declared]
            elif self.declared is None:  # said, but not a syntax: not silently ignored
                said = (value or "").strip()
                shown = said if len(said) <= 30 else said[:27] + "..."
                self.diags.append(Diagnostic(
                    path=self.path, line=ln, col=raw.find(said) + 1 if said else len(raw) + 1,
                    code="FOON405", message=f"unknown '# {TIMES_HEADER}:' value '{shown}' "
                    f"(write one of {', '.join(f.value for f in TimeFormat)}); until then "
                    "the times are read as the file writes them"))
        # A comment inside a unit is written back after it: its text is kept, its place is not.
        self.headers.append(Header(text=raw, key=key, value=value))
        self.layout.append("#")

    # --- line kinds ----------------------------------------------------------
    def _make_object(
        self, ln: int, raw: str, fields: list[str], ident: int | None, states: tuple[State, ...]
    ) -> ObjectNode:
        label = fields[1].strip() if len(fields) > 1 else ""
        if not label:
            self._error(ln, len(fields[0]) + 1, "FOON102", "object line has no label "
                        "(expected O<id><TAB>label<TAB>0|1)")
            label = MISSING_LABEL
        flag: bool | None = None
        category: str | None = None
        marked = False
        rest = [f.strip() for f in fields[2:]]
        while rest and rest[-1] == "":
            rest.pop()
        if rest:
            f = rest[0]
            if f in ("0", "1"):
                flag = f == "1"
            else:
                col = len(fields[0]) + len(fields[1]) + 3
                self._error(ln, col, "FOON104", f"motion flag '{f}' must be 0 (not moved) or 1 (moved)")
                flag = f.strip("0") == "1" if is_ascii_digits(f) else None
            extra = rest[1:]
            if extra and extra[-1] == "!":
                marked = True
                extra = extra[:-1]
            if extra:
                category = "\t".join(extra)
        elif ident is not None:
            self._error(ln, len(raw) + 1, "FOON104",
                        "object line has no motion flag (add <TAB>0 or <TAB>1)")
        # positional: this runs once per distinct object of every file read
        return ObjectNode(label, ident, flag, category, marked, states, raw)

    def _state_line(self, ln: int, raw: str) -> None:
        if not self.obj_block:
            self._error(ln, 1, "FOON105", "state line comes before any object line; "
                        "move it under the O line it describes")
            return
        self.obj_block.append((ln, raw))

    def _make_state(self, ln: int, raw: str, fields: list[str], ident: int | None) -> State:
        label = fields[1].strip() if len(fields) > 1 else ""
        if not label:
            self._error(ln, len(fields[0]) + 1, "FOON102", "state line has no label "
                        "(expected S<id><TAB>state[<TAB>[object] or {ingredients}])")
            label = MISSING_LABEL
        extra = [f for f in fields[2:] if f.strip()]
        related = ingredients = None
        if extra:
            col = len(fields[0]) + len(fields[1]) + 3
            text = "\t".join(extra).strip()
            if len(extra) > 1:
                self._error(ln, col, "FOON110", "state line has more than one list field; "
                            "put all items in one [..] or {..}")
            items = self._list_items(ln, col, text)
            if text.startswith("{"):
                ingredients = items
            else:
                related = items
        return State(label, ident, related, ingredients, raw)

    def _list_items(self, ln: int, col: int, text: str) -> tuple[str, ...]:
        """Items of ``[..]`` or ``{..}``; a broken list still yields what it names."""
        opener = text[0]
        if opener not in "[{":
            self._error(ln, col, "FOON110", f"'{text}' should be an object in brackets, e.g. [bowl], "
                        "or ingredients in braces, e.g. {salt,pepper}")
            return (text,)
        closer = "]" if opener == "[" else "}"
        if not text.endswith(closer):
            self._error(ln, col, "FOON106", f"'{opener}' is never closed; end the list with '{closer}'")
            inner = text[1:]
        else:
            inner = text[1:-1]
        if not inner.strip():
            self._error(ln, col, "FOON107", f"empty '{opener}{closer}'; name at least one item "
                        "or drop the list")
            return ()
        items = [i.strip() for i in inner.split(",")]
        if any(not i for i in items):
            what = "trailing comma" if not items[-1] else "empty item"
            self._error(ln, col, "FOON108", f"{what} in '{text}'; remove the extra comma")
            items = [i for i in items if i]
        seen: set[str] = set()
        # Ingredients are a multiset (sugar added twice is two additions); related objects are not.
        for i in items if opener == "[" else ():
            if i in seen:
                self._error(ln, col, "FOON109", f"'{i}' is listed twice in '{text}'")
            seen.add(i)
        return tuple(items)

    def _motion_line(self, ln: int, raw: str) -> None:
        self._flush_object()
        if self.motion is not None:
            self._error(ln, 1, "FOON204", f"second motion in one unit (the first is on line "
                        f"{self.motion_line}); end the unit with // before this line")
            return
        self.motion_line = ln
        # Three-part times read differently per file, so such lines are cached per reading.
        ckey = (raw, self.reading) if _THREE_PART.search(raw) else raw
        cached = self._motion_cache.get(ckey)
        if cached is not None:
            self.motion = cached
            return
        n_before = len(self.diags)
        fields, ident = _split(raw)
        label, composite = motion_label(fields[1] if len(fields) > 1 else "")
        if not label:
            self._error(ln, len(fields[0]) + 1, "FOON102", "motion line has no label "
                        "(expected M<id><TAB>motion<TAB>start<TAB>end)")
            label = MISSING_LABEL
        spans, form = self._spans(ln, fields)
        self.motion = Motion(label, ident, composite, spans, form, raw)
        if len(self.diags) == n_before:
            self._motion_cache[ckey] = self.motion

    def _spans(self, ln: int, fields: list[str]) -> tuple[tuple[TimeSpan, ...], str]:
        rest = [f for f in fields[2:] if f.strip()]
        if len(fields) < 2:
            return (), "none"
        base = len(fields[0]) + len(fields[1]) + 2
        if not rest:
            return (), "none"
        first = rest[0].strip()
        if first.startswith("<"):
            text = "\t".join(rest)
            groups = _ANGLE.findall(text)
            if not groups or text.count("<") != len(groups):
                self._error(ln, base + 1, "FOON401", f"malformed time '{text.strip()}' "
                            "(expected <start,end>, e.g. <0:05,0:09>)")
                return (), "angle"
            spans = []
            for g in groups:
                sep = "," if "," in g else "-"
                a, _, b = g.partition(sep)
                col = base + 1 + text.find(g)
                spans.append(TimeSpan(start=self._point(ln, col, a), end=self._point(ln, col, b),
                                      separator=sep))
            return tuple(spans), "angle"
        if len(rest) == 1 and is_assumed(first):
            p = self._point(ln, base + 1, first)
            return (TimeSpan(p, p),), "assumed"
        if len(rest) == 1:  # a start without its end (or an end without its start)
            k = fields.index(rest[0], 2)
            col = base + 1 + sum(len(f) + 1 for f in fields[2:k])
            parsed = parse_time(rest[0], self.reading, self.expect())
            if parsed.error:  # 'slise' typed into the start field: say it is not a time
                self._error(ln, col, parsed.code or "FOON401", parsed.error)
            else:
                which = "end" if fields[2].strip() else "start"
                self._error(ln, col, "FOON110", f"motion line has a time '{first}' but no "
                            f"{which}; expected <TAB>start<TAB>end, e.g. 1:05<TAB>1:09")
            return (), "none"
        if len(rest) != 2:
            self._error(ln, base + 1, "FOON110", f"motion line has {len(rest)} time fields; "
                        "expected <TAB>start<TAB>end, e.g. 1:05<TAB>1:09")
            return (), "none"
        col_b = base + len(fields[2]) + 2
        start = self._point(ln, base + 1, fields[2])
        end = self._point(ln, col_b, fields[3] if len(fields) > 3 else rest[1])
        return (TimeSpan(start, end),), "columns"

    def expect(self) -> str:
        """What a time of this file looks like: its declared syntax, else the one its
        times use, else any (worked out only for a message)."""
        if self._expect is None:
            texts = self._time_texts()
            fmt = self.declared or (infer_format(texts, self.reading)
                                    if any(t[:1].isdigit() for t in texts) else None)
            self._expect = expected(fmt) if fmt is not None else ANY_TIME
        return self._expect

    def _point(self, ln: int, col: int, text: str) -> TimePoint:
        # The reading only tells how a:b:c reads: other files never work it out.
        if text.count(":") != 2:
            point = clean_point(text)
            if point is not None:
                return point
            parsed = parse_time(text, Reading.HUNDREDTHS)  # it has an error: say which
        else:
            key = (text, self.reading)
            point = _POINTS.get(key)
            if point is not None:  # only clean times are cached: a hit has no diagnostic
                return point
            parsed = parse_time(text, self.reading)
            if not parsed.error:
                point = _POINTS[key] = TimePoint(text.strip(), parsed.seconds, parsed.assumed)
                return point
        if parsed.code == "FOON401":
            parsed = parse_time(text, self.reading, self.expect())
        self._error(ln, col, parsed.code or "FOON401", parsed.error)
        return TimePoint(text.strip(), parsed.seconds, parsed.assumed)


def motion_label(field: str) -> tuple[str, bool]:
    """A motion line's label field -> (label, composite): ``add*`` is a composite 'add'."""
    label = field.strip()
    if label.endswith("*"):
        return label[:-1].rstrip(), True
    return label, False


def clean_point(text: str) -> TimePoint | None:
    """The time a field without a:b:c reads as, when it reads without a diagnostic
    (kept in _POINTS); None otherwise."""
    point = _POINTS.get(text)
    if point is None:
        parsed = parse_time(text, Reading.HUNDREDTHS)
        if parsed.error:
            return None
        point = _POINTS[text] = TimePoint(text.strip(), parsed.seconds, parsed.assumed)
    return point


def _split(raw: str) -> tuple[list[str], int | None]:
    fields = raw.split("\t")
    head = fields[0]
    return fields, (int(head[1:]) if len(head) > 1 else None)


def _parse_provenance(value: str) -> Provenance:
    """``file:line`` optionally followed by ``<TAB>source``; both escaped (see
    :func:`foon_tui.write.escape_field`)."""
    from .names import unescape_field

    loc, _, source = value.partition("\t")
    source = unescape_field(source.strip()) or None
    file, sep, line = loc.rpartition(":")
    line = line.strip()
    if sep and is_ascii_digits(line) and len(line) <= MAX_ID_DIGITS:
        return Provenance(file=unescape_field(file.strip()) or None, line=int(line), source=source)
    return Provenance(file=unescape_field(loc.strip()) or None, source=source)


def declared_of(sub) -> TimeFormat | None:
    """The time syntax a subgraph's '# Times:' header declares."""
    values = sub.header(TIMES_HEADER)
    return declared_format(values[0]) if values else None


def reading_of(result: ParseResult) -> Reading:
    """How the file's three-part times were read (for writing new marks)."""
    declared = declared_of(result.subgraph)
    if declared is not None and FORMAT_READING[declared] is not None:
        return FORMAT_READING[declared]
    return infer_reading(
        p.text for u in result.subgraph.units if u.motion for s in u.motion.spans
        for p in (s.start, s.end)
    )
