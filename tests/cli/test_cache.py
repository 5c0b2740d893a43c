"""The parse cache: same results as parsing, never trusted, shared safely, easy to empty."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys

import pytest

from foon_tui import cache, parse
from foon_tui.cli.dispatch import main
from foon_tui.search import ALGORITHMS, Kitchen, PreparedFoon, search
from foon_tui.tables import load_motion_rates, load_object_list, load_utensils


@pytest.fixture
def xdg(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    return tmp_path / "xdg" / "foon-tui"


def _entries(folder):
    return sorted(folder.glob(f"*{cache.SUFFIX}")) if folder.exists() else []


def _read(entry, files):
    """The entry as the cache reads it for these files (None: not used)."""
    key = json.loads(entry.read_bytes().partition(b"\n")[0])["key"]
    return cache._read_entry(entry, key, files, [f.read_bytes() for f in files])


def _same_results(a, b):
    assert [r.path for r in a] == [r.path for r in b]
    for x, y in zip(a, b):
        assert y.subgraph == x.subgraph
        assert [u.provenance for u in y.subgraph.units] == [u.provenance for u in x.subgraph.units]
        assert y.diagnostics == x.diagnostics
        assert y.unit_spans == x.unit_spans and y.text_lines == x.text_lines


def _figures(r) -> dict:
    data = r.to_json()
    data.pop("seconds")
    data.pop("first_seconds")
    return data


def test_every_algorithm_gives_the_same_tree_from_the_cache(universal_dir, xdg):
    foon = [universal_dir / "FOON.txt"]
    fresh_index, fresh, _ = cache.load_cached(foon, use_cache=False)
    assert _entries(xdg) == []
    cache.load_cached(foon)  # a miss: parses and writes the entry
    assert len(_entries(xdg)) == 1
    index, hit, _ = cache.load_cached(foon)
    (entry,) = _entries(xdg)
    assert _read(entry, foon) is not None  # a hit, prepared form and all
    _same_results(fresh, hit)
    assert [index.provenance(u) for u in index] == [fresh_index.provenance(u) for u in fresh_index]
    kitchen = Kitchen(load_object_list(universal_dir / "kitchen.json"))
    utensils = set(load_utensils(universal_dir / "utensils.txt"))
    rates = load_motion_rates(universal_dir / "motion.txt").rates
    goals = load_object_list(universal_dir / "goal_nodes.json")
    assert len(goals) == 25
    a, b = PreparedFoon(fresh_index), PreparedFoon(index)
    assert len(b) == len(a) and b.units == a.units  # the prepared form, read back
    for field in ("ids", "views", "producers", "by_label", "unit_in", "unit_out", "unit_makes",
                  "motion", "weight", "bundles"):
        assert getattr(b, field) == getattr(a, field), field
    for algorithm in ALGORITHMS:
        for goal in goals:
            ra = search(a, goal, kitchen, utensils, rates, algorithm)
            rb = search(b, goal, kitchen, utensils, rates, algorithm)
            if algorithm == "optimal" and not (ra.optimal and rb.optimal):
                continue  # stopped by its time limit: which tree it had is a matter of time
            assert _figures(rb) == _figures(ra), (algorithm, goal.label)


@pytest.mark.parametrize("batch", [1, 7, 500])
def test_an_entry_written_a_batch_at_a_time_is_the_one_written_at_once(
        foon111, tmp_path, monkeypatch, batch):
    # FOON-111: many files, objects shared between them, units with several copies.
    files = sorted(foon111.glob("*.txt"))[:12]
    folders = []
    for size in (batch, 10**9):
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / str(size) / "xdg"))
        monkeypatch.setattr(cache, "_BATCH", size)
        parse.clear_caches()  # so both share nodes alike (the entry numbers them by id)
        cache.load_cached(files)
        folders.append(tmp_path / str(size) / "xdg" / "foon-tui")
    (a,), (b,) = (_entries(f) for f in folders)
    header_a, search_a, parse_a = a.read_bytes().split(b"\n")
    header_b, search_b, parse_b = b.read_bytes().split(b"\n")
    assert json.loads(parse_a) == json.loads(parse_b) and search_a == search_b
    assert json.loads(header_a) == json.loads(header_b)  # the digests of the same bytes
    assert any(len(row) == 3 for row in json.loads(parse_a)["index"])  # units with copies
    _, fresh, _ = cache.load_cached(files, use_cache=False)
    index, hit, _ = cache.load_cached(files)
    assert _read(a, files) is not None
    _same_results(fresh, hit)


def test_files_with_errors_keep_their_diagnostics(tmp_path, xdg):
    bad = tmp_path / "bad.txt"
    bad.write_text("//\nO\tegg\nS\tin\t[bowl\nM\tcrack\t1:0x\nO\tegg\n//\n# Source:\tv.mp4\n")
    ok = tmp_path / "ok.txt"
    ok.write_text("# Source:\thttp://v\n//\nO1\tegg\t1\nM2\tcrack\t0:01\t0:04\nO1\tegg\t1\n"
                  "S3\tcracked\n//\n")
    _, fresh, _ = cache.load_cached([tmp_path], use_cache=False)
    assert fresh[0].diagnostics
    cache.load_cached([tmp_path])
    _, hit, _ = cache.load_cached([tmp_path])
    _same_results(fresh, hit)


def test_a_changed_file_is_a_new_entry(tmp_path, xdg):
    f = tmp_path / "a.txt"
    f.write_text("//\nO\tegg\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    cache.load_cached([f])
    f.write_text("//\nO\tegg\nM\tboil\nO\tegg\nS\tboiled\n//\n")
    index, _, _ = cache.load_cached([f])
    assert [u.motion.label for u in index] == ["boil"]
    assert len(_entries(xdg)) == 2


def test_a_file_saved_while_loading_is_never_kept_under_its_old_key(tmp_path, xdg, monkeypatch):
    f = tmp_path / "a.txt"
    crack = "//\nO\tegg\nM\tcrack\nO\tegg\nS\tcracked\n//\n"
    f.write_text(crack)
    real = cache.entry_key

    def key_then_save(files, blobs):
        key = real(files, blobs)
        f.write_text("//\nO\tegg\nM\tboil\nO\tegg\nS\tboiled\n//\n")  # an editor saves now
        return key

    monkeypatch.setattr(cache, "entry_key", key_then_save)
    index, _, _ = cache.load_cached([f])
    monkeypatch.setattr(cache, "entry_key", real)
    assert [u.motion.label for u in index] == ["crack"]  # what was hashed is what was parsed
    f.write_text(crack)
    index, _, _ = cache.load_cached([f])  # a hit on that entry
    assert [u.motion.label for u in index] == ["crack"]


def _rewrite(entry, edit) -> None:
    """Edit an entry's search and parse parts in place, with digests that match."""
    head, _, body = entry.read_bytes().partition(b"\n")
    header = json.loads(head)
    search, model = (json.loads(part) for part in body.split(b"\n"))
    edit(search, model)
    parts = [json.dumps(d).encode() for d in (search, model)]
    header["digest"] = [hashlib.blake2b(part).hexdigest() for part in parts]
    entry.write_bytes(json.dumps(header).encode() + b"\n" + b"\n".join(parts))


