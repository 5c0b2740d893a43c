"""Write a :class:`~foon_tui.model.Subgraph` as FOON text, in either dialect.

A node read from a file keeps its line (``raw``); while the node still says the
same thing in the same dialect, that line is written back as it was, so an
unchanged file comes back byte for byte. Anything edited is written in
canonical form.
"""

from __future__ import annotations

from .model import Dialect, FunctionalUnit, Motion, ObjectNode, State, Subgraph
from .names import UnsafeText, check_writable, escape_field, line_problem_of, unescape_field

__all__ = ["escape_field", "unescape_field", "write_lines", "write_text"]


def _raw_dialect(raw: str) -> Dialect:
    return "indexed" if len(raw) > 1 and raw[1].isdigit() else "unindexed"


def _items(items: tuple[str, ...]) -> str:
    return ",".join(items)


def render_state(s: State, dialect: Dialect) -> str:
    ident = "" if dialect == "unindexed" or s.id is None else str(s.id)
    line = f"S{ident}\t{s.label}"
    if s.related is not None:
        line += f"\t[{_items(s.related)}]"
    elif s.ingredients is not None:
        line += "\t{" + _items(s.ingredients) + "}"
    return line


def render_object_line(o: ObjectNode, dialect: Dialect) -> str:
    if dialect == "unindexed":
        return f"O\t{o.label}"
    ident = "" if o.id is None else str(o.id)
    line = f"O{ident}\t{o.label}\t{1 if o.motion_flag else 0}"
    if o.category:
        line += f"\t{o.category}"
    if o.marked:
        line += "\t!"
    return line


def render_motion(m: Motion, dialect: Dialect) -> str:
    label = m.label + ("*" if m.composite else "")
    if dialect == "unindexed":
        return f"M\t{label}"  # the un-indexed dialect carries no ids and no times
    line = f"M{'' if m.id is None else m.id}\t{label}"
    if m.time_form == "columns" and m.spans:
        line += f"\t{m.spans[0].start.text}\t{m.spans[0].end.text}"
    elif m.time_form == "angle":
        line += "\t" + "\t".join(
            f"<{s.start.text}{s.separator}{s.end.text}>" for s in m.spans
        )
    elif m.time_form == "assumed" and m.spans:
        line += f"\t{m.spans[0].start.text}"
    return line


def _same(node, raw: str) -> bool:
    """Does ``raw``, a line of the dialect being written but not in canonical form, still
    say what ``node`` says? (It is read back.)"""
    from .parse import parse_text  # only for lines that are not canonical

    if isinstance(node, State):
        sub = parse_text(f"O\tx\n{raw}\nM\tm\n").subgraph
        if not sub.units or not sub.units[0].inputs or not sub.units[0].inputs[0].states:
            return False
        again = sub.units[0].inputs[0].states[0]
        return _fields(again) == _fields(node)
    if isinstance(node, ObjectNode):
        sub = parse_text(f"{raw}\nM\tm\n").subgraph
        if not sub.units or not sub.units[0].inputs:
            return False
        return _fields(sub.units[0].inputs[0], "states") == _fields(node, "states")
    if isinstance(node, Motion):
        sub = parse_text(f"{raw}\n").subgraph
        if not sub.units or sub.units[0].motion is None:
            return False
        return _motion_fields(sub.units[0].motion) == _motion_fields(node)
    return False


def _fields(node, *skip: str) -> dict:
    return node.model_dump(exclude={"raw", *skip})


def _motion_fields(m: Motion) -> tuple:
    texts = tuple((s.start.text, s.end.text, s.separator) for s in m.spans)
    return (m.label, m.id, m.composite, m.time_form, texts)


def _line(node, canonical: str, dialect: Dialect, clean: bool = False) -> str:
    """The line to write for ``node``; ``clean``: no name of the file holds a tab or a
    line break (:func:`~foon_tui.names.check_writable`), so a new line needs no check."""
    raw = node.raw
    if raw == canonical:
        return raw
    one_line = raw is not None and "\n" not in raw
    # A line of the other dialect is never the same (merging FOON-111 to FOON.txt's form).
    if one_line and _raw_dialect(raw) == dialect and _same(node, raw):
        return raw
    if clean:
        return canonical
    problem = line_problem_of(node)
    if problem is None:
        return canonical
    if one_line:  # a line read from a file is one line whatever it holds: keep it as written
        return raw
    raise UnsafeText(f"refusing to write FOON text: {problem}")


