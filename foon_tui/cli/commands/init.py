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
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ...annotate.workspace import WorkspaceError, init_workspace

    try:
        created = init_workspace(args.dir, demo=args.demo, force=args.force)
    except WorkspaceError as exc:
        print(f"foon init: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"foon init: {exc.filename or args.dir}: {os_reason(exc)}",
              file=sys.stderr)
        return 2
    for path in created:
        print(f"created {path}{'/' if path.is_dir() else ''}")
    print(f"next: foon tui {args.dir}")
    return 0
