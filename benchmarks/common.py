"""What the benchmark scripts share: the command line (where the shared FOON data is,
how many runs to take the median of), and the package's bytecode compiled."""

from __future__ import annotations

import argparse
from pathlib import Path

from tests.helpers.data import data_root

REPO = Path(__file__).resolve().parents[1]


def arguments(doc: str | None, runs: int) -> argparse.ArgumentParser:
    """A parser with ``--data`` (FOON_DATA, else ../shared/foon-data, as the tests
    find it) and ``--runs``; the script adds its own options."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0] if doc else None)
    ap.add_argument("--data", type=Path, default=data_root(),
                    help="the shared foon-data folder (default: FOON_DATA, else "
                         "../shared/foon-data)")
    ap.add_argument("--runs", type=int, default=runs, help="runs per figure (the median)")
    return ap


def compile_package() -> None:
    """Compile the package's bytecode, as an install leaves it: whole-process figures then
    time the command, not Python compiling the modules (with PYTHONDONTWRITEBYTECODE set,
    every process would compile each module edited since its bytecode was written)."""
    import compileall

    compileall.compile_dir(REPO / "foon_tui", quiet=1)
