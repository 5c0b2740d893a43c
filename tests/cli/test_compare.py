"""``foon compare``: unit counts and success rates, goal x algorithm."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest

from foon_tui.cli.dispatch import main
from tests.helpers.fixtures import foon_text

SOUP = foon_text("soup.txt")

KITCHEN = [
    {"label": "broth", "states": ["cold"], "ingredients": [], "container": "pot"},
    {"label": "stove", "states": ["off"], "ingredients": [], "container": None},
    {"label": "stock", "states": ["ready"], "ingredients": [], "container": None},
    {"label": "pot", "states": ["empty"], "ingredients": [], "container": None},
]
GOALS = [
    {"label": "soup", "states": ["cooked"], "ingredients": [], "container": "pot"},
    {"label": "broth", "states": ["hot"], "ingredients": [], "container": "pot"},
]
# By hand (see test_search_algorithms): soup: bfs, gbfs-success (boil 0.9 > simmer 0.5)
# and gbfs-inputs (boil 1 input < simmer 2) take boil, heat, turn on: 3 units, rates
# 0.9, 0.8, 0.6 -> 0.7667; ids takes simmer alone: 1 unit, 0.5. broth hot: heat and
# turn on for every algorithm: 2 units, 0.7.
RATES = "boil\t0.9\nheat\t0.8\nturn on\t0.6\nsimmer\t0.5\n"


@pytest.fixture()
def files(tmp_path: Path) -> dict[str, str]:
    (tmp_path / "soup.txt").write_text(SOUP)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    (tmp_path / "utensils.txt").write_text("pot\n")
    (tmp_path / "motion.txt").write_text(RATES)
    (tmp_path / "goals.json").write_text(json.dumps(GOALS))
    return {"foon": str(tmp_path / "soup.txt"), "goals": str(tmp_path / "goals.json"),
            "dir": str(tmp_path)}


def compare(capsys, files, *extra) -> tuple[int, str, str]:
    code = main(["compare", "--foon", files["foon"], "--goals", files["goals"], *extra])
    out, err = capsys.readouterr()
    return code, out, err


def test_markdown_tables(files, capsys):
    code, out, err = compare(capsys, files)
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == "## Unit counts"
    total = "total (2 goals with an executable tree)"
    pad = " " * (len(total) - 4)
    assert f"| goal {pad}| bfs | ids | gbfs-success | gbfs-inputs | optimal |" in lines
    assert f"| soup {pad}|   3 |   1 |            3 |           3 |       1 |" in lines
    assert f"| broth{pad}|   2 |   2 |            2 |           2 |       2 |" in lines
    assert f"| {total} |   5 |   3 |            5 |           5 |       3 |" in lines
    assert "## Average success rate" in lines
    assert "| soup  | 0.7667 | 0.5000 |       0.7667 |      0.7667 |  0.5000 |" in lines
    assert "✗" not in out  # every tree here can run
    assert "kitchen:" in err  # the files used go to stderr


def test_csv_has_both_tables(files, capsys):
    code, out, _ = compare(capsys, files, "--format", "csv", "--algorithm", "bfs", "ids")
    assert code == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["table", "goal", "bfs", "ids"]
    assert ["unit_count", "soup", "3", "1"] in rows
    assert ["average_success_rate", "soup", "0.7667", "0.5000"] in rows
    assert ["unit_count", "total", "5", "3"] in rows
    assert ["executable", "soup", "yes", "yes"] in rows
    assert len(rows) == 8


def test_json_per_goal_and_algorithm(files, capsys):
    code, out, _ = compare(capsys, files, "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert data["algorithms"] == ["bfs", "ids", "gbfs-success", "gbfs-inputs", "optimal"]
    soup = data["goals"][0]
    assert soup["makeable"] and soup["results"]["bfs"]["executable"]
    assert soup["results"]["optimal"]["optimal"] is True and soup["results"]["bfs"]["optimal"] is None
    assert data["totals"]["optimal"] == {"units": 3, "goals": 2, "not_executable": 0,
                                         "not_found": 0}
    assert soup["name"] == "soup" and soup["goal"] == GOALS[0]
    assert soup["results"]["ids"]["unit_count"] == 1 and soup["results"]["ids"]["depth"] == 1
    assert soup["results"]["bfs"]["average_success_rate"] == pytest.approx(2.3 / 3)


def test_not_found_cells_and_exit_1(files, capsys, tmp_path):
    # Without the cold broth, only simmer works: IDS finds it, BFS takes boil first and
    # misses the broth; the hot broth cannot be made at all. Both columns are then 9 wide.
    kitchen = [k for k in KITCHEN if k["label"] != "broth"]
    (tmp_path / "k2.json").write_text(json.dumps(kitchen))
    code, out, _ = compare(capsys, files, "--kitchen", str(tmp_path / "k2.json"),
                           "--algorithm", "bfs", "ids")
    assert code == 1
    assert "| soup                                   |       not found |         1 |" in out
    assert "| broth                                  |       not found | not found |" in out
    # Only the soup can be made; BFS did not find it.
    assert "| total (1 goal with an executable tree) | 0 (1 not found) |         1 |" in out


def test_an_unknown_goal_is_bad_input(files, capsys, tmp_path):
    (tmp_path / "g2.json").write_text(json.dumps(GOALS + [
        {"label": "cake", "states": [], "ingredients": [], "container": None}]))
    code = main(["compare", "--foon", files["foon"], "--goals", str(tmp_path / "g2.json")])
    out, err = capsys.readouterr()
    assert code == 2
    assert "goal 'cake'" in err and "unknown goal" in out


def test_repeated_labels_get_numbers(files, capsys, tmp_path):
    (tmp_path / "g3.json").write_text(json.dumps([GOALS[0], GOALS[0]]))
    code = main(["compare", "--foon", files["foon"], "--goals", str(tmp_path / "g3.json"),
                 "--algorithm", "ids"])
    out, _ = capsys.readouterr()
    assert code == 0 and "| soup #1 |" in out and "| soup #2 |" in out


def test_bad_goal_file_exits_2(files, capsys, tmp_path):
    (tmp_path / "bad.json").write_text("[{]")
    code = main(["compare", "--foon", files["foon"], "--goals", str(tmp_path / "bad.json")])
    _, err = capsys.readouterr()
    assert code == 2 and err.startswith(f"{tmp_path / 'bad.json'}:1:")


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_only_on_a_terminal_and_only_for_long_runs(monkeypatch):
    from foon_tui.cli.commands.compare import _Progress

    monkeypatch.setattr("sys.stderr", io.StringIO())
    quiet = _Progress(10)
    quiet.AFTER = 0.0
    quiet.advance()
    assert quiet.bar is None  # not a terminal
    monkeypatch.setattr("sys.stderr", _Tty())
    fast = _Progress(10)
    fast.advance()
    assert fast.bar is None  # a terminal, but the run is still young
    slow = _Progress(10)
    slow.AFTER = 0.0
    slow.advance()
    assert slow.bar is not None
    slow.advance(9)
    slow.stop()
