"""Core benchmark: parse and index the universal FOON, merge and validate FOON-111.

Prints milliseconds (median of several runs; node caches are cleared before each
run so every run parses from scratch), then checks that merging is linear on
synthetic FOONs of n and 10n units.

    python benchmarks/bench_core.py [--data ../shared/foon-data] [--runs 7]

Targets on the 2-core reference machine: universal parse+index <= 40 ms,
FOON-111 merge <= 100 ms, 10x units <= 11x time.
"""

from __future__ import annotations

import gc
import os
import random
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from common import arguments

from foon_tui import parse
from foon_tui.files import expand_paths, load
from foon_tui.index import UniversalIndex
from foon_tui.merge import merged_subgraph
from foon_tui.write import write_text


def timed(fn, runs: int) -> tuple[float, float]:
    """(median, min) wall time in ms over ``runs`` fresh runs."""
    times = []
    for _ in range(runs):
        parse.clear_caches()
        gc.collect()
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times), min(times)


def synthetic_text(n_units: int, seed: int = 7) -> str:
    """A FOON with ``n_units`` distinct units built from a realistic-sized vocabulary."""
    rng = random.Random(seed)
    labels = [f"food{i}" for i in range(500)]
    states = [f"state{i}" for i in range(150)]
    motions = [f"motion{i}" for i in range(120)]
    lines = ["//"]
    for i in range(n_units):
        for _ in range(rng.randint(1, 3)):
            lines.append(f"O\t{rng.choice(labels)}")
            lines.append(f"S\t{rng.choice(states)}")
            if rng.random() < 0.4:
                lines.append(f"S\tin\t[{rng.choice(labels)}]")
        lines.append(f"M\t{rng.choice(motions)}")
        lines.append(f"O\t{rng.choice(labels)}")
        lines.append(f"S\tstep{i}")  # makes every unit distinct
        lines.append("//")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = arguments(__doc__, runs=7)
    args = ap.parse_args()
    data = args.data
    universal = data / "universal" / "FOON.txt"
    foon111 = data / "subgraphs" / "FOON-111"
    if not universal.exists() or not foon111.exists():
        print(f"shared FOON data not found under {data}; pass --data", file=sys.stderr)
        return 2

    print(f"python {sys.version.split()[0]}, {os.cpu_count()} cores, runs={args.runs}")
    raw = universal.read_bytes()

    def split_only() -> None:
        raw.decode().split("\n")

    def universal_parse() -> None:
        parse.parse_bytes(raw, str(universal))

    def universal_parse_index() -> None:
        UniversalIndex(parse.parse_bytes(raw, str(universal)).subgraph.units)

    def universal_with_lookups() -> None:
        ix = UniversalIndex(parse.parse_bytes(raw, str(universal)).subgraph.units)
        ix.stats()

    files, _ = expand_paths([foon111])

    def merge111() -> None:
        index, _, _ = load(files)
        write_text(merged_subgraph(index))

    rows = [
        ("read+split FOON.txt (baseline)", split_only),
        ("universal parse", universal_parse),
        ("universal parse+index", universal_parse_index),
        ("universal parse+index+lookups", universal_with_lookups),
        ("FOON-111 merge (parse, index, write)", merge111),
    ]
    try:
        from foon_tui.validate import validate

        def validate111() -> None:
            for f in files:
                validate(parse.read_file(f))

        rows.append(("FOON-111 validate", validate111))
    except ImportError:
        pass
    for name, fn in rows:
        med, best = timed(fn, args.runs)
        print(f"{name:40s} median {med:8.1f} ms   min {best:8.1f} ms")

    n = 2_338  # the size of FOON-111
    small, large = synthetic_text(n), synthetic_text(10 * n, seed=8)

    def merge_text(text: str):
        return lambda: UniversalIndex(parse.parse_text(text, "synthetic.txt").subgraph.units)

    t_small, _ = timed(merge_text(small), args.runs)
    t_large, _ = timed(merge_text(large), max(3, args.runs // 2))
    ratio = t_large / t_small
    verdict = "linear" if ratio <= 11 else "NOT linear"
    print(f"synthetic merge {n} units {t_small:.1f} ms, {10 * n} units {t_large:.1f} ms: "
          f"x{ratio:.2f} for 10x units ({verdict}, target <= 11x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
