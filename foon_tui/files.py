"""Turn the paths a user gives (files and folders) into FOON files and a universal index."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from .errors import paused_gc
from .index import UniversalIndex
from .parse import ParseResult, read_file
from .paths import is_foon_name


def expand_paths(paths: Iterable[str | Path]) -> tuple[list[Path], list[str]]:
    """Files named directly are kept as they are; folders give their FOON files, sorted
    (:func:`foon_tui.paths.is_foon_name`: side tables such as ``motion.txt`` are left out).

    Returns the files and, separately, the paths that do not exist.
    """
    files: list[Path] = []
    missing: list[str] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            files.extend(sorted(f for f in p.rglob("*") if f.is_file() and is_foon_name(f.name)))
        elif p.exists():
            files.append(p)
        else:
            missing.append(str(raw))
    return files, missing


def load(paths: Iterable[str | Path]) -> tuple[UniversalIndex, list[ParseResult], list[str]]:
    """Parse every FOON file under ``paths`` into one deduplicated index."""
    files, missing = expand_paths(paths)
    # Loading makes many small objects and no cycles; pausing the cyclic GC halves the time.
    with paused_gc():
        results = [read_file(f) for f in sorted(set(files), key=str)]
        index = UniversalIndex()
        for r in results:
            index.extend(r.subgraph.units)
    return index, results, missing
