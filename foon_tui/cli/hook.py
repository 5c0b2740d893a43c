"""The pre-commit hook: ``foon validate`` on the files pre-commit passes.

``.pre-commit-hooks.yaml`` runs ``python -m foon_tui.cli.hook [ARGS] FILES...``; ARGS
are options of ``foon validate`` (e.g. ``--strict``, ``--universal PATH``) given
with ``args:`` in the user's ``.pre-commit-config.yaml``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

# Options of `foon validate` that take a value, so that value is not taken for a file.
_WITH_VALUE = frozenset({"--format", "--universal", "--motions", "--select", "--ignore"})


def files_of(args: Sequence[str]) -> list[str]:
    """The file arguments among ``args`` (everything that is not an option or its value)."""
    files: list[str] = []
    skip = False
    only_files = False
    for a in args:
        if skip:
            skip = False
        elif only_files or not a.startswith("-") or a == "-":
            files.append(a)
        elif a == "--":
            only_files = True
        elif a in _WITH_VALUE:
            skip = True
    return files


def main(argv: Sequence[str] | None = None) -> int:
    """Validate the given files; 0 when there is nothing to check."""
    from .dispatch import main as cli_main

    args = list(sys.argv[1:] if argv is None else argv)
    if not files_of(args):
        return 0
    return cli_main(["validate", *args])


if __name__ == "__main__":
    sys.exit(main())
