"""Benchmark of the live workspace and the search explanation (issue 10), on the shared data.

Workspace: the shared universal FOON (FOON.txt) as base, FOON-111's 111 subgraph files
copied in as the workspace's subgraphs. Prints, in milliseconds:
  * Session.load (including the stat pass that refresh() compares against);
  * refresh() with nothing changed (the cost of one cheap poll), after one file changed,
    after one file was added and after one was deleted;
  * watcher latency: from a file written to its change set arriving (watchfiles);
  * search with an empty kitchen (nothing found, so blocked_by is worked out), with and
    without the explanation, per goal of goal_nodes.json, bfs and ids.

    python benchmarks/bench_live.py [--rounds 20]
"""

from __future__ import annotations

import argparse
import json
import os
import queue
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
DATA = Path(os.environ.get("FOON_DATA", REPO.parent / "shared" / "foon-data"))


def ms(seconds: float) -> str:
    return f"{seconds * 1000:8.2f} ms"


def median_ms(values: list[float]) -> str:
    return f"median {ms(statistics.median(values))}, max {ms(max(values))}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20)
    args = parser.parse_args()
    from foon_tui.annotate.session import Session
    from foon_tui.annotate.watch import WorkspaceWatcher
    from foon_tui.annotate.workspace import init_workspace, open_workspace
    from foon_tui.search import retrieve
    from foon_tui.tables import load_object_list

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "ws"
        init_workspace(root)
        for f in sorted((DATA / "subgraphs" / "FOON-111").iterdir()):
            shutil.copy(f, root / "subgraphs" / f.name)
        (root / "foon.toml").write_text(
            f"[workspace]\nuniversal = [{json.dumps(str(DATA / 'universal' / 'FOON.txt'))}]\n")
        session = Session(open_workspace(root))
        t0 = time.perf_counter()
        session.load()
        print(f"load: {len(session.results)} subgraph files, {len(session.index)} units: "
              f"{ms(time.perf_counter() - t0)}")

        files = sorted((root / "subgraphs").iterdir())
        idle, changed, added, deleted = [], [], [], []
        for r in range(args.rounds):
            t0 = time.perf_counter()
            assert not session.refresh()
            idle.append(time.perf_counter() - t0)
            target = files[r % len(files)]
            target.write_bytes(target.read_bytes() + b"# touched\n")
            t0 = time.perf_counter()
            assert session.refresh().changed
            changed.append(time.perf_counter() - t0)
            new = root / "subgraphs" / f"zz-new-{r}.txt"
            shutil.copy(files[0], new)
            t0 = time.perf_counter()
            assert session.refresh().added
            added.append(time.perf_counter() - t0)
            new.unlink()
            t0 = time.perf_counter()
            assert session.refresh().removed
            deleted.append(time.perf_counter() - t0)
        print(f"refresh, nothing changed:  {median_ms(idle)}")
        print(f"refresh, one file changed: {median_ms(changed)}")
        print(f"refresh, one file added:   {median_ms(added)}")
        print(f"refresh, one file deleted: {median_ms(deleted)}")

        batches: queue.Queue = queue.Queue()
        stop = threading.Event()

        def run() -> None:
            for batch in WorkspaceWatcher(session.ws, debounce_ms=50).changes(stop):
                batches.put((time.perf_counter(), batch))

        thread = threading.Thread(target=run, daemon=True)
        thread.start()
        probe = root / "probe.json"
        for attempt in range(100):  # until the watcher is up
            probe.write_text(str(attempt))
            try:
                batches.get(timeout=0.2)
                break
            except queue.Empty:
                continue
        while not batches.empty():
            batches.get()
        latency = []
        for r in range(args.rounds):
            target = root / "kitchens" / f"k{r}.json"
            t0 = time.perf_counter()
            target.write_text("[]")
            while True:
                when, batch = batches.get(timeout=10)
                if target in batch.paths:
                    latency.append(when - t0)
                    break
        stop.set()
        thread.join(5)
        print(f"watcher latency (debounce 50 ms): {median_ms(latency)}")

        goals = load_object_list(DATA / "universal" / "goal_nodes.json")
        real = retrieve.blocked_by
        for algorithm in ("bfs", "ids"):
            for goal in goals:  # warm up: the prepared FOON and the kitchen's tables
                session.search(goal, algorithm, None)
            timings = {}
            for label, explain in (("with blocked_by", real), ("without", lambda *a: None)):
                retrieve.blocked_by = explain
                runs = []
                for goal in goals:
                    t0 = time.perf_counter()
                    result = session.search(goal, algorithm, None)
                    runs.append(time.perf_counter() - t0)
                    assert not result.found or not result.missing
                timings[label] = runs
            retrieve.blocked_by = real
            print(f"search {algorithm}, empty kitchen, {len(goals)} goals: "
                  + "; ".join(f"{k} {median_ms(v)}" for k, v in timings.items()))


if __name__ == "__main__":
    main()
