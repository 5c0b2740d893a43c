"""A parse cache that cannot run code: parsed FOON files kept as JSON between runs.

An entry holds the parse of a whole set of input files (units, headers, layout,
diagnostics), keyed by a content hash of every file (with its path, which provenance
names) and the package version, under ``$XDG_CACHE_HOME/foon-tui/`` (default
``~/.cache/foon-tui/``). Nodes are stored once each in tables (most objects recur) and
units refer to them by number, so a hit rebuilds the values without reading a line.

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
from pathlib import Path

import orjson

from . import __version__
from .diagnostics import Diagnostic
from .errors import FoonError
from .files import expand_paths, load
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
from .parse import ParseResult

FORMAT = "foon-tui-parse-cache/1"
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
    results = _read_entry(path, key, files)
    if results is None:
        index, results, missing = load(paths)
        _write_entry(path, key, results)
        return index, results, missing
    index = UniversalIndex()
    for r in results:
        index.extend(r.subgraph.units)
    return index, results, missing


# --- reading --------------------------------------------------------------------------
def _read_entry(path: Path, key: str, files: list[Path]) -> list[ParseResult] | None:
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
        results = _decode(orjson.loads(body))
    except (ValueError, TypeError, KeyError, IndexError, AttributeError):
        return None  # corrupt, truncated or not ours: rebuilt from the files
    if [r.path for r in results] != [str(f) for f in files]:
        return None
    return results


def _decode(doc: dict) -> list[ParseResult]:
    # The digest already rules out damage; the constructors still check every label, and
    # anything of the wrong shape raises, which makes the entry a miss.
    states = [State(label, _int(ident), _strs(related), _strs(ingredients), _opt_str(raw))
              for label, ident, related, ingredients, raw in doc["states"]]
    objects = [ObjectNode(label, _int(ident), _opt_bool(flag), _opt_str(category),
                          _bool(marked), tuple([states[i] for i in st]), _opt_str(raw))
               for label, ident, flag, category, marked, st, raw in doc["objects"]]
    motions = [Motion(label, _int(ident), _bool(composite), tuple(map(_span, spans)),
                      _form(form), _opt_str(raw))
               for label, ident, composite, form, raw, spans in doc["motions"]]
    results = []
    for f in doc["files"]:
        fpath = _str(f["path"])
        provs: dict[tuple, Provenance] = {}
        units = []
        for ins, m, outs, prov in f["units"]:
            ps = []
            for a, b, c in prov:
                p = provs.get((a, b, c))
                if p is None:
                    p = provs[(a, b, c)] = Provenance(_opt_str(a), _int(b), _opt_str(c))
                ps.append(p)
            units.append(FunctionalUnit(
                tuple([objects[i] for i in ins]), None if m < 0 else motions[m],
                tuple([objects[i] for i in outs]), tuple(ps)))
        layout = f["layout"]
        sub = Subgraph(
            dialect=f["dialect"],
            headers=tuple(Header(_str(t), _opt_str(k), _opt_str(v)) for t, k, v in f["headers"]),
            units=tuple(units),
            layout=None if layout is None else tuple(_strs(layout)),
            newline="\r\n" if f["newline"] == "\r\n" else "\n",
            final_newline=_bool(f["final_newline"]),
            provenance_comments=_bool(f["provenance_comments"]),
        )
        diags = [Diagnostic(path=fpath, line=_int(a), col=_int(b), code=_str(c), message=_str(d))
                 for a, b, c, d in f["diagnostics"]]
        spans = [(_int(a), _int(b)) for a, b in f["spans"]]
        lines = f["text_lines"]
        if len(spans) != len(units) or type(lines) is not list or not all(
                type(x) is str for x in lines):
            raise ValueError("not a parse of this file")
        results.append(ParseResult(fpath, sub, diags, spans, lines))
    return results


def _span(s) -> TimeSpan:
    stext, ssec, sassumed, etext, esec, eassumed, sep = s
    return TimeSpan(TimePoint(_str(stext), _float(ssec), _bool(sassumed)),
                    TimePoint(_str(etext), _float(esec), _bool(eassumed)),
                    "-" if sep == "-" else ",")


def _str(v) -> str:
    if type(v) is not str:
        raise TypeError("expected a string")
    return v


def _opt_str(v) -> str | None:
    return None if v is None else _str(v)


def _strs(v) -> tuple[str, ...] | None:
    return None if v is None else tuple(_str(x) for x in v)


def _int(v) -> int | None:
    if v is not None and type(v) is not int:
        raise TypeError("expected an integer")
    return v


def _float(v) -> float | None:
    if v is not None and type(v) not in (int, float):
        raise TypeError("expected a number")
    return None if v is None else float(v)


def _bool(v) -> bool:
    if type(v) is not bool:
        raise TypeError("expected true or false")
    return v


def _opt_bool(v) -> bool | None:
    return None if v is None else _bool(v)


def _form(v) -> str:
    if v not in ("none", "columns", "angle", "assumed"):
        raise ValueError("unknown time form")
    return v


# --- writing --------------------------------------------------------------------------
def _encode(results: list[ParseResult]) -> dict:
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

    files = []
    for r in results:
        sub = r.subgraph
        files.append({
            "path": r.path,
            "dialect": sub.dialect,
            "headers": [[h.text, h.key, h.value] for h in sub.headers],
            "layout": sub.layout,
            "newline": sub.newline,
            "final_newline": sub.final_newline,
            "provenance_comments": sub.provenance_comments,
            "units": [[[obj(o) for o in u.inputs], motion(u.motion), [obj(o) for o in u.outputs],
                       [[p.file, p.line, p.source] for p in u.provenance]] for u in sub.units],
            "spans": r.unit_spans,
            "diagnostics": [[d.line, d.col, d.code, d.message] for d in r.diagnostics],
            "text_lines": r.text_lines,
        })
    return {"states": st_rows, "objects": ob_rows, "motions": mo_rows, "files": files}


def _write_entry(path: Path, key: str, results: list[ParseResult]) -> None:
    try:
        body = orjson.dumps(_encode(results))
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
