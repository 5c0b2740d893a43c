"""Read -> write is byte-exact on the real data, through text and through JSON."""

from __future__ import annotations

from pathlib import Path

import pytest

from foon_tui.jsonform import from_json, to_json
from foon_tui.parse import parse_text, read_file
from foon_tui.write import write_text
from tests.helpers.data import data_root

FOON111 = data_root() / "subgraphs" / "FOON-111"
NAMES = sorted(p.name for p in FOON111.glob("*.txt")) if FOON111.is_dir() else ["<no data>"]


@pytest.fixture(params=NAMES)
def foon111_file(request, foon111: Path) -> Path:
    path = foon111 / request.param
    assert path.is_file(), f"{path} disappeared"
    return path


def test_foon111_has_111_files(foon111):
    assert len(list(foon111.glob("*.txt"))) == 111


def test_subgraph_text_round_trip(foon111_file):
    data = foon111_file.read_bytes()
    r = read_file(foon111_file)
    assert write_text(r.subgraph).encode("utf-8") == data


def test_subgraph_json_round_trip(foon111_file):
    data = foon111_file.read_bytes()
    sub = read_file(foon111_file).subgraph
    again, diags = from_json(to_json(sub), "j")
    assert diags == []
    assert again == sub
    assert write_text(again).encode("utf-8") == data


def test_indexed_to_unindexed_keeps_unit_keys(foon111_file):
    sub = read_file(foon111_file).subgraph
    text = write_text(sub, "unindexed")
    assert "\t0\r\n" not in text and "M" in text
    back = parse_text(text, "u").subgraph
    assert back.dialect == "unindexed"
    assert [u.key for u in back.units] == [u.key for u in sub.units]


def test_universal_round_trips(universal_file):
    data = universal_file.read_bytes()
    r = read_file(universal_file)
    assert len(r.subgraph.units) == 2376
    assert write_text(r.subgraph).encode("utf-8") == data
    again, diags = from_json(to_json(r.subgraph, indent=None), "j")
    assert diags == [] and write_text(again).encode("utf-8") == data


def test_edited_unit_is_written_canonically_and_reads_back(foon111):
    path = foon111 / "0001-whipped_cream.txt"
    sub = read_file(path).subgraph
    u = sub.units[0]
    renamed = u.model_copy(update={"motion": u.motion.model_copy(update={"label": "whisk"})})
    text = write_text(sub.with_unit(0, renamed))
    back = parse_text(text, "x").subgraph
    assert back.units[0].motion.label == "whisk"
    assert [x.key for x in back.units[1:]] == [x.key for x in sub.units[1:]]
