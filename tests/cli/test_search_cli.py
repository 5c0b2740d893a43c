"""``foon search`` through foon_tui.cli.dispatch.main, plus one real subprocess."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from foon_tui.bundled import default_table
from foon_tui.cli.dispatch import main
from foon_tui.parse import parse_text
from tests.helpers.fixtures import SOUP_GOAL, fixture_json, foon_text

FOON = foon_text("soup-universal.txt")
KITCHEN = fixture_json("foon/soup-kitchen.json")
CONTRACT = {"goal", "algorithm", "found", "executable", "units", "unit_count", "depth",
            "average_success_rate", "expanded", "missing", "objective", "optimal",
            "objective_value", "lower_bound", "gap", "first_seconds", "extra_items", "blocked_by",
            "seconds"}
UNIT_KEYS = {"motion", "success_rate", "inputs", "outputs", "source"}
OBJ_KEYS = {"label", "states", "ingredients", "container"}
SOUP = SOUP_GOAL


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main(["search", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_found_prints_numbered_steps_and_figures(foon_dir, capsys):
    code, out, _ = run(capsys, "--foon", str(foon_dir / "universal.txt"), *SOUP)
    assert code == 0
    # turn on, heat, boil: leaves first; rates 0.95, 0.8, 0.9 -> average 0.8833.
    assert "1. turn on" in out and "2. heat" in out and "3. boil" in out
    assert "→ soup (cooked; in pot)" in out
    for figure in ("units: 3", "depth: 3", "average success rate: 0.8833", "expanded: 3",
                   "time:"):
        assert figure in out


def test_not_found_exits_1_and_lists_the_missing(foon_dir, capsys):
    code, out, _ = run(capsys, "--foon", str(foon_dir / "universal.txt"), "--goal", "soup",
                       "--state", "cooked", "--ingredient", "carrot", "--container", "pot")
    assert code == 1
    assert "Not found" in out and "- carrot (chopped)" in out
    assert "blocked by carrot (chopped): no unit makes it and the kitchen lacks it" in out


def test_json_has_exactly_the_contract_fields(foon_dir, capsys):
    code, out, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), *SOUP,
                         "--algorithm", "ids", "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert set(data) == CONTRACT
    assert data["algorithm"] == "ids" and data["found"] is True
    assert isinstance(data["unit_count"], int) and isinstance(data["depth"], int)
    assert isinstance(data["expanded"], int) and isinstance(data["seconds"], float)
    assert isinstance(data["average_success_rate"], float) and data["missing"] == []
    assert data["blocked_by"] is None
    assert set(data["goal"]) == OBJ_KEYS
    assert data["goal"] == {"label": "soup", "states": ["cooked"], "ingredients": [],
                            "container": "pot"}
    for unit in data["units"]:
        assert set(unit) == UNIT_KEYS
        assert isinstance(unit["motion"], str) and isinstance(unit["source"], dict)
        assert unit["success_rate"] is None or isinstance(unit["success_rate"], float)
        for o in unit["inputs"] + unit["outputs"]:
            assert set(o) == OBJ_KEYS
    assert data["units"][0]["source"]["file"].endswith("universal.txt")
    # json: the files used go to stderr.
    assert "kitchen:" in err and "beside the FOON" in err


def test_foon_format_reads_back_with_the_core_parser(foon_dir, capsys):
    code, out, _ = run(capsys, "--foon", str(foon_dir / "universal.txt"), *SOUP,
                       "--format", "foon")
    assert code == 0
    back = parse_text(out, "tree.txt")
    assert back.ok, back.diagnostics
    assert [u.motion.label for u in back.subgraph.units] == ["turn on", "heat", "boil"]
    original = {u.key for u in parse_text(FOON, "u.txt").subgraph.units}
    assert all(u.key in original for u in back.subgraph.units)
    assert back.subgraph.header("Algorithm") == ["bfs"]
    assert back.subgraph.header("Found") == ["yes"]
    # Each unit names where it came from.
    assert all(u.provenance[0].file.endswith("universal.txt") for u in back.subgraph.units)


def test_an_ambiguous_label_lists_candidates_and_the_flags_that_pick_one(foon_dir, capsys):
    foon = str(foon_dir / "universal.txt")
    code, _, err = run(capsys, "--foon", foon, "--goal", "soup")
    assert code == 2
    assert "ambiguous: 3 objects" in err
    assert "--goal soup --state cooked --container pot" in err
    assert "--goal soup --state cooked --container bowl" in err
    assert "--goal soup --state cooked --ingredient carrot --container pot" in err
    # The printed flags work.
    code, _, _ = run(capsys, "--foon", foon, "--goal", "soup", "--state", "cooked",
                     "--container", "bowl")
    assert code == 0


def test_an_unknown_goal_gives_the_nearest_labels(foon_dir, capsys):
    code, _, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), "--goal", "sopu")
    assert code == 2
    assert "goal 'sopu' is in no unit" in err and "'soup'" in err


def test_a_label_alone_that_names_one_object_is_enough(foon_dir, capsys):
    # tea <- brew <- stove on <- turn on <- stove off (kitchen); the kettle is in the kitchen.
    code, out, _ = run(capsys, "--foon", str(foon_dir / "universal.txt"), "--goal", "tea")
    assert code == 0 and "1. turn on" in out and "2. brew" in out


def test_an_exact_goal_that_does_not_exist_lists_that_label(foon_dir, capsys):
    code, _, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), "--goal", "soup",
                       "--state", "cold")
    assert code == 2
    assert "no object soup (cold) in the FOON" in err and "--container bowl" in err


@pytest.mark.parametrize("selector, code", [("#0", 0), ("#soup", 0), ("#1", 0), ("#5", 2),
                                            ("#nothing", 2), ("", 2)])
def test_goal_json_file_and_selectors(foon_dir, capsys, selector, code):
    goals = [{"label": "soup", "states": ["cooked"], "ingredients": [], "container": "pot"},
             {"label": "broth", "states": ["hot"], "ingredients": [], "container": "pot"}]
    (foon_dir / "goals.json").write_text(json.dumps(goals))
    got, _, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), "--goal-json",
                      f"{foon_dir / 'goals.json'}{selector}")
    assert got == code
    if not selector:
        assert "holds 2 goals" in err and "goals.json#1" in err


def test_goal_json_text_and_bad_json(foon_dir, capsys):
    foon = str(foon_dir / "universal.txt")
    goal = '{"label": "broth", "states": ["hot"], "ingredients": [], "container": "pot"}'
    assert run(capsys, "--foon", foon, "--goal-json", goal)[0] == 0
    code, _, err = run(capsys, "--foon", foon, "--goal-json", '{"label": ')
    assert code == 2 and err.startswith("<--goal-json>:1:")


def test_bad_input_exits_2_with_file_line_col(foon_dir, capsys):
    foon = str(foon_dir / "universal.txt")
    (foon_dir / "bad.json").write_text('[\n  {"label": "x", "states": 3}\n]\n')
    code, _, err = run(capsys, "--foon", foon, "--kitchen", str(foon_dir / "bad.json"), *SOUP)
    assert code == 2 and err.startswith(f"{foon_dir / 'bad.json'}:2:")
    code, _, err = run(capsys, "--foon", str(foon_dir / "nope.txt"), *SOUP)
    assert code == 2 and "nope.txt:1:1: no such file" in err
    code, _, err = run(capsys, "--foon", foon)
    assert code == 2 and "--goal" in err
    code, _, err = run(capsys, "--foon", foon, *SOUP, "--goal-json", "{}")
    assert code == 2


def test_defaults_beside_the_foon_file(foon_dir, capsys):
    code, _, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), *SOUP,
                       "--format", "json")
    assert code == 0
    assert f"kitchen: {foon_dir / 'kitchen.json'} (beside the FOON)" in err
    assert f"utensils: {foon_dir / 'utensils.txt'} (beside the FOON)" in err
    assert f"motions: {foon_dir / 'motion.txt'} (beside the FOON)" in err


def test_defaults_fall_back_to_the_bundled_data(tmp_path, capsys):
    (tmp_path / "universal.txt").write_text(FOON)
    code, _, err = run(capsys, "--foon", str(tmp_path), "--goal", "stove", "--state", "on",
                       "--format", "json")
    # data/default-kitchen.json has the stove off: one turn on.
    assert code == 0
    assert f"kitchen: {default_table('kitchen')} (bundled default)" in err
    assert f"motions: {default_table('motions')} (bundled default)" in err


def test_given_tables_win_over_defaults(foon_dir, capsys):
    other = foon_dir / "other.txt"
    other.write_text("boil\t0.1\nheat\t0.1\nturn on\t0.1\n")
    code, out, err = run(capsys, "--foon", str(foon_dir / "universal.txt"), *SOUP,
                         "--motions", str(other), "--format", "json")
    assert code == 0 and f"motions: {other} (given)" in err
    assert json.loads(out)["average_success_rate"] == pytest.approx(0.1)


def test_bundled_defaults_are_valid_tables():
    from foon_tui.tables import load_motion_rates, load_object_list, load_utensils

    assert len(load_object_list(default_table("kitchen"))) >= 20
    assert "bowl" in load_utensils(default_table("utensils"))
    assert load_motion_rates(default_table("motions")).get("pour") is not None


def test_whole_process(foon_dir):
    proc = subprocess.run(
        [sys.executable, "-m", "foon_tui", "search", "--foon", str(foon_dir / "universal.txt"),
         *SOUP, "--algorithm", "gbfs-success", "--format", "json"],
        capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert set(data) == CONTRACT and data["unit_count"] == 3
    assert "textual" not in proc.stderr
    proc = subprocess.run(
        [sys.executable, "-m", "foon_tui", "search", "--foon", str(foon_dir / "universal.txt"),
         "--goal", "soup"], capture_output=True, text=True, check=False)  # ambiguous
    assert proc.returncode == 2 and "ambiguous" in proc.stderr


def test_search_imports_neither_textual_nor_rich_for_json(foon_dir):
    code = (
        "import sys\nfrom foon_tui.cli.dispatch import main\n"
        f"main(['search', '--foon', {str(foon_dir / 'universal.txt')!r}, '--goal', 'tea', "
        "'--format', 'json'])\n"
        "bad = sorted({m.split('.')[0] for m in sys.modules} & {'textual', 'rich', 'rapidfuzz'})\n"
        "sys.stderr.write(repr(bad))\nsys.exit(1 if bad else 0)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
