"""The fast reader (scan.py) and the full parser agree on everything they return."""

from __future__ import annotations

from unittest import mock

from hypothesis import given, settings
from hypothesis import strategies as st

from foon_tui import parse, scan
from foon_tui.files import expand_paths
from foon_tui.merge import merge_paths, merged_subgraph
from foon_tui.names import UnsafeText
from foon_tui.write import write_text
from tests.core.test_properties import FOON_BITS, SETTINGS, subgraphs

FEWER = settings(SETTINGS, max_examples=60)  # the generator is slow; the suite has a budget


def _full(text: str, path: str = "f.txt") -> parse.ParseResult:
    return parse._Parser(text, path).run()


def _same(a: parse.ParseResult, b: parse.ParseResult) -> None:
    assert b.subgraph == a.subgraph
    assert [u.provenance for u in b.subgraph.units] == [u.provenance for u in a.subgraph.units]
    assert b.diagnostics == a.diagnostics
    assert b.unit_spans == a.unit_spans
    assert b.text_lines == a.text_lines
    assert b.lines == a.lines
    assert _written(b.subgraph) == _written(a.subgraph)


def _written(sub) -> str:
    try:
        return write_text(sub)
    except UnsafeText as exc:  # text that cannot be written safely is refused alike
        return f"refused: {exc}"


def _check(text: str) -> parse.ParseResult | None:
    """Both paths on ``text``; the fast one may decline a whole file, never disagree."""
    fast = scan.scan(text, "f.txt")
    if fast is not None:
        _same(_full(text), fast)
    _same(_full(text), parse.parse_text(text, "f.txt"))
    return fast


def _fast(text: str) -> bool:
    """Both paths agree on ``text``, and the fast one read all of it itself."""
    return _check(text) is not None and _handed_over(text) == []


def _handed_over(text: str) -> list[tuple[int, int]] | None:
    """The line ranges the fast reader hands to the full parser; None when it declines
    the whole file."""
    ranges: list[tuple[int, int]] = []
    read = parse._Parser.read

    def spy(self, first: int, last: int) -> None:
        ranges.append((first, last))
        read(self, first, last)

    with mock.patch.object(parse._Parser, "read", spy):
        fast = scan.scan(text, "f.txt")
    return None if fast is None else ranges


def test_plain_files_of_both_dialects_take_the_fast_path():
    unindexed = "# Source:\thttp://v\n//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n"
    indexed = ("//\nO1\tegg\t1\nS2\twhole\nM3\tcrack\t0:01\t0:04\nO1\tegg\t1\n"
               "S4\tin\t[bowl]\n//\nO5\tsalt\t0\nM6\tpour\t<0:04,0:07>\nO7\tbowl\t0\n"
               "S8\tcontains\t{salt,egg}\n//\n")
    for text in (unindexed, indexed, indexed.replace("\n", "\r\n")):
        assert _fast(text)


def test_files_without_a_first_rule_or_with_empty_units_take_the_fast_path():
    for text in [
        "O\tegg\nM\tcrack\n//\n",  # no '//' before the first unit (most of FOON-111)
        "# Source:\tv\nO1\tegg\t1\nM2\tcrack\t0:01\t0:04\n//\n",
        "//\n//\nO\tegg\nM\tcrack\n//\n//\n//\nO\tegg\nM\tboil\n//\n//\n",  # empty units
        "//\nO\tegg\nM\tcrack\n//\n\n\n# note\n\nO\tegg\nM\tboil\n//\n\n//\n",  # blank lines
        "# a\n//\n# Provenance: x.txt:3\n//\nO\tegg\nM\tcrack\n//\n",  # provenance carried on
        "# only a header\n//\n",
        "O\tegg\r\nM\tcrack\r\n//\r\n//\r\n",
    ]:
        assert _fast(text), text


def test_every_clean_foon111_file_takes_the_fast_path(foon111):
    files, _ = expand_paths([foon111])
    for path in files:
        text = path.read_bytes().decode("utf-8", errors="replace").removeprefix("\ufeff")
        if not _full(text).diagnostics:
            assert _fast(text), path


def test_merged_output_with_provenance_lines_takes_the_fast_path(foon111):
    files, _ = expand_paths([foon111])
    clean = [f for f in files if parse.read_file(f).ok and not parse.read_file(f).diagnostics]
    text = write_text(merged_subgraph(merge_paths(clean[:40] + clean[:5]).index))
    fast = _check(text)
    assert _fast(text) and fast.subgraph.provenance_comments
    assert all(p.line for u in fast.subgraph.units for p in u.provenance)


def test_shared_files_agree(universal_dir, foon111):
    files, _ = expand_paths([foon111])
    taken = 0
    for path in [universal_dir / "FOON.txt", *files]:
        text = path.read_bytes().decode("utf-8", errors="replace").removeprefix("\ufeff")
        taken += _fast(text)
    assert taken >= 2  # the universal FOON and many subgraphs are plain


