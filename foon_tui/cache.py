"""A parse cache that cannot run code: parsed FOON files kept as JSON between runs.

An entry holds the parse of a whole set of input files, keyed by a content hash of
every file (with its path, which provenance names) and the package version, under
``$XDG_CACHE_HOME/foon-tui/`` (default ``~/.cache/foon-tui/``). It has three lines:

1. a header: the format, version, key and a BLAKE2 digest of each of the two parts;
2. what a search needs: each file's name, dialect, unit count and diagnostics, and the
   search's prepared form (:meth:`PreparedFoon.to_data`) with where each unit was
   written, so a search on a hit builds no unit at all (:func:`load_search`);
3. the parse itself: nodes stored once each in tables (most objects recur), units
   referring to them by number, layout, and which units the index keeps with the copies
   of each; read when something needs the units (:func:`load_cached`, or a search
   writing its tree as a FOON file).

It is data, never code (JSON: no pickle, no marshal), and it is never
trusted: an entry whose header, digests or shape are off is ignored and rebuilt, and a
hit whose units turn out not to be the ones its search part numbers is parsed again.
Entries are written to a temporary file and renamed, so two processes writing the same
entry leave one whole entry. A cache that cannot be read or written is simply not used.
"""

from __future__ import annotations

import json
import operator
import os
from collections.abc import Callable, Iterable, Sequence
from itertools import chain, starmap
from pathlib import Path
from typing import TYPE_CHECKING

from . import __version__, model
from .errors import FoonError, paused_gc
from .limits import read_input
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

try:  # BLAKE2 without hashlib's OpenSSL bindings, which a hit never needs
    from _blake2 import blake2b
except ImportError:  # pragma: no cover - another Python
    from hashlib import blake2b


if TYPE_CHECKING:  # imported where used: a search on a hit needs none of them
    from .diagnostics import Diagnostic
    from .index import UniversalIndex
    from .parse import ParseResult
    from .search.prepared import PreparedFoon

FORMAT = "foon-tui-parse-cache/5"
SUFFIX = ".foon-cache.json"
_DAMAGE = (ValueError, TypeError, KeyError, IndexError, AttributeError)  # of a bad entry
# Parts smaller than this are read by the standard library's JSON reader: loading orjson
# (and the dataclasses and inspect it imports) costs more than it saves on them.
_SMALL = 8 << 20


def _loads(data: bytes | memoryview):
    """A part of an entry as JSON (orjson writes it; either reader gives the same values)."""
    if len(data) >= _SMALL:
        import orjson

        return orjson.loads(data)
    return json.loads(str(data, "utf-8"), parse_constant=_no_constant)


def _no_constant(name: str):
    raise ValueError(f"{name} is not JSON that orjson writes")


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
    h = blake2b(digest_size=20)
    h.update(f"{FORMAT}\0{__version__}\0".encode())
    for f, data in zip(files, blobs):
        name = str(f).encode("utf-8", "surrogateescape")
        h.update(len(name).to_bytes(8, "little") + name)
        h.update(len(data).to_bytes(8, "little") + blake2b(data).digest())
    return h.hexdigest()


class FileSummary:
    """What a search needs of one input file: name, dialect, unit count, diagnostics."""

    __slots__ = ("diagnostics", "dialect", "path", "units")

    def __init__(self, path: str, dialect: str, units: int,
                 diagnostics: list[Diagnostic]) -> None:
        self.path, self.dialect, self.units = path, dialect, units
        self.diagnostics = diagnostics

    @classmethod
    def of(cls, r: ParseResult) -> FileSummary:
        return cls(r.path, r.subgraph.dialect, len(r.subgraph.units), r.diagnostics)


def load_cached(paths: Iterable[str | Path], *, use_cache: bool = True,
                ) -> tuple[UniversalIndex, list[ParseResult], list[str]]:
    """Like :func:`foon_tui.files.load`, answered from the cache when the files are unchanged.

    A hit also keeps the search's prepared form for ``PreparedFoon(index)``.
    """
    from .files import load

    paths = list(paths)
    if not use_cache:
        return load(paths)
    found = _lookup(paths)
    if found is None:
        return load(paths)
    path, key, files, blobs, missing = found
    hit = _read_entry(path, key, files, blobs)
    if hit is not None:
        index, results = hit
        return index, results, missing
    index, results, _ = _build(path, key, files, blobs)
    return index, results, missing


