"""Speed and scale (issue 12): the lean core, the fast reader, the parse cache, the GC.

Every figure is measured in this run, next to the baseline from this run: a whole
Python process that reads FOON.txt and splits it into lines. Whole-process figures are
CPU time (user + system) of the child, median of ``--runs``; in-process ones are CPU
time of this process with the node caches cleared before every run and the cyclic GC
paused, as the CLI runs a command.

    python benchmarks/bench_speed.py [--data ../shared/foon-data] [--runs 7]
    python benchmarks/bench_speed.py --million      also the 1M-unit run (minutes, ~GBs)

Targets: universal parse+index <= 30 ms; FOON-111 merge <= 75 ms; whole `foon search`
cold <= 4x and cache hit <= 2.5x baseline; whole `foon merge FOON.txt` <= 3.5x;
20k -> 200k units, merge and search <= x11; 1M units: load <= 15 s cold, <= 5 s from
the cache, peak memory <= 4 GB.

The issue set the in-process targets in ms on a machine whose baseline was 29 ms; each
in-process row also gives its figure as a multiple of this run's baseline, beside the
target's own multiple (30 ms / 29 ms = 1.03x, 75 ms / 29 ms = 2.59x), for a machine of
another speed.
"""

from __future__ import annotations

import gc
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "benchmarks"))

from common import arguments, compile_package
from synth import write

from foon_tui import parse
from foon_tui.errors import paused_gc
from foon_tui.files import expand_paths, load
from foon_tui.index import UniversalIndex
from foon_tui.merge import merged_subgraph
from foon_tui.write import write_text


def in_process(fn, runs: int) -> float:
    times = []
    for _ in range(runs):
        parse.clear_caches()
        gc.collect()
        with paused_gc():  # as the CLI runs every command (and leaves without a collection)
            t = time.process_time()  # CPU: on a shared machine wall time measures the others
            fn()
            times.append((time.process_time() - t) * 1000)
    return statistics.median(times)


