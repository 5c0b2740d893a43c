"""``foon init``: create an annotation workspace."""

from __future__ import annotations

import argparse
import sys

from ...errors import os_reason

EPILOG = """\
examples:
  foon init my-workspace        create my-workspace/ with foon.toml and subgraphs/
  foon init .                   make the current folder a workspace
  foon init demo --demo         a workspace filled with the demo subgraphs
  foon init . --force           rewrite foon.toml with every setting documented
  foon init ws --universal ../foon-data/universal/FOON.txt
                                start from a base universal FOON (written into foon.toml)

Without --universal, foon init asks for a base universal FOON when run in a terminal
(Enter for none); when stdin is not a terminal it asks nothing and leaves universal = [].

A workspace holds subgraphs/ (the annotators' files), videos/, logs/, kitchens/
and foon.toml, whose comments document every setting and its default.
Then run: foon tui my-workspace
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "init", help="create an annotation workspace",
                    description="Create a workspace for 'foon tui': a documented foon.toml and the "
                    "subgraphs/, videos/, logs/ and kitchens/ folders. Existing files are kept.",
                    epilog=EPILOG)
    p.add_argument("dir", nargs="?", default=".", metavar="DIR",
                   help="folder to create or fill (default: the current folder)")
    p.add_argument("--demo", action="store_true",
                   help="also copy the demo subgraphs, kitchens and tables")
    p.add_argument("--force", action="store_true", help="rewrite an existing foon.toml")
    p.add_argument("--universal", metavar="PATH",
                   help="base universal FOON (a FOON file or a folder of them), checked and "
                   "written into foon.toml as given")
    p.set_defaults(func=run)


def _ask_universal() -> str | None:
    """Ask in the terminal for a base universal FOON until one reads, or none."""
    from pathlib import Path

    from ...annotate.workspace import universal_problem

    while True:
        try:
            given = input("Base universal FOON (a FOON file or folder; Enter for none): ").strip()
        except EOFError:
            print(file=sys.stderr)
            return None
        if not given:
            return None
        problem = universal_problem(Path(given).expanduser())
        if problem is None:
            return given
        print(f"foon init: {given}: {problem}; try again, or Enter for none", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from ...annotate.workspace import WorkspaceError, init_workspace

    universal = args.universal
    if universal is None and not args.demo and sys.stdin.isatty():
        universal = _ask_universal()
    try:
        created = init_workspace(args.dir, demo=args.demo, force=args.force,
                                 universal=universal)
    except WorkspaceError as exc:
        print(f"foon init: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"foon init: {exc.filename or args.dir}: {os_reason(exc)}",
              file=sys.stderr)
        return 2
    for path in created:
        print(f"created {path}{'/' if path.is_dir() else ''}")
    if universal is None and not args.demo:
        print("universal = [] in foon.toml: add a base universal FOON there (or run foon init "
              "--universal PATH --force) so the editor has words to complete")
    print(f"next: foon tui {args.dir}")
    return 0
