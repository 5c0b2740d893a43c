"""Benchmark of the annotator TUI with the shared universal FOON (2,376 units) as the
workspace's base universal FOON, plus the demo subgraphs and all of FOON-111.

Prints, in milliseconds:
  * first paint: from process start (interpreter, imports, app) to the first frame,
    and when the universal FOON is loaded and indexed (in a worker, after the paint);
  * keystroke -> diagnostics: from a key press in the unit editor to its diagnostics on
    screen (computed, then painted), over many keys;
  * save + merge: writing the file atomically and merging it into the universal FOON.

Targets: first paint 1 s and keystroke to diagnostics painted p95 40 ms (issue 12; issue
4 asked 1.5 s and 50 ms), save + merge 20 ms (issue 4).

The app is started as ``foon tui`` starts it (:func:`foon_tui.cli.commands.tui.open_app`),
with the package's bytecode compiled first, as an install leaves it: the figure is the
app's start, not Python compiling it (an environment with PYTHONDONTWRITEBYTECODE would
otherwise compile every module on every start).

    python benchmarks/bench_tui.py [--keys 60] [--saves 30]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "benchmarks"))

from common import compile_package

DATA = Path(os.environ.get("FOON_DATA", REPO.parent / "shared" / "foon-data"))
UNIVERSAL = DATA / "universal" / "FOON.txt"
FOON111 = DATA / "subgraphs" / "FOON-111"


def make_workspace(tmp: Path) -> Path:
    root = tmp / "bench"
    shutil.copytree(REPO / "data" / "demo", root, ignore=shutil.ignore_patterns(".foon"))
    shutil.copy(DATA / "universal" / "motion.txt", root / "motion.txt")
    subgraphs = ["subgraphs"] + ([str(FOON111)] if FOON111.is_dir() else [])
    (root / "foon.toml").write_text(
        "[workspace]\n"
        f"subgraphs = {json.dumps(subgraphs)}\n"
        f"universal = [{json.dumps(str(UNIVERSAL))}]\n")
    return root


CHILD = r"""
import asyncio, os, sys, time
t0 = float(os.environ["BENCH_T0"])
from foon_tui.cli.commands.tui import open_app
app = open_app(sys.argv[1], cursor_blink=False, watch_interval=None)
async def main():
    async with app.run_test(size=(160, 48)) as pilot:
        while "first_paint" not in app.timings:
            await asyncio.sleep(0.005)
        await app.workers.wait_for_complete()
        await pilot.pause()
        tm = app.timings
        print(f"{(tm['first_paint'] - tm['created']) * 1000:.1f} "
              f"{(tm['loaded'] - tm['created']) * 1000:.1f} {len(app.session.index)}")
