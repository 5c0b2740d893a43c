"""The parser on small hand-written inputs: every dialect quirk, every syntax diagnostic."""

from __future__ import annotations

import pytest

from foon_tui.parse import parse_bytes, parse_text, read_file
from foon_tui.times import Reading
from foon_tui.write import write_text
from tests.helpers.fixtures import foon_text


def parse(text: str):
    return parse_text(text, "t.txt")


def places(result) -> list[tuple[int, int, str]]:
    return sorted((d.line, d.col, d.code) for d in result.diagnostics)


UNIT = foon_text("one-unit.txt")


# --- layout quirks -------------------------------------------------------------

def test_crlf_is_read_and_kept():
    r = parse(UNIT.replace("\n", "\r\n"))
    assert r.diagnostics == []
    assert r.subgraph.newline == "\r\n"
    (u,) = r.subgraph.units
    assert u.inputs[0].label == "bowl" and u.motion.label == "pour"
    assert u.inputs[0].states[0].label == "empty"  # no stray '\r' in labels
    assert write_text(r.subgraph) == UNIT.replace("\n", "\r\n")


def test_missing_final_newline():
    text = UNIT.rstrip("\n")
    r = parse(text)
    assert r.diagnostics == [] and len(r.subgraph.units) == 1
    assert r.subgraph.final_newline is False
    assert write_text(r.subgraph) == text


def test_missing_final_separator_still_closes_the_unit():
    r = parse("O1\tbowl\t0\nM1\tmix\t0:01\t0:02\nO1\tbowl\t0\nS1\tmixed\n")
    assert len(r.subgraph.units) == 1 and r.unit_spans == [(1, 4)]
    assert r.subgraph.units[0].outputs[0].states[0].label == "mixed"


def test_missing_leading_separator_and_doubled_separators():
    r = parse("O\tbowl\nM\tmix\nO\tbowl\n//\n//\nO\tcup\nM\tfill\nO\tcup\n//\n")
    assert r.diagnostics == []
    assert [u.motion.label for u in r.subgraph.units] == ["mix", "fill"]
    assert r.unit_spans == [(1, 3), (6, 8)]
    assert write_text(r.subgraph) == "O\tbowl\nM\tmix\nO\tbowl\n//\n//\nO\tcup\nM\tfill\nO\tcup\n//\n"


def test_leading_separator_and_header():
    text = "# Source:\thttps://example.org/v\n//\nO\tbowl\nM\tmix\nO\tbowl\n//\n"
    r = parse(text)
    assert r.subgraph.header("Source") == ["https://example.org/v"]
    assert r.subgraph.units[0].provenance[0].source == "https://example.org/v"
    assert r.subgraph.units[0].provenance[0].line == 3
    assert write_text(r.subgraph) == text


def test_trailing_tabs_and_spaces_inside_lists():
    r = parse("O1\tbowl\t0\t\nS1\tin\t[ pot ]\t\nS2\tcontains\t{salt , pepper }  \n"
              "M1\tmix \t0:01\t0:02\t\nO1\tbowl \t0\n")
    assert r.diagnostics == []
    (u,) = r.subgraph.units
    bowl = u.inputs[0]
    assert bowl.label == "bowl" and bowl.motion_flag is False
    assert bowl.states[0].related == ("pot",)
    assert bowl.states[1].ingredients == ("salt", "pepper")
    assert u.motion.label == "mix" and u.motion.spans[0].end.seconds == 2
    assert u.outputs[0].label == "bowl"


def test_labels_with_capital_o_s_m_are_labels():
    r = parse("O\tOnion\nS\tSliced\nS\tin\t[Mug]\nM\tMash\nO\tSoup\nS\tOily\n")
    assert r.diagnostics == []
    (u,) = r.subgraph.units
    assert [o.label for o in u.inputs] == ["Onion"]
    assert [s.label for s in u.inputs[0].states] == ["Sliced", "in"]
    assert u.inputs[0].states[1].related == ("Mug",)
    assert u.motion.label == "Mash" and u.outputs[0].label == "Soup"


def test_dialects_are_told_apart():
    assert parse(UNIT).subgraph.dialect == "indexed"
    assert parse("O\tbowl\nM\tmix\nO\tbowl\n").subgraph.dialect == "unindexed"


def test_composite_motion_and_ingredient_multiset():
    r = parse("O1\tbowl\t0\nS1\tcontains\t{sugar,sugar}\nM1\tadd*\t0:01\t0:09\nO1\tbowl\t0\n")
    assert r.diagnostics == []  # {a,a} is a multiset: sugar added twice
    u = r.subgraph.units[0]
    assert u.motion.label == "add" and u.motion.composite
    assert u.inputs[0].states[0].ingredients == ("sugar", "sugar")


# --- times -----------------------------------------------------------------------

def times(text: str) -> list[tuple]:
    r = parse(f"O1\tbowl\t0\nM1\tmix\t{text}\nO1\tbowl\t0\n")
    m = r.subgraph.units[0].motion
    return [(s.start.seconds, s.end.seconds) for s in m.spans], m.time_form, places(r)


