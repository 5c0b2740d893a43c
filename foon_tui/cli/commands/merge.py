"""``foon merge``: merge subgraphs and universal FOONs into one universal FOON."""

from __future__ import annotations

import argparse
import sys

from ...errors import os_reason

EPILOG = """\
examples:
  foon merge subgraphs/ -o universal.txt
  foon merge universal.txt new-recipe.txt -o universal.txt     add one file to a universal FOON
  foon merge subgraphs/ --format indexed -o universal-indexed.txt
  foon merge subgraphs/ --format json -o universal.json

The output does not depend on the order of the inputs, and merging it again
changes nothing. Each unit is preceded by '# Provenance:' lines naming every
file and line it was read from.
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(
        sub,
        "merge",
        help="merge subgraphs into a universal FOON",
        description="Merge subgraph files, folders and universal FOONs into one universal FOON, "
        "without duplicate units.",
        epilog=EPILOG,
    )
    p.add_argument("paths", nargs="+", metavar="PATH", help="FOON files or folders")
    p.add_argument("-o", "--output", metavar="OUT", help="file to write (default: stdout)")
    p.add_argument(
        "--format",
        choices=("unindexed", "indexed", "json"),
        default="unindexed",
        help="output dialect (default: unindexed, like a universal FOON)",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="do not print the statistics")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ...atomic import write_atomic
    from ...merge import merge_paths, merged_subgraph

    result = merge_paths(args.paths)
    if result.missing:
        for path in result.missing:
            print(f"{path}: no such file or folder", file=sys.stderr)
        return 2
    if not result.results:
        print("no FOON files found in the given paths (expected .txt or .foon files)",
              file=sys.stderr)
        return 2
    unreadable = [r for r in result.results if any(d.code == "FOON100" for d in r.diagnostics)]
    for r in unreadable:
        print(r.diagnostics[0], file=sys.stderr)
    if unreadable:
        return 2
    dialect = "indexed" if args.format == "indexed" else "unindexed"
    sub = merged_subgraph(result.index, dialect)
    if args.format == "json":
        from ...jsonform import to_json

        text = to_json(sub)
    else:
        from ...write import write_text

        text = write_text(sub)
    if args.output and args.output != "-":
        try:
            write_atomic(args.output, text.encode("utf-8"))
        except OSError as exc:
            print(f"{args.output}: cannot write: {os_reason(exc)}",
                  file=sys.stderr)
            return 2
    else:
        sys.stdout.write(text)
    if not args.quiet:
        for line in result.stats.lines():
            print(line, file=sys.stderr)
        bad = result.stats.files_with_errors
        if bad:
            print(f"note: {bad} file(s) have errors; their readable units were merged. "
                  "Run 'foon validate' on the inputs to see them.", file=sys.stderr)
    return 0