def load_search(paths: Iterable[str | Path], *, use_cache: bool = True,
                ) -> tuple[PreparedFoon, list[FileSummary], list[str]]:
    """The search's prepared form of the FOON files under ``paths``, the files' summaries
    and the paths that do not exist. On a hit the units are read only when something
    asks for them (:class:`~foon_tui.search.prepared.LazyUnits`)."""
    from .search.prepared import PreparedFoon

    paths = list(paths)
    found = _lookup(paths) if use_cache else None
    if found is None:
        from .files import load

        index, results, missing = load(paths)
        files = [FileSummary.of(r) for r in results]
        del results  # each file's text and layout go before the prepared form is built
        return PreparedFoon(index), files, missing
    path, key, files, blobs, missing = found
    hit = _open_entry(path, key, files, with_parse=False)
    if hit is not None:
        try:
            return (*_search_part(hit[0], path, key, files, blobs), missing)
        except _DAMAGE:
            pass
    index, results, prepared = _build(path, key, files, blobs)
    return prepared, [FileSummary.of(r) for r in results], missing


def _lookup(paths: list) -> tuple[Path, str, list[Path], list[bytes], list[str]] | None:
    """(entry path, key, files, their bytes, missing paths), or None: no cache this time."""
    from .files import expand_paths

    files, missing = expand_paths(paths)
    files = sorted(set(files), key=str)
    try:  # as the parser reads them: a FIFO or an oversized file is refused, never read
        blobs = [read_input(f) for f in files]
    except (OSError, FoonError):  # the parser reports it the usual way
        return None
    key = entry_key(files, blobs)
    try:
        path = cache_dir() / f"{key}{SUFFIX}"
    except RuntimeError:  # no home folder to keep a cache in
        return None
    return path, key, files, blobs, missing


def _build(path: Path, key: str, files: list[Path], blobs: list[bytes],
           ) -> tuple[UniversalIndex, list[ParseResult], PreparedFoon]:
    """A miss: parse the very bytes that were hashed (a file changed since is never kept
    under this key), index, prepare, and write the entry."""
    from .files import indexed
    from .parse import parse_data
    from .search.prepared import PreparedFoon

    with paused_gc():
        results = [parse_data(b, str(f)) for f, b in zip(files, blobs)]
        index = indexed(results)
    prepared = PreparedFoon(index)  # what the search builds next, built here to be kept
    prepared.keep_for(index)
    _write_entry(path, key, results, blobs, index, prepared)
    return index, results, prepared


# --- reading --------------------------------------------------------------------------
def _open_entry(path: Path, key: str, files: list[Path], *, with_parse: bool = True,
                ) -> tuple[dict, memoryview | None] | None:
    """(the search part, the parse part still as JSON) of an entry that is whole, ours and
    for these files; None otherwise. ``with_parse=False``: the parse part is neither
    checked nor kept (a search reads it again when it needs the units, and checks it then)."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    try:
        first = data.index(b"\n")
        second = data.index(b"\n", first + 1)
        view = memoryview(data)  # the parts without copies: at 1M units, 100s of MB
        search, rest = view[first + 1:second], view[second + 1:]
        header = _loads(data[:first])
        digests = header.get("digest") if type(header) is dict else None
        if (type(header) is not dict or header.get("format") != FORMAT
                or header.get("version") != __version__ or header.get("key") != key
                or type(digests) is not list or len(digests) != 2
                or digests[0] != blake2b(search).hexdigest()
                or with_parse and (data.find(b"\n", second + 1) >= 0
                                   or digests[1] != blake2b(rest).hexdigest())):
            return None
        doc = _loads(search)
        if type(doc) is not dict or [f[0] for f in doc["files"]] != [str(f) for f in files]:
            return None
    except _DAMAGE:
        return None
    return doc, rest if with_parse else None


def _parse_part(path: Path, key: str, files: list[Path]) -> memoryview | None:
    """An entry's parse part read again (a search reads it only when it needs the units)."""
    hit = _open_entry(path, key, files)
    return None if hit is None else hit[1]


