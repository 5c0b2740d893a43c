"""What is a FOON file and what is a side table: the one place that decides.

FOON files are ``*.txt``, ``*.foon`` and ``*.foon.json``. Side tables live beside them
under conventional names (``motion.txt``, ``utensils.txt``, ``kitchen.json``) or as the
bundled defaults (``data/default-*``); they are never read as FOON files. Every caller
(folder expansion, the workspace, the validator, the search's table lookup, the hook)
asks this module.
"""

from __future__ import annotations

from pathlib import PurePath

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


def has_foon_suffix(name: str | PurePath) -> bool:
    return PurePath(name).name.lower().endswith(FOON_SUFFIXES)


def is_foon_name(name: str | PurePath) -> bool:
    """Whether a file found in a folder is taken as a FOON file (by name alone)."""
    n = PurePath(name).name
    return not n.startswith(".") and has_foon_suffix(n) and not is_side_table(n)


def is_json_form(name: str | PurePath) -> bool:
    return PurePath(name).name.lower().endswith(".foon.json")
