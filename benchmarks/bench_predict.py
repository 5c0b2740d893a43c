"""Benchmark of prediction from the universal FOON (issue 9): FOON.txt plus FOON-111.

Prints, in milliseconds:
  * build: indexing the universal FOON for prediction (in a worker in the TUI);
  * questions: motions after the inputs, output proposals after the motion, a label's
    usual states, for the inputs of sampled real units: first asked (cold) and asked
    again (as on every later keystroke: cached);
  * keystroke -> suggestions painted (with --tui): in the editor's motion field, with
    the inputs typed, from a key press to the list on screen, predictions included.

Target (issue 9): keystroke -> suggestions painted 30 ms median, 50 ms p95.

    python benchmarks/bench_predict.py [--samples 300] [--tui] [--keys 60]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
DATA = Path(os.environ.get("FOON_DATA", REPO.parent / "shared" / "foon-data"))
UNIVERSAL = DATA / "universal" / "FOON.txt"
FOON111 = DATA / "subgraphs" / "FOON-111"


def fig(xs: list[float]) -> str:
    xs = sorted(xs)
    p95 = xs[min(len(xs) - 1, int(0.95 * len(xs)))]
    return f"median {statistics.median(xs):.3f}  p95 {p95:.3f}  max {xs[-1]:.3f}"


def load_index():
    from foon_tui.index import UniversalIndex
    from foon_tui.parse import read_file

    index = UniversalIndex()
    index.extend(read_file(UNIVERSAL, "FOON.txt").subgraph.units)
    for f in sorted(FOON111.glob("*.txt")):
        index.extend(read_file(f, f.name).subgraph.units)
    return index


def questions(samples: int) -> None:
    from foon_tui.annotate.predict import Predictor

    index = load_index()
    builds = []
    for _ in range(3):
        t0 = time.perf_counter()
        p = Predictor.from_index(index)
        builds.append((time.perf_counter() - t0) * 1000)
    print(f"universal FOON: {len(index)} units; build {fig(builds)} ms")
    units = random.Random(9).sample([u for u in index if u.motion and u.inputs], samples)
    for name, ask in (
        ("motions", lambda u: p.motions(u.key[1])),
        ("outputs", lambda u: p.outputs(u.key[1], u.motion.label)),
        ("states", lambda u: p.states(u.inputs[0].label, "in")),
    ):
        cold, warm = [], []
        for u in units:
            for out in (cold, warm):
                t0 = time.perf_counter()
                ask(u)
                out.append((time.perf_counter() - t0) * 1000)
        print(f"{name:8s} cold {fig(cold)} ms | cached {fig(warm)} ms")


async def keystrokes(n: int) -> None:
    """Type motions into the motion field of a new unit whose inputs are typed."""
    import shutil

    from foon_tui.tui.widgets.editor.completion import SuggestionList
    from tests.helpers.app import build, settle

    tmp = Path(tempfile.mkdtemp(prefix="bench-predict-"))
    root = tmp / "ws"
    shutil.copytree(REPO / "data" / "demo", root, ignore=shutil.ignore_patterns(".foon"))
    (root / "foon.toml").write_text(
        f"[workspace]\nsubgraphs = [\"subgraphs\", {json.dumps(str(FOON111))}]\n"
        f"universal = [{json.dumps(str(UNIVERSAL))}]\n")
    stamps: dict[str, float] = {}
    original = SuggestionList.show_for

    def stamp() -> None:
        stamps.setdefault("painted", time.perf_counter())
        stamps.setdefault("cpu", time.process_time())

    def timed(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.call_after_refresh(stamp)

    SuggestionList.show_for = timed
    painted: list[float] = []
    cpu: list[float] = []
    firsts: set[str] = set()
    try:
        app = build(root, video=False)
        async with app.run_test(size=(160, 48)) as pilot:
            await settle(pilot)
            ed = app.main_screen.editor
            await ed.new_unit(0)
            await settle(pilot)
            for path, text in ((("in", 0, None, "label"), "onion"),
                               (("in", 0, 0, "state"), "whole")):
                ed._field(path).value = text
            await pilot.pause()
            motion = ed._field(("motion", "label"))
            app.screen.set_focus(motion)
            await pilot.pause()
            box = app.screen.query_one(SuggestionList)
            keys = [k for word in ("chop", "slice", "dice", "cut", "peel")
                    for k in (*word, *["backspace"] * len(word))]
            for i in range(n):
                stamps.clear()
                t0, c0 = time.perf_counter(), time.process_time()
                await pilot.press(keys[i % len(keys)])
                while "cpu" not in stamps:
                    await asyncio.sleep(0.0005)
                painted.append((stamps["painted"] - t0) * 1000)
                cpu.append((stamps["cpu"] - c0) * 1000)
                if box.visible and box.current():
                    firsts.add(box.current())
    finally:
        SuggestionList.show_for = original
    print(f"keystroke -> motion suggestions painted: {fig(painted)} ms over {n} keys  "
          f"[target median 30, p95 50]; tops seen: {', '.join(sorted(firsts))}")
    print(f"  the same in CPU time of this process (the machine's other load left out): "
          f"{fig(cpu)} ms")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=300)
    ap.add_argument("--tui", action="store_true", help="also time keystrokes in the TUI")
    ap.add_argument("--keys", type=int, default=60)
    args = ap.parse_args()
    if not UNIVERSAL.is_file() or not FOON111.is_dir():
        print(f"needs the shared FOON data in {DATA} (set FOON_DATA)", file=sys.stderr)
        return 2
    questions(args.samples)
    if args.tui:
        asyncio.run(keystrokes(args.keys))
    return 0


if __name__ == "__main__":
    sys.exit(main())
