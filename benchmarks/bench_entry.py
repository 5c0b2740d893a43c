"""Keys an annotator needs to enter units in the TUI, and how fast suggestions follow.

Drives the app through Pilot key by key, as an expert annotator would (the strategy is in
tests/helpers/entry.py: blank or chained unit, cheapest moves, type until the highlighted
suggestion is the word, Enter): no paste, and the reference file is never opened. Each
reference subgraph is typed into a new file of a workspace whose universal FOON is
FOON.txt plus the rest of FOON-111 (everything but the file being typed), and the saved
file must have the same units (labels, flags, states, relations, motions; ids and times
aside). The same keys are then replayed as one burst into a fresh app: the file must come
out the same (a differing unit means a key landed elsewhere).

Prints per file: units, keys per unit, keys as a share of the units' bytes on disk, split
into units whose objects and motion are all in the universal FOON (target <= 30%) and
units with new vocabulary (target <= 60%), misplaced keys (target 0), and keystroke ->
suggestions painted (target median <= 30 ms, p95 <= 50 ms). Times are not typed: with a
video they are two marks a unit (alt+w, alt+e), given in the "with marks" column.

    python benchmarks/bench_entry.py [FILE ...]   (default: the demo's subgraphs and
                                                   three FOON-111 files of different kinds)
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
DATA = Path(os.environ.get("FOON_DATA", REPO.parent / "shared" / "foon-data"))
UNIVERSAL = DATA / "universal"
FOON111 = DATA / "subgraphs" / "FOON-111"
# A sandwich (no cooking), a drink, a cooked dish.
KINDS = ["0024-peanut_butter_and_jelly.txt", "0073-orange_juice.txt",
         "0025-boiling_noodles.txt"]


def workspace(tmp: Path, target: Path) -> Path:
    """A workspace with an empty subgraphs folder and FOON.txt + FOON-111 but ``target``."""
    root = Path(tempfile.mkdtemp(dir=tmp, prefix="ws-"))
    (root / "subgraphs").mkdir()
    rest = sorted(str(p) for p in FOON111.glob("*.txt") if p.resolve() != target.resolve())
    (root / "foon.toml").write_text(
        "[workspace]\n"
        'subgraphs = ["subgraphs"]\n'
        f"universal = {json.dumps([str(UNIVERSAL / 'FOON.txt'), *rest])}\n"
        f"motions = {json.dumps(str(UNIVERSAL / 'motion.txt'))}\n"
        f"utensils = {json.dumps(str(UNIVERSAL / 'utensils.txt'))}\n"
        "[editor]\n"
        'dialect = "indexed"\nnew_files = "subgraphs"\n')
    return root


async def type_file(root: Path, target: Path, *, measure: bool):
    from foon_tui.parse import read_file
    from tests.helpers.app import build, settle
    from tests.helpers.entry import Annotator, ready

    units = read_file(target).subgraph.units
    app = build(root, video=False, journal=False)
    async with app.run_test(size=(160, 48)) as pilot:
        await ready(pilot)
        source = app.main_screen.completions
        labels, motions = source.candidates("labels")[0], source.candidates("motions")[0]
        known = [all(o.label in labels for o in (*u.inputs, *u.outputs))
                 and u.motion is not None and u.motion.label in motions for u in units]
        size = len(app.session.index)
        who = Annotator(pilot, measure=measure)
        try:
            await who.new_file(target.name)
            await who.enter_units(units)
            await settle(pilot)
        finally:
            who.close()
    return who.entry, known, size


async def replay(root: Path, keys: list[str], saved: Path) -> None:
    import time

    from tests.helpers.app import build, send_burst, settle
    from tests.helpers.entry import ready

    app = build(root, video=False, journal=False)
    async with app.run_test(size=(160, 48)) as pilot:
        await ready(pilot)
        send_burst(app, keys)
        main = app.main_screen
        deadline = time.monotonic() + 300
        # a plain sleep, not pilot.pause: with hundreds of keys queued, waiting for the
        # screen to be idle times out on a loaded machine
        while not (saved.exists() and saved.read_text().count("//") > 0
                   and main.doc is not None and not main.doc.dirty and not main.saving):
            if time.monotonic() > deadline:
                raise AssertionError(f"the burst's save of {saved.name} never came")
            await asyncio.sleep(0.05)
        await settle(pilot)


def share(keys: list[int], sizes: list[int], pick: list[bool], extra: int = 0) -> str:
    k = sum(n + extra for n, p in zip(keys, pick) if p)
    b = sum(s for s, p in zip(sizes, pick) if p)
    return f"{100 * k / b:5.1f}%" if b else "    -"


def fig(xs: list[float]) -> str:
    if not xs:
        return "-"
    xs = sorted(xs)
    return f"{statistics.median(xs):.1f}/{xs[max(0, int(len(xs) * 0.95) - 1)]:.1f}"


async def bench(targets: list[Path]) -> int:
    from tests.helpers.entry import file_shapes, unit_bytes

    failed = 0
    print(f"{'file':38} {'units':>5} {'known':>5} {'keys/unit':>9} {'known %':>8} "
          f"{'new %':>7} {'with marks':>13} {'misplaced':>9} {'suggest ms':>11}")
    all_lat: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        for target in targets:
            want = file_shapes(target)
            sizes = unit_bytes(target)
            assert len(sizes) == len(want), (target, len(sizes), len(want))
            root = workspace(Path(tmp), target)
            entry, known, universal = await type_file(root, target, measure=True)
            saved = root / "subgraphs" / target.name
            got = file_shapes(saved)
            wrong = sum(a != b for a, b in zip(got, want)) + abs(len(got) - len(want))
            again = workspace(Path(tmp), target)
            await replay(again, entry.keys, again / "subgraphs" / target.name)
            burst = file_shapes(again / "subgraphs" / target.name)
            misplaced = sum(a != b for a, b in zip(burst, want)) + abs(len(burst) - len(want))
            all_lat += entry.latencies
            new = [not k for k in known]
            marks = f"{share(entry.per_unit, sizes, known, 2)}/{share(entry.per_unit, sizes, new, 2)}"
            print(f"{target.name[:38]:38} {len(want):5} {sum(known):5} "
                  f"{statistics.mean(entry.per_unit):9.1f} {share(entry.per_unit, sizes, known):>8} "
                  f"{share(entry.per_unit, sizes, new):>7} {marks:>13} {misplaced:9} "
                  f"{fig(entry.latencies):>11}")
            if wrong:
                failed += 1
                print(f"  ! the typed file differs from the reference in {wrong} units")
                for i, (a, b) in enumerate(zip(got, want)):
                    if a != b:
                        print(f"    unit {i + 1}: typed {a}\n    {'':{len(str(i + 1)) + 6}}"
                              f"wanted {b}")
                        break
            if misplaced:
                failed += 1
    print(f"(setup per file, not counted: ctrl+t, the name, Enter twice; universal FOON: "
          f"{universal:,} units; known/new %: keys / bytes of those units; with marks: "
          f"+2 keys a unit for alt+w/alt+e; suggest ms: keystroke -> suggestions painted, "
          f"median/p95)")
    print(f"all files: keystroke -> suggestions painted {fig(all_lat)} ms median/p95 over "
          f"{len(all_lat)} keys  [targets: 30/50 ms]")
    return 1 if failed else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*", type=Path)
    args = ap.parse_args()
    if not (UNIVERSAL / "FOON.txt").is_file() or not FOON111.is_dir():
        print(f"bench_entry: the shared data is missing under {DATA} (set FOON_DATA)",
              file=sys.stderr)
        return 2
    targets = args.files or [*sorted((REPO / "data" / "demo" / "subgraphs").glob("*.txt")),
                             *(FOON111 / k for k in KINDS)]
    return asyncio.run(bench(targets))


if __name__ == "__main__":
    sys.exit(main())
