"""Long fuzzing campaigns: mutated real FOON files through the library and the CLI.

Each case mutates a real file (byte flips, truncation, huge digits, odd Unicode, long
whitespace runs, separators, line endings; see tests/helpers/mutate.py) and checks what
tests/core/test_fuzz.py checks (tests/helpers/fuzzcheck.py): nothing raises, the writer
makes no units of its own, a --skip-invalid merge passes validation, the input is not
changed. Every 10th case also runs `foon validate` and `foon merge -o TARGET` in
process, where TARGET is a FIFO, a folder, a symlink, a regular file or a new path: the
exit code must be 0, 1 or 2 (3 is a crash) and a FIFO, folder or link must still be one
afterwards (an "overwrite" otherwise). A case running longer than --hang seconds is a hang.

    python benchmarks/fuzz.py [--seconds 60] [--cases N] [--seed 1] [--hang 10]
                              [--data ../shared/foon-data]

Prints cases tried, crashes, hangs, violations and overwrites, and the first few
failing cases (seed file and mutations, to reproduce).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import random
import signal
import stat
import sys
import tempfile
import time
import traceback
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from foon_tui.cli.dispatch import main as foon  # noqa: E402
from tests.helpers.fuzzcheck import Violation, check_case  # noqa: E402
from tests.helpers.mutate import KINDS, PAYLOADS, Mutation, apply  # noqa: E402

TARGETS = ("fifo", "folder", "symlink", "file", "new")


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang()


def seeds(data: Path | None) -> list[Path]:
    found = [p for p in sorted((REPO / "data" / "demo").rglob("*.txt"))
             if p.parent.name in ("subgraphs", "universal")]
    if data is not None and (data / "subgraphs").is_dir():
        found += sorted((data / "subgraphs").rglob("*.txt"))
    return found


def make_target(kind: str, folder: Path) -> Path:
    target = folder / "out.txt"
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    elif kind == "symlink":
        (folder / "real.txt").write_text("old\n")
        target.symlink_to(folder / "real.txt")
    elif kind == "file":
        target.write_text("old\n")
    return target


def cli_case(data: bytes, folder: Path, rng: random.Random) -> str | None:
    """None, or why the CLI failed: 'crash: ...' or 'overwrite: ...'."""
    source = folder / "cli.txt"
    source.write_bytes(data)
    kind = rng.choice(TARGETS)
    target = make_target(kind, folder)
    sink = io.StringIO()
    with contextlib.redirect_stdout(sink), contextlib.redirect_stderr(sink):
        codes = [foon(["validate", str(source)]),
                 foon(["merge", str(source), "--skip-invalid", "-q", "-o", str(target)])]
    if any(c not in (0, 1, 2) for c in codes):
        return f"crash: exit codes {codes}: {sink.getvalue()[-300:]}"
    mode = os.lstat(target).st_mode
    kept = {"fifo": stat.S_ISFIFO, "folder": stat.S_ISDIR, "symlink": stat.S_ISLNK}
    if kind in kept and not kept[kind](mode):
        return f"overwrite: the {kind} target was replaced"
    if source.read_bytes() != data:
        return "overwrite: the input was changed"
    return None


def run(args: argparse.Namespace) -> int:
    files = seeds(args.data)
    blobs = {p: p.read_bytes() for p in files}
    rng = random.Random(args.seed)
    counts = dict(cases=0, crashes=0, hangs=0, violations=0, overwrites=0)
    failures: list[str] = []
    signal.signal(signal.SIGALRM, _alarm)
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="foon-fuzz-") as tmp:
        while True:
            elapsed = time.monotonic() - start
            if (args.cases and counts["cases"] >= args.cases) or \
                    (not args.cases and elapsed >= args.seconds):
                break
            seed = rng.choice(files)
            mutations = [Mutation(rng.choice(KINDS), rng.random(),
                                  rng.randrange(4 * len(PAYLOADS)))
                         for _ in range(rng.randint(1, 6))]
            data = apply(blobs[seed], mutations)
            folder = Path(tmp, str(counts["cases"]))
            folder.mkdir()
            counts["cases"] += 1
            what = None
            signal.setitimer(signal.ITIMER_REAL, args.hang)
            try:
                check_case(data, folder)
                if counts["cases"] % 10 == 0:
                    problem = cli_case(data, folder, rng)
                    if problem:
                        what = "crashes" if problem.startswith("crash") else "overwrites"
                        failures.append(f"{what}: {problem}")
            except Hang:
                what = "hangs"
            except Violation as exc:
                what = "violations"
                failures.append(f"violation: {exc}")
            except Exception:  # noqa: BLE001 - counting crashes is the point
                what = "crashes"
                failures.append(traceback.format_exc(limit=3))
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
            if what:
                counts[what] += 1
                failures[-1:] = [f"{failures[-1] if failures else what}\n"
                                 f"  seed {seed.name}, mutations {mutations}"]
    elapsed = time.monotonic() - start
    print(f"seed files:   {len(files)}")
    print(f"cases tried:  {counts['cases']} in {elapsed:.0f} s "
          f"({counts['cases'] / max(elapsed, 1e-9):.0f}/s; every 10th through the CLI too)")
    for name in ("crashes", "hangs", "violations", "overwrites"):
        print(f"{name + ':':13} {counts[name]}")
    for text in failures[:5]:
        print("\n" + text)
    return 1 if any(counts[n] for n in ("crashes", "hangs", "violations", "overwrites")) else 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=60, help="how long to run (default 60)")
    p.add_argument("--cases", type=int, default=0, help="stop after this many cases instead")
    p.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    p.add_argument("--hang", type=float, default=10, help="seconds after which a case hangs")
    p.add_argument("--data", type=Path, default=Path(os.environ.get(
        "FOON_DATA", REPO.parent / "shared" / "foon-data")), help="shared FOON data")
    return run(p.parse_args())


if __name__ == "__main__":
    sys.exit(main())
