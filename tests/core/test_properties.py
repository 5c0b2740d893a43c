"""Property tests: junk never raises; generated subgraphs survive write -> read."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from foon_tui.model import (
    FunctionalUnit,
    Motion,
    MotionRates,
    ObjectNode,
    State,
    Subgraph,
    TimePoint,
    TimeSpan,
)
from foon_tui.parse import parse_bytes, parse_text
from foon_tui.validate import ValidationContext, validate, validate_unit_text
from foon_tui.write import write_text

SETTINGS = settings(max_examples=200, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])

CONTEXT = ValidationContext(
    labels={"bowl": 5, "egg": 3, "cinnamon": 2, "tabasco sauce": 1},
    states={"empty": 2, "whole": 1}, motions={"mix": 4, "pour": 2},
    rates=MotionRates(rates={"mix": 0.5}), objects={"stove"}, names={"ramen"},
)

# Pieces that look like FOON so that the junk reaches deep into the parser.
FOON_BITS = st.sampled_from([
    "O", "O1", "S", "S12", "M", "M3", "//", "#", "# Source:", "\t", "\n", "\r\n", " ",
    "[", "]", "{", "}", ",", "<", ">", "-", ":", "*", "!", "0", "1", "00", "Assumed",
    "assume", "0:05", "1:116", "3:0s7", "0:42:50", "1:00:00", "bowl", "in", "contains",
    "\ufeff", "\x00", "\xff", "é",
])
JUNK_TEXT = st.one_of(st.text(max_size=300), st.lists(FOON_BITS, max_size=80).map("".join))


@SETTINGS
@given(JUNK_TEXT)
def test_any_text_parses_and_validates_without_raising(text):
    result = parse_text(text, "junk.txt")
    for context in (None, CONTEXT):
        diags = validate(result, context)
        assert all(d.line >= 1 and d.col >= 1 for d in diags)
        assert [(d.line, d.col, d.code) for d in diags] == \
            sorted((d.line, d.col, d.code) for d in diags)
    validate_unit_text(text, CONTEXT, first_line=10)


@SETTINGS
@given(st.one_of(st.binary(max_size=300), JUNK_TEXT.map(lambda t: t.encode("utf-8"))))
def test_any_bytes_parse_and_validate_without_raising(data):
    result = parse_bytes(data, "junk.bin")
    validate(result, CONTEXT)


# --- generated subgraphs -------------------------------------------------------------------

WORD = st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=8)
# Labels as annotators write them: words, spaces, hyphens, capitals (also O, S and M).
LABEL = st.lists(WORD, min_size=1, max_size=3).map(" ".join) | st.sampled_from(
    ["Onion", "Salt", "Mug", "pick-and-place", "egg white and yolk", "O", "S", "M"])
ITEMS = st.lists(LABEL, min_size=1, max_size=3).map(tuple)


@st.composite
def states(draw, indexed: bool):
    label = draw(LABEL)
    kind = draw(st.sampled_from(["plain", "related", "ingredients"]))
    ident = draw(st.integers(0, 500)) if indexed else None
    if kind == "related":
        return State(label=label, id=ident, related=tuple(dict.fromkeys(draw(ITEMS))))
    if kind == "ingredients":  # a multiset: repeats allowed
        return State(label=label, id=ident, ingredients=draw(ITEMS))
    return State(label=label, id=ident)


@st.composite
def objects(draw, indexed: bool):
    return ObjectNode(
        label=draw(LABEL),
        id=draw(st.integers(0, 999)) if indexed else None,
        motion_flag=draw(st.booleans()) if indexed else None,
        states=tuple(draw(st.lists(states(indexed), max_size=3))),
    )


def point(seconds: int | None) -> TimePoint:
    if seconds is None:
        return TimePoint(text="Assumed", assumed=True)
    return TimePoint(text=f"{seconds // 60}:{seconds % 60:02d}", seconds=float(seconds))


@st.composite
def motions(draw, indexed: bool):
    label = draw(LABEL)
    composite = draw(st.booleans())
    if not indexed:
        return Motion(label=label, composite=composite)
    form = draw(st.sampled_from(["none", "columns", "angle", "assumed"]))
    ident = draw(st.integers(0, 99))
    times = st.one_of(st.none(), st.integers(0, 5999))
    if form == "columns":
        spans = (TimeSpan(start=point(draw(times)), end=point(draw(times))),)
    elif form == "angle":
        spans = tuple(
            TimeSpan(start=point(draw(st.integers(0, 5999))),
                     end=point(draw(st.integers(0, 5999))), separator=draw(st.sampled_from(",-")))
            for _ in range(draw(st.integers(1, 3))))
    elif form == "assumed":
        p = point(None)
        spans = (TimeSpan(start=p, end=p),)
    else:
        spans = ()
    return Motion(label=label, id=ident, composite=composite, spans=spans, time_form=form)


@st.composite
def subgraphs(draw):
    indexed = draw(st.booleans())
    units = draw(st.lists(
        st.builds(FunctionalUnit,
                  inputs=st.lists(objects(indexed), min_size=1, max_size=3).map(tuple),
                  motion=motions(indexed),
                  outputs=st.lists(objects(indexed), min_size=1, max_size=3).map(tuple)),
        min_size=1, max_size=4))
    return Subgraph(dialect="indexed" if indexed else "unindexed", units=tuple(units),
                    newline=draw(st.sampled_from(["\n", "\r\n"])))


def _times(sub: Subgraph) -> list:
    return [[(s.start.text, s.start.seconds, s.end.text, s.end.seconds, s.separator)
             for s in u.motion.spans] for u in sub.units]


@SETTINGS
@given(subgraphs())
def test_generated_subgraphs_survive_write_then_read(sub):
    text = write_text(sub)
    result = parse_text(text, "gen.txt")
    back = result.subgraph
    assert not [d for d in result.diagnostics if d.code != "FOON109"], text
    assert back.dialect == sub.dialect
    assert [u.key for u in back.units] == [u.key for u in sub.units]
    assert _times(back) == _times(sub)
    assert [u.motion.composite for u in back.units] == [u.motion.composite for u in sub.units]
    assert write_text(back) == text
    # and the other dialect keeps what identifies each unit
    other = "unindexed" if sub.dialect == "indexed" else "indexed"
    again = parse_text(write_text(sub, other), "other.txt").subgraph
    assert [u.key for u in again.units] == [u.key for u in sub.units]
    validate(result, CONTEXT)
