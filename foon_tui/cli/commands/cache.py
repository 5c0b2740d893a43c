"""``foon cache``: where the parse cache is, and emptying it."""

from __future__ import annotations

import argparse

EPILOG = """\
examples:
  foon cache clear        remove every cached parse
  foon cache path         print the cache folder

'foon search' and 'foon compare' keep the parse of their --foon files in this folder,
keyed by the files' contents; --no-cache skips it for one run.
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(
        sub,
        "cache",
        help="empty or locate the parse cache",
        description="The parse cache in $XDG_CACHE_HOME/foon-tui (default ~/.cache/foon-tui) "
        "holds the parsed --foon files of earlier searches, as JSON.",
        epilog=EPILOG,
    )
    p.add_argument("action", choices=("clear", "path"), help="clear: remove every entry; "
                   "path: print the folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ...cache import cache_dir, clear

    try:
        folder = cache_dir()
    except RuntimeError:
        print("foon cache: no home folder and no $XDG_CACHE_HOME: there is no cache")
        return 0
    if args.action == "path":
        print(folder)
        return 0
    n = clear()
    print(f"removed {n} cache file{'s' * (n != 1)} from {folder}")
    return 0