def _read_entry(path: Path, key: str, files: list[Path], blobs: list[bytes],
                ) -> tuple[UniversalIndex, list[ParseResult]] | None:
    """The whole parse from an entry, its prepared form kept for the index; None: a miss."""
    from .search.prepared import PreparedFoon

    hit = _open_entry(path, key, files)
    if hit is None:
        return None
    doc, parse_part = hit
    try:
        names = _names(doc)
        summaries = _summaries(doc)
        index, results = _decode_parse(parse_part, blobs, names, summaries)
        PreparedFoon.from_data(doc.pop("prepared"), list(index)).keep_for(index)
    except _DAMAGE:
        return None  # corrupt, truncated or not ours: rebuilt from the files
    return index, results


def _search_part(doc: dict, path: Path, key: str, files: list[Path], blobs: list[bytes],
                 ) -> tuple[PreparedFoon, list[FileSummary]]:
    from .search.prepared import LazyUnits, PreparedFoon

    names = _names(doc)
    summaries = _summaries(doc)
    n_units = len(doc["prepared"]["unit_in"])
    sources = _sources(doc.pop("sources"), names, n_units)

    def read_units() -> UniversalIndex:
        part = _parse_part(path, key, files)  # not kept meanwhile: at 1M units, 100s of MB
        try:
            index = None if part is None else _decode_parse(part, blobs, names, summaries)[0]
            if index is not None and _numbers(index, prepared):
                return index
        except _DAMAGE:
            pass
        # Well formed, digests right, yet not the parse it numbers: parse after all.
        from .files import indexed
        from .parse import parse_data

        _remove(path)
        with paused_gc():
            index = indexed([parse_data(b, str(f)) for f, b in zip(files, blobs)])
        if not _numbers(index, prepared):
            raise FoonError("parse cache entry does not match its files (now removed): "
                            "run the command again", str(path))
        return index

    prepared = PreparedFoon.from_data(doc.pop("prepared"), LazyUnits(n_units, read_units),
                                      sources)
    return prepared, summaries


def _numbers(index: UniversalIndex, prepared: PreparedFoon) -> bool:
    """Whether the index's units are (by count and motion) the ones ``prepared`` numbers."""
    return len(index) == len(prepared) and all(map(
        str.__eq__, (u.motion.label if u.motion is not None else "" for u in index),
        prepared.motion))


def _remove(path: Path) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def _names(doc: dict) -> list[str | None]:
    return [*all_of(doc.pop("names"), str), None]  # file names and sources; [-1] is None


def _summaries(doc: dict) -> list[FileSummary]:
    out = []
    for path, dialect, units, diags in doc.pop("files"):
        if dialect not in ("indexed", "unindexed"):
            raise ValueError("unknown dialect")
        out.append(FileSummary(text(path), dialect, all_below([units], 1 << 62)[0],
                               _diagnostics(path, diags)))
    return out


def _diagnostics(path: str, rows: list) -> list[Diagnostic]:
    if not rows:
        return []
    from .diagnostics import CODES, Diagnostic

    out = [Diagnostic(path=path, line=opt_int(a), col=opt_int(b), code=text(c),
                      message=text(d)) for a, b, c, d in rows]
    if not all(d.code in CODES for d in out):
        raise ValueError("unknown diagnostic code")
    return out


def _sources(flat: list, names: list[str | None], n_units: int):
    """Where each unit was written, as :meth:`PreparedFoon.sources` gives it, from three
    numbers a unit: file, line and source (names by number, -1: none; file -2: nowhere)."""
    files, lines, videos = flat[0::3], all_of(flat[1::3], int, type(None)), flat[2::3]
    files = all_below(files, len(names) + 1, offset=2)  # names ends in the None of -1
    videos = all_below(videos, len(names), offset=1)
    if not len(files) == len(lines) == len(videos) == n_units:
        raise ValueError("not where these units were written")
    made: dict[int, model.Provenance | None] = {}

    def source(u: int) -> model.Provenance | None:
        if u not in made:
            a = files[u]
            made[u] = None if a == -2 else model.Provenance(names[a], lines[u], names[videos[u]])
        return made[u]

    return source