created_wall = time.time()
asyncio.run(main())
print(f"{(created_wall - t0) * 1000:.1f}")
"""


def first_paint(root: Path, runs: int) -> None:
    compile_package()
    rows = []
    for _ in range(runs):
        env = {**os.environ, "BENCH_T0": repr(time.time()), "PYTHONPATH": str(REPO)}
        out = subprocess.run([sys.executable, "-c", CHILD, str(root)], capture_output=True,
                             text=True, env=env, check=True).stdout.split()
        paint, loaded, units, before_app = float(out[0]), float(out[1]), int(out[2]), \
            float(out[3])
        rows.append((before_app + paint, paint, before_app + loaded, units))
    total = statistics.median(r[0] for r in rows)
    print(f"first paint: {total:.0f} ms after process start "
          f"(app built to first frame {statistics.median(r[1] for r in rows):.0f} ms; "
          f"median of {runs})  [target 1000 ms]")
    print(f"universal FOON loaded in a worker: {statistics.median(r[2] for r in rows):.0f} ms "
          f"after process start ({rows[0][3]:,} units in the index)")


async def keystrokes(root: Path, n: int) -> None:
    from foon_tui.cli.commands.tui import open_app
    from foon_tui.tui.widgets.editor.unit_editor import UnitEditor

    app = open_app(str(root), cursor_blink=False, watch_interval=None)
    stamps: dict[str, float] = {}
    original = UnitEditor.revalidate

    def timed(self):
        result = original(self)
        stamps["computed"] = time.perf_counter()
        self.call_after_refresh(lambda: stamps.setdefault("painted", time.perf_counter()))
        return result

    UnitEditor.revalidate = timed
    computed, painted, checks = [], [], []
    try:
        async with app.run_test(size=(160, 48)) as pilot:
            await app.workers.wait_for_complete()
            await pilot.pause()
            app.main_screen.open_path(root / "subgraphs" / "scrambled_eggs.txt")
            await pilot.pause()
            await app.workers.wait_for_complete()
            ed = app.main_screen.editor
            await ed.load_unit(2)
            field = ed._field(("in", 0, None, "label"))
            app.screen.set_focus(field)
            await pilot.pause()
            await pilot.press("ctrl+u")
            await pilot.pause()
            # type labels as an annotator does, suggestions and near-miss checks included
            text = ("butter", "frying pan", "egg")
            keys = [k for word in text for k in (*word, *["backspace"] * len(word))]
            for i in range(n):
                key = keys[i % len(keys)]
                key = "space" if key == " " else key
                stamps.clear()
                t0 = time.perf_counter()
                await pilot.press(key)
                while "painted" not in stamps:
                    await asyncio.sleep(0.001)
                computed.append((stamps["computed"] - t0) * 1000)
                painted.append((stamps["painted"] - t0) * 1000)
            for _ in range(50):
                t0 = time.perf_counter()
                app.session.check(app.main_screen.doc, ed.draft, ed.index)
                checks.append((time.perf_counter() - t0) * 1000)
    finally:
        UnitEditor.revalidate = original

    def fig(xs):
        xs = sorted(xs)
        return f"median {statistics.median(xs):.1f}, p95 {xs[int(len(xs) * 0.95) - 1]:.1f}"

    print(f"keystroke -> diagnostics computed: {fig(computed)} ms over {n} keys")
    print(f"keystroke -> diagnostics painted:  {fig(painted)} ms  [target p95 40 ms]")
    print(f"  of which the check itself (render the unit, parse and validate the file): "
          f"{fig(checks)} ms")


def big_file_checks(root: Path) -> None:
    """The check per keystroke on the largest FOON-111 file (whole-file validation)."""
    from foon_tui.annotate.editing import draft_from_unit
    from foon_tui.annotate.session import Session
    from foon_tui.annotate.workspace import open_workspace

    if not FOON111.is_dir():
        return
    biggest = max(FOON111.glob("*.txt"), key=lambda f: f.stat().st_size)
    s = Session(open_workspace(root))
    s.load()
    doc = s.open(biggest)
    times = []
    for i in range(len(doc.units)):
        draft = draft_from_unit(doc.units[i])
        t0 = time.perf_counter()
        s.check(doc, draft, i)
        times.append((time.perf_counter() - t0) * 1000)
    print(f"  the check on the largest FOON-111 file ({biggest.name}, {len(doc.units)} units, "
          f"{len(doc.result.text_lines)} lines): median {statistics.median(times):.1f}, "
          f"max {max(times):.1f} ms")


def saves(root: Path, n: int) -> None:
    from foon_tui.annotate.editing import draft_from_unit
    from foon_tui.annotate.session import Session
    from foon_tui.annotate.workspace import open_workspace

    s = Session(open_workspace(root))
    s.load()
    doc = s.open(root / "subgraphs" / "scrambled_eggs.txt")
    total, merge = [], []
    for i in range(n):
        draft = draft_from_unit(doc.units[2])
        draft.end = f"0:{50 + i % 9:02d}"
        doc.replace_unit(2, s.check(doc, draft, 2).unit)
        t0 = time.perf_counter()
        report = s.save(doc)
        total.append((time.perf_counter() - t0) * 1000)
        t1 = time.perf_counter()
        s.merge(doc.display, doc.result)
        merge.append((time.perf_counter() - t1) * 1000)
        assert report.units == 6
    print(f"save + merge: median {statistics.median(total):.1f} ms, max {max(total):.1f} ms "
          f"over {n} saves (atomic write with fsync, re-read, merge into "
          f"{len(s.index):,} units)  [target 20 ms]")
    print(f"  of which the merge alone: median {statistics.median(merge):.1f} ms")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", type=int, default=60)
    ap.add_argument("--saves", type=int, default=30)
    ap.add_argument("--runs", type=int, default=3, help="first-paint runs")
    args = ap.parse_args()
    if not UNIVERSAL.is_file():
        print(f"{UNIVERSAL}: shared universal FOON not found; set FOON_DATA", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        root = make_workspace(Path(tmp))
        print(f"workspace: demo subgraphs{' + FOON-111' if FOON111.is_dir() else ''}, "
              f"base universal {UNIVERSAL}")
        first_paint(root, args.runs)
        asyncio.run(keystrokes(root, args.keys))
        big_file_checks(root)
        saves(root, args.saves)
    return 0


if __name__ == "__main__":
    sys.exit(main())
