"""Statistics of a set of FOON files: counts, frequencies, time coverage, centrality.

:func:`compute` returns plain data (dicts and lists, JSON-ready); ``foon stats``
presents it as text with bar charts, JSON or CSV.

- Counts: files, distinct units (and copies), objects (distinct FOON identities:
  label plus states as written), object labels, motions, state labels; units copied
  across files and within one file; per file, its units and how many no other file has.
- Frequencies: units per motion, and occurrences of object labels and state labels.
- Time coverage, per file and per video (the ``# Source:`` header): the seconds the
  units' known spans cover (their union), the gaps between covered stretches longer
  than ``gap`` seconds, and spans that overlap an earlier one. Units with unknown
  times (``Assumed``) are counted apart.
- Centrality on the object projection, a directed graph with an edge from an object to
  every output of every unit it is an input of (self-loops, an object that comes out
  unchanged, are left out): degree (in + out, over n - 1), eigenvector (the in-edge,
  "left" eigenvector, as networkx defines it for directed graphs) and Katz, with
  ``alpha`` half the inverse of the largest eigenvalue (the series converges below the
  inverse), all computed by networkx.
- Motions missing from the success-rate table; dead ends: inputs (search identities)
  that no unit makes and no kitchen holds.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping, Sequence

from .index import UniversalIndex
from .model import KitchenItem
from .parse import ParseResult


def _round(x: float) -> float:
    return round(x, 3)


def counts(index: UniversalIndex, results: Sequence[ParseResult]) -> dict:
    copies = sum(len(r.subgraph.units) for r in results)
    across = within = 0
    for u in index:
        files = [p.file for p in index.provenance(u)]
        distinct = set(files)
        if len(distinct) > 1:
            across += 1
        if len(files) > len(distinct):
            within += 1
    s = index.stats()
    return {"files": len(results), "units": s.units, "unit_copies": copies,
            "objects": s.objects, "object_labels": s.labels, "motions": s.motions,
            "states": s.states, "units_in_several_files": across,
            "units_repeated_in_a_file": within}


def per_file(index: UniversalIndex, results: Sequence[ParseResult]) -> list[dict]:
    out = []
    for r in results:
        keys = dict.fromkeys(u.key for u in r.subgraph.units)
        own = sum(1 for k in keys
                  if {p.file for p in index.provenance(k)} <= {r.path})
        out.append({"file": r.path, "units": len(r.subgraph.units),
                    "distinct_units": len(keys), "only_here": own,
                    "shared": len(keys) - own,
                    "errors": sum(1 for d in r.diagnostics if d.is_error)})
    return out


def frequencies(index: UniversalIndex, top: int) -> dict:
    return {name: [{"label": k, "count": n} for k, n in counter.most_common(top)]
            for name, counter in (("motions", index.motions), ("objects", index.labels),
                                  ("states", index.states))}


# --- time coverage ----------------------------------------------------------------
def _coverage(spans: list[tuple[float, float, str]], unknown: int, gap: float) -> dict:
    """Union, gaps and overlaps of (start, end, where) spans."""
    spans = sorted(spans)
    covered = 0.0
    gaps = []
    overlaps = []
    cur_start = cur_end = None
    last_where = None
    for start, end, where in spans:
        if cur_end is None:
            cur_start, cur_end, last_where = start, end, where
            continue
        if start < cur_end:
            overlaps.append({"span": where, "overlaps": last_where,
                             "seconds": _round(min(end, cur_end) - start)})
        if start > cur_end:
            covered += cur_end - cur_start
            if start - cur_end > gap:
                gaps.append({"from": _round(cur_end), "to": _round(start),
                             "seconds": _round(start - cur_end)})
            cur_start, cur_end = start, end
        else:
            cur_end = max(cur_end, end)
        if end >= cur_end:
            last_where = where
    if cur_end is not None:
        covered += cur_end - cur_start
    return {"spans": len(spans), "untimed_units": unknown,
            "annotated_seconds": _round(covered),
            "first": _round(spans[0][0]) if spans else None,
            "last": _round(max(e for _, e, _ in spans)) if spans else None,
            "gaps": gaps, "overlaps": overlaps}


def known_spans(unit) -> list[tuple[float, float]]:
    """A unit's (start, end) seconds where both are known and the end is not before."""
    return [(s.start.seconds, s.end.seconds) for s in (unit.motion.spans if unit.motion else ())
            if s.start.seconds is not None and s.end.seconds is not None
            and s.end.seconds >= s.start.seconds]


def unit_coverage(units: Sequence, gap: float) -> dict:
    """Coverage of some units (e.g. a file being edited), without line numbers."""
    spans = [(a, b, "") for u in units for a, b in known_spans(u)]
    return _coverage(spans, sum(1 for u in units if not known_spans(u)), gap)


def _spans(r: ParseResult) -> tuple[list[tuple[float, float, str]], int]:
    out = []
    unknown = 0
    for n, u in enumerate(r.subgraph.units):
        line = r.unit_spans[n][0] if n < len(r.unit_spans) else 0
        known = known_spans(u)
        if not known:
            unknown += 1
        out += [(a, b, f"{r.path}:{line}") for a, b in known]
    return out, unknown