def _decode_parse(part: bytes | memoryview, blobs: list[bytes], names: list[str | None],
                  summaries: list[FileSummary]) -> tuple[UniversalIndex, list[ParseResult]]:
    """The parse part of an entry: every file's parse, and the index as it was written."""
    doc = _loads(part)
    with paused_gc():
        results = _decode(doc, blobs, names, summaries)
        index = _decode_index(doc.pop("index"), results, names)
    return index, results


def _decode_index(rows: list, results: list[ParseResult], names: list[str | None],
                  ) -> UniversalIndex:
    """The index as it was written: its units (each a file's unit) and their copies."""
    from .index import UniversalIndex

    units, copies = [], []
    for row in rows:
        unit = results[row[0]].subgraph.units[row[1]]
        units.append(unit)
        copies.append(unit.provenance if len(row) == 2 else tuple(
            _provenance(names, a, b, c) for a, b, c in row[2]))
    return UniversalIndex.of_distinct(units, copies)


def _provenance(names: list[str | None], a, b, c) -> model.Provenance:
    """A provenance row: file and source by their number in the names (-1: none)."""
    limit = len(names) - 1  # names ends in the None that -1 stands for
    if type(a) is not int or type(c) is not int or not (-1 <= a < limit and -1 <= c < limit):
        raise ValueError("name number out of range")
    return model.Provenance(names[a], opt_int(b), names[c])


def _decode(doc: dict, blobs: list[bytes], names: list[str | None],
            summaries: list[FileSummary]) -> list[ParseResult]:
    # The digest already rules out damage; the constructors still check every label, and
    # anything of the wrong shape raises, which makes the entry a miss.
    objects, motions = _decode_nodes(doc)
    motions_or_none = [*motions, None]  # [-1] is None
    return [_decode_file(f, s, blob, names, objects, motions_or_none)
            for f, s, blob in zip(doc["files"], summaries, blobs, strict=True)]


def _decode_nodes(doc: dict) -> tuple[list[model.ObjectNode], list[model.Motion]]:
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
    states = [model.State(label, ident, rel if rel is None else tuple(rel),
                    ing if ing is None else tuple(ing), raw)
              for label, ident, rel, ing, raw in zip(labels, idents, related, ingredients, raws)]
    rows = doc.pop("objects")
    labels, idents, flags, categories, marks, state_rows, raws = (
        all_of(column, *kinds) for column, kinds in zip(
            zip(*rows) if rows else ((),) * 7,
            ((str,), (int, none), (bool, none), (str, none), (bool,), (list,), (str, none))))
    state_rows = rows_below(state_rows, len(states))
    objects = [model.ObjectNode(label, ident, flag, category, marked,
                          tuple([states[i] for i in st]), raw)
               for label, ident, flag, category, marked, st, raw
               in zip(labels, idents, flags, categories, marks, state_rows, raws)]
    motions = [model.Motion(label, opt_int(ident), boolean(composite), tuple(map(_span, spans)),
                      _form(form), opt_text(raw))
               for label, ident, composite, form, raw, spans in doc["motions"]]
    return objects, motions


def _decode_file(f: dict, summary: FileSummary, blob: bytes, names: list[str | None],
                 objects: list[model.ObjectNode],
                 motions_or_none: list[model.Motion | None]) -> ParseResult:
    from .parse import ParseResult, decoded

    fpath = summary.path
    provs: dict[tuple, model.Provenance] = {}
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
    units = [model.FunctionalUnit(tuple([objects[i] for i in ins]), motions_or_none[m],
                            tuple([objects[i] for i in outs]),
                            tuple([provs[(a, b, c)] for a, b, c in prov]))
             for ins, m, outs, prov in zip(ins_rows, ms, outs_rows, prov_rows)]
    layout = f["layout"]
    sub = model.Subgraph(
        dialect=summary.dialect,
        headers=tuple(model.Header(text(t), opt_text(k), opt_text(v)) for t, k, v in f["headers"]),
        units=tuple(units),
        layout=None if layout is None else all_of(layout, str),
        newline="\r\n" if f["newline"] == "\r\n" else "\n",
        final_newline=boolean(f["final_newline"]),
        provenance_comments=boolean(f["provenance_comments"]),
    )
    spans = rows_below(f.pop("spans"), 1 << 62)
    lines = f["text_lines"]
    if type(lines) is bool:  # the file's own lines (most files), or none
        lines = decoded(blob) if lines else []  # split on first use
    else:
        lines = list(all_of(lines, str))
    if (len(spans) != len(units) or len(units) != summary.units
            or not set(map(len, spans)) <= {2}):
        raise ValueError("not a parse of this file")
    return ParseResult(fpath, sub, list(summary.diagnostics), spans, lines)