def test_files_that_do_not_split_into_units_go_to_the_full_parser():
    for text in [
        "//\nO\tegg\rM\tcrack\r\n//\r\n",  # a lone CR
        "//\nO\tegg\r\r\nM\tcrack\r\n//\r\n",  # CR CR LF
        "//\nO\tegg\nM\tcrack\n// \n",  # '//' with a space
        "//\nO\tegg\nM\tcrack\n//x\n//\n",  # a line starting with '//'
        "O\tegg\r\nM\tcrack\n//\r\n",  # mixed line endings: each line keeps its CR
        "//\nO\tegg\nM\tcrack\n",  # no closing //
    ]:
        assert _check(text) is None, text


GOOD = "O\tsalt\nM\tpour\nO\tbowl\n"  # lines 2-4 of each text below, then '//'


def test_an_unusual_unit_alone_goes_to_the_full_parser():
    """The lines between two '//' that hold something unusual are read by the full
    parser, with its diagnostics; the units around them stay on the fast path."""
    for bad in [
        "O\tegg\n\nM\tcrack\n",  # blank line in a unit
        "S\twhole\nO\tegg\nM\tcrack\n",  # state first: FOON105
        "O\tegg\nM\tcrack\nM\tboil\n",  # two motions: FOON204
        "O\tegg\n# note\nM\tcrack\n",  # a comment inside a unit
        "Ox\tegg\nM\tcrack\n",  # bad id: FOON103
        "O1\tegg\nM2\tcrack\t0:01\t0:04\n",  # no motion flag: FOON104
        "O\tegg\nM\tcrack\n\n",  # a blank line ending a unit
        "O\tegg\nM\tcrack\n \n",  # a line of spaces between units
        "O0\tegg\t0\nMO0\tcrack\nO0\tegg\t0\n",  # bad motion id: FOON103
        "# Provenance: a.txt:3\n\nS\tx\n",  # comments read fast, then junk
        "O\tegg\nS\tin\t[]\nM\tcrack\n",  # empty list: FOON107
        "O\tegg\nX1\twhole\nM\tcrack\n",  # a line of no kind, with digits: FOON101
        "O\tegg\nS١\twhole\nM\tcrack\n",  # an id of non-ASCII digits: FOON103
        "O12345678901234567890\tegg\t0\nM\tcrack\n",  # an id too long: FOON113
        "junk\nO\tegg\nM\tcrack\n",  # junk before a unit: FOON101, then the unit
    ]:
        parse.clear_caches()  # the fast unit before reads its motion line afresh
        text = f"//\n{GOOD}//\n{bad}//\n{GOOD}//\n"
        fast = _check(text)
        assert fast is not None and len(fast.subgraph.units) >= 2, bad
        first = 6 + (2 if bad.startswith("#") else 0)  # after the comment and blank line
        assert _handed_over(text) == [(first, 5 + bad.count("\n"))], bad
        assert [u.motion.label for u in (fast.subgraph.units[0], fast.subgraph.units[-1])] \
            == ["pour", "pour"]
        # First (the dialect is its to say), then again after the parser's diagnostics.
        assert _check(f"{bad}//\n{GOOD}//\n{bad}//\n{GOOD}//\n") is not None, bad


def test_defective_foon111_files_hand_only_their_defective_units_over(foon111):
    files, _ = expand_paths([foon111])
    defective = 0
    for path in files:
        text = path.read_bytes().decode("utf-8", errors="replace").removeprefix("\ufeff")
        full = _full(text)
        if not full.diagnostics:
            continue
        defective += 1
        assert _check(text) is not None, path
        ranges = _handed_over(text)
        assert all(any(a <= d.line <= b for a, b in ranges) for d in full.diagnostics), path
        handed = sum(b - a + 1 for a, b in ranges)
        assert handed < len(full.text_lines) // 2, (path, ranges)
    assert defective >= 5  # FOON-111 has real defects


@FEWER
@given(subgraphs())
def test_generated_subgraphs_read_the_same_both_ways(sub):
    assert _fast(write_text(sub)) or any(
        s.related and len(set(s.related)) < len(s.related)  # FOON109: twice in one [..]
        for u in sub.units for o in (*u.inputs, *u.outputs) for s in o.states)


# What may stand between units and still read on the fast path (a '//' after it).
BETWEEN = st.sampled_from(["//", "", "# note", "# Provenance: a.txt:7", "# Source:\tv"])


@FEWER
@given(subgraphs(), st.booleans(), st.lists(st.tuples(st.integers(0, 10_000), BETWEEN),
                                            max_size=6))
