"""What is a FOON file and what is a side table: the one place that decides.

FOON files are ``*.txt``, ``*.foon`` and ``*.foon.json``. Side tables live beside them
under conventional names (``motion.txt``, ``utensils.txt``, ``kitchen.json``) or as the
bundled defaults (``data/default-*``); they are never read as FOON files. Every caller
(folder expansion, the workspace, the validator, the search's table lookup, the hook)
asks this module.

A ``.txt`` file is only a FOON by its content (:func:`looks_like_foon`): the pre-commit
hook is given every ``.txt`` file and checks those that hold FOON lines.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path, PurePath

FOON_SUFFIXES = (".foon.json", ".foon", ".txt")

# Side tables users keep beside their FOONs, by kind; the first name is the one written.
SIDE_TABLES: dict[str, tuple[str, ...]] = {
    "kitchen": ("kitchen.json",),
    "utensils": ("utensils.txt",),
    "motions": ("motion.txt", "motions.txt"),
}

# The bundled default tables, named apart from the users' names (and the shared data's).
BUNDLED_TABLES: dict[str, str] = {
    "kitchen": "default-kitchen.json",
    "utensils": "default-utensils.txt",
    "motions": "default-motions.txt",
}

# Plain-text files that often sit in a dataset and are never FOONs.
OTHER_TEXT = frozenset({
    "requirements.txt", "constraints.txt", "readme.txt", "license.txt", "licence.txt",
    "copying.txt", "changelog.txt", "changes.txt", "authors.txt", "notice.txt", "notes.txt",
    "note.txt", "todo.txt", "cmakelists.txt", "robots.txt",
})

SIDE_TABLE_NAMES = frozenset(
    {n for names in SIDE_TABLES.values() for n in names} | set(BUNDLED_TABLES.values())
)


def is_side_table(name: str | PurePath) -> bool:
    """A side table (user's or bundled), or another well-known non-FOON text file."""
    n = PurePath(name).name.lower()
    return n in SIDE_TABLE_NAMES or n in OTHER_TEXT


def foon_suffix(name: str | PurePath) -> str | None:
    """The FOON suffix ``name`` ends with (``.foon.json`` before ``.foon``), else None."""
    n = PurePath(name).name.lower()
    return next((s for s in FOON_SUFFIXES if n.endswith(s)), None)


def has_foon_suffix(name: str | PurePath) -> bool:
    return foon_suffix(name) is not None


def is_foon_name(name: str | PurePath) -> bool:
    """Whether a file found in a folder is taken as a FOON file (by name alone)."""
    n = PurePath(name).name
    return not n.startswith(".") and has_foon_suffix(n) and not is_side_table(n)


def hook_files_pattern() -> str:
    """The ``files`` regex of the pre-commit hook: every file with a FOON suffix, anywhere
    (``.pre-commit-hooks.yaml`` carries it; a test keeps the two equal)."""
    alternatives = "|".join(re.escape(s) for s in FOON_SUFFIXES)
    return f"(?i)({alternatives})$"


# An object or motion line of either dialect: ``O12<TAB>``, ``O<TAB>``, ``M7<TAB>``.
_NODE_LINE = re.compile(rb"[OM][0-9]*[ \t]*\t")


def looks_like_foon(data: bytes) -> bool:
    """Whether a text file holds FOON: a ``//`` separator line and an ``O`` or ``M`` line.

    Broken FOON still passes (it is for the validator to report), while notes, word
    lists and tables of other tools do not. Linear in the size of the data.
    """
    separator = node = False
    for line in data.splitlines():
        line = line.strip()
        if line == b"//":
            separator = True
        elif not node and _NODE_LINE.match(line):
            node = True
        if separator and node:
            return True
    return False


def is_json_form(name: str | PurePath) -> bool:
    return PurePath(name).name.lower().endswith(".foon.json")


def table_beside(folders: Iterable[str | Path], kind: str) -> Path | None:
    """The first side table of ``kind`` (its names in order) in the first folder holding one;
    a FOON file stands for its own folder."""
    for raw in folders:
        p = Path(raw)
        folder = p if p.is_dir() else p.parent
        for name in SIDE_TABLES[kind]:
            candidate = folder / name
            if candidate.is_file():
                return candidate
    return None