def _span(s) -> model.TimeSpan:
    stext, ssec, sassumed, etext, esec, eassumed, sep = s
    return model.TimeSpan(model.TimePoint(text(stext), opt_float(ssec), boolean(sassumed)),
                    model.TimePoint(text(etext), opt_float(esec), boolean(eassumed)),
                    "-" if sep == "-" else ",")


def _form(v) -> str:
    if v not in ("none", "columns", "angle", "assumed"):
        raise ValueError("unknown time form")
    return v


# --- writing --------------------------------------------------------------------------
# Units are encoded this many at a time, each batch written out as JSON before the next
# is made: at 1M units the rows as Python lists would take GBs at once.
_BATCH = 20_000


class _Table:
    """One node table of an entry: each node (by identity) numbered once, its row made
    by ``row``; rows are taken out as JSON pieces (:meth:`flush`) as they come."""

    def __init__(self, row: Callable, dumps: Callable[[object], bytes]) -> None:
        self._row, self._dumps = row, dumps
        self.numbers: dict[int, int] = {}  # id(node) -> its number
        self._keep: list = []  # the nodes numbered by id(): kept alive so ids stay unique
        self._rows: list = []  # rows not yet taken out
        self.pieces: list[bytes] = []  # the rows so far, as JSON without the brackets

    def __call__(self, node) -> int:
        n = self.numbers.get(id(node))
        if n is None:
            n = self.numbers[id(node)] = len(self._keep)
            self._keep.append(node)
            self._rows.append(self._row(node))
        return n

    def flush(self) -> None:
        if self._rows:
            self.pieces.append(self._dumps(self._rows)[1:-1])
            self._rows = []


class _Tables:
    """The entry's node and name tables: each node (by identity) and name numbered once."""

    def __init__(self, dumps: Callable[[object], bytes]) -> None:
        self.names: dict[str, int] = {}  # file names and sources of provenance
        self.state = _Table(lambda s: [s.label, s.id, s.related, s.ingredients, s.raw], dumps)
        self.obj = _Table(lambda o: [o.label, o.id, o.motion_flag, o.category, o.marked,
                                     [self.state(s) for s in o.states], o.raw], dumps)
        self.motion = _Table(lambda m: [
            m.label, m.id, m.composite, m.time_form, m.raw,
            [[s.start.text, s.start.seconds, s.start.assumed, s.end.text,
              s.end.seconds, s.end.assumed, s.separator] for s in m.spans]], dumps)

    def name(self, text: str | None) -> int:
        if text is None:
            return -1
        n = self.names.get(text)
        if n is None:
            n = self.names[text] = len(self.names)
        return n

    def flush(self) -> None:
        """Take out the rows numbered so far (after each batch of units)."""
        for table in (self.state, self.obj, self.motion):
            table.flush()


def _json_list(pieces: list[bytes]) -> list[bytes]:
    """A JSON list of the items in ``pieces`` (each some items, without brackets)."""
    out = [b"["]
    for i, piece in enumerate(pieces):
        out += (b",", piece) if i else (piece,)
    out.append(b"]")
    return out


def _batches(items: Sequence, row: Callable, dumps: Callable[[object], bytes],
             after: Callable[[], None] = lambda: None) -> list[bytes]:
    """The rows of ``items`` as JSON pieces, :data:`_BATCH` rows at a time (``after``
    runs after each batch)."""
    pieces = []
    for start in range(0, len(items), _BATCH):
        pieces.append(dumps([row(x) for x in items[start:start + _BATCH]])[1:-1])
        after()
    return pieces


