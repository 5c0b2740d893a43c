"""A parse cache that cannot run code: parsed FOON files kept as JSON between runs.

An entry holds the parse of a whole set of input files (units, headers, layout,
diagnostics), keyed by a content hash of every file (with its path, which provenance
names) and the package version, under ``$XDG_CACHE_HOME/foon-tui/`` (default
``~/.cache/foon-tui/``). Nodes are stored once each in tables (most objects recur) and
units refer to them by number, so a hit rebuilds the values without reading a line.
It also holds what is built on the parse: which units the index keeps, with the copies
of each, and the search's prepared form (:meth:`PreparedFoon.to_data`), so a hit keys
no unit and maps no object to its search identity.

It is data, never code (JSON through orjson: no pickle, no marshal), and it is never
trusted: the first line is a header with the format, version, key and a BLAKE2 digest
of the rest, and an entry whose header, digest or shape is off is ignored and rebuilt.
Entries are written to a temporary file and renamed, so two processes writing the same
entry leave one whole entry. A cache that cannot be read or written is simply not used.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Iterable
from itertools import chain
from pathlib import Path

import orjson

from . import __version__
from .diagnostics import Diagnostic
from .errors import FoonError, paused_gc
from .files import expand_paths, indexed, load
from .index import UniversalIndex
from .limits import read_input
from .model import (
    FunctionalUnit,
    Header,
    Motion,
    ObjectNode,
    Provenance,
    State,
    Subgraph,
    TimePoint,
    TimeSpan,
)
from .parse import ParseResult, decoded, file_lines, parse_data
from .shapes import (
    all_below,
    all_of,
    boolean,
    opt_float,
    opt_int,
    opt_text,
    rows_below,
    text,
)

FORMAT = "foon-tui-parse-cache/3"
SUFFIX = ".foon-cache.json"


def cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or ""
    root = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
    return root / "foon-tui"


def clear() -> int:
    """Remove every entry (and stray temporary files); returns how many files went."""
    folder = cache_dir()
    n = 0
    try:
        names = os.listdir(folder)
    except OSError:
        return 0
    for name in names:
        if name.endswith((SUFFIX, ".tmp")):
            try:
                os.unlink(folder / name)
                n += 1
            except OSError:
                pass
    return n


def entry_key(files: list[Path], blobs: list[bytes]) -> str:
    h = hashlib.blake2b(digest_size=20)
    h.update(f"{FORMAT}\0{__version__}\0".encode())
    for f, data in zip(files, blobs):
        name = str(f).encode("utf-8", "surrogateescape")
        h.update(len(name).to_bytes(8, "little") + name)
        h.update(len(data).to_bytes(8, "little") + hashlib.blake2b(data).digest())
    return h.hexdigest()


def load_cached(paths: Iterable[str | Path], *, use_cache: bool = True,
                ) -> tuple[UniversalIndex, list[ParseResult], list[str]]:
    """Like :func:`foon_tui.files.load`, answered from the cache when the files are unchanged."""
    paths = list(paths)
    if not use_cache:
        return load(paths)
    files, missing = expand_paths(paths)
    files = sorted(set(files), key=str)
    try:  # as the parser reads them: a FIFO or an oversized file is refused, never read
        blobs = [read_input(f) for f in files]
    except (OSError, FoonError):  # the parser reports it the usual way
        return load(paths)
    key = entry_key(files, blobs)
    try:
        path = cache_dir() / f"{key}{SUFFIX}"
    except RuntimeError:  # no home folder to keep a cache in
        return load(paths)
    hit = _read_entry(path, key, files, blobs)
    if hit is not None:
        index, results = hit
        return index, results, missing
    # Parse the very bytes that were hashed: a file changed since is never kept under this key.
    with paused_gc():
        results = [parse_data(b, str(f)) for f, b in zip(files, blobs)]
        index = indexed(results)
    from .search.prepared import PreparedFoon

    prepared = PreparedFoon(index)  # what the search builds next, built here to be kept
    prepared.keep_for(index)
    _write_entry(path, key, results, blobs, index, prepared)
    return index, results, missing


# --- reading --------------------------------------------------------------------------
def _read_entry(path: Path, key: str, files: list[Path], blobs: list[bytes],
                ) -> tuple[UniversalIndex, list[ParseResult]] | None:
    try:
        data = path.read_bytes()
    except OSError:
        return None
    try:
        head, _, body = data.partition(b"\n")
        header = orjson.loads(head)
        if (type(header) is not dict or header.get("format") != FORMAT
                or header.get("version") != __version__ or header.get("key") != key
                or header.get("digest") != hashlib.blake2b(body).hexdigest()):
            return None
        doc = orjson.loads(body)
        names = [*all_of(doc.pop("names"), str), None]  # file names and sources
        results, objects = _decode(doc, blobs, names)
        if [r.path for r in results] != [str(f) for f in files]:
            return None
        index = _decode_index(doc.pop("index"), results, names)
        from .search.prepared import PreparedFoon

        PreparedFoon.from_data(index, doc.pop("prepared"), objects)  # the search takes it
    except (ValueError, TypeError, KeyError, IndexError, AttributeError):
        return None  # corrupt, truncated or not ours: rebuilt from the files
    return index, results


def _decode_index(rows: list, results: list[ParseResult], names: list[str | None],
                  ) -> UniversalIndex:
    """The index as it was written: its units (each a file's unit) and their copies."""
    units, copies = [], []
    for row in rows:
        unit = results[row[0]].subgraph.units[row[1]]
        units.append(unit)
        copies.append(unit.provenance if len(row) == 2 else tuple(
            _provenance(names, a, b, c) for a, b, c in row[2]))
    return UniversalIndex.of_distinct(units, copies)


def _provenance(names: list[str | None], a, b, c) -> Provenance:
    """A provenance row: file and source by their number in the names (-1: none)."""
    limit = len(names) - 1  # names ends in the None that -1 stands for
    if type(a) is not int or type(c) is not int or not (-1 <= a < limit and -1 <= c < limit):
        raise ValueError("name number out of range")
    return Provenance(names[a], opt_int(b), names[c])


def _decode(doc: dict, blobs: list[bytes], names: list[str | None],
            ) -> tuple[list[ParseResult], list[ObjectNode]]:
    # The digest already rules out damage; the constructors still check every label, and
    # anything of the wrong shape raises, which makes the entry a miss.
    objects, motions = _decode_nodes(doc)
    motions_or_none = [*motions, None]  # [-1] is None
    results = [_decode_file(f, blob, names, objects, motions_or_none)
               for f, blob in zip(doc["files"], blobs, strict=True)]
    return results, objects


def _decode_nodes(doc: dict) -> tuple[list[ObjectNode], list[Motion]]:
    # Column by column, each checked in C; the constructors still check every label.
    none = type(None)
    # Each table is taken out of the document as it is read, so its JSON form goes while
    # the next is built (at a million units the document alone is gigabytes).
    rows = doc.pop("states")
    labels, idents, related, ingredients, raws = (
        all_of(column, *kinds) for column, kinds in zip(
            zip(*rows) if rows else ((),) * 5,
            ((str,), (int, none), (list, none), (list, none), (str, none))))
    for lists in (related, ingredients):
        all_of(chain.from_iterable(x for x in lists if x is not None), str)
    states = [State(label, ident, rel if rel is None else tuple(rel),
                    ing if ing is None else tuple(ing), raw)
              for label, ident, rel, ing, raw in zip(labels, idents, related, ingredients, raws)]
    rows = doc.pop("objects")
    labels, idents, flags, categories, marks, state_rows, raws = (
        all_of(column, *kinds) for column, kinds in zip(
            zip(*rows) if rows else ((),) * 7,
            ((str,), (int, none), (bool, none), (str, none), (bool,), (list,), (str, none))))
    state_rows = rows_below(state_rows, len(states))
    objects = [ObjectNode(label, ident, flag, category, marked,
                          tuple([states[i] for i in st]), raw)
               for label, ident, flag, category, marked, st, raw
               in zip(labels, idents, flags, categories, marks, state_rows, raws)]
    motions = [Motion(label, opt_int(ident), boolean(composite), tuple(map(_span, spans)),
                      _form(form), opt_text(raw))
               for label, ident, composite, form, raw, spans in doc["motions"]]
    return objects, motions


def _decode_file(f: dict, blob: bytes, names: list[str | None], objects: list[ObjectNode],
                 motions_or_none: list[Motion | None]) -> ParseResult:
    fpath = text(f["path"])
    provs: dict[tuple, Provenance] = {}
    rows = f.pop("units")
    ins_rows, ms, outs_rows, prov_rows = zip(*rows) if rows else ((),) * 4
    del rows
    ins_rows, outs_rows = (rows_below(r, len(objects)) for r in (ins_rows, outs_rows))
    ms = all_below(ms, len(motions_or_none), offset=1)  # -1: no motion
    for prov in prov_rows:
        for a, b, c in prov:
            key = (a, b, c)
            if key not in provs:
                provs[key] = _provenance(names, a, b, c)
    units = [FunctionalUnit(tuple([objects[i] for i in ins]), motions_or_none[m],
                            tuple([objects[i] for i in outs]),
                            tuple([provs[(a, b, c)] for a, b, c in prov]))
             for ins, m, outs, prov in zip(ins_rows, ms, outs_rows, prov_rows)]
    layout = f["layout"]
    sub = Subgraph(
        dialect=f["dialect"],
        headers=tuple(Header(text(t), opt_text(k), opt_text(v)) for t, k, v in f["headers"]),
        units=tuple(units),
        layout=None if layout is None else all_of(layout, str),
        newline="\r\n" if f["newline"] == "\r\n" else "\n",
        final_newline=boolean(f["final_newline"]),
        provenance_comments=boolean(f["provenance_comments"]),
    )
    diags = [Diagnostic(path=fpath, line=opt_int(a), col=opt_int(b), code=text(c), message=text(d))
             for a, b, c, d in f["diagnostics"]]
    spans = rows_below(f.pop("spans"), 1 << 62)
    lines = f["text_lines"]
    if type(lines) is bool:  # the file's own lines (most files), or none
        lines = decoded(blob) if lines else []  # split on first use
    else:
        lines = list(all_of(lines, str))
    if len(spans) != len(units) or not set(map(len, spans)) <= {2}:
        raise ValueError("not a parse of this file")
    return ParseResult(fpath, sub, diags, spans, lines)


def _span(s) -> TimeSpan:
    stext, ssec, sassumed, etext, esec, eassumed, sep = s
    return TimeSpan(TimePoint(text(stext), opt_float(ssec), boolean(sassumed)),
                    TimePoint(text(etext), opt_float(esec), boolean(eassumed)),
                    "-" if sep == "-" else ",")


def _form(v) -> str:
    if v not in ("none", "columns", "angle", "assumed"):
        raise ValueError("unknown time form")
    return v


# --- writing --------------------------------------------------------------------------
def _encode(results: list[ParseResult], blobs: list[bytes], index: UniversalIndex,
            prepared) -> dict:
    states: dict[int, int] = {}
    objects: dict[int, int] = {}
    motions: dict[int, int] = {}
    st_rows: list = []
    ob_rows: list = []
    mo_rows: list = []
    keep: list = []  # the nodes numbered by id(): kept alive so ids stay unique

    def state(s: State) -> int:
        n = states.get(id(s))
        if n is None:
            n = states[id(s)] = len(st_rows)
            keep.append(s)
            st_rows.append([s.label, s.id, s.related, s.ingredients, s.raw])
        return n

    def obj(o: ObjectNode) -> int:
        n = objects.get(id(o))
        if n is None:
            n = objects[id(o)] = len(ob_rows)
            keep.append(o)
            ob_rows.append([o.label, o.id, o.motion_flag, o.category, o.marked,
                            [state(s) for s in o.states], o.raw])
        return n

    names: dict[str, int] = {}  # file names and sources of provenance, each once

    def name(text: str | None) -> int:
        if text is None:
            return -1
        n = names.get(text)
        if n is None:
            n = names[text] = len(names)
        return n

    def motion(m: Motion | None) -> int:
        if m is None:
            return -1
        n = motions.get(id(m))
        if n is None:
            n = motions[id(m)] = len(mo_rows)
            keep.append(m)
            mo_rows.append([m.label, m.id, m.composite, m.time_form, m.raw,
                            [[s.start.text, s.start.seconds, s.start.assumed, s.end.text,
                              s.end.seconds, s.end.assumed, s.separator] for s in m.spans]])
        return n

    files = [_encode_file(r, blob, obj, motion, name)
             for r, blob in zip(results, blobs, strict=True)]
    where = {id(u): (f, k) for f, r in enumerate(results) for k, u in enumerate(r.subgraph.units)}
    rows = []
    for u in index:  # each stored unit is one of the files' units; its copies, when several
        copies = index.provenance(u)
        rows.append([*where[id(u)]] if copies == u.provenance else
                    [*where[id(u)], [[name(p.file), p.line, name(p.source)] for p in copies]])
    return {"states": st_rows, "objects": ob_rows, "motions": mo_rows, "files": files,
            "index": rows, "prepared": prepared.to_data(objects), "names": list(names)}


def _encode_file(r: ParseResult, blob: bytes, obj, motion, name) -> dict:
    """One file's entry; ``obj``, ``motion`` and ``name`` number the nodes and names."""
    sub = r.subgraph
    return {
        "path": r.path,
        "dialect": sub.dialect,
        "headers": [[h.text, h.key, h.value] for h in sub.headers],
        "layout": sub.layout,
        "newline": sub.newline,
        "final_newline": sub.final_newline,
        "provenance_comments": sub.provenance_comments,
        "units": [[[obj(o) for o in u.inputs], motion(u.motion), [obj(o) for o in u.outputs],
                   [[name(p.file), p.line, name(p.source)] for p in u.provenance]]
                  for u in sub.units],
        "spans": r.unit_spans,
        "diagnostics": [[d.line, d.col, d.code, d.message] for d in r.diagnostics],
        # Most files' lines are read again from their bytes (at hand for the key).
        "text_lines": (True if r.text_lines and r.text_lines == file_lines(decoded(blob))[0]
                       else r.text_lines or False),
    }


def _write_entry(path: Path, key: str, results: list[ParseResult], blobs: list[bytes],
                 index: UniversalIndex, prepared) -> None:
    try:
        body = orjson.dumps(_encode(results, blobs, index, prepared))
    except (TypeError, ValueError):  # e.g. a lone surrogate: such files go uncached
        return
    header = orjson.dumps({"format": FORMAT, "version": __version__, "key": key,
                           "digest": hashlib.blake2b(body).hexdigest()})
    try:
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        fd, tmp = tempfile.mkstemp(prefix=f".{key[:16]}.", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(header + b"\n" + body)
            os.replace(tmp, path)  # atomic: readers see the old entry or the new one
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError:
        pass  # a read-only or full cache folder only costs speed
