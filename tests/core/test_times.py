"""Video times as annotators write them."""

from __future__ import annotations

import pytest

from foon_tui.times import (
    Reading,
    TimeFormat,
    format_clock,
    format_time,
    infer_format,
    infer_reading,
    parse_clock,
    parse_time,
)


@pytest.mark.parametrize("text,reading,seconds", [
    ("1:05", Reading.HUNDREDTHS, 65),
    ("0:00", Reading.HUNDREDTHS, 0),
    ("12:30", Reading.HUNDREDTHS, 750),
    ("4:21:50", Reading.HUNDREDTHS, 261.5),   # between 4:04 and 4:24 in 0002
    ("0:10:75", Reading.HUNDREDTHS, 10.75),
    ("0:01:46", Reading.HOURS, 106),
    ("1:02:03", Reading.HOURS, 3723),
    ("42", Reading.HUNDREDTHS, 42),
    ("1:05.5", Reading.HUNDREDTHS, 65.5),
])
def test_known_times(text, reading, seconds):
    p = parse_time(text, reading)
    assert p.error is None and p.seconds == pytest.approx(seconds)


@pytest.mark.parametrize("text", ["Assumed", "assumed", "Assume", " Assumed "])
def test_placeholders_are_unknown(text):
    p = parse_time(text)
    assert p.assumed and p.seconds is None and p.error is None


@pytest.mark.parametrize("text,code", [
    ("3:0s7", "FOON401"), ("", "FOON401"), ("1:2:3:4", "FOON401"), ("abc", "FOON401"),
    ("1:116", "FOON403"), ("1:60", "FOON403"), ("1:99:00", "FOON403"),
])
def test_bad_times_explain_themselves(text, code):
    p = parse_time(text)
    assert p.seconds is None and p.code == code and p.error


def test_reading_follows_the_file():
    assert infer_reading(["0:24", "4:21:50", "4:24"]) is Reading.HUNDREDTHS
    assert infer_reading(["0:01:20", "0:01:22", "1:44", "0:02:16"]) is Reading.HOURS
    assert infer_reading(["0:53:75", "0:55:50"]) is Reading.HUNDREDTHS  # 75 can't be seconds
    assert infer_reading(["Assumed"]) is Reading.HUNDREDTHS


def test_marks_use_the_file_precision():
    assert infer_format(["1:05", "Assumed"], Reading.HUNDREDTHS) is TimeFormat.MSS
    assert infer_format(["1:05", "4:21:50"], Reading.HUNDREDTHS) is TimeFormat.MSSXX
    assert infer_format(["0:01:05"], Reading.HOURS) is TimeFormat.HMMSS
    assert format_time(65.4) == "1:05"
    assert format_time(261.5, TimeFormat.MSSXX) == "4:21:50"
    assert format_time(261.0, TimeFormat.MSSXX) == "4:21"
    assert format_time(3723, TimeFormat.HMMSS) == "1:02:03"
    for fmt in TimeFormat:
        for s in (0, 59.99, 61.25, 3599.5):
            reading = Reading.HOURS if fmt is TimeFormat.HMMSS else Reading.HUNDREDTHS
            back = parse_time(format_time(s, fmt), reading).seconds
            assert back == pytest.approx(s, abs=0.5 if fmt is not TimeFormat.MSSXX else 0.006)


# --- clock times: a player's clock and timestamp logs -----------------------------


@pytest.mark.parametrize(
    ("text", "seconds"),
    [
        ("0", 0.0),
        ("12.5", 12.5),
        ("1:05", 65.0),
        ("1:05.25", 65.25),
        ("75:00", 4500.0),
        ("1:02:03", 3723.0),
        ("1:02:03.5", 3723.5),
        (" 0:07 ", 7.0),
        ("0:07,5", 7.5),
    ],
)
def test_parse_clock_accepts_each_form(text: str, seconds: float) -> None:
    assert parse_clock(text) == pytest.approx(seconds)


@pytest.mark.parametrize(
    ("text", "complaint"),
    [
        ("abc", "expected seconds"),
        ("1:75", "seconds 75 in '1:75' are 60 or more"),
        ("1:5", "expected seconds"),
        ("1:60:00", "minutes 60 in '1:60:00' are 60 or more"),
        ("-3", "expected seconds"),
        ("", "expected seconds"),
        ("\u0663:05", "expected seconds"),  # an Arabic-Indic digit: ASCII digits only
        ("9" * 400, "more than 9 digits"),
        ("x" * 5000, r"^bad time 'x{40}\.\.\.': expected seconds"),
        ("1:05:", "expected seconds"),
    ],
)
def test_parse_clock_rejects_with_reason(text: str, complaint: str) -> None:
    with pytest.raises(ValueError, match=complaint):
        parse_clock(text)


@pytest.mark.parametrize("seconds", [0.0, 5.0, 65.25, 599.99, 3723.5, 0.004])
def test_format_clock_round_trips(seconds: float) -> None:
    assert parse_clock(format_clock(seconds)) == pytest.approx(round(seconds, 2))


def test_format_clock_shapes() -> None:
    assert format_clock(65.25) == "1:05.25"
    assert format_clock(3723.5) == "1:02:03.50"
    assert format_clock(59.999) == "1:00.00"  # rounding carries into the minute
