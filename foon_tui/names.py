"""What the names in a FOON (labels, states, items, provenance) may hold so that
written FOON text says exactly what the model says.

FOON text is line- and tab-based, and a ``//`` line ends a unit, so a name with a
tab, a line break or ``//`` in it would write extra fields, lines or units. Such
names can only come from the JSON form or from code: validation rejects them
(FOON114) and the writer refuses them (:class:`UnsafeText`).

Provenance file names and sources are real paths and URLs, which may hold any
character, so they are escaped instead: tab, LF and CR become ``\\t``, ``\\n`` and
``\\r``, and a backslash is doubled where it would otherwise start one of those
(or ``\\\\``). Every other backslash stays as it is, so Windows paths read back
unchanged.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from .errors import EXIT_USAGE, FoonError
from .limits import MAX_ID_DIGITS
from .model import FunctionalUnit, Motion, ObjectNode, State, Subgraph

_ESCAPES = {"\t": "\\t", "\n": "\\n", "\r": "\\r"}
_UNESCAPES = {"t": "\t", "n": "\n", "r": "\r", "\\": "\\"}
# One pass over the text finds any of them (no backtracking: a plain alternation).
_UNSAFE = re.compile("[\x00-\x1f\x7f\x85\u2028\u2029]|//")
_STRUCTURAL = re.compile("[\t\n]")
_ID_LIMIT = 10 ** MAX_ID_DIGITS


class UnsafeText(FoonError):
    """A name that would change the structure of the FOON text it is written into."""

    def __init__(self, message: str) -> None:
        super().__init__(message, exit_code=EXIT_USAGE)


def name_problem(text: str, *, strict: bool = True) -> str | None:
    """Why ``text`` cannot be a label, state or item in FOON text, or None.

    Validation is ``strict``: no control characters and no ``//`` either. The writer
    refuses only what would change the lines or fields it writes (tab, LF), and only in
    the lines it writes anew: a line read from a file is written back as it was.
    """
    if not (_UNSAFE if strict else _STRUCTURAL).search(text):
        return None
    for ch in text:
        if ch == "\t":
            return "a tab"
        if ch in "\n\r\x0b\x0c\x85\u2028\u2029":
            return "a line break"
        if ord(ch) < 32 or ord(ch) == 127:
            return f"control character U+{ord(ch):04X}"
    if "//" in text:
        return "'//' (the unit separator)"
    return None


def line_problem(text: str) -> str | None:
    """Why ``text`` cannot be one whole line of FOON text (a header, a raw line): the
    reader splits lines at LF only, so any other character reads back as written."""
    return "a line break" if "\n" in text else None


def unit_names(u: FunctionalUnit) -> Iterator[tuple[str, str]]:
    """(what, text) for every name a unit writes: labels, states, items, categories."""
    for side, objects in (("input", u.inputs), ("output", u.outputs)):
        for o in objects:
            yield from node_names(o, f"{side} object")
    if u.motion is not None:
        yield from node_names(u.motion)


def node_names(node: ObjectNode | State | Motion, what: str = "", *,
               states: bool = True) -> Iterator[tuple[str, str]]:
    """(what, text) for the names one node's line (and, for an object with ``states``,
    its S lines) holds."""
    if isinstance(node, ObjectNode):
        yield f"{what} label".strip(), node.label
        if node.category is not None:
            yield f"{what} category".strip(), node.category
        for s in node.states if states else ():
            yield from _state_names(s, node.label)
    elif isinstance(node, State):
        yield from _state_names(node, "")
    else:
        yield "motion label", node.label
        for span in node.spans:
            yield "motion time", span.start.text
            yield "motion time", span.end.text


def _state_names(s: State, owner: str) -> Iterator[tuple[str, str]]:
    yield (f"state of '{owner}'" if owner else "state"), s.label
    for item in (s.related or ()) + (s.ingredients or ()):
        yield f"item of state '{s.label}'", item


def line_problem_of(node: ObjectNode | State | Motion) -> str | None:
    """Why a line written anew for ``node`` would not say what the node says (a tab or a
    line break in one of its names; an object's S lines are asked apart), or None."""
    if isinstance(node, ObjectNode):
        texts = [node.label, node.category or ""]
    elif isinstance(node, State):
        texts = [node.label, *(node.related or ()), *(node.ingredients or ())]
    else:
        texts = [node.label, *(t for s in node.spans for t in (s.start.text, s.end.text))]
    if not _STRUCTURAL.search(" ".join(texts)):  # nearly always: one search
        return None
    for what, text in node_names(node, states=False):
        if name_problem(text, strict=False):
            return f"{what} {shorten(text)!r} holds a tab or a line break"
    return None


def _node_fields(u: FunctionalUnit, name: str) -> Iterator:
    """Field ``name`` of each line's node of ``u`` (objects, states, motion) that has it."""
    for o in u.inputs + u.outputs:
        value = getattr(o, name)
        if value is not None:
            yield value
        for s in o.states:
            value = getattr(s, name)
            if value is not None:
                yield value
    if u.motion is not None:
        value = getattr(u.motion, name)
        if value is not None:
            yield value


def unit_ids(u: FunctionalUnit) -> Iterator[int]:
    return _node_fields(u, "id")


def raw_lines(u: FunctionalUnit) -> Iterator[str]:
    return _node_fields(u, "raw")


def subgraph_problems(sub: Subgraph, *, names: bool = True, strict: bool = True
                      ) -> Iterator[tuple[int | None, str]]:
    """(unit index or None, message) for everything in ``sub`` that cannot be written
    safely as FOON text: unsafe names (unless not ``names``), ids out of range, raw lines
    or headers of more than one line, layout lines that are not blank or ``//``."""
    if _all_clear(sub, strict, names):
        return
    for i, u in enumerate(sub.units):
        for what, text in unit_names(u) if names else ():
            problem = name_problem(text, strict=strict)
            if problem:
                yield i, f"{what} {shorten(text)!r} contains {problem}"
        for ident in unit_ids(u):
            if not 0 <= ident < 10 ** MAX_ID_DIGITS:
                yield i, f"id {shorten(str(ident)) if ident < 10 ** 40 else 'of 40+ digits'} " \
                         f"is not 0 to {MAX_ID_DIGITS} digits"
        for raw in raw_lines(u):
            if line_problem(raw):
                yield i, f"raw line {shorten(raw)!r} holds a line break"
    for h in sub.headers:
        if line_problem(h.text) or not h.text.lstrip().startswith("#"):
            yield None, f"header {shorten(h.text)!r} must be one line starting with '#'"
    for tok in sub.layout or ():
        if tok not in ("#", "U") and tok.strip() not in ("", "//"):
            yield None, f"layout line {shorten(tok)!r} must be '#', 'U', '//' or blank"


def _texts(units) -> tuple[list[str], list[str], list[int]]:
    """Every name (as :func:`unit_names` gives them), raw line and id of ``units``, each
    shared node (object, state, motion) once."""
    names: list[str] = []
    raws: list[str] = []
    ids: list[int] = []
    add, add_raw, add_id = names.append, raws.append, ids.append
    seen: set[int] = set()
    for u in units:
        for o in u.inputs + u.outputs:
            if id(o) in seen:
                continue
            seen.add(id(o))
            add(o.label)
            if o.category is not None:
                add(o.category)
            if o.raw is not None:
                add_raw(o.raw)
            if o.id is not None:
                add_id(o.id)
            for st in o.states:
                if id(st) in seen:  # states are shared too (one per line read)
                    continue
                seen.add(id(st))
                add(st.label)
                names.extend(st.related or ())
                names.extend(st.ingredients or ())
                if st.raw is not None:
                    add_raw(st.raw)
                if st.id is not None:
                    add_id(st.id)
        m = u.motion
        if m is not None and id(m) not in seen:
            seen.add(id(m))
            add(m.label)
            for span in m.spans:
                add(span.start.text)
                add(span.end.text)
            if m.raw is not None:
                add_raw(m.raw)
            if m.id is not None:
                add_id(m.id)
    return names, raws, ids


def names_clear(units, strict: bool = True) -> bool:
    """True when no name of ``units`` has a problem (:func:`name_problem`): one regex
    search over them all, joined by spaces, which no pattern matches or spans."""
    return not (_UNSAFE if strict else _STRUCTURAL).search(" ".join(_texts(units)[0]))


def _all_clear(sub: Subgraph, strict: bool, check_names: bool = True) -> bool:
    """True when nothing in ``sub`` can be a problem: no name (see :func:`names_clear`),
    then :func:`_lines_clear`."""
    names, raws, ids = _texts(sub.units)
    if check_names and (_UNSAFE if strict else _STRUCTURAL).search(" ".join(names)):
        return False
    return _lines_clear(sub, raws, ids)


def _lines_clear(sub: Subgraph, raws: list[str], ids: list[int]) -> bool:
    """No raw line or header of more than one line, every id in range, a layout of
    '#', 'U', '//' and blank lines only."""
    if "\n" in "".join(raws) or (ids and not (0 <= min(ids) and max(ids) < _ID_LIMIT)):
        return False
    return not any(line_problem(h.text) or not h.text.lstrip().startswith("#")
                   for h in sub.headers) and all(
        tok in ("#", "U") or tok.strip() in ("", "//") for tok in sub.layout or ())


def check_writable(sub: Subgraph) -> bool:
    """Raise :class:`UnsafeText` for the first header, layout line, raw line or id that
    cannot be written safely (names are checked as their lines are written, see
    :func:`line_problem_of`). True when no name holds a tab or a line break, so that no
    line written anew needs that check."""
    names, raws, ids = _texts(sub.units)
    if not _lines_clear(sub, raws, ids):
        for i, message in subgraph_problems(sub, names=False):
            where = f"unit {i + 1}: " if i is not None else ""
            raise UnsafeText(f"refusing to write FOON text: {where}{message}")
    return not _STRUCTURAL.search(" ".join(names))


def shorten(text: str, width: int = 40) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def escape_field(text: str) -> str:
    """A provenance file name or source as one tab-free field (see the module doc)."""
    if "\\" not in text and "\t" not in text and "\n" not in text and "\r" not in text:
        return text  # nearly every name: nothing to escape
    out = []
    for i, ch in enumerate(text):
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ch == "\\" and (i + 1 == len(text) or text[i + 1] in _UNESCAPES
                             or text[i + 1] in _ESCAPES):
            out.append("\\\\")
        else:
            out.append(ch)
    return "".join(out)


def unescape_field(text: str) -> str:
    """The inverse of :func:`escape_field`; an unknown escape is kept as written."""
    if "\\" not in text:
        return text
    out = []
    i = 0
    while i < len(text):
        ch = text[i]
        if ch == "\\" and i + 1 < len(text) and text[i + 1] in _UNESCAPES:
            out.append(_UNESCAPES[text[i + 1]])
            i += 2
        else:
            out.append(ch)
            i += 1
    return "".join(out)
