"""The quick-entry line: one line of text that becomes a unit.

    bread[whole] + knife^[clean] > slice @ 0:12-0:20 > bread[sliced] + knife[clean]

Grammar (spaces around the signs are optional)::

    line     := objects ">" motion ">" objects
    objects  := object ("+" object)*          (may be empty: the check then says so)
    object   := label ["^"] ["[" state ("," state)* "]"]
    state    := name [ "[" item ("," item)* "]" | "{" item ("," item)* "}" ]
    motion   := label ["*"] ["@" start ["-" end]]

``^`` after a label marks an object that moves (the indexed dialect's flag 1); ``*`` after
the motion a composite motion; a state's ``[x]`` names related objects (``in [bowl]``)
and ``{a,b}`` ingredients (``contains {salt,pepper}``), as in a FOON file. Labels hold any
characters but ``+ > [ ] { } , ^ @``.

:func:`parse_quick` turns a line into a :class:`~foon_tui.annotate.editing.UnitDraft`
(checked afterwards as every draft is), or raises :class:`QuickError` naming the column.
:func:`context_at` says what the text at the cursor is (a label, a state, a related
object, the motion or a time), so the line completes like the form's fields.
"""

from __future__ import annotations

from dataclasses import dataclass

from .editing import ObjectDraft, StateDraft, UnitDraft

OPEN = {"[": "]", "{": "}"}
CLOSE = {"]": "[", "}": "{"}
SIGNS = "+>[]{},^@"
FORMAT = "inputs > motion > outputs, e.g. bread[whole] + knife > slice > bread[sliced]"


class QuickError(ValueError):
    """A line that is not a unit: ``col`` is 1-based, ``message`` says what to do."""

    def __init__(self, col: int, message: str) -> None:
        super().__init__(f"col {col}: {message}")
        self.col = col
        self.message = message


@dataclass(frozen=True)
class Context:
    """What the text at the cursor is: ``kind`` is 'labels' (an object), 'states',
    'relation' (an object named in a state), 'motions' or 'time'; ``side`` 'in' or
    'out' for an object; the text being completed is ``text[start:end]``."""

    kind: str
    start: int
    end: int
    side: str | None = None
    outputs_empty: bool = False  # at the start of an output side with nothing typed


def _brackets(text: str, upto: int | None = None) -> tuple[list[tuple[str, int]], list[int]]:
    """The brackets still open at ``upto`` (opener, position), and the positions of the
    top-level '>' before it; raises on a closer that closes nothing or the wrong one."""
    stack: list[tuple[str, int]] = []
    arrows: list[int] = []
    for i, ch in enumerate(text[:upto]):
        if ch in OPEN:
            stack.append((ch, i))
        elif ch in CLOSE:
            if not stack:
                raise QuickError(i + 1, f"'{ch}' closes nothing (remove it, or open it with "
                                        f"'{CLOSE[ch]}')")
            opener, at = stack.pop()
            if OPEN[opener] != ch:
                raise QuickError(i + 1, f"'{ch}' closes the '{opener}' of col {at + 1} "
                                        f"(close it with '{OPEN[opener]}')")
        elif ch == ">" and not stack:
            arrows.append(i)
    return stack, arrows


def _split(text: str, sep: str, offset: int) -> list[tuple[str, int]]:
    """``text`` split at ``sep`` outside brackets: (part, column of its first character)."""
    parts: list[tuple[str, int]] = []
    depth, start = 0, 0
    for i, ch in enumerate(text):
        if ch in OPEN:
            depth += 1
        elif ch in CLOSE:
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append((text[start:i], offset + start))
            start = i + 1
    parts.append((text[start:], offset + start))
    return parts


def _strip(part: str, col: int) -> tuple[str, int]:
    """``part`` without surrounding spaces, and the column of its first character."""
    lead = len(part) - len(part.lstrip())
    return part.strip(), col + lead


def _name(text: str, col: int, what: str) -> str:
    name = " ".join(text.split())
    if not name:
        raise QuickError(col + 1, f"empty {what}")
    bad = next((ch for ch in name if ch in SIGNS), None)
    if bad is not None:
        raise QuickError(col + 1 + text.index(bad), f"'{bad}' cannot be part of {what} "
                                                    f"'{name}'")
    return name


def _state(part: str, col: int) -> StateDraft:
    text, col = _strip(part, col)
    cut = min((text.find(ch) for ch in OPEN if ch in text), default=-1)
    if cut < 0:
        return StateDraft(_name(text, col, "state"))
    name = _name(text[:cut], col, "state before its '" + text[cut] + "'")
    close = OPEN[text[cut]]
    end = text.rfind(close)
    rest = text[end + 1:].strip()
    if rest:
        raise QuickError(col + end + 2 + text[end + 1:].index(rest[0]),
                         f"'{rest[0]}' after the state's {text[cut]}{close} (use ',' between "
                         "states)")
    items = [_name(i, c, "item") for i, c in _split(text[cut + 1:end], ",", col + cut + 1)]
    return StateDraft(name, text[cut] + ",".join(items) + close)


