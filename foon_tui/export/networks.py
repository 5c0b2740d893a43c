"""GraphML and node-link JSON through networkx, with every attribute of the FOON.

One ``networkx.MultiDiGraph`` (two units may join the same objects) with vertices
``o1..`` (objects) and ``m1..`` (motions) and edges object -> motion (``role=input``)
and motion -> object (``role=output``). Vertex attributes:

- every vertex: ``kind`` (``object`` or ``motion``), ``label``;
- objects: ``states`` (as written: ``in [bowl]``), ``plain_states``, ``ingredients``,
  ``container`` (the search view), ``object_ids`` (indexed ``O<id>``), ``files``,
  ``moved``, ``goal``;
- motions: ``unit`` (1-based number), ``motion_id``, ``composite``, ``start``/``end``
  (texts of the first span), ``start_seconds``/``end_seconds``, ``spans`` (every span),
  ``success_rate``, ``provenance`` (``FILE:LINE`` of every copy), ``sources`` (videos);
- edges: ``role``, ``position``, ``moved``.

GraphML holds only scalars, so lists are JSON text there (``'["chopped"]'``) and
absent values are left out; node-link JSON keeps lists and nulls as they are.
"""

from __future__ import annotations

import json

from .graph import FoonGraph


def _attrs(graph: FoonGraph) -> tuple[list[tuple[str, dict]], list[tuple[str, str, dict]]]:
    nodes = []
    for v in graph.objects.values():
        nodes.append((v.id, {
            "kind": "object", "label": v.label, "states": list(v.states),
            "plain_states": list(v.plain_states), "ingredients": list(v.ingredients),
            "container": v.container, "object_ids": list(v.object_ids),
            "files": list(v.files), "moved": v.moved, "goal": v.goal,
        }))
    for m in graph.motions:
        first = m.spans[0] if m.spans else None
        nodes.append((m.id, {
            "kind": "motion", "label": m.label, "unit": m.number, "motion_id": m.motion_id,
            "composite": m.composite,
            "start": first.start if first else None, "end": first.end if first else None,
            "start_seconds": first.start_seconds if first else None,
            "end_seconds": first.end_seconds if first else None,
            "spans": [{"start": s.start, "end": s.end, "start_seconds": s.start_seconds,
                       "end_seconds": s.end_seconds} for s in m.spans],
            "success_rate": m.success_rate,
            "provenance": [str(p) for p in m.provenance],
            "sources": list(dict.fromkeys(p.source for p in m.provenance if p.source)),
        }))
    edges = [(e.source, e.target, {"role": e.role, "position": e.position, "moved": e.moved})
             for e in graph.edges]
    return nodes, edges


def to_networkx(graph: FoonGraph, *, scalar: bool = False):
    """The graph as a networkx MultiDiGraph; ``scalar`` makes lists JSON text and drops
    None (what GraphML can hold)."""
    import networkx as nx

    def fit(d: dict) -> dict:
        if not scalar:
            return d
        return {k: json.dumps(v) if isinstance(v, list) else v
                for k, v in d.items() if v is not None}

    g = nx.MultiDiGraph()
    nodes, edges = _attrs(graph)
    g.add_nodes_from((n, fit(d)) for n, d in nodes)
    for s, t, d in edges:
        g.add_edge(s, t, **fit(d))
    return g


def to_graphml(graph: FoonGraph) -> bytes:
    import io

    import networkx as nx

    buf = io.BytesIO()
    nx.write_graphml(to_networkx(graph, scalar=True), buf, encoding="utf-8")
    return buf.getvalue()


def to_json_graph(graph: FoonGraph) -> str:
    import networkx as nx

    data = nx.node_link_data(to_networkx(graph), edges="links")
    return json.dumps(data, indent=1, ensure_ascii=False) + "\n"