def test_time_m_ss():
    assert times("1:05\t1:09") == ([(65, 69)], "columns", [])


def test_time_m_ss_xx_between_m_ss_times():
    text = ("O1\tbowl\t0\nM1\tmix\t4:04\t4:21:50\nO1\tbowl\t0\n//\n"
            "O1\tbowl\t0\nM1\tmix\t4:21:50\t4:24\nO1\tbowl\t0\n")
    r = parse(text)
    spans = [u.motion.spans[0] for u in r.subgraph.units]
    assert spans[0].end.seconds == pytest.approx(261.5)
    assert spans[1].start.seconds == pytest.approx(261.5) and spans[1].end.seconds == 264


def test_time_h_mm_ss_in_files_that_write_hours():
    text = ("O1\tbowl\t0\nM1\tmix\t0:01:46\t0:02:24\nO1\tbowl\t0\n//\n"
            "O1\tbowl\t0\nM1\tmix\t5:02\t5:14\nO1\tbowl\t0\n//\n"
            "O1\tbowl\t0\nM1\tmix\t0:05:22\t0:05:38\nO1\tbowl\t0\n")
    r = parse(text)
    starts = [u.motion.spans[0].start.seconds for u in r.subgraph.units]
    assert starts == [106, 302, 322]


def test_reading_can_be_fixed_for_one_unit():
    unit = "O1\tbowl\t0\nM1\tmix\t0:42:50\t0:44:50\nO1\tbowl\t0\n"
    hours = parse_text(unit, "u", Reading.HOURS).subgraph.units[0].motion.spans[0]
    hundredths = parse_text(unit, "u", Reading.HUNDREDTHS).subgraph.units[0].motion.spans[0]
    assert hours.start.seconds == 42 * 60 + 50
    assert hundredths.start.seconds == pytest.approx(42.5)


@pytest.mark.parametrize("word", ["Assumed", "assumed", "Assume"])
def test_assumed_placeholders(word):
    spans, form, diags = times(f"{word}\t{word}")
    assert spans == [(None, None)] and form == "columns" and diags == []


def test_single_assumed_field():
    r = parse("O1\tbowl\t0\nM1\tmix\tAssumed\nO1\tbowl\t0\n")
    m = r.subgraph.units[0].motion
    assert m.time_form == "assumed" and m.spans[0].start.assumed and r.diagnostics == []


def test_angle_times_comma_dash_and_several_intervals():
    spans, form, diags = times("<0:05,0:09>\t<1:00-1:05>")
    assert form == "angle" and diags == []
    assert spans == [(5, 9), (60, 65)]
    r = parse("O1\tbowl\t0\nM1\tmix\t<0:05,0:09>\t<1:00-1:05>\nO1\tbowl\t0\n")
    assert [s.separator for s in r.subgraph.units[0].motion.spans] == [",", "-"]
    assert write_text(r.subgraph) == "O1\tbowl\t0\nM1\tmix\t<0:05,0:09>\t<1:00-1:05>\nO1\tbowl\t0\n"


def test_no_times():
    assert times("")[:2] == ([], "none")


# --- syntax diagnostics, each at its exact line:col ----------------------------------

