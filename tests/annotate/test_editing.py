"""The editor's draft: fields -> lines -> exactly the diagnostics of `foon validate`."""

from __future__ import annotations

from foon_tui.annotate.document import Document, IdAllocator
from foon_tui.annotate.editing import (
    ObjectDraft,
    StateDraft,
    UnitDraft,
    chain_draft,
    check_draft,
    draft_from_unit,
    draft_lines,
)
from foon_tui.parse import parse_text, reading_of
from foon_tui.validate import ValidationContext, validate
from foon_tui.write import write_text

FILE = ("# Source:\tv.mp4\n//\nO1\tbowl\t0\nS1\tempty\nO2\tegg\t1\nS2\twhole\n"
        "M1\tcrack\t0:04\t0:11\nO1\tbowl\t0\nS3\tcontains\t{egg}\nO2\tegg\t0\nS4\tcracked\n"
        "S5\tin\t[bowl]\n//\n")


def sub():
    return parse_text(FILE, "f.txt").subgraph


def check(draft, index=None, context=None, text=FILE):
    s = parse_text(text, "f.txt").subgraph
    return check_draft(s, "f.txt", draft, index, IdAllocator(s), context,
                       reading=reading_of(parse_text(text, "f.txt")))


def test_an_unchanged_unit_gives_back_the_same_unit_and_lines():
    s = sub()
    c = check(draft_from_unit(s.units[0]), 0)
    assert c.unit == s.units[0] and c.diagnostics == []
    assert c.lines == FILE.split("//\n")[1].splitlines()


def test_typed_errors_are_exactly_what_validate_says_of_the_file():
    d = chain_draft(sub().units[0])
    d.motion = "sprinkel"
    d.start, d.end = "0:12", "0:1x"
    d.outputs = [ObjectDraft("egg", False, [StateDraft("beaten", ""), StateDraft("in", "[bowl")])]
    ctx = ValidationContext(labels={"egg": 3, "bowl": 2}, motions={"sprinkle": 5})
    c = check(d, None, ctx)
    assert c.lines == ["O1\tbowl\t0", "S3\tcontains\t{egg}", "O2\tegg\t0", "S4\tcracked",
                       "S5\tin\t[bowl]", "M2\tsprinkel\t0:12\t0:1x", "O2\tegg\t0", "S6\tbeaten",
                       "S5\tin\t[bowl"]
    # the same file written out and checked as `foon validate` would
    text = FILE + "\n".join(c.lines) + "\n//\n"
    expected = [d for d in validate(parse_text(text, "f.txt"), ctx) if d.line >= c.first_line]
    assert c.diagnostics == expected
    assert {d.code for d in c.diagnostics} == {"FOON106", "FOON302", "FOON401"}
    roles = {d.code: c.role_of(d) for d in c.diagnostics}
    assert roles["FOON401"] == ("motion",) and roles["FOON106"] == ("out", 0, 1)


def test_ids_stay_consistent_with_the_file():
    d = UnitDraft(inputs=[ObjectDraft("egg", True, [StateDraft("cracked")])], motion="beat",
                  start="0:20", end="0:30",
                  outputs=[ObjectDraft("egg", False, [StateDraft("beaten")]),
                           ObjectDraft("whisk", False)])
    c = check(d)
    assert c.lines == ["O2\tegg\t1", "S4\tcracked", "M2\tbeat\t0:20\t0:30", "O2\tegg\t0",
                       "S6\tbeaten", "O3\twhisk\t0"]
    assert not [x for x in c.diagnostics if x.code in ("FOON501", "FOON502")]


def test_the_unindexed_dialect_has_no_ids_or_times():
    text = "//\nO\tbowl\nS\tempty\nM\tpour\nO\tbowl\nS\tfull\n//\n"
    d = draft_from_unit(parse_text(text).subgraph.units[0])
    d.outputs[0].states[0].label = "filled"
    c = check(d, 0, text=text)
    assert c.lines == ["O\tbowl", "S\tempty", "M\tpour", "O\tbowl", "S\tfilled"]


def test_angle_times_and_composite_motions_keep_their_form():
    text = "//\nO1\tpan\t0\nM1\tadd*\t<0:01,0:05>\t<0:09,0:12>\nO1\tpan\t0\nS1\thot\n//\n"
    d = draft_from_unit(parse_text(text).subgraph.units[0])
    assert (d.motion, d.start, d.end) == ("add*", "0:01", "0:05")
    d.end = "0:06"
    c = check(d, 0, text=text)
    assert c.lines[1] == "M1\tadd*\t<0:01,0:06>\t<0:09,0:12>"


def test_a_draft_in_a_real_file_validates_like_the_cli(foon111, tmp_path):
    src = foon111 / "0042-perfect_omelette.txt"  # has the real '3:0s7' defect
    doc = Document.open(src, src.name)
    result = doc.result
    full = validate(result, None)
    for i in range(len(doc.units)):
        c = check_draft(doc.subgraph, doc.display, draft_from_unit(doc.units[i]), i,
                        doc.allocator(), None, reading=reading_of(result))
        a, b = result.unit_spans[i]
        assert c.diagnostics == [d for d in full if a <= d.line <= b], i
    assert any(d.code == "FOON401" and "3:0s7" in d.message for d in full)


def test_writing_the_checked_unit_back_is_what_was_checked():
    s = sub()
    d = draft_from_unit(s.units[0])
    d.outputs[1].states[1].relation = "[bowl ,  cup]"  # odd spacing, kept as typed
    c = check(d, 0)
    text = write_text(s.with_unit(0, c.unit))
    assert "S5\tin\t[bowl ,  cup]" in text.splitlines()


def test_draft_lines_skip_blank_rows():
    d = UnitDraft(inputs=[ObjectDraft(), ObjectDraft("egg", True, [StateDraft(), StateDraft(
        "whole")])], motion="crack")
    lines, roles = draft_lines(d, "indexed", IdAllocator(sub()))
    assert lines == ["O2\tegg\t1", "S2\twhole", "M1\tcrack"]
    assert roles == [("in", 1, None), ("in", 1, 1), ("motion",)]