def render_object(o: ObjectNode, dialect: Dialect, clean: bool = False,
                  states: dict[int, str] | None = None) -> list[str]:
    """An object's lines. Parsed objects are shared between units (and immutable), so
    each is rendered once per dialect: the node's memo keeps its lines under the
    dialect's name. ``states``, id() of a state -> its line, does the same for states,
    which are shared across objects, while the caller keeps them alive."""
    memo = o.memo()
    cached = memo.get(dialect)
    if cached is None:
        cached = [_line(o, render_object_line(o, dialect), dialect, clean)]
        if states is None:
            states = {}
        for s in o.states:
            line = states.get(id(s))
            if line is None:
                line = states[id(s)] = _line(s, render_state(s, dialect), dialect, clean)
            cached.append(line)
        memo[dialect] = cached
    return cached


def render_unit(u: FunctionalUnit, dialect: Dialect, clean: bool,
                states: dict[int, str]) -> list[str]:
    # An object rendered before is read from its memo here, without a call.
    lines: list[str] = []
    for o in u.inputs:
        m = o._memo
        lines += (m.get(dialect) if m else None) or render_object(o, dialect, clean, states)
    if u.motion is not None:
        lines.append(_line(u.motion, render_motion(u.motion, dialect), dialect, clean))
    for o in u.outputs:
        m = o._memo
        lines += (m.get(dialect) if m else None) or render_object(o, dialect, clean, states)
    return lines


def provenance_lines(u: FunctionalUnit, fields: dict[str, str]) -> list[str]:
    """A unit's ``# Provenance:`` lines; ``fields`` keeps each file name and source
    escaped once (most units of a file share them)."""
    out = []
    for p in u.provenance:
        file = p.file or ""
        escaped = fields.get(file)
        if escaped is None:
            escaped = fields[file] = escape_field(file)
        text = f"# Provenance:\t{escaped}:{p.line or 0}"
        source = p.source
        if source:
            escaped = fields.get(source)
            if escaped is None:
                escaped = fields[source] = escape_field(source)
            text += f"\t{escaped}"
        out.append(text)
    return out


def canonical_layout(sub: Subgraph) -> tuple[str, ...]:
    return ("#",) * len(sub.headers) + ("//",) + ("U", "//") * len(sub.units)


def write_lines(sub: Subgraph, dialect: Dialect | None = None) -> list[str]:
    """The file's lines; raises :class:`~foon_tui.names.UnsafeText` for a name with a
    tab or line break in it, which would write fields, lines or units of its own."""
    clean = check_writable(sub)
    d = dialect or sub.dialect
    layout = sub.layout if sub.layout is not None else canonical_layout(sub)
    out: list[str] = []
    units = sub.units
    states: dict[int, str] = {}  # each state's line (see render_object): sub keeps them
    # Each provenance field escaped (see provenance_lines); None: no provenance lines.
    fields: dict[str, str] | None = {} if sub.provenance_comments else None
    h_i = u_i = 0
    for tok in layout:
        if tok == "U":
            if u_i < len(units):
                _write_unit(out, units[u_i], d, clean, states, fields)
                u_i += 1
        elif tok == "#":
            if h_i < len(sub.headers):
                out.append(sub.headers[h_i].text)
                h_i += 1
        else:
            out.append(tok)
    if h_i < len(sub.headers):  # headers added in memory go after the existing ones
        at = _after_headers(layout)
        out[at:at] = [h.text for h in sub.headers[h_i:]]
    for u in sub.units[u_i:]:
        if not out or out[-1].strip() != "//":
            out.append("//")
        _write_unit(out, u, d, clean, states, fields)
        out.append("//")
    return out


def _after_headers(layout: tuple[str, ...]) -> int:
    n = 0
    for tok in layout:
        if tok != "#":
            break
        n += 1
    return n


def _write_unit(out: list[str], u: FunctionalUnit, dialect: Dialect, clean: bool,
                states: dict[int, str], fields: dict[str, str] | None) -> None:
    if fields is not None:
        out += provenance_lines(u, fields)
    out += render_unit(u, dialect, clean, states)


def write_text(sub: Subgraph, dialect: Dialect | None = None) -> str:
    lines = write_lines(sub, dialect)
    if not lines:
        return ""
    nl = sub.newline
    return nl.join(lines) + (nl if sub.final_newline else "")
