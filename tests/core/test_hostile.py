"""Regression tests for hostile input to the library: one fixture per defect of issue 14,
in tests/fixtures/hostile/. Each failed before its fix (a raise, a hang or wrong bytes)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from foon_tui.merge import merge_paths, merged_subgraph
from foon_tui.model import FunctionalUnit, Motion, ObjectNode, Provenance, Subgraph
from foon_tui.parse import parse_bytes, parse_text, read_file
from foon_tui.validate import clock, validate, validate_unit_text
from foon_tui.write import write_text

HOSTILE = Path(__file__).resolve().parents[1] / "fixtures" / "hostile"


def codes(path: Path) -> list[str]:
    return [d.code for d in validate(read_file(path))]


@pytest.mark.parametrize("name, code", [
    ("superscript_id.txt", "FOON103"),  # isdigit() is true for '²', int() fails
    ("id_5000_digits.txt", "FOON113"),  # past Python's integer digit limit
    ("time_400_digits.txt", "FOON401"),  # OverflowError converting to float
    ("time_5000_digits.txt", "FOON401"),  # integer digit limit
    ("start_308_digits.txt", "FOON401"),  # OverflowError in clock()
    ("label_separator.txt", "FOON114"),  # '//' in a label
])
def test_hostile_file_gives_a_diagnostic_not_an_exception(name, code):
    assert code in codes(HOSTILE / name)


def test_superscript_provenance_line_is_read_as_part_of_the_name():
    unit = read_file(HOSTILE / "superscript_provenance.txt").subgraph.units[0]
    assert unit.provenance == (Provenance(file="f.txt:²"),)


def test_typed_400_digit_end_time_is_a_diagnostic_for_the_editor():
    text = "O1\tbowl\t0\nM1\tpour\t0:01\t" + "9" * 400 + "\nO2\tcup\t0\n"
    diags = validate_unit_text(text, first_line=10)
    assert [(d.line, d.code) for d in diags] == [(11, "FOON401")]
    assert "more than 9 digits" in diags[0].message


def test_clock_of_an_infinite_time_is_text():
    assert clock(float("inf")) == "inf"


def test_long_whitespace_run_in_a_header_does_not_hang():
    # The header regex was quadratic here: 129 s for this file. A hang guard, not a timing.
    code = ("import sys; from foon_tui.parse import read_file; "
            "r = read_file(sys.argv[1]); print(r.subgraph.headers[0].key, len(r.subgraph.units))")
    out = subprocess.run([sys.executable, "-c", code, str(HOSTILE / "source_whitespace_run.txt")],
                         capture_output=True, text=True, timeout=60, check=True)
    assert out.stdout.split() == ["None", "1"]  # no ':', so a plain comment


def test_header_fields_match_the_documented_form():
    from foon_tui.parse import header_fields

    assert header_fields("# Source:\thttp://x/y ") == ("Source", "http://x/y")
    assert header_fields("#Video Title :  a: b") == ("Video Title", "a: b")
    assert header_fields("# 1st: x") == (None, None)
    assert header_fields("# plain comment") == (None, None)


def test_one_cr_cr_lf_line_keeps_the_round_trip():
    data = (HOSTILE / "mixed_line_endings.txt").read_bytes()
    assert b"\r\r\n" in data
    assert write_text(parse_bytes(data).subgraph).encode() == data


def test_file_without_final_newline_ending_in_cr_round_trips():
    data = b"O1\tbowl\t0\r\nM1\tpour\t0:01\t0:02\r\nO2\tcup\t0\r\n//\r"
    assert write_text(parse_bytes(data).subgraph).encode() == data


@pytest.mark.parametrize("name", ["json_label_injection.foon.json", "json_raw_injection.foon.json",
                                  "json_provenance_newline.foon.json"])
def test_json_form_cannot_smuggle_lines(name, tmp_path):
    result = read_file(HOSTILE / name)
    assert "FOON114" in [d.code for d in validate(result)]
    assert not result.subgraph.units
    merged = merge_paths([HOSTILE / name, HOSTILE / "superscript_provenance.txt"],
                         skip_invalid=True)
    text = write_text(merged_subgraph(merged.index))
    assert "evil" not in text and "injected" not in text


def test_writer_refuses_a_label_with_a_line_break():
    from foon_tui.names import UnsafeText

    bad = ObjectNode.model_construct(label="bowl\n//\nO\tevil", states=(), id=None,
                                     motion_flag=None, category=None, marked=False, raw=None)
    unit = FunctionalUnit(inputs=(bad,), motion=Motion(label="pour"),
                          outputs=(ObjectNode(label="cup"),))
    with pytest.raises(UnsafeText):
        write_text(Subgraph(units=(unit,)))


@pytest.mark.parametrize("name", ["a\nb.txt", "tab\there", "C:\\new\\x.txt", "end\\", "a\\tb",
                                  "\\\\server", ""])
def test_provenance_names_are_escaped_and_read_back(name):
    from foon_tui.names import escape_field, unescape_field

    assert unescape_field(escape_field(name)) == name
    unit = FunctionalUnit(inputs=(ObjectNode(label="bowl"),), motion=Motion(label="pour"),
                          outputs=(ObjectNode(label="cup"),),
                          provenance=(Provenance(file=name or None, line=3, source="http://v\n"),))
    sub = Subgraph(dialect="unindexed", units=(unit,), provenance_comments=True)
    text = write_text(sub)
    assert text.count("\n//\n") == 1 and "\nO\tcup\n" in text
    again = parse_text(text).subgraph
    assert again.units[0].provenance == unit.provenance
    assert write_text(again) == text


def test_real_file_name_with_a_newline_keeps_provenance_blocks(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "evil\n# Provenance:\tx.txt:1\n.txt").write_bytes(
        (HOSTILE / "superscript_provenance.txt").read_bytes().replace(b"# Provenance:\tf.txt:\xc2\xb2\n", b""))
    (folder / "plain.txt").write_text("O\tegg\nM\tcrack\nO\tyolk\n//\n")
    merged = merge_paths([folder])
    text = write_text(merged_subgraph(merged.index))
    again = parse_text(text)
    assert again.ok
    files = sorted(p.file for u in again.subgraph.units for p in u.provenance)
    assert files == sorted(str(f) for f in folder.iterdir())


def test_merge_with_errors_leaves_out_placeholder_units(tmp_path):
    src = HOSTILE / "merge_with_errors.txt"
    plain = merge_paths([src])
    assert plain.errors and len(plain.index) == 3  # the caller (CLI) refuses this
    r = merge_paths([src], skip_invalid=True)
    assert [line for _, line, _ in r.skipped] == [5, 9]
    text = write_text(merged_subgraph(r.index))
    assert "?" not in text and "\t[pot" not in text
    out = tmp_path / "merged.txt"
    out.write_text(text)
    assert not [d for d in validate(read_file(out)) if d.is_error]


def test_unreadable_subfolder_is_reported(tmp_path, monkeypatch):
    import os

    from foon_tui.files import expand_paths

    (tmp_path / "ok.txt").write_text("O\tegg\nM\tcrack\nO\tyolk\n//\n")
    locked = tmp_path / "locked"
    locked.mkdir()
    (locked / "hidden.txt").write_text("O\tegg\nM\tcrack\nO\tyolk\n//\n")
    if os.geteuid() == 0:  # root lists every folder: make listing this one fail as it would
        real = os.scandir

        def scandir(path="."):
            if Path(path) == locked:
                raise PermissionError(13, "Permission denied", str(path))
            return real(path)

        monkeypatch.setattr(os, "scandir", scandir)
    locked.chmod(0)
    try:
        files, _ = expand_paths([tmp_path])
        results = [read_file(f) for f in files]
    finally:
        locked.chmod(0o755)
    assert locked in files
    assert [d.message.split(":")[0] for r in results for d in r.diagnostics] == [
        "cannot read folder"]


def test_timelog_with_a_400_digit_time_is_a_timelog_error(tmp_path):
    from foon_tui.video.timelog import TimelogError, load_timelog

    with pytest.raises(TimelogError, match=r"timelog_400_digits.txt:2: "):
        load_timelog(HOSTILE / "timelog_400_digits.txt")  # OverflowError before
    srt = tmp_path / "marks.srt"
    srt.write_text("1\n" + "9" * 400 + ":00:00,000 --> 00:00:02,000\nhi\n\n")
    with pytest.raises(TimelogError, match=r"marks.srt:2: "):
        load_timelog(srt)


def test_saving_a_symlinked_subgraph_updates_its_target(tmp_path):
    # The TUI saves through annotate.document, which writes with foon_tui.atomic.
    from foon_tui.annotate.document import Document

    real = tmp_path / "elsewhere" / "omelette.txt"
    real.parent.mkdir()
    real.write_text("O\tegg\nM\tcrack\nO\tyolk\n//\n")
    link = tmp_path / "omelette.txt"
    link.symlink_to(real)
    doc = Document.open(link)
    unit = doc.units[0]
    doc.replace_unit(0, unit.model_copy(update={"motion": unit.motion.model_copy(
        update={"label": "beat", "raw": None})}))
    doc.save()
    assert link.is_symlink() and link.resolve() == real
    assert "M\tbeat" in real.read_text()
    assert [p.name for p in real.parent.iterdir()] == ["omelette.txt"]  # no temp left