def coverage(results: Sequence[ParseResult], gap: float) -> dict:
    files = []
    videos: dict[str, tuple[list, int, list[str]]] = {}
    for r in results:
        spans, unknown = _spans(r)
        files.append({"file": r.path, **_coverage(spans, unknown, gap)})
        for video in r.subgraph.header("Source") or ["(no source)"]:
            got = videos.setdefault(video, ([], 0, []))
            videos[video] = (got[0] + spans, got[1] + unknown, [*got[2], r.path])
    return {"gap_seconds": gap, "files": files,
            "videos": [{"video": v, "files": fs, **_coverage(sp, unk, gap)}
                       for v, (sp, unk, fs) in videos.items()]}


# --- centrality --------------------------------------------------------------------
def object_projection(units: Iterable) -> tuple[dict, list[tuple]]:
    """(object key -> display text, edges) of the object projection."""
    from .search.identity import view_of
    from .search.result import Obj

    names: dict = {}
    edges: dict = {}
    for u in units:
        for o in (*u.inputs, *u.outputs):
            if o.key not in names:
                names[o.key] = Obj.of_view(view_of(o)).describe()
        for i in u.inputs:
            for o in u.outputs:
                if i.key != o.key:
                    edges.setdefault((i.key, o.key), None)
    return names, list(edges)


def centrality(units: Iterable, top: int) -> dict:
    import networkx as nx

    names, edges = object_projection(units)
    g = nx.DiGraph()
    g.add_nodes_from(names)
    g.add_edges_from(edges)
    out: dict = {"objects": g.number_of_nodes(), "edges": g.number_of_edges()}
    if g.number_of_nodes() < 2:
        return {**out, "degree": [], "eigenvector": [], "katz": [], "katz_alpha": None,
                "largest_eigenvalue": None}
    deg = nx.degree_centrality(g)
    try:
        eig = nx.eigenvector_centrality(g, max_iter=5000, tol=1e-8)
    except nx.PowerIterationFailedConvergence:
        eig = None
    lam = largest_eigenvalue(g, eig) if eig is not None else None
    alpha = 0.5 / lam if lam else 0.1
    try:
        katz = nx.katz_centrality(g, alpha=alpha, beta=1.0, max_iter=5000, tol=1e-8)
    except nx.PowerIterationFailedConvergence:
        katz = None

    def ranked(values: Mapping | None) -> list[dict] | None:
        if values is None:
            return None
        best = sorted(values.items(), key=lambda kv: (-kv[1], names[kv[0]]))[:top]
        return [{"object": names[k], "value": round(v, 6)} for k, v in best]

    return {**out, "degree": ranked(deg), "eigenvector": ranked(eig), "katz": ranked(katz),
            "katz_alpha": round(alpha, 6), "largest_eigenvalue":
            None if lam is None else round(lam, 6)}


def largest_eigenvalue(g, x: Mapping) -> float:
    """The eigenvalue of the in-edge eigenvector ``x``: (A^T x) . x / x . x."""
    num = sum(x[v] * sum(x[u] for u in g.predecessors(v)) for v in g)
    den = sum(v * v for v in x.values())
    return num / den if den else 0.0


# --- tables ------------------------------------------------------------------------
def missing_motions(index: UniversalIndex, rates: Mapping[str, float]) -> list[dict]:
    return [{"motion": m, "units": n} for m, n in sorted(index.motions.items())
            if m not in rates]


def dead_ends(index: UniversalIndex, kitchens: Iterable[KitchenItem], top: int) -> dict:
    from .search.identity import item_identity
    from .search.prepared import PreparedFoon
    from .search.result import Obj

    p = PreparedFoon(index)
    held = {item_identity(k) for k in kitchens}
    needed: Counter[int] = Counter()
    for ins in p.unit_in:
        needed.update(set(ins))
    dead = [(o, n) for o, n in needed.items()
            if not p.producers[o] and p.identities[o] not in held]
    dead.sort(key=lambda on: (-on[1], on[0]))
    return {"count": len(dead),
            "objects": [{"object": Obj.of_view(p.views[o]).describe(), "units": n}
                        for o, n in dead[:top]]}


def compute(index: UniversalIndex, results: Sequence[ParseResult], *,
            rates: Mapping[str, float], kitchens: Sequence[KitchenItem], gap: float = 10.0,
            top: int = 10, with_centrality: bool = True) -> dict:
    data = {
        "counts": counts(index, results),
        "files": per_file(index, results),
        "frequencies": frequencies(index, top),
        "coverage": coverage(results, gap),
        "missing_motions": missing_motions(index, rates),
        "dead_ends": dead_ends(index, kitchens, top),
    }
    if with_centrality:
        data["centrality"] = centrality(index, top)
    return data



def timeline(spans: Iterable[tuple[float, float]], length: float, width: int = 60) -> str:
    """A one-line bar of ``width`` cells over 0..``length`` seconds: ``█`` where a span
    covers at least half the cell, ``▌`` where it covers some of it, ``·`` elsewhere."""
    if length <= 0 or width <= 0:
        return ""
    cell = length / width
    cover = [0.0] * width
    for a, b in spans:
        a, b = max(a, 0.0), min(b, length)
        first = min(int(a // cell), width - 1)
        for i in range(first, width):
            lo, hi = i * cell, (i + 1) * cell
            if lo >= b:
                break
            cover[i] += max(0.0, min(hi, b) - max(lo, a))
    return "".join("█" if c >= cell / 2 else ("▌" if c > 0 else "·") for c in cover)

