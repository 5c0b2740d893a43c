"""The open file's time syntax: new times are written the way the file writes its own."""

from __future__ import annotations

from foon_tui.annotate.document import Document
from foon_tui.annotate.timesyntax import time_format, time_reading
from foon_tui.times import Reading, TimeFormat


def _doc(tmp_path, times: list[tuple[str, str]]) -> Document:
    units = "".join(f"O1\tegg\t1\nS1\twhole\nM1\tcrack\t{a}\t{b}\nO1\tegg\t0\nS2\tcracked\n//\n"
                    for a, b in times)
    path = tmp_path / "f.txt"
    path.write_text("//\n" + units)
    return Document.open(path, "f.txt")


def test_new_times_follow_the_files_syntax(tmp_path):
    assert time_format(None) is TimeFormat.MSS
    assert time_reading(None) is Reading.HUNDREDTHS
    assert time_format(_doc(tmp_path, [("0:01", "0:02")])) is TimeFormat.MSS
    hundredths = _doc(tmp_path, [("0:01", "0:02:50"), ("0:03:10", "0:04")])
    assert time_format(hundredths) is TimeFormat.MSSXX
    hours = _doc(tmp_path, [("1:00:01", "1:00:02")])
    assert time_format(hours) is TimeFormat.HMMSS
