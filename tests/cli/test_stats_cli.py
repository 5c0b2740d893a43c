"""``foon stats`` through main(): text with bar charts, JSON and CSV."""

from __future__ import annotations

import csv
import io
import json

from foon_tui.cli.dispatch import main
from tests.helpers.fixtures import foon_text

TIMED = foon_text("timed.txt")

MARKUP = TIMED.replace("egg", "[bold red]egg[/]")


def _foon(tmp_path):
    (tmp_path / "a.txt").write_text(MARKUP)
    (tmp_path / "motion.txt").write_text("crack\t0.5\n")
    (tmp_path / "kitchen.json").write_text("[]")
    return tmp_path / "a.txt"


def test_text_has_sections_bars_and_user_text_verbatim(tmp_path, capsys):
    assert main(["stats", str(_foon(tmp_path))]) == 0
    out = capsys.readouterr().out
    for head in ("Counts", "Per file", "Top motions (units)", "Top objects", "Top states",
                 "Time coverage per file (gaps over 10 s)", "Time coverage per video",
                 "Centrality on the object projection", "Katz alpha",
                 "Motions missing from the success-rate table: beat (1), fry (1), serve (1)",
                 "Dead ends (inputs no unit makes and no kitchen holds): 1"):
        assert head in out, head
    assert "█" in out  # the bar charts
    assert "[bold red]egg[/] (whole)" in out  # a label is text, never markup
    assert "0:25-1:00" in out  # the longest gap


def test_json_and_csv_carry_the_same_figures(tmp_path, capsys):
    foon = _foon(tmp_path)
    assert main(["stats", str(foon), "--format", "json", "--gap", "5"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["counts"]["units"] == 4 and data["coverage"]["gap_seconds"] == 5
    assert data["coverage"]["files"][0]["annotated_seconds"] == 45
    assert data["centrality"]["degree"][0]["value"] > 0
    assert main(["stats", str(foon), "--format", "csv", "--no-centrality"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert {"section", "item", "metric", "value"} == set(rows[0])
    units = [r for r in rows if r["section"] == "counts" and r["metric"] == "units"]
    assert units[0]["value"] == "4"
    assert any(r["metric"] == "gap" and r["value"] == "25.0-60.0" for r in rows)
    assert not any(r["section"].startswith("centrality") for r in rows)


def test_bad_input_is_one_line(tmp_path, capsys):
    assert main(["stats", str(tmp_path / "none")]) == 2
    assert capsys.readouterr().err.strip().endswith("no such file or folder")
