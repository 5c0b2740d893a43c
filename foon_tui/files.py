"""Turn the paths a user gives (files and folders) into FOON files and a universal index."""

from __future__ import annotations

import gc
from collections.abc import Iterable
from pathlib import Path

from .index import UniversalIndex
from .parse import ParseResult, read_file

# Files that sit beside a FOON but are not FOONs.
TABLE_NAMES = frozenset({"motion.txt", "motions.txt", "utensils.txt", "requirements.txt"})
FOON_SUFFIXES = (".txt", ".foon", ".foon.json")


def is_foon_name(name: str) -> bool:
    return (
        not name.startswith(".")
        and name.lower() not in TABLE_NAMES
        and name.lower().endswith(FOON_SUFFIXES)
    )


def expand_paths(paths: Iterable[str | Path]) -> tuple[list[Path], list[str]]:
    """Files named directly are kept as they are; folders give their FOON files, sorted.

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
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        results = [read_file(f) for f in sorted(set(files), key=str)]
        index = UniversalIndex()
        for r in results:
            index.extend(r.subgraph.units)
    finally:
        if was_enabled:
            gc.enable()
    return index, results, missing
