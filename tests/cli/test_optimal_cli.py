"""``foon search --algorithm optimal`` and its flags, and that only it imports the solver."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from foon_tui.cli.dispatch import main
from tests.helpers.fixtures import SOUP_GOAL, fixture_json

SOUP = SOUP_GOAL

KITCHEN = fixture_json("foon/soup-kitchen.json")


def run(capsys, foon_dir, *argv) -> tuple[int, str, str]:
    code = main(["search", "--foon", str(foon_dir / "universal.txt"), *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_optimal_text_says_proved(foon_dir, capsys):
    code, out, _ = run(capsys, foon_dir, *SOUP, "--algorithm", "optimal")
    assert code == 0
    assert "proof: optimal ✓" in out and "objective: units" in out
    assert "executable: yes" in out


def test_optimal_json_fields(foon_dir, capsys):
    code, out, _ = run(capsys, foon_dir, *SOUP, "--algorithm", "optimal", "--format", "json",
                       "--objective", "success", "--time-limit", "5")
    assert code == 0
    data = json.loads(out)
    assert data["algorithm"] == "optimal" and data["objective"] == "success"
    assert data["optimal"] is True and data["gap"] == 0.0 and data["executable"] is True
    assert data["objective_value"] == pytest.approx(data["lower_bound"])
    assert data["first_seconds"] <= data["seconds"]


def test_alternatives_json_is_a_list_in_order(foon_dir, capsys):
    code, out, _ = run(capsys, foon_dir, *SOUP, "--algorithm", "optimal", "--alternatives", "3",
                       "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert isinstance(data, list) and 1 <= len(data) <= 3
    values = [d["objective_value"] for d in data]
    assert values == sorted(values)


@pytest.mark.parametrize("argv, message", [
    (["--objective", "lex"], "--objective goes with --algorithm optimal"),
    (["--time-limit", "1", "--alternatives", "2"],
     "--time-limit and --alternatives go with --algorithm optimal"),
    (["--inputs-count", "nodes"], "--inputs-count goes with --algorithm gbfs-inputs"),
    (["--algorithm", "optimal", "--alternatives", "2", "--format", "foon"], "use --format text"),
    (["--suggest-items", "--objective", "success"], "takes no --objective"),
])
def test_flags_out_of_place_are_bad_input(foon_dir, capsys, argv, message):
    code, out, err = run(capsys, foon_dir, *SOUP, *argv)
    assert code == 2 and out == "" and message in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("value", ["0", "-1", "soon", "inf"])
def test_time_limit_must_be_positive(foon_dir, capsys, value):
    with pytest.raises(SystemExit) as exc:
        run(capsys, foon_dir, *SOUP, "--algorithm", "optimal", "--time-limit", value)
    assert exc.value.code == 2
    assert "positive number of seconds" in capsys.readouterr().err


def test_suggest_items_names_what_to_add(foon_dir, capsys, tmp_path):
    # Without the cold broth in the pot the soup cannot be made. One item is enough: the
    # cold broth (then heat, boil) or the hot broth (then boil alone); fewer units win.
    kitchen = [k for k in KITCHEN if k["label"] != "broth"]
    (tmp_path / "k2.json").write_text(json.dumps(kitchen))
    code, out, _ = run(capsys, foon_dir, *SOUP, "--kitchen", str(tmp_path / "k2.json"),
                       "--algorithm", "optimal")
    assert code == 1 and "--suggest-items" in out
    code, out, _ = run(capsys, foon_dir, *SOUP, "--kitchen", str(tmp_path / "k2.json"),
                       "--suggest-items", "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert data["extra_items"] == [dict(KITCHEN[0], states=["hot"])]
    assert data["executable"] and data["optimal"] and data["unit_count"] == 1


def _modules_after(argv: list[str], foon_dir: Path) -> set[str]:
    code = (
        "import sys\n"
        "from foon_tui.cli.dispatch import main\n"
        f"rc = main({argv!r})\n"
        "print(' '.join(m for m in ('highspy', 'numpy') if m in sys.modules))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=foon_dir, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    return set(proc.stdout.split("\n")[-2].split())


def test_only_optimal_imports_the_solver(foon_dir):
    base = ["search", "--foon", str(foon_dir / "universal.txt"), *SOUP, "--format", "json"]
    for alg in ("bfs", "ids", "gbfs-success", "gbfs-inputs"):
        assert "highspy" not in _modules_after([*base, "--algorithm", alg], foon_dir), alg
    goals = foon_dir / "goals.json"
    goals.write_text(json.dumps([{"label": "soup", "states": ["cooked"], "ingredients": [],
                                  "container": "pot"}]))
    compare = ["compare", "--foon", str(foon_dir / "universal.txt"), "--goals", str(goals)]
    assert "highspy" not in _modules_after([*compare, "--algorithm", "bfs", "ids"], foon_dir)
    # ... and the check can fail: optimal does import it.
    assert "highspy" in _modules_after([*base, "--algorithm", "optimal"], foon_dir)


def test_out_of_time_says_best_found(foon_dir, capsys):
    code, out, _ = run(capsys, foon_dir, *SOUP, "--algorithm", "optimal", "--time-limit", "1e-9")
    assert code == 0 and "proof: best found, gap unknown" in out


def test_compare_on_the_universal_foon_totals_and_marks(universal_dir, capsys):
    code = main(["compare", "--foon", str(universal_dir / "FOON.txt"), "--goals",
                 str(universal_dir / "goal_nodes.json"), "--format", "json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1  # some goals are not found
    totals = data["totals"]
    assert {a: t["units"] for a, t in totals.items()} == {
        "bfs": 536, "ids": 495, "gbfs-success": 535, "gbfs-inputs": 501, "optimal": 433}
    assert all(t["goals"] == 23 for t in totals.values())
    assert {a: t["not_executable"] for a, t in totals.items()} == {
        "bfs": 0, "ids": 0, "gbfs-success": 8, "gbfs-inputs": 1, "optimal": 0}
    whipped = next(g for g in data["goals"] if g["name"] == "whipped cream")
    assert not whipped["makeable"] and whipped["results"]["bfs"]["found"]
    assert not whipped["results"]["bfs"]["executable"]