def _object(part: str, col: int) -> ObjectDraft:
    text, col = _strip(part, col)
    if not text:
        raise QuickError(col + 1, "empty object (a '+' with nothing beside it?)")
    cut = text.find("[")
    if cut >= 0 and "{" in text[:cut]:
        cut = -1
    head = text if cut < 0 else text[:cut]
    moved = head.rstrip().endswith("^")
    if moved:
        head = head.rstrip()[:-1]
    label = _name(head, col, "object label")
    states: list[StateDraft] = []
    if cut >= 0:
        end = text.rfind("]")
        rest = text[end + 1:].strip()
        if rest:
            raise QuickError(col + end + 2 + text[end + 1:].index(rest[0]),
                             f"'{rest[0]}' after the states of '{label}' (use '+' between "
                             "objects)")
        body = text[cut + 1:end]
        if not body.strip():
            raise QuickError(col + cut + 2, f"empty states '[]' of '{label}' (leave the "
                                            "brackets out for none)")
        states = [_state(s, c) for s, c in _split(body, ",", col + cut + 1)]
    elif "{" in text:
        raise QuickError(col + text.index("{") + 1, f"'{{' after '{label}': an object's "
                                                   "states go in [ ]")
    return ObjectDraft(label=label, moved=moved, states=states or [StateDraft()])


def _side(text: str, col: int) -> list[ObjectDraft]:
    if not text.strip():
        return []
    return [_object(p, c) for p, c in _split(text, "+", col)]


def _motion(text: str, col: int) -> tuple[str, str, str]:
    head, _, times = text.partition("@")
    motion = head.strip()
    composite = motion.endswith("*")
    label = _name(motion[:-1] if composite else motion, col + (len(head) - len(head.lstrip())),
                  "motion")
    start = end = ""
    if "@" in text:
        at = col + len(head) + 1
        times = times.strip()
        if not times:
            raise QuickError(at + 1, "no time after '@' (e.g. @ 0:12-0:20, or leave '@' out)")
        if "-" in times:
            start, _, end = (t.strip() for t in times.partition("-"))
        else:
            start, _, end = (t.strip() for t in times.partition(" "))
            end = end.strip()
        for t in (start, end):
            if any(ch.isspace() for ch in t) or any(ch in SIGNS for ch in t):
                raise QuickError(at + 1, f"malformed times '{times}' (expected START-END, "
                                         "e.g. 0:12-0:20)")
    return label + ("*" if composite else ""), start, end


def parse_quick(text: str) -> UnitDraft:
    """The unit a quick-entry line describes; :class:`QuickError` names the column."""
    if not text.strip():
        raise QuickError(1, f"the line is empty: type {FORMAT}")
    if "\t" in text or "\n" in text:
        bad = min(i for i in (text.find("\t"), text.find("\n")) if i >= 0)
        raise QuickError(bad + 1, "tabs and line breaks cannot be in a unit's names")
    stack, arrows = _brackets(text)
    if stack:
        opener, at = stack[-1]
        raise QuickError(at + 1, f"'{opener}' is never closed (close it with '{OPEN[opener]}')")
    if len(arrows) < 2:
        col = arrows[0] + 2 if arrows else len(text) + 1
        missing = "the motion and outputs" if not arrows else "the outputs"
        raise QuickError(col, f"no '>' before {missing}: type {FORMAT}")
    if len(arrows) > 2:
        raise QuickError(arrows[2] + 1, "a third '>': a unit has one motion (inputs > "
                                        "motion > outputs)")
    a, b = arrows
    inputs = _side(text[:a], 0)
    motion, start, end = _motion(text[a + 1:b], a + 1)
    outputs = _side(text[b + 1:], b + 1)
    return UnitDraft(inputs=inputs or [ObjectDraft(states=[StateDraft()])], motion=motion,
                     start=start, end=end,
                     outputs=outputs or [ObjectDraft(states=[StateDraft()])])


def context_at(text: str, cursor: int) -> Context | None:
    """What is being typed at ``cursor``: the span to complete and its kind. None inside
    something broken (a bracket closing nothing)."""
    try:
        stack, arrows = _brackets(text, cursor)
    except QuickError:
        return None
    before = text[:cursor]
    if len(stack) >= 2 or (stack and stack[-1][0] == "{"):  # items of a state
        start = max(before.rfind(ch) for ch in "[{,") + 1
        return Context("relation", _skip(text, start, cursor), cursor)
    segment = len(arrows)
    side = "in" if segment == 0 else "out"
    if stack:  # an object's states
        start = max(before.rfind(ch) for ch in "[,") + 1
        return Context("states", _skip(text, start, cursor), cursor, side)
    begin = arrows[-1] + 1 if arrows else 0
    if segment == 1:
        at = before.find("@", begin)
        if at >= 0:
            return Context("time", at + 1, cursor)
        return Context("motions", _skip(text, begin, cursor), cursor)
    if segment > 2:
        return None
    start = max(before.rfind("+"), before.rfind(">")) + 1
    empty = segment == 2 and not text[begin:].strip()
    return Context("labels", _skip(text, start, cursor), cursor, side, outputs_empty=empty)


def typed_so_far(text: str, cursor: int) -> tuple[list[ObjectDraft], str]:
    """(inputs, motion) typed before ``cursor``, for predictions while the line is being
    typed: what does not parse yet counts as not typed."""
    try:
        _, arrows = _brackets(text, cursor)
        inputs = _side(text[:arrows[0]], 0) if arrows else []
    except QuickError:
        return [], ""
    motion = ""
    if len(arrows) >= 2:
        try:
            motion = _motion(text[arrows[0] + 1:arrows[1]], arrows[0] + 1)[0]
        except QuickError:
            pass
    return inputs, motion


def _skip(text: str, start: int, end: int) -> int:
    while start < end and text[start] == " ":
        start += 1
    return start


def draft_text(obj: ObjectDraft) -> str:
    """An object as the quick line writes it: ``egg[beaten, in [bowl]]``."""
    states = [s.label + (f" {s.relation}" if s.relation else "") for s in obj.states
              if s.label.strip()]
    return obj.label + ("^" if obj.moved else "") + (f"[{', '.join(states)}]" if states else "")
