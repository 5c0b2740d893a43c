"""``foon export`` and ``foon search --format dot|graphml|pddl`` through main()."""

from __future__ import annotations

import io
import json

import networkx as nx
import pddl
import pytest

from foon_tui.cli.dispatch import main
from tests.helpers.fixtures import foon_text, write

SALAD = foon_text("salad-indexed.txt")
from tests.helpers.binaries import require_binary


@pytest.fixture()
def salad(tmp_path):
    write(tmp_path, "kitchen.json", json.dumps([
        {"label": "knife", "states": [], "ingredients": [], "container": None},
        {"label": "tomato", "states": ["whole"], "ingredients": [], "container": None},
        {"label": "bowl", "states": ["empty"], "ingredients": [], "container": None}]))
    write(tmp_path, "motion.txt", "chop\t0.5\npour\t0.9\n")
    write(tmp_path, "utensils.txt", "bowl\n")
    return write(tmp_path, "salad.txt", SALAD)


def test_every_format_to_stdout(salad, capsysbinary):
    for fmt in ("dot", "graphml", "json-graph"):
        assert main(["export", str(salad), "--to", fmt]) == 0
        out = capsysbinary.readouterr().out
        if fmt == "dot":
            assert out.startswith(b"digraph foon {") and b"p=0.50" in out
        elif fmt == "graphml":
            g = nx.read_graphml(io.BytesIO(out), force_multigraph=True)
            assert g.number_of_nodes() == 8
        else:
            g = nx.node_link_graph(json.loads(out), edges="links")
            assert g.nodes["m1"]["success_rate"] == 0.5


def test_pddl_into_a_folder_uses_the_marked_goal(salad, tmp_path, capsys):
    out = tmp_path / "plan"
    assert main(["export", str(salad), "--to", "pddl", "-o", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "problem.pddl"]
    domain = pddl.parse_domain(out / "domain.pddl")
    problem = pddl.parse_problem(out / "problem.pddl")
    assert {str(a.name) for a in domain.actions} == {"u1-chop", "u2-pour"}
    assert "salad__is-mixed__in-bowl" in (out / "problem.pddl").read_text()
    assert str(problem.domain_name) == "foon"
    assert "pddl: 2 actions" in capsys.readouterr().err


def test_pddl_without_a_goal_says_how_to_give_one(tmp_path, capsys):
    foon = write(tmp_path, "plain.txt", SALAD.replace("\t\t!", ""))
    assert main(["export", str(foon), "--to", "pddl"]) == 2
    assert "--goal" in capsys.readouterr().err


def test_refuses_to_overwrite_an_input(salad, capsys):
    before = salad.read_bytes()
    assert main(["export", str(salad), "--to", "dot", "-o", str(salad)]) == 2
    assert "input" in capsys.readouterr().err and salad.read_bytes() == before


def test_missing_path_and_bad_goal_are_one_line_errors(salad, tmp_path, capsys):
    assert main(["export", str(tmp_path / "nope.txt"), "--to", "dot"]) == 2
    assert "nope.txt:1:1: no such file or folder" in capsys.readouterr().err
    assert main(["export", str(salad), "--to", "dot", "--goal", "pizza"]) == 2
    err = capsys.readouterr().err
    assert "goal 'pizza' is in no unit" in err and "Traceback" not in err


def test_search_formats_export_the_task_tree(salad, tmp_path, capsysbinary):
    require_binary("dot")
    goal = ["--goal", "salad"]
    assert main(["search", "--foon", str(salad), *goal, "--format", "dot"]) == 0
    dot = capsysbinary.readouterr().out.decode()
    assert "task tree: salad (mixed; in bowl) (bfs)" in dot
    assert dot.count("[label=<<B>chop") == 1 and 'fillcolor="gold"' in dot
    assert main(["search", "--foon", str(salad), *goal, "--format", "graphml"]) == 0
    g = nx.read_graphml(io.BytesIO(capsysbinary.readouterr().out), force_multigraph=True)
    motions = [d["label"] for _, d in g.nodes(data=True) if d["kind"] == "motion"]
    assert sorted(motions) == ["chop", "pour"]
    out = tmp_path / "tree"
    assert main(["search", "--foon", str(salad), *goal, "--format", "pddl", "-o",
                 str(out)]) == 0
    assert pddl.parse_domain(out / "domain.pddl").actions
    assert main(["search", "--foon", str(salad), *goal, "-o", str(out / "x")]) == 2
