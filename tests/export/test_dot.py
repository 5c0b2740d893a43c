"""Graphviz source in FOON's conventions, drawn by the real dot; hostile labels stay text."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from foon_tui.cli.dispatch import main
from foon_tui.export.dot import to_dot
from foon_tui.export.graph import build
from foon_tui.export.render import render
from foon_tui.parse import parse_text
from tests.helpers.fixtures import foon_text, write

SALAD = foon_text("salad-indexed.txt")
from tests.helpers.binaries import require_binary

SVG = "{http://www.w3.org/2000/svg}"


def _graph(text: str = SALAD, **kw):
    return build(parse_text(text, "salad.txt").subgraph.units, **kw)


def _svg_nodes(svg: bytes) -> dict[str, list[str]]:
    """Graphviz SVG: vertex name (the <title>) -> the texts drawn in it."""
    root = ET.fromstring(svg)
    out = {}
    for g in root.iter(f"{SVG}g"):
        if g.get("class") == "node":
            name = g.find(f"{SVG}title").text
            out[name] = ["".join(t.itertext()) for t in g.iter(f"{SVG}text")]
    return out


def test_objects_are_ellipses_motions_boxes_edges_run_inputs_motion_outputs():
    g = _graph(rates={"chop": 0.25})
    dot = to_dot(g)
    chop = g.motions[0]
    assert chop.label == "chop" and chop.time_text() == "0:05-0:12"
    assert "node [shape=ellipse" in dot and "node [shape=box" in dot
    knife = g.objects[next(k for k in g.objects if k[0] == "knife")]
    tomato_whole = next(v for v in g.objects.values() if v.states == ["whole"])
    # inputs -> motion -> outputs; the knife is one vertex, in and out of chop.
    assert f"  {knife.id} -> m1;" in dot and f"  m1 -> {knife.id};" in dot
    # the tomato moves (flag 1): bold edge and a double border; the knife does not.
    assert f"  {tomato_whole.id} -> m1 [penwidth=2.2" in dot
    assert f"{tomato_whole.id} [label=" in dot and "peripheries=2" in dot.split(
        f"  {tomato_whole.id} [")[1].split("\n")[0]
    assert "peripheries" not in dot.split(f"  {knife.id} [")[1].split("\n")[0]
    # the '!' goal is filled gold; the success rate and the composite star show.
    salad = next(v for v in g.objects.values() if v.label == "salad")
    assert salad.goal and 'fillcolor="gold"' in dot.split(f"  {salad.id} [")[1].split("\n")[0]
    assert "p=0.25" in dot and "<B>pour*</B>" in dot


def test_real_dot_draws_every_vertex_with_its_label(tmp_path):
    require_binary("dot")
    g = _graph()
    svg = render(to_dot(g, title="salad"), "svg")
    nodes = _svg_nodes(svg)
    assert set(nodes) == {v.id for v in g.objects.values()} | {m.id for m in g.motions}
    assert nodes["m1"] == ["chop", "0:05-0:12"]
    salad = next(v for v in g.objects.values() if v.label == "salad")
    assert nodes[salad.id] == ["salad", "mixed", "in", " bowl"]
    bowl = next(v for v in g.objects.values() if v.states == ["contains {tomato}"])
    assert nodes[bowl.id] == ["bowl", "contains", " tomato"]
    edges = [e for e in ET.fromstring(svg).iter(f"{SVG}g") if e.get("class") == "edge"]
    assert len(edges) == len(g.edges) == 8
    png = render(to_dot(g), "png")
    assert png.startswith(b"\x89PNG\r\n")
    assert render(to_dot(g), "pdf").startswith(b"%PDF")


def test_hostile_labels_stay_text_through_real_dot():
    require_binary("dot")
    evil = 'x"]; n9 [label="pwned" shape=box]; <B>&amp; \\N \\G {a} ]]>'
    text = SALAD.replace("O1\tknife\t0", f"O1\t{evil}\t0")
    g = _graph(text)
    dot = to_dot(g, title=evil, clusters=True)
    svg = render(dot, "svg")
    nodes = _svg_nodes(svg)
    assert "n9" not in nodes and len(nodes) == len(g.objects) + len(g.motions)
    drawn = [t for texts in nodes.values() for t in texts]
    assert evil in drawn  # the label exactly as written, nothing interpreted
    root = ET.fromstring(svg)
    titles = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert evil in titles  # the graph title too (a quoted string, not HTML)


def test_clusters_box_each_source_file(tmp_path):
    require_binary("dot")
    a = write(tmp_path, "a.txt", SALAD)
    b = write(tmp_path, "b.txt", "//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    from foon_tui.files import load

    index, _, _ = load([a, b])
    g = build(index.units())
    dot = to_dot(g, clusters=True)
    assert dot.count("subgraph cluster_") == 2
    svg = render(dot, "svg")
    clusters = [c for c in ET.fromstring(svg).iter(f"{SVG}g") if c.get("class") == "cluster"]
    labels = sorted("".join(t.itertext()) for c in clusters for t in c.iter(f"{SVG}text"))
    assert labels == sorted([str(a), str(b)])


def test_missing_dot_says_install_graphviz_or_use_dot(tmp_path):
    foon = write(tmp_path, "salad.txt", SALAD)
    empty = tmp_path / "bin"
    empty.mkdir()
    env = {"PATH": str(empty), "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    base = [sys.executable, "-m", "foon_tui", "export", str(foon)]
    done = subprocess.run([*base, "--to", "svg", "-o", str(tmp_path / "x.svg")], env=env,
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2
    assert "install graphviz" in done.stderr and "--to dot" in done.stderr
    assert "Traceback" not in done.stderr and not (tmp_path / "x.svg").exists()
    done = subprocess.run([*base, "--to", "dot"], env=env, capture_output=True, text=True,
                          timeout=120, check=False)
    assert done.returncode == 0 and done.stdout.startswith("digraph foon {")


def test_cli_writes_a_real_svg(tmp_path, capsys):
    require_binary("dot")
    foon = write(tmp_path, "salad.txt", SALAD)
    out = tmp_path / "salad.svg"
    assert main(["export", str(foon), "--to", "svg", "-o", str(out)]) == 0
    nodes = _svg_nodes(out.read_bytes())
    assert sorted(nodes) == ["m1", "m2", "o1", "o2", "o3", "o4", "o5", "o6"]
    assert capsys.readouterr().out == ""  # written to the file, not stdout


def test_readme_picture_is_a_task_tree_drawn_by_dot():
    """docs/task-tree-tomato-salad.svg: regenerate with the command in the README."""
    svg = (Path(__file__).resolve().parents[2] / "docs" / "task-tree-tomato-salad.svg")
    nodes = _svg_nodes(svg.read_bytes())
    motions = sorted(texts[0] for name, texts in nodes.items() if name.startswith("m"))
    assert motions == ["add", "add", "drizzle", "mix", "slice", "slice"]
    assert ["tomato salad", "mixed", "in", " salad bowl"] in nodes.values()
    assert b"Generated by graphviz" in svg.read_bytes()
