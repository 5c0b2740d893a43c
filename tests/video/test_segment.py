"""ELAN segmentation and VIA's add-at-playhead, on a file's (start, end) spans."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from foon_tui.times import Reading, TimeFormat, parse_time
from foon_tui.video.marking import MarkRefused
from foon_tui.video.segment import (
    Segmentation,
    SpanChange,
    add_at_playhead,
    contiguous_spans,
    insertion_point,
)


def test_boundaries_end_one_unit_and_start_the_next() -> None:
    seg = Segmentation([("", ""), ("", ""), ("", "")], fmt=TimeFormat.MSSXX)
    first = seg.boundary(1.0)
    assert first.changes == (SpanChange(0, "start", "0:01"),) and first.current == 0
    second = seg.boundary(2.504)
    assert second.changes == (SpanChange(0, "end", "0:02:50"), SpanChange(1, "start", "0:02:50"))
    assert second.current == 1
    seg.boundary(4.0)
    seg.boundary(6.25)
    # Past the last unit: the next boundary's start goes to a unit to be added.
    assert seg.spans == [("0:01", "0:02:50"), ("0:02:50", "0:04"), ("0:04", "0:06:25"),
                         ("0:06:25", "")]
    assert seg.current == 3
    assert seg.boundary(7.0).describe() == "unit 4 end 0:07; unit 5 start 0:07 (new unit)"


def test_a_new_unit_past_the_end_is_flagged() -> None:
    seg = Segmentation([("0:01", "")], fmt=TimeFormat.MSS)
    b = seg.boundary(3.2)
    assert b.changes == (SpanChange(0, "end", "0:03"), SpanChange(1, "start", "0:03", new=True))
    assert b.describe() == "unit 1 end 0:03; unit 2 start 0:03 (new unit)"
    assert len(seg.spans) == 2


def test_starting_from_a_unit_that_has_a_start() -> None:
    seg = Segmentation([("0:01", "0:02"), ("0:05", "0:06"), ("0:09", "0:10")], current=1)
    b = seg.boundary(7.4)
    # The old end of unit 2 is replaced; unit 3's old end (0:10) still comes after 0:07.
    assert b.changes == (SpanChange(1, "end", "0:07"), SpanChange(2, "start", "0:07"))
    b = seg.boundary(12.0)
    # Unit 3's end (0:10) is replaced by the boundary; a new unit 4 starts there.
    assert b.changes[0] == SpanChange(2, "end", "0:12")
    assert seg.spans[:3] == [("0:01", "0:02"), ("0:05", "0:07"), ("0:07", "0:12")]


def test_the_next_units_old_end_before_the_boundary_is_cleared() -> None:
    seg = Segmentation([("0:01", ""), ("0:02", "0:03")])
    b = seg.boundary(4.0)
    assert SpanChange(1, "end", "") in b.changes
    assert seg.spans == [("0:01", "0:04"), ("0:04", "")]


def test_a_boundary_before_the_current_start_is_refused() -> None:
    seg = Segmentation([("0:05", "")])
    with pytest.raises(MarkRefused, match=r"boundary 0:03 is before unit 1's start 0:05"):
        seg.boundary(3.0)
    assert seg.spans == [("0:05", "")] and seg.current == 0  # nothing changed
    with pytest.raises(MarkRefused, match="no playhead"):
        seg.boundary(None)


def test_reaction_offset_applies_to_boundaries() -> None:
    assert contiguous_spans([1.0, 3.0], offset_ms=500, fmt=TimeFormat.MSSXX) == \
        [("0:00:50", "0:02:50")]


def test_hours_syntax() -> None:
    spans = contiguous_spans([59.6, 3601.0], fmt=TimeFormat.HMMSS, reading=Reading.HOURS)
    assert spans == [("0:01:00", "1:00:01")]


@given(st.lists(st.floats(min_value=0, max_value=7200, allow_nan=False), min_size=2,
                max_size=30).map(sorted),
       st.sampled_from(list(TimeFormat)))
def test_spans_are_contiguous_and_ordered(playheads: list[float], fmt: TimeFormat) -> None:
    reading = Reading.HOURS if fmt is TimeFormat.HMMSS else Reading.HUNDREDTHS
    spans = contiguous_spans(playheads, fmt=fmt, reading=reading)
    assert len(spans) == len(playheads) - 1
    for (a, b), (c, _d) in zip(spans, spans[1:], strict=False):
        assert b == c
    for a, b in spans:
        assert parse_time(a, reading).seconds <= parse_time(b, reading).seconds


def test_the_current_unit_must_be_in_the_file() -> None:
    with pytest.raises(ValueError, match="unit 4 is not in a file of 2 units"):
        Segmentation([("", ""), ("", "")], current=3)


def test_add_at_playhead_goes_in_time_order() -> None:
    spans = [("0:01", "0:02"), ("0:05", "0:06"), ("0:09", "0:10")]
    assert add_at_playhead(spans, 6.0) == (2, "0:06")
    assert add_at_playhead(spans, 0.4) == (0, "0:00")
    assert add_at_playhead(spans, 30.0) == (3, "0:30")
    assert add_at_playhead(spans, 5.0) == (2, "0:05")  # same start: after it
    # No known start at all: after the current unit, else at the end.
    blank = [("", ""), ("Assumed", "Assumed"), ("", "")]
    assert insertion_point(blank, 3.0, current=0) == 1
    assert insertion_point(blank, 3.0) == 3
    with pytest.raises(MarkRefused):
        add_at_playhead(spans, None)
