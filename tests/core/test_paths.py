"""One place decides what is a FOON file and what is a side table (foon_tui.paths)."""

from __future__ import annotations

from pathlib import Path

import pytest

from foon_tui import bundled, paths
from foon_tui.cli.dispatch import main
from foon_tui.files import expand_paths
from foon_tui.search.inputs import resolve_tables

REPO = Path(__file__).resolve().parents[2]
UNIT = "//\nO1\tbowl\t0\nS1\tempty\nM1\tpour\t0:01\t0:05\nO1\tbowl\t0\nS2\tfull\n//\n"


def test_foon_validate_of_the_bundled_data_folder_passes(capsys):
    # data/ holds the bundled default tables beside the demo workspace: tables, not FOONs.
    assert main(["validate", str(REPO / "data")]) == 0, capsys.readouterr().out
    out = capsys.readouterr().out
    assert "FOON101" not in out and out.startswith("All checks passed")


def test_bundled_tables_are_side_tables_and_exist():
    for kind, name in paths.BUNDLED_TABLES.items():
        assert paths.is_side_table(name) and not paths.is_foon_name(name)
        assert bundled.default_table(kind).name == name
        assert bundled.default_table(kind).is_file(), kind


@pytest.mark.parametrize("name", ["FOON.txt", "0001-whipped_cream.txt", "cake.foon",
                                  "cake.foon.json", "Pancake.TXT", "CAKE.FOON.JSON"])
def test_foon_names(name):
    assert paths.is_foon_name(name)


@pytest.mark.parametrize("name", ["motion.txt", "motions.txt", "utensils.txt", "kitchen.json",
                                  "default-motions.txt", "default-utensils.txt", "Motion.TXT",
                                  "requirements.txt", "README.txt", ".hidden.txt", "goal.json",
                                  "recipe.md", "recipe.txt.bak"])
def test_names_that_are_not_foon_files(name):
    assert not paths.is_foon_name(name)


def test_foon_suffix_prefers_the_longest():
    assert paths.foon_suffix("a.foon.json") == ".foon.json"
    assert paths.foon_suffix("a.FOON") == ".foon"
    assert paths.foon_suffix("a.json") is None


def test_folders_give_foon_files_and_leave_every_side_table_out(tmp_path):
    for name in [*paths.SIDE_TABLE_NAMES, "recipe.txt", "cake.foon"]:
        (tmp_path / name).write_text(UNIT)
    files, missing = expand_paths([tmp_path])
    assert [f.name for f in files] == ["cake.foon", "recipe.txt"] and missing == []


def test_side_tables_are_found_beside_the_foon_by_the_same_names(tmp_path):
    (tmp_path / "FOON.txt").write_text(UNIT)
    (tmp_path / "motions.txt").write_text("pour\t0.9\n")
    tables = resolve_tables([tmp_path / "FOON.txt"])
    assert tables.motions == tmp_path / "motions.txt"
    assert tables.origin == {"kitchen": "bundled default", "utensils": "bundled default",
                             "motions": "beside the FOON"}
    assert paths.table_beside([tmp_path], "utensils") is None


@pytest.mark.parametrize("text, foon", [
    (UNIT, True),
    (UNIT.lstrip("/\n"), True),  # no leading separator
    ("O\tbowl\nS\tempty\nM\tpour\nO\tbowl\n//\n", True),
    ("  //  \r\nM7 \tpour\t0:01\t0:02\r\n", True),
    ("//\n", False),
    ("O1\tbowl\t0\n", False),
    ("// a comment\nOrder eggs\nMonday\n", False),
    ("bowl\njar\n", False),
    ("", False),
])
def test_looks_like_foon(text, foon):
    assert paths.looks_like_foon(text.encode()) is foon

