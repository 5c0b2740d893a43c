"""The pre-commit hook: ``foon validate`` on the FOON files among those pre-commit passes.

``.pre-commit-hooks.yaml`` passes every ``.txt``, ``.foon`` and ``.foon.json`` file
(:func:`foon_tui.paths.hook_files_pattern`), wherever it lives, and this entry decides
(:func:`checked`): ``.foon`` and ``.foon.json`` files are FOON by name, a known side
table (``motion.txt``, ``utensils.txt``, ...) is skipped by name, and any other ``.txt``
is FOON when its content is (:func:`foon_tui.paths.looks_like_foon`). So a FOON file is
never skipped for living in the wrong folder.

It runs ``python -m foon_tui.cli.hook [ARGS] FILES...``; ARGS are options of
``foon validate`` (e.g. ``--strict``, ``--universal PATH``) given with ``args:`` in the
user's ``.pre-commit-config.yaml``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from ..paths import SIDE_TABLE_NAMES, foon_suffix, looks_like_foon

# Options of `foon validate` that take a value, so that value is not taken for a file.
_WITH_VALUE = frozenset({"--format", "--universal", "--motions", "--select", "--ignore"})


def split_args(args: Sequence[str]) -> tuple[list[str], list[str]]:
    """``args`` as (options with their values, files)."""
    options: list[str] = []
    files: list[str] = []
    skip = only_files = False
    for a in args:
        if skip:
            options.append(a)
            skip = False
        elif only_files or not a.startswith("-") or a == "-":
            files.append(a)
        elif a == "--":
            only_files = True
        else:
            options.append(a)
            skip = a in _WITH_VALUE
    return options, files


def files_of(args: Sequence[str]) -> list[str]:
    """The file arguments among ``args`` (everything that is not an option or its value)."""
    return split_args(args)[1]


def checked(path: str) -> bool:
    """Whether the hook validates ``path``: FOON by suffix, else by content; side tables never.

    A file that cannot be read is checked, so that ``foon validate`` reports it."""
    suffix = foon_suffix(path)
    if suffix is None or Path(path).name.lower() in SIDE_TABLE_NAMES:
        return False
    if suffix != ".txt":
        return True
    try:
        data = Path(path).read_bytes()
    except OSError:
        return True
    return looks_like_foon(data)


def main(argv: Sequence[str] | None = None) -> int:
    """Validate the FOON files among those given; 0 when there is none to check."""
    from .dispatch import main as cli_main

    options, files = split_args(sys.argv[1:] if argv is None else argv)
    kept: list[str] = []
    skipped: list[str] = []
    for f in files:
        (kept if checked(f) else skipped).append(f)
    if skipped:  # pre-commit shows this with --verbose or when the hook fails
        print(f"not FOON, not checked: {', '.join(skipped)}", file=sys.stderr)
    if not kept:
        return 0
    return cli_main(["validate", *options, "--", *kept])


if __name__ == "__main__":
    sys.exit(main())