def child(argv: list[str], env: dict) -> tuple[float, float, float]:
    """(CPU ms, wall ms, peak RSS MB) of one whole process."""
    t = time.perf_counter()
    # cwd: `python -m foon_tui` imports the package of the current folder before PYTHONPATH's
    proc = subprocess.Popen(argv, env=env, cwd=REPO, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = (time.perf_counter() - t) * 1000
    if os.waitstatus_to_exitcode(status) not in (0, 1):
        raise SystemExit(f"failed: {' '.join(argv)}")
    return (usage.ru_utime + usage.ru_stime) * 1000, wall, usage.ru_maxrss / 1024


def whole(argv: list[str], env: dict, runs: int, before=None) -> float:
    cpu = []
    for _ in range(runs):
        if before:
            before()
        cpu.append(child(argv, env)[0])
    return statistics.median(cpu)


def row(name: str, value: float, unit: str = "ms", extra: str = "") -> None:
    print(f"  {name:52s} {value:9.1f} {unit}  {extra}")


ISSUE_BASELINE_MS = 29.0  # the baseline the issue's in-process targets were set against


def scaled(value: float, base: float, target_ms: float) -> str:
    """An in-process figure as a multiple of the baseline, beside the target's."""
    return (f"{value / base:.2f}x baseline (target {target_ms:.0f} ms at a "
            f"{ISSUE_BASELINE_MS:.0f} ms baseline: {target_ms / ISSUE_BASELINE_MS:.2f}x)")


def main() -> int:
    ap = arguments(__doc__, runs=7)
    ap.add_argument("--million", action="store_true", help="add the 1M-unit run")
    args = ap.parse_args()
    data = args.data
    universal = data / "universal" / "FOON.txt"
    foon111 = data / "subgraphs" / "FOON-111"
    if not universal.exists():
        print(f"shared FOON data not found under {data}; pass --data", file=sys.stderr)
        return 2
    tmp = Path(tempfile.mkdtemp(prefix="bench-speed-"))
    env = {**os.environ, "PYTHONPATH": str(REPO), "XDG_CACHE_HOME": str(tmp / "xdg")}
    compile_package()
    py = sys.executable
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} cores, runs={args.runs}, "
          f"load average {os.getloadavg()[0]:.1f}")

    base = whole([py, "-c", f"open({str(universal)!r}, 'rb').read().decode().split('\\n')"],
                 env, args.runs)
    print("baseline")
    row("python reads and splits FOON.txt (whole process)", base, "ms CPU")

    print("in process (CPU ms, median)")
    raw = universal.read_bytes()
    ms = in_process(lambda: UniversalIndex(parse.parse_bytes(raw, str(universal)).subgraph.units),
                    args.runs)
    row("universal parse+index (target <= 30)", ms, "ms", scaled(ms, base, 30))
    row("universal parse+index, full parser (no fast path)",
        in_process(lambda: UniversalIndex(parse._Parser(raw.decode(), "u").run().subgraph.units),
                   args.runs))
    if foon111.exists():
        files, _ = expand_paths([foon111])

        def merge111() -> None:
            index, _, _ = load(files)
            write_text(merged_subgraph(index))

        ms = in_process(merge111, args.runs)
        row("FOON-111 merge: parse, index, write (target <= 75)", ms, "ms", scaled(ms, base, 75))

    print("whole processes (CPU, median)")
    goal = f"{universal.parent / 'goal_nodes.json'}#0"
    search = [py, "-m", "foon_tui", "search", "--foon", str(universal), "--goal-json", goal,
              "--format", "json"]
    cold = whole([*search, "--no-cache"], env, args.runs)
    child(search, env)  # writes the entry
    hit = whole(search, env, args.runs)
    merge_argv = [py, "-m", "foon_tui", "merge", str(universal), "-o", str(tmp / "out.txt"), "-q"]
    merge = whole(merge_argv, env, args.runs)
    # The shared FOON.txt has a unit without outputs (FOON203), so a plain merge stops
    # after validating it (exit 1, nothing written); this one also indexes and writes.
    merge_all = whole([*merge_argv, "--skip-invalid"], env, args.runs)
    row("foon search (greek salad, bfs, json), no cache", cold, "ms",
        f"{cold / base:.2f}x baseline (target <= 4x)")
    row("foon search, parse cache hit", hit, "ms", f"{hit / base:.2f}x baseline (target <= 2.5x)")
    row("foon merge FOON.txt -o out.txt", merge, "ms",
        f"{merge / base:.2f}x baseline (target <= 3.5x)")
    row("foon merge --skip-invalid FOON.txt -o out.txt (writes)", merge_all, "ms",
        f"{merge_all / base:.2f}x baseline")
    helps = whole([py, "-m", "foon_tui", "--help"], env, args.runs)
    row("foon --help", helps, "ms", f"{helps / base:.2f}x baseline")

    print("scale: 20k -> 200k synthetic units, in process")
    sizes = {}
    for n in (20_000, 200_000):
        foon = write(n, tmp / f"s{n}")
        text = foon.read_text()
        sizes[n] = foon

        def merge_n(text=text) -> None:
            index = UniversalIndex(parse.parse_text(text, "synthetic.txt").subgraph.units)
            write_text(merged_subgraph(index))

        from foon_tui.search import Kitchen, PreparedFoon
        from foon_tui.search import search as run_search
        from foon_tui.tables import load_object_list

        index = UniversalIndex(parse.parse_text(text, "synthetic.txt").subgraph.units)
        prepared = PreparedFoon(index)
        kitchen = Kitchen(load_object_list(foon.parent / "kitchen.json"))
        goal_item = load_object_list(foon.parent / "goal.json")[0]

        def search_n(prepared=prepared, kitchen=kitchen, goal_item=goal_item) -> None:
            r = run_search(prepared, goal_item, kitchen, set(), {}, "bfs")
            r.to_json()

        runs = args.runs if n < 100_000 else max(3, args.runs // 2)
        sizes[n] = (in_process(merge_n, runs), in_process(search_n, runs))
        row(f"{n} units: merge (parse, index, write)", sizes[n][0])
        row(f"{n} units: bfs to the deep goal, with to_json", sizes[n][1])
        del index, prepared
    for i, what in enumerate(("merge", "search")):
        ratio = sizes[200_000][i] / sizes[20_000][i]
        print(f"  10x units: {what} x{ratio:.2f} (target <= x11)")

    if args.million:
        print("scale: 1M synthetic units, whole processes (CPU s, peak RSS)")
        foon = write(1_000_000, tmp / "s1m")
        argv = [py, "-m", "foon_tui", "search", "--foon", str(foon), "--goal-json",
                str(foon.parent / "goal.json"), "--format", "json"]
        # As the CLI runs a command: the cyclic GC off, and a flushed early exit that takes
        # what was loaded with it (held to the end, as keep_until_exit does), instead of
        # tearing a million objects down. "search" loads what `foon search` loads: the
        # search's prepared form (on a cache hit, the units are read only when asked for);
        # "parse" also reads back every unit, node and layout line (the library's
        # load_cached, then the prepared form).
        load_code = ("import gc, os, sys; gc.disable(); from foon_tui import cache; "
                     "from foon_tui.search.prepared import PreparedFoon; "
                     "use = sys.argv[2] == '1'; "
                     "kept = cache.load_search([sys.argv[1]], use_cache=use) "
                     "if sys.argv[3] == 'search' "
                     "else PreparedFoon(cache.load_cached([sys.argv[1]], use_cache=use)[0]); "
                     "sys.stdout.flush(); os._exit(0)")
        cpu, wall, rss = child([py, "-c", load_code, str(foon), "0", "search"], env)
        row("1M: load (parse, index, prepare), no cache (target <= 15 s)", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB")
        cpu, wall, rss = child([py, "-c", load_code, str(foon), "1", "search"], env)
        row("1M: load that writes the parse cache entry", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB (target <= 4096 MB)")
        cpu, wall, rss = child([py, "-c", load_code, str(foon), "1", "search"], env)
        row("1M: search load from the parse cache (target <= 5 s)", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB")
        cpu, wall, rss = child([py, "-c", load_code, str(foon), "1", "parse"], env)
        row("1M: whole parse read back from the parse cache", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB")
        cpu, wall, rss = child([*argv, "--no-cache"], env)
        row("1M: whole foon search to the deep goal, no cache", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB (target <= 4096 MB)")
        cpu, wall, rss = child(argv, env)
        row("1M: whole foon search, cache hit", cpu / 1000, "s",
            f"wall {wall / 1000:.1f} s, peak {rss:.0f} MB (target <= 4096 MB)")

    return 0


if __name__ == "__main__":
    sys.exit(main())
