"""Video times as annotators write them."""

from __future__ import annotations

import pytest

from foon_tui.times import Reading, TimeFormat, format_time, infer_format, infer_reading, parse_time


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
