"""Universal merge: dedup, determinism, idempotence, provenance, dialects, CLI."""

from __future__ import annotations

import shutil

import pytest

from foon_tui.cli.dispatch import main
from foon_tui.merge import merge_paths, merged_subgraph
from foon_tui.parse import read_file
from foon_tui.write import write_text

A = "//\nO1\tonion\t1\nS2\twhole\nO3\tknife\t0\nM4\tchop\t0:01\t0:05\nO1\tonion\t1\nS5\tchopped\n//\n"
B = ("//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\n//\n"
     "O\tegg\nS\twhole\nM\tcrack\nO\tegg\nS\tcracked\n//\n")


@pytest.fixture
def two_files(tmp_path):
    (tmp_path / "a.txt").write_text(A)
    (tmp_path / "b.txt").write_text(B)
    return tmp_path


def test_units_are_deduplicated_across_dialects(two_files):
    r = merge_paths([two_files])
    assert (r.stats.files, r.stats.units_read, r.stats.duplicates, r.stats.units) == (2, 3, 1, 2)
    chop = next(u for u in r.index if u.motion.label == "chop")
    assert [str(p) for p in r.index.provenance(chop)] == [
        f"{two_files}/a.txt:2", f"{two_files}/b.txt:2"]


def test_output_is_independent_of_input_order(two_files):
    a, b = str(two_files / "a.txt"), str(two_files / "b.txt")
    one = write_text(merged_subgraph(merge_paths([a, b]).index))
    two = write_text(merged_subgraph(merge_paths([b, a]).index))
    assert one == two


@pytest.mark.parametrize("fmt", ["unindexed", "indexed"])
def test_merge_is_idempotent_and_provenance_survives(two_files, tmp_path, fmt):
    out1, out2 = tmp_path / "u1.txt", tmp_path / "u2.txt"
    assert main(["merge", str(two_files / "a.txt"), str(two_files / "b.txt"), "-o", str(out1),
                 "--format", fmt, "-q"]) == 0
    assert main(["merge", str(out1), "-o", str(out2), "--format", fmt, "-q"]) == 0
    assert out1.read_bytes() == out2.read_bytes()
    back = read_file(out1).subgraph
    chop = next(u for u in back.units if u.motion.label == "chop")
    assert {p.file.rsplit("/", 1)[-1] for p in chop.provenance} == {"a.txt", "b.txt"}
    # re-merging with the original inputs adds nothing
    assert main(["merge", str(out1), str(two_files / "a.txt"), str(two_files / "b.txt"),
                 "-o", str(out2), "--format", fmt, "-q"]) == 0
    assert out1.read_bytes() == out2.read_bytes()


def test_indexed_output_has_one_id_per_label(two_files):
    sub = merged_subgraph(merge_paths([two_files]).index, "indexed")
    ids = {}
    for u in sub.units:
        for o in u.inputs + u.outputs:
            ids.setdefault(o.label, set()).add(o.id)
    assert all(len(v) == 1 for v in ids.values())


def test_cli_prints_stats_and_rejects_missing_paths(two_files, capsys):
    assert main(["merge", str(two_files)]) == 0
    captured = capsys.readouterr()
    assert "units read:      3" in captured.err and "duplicates:      1" in captured.err
    assert captured.out.startswith("# Universal FOON merged by foon-tui")
    assert main(["merge", str(two_files / "nope.txt")]) == 2
    assert "nope.txt: no such file or folder" in capsys.readouterr().err


def test_foon111_merge_is_deterministic_and_idempotent(foon111, tmp_path):
    shutil.copytree(foon111, tmp_path / "in")
    out1, out2 = tmp_path / "m1.txt", tmp_path / "m2.txt"
    # FOON-111 has real errors: refused, or merged without the units that hold them.
    assert main(["merge", str(tmp_path / "in"), "-o", str(out1), "-q"]) == 1
    assert not out1.exists()
    assert main(["merge", str(tmp_path / "in"), "-o", str(out1), "-q", "--skip-invalid"]) == 0
    assert main(["merge", str(out1), "-o", str(out2), "-q"]) == 0
    assert out1.read_bytes() == out2.read_bytes()
    r = merge_paths([out1])
    assert not r.errors
    assert r.stats.units == merge_paths([tmp_path / "in"], skip_invalid=True).stats.units