def test_layouts_between_units_read_the_same_both_ways(sub, drop_first, extras):
    """No '//' before the first unit, empty units, blank and comment lines between units."""
    lines = write_text(sub.model_copy(update={"newline": "\n"})).split("\n")
    rules = [k for k, line in enumerate(lines) if line == "//"]
    if drop_first and rules and all(line[:1] == "#" for line in lines[:rules[0]]):
        del lines[rules[0]]
        rules = [k for k, line in enumerate(lines) if line == "//"]
    if rules:  # each just after a '//' line, the last place first so the others stay put
        for k, extra in sorted(((rules[at % len(rules)] + 1, extra) for at, extra in extras),
                               reverse=True):
            lines[k:k] = [extra] if extra == "//" else [extra, "//"]
    assert _fast("\n".join(lines)) or any(
        s.related and len(set(s.related)) < len(s.related)  # FOON109: twice in one [..]
        for u in sub.units for o in (*u.inputs, *u.outputs) for s in o.states)


@FEWER
@given(subgraphs(), st.lists(st.tuples(st.integers(0, 10_000), FOON_BITS), max_size=4),
       st.integers(0, 10_000))
def test_mutated_subgraphs_read_the_same_both_ways(sub, inserts, cut):
    text = write_text(sub.model_copy(update={"newline": "\n"}))
    for at, bit in inserts:
        at %= len(text) + 1
        text = text[:at] + bit + text[at:]
    _check(text)
    _check(text[: cut % (len(text) + 1)] + "\n//\n")


def test_state_lines_with_lists_read_the_same_both_ways():
    """The fast reader builds the commonest state lines itself; anything the parser has
    something to say about goes to it."""
    taken = ["S\tin\t[bowl]", "S\tcontains\t{salt,salt}", "S\tin\t[ bowl ]",
             "S\tcontains\t{ salt , pepper }", "S\t in \t[bowl] ", "S\tchopped",
             "S\tin\t[cooking pan,lid]", "S1\tin\t[bowl]"]
    declined = ["S\tin\t[bowl", "S\tin\t[]", "S\tin\t[ ]", "S\tin\t[a,,b]",
                "S\tin\t[a,]", "S\tin\t[a,a]", "S\tin\t{bowl]", "S\tin\tbowl",
                "S\tin\t[a]\t[b]", "S\t\t[a]", "S\tin\t[,]"]
    for line, fast in [(line, True) for line in taken] + [(line, False) for line in declined]:
        parse._STATES.clear()
        parse._OBJECTS.clear()
        obj = "O1\tegg\t1" if line.startswith("S1") else "O\tegg"
        motion = "M1\tcrack\t0:01\t0:02" if line.startswith("S1") else "M\tcrack"
        text = f"//\n{obj}\n{line}\n{motion}\n//\n"
        _check(text)
        assert (_handed_over(text) == []) == fast, line


def test_motion_lines_with_times_read_the_same_both_ways():
    """A motion line of two clean times is built directly (annotated files' motion lines
    are nearly all unique); anything else goes through the parser."""
    taken = ["M1\tcrack\t0:01\t0:04", "M\tcrack\t0:01\t0:04", "M2\t crack \t1:05\t1:09",
             "M3\tcrack\t0:01.5\t0:02", "M1\tcrack*\t0:01\t0:04", "M1\tcrack *\t0:01\t0:04",
             "M1\tcrack\tAssumed\tAssumed", "M1\tcrack\t 0:01 \t0:04"]
    other = ["M1\tcrack\t0:01:20\t0:01:30", "M1\tcrack\t<0:01,0:04>", "M1\t*\t0:01\t0:04",
             "M1\tcrack\t0:01\t0:04\t", "M1\tcrack\t0:0x\t0:04", "M1\tcrack\t0:01",
             "M1\tcrack\tAssumed", "M1\t\t0:01\t0:04", "M1\tcrack\t\t0:04"]
    for line in taken + other:
        parse._MOTIONS.clear()
        parse._POINTS.clear()
        text = f"//\nO1\tegg\t1\n{line}\nO1\tegg\t1\nS1\tcracked\n//\n"
        _check(text)  # no time read before
        assert (scan._plain_motion(line) is not None) == (line in taken), line
        _check(text)  # the times known


def test_both_readers_share_one_node_per_object_block():
    """The full parser and the fast reader key object blocks alike (parse._OBJECTS)."""
    block = "O\tsalt shared\nS\tin\t[cup]\n"
    plain = f"//\n{block}M\tpour\nO\tbowl\n//\n"
    odd = f"//\nO\tegg\nM\tcrack\n//\n{block}\nM\tpour\nO\tbowl\n//\n"  # blank line: full parser
    for first, second in ((plain, odd), (odd.replace("salt", "pepper"),
                                         plain.replace("salt", "pepper"))):
        parse._OBJECTS.clear()
        a = parse.parse_text(first, "a.txt").subgraph.units[-1].inputs[0]
        b = parse.parse_text(second, "b.txt").subgraph.units[-1].inputs[0]
        assert a is b and a.raw.endswith("shared")
    assert _handed_over(odd) == [(5, 9)] and _handed_over(plain) == []