@pytest.mark.parametrize(
    "text, expected",
    [
        # unknown line kind
        ("O1\tbowl\t0\nX\tfoo\nM1\tmix\t0:01\t0:02\nO1\tbowl\t0\n", [(2, 1, "FOON101")]),
        # missing labels: object, state, motion
        ("O1\t\t0\nM1\tmix\t0:01\t0:02\nO1\tbowl\t0\n", [(1, 3, "FOON102")]),
        ("O1\tbowl\t0\nS12\t\nM1\tmix\nO1\tbowl\t0\n", [(2, 4, "FOON102")]),
        ("O1\tbowl\t0\nM7\t\t0:01\t0:02\nO1\tbowl\t0\n", [(2, 3, "FOON102")]),
        # non-numeric id
        ("O1x\tbowl\t0\nM1\tmix\nO1\tbowl\t0\n", [(1, 2, "FOON103")]),
        # motion flag: wrong and missing
        ("O12\tbowl\t00\nM1\tmix\nO12\tbowl\t0\n", [(1, 10, "FOON104")]),
        ("O12\tbowl\nM1\tmix\nO12\tbowl\t0\n", [(1, 9, "FOON104")]),
        # state before any object
        ("S1\tempty\nO1\tbowl\t0\nM1\tmix\nO1\tbowl\t0\n", [(1, 1, "FOON105")]),
        # unclosed, empty, trailing comma, empty item, repeated related object
        ("O1\tbowl\t0\nS3\tin\t[pot\nM1\tmix\nO1\tbowl\t0\n", [(2, 7, "FOON106")]),
        ("O1\tbowl\t0\nS3\tin\t[]\nM1\tmix\nO1\tbowl\t0\n", [(2, 7, "FOON107")]),
        ("O1\tbowl\t0\nS3\tcontains\t{a,b,}\nM1\tmix\nO1\tbowl\t0\n", [(2, 13, "FOON108")]),
        ("O1\tbowl\t0\nS3\tcontains\t{a,,b}\nM1\tmix\nO1\tbowl\t0\n", [(2, 13, "FOON108")]),
        ("O1\tbowl\t0\nS3\tin\t[a,a]\nM1\tmix\nO1\tbowl\t0\n", [(2, 7, "FOON109")]),
        # malformed lines: a list without brackets, two list fields, three time fields
        ("O1\tbowl\t0\nS3\tin\tpot\nM1\tmix\nO1\tbowl\t0\n", [(2, 7, "FOON110")]),
        ("O1\tbowl\t0\nS3\tin\t[a]\t[b]\nM1\tmix\nO1\tbowl\t0\n", [(2, 7, "FOON110")]),
        ("O1\tbowl\t0\nM1\tmix\t0:01\t0:02\t0:03\nO1\tbowl\t0\n", [(2, 8, "FOON110")]),
        # two motions in one unit
        ("O1\tbowl\t0\nM1\tmix\nM2\tstir\nO1\tbowl\t0\n", [(3, 1, "FOON204")]),
        # malformed times: typo, bad angle group; seconds of 60 or more
        ("O1\tbowl\t0\nM19\tcrack\t3:00\t3:0s7\nO1\tbowl\t0\n", [(2, 16, "FOON401")]),
        ("O1\tbowl\t0\nM1\tmix\t<0:05,0:09\nO1\tbowl\t0\n", [(2, 8, "FOON401")]),
        ("O1\tbowl\t0\nM1\tmix\t1:00\t1:116\nO1\tbowl\t0\n", [(2, 13, "FOON403")]),
        ("O1\tbowl\t0\nM1\tmix\t0:61\t1:16\nO1\tbowl\t0\n", [(2, 8, "FOON403")]),
    ],
)
def test_syntax_diagnostic_place(text, expected):
    assert places(parse(text)) == expected


def test_diagnostics_name_the_path_and_fix():
    (d,) = parse("O1\tbowl\t0\nS3\tin\t[]\nM1\tmix\nO1\tbowl\t0\n").diagnostics
    assert str(d).startswith("t.txt:2:7: FOON107 ")
    assert "name at least one item" in d.message


def test_invalid_utf8_binary_and_empty_input():
    r = parse_bytes(b"O\tbowl\nM\tmix\nO\tbo\xffwl\n", "x.txt")
    assert [(d.line, d.col, d.code) for d in r.diagnostics] == [(3, 5, "FOON111")]
    assert len(r.subgraph.units) == 1
    r = parse_bytes(b"O\tbowl\x00\n", "x.txt")
    assert [d.code for d in r.diagnostics] == ["FOON112"]
    r = parse_bytes(b"", "x.txt")
    assert r.diagnostics == [] and r.subgraph.units == ()
    r = parse_bytes(b"\xef\xbb\xbfO\tbowl\nM\tmix\nO\tbowl\n", "bom.txt")
    assert r.diagnostics == [] and r.subgraph.units[0].inputs[0].label == "bowl"


def test_unreadable_file_is_a_diagnostic(tmp_path):
    r = read_file(tmp_path / "missing.txt")
    assert [d.code for d in r.diagnostics] == ["FOON100"]
    assert "cannot read file" in r.diagnostics[0].message


def test_node_lines_follow_the_file():
    text = "# h\n//\nO1\tbowl\t0\nS1\tempty\n\nO2\tegg\t1\nM1\tcrack\t0:01\t0:02\nO1\tbowl\t0\nS2\tx\n//\n"
    r = parse(text)
    (ul,) = r.lines
    assert (ul.start, ul.motion, ul.end) == (3, 7, 9)
    assert [(o.line, o.state_lines) for o in ul.inputs] == [(3, [4]), (6, [])]
    assert [(o.line, o.state_lines) for o in ul.outputs] == [(8, [9])]


@pytest.mark.parametrize("fast", [True, False])
def test_a_file_with_very_many_nodes_leaves_the_caches_empty(monkeypatch, fast):
    """What comes after a very large file (the index, the search) reuses the memory of its
    lines, rather than asking for more while the caches still hold them."""
    from foon_tui import parse

    monkeypatch.setattr(parse, "_TRIM_AFTER_PARSE", 5)
    parse.clear_caches()
    text = "".join(f"//\nO\titem {k}\nS\tstate {k}\nM\tmix\nO\tdone {k}\n" for k in range(8))
    result = parse_text(text + "//\n" + ("" if fast else "junk\n"), "big.txt")
    assert len(result.subgraph.units) == 8
    assert len(parse._OBJECTS) == len(parse._STATES) == 0
    small = parse_text("//\nO\tsalt\nS\tdry\nM\tmix\nO\tdone\n//\n", "small.txt")
    assert small.ok and len(parse._OBJECTS) == 2  # a smaller file's stay for the next