def _encode(results: list[ParseResult], blobs: list[bytes], index: UniversalIndex,
            prepared: PreparedFoon, dumps: Callable[[object], bytes],
            ) -> tuple[list[bytes], Callable[[], dict]]:
    """(the parse part of an entry as JSON pieces, what makes its search part): the parse
    part is made a batch at a time, and the search part only once it is done."""
    from .search.prepared import first_of

    t = _Tables(dumps)
    name, obj, motion = t.name, t.obj, t.motion

    numbered = obj.numbers.get  # most nodes recur: their number without a call

    def unit_row(u: model.FunctionalUnit) -> list:
        m = u.motion
        return [[n if (n := numbered(id(o))) is not None else obj(o) for o in u.inputs],
                -1 if m is None else motion(m),
                [n if (n := numbered(id(o))) is not None else obj(o) for o in u.outputs],
                [[name(p.file), p.line, name(p.source)] for p in u.provenance]]

    files = []  # each file's object, its units first: {"units":[...],"headers":...}
    for f, (r, blob) in enumerate(zip(results, blobs, strict=True)):
        files += (b"," if f else b"", b'{"units":',
                  *_json_list(_batches(r.subgraph.units, unit_row, dumps, t.flush)),
                  b",", dumps(_file_fields(r, blob))[1:])
    where = {id(u): (f, k) for f, r in enumerate(results) for k, u in enumerate(r.subgraph.units)}
    stored = list(index.with_copies())

    def index_row(stored_unit: tuple) -> list:
        # Each stored unit is one of the files' units; its copies, when several.
        u, copies = stored_unit
        return ([*where[id(u)]] if copies == u.provenance else
                [*where[id(u)], [[name(p.file), p.line, name(p.source)] for p in copies]])

    rows = _json_list(_batches(stored, index_row, dumps))
    part = [b'{"states":', *_json_list(t.state.pieces), b',"objects":',
            *_json_list(t.obj.pieces), b',"motions":', *_json_list(t.motion.pieces),
            b',"files":[', *files, b'],"index":', *rows, b"}"]

    def search() -> dict:
        # The entry's prepared form is built from the index, so it numbers the index's
        # units in order: their first copies come from the index without a key.
        if len(prepared) != len(stored) or not all(map(operator.is_, prepared.units,
                                                       map(operator.itemgetter(0), stored))):
            raise ValueError("the prepared form does not number the index's units")
        sources: list = []
        for p in starmap(first_of, stored):
            sources += (-2, None, -1) if p is None else (name(p.file), p.line, name(p.source))
        return {"files": [[r.path, r.subgraph.dialect, len(r.subgraph.units),
                           [[d.line, d.col, d.code, d.message] for d in r.diagnostics]]
                          for r in results],
                "names": list(t.names), "sources": sources, "prepared": prepared.to_data()}

    return part, search


def _file_fields(r: ParseResult, blob: bytes) -> dict:
    """One file's entry but its units (written a batch at a time, before these)."""
    from .parse import decoded

    sub, text = r.subgraph, decoded(blob)
    return {
        "headers": [[h.text, h.key, h.value] for h in sub.headers],
        "layout": sub.layout,
        "newline": sub.newline,
        "final_newline": sub.final_newline,
        "provenance_comments": sub.provenance_comments,
        "spans": r.unit_spans,
        # Most files' lines are read again from their bytes (at hand for the key).
        "text_lines": bool(text) if r.reads_as(text) else r.text_lines or False,
    }


def _write_entry(path: Path, key: str, results: list[ParseResult], blobs: list[bytes],
                 index: UniversalIndex, prepared: PreparedFoon) -> None:
    import tempfile

    import orjson

    try:  # orjson writes no newline outside strings: the parts are one line each
        parse_part, search_doc = _encode(results, blobs, index, prepared, orjson.dumps)
        search = orjson.dumps(search_doc())
    except (TypeError, ValueError):  # e.g. a lone surrogate: such files go uncached
        return
    parse_digest = blake2b()
    for piece in parse_part:
        parse_digest.update(piece)
    digests = [blake2b(search).hexdigest(), parse_digest.hexdigest()]
    header = orjson.dumps({"format": FORMAT, "version": __version__, "key": key,
                           "digest": digests})
    try:
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        fd, tmp = tempfile.mkstemp(prefix=f".{key[:16]}.", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                for part in (header, b"\n", search, b"\n", *parse_part):  # no copy of them joined
                    fh.write(part)
            os.replace(tmp, path)  # atomic: readers see the old entry or the new one
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError:
        pass  # a read-only or full cache folder only costs speed
