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


def test_a_new_file_keeps_the_syntax_chosen_for_it(tmp_path):
    from foon_tui.annotate.session import Session
    from foon_tui.annotate.workspace import open_workspace
    from foon_tui.parse import read_file
    from foon_tui.video.marking import make_mark
    from tests.helpers.app import demo_copy

    root = demo_copy(tmp_path)
    s = Session(open_workspace(root))
    s.load()
    doc = s.new_document("hundredths.txt", times=TimeFormat.MSSXX)
    assert time_format(doc) is TimeFormat.MSSXX and time_reading(doc) is Reading.HUNDREDTHS
    # issue 9: a mark at 1.24 s was written 0:01 and 12.92 s 0:13 in a new file
    start = make_mark("start", 1.24, fmt=time_format(doc), reading=time_reading(doc))
    end = make_mark("end", 12.92, fmt=time_format(doc), reading=time_reading(doc),
                    start=start.text)
    assert (start.text, end.text) == ("0:01:24", "0:12:92")
    unit = parse_unit(f"O1\tegg\t1\nS1\twhole\nM1\tcrack\t{start.text}\t{end.text}\n"
                      "O1\tegg\t0\nS2\tcracked\n")
    doc.add_unit(unit)
    s.save(doc)
    # on disk the file says how its times read, so 0:01:24 is never taken for h:mm:ss
    text = doc.path.read_text()
    assert text.startswith("# Times:\tm:ss:xx\n")
    again = read_file(doc.path, "hundredths.txt")
    span = again.subgraph.units[0].motion.spans[0]
    assert (span.start.seconds, span.end.seconds) == (1.24, 12.92)
    assert time_format(Document.open(doc.path, "h.txt")) is TimeFormat.MSSXX
    # without the header, a file of only three-part times reads them as hours
    bare = tmp_path / "bare.txt"
    bare.write_text(text.split("\n", 1)[1].replace("0:12:92", "0:01:30"))
    assert read_file(bare, "bare.txt").subgraph.units[0].motion.spans[0].start.seconds == 84
    (tmp_path / "kept.txt").write_text("# Times: m:ss:xx\n" + bare.read_text())
    assert read_file(tmp_path / "kept.txt", "k.txt").subgraph.units[0].motion.spans[0] \
        .start.seconds == 1.24


def test_time_precision_in_foon_toml_is_the_default_for_new_files(tmp_path):
    from foon_tui.annotate.session import Session
    from foon_tui.annotate.workspace import open_workspace
    from tests.helpers.app import demo_copy

    root = demo_copy(tmp_path)
    toml = root / "foon.toml"
    toml.write_text(toml.read_text().replace('[editor]\n', '[editor]\ntime_precision = "h:mm:ss"\n'))
    s = Session(open_workspace(root))
    assert time_format(s.new_document("a.txt")) is TimeFormat.HMMSS
    assert time_format(s.new_document("b.txt", times=TimeFormat.MSS)) is TimeFormat.MSS
    assert time_format(s.new_document("c.txt", dialect="unindexed")) is TimeFormat.MSS


def parse_unit(text: str):
    from foon_tui.parse import parse_text

    return parse_text("//\n" + text + "//\n").subgraph.units[0]
