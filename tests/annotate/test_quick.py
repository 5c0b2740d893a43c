"""The quick-entry line: one line of text -> a unit draft, errors that name the column,
and what the text at the cursor is (for completion inside the line)."""

from __future__ import annotations

import pytest

from foon_tui.annotate.editing import draft_lines
from foon_tui.annotate.quick import QuickError, context_at, draft_text, parse_quick
from foon_tui.parse import parse_text


def unit_of(line: str, dialect: str = "indexed"):
    lines, _ = draft_lines(parse_quick(line), dialect, None)
    result = parse_text("//\n" + "\n".join(lines) + "\n//\n", "quick.txt")
    assert not [d for d in result.diagnostics if d.is_error], result.diagnostics
    return result.subgraph.units[0]


def shown(objs) -> list[str]:
    return [o.label + "".join(f" ({s.label}{'' if s.related is None else s.related}"
                              f"{'' if s.ingredients is None else s.ingredients})"
                              for s in o.states) for o in objs]


def test_the_issues_example_becomes_the_unit_it_says():
    u = unit_of("bread[whole] + knife[clean] > slice > bread[sliced] + knife[clean]")
    assert shown(u.inputs) == ["bread (whole)", "knife (clean)"]
    assert u.motion.label == "slice" and not u.motion.spans
    assert shown(u.outputs) == ["bread (sliced)", "knife (clean)"]


def test_relations_ingredients_flags_composite_and_times():
    u = unit_of("egg^[beaten, in [bowl]] +frying pan[contains {butter, salt}]>"
                "pour* @ 1:02-1:07 > frying pan[contains {butter,salt,egg}]")
    assert shown(u.inputs) == ["egg (beaten) (in('bowl',))",
                               "frying pan (contains('butter', 'salt'))"]
    assert [o.motion_flag for o in u.inputs] == [True, False]  # ^: it moves
    assert u.motion.composite and u.motion.label == "pour"
    assert (u.motion.spans[0].start.text, u.motion.spans[0].end.text) == ("1:02", "1:07")
    assert shown(u.outputs) == ["frying pan (contains('butter', 'salt', 'egg'))"]
    d = parse_quick("a > m @ 0:01 0:03 > b")
    assert (d.start, d.end) == ("0:01", "0:03")
    assert unit_of("  tea bag  +  cup [empty] > steep > tea").inputs[0].label == "tea bag"


def test_a_side_may_be_empty_and_the_check_then_says_so():
    d = parse_quick(" > boil > egg[boiled]")
    assert len(d.inputs) == 1 and d.inputs[0].blank  # an empty row, as a new unit has
    assert d.outputs[0].label == "egg"


@pytest.mark.parametrize("line, col, says", [
    ("", 1, "the line is empty"),
    ("bread > slice", 8, "no '>' before the outputs"),
    ("bread", 6, "no '>' before the motion and outputs"),
    ("a > b > c > d", 11, "a third '>'"),
    ("bread[whole > slice > x", 6, "'[' is never closed (close it with ']')"),
    ("bread] > a > b", 6, "']' closes nothing"),
    ("a[in [b}] > m > c", 8, "'}' closes the '[' of col 6"),
    ("a + + b > m > c", 5, "empty object"),
    ("a[] > m > b", 3, "empty states '[]' of 'a'"),
    ("a[x] y > m > b", 6, "'y' after the states of 'a' (use '+' between objects)"),
    ("a > > b", 5, "empty motion"),
    ("a > m @ > b", 8, "no time after '@'"),
    ("a[b, ] > m > c", 6, "empty state"),
    ("a > m > b[in [x, ]]", 17, "empty item"),
    ("a[in [b] c] > m > d", 10, "'c' after the state's [] (use ',' between states)"),
    ("a^b > m > c", 2, "'^' cannot be part of object label 'a^b'"),
    ("a\tb > m > c", 2, "tabs and line breaks"),
])
def test_bad_lines_get_one_message_naming_the_column(line, col, says):
    with pytest.raises(QuickError) as err:
        parse_quick(line)
    assert err.value.col == col, str(err.value)
    assert says in err.value.message
    assert str(err.value).startswith(f"col {col}: ")
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("text, kind, token, side", [
    ("bre", "labels", "bre", "in"),
    ("bread[whole] + kn", "labels", "kn", "in"),
    ("bread[wh", "states", "wh", "in"),
    ("bread[whole, sl", "states", "sl", "in"),
    ("bread[whole, in [cu", "relation", "cu", None),
    ("bowl[contains {salt, pe", "relation", "pe", None),
    ("bread > sl", "motions", "sl", None),
    ("bread > slice @ 0:1", "time", " 0:1", None),
    ("bread > slice > ", "labels", "", "out"),
    ("bread > slice > bread[sl", "states", "sl", "out"),
])
def test_what_the_cursor_is_in(text, kind, token, side):
    c = context_at(text, len(text))
    assert (c.kind, text[c.start:c.end], c.side) == (kind, token, side)


def test_context_in_the_middle_and_where_nothing_completes():
    text = "bread + knife > slice > bread"
    c = context_at(text, 4)  # in "bread" of the inputs
    assert (c.kind, text[c.start:c.end]) == ("labels", "brea")
    assert context_at("bread > slice > ", 16).outputs_empty
    assert not context_at("bread > slice > b", 17).outputs_empty
    assert context_at("a] > b", 6) is None  # broken: nothing to complete
    assert context_at("a > b > c > d", 13) is None


def test_an_object_written_back_as_the_line_writes_it():
    d = parse_quick("a > m > egg^[beaten, in [bowl]] + pan")
    assert [draft_text(o) for o in d.outputs] == ["egg^[beaten, in [bowl]]", "pan"]
    again = parse_quick("a > m > " + " + ".join(draft_text(o) for o in d.outputs))
    assert again.outputs == d.outputs


def test_what_is_typed_so_far_for_predictions():
    from foon_tui.annotate.quick import typed_so_far

    text = "egg[whole] + bowl[empty] > crack > "
    inputs, motion = typed_so_far(text, len(text))
    assert [(o.label, o.states[0].label) for o in inputs] == [("egg", "whole"), ("bowl", "empty")]
    assert motion == "crack"
    assert typed_so_far("egg[whole] + bowl[empty] > cr", 29)[1] == ""  # not past it yet
    assert typed_so_far("egg[whole > x", 13) == ([], "")  # not parseable yet
