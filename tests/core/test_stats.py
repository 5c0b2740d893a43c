"""foon_tui.stats on small FOONs whose figures are worked out by hand."""

from __future__ import annotations

import math

import networkx as nx
import pytest

from foon_tui.files import load
from foon_tui.model import KitchenItem
from foon_tui.parse import parse_text
from foon_tui.stats import centrality, compute, coverage, object_projection
from tests.helpers.fixtures import foon_text

# dough raw -> kneaded -> risen -> (with sifted flour) raw again: a 3-cycle A->B->C->A
# fed by D (the flour).
CYCLE = """\
//
O\tdough
S\traw
M\tknead
O\tdough
S\tkneaded
//
O\tdough
S\tkneaded
M\trest
O\tdough
S\trisen
//
O\tdough
S\trisen
O\tflour
S\tsifted
M\tpunch
O\tdough
S\traw
//
"""
A, B, C, D = "dough (raw)", "dough (kneaded)", "dough (risen)", "flour (sifted)"


def _units(text: str):
    return parse_text(text, "cycle.txt").subgraph.units


def test_projection_edges():
    names, edges = object_projection(_units(CYCLE))
    named = sorted((names[a], names[b]) for a, b in edges)
    assert named == sorted([(A, B), (B, C), (C, A), (D, A)])


def test_unchanged_tool_gives_no_self_loop():
    text = "//\nO\tknife\nO\tonion\nS\twhole\nM\tchop\nO\tknife\nO\tonion\nS\tchopped\n//\n"
    names, edges = object_projection(_units(text))
    named = sorted((names[a], names[b]) for a, b in edges)
    assert named == [("knife", "onion (chopped)"), ("onion (whole)", "knife"),
                     ("onion (whole)", "onion (chopped)")]


def _values(entries):
    return {e["object"]: e["value"] for e in entries}


def test_centrality_matches_hand_computed_values():
    got = centrality(_units(CYCLE), top=10)
    assert (got["objects"], got["edges"]) == (4, 4)
    # Degree (in + out) / (n - 1): A has C, D in and B out.
    assert _values(got["degree"]) == pytest.approx({A: 1.0, B: 2 / 3, C: 2 / 3, D: 1 / 3})
    # In-edge eigenvector: the cycle's Perron vector (eigenvalue 1); D has no in-edge.
    assert got["largest_eigenvalue"] == pytest.approx(1.0, abs=1e-6)
    third = 1 / math.sqrt(3)
    assert _values(got["eigenvector"]) == pytest.approx({A: third, B: third, C: third, D: 0},
                                                        abs=1e-5)
    # Katz with alpha = 0.5 / lambda = 0.5, beta = 1: x = alpha A^T x + 1, solved by hand.
    alpha = got["katz_alpha"]
    assert alpha == pytest.approx(0.5, abs=1e-6)
    xa = (1 + 2 * alpha + alpha ** 2) / (1 - alpha ** 3)
    xb = alpha * xa + 1
    xc = alpha * xb + 1
    norm = math.sqrt(xa ** 2 + xb ** 2 + xc ** 2 + 1)
    assert _values(got["katz"]) == pytest.approx(
        {A: xa / norm, B: xb / norm, C: xc / norm, D: 1 / norm}, abs=1e-6)
    # And the library agrees on the graph we built.
    g = nx.DiGraph([(A, B), (B, C), (C, A), (D, A)])
    assert _values(got["katz"]) == pytest.approx(nx.katz_centrality(g, alpha=0.5), abs=1e-6)


def test_ranking_is_best_first_and_top_cuts():
    got = centrality(_units(CYCLE), top=2)
    assert [e["object"] for e in got["degree"]] == [A, B]  # ties by name: kneaded < risen


TIMED = foon_text("timed.txt")


def test_coverage_union_gaps_overlaps(tmp_path):
    (tmp_path / "a.txt").write_text(TIMED)
    (tmp_path / "b.txt").write_text(TIMED.replace("1:00\t1:30", "0:40\t0:50"))
    _, results, _ = load([tmp_path])
    cov = coverage(results, gap=10)
    a, b = cov["files"]
    # 10-20 and 15-25 overlap by 5 s; union 10-25 (15 s) + 60-90 (30 s).
    assert a["annotated_seconds"] == 45 and a["spans"] == 3 and a["untimed_units"] == 1
    assert a["gaps"] == [{"from": 25, "to": 60, "seconds": 35}]
    assert a["overlaps"] == [{"span": f"{tmp_path / 'a.txt'}:9", "overlaps":
                              f"{tmp_path / 'a.txt'}:3", "seconds": 5}]
    assert b["gaps"] == [{"from": 25, "to": 40, "seconds": 15}]
    assert coverage(results, gap=20)["files"][1]["gaps"] == []  # 15 s is not over 20
    # Both files name one video: its coverage is the union of theirs.
    (video,) = cov["videos"]
    assert video["video"] == "https://example.org/v.mp4" and len(video["files"]) == 2
    assert video["annotated_seconds"] == 15 + 10 + 30
    assert len(video["overlaps"]) == 3  # b's 10-20 on a's, then both 15-25 spans


def test_counts_duplicates_missing_motions_and_dead_ends(tmp_path):
    (tmp_path / "a.txt").write_text(TIMED)
    (tmp_path / "b.txt").write_text(TIMED.split("//\nO1\tegg\t1\nS3")[0] + "//\n")
    index, results, _ = load([tmp_path])
    kitchen = [KitchenItem(label="egg", states=["whole"])]
    data = compute(index, results, rates={"crack": 0.5, "fry": 0.2}, kitchens=kitchen,
                   with_centrality=False)
    c = data["counts"]
    assert (c["files"], c["units"], c["unit_copies"]) == (2, 4, 6)
    assert c["units_in_several_files"] == 2 and c["motions"] == 4
    by_file = {f["file"].rsplit("/", 1)[-1]: f for f in data["files"]}
    assert by_file["a.txt"]["only_here"] == 2 and by_file["a.txt"]["shared"] == 2
    assert by_file["b.txt"]["only_here"] == 0
    assert data["missing_motions"] == [{"motion": "beat", "units": 1},
                                       {"motion": "serve", "units": 1}]
    assert data["dead_ends"]["count"] == 0
    data = compute(index, results, rates={}, kitchens=[], with_centrality=False)
    assert data["dead_ends"] == {"count": 1, "objects": [{"object": "egg (whole)", "units": 1}]}
    assert data["frequencies"]["motions"][0] == {"label": "crack", "count": 1}


def test_timeline_bar_marks_covered_cells():
    from foon_tui.stats import timeline

    # 0..100 s in 10 cells of 10 s: 0-20 full, 25-27 partly, 90-100 full.
    assert timeline([(0, 20), (25, 27), (90, 100)], 100, 10) == "██▌······█"
    assert timeline([], 100, 4) == "····" and timeline([(1, 2)], 0, 4) == ""
    assert timeline([(10.0, 20.0), (15, 60)], 60, 6) == "·█████"