def _set(doc, path, value) -> None:
    for k in path[:-1]:
        doc = doc[k]
    doc[path[-1]] = value


# Damage to a well-formed entry: (search part, parse part) -> None.
_DAMAGE = {
    "wrong types": lambda s, m: _set(m, ("objects", 0, 0), 5),
    "prepared out of range": lambda s, m: _set(s, ("prepared", "unit_in", 0), [10 ** 6]),
    "index out of range": lambda s, m: _set(m, ("index", 0), [0, 7]),
    # would wrap round to another name
    "name out of range": lambda s, m: _set(m, ("files", 0, "units", 0, 3, 0, 0), -2),
    "prepared too short": lambda s, m: _set(s, ("prepared", "weight"), []),
    "index short": lambda s, m: m["index"].pop(),
    "source out of range": lambda s, m: _set(s, ("sources", 0), 7),
    "unit count": lambda s, m: _set(s, ("files", 0, 2), 2),
    "unknown code": lambda s, m: _set(s, ("files", 0, 3), [[1, 1, "FOON999", "x"]]),
}


@pytest.mark.parametrize("damage", ["truncate", "flip", "garbage", "foreign", "empty",
                                    "half a part", *_DAMAGE])
def test_damaged_or_foreign_entries_are_ignored_and_rebuilt(tmp_path, xdg, damage):
    f = tmp_path / "a.txt"
    f.write_text("//\nO\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    _, fresh, _ = cache.load_cached([f], use_cache=False)
    cache.load_cached([f])
    (entry,) = _entries(xdg)
    data = entry.read_bytes()
    head, _, body = data.partition(b"\n")
    header = json.loads(head)
    if damage == "truncate":
        entry.write_bytes(data[: len(data) // 2])
    elif damage == "flip":
        entry.write_bytes(data.replace(b"cracked", b"crackes"))
    elif damage == "garbage":
        entry.write_bytes(b"\x80\x00 not json at all")
    elif damage == "empty":
        entry.write_bytes(b"")
    elif damage == "half a part":
        entry.write_bytes(data[: data.rindex(b"\n")])
    elif damage == "foreign":
        header["version"] = "0.0.0-other"
        entry.write_bytes(json.dumps(header).encode() + b"\n" + body)
    else:  # a well-formed entry whose values are wrong, with matching digests
        _rewrite(entry, _DAMAGE[damage])
    _, again, _ = cache.load_cached([f])
    _same_results(fresh, again)
    _, hit, _ = cache.load_cached([f])  # and the rebuilt entry is whole
    _same_results(fresh, hit)
    assert _read(entry, [f]) is not None


@pytest.mark.parametrize("damage", ["wrong types", "index short", "name out of range"])
def test_a_search_reads_units_only_to_write_them_and_parses_a_bad_parse_part_again(
        universal_dir, xdg, capsys, damage):
    argv = ["search", "--foon", str(universal_dir / "FOON.txt"),
            "--goal-json", f"{universal_dir / 'goal_nodes.json'}#2"]
    outputs = {}
    for form in ("json", "foon"):
        assert main([*argv, "--format", form, "--no-cache"]) == 0
        outputs[form] = capsys.readouterr().out
    assert main([*argv, "--format", "json"]) == 0  # writes the entry
    capsys.readouterr()
    (entry,) = _entries(xdg)
    _rewrite(entry, _DAMAGE[damage])  # its search part whole, its units not
    for form in ("json", "foon"):
        assert main([*argv, "--format", form]) == 0
        out = capsys.readouterr().out
        if form == "json":
            out, want = (json.loads(x) for x in (out, outputs[form]))
            out.pop("seconds"), want.pop("seconds")
            assert out == want
            assert _entries(xdg) == [entry]  # the tree's figures need no unit
        else:
            strip = [ln for ln in out.splitlines() if not ln.startswith("# Time")]
            assert strip == [ln for ln in outputs[form].splitlines()
                             if not ln.startswith("# Time")]
            assert _entries(xdg) == []  # the damaged entry is gone, to be written again


def test_two_processes_writing_one_entry_leave_it_whole(universal_dir, xdg):
    code = ("import sys; from foon_tui.cache import load_cached; "
            "load_cached([sys.argv[1]]); print('done')")
    env = {**os.environ, "XDG_CACHE_HOME": str(xdg.parent)}
    procs = [subprocess.Popen([sys.executable, "-c", code, str(universal_dir / "FOON.txt")],
                              env=env, stdout=subprocess.PIPE) for _ in range(3)]
    assert [p.communicate(timeout=120)[0].strip() for p in procs] == [b"done"] * 3
    (entry,) = _entries(xdg)
    assert not list(xdg.glob("*.tmp"))
    _, fresh, _ = cache.load_cached([universal_dir / "FOON.txt"], use_cache=False)
    _, hit = _read(entry, [universal_dir / "FOON.txt"])
    _same_results(fresh, hit)


def test_search_cli_uses_the_cache_unless_told_not_to_and_clear_empties_it(
        universal_dir, xdg, capsys):
    argv = ["search", "--foon", str(universal_dir / "FOON.txt"),
            "--goal-json", f"{universal_dir / 'goal_nodes.json'}#0", "--format", "json"]
    assert main([*argv, "--no-cache"]) == 0
    fresh = json.loads(capsys.readouterr().out)
    assert _entries(xdg) == []
    assert main(argv) == 0 and main(argv) == 0
    out = capsys.readouterr().out
    assert len(_entries(xdg)) == 1
    cached, end = json.JSONDecoder().raw_decode(out)
    assert json.loads(out[end:]) | {"seconds": 0} == cached | {"seconds": 0}
    for d in (fresh, cached):
        d.pop("seconds")
    assert cached == fresh
    assert main(["cache", "path"]) == 0
    assert capsys.readouterr().out.strip() == str(xdg)
    assert main(["cache", "clear"]) == 0
    assert "removed 1 cache file" in capsys.readouterr().out
    assert _entries(xdg) == []


def test_an_unwritable_cache_folder_only_costs_speed(tmp_path, monkeypatch):
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("x")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    f = tmp_path / "a.txt"
    f.write_text("//\nO\tegg\nM\tcrack\nO\tegg\nS\tcracked\n//\n")
    index, results, _ = cache.load_cached([f])
    assert len(index) == 1 and results[0].ok
