"""GraphML and node-link JSON read back whole by networkx."""

from __future__ import annotations

import io
import json

import networkx as nx
import pytest

from foon_tui.export.graph import build
from foon_tui.export.networks import to_graphml, to_json_graph
from foon_tui.files import load
from foon_tui.parse import parse_text
from tests.helpers.fixtures import foon_text

SALAD = foon_text("salad-indexed.txt")


def _expected(g):
    """Every attribute, from the graph model, as a format must carry it."""
    nodes = {}
    for v in g.objects.values():
        nodes[v.id] = {"kind": "object", "label": v.label, "states": v.states,
                       "plain_states": v.plain_states, "ingredients": v.ingredients,
                       "container": v.container, "object_ids": v.object_ids,
                       "files": v.files, "moved": v.moved, "goal": v.goal}
    for m in g.motions:
        nodes[m.id] = {"kind": "motion", "label": m.label, "unit": m.number,
                       "success_rate": m.success_rate, "composite": m.composite,
                       "provenance": [str(p) for p in m.provenance],
                       "start": m.spans[0].start if m.spans else None,
                       "end_seconds": m.spans[0].end_seconds if m.spans else None}
    return nodes


def _salad_graph():
    units = parse_text(SALAD, "salad.txt").subgraph.units
    return build(units, rates={"chop": 0.25})


def test_graphml_round_trip_keeps_every_attribute():
    g = _salad_graph()
    back = nx.read_graphml(io.BytesIO(to_graphml(g)), force_multigraph=True)
    assert isinstance(back, nx.MultiDiGraph)
    assert back.number_of_nodes() == len(g.objects) + len(g.motions) == 8
    assert back.number_of_edges() == len(g.edges) == 8
    for vid, want in _expected(g).items():
        got = dict(back.nodes[vid])
        for key, value in want.items():
            if value is None:
                assert key not in got, (vid, key)  # GraphML has no null: left out
            elif isinstance(value, list):
                assert json.loads(got[key]) == value, (vid, key)
            else:
                assert got[key] == value, (vid, key)
    chop = back.nodes["m1"]
    assert (chop["start"], chop["end"], chop["start_seconds"], chop["end_seconds"]) == (
        "0:05", "0:12", 5.0, 12.0)
    assert chop["success_rate"] == 0.25 and chop["provenance"] == '["salad.txt:3"]'
    roles = sorted((d["role"], d["moved"]) for _, _, d in back.edges(data=True))
    assert roles.count(("input", True)) == 3  # the tomato into chop and pour, the bowl


def test_node_link_json_round_trip_keeps_lists_and_nulls():
    g = _salad_graph()
    data = json.loads(to_json_graph(g))
    back = nx.node_link_graph(data, edges="links")
    assert back.is_directed() and back.is_multigraph()
    for vid, want in _expected(g).items():
        got = back.nodes[vid]
        for key, value in want.items():
            assert got[key] == value, (vid, key)
    assert back.nodes["m2"]["spans"] == [{"start": "0:20", "end": "0:31",
                                          "start_seconds": 20.0, "end_seconds": 31.0}]
    assert back.nodes["m2"]["success_rate"] is None  # pour has no rate here
    assert sorted(back.successors("m1")) == sorted(
        v.id for k, v in g.objects.items() if k[0] in ("knife", "tomato")
        and v.states != ["whole"])


@pytest.mark.parametrize("fmt", ["graphml", "json-graph"])
def test_shared_subgraph_loads_whole(fmt, foon111):
    index, _, _ = load([foon111 / "0001-whipped_cream.txt"])
    g = build(index.units())
    if fmt == "graphml":
        back = nx.read_graphml(io.BytesIO(to_graphml(g)), force_multigraph=True)
    else:
        back = nx.node_link_graph(json.loads(to_json_graph(g)), edges="links")
    assert back.number_of_nodes() == len(g.objects) + len(g.motions)
    assert back.number_of_edges() == len(g.edges)
    motions = [d for _, d in back.nodes(data=True) if d["kind"] == "motion"]
    assert len(motions) == len(index) and all(d["provenance"] for d in motions)
    assert any(d.get("start_seconds") is not None for d in motions)


def test_save_new_never_overwrites(tmp_path):
    from foon_tui.export.formats import export, save_new

    units = parse_text(SALAD, "salad.txt").subgraph.units
    dot = export(units, "dot")
    first = save_new(dot, tmp_path / "exports", "salad", "dot")
    second = save_new(dot, tmp_path / "exports", "salad", "dot")
    assert [p.name for p in first + second] == ["salad.dot", "salad-2.dot"]
    assert first[0].read_bytes() == dot.data
    plan = export(units, "pddl", goals=[build(units).objects[units[-1].outputs[-1].key]
                                        .identity])
    written = save_new(plan, tmp_path / "exports", "salad", "pddl")
    assert [p.relative_to(tmp_path).as_posix() for p in written] == [
        "exports/salad-pddl/domain.pddl", "exports/salad-pddl/problem.pddl"]
