"""Marks from the playhead: reaction offset, the file's syntax and precision, refusals."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from foon_tui.times import Reading, TimeFormat, infer_format, infer_reading, parse_time
from foon_tui.video.marking import (
    MAX_OFFSET_MS,
    MarkRefused,
    check_offset,
    check_span,
    check_start,
    make_mark,
    mark_seconds,
)


@pytest.mark.parametrize(
    ("playhead", "fmt", "text"),
    [
        (65.4, TimeFormat.MSS, "1:05"),
        (65.6, TimeFormat.MSS, "1:06"),  # rounded, not truncated
        (65.43, TimeFormat.MSSXX, "1:05:43"),
        (65.0, TimeFormat.MSSXX, "1:05"),  # files with hundredths write m:ss when xx is 0
        (59.996, TimeFormat.MSSXX, "1:00"),
        (3723.4, TimeFormat.HMMSS, "1:02:03"),
        (65.4, TimeFormat.HMMSS, "0:01:05"),
        (0.2, TimeFormat.MSS, "0:00"),
    ],
)
def test_text_follows_the_file_syntax_and_precision(
    playhead: float, fmt: TimeFormat, text: str
) -> None:
    reading = Reading.HOURS if fmt is TimeFormat.HMMSS else Reading.HUNDREDTHS
    mark = make_mark("start", playhead, fmt=fmt, reading=reading)
    assert mark.text == text
    assert mark.which == "start" and mark.playhead == playhead
    # What the field says is what the file will read back.
    assert parse_time(mark.text, reading).seconds == pytest.approx(mark.seconds)


def test_syntax_comes_from_the_files_own_times() -> None:
    hundredths = ["4:04", "4:21:50", "4:24"]
    fmt = infer_format(hundredths, infer_reading(hundredths))
    assert make_mark("end", 263.456, fmt=fmt, reading=infer_reading(hundredths)).text == "4:23:46"
    hours = ["0:01:46", "0:02:10", "0:03:00"]
    fmt = infer_format(hours, infer_reading(hours))
    assert make_mark("end", 200.4, fmt=fmt, reading=infer_reading(hours)).text == "0:03:20"


def test_reaction_offset_is_subtracted() -> None:
    mark = make_mark("start", 10.0, offset_ms=250, fmt=TimeFormat.MSSXX)
    assert mark.text == "0:09:75"
    assert mark.seconds == pytest.approx(9.75)
    assert "reaction offset 250 ms" in mark.describe(250)
    # A negative offset (marking early on purpose) moves the mark later.
    assert make_mark("start", 10.0, offset_ms=-500, fmt=TimeFormat.MSSXX).text == "0:10:50"


def test_offset_never_goes_before_the_video() -> None:
    assert mark_seconds(0.1, 300) == 0.0
    assert make_mark("start", 0.1, offset_ms=300, fmt=TimeFormat.MSSXX).text == "0:00"


@pytest.mark.parametrize("bad", [MAX_OFFSET_MS + 1, -MAX_OFFSET_MS - 1, 0.25, "250", True])
def test_bad_offsets_are_rejected_with_the_range(bad: object) -> None:
    with pytest.raises((TypeError, ValueError), match="reaction offset"):
        check_offset(bad)  # type: ignore[arg-type]


def test_end_before_start_is_refused() -> None:
    with pytest.raises(MarkRefused, match=r"end 0:04 would come before the start 0:05"):
        make_mark("end", 4.2, start="0:05")
    # Compared after rounding: 4.6 s writes 0:05, which is not before 0:05.
    assert make_mark("end", 4.6, start="0:05").text == "0:05"
    assert make_mark("end", 6.0, start="0:05").text == "0:06"


def test_offset_counts_when_comparing() -> None:
    with pytest.raises(MarkRefused, match="before the start"):
        make_mark("end", 5.2, start="0:05", offset_ms=800)


def test_start_after_end_moves_the_end_to_the_start() -> None:
    # The case: at 0:17.92 with the span 0:13-0:13, re-marking the start.
    mark = make_mark("start", 17.92, end="0:13")
    assert (mark.text, mark.end, mark.old_end) == ("0:18", "0:18", "0:13")
    assert mark.describe() == "start 0:18; end 0:13 moved to 0:18: mark the end again"
    # Compared after rounding, in the file's syntax: 8.2 s writes 0:08, not after 0:08.
    assert make_mark("start", 8.2, end="0:08").end is None
    assert make_mark("start", 7.0, end="0:08").end is None
    hundredths = make_mark("start", 9.5, end="0:09:20", fmt=TimeFormat.MSSXX)
    assert (hundredths.text, hundredths.end) == ("0:09:50", "0:09:50")
    # With the reaction offset the start may land before the end after all.
    assert make_mark("start", 8.4, end="0:08", offset_ms=500).end is None


@pytest.mark.parametrize("other", ["", "  ", "Assumed", "assume", "3:0s7", "1:75"])
def test_no_comparison_against_a_missing_or_broken_time(other: str) -> None:
    assert make_mark("end", 1.0, start=other).text == "0:01"
    assert make_mark("start", 100.0, end=other).text == "1:40"


def test_the_others_reading_is_the_files() -> None:
    # 1:00:00 read as hours is an hour; as hundredths it is one minute.
    assert make_mark("end", 120.0, start="1:00:00", reading=Reading.HUNDREDTHS).text == "2:00"
    with pytest.raises(MarkRefused):
        make_mark("end", 120.0, start="1:00:00", reading=Reading.HOURS)


def test_no_playhead_is_refused() -> None:
    with pytest.raises(MarkRefused, match="load a video"):
        make_mark("start", None)
    with pytest.raises(MarkRefused, match="load a video"):
        make_mark("start", math.nan)
    with pytest.raises(ValueError, match="which"):
        make_mark("middle", 1.0)  # type: ignore[arg-type]


def test_check_span() -> None:
    assert check_span("0:05", "0:07:50", Reading.HUNDREDTHS) == (5.0, pytest.approx(7.5))
    with pytest.raises(MarkRefused, match="no start time"):
        check_span("", "0:07", Reading.HUNDREDTHS)
    with pytest.raises(MarkRefused, match="no start time"):
        check_start("Assumed", Reading.HUNDREDTHS)
    assert check_start("1:00:00", Reading.HOURS) == 3600
    with pytest.raises(MarkRefused, match="no end time"):
        check_span("0:05", "Assumed", Reading.HUNDREDTHS)
    with pytest.raises(MarkRefused, match="'3:0s7' is not a time"):
        check_span("0:01", "3:0s7", Reading.HUNDREDTHS)
    with pytest.raises(MarkRefused, match="not after its start"):
        check_span("0:05", "0:05", Reading.HUNDREDTHS)


@given(
    playhead=st.floats(min_value=0, max_value=20_000, allow_nan=False),
    offset=st.integers(min_value=-MAX_OFFSET_MS, max_value=MAX_OFFSET_MS),
    fmt=st.sampled_from(list(TimeFormat)),
)
def test_mark_is_within_half_a_unit_of_the_offset_playhead(
    playhead: float, offset: int, fmt: TimeFormat
) -> None:
    reading = Reading.HOURS if fmt is TimeFormat.HMMSS else Reading.HUNDREDTHS
    mark = make_mark("start", playhead, offset_ms=offset, fmt=fmt, reading=reading)
    target = max(0.0, playhead - offset / 1000)
    step = 0.01 if fmt is TimeFormat.MSSXX else 1.0
    assert abs(mark.seconds - target) <= step / 2 + 1e-6
    assert parse_time(mark.text, reading).seconds == pytest.approx(mark.seconds)
