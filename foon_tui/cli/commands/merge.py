"""``foon merge``: merge subgraphs and universal FOONs into one universal FOON."""

from __future__ import annotations

import argparse
import sys

from ...errors import FoonError, os_reason
from ..options import add_paths

EPILOG = """\
examples:
  foon merge subgraphs/ -o universal.txt
  foon merge universal.txt new-recipe.txt -o universal.txt     add one file to a universal FOON
  foon merge subgraphs/ --format indexed -o universal-indexed.txt
  foon merge subgraphs/ --format json -o universal.json

  foon merge subgraphs/ --skip-invalid -o universal.txt    leave out units with errors

The output does not depend on the order of the inputs, and merging it again
changes nothing. Each unit is preceded by '# Provenance:' lines naming every
file and line it was read from.

Inputs with errors are refused (exit 1, the errors listed), so that the output
always passes 'foon validate'; --skip-invalid merges them without the units that
hold an error, and lists those. OUT must be a regular file or a new path; a
symlink is followed and its target replaced atomically.

exit codes: 0 merged, 1 inputs have errors, 2 bad input or cannot write.
"""

SHOWN = 50  # errors listed before '... and N more'


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "merge", help="merge subgraphs into a universal FOON",
                    description="Merge subgraph files, folders and universal FOONs into one "
                    "universal FOON, without duplicate units.",
                    epilog=EPILOG)
    add_paths(p, output="file to write (default: stdout)")
    p.add_argument(
        "--format",
        choices=("unindexed", "indexed", "json"),
        default="unindexed",
        help="output dialect (default: unindexed, like a universal FOON)",
    )
    p.add_argument("--skip-invalid", action="store_true",
                   help="leave out the units that have errors (listed on stderr) instead "
                   "of refusing the merge")
    p.add_argument("-q", "--quiet", action="store_true", help="do not print the statistics")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ...atomic import write_atomic
    from ...merge import merge_paths, merged_subgraph
    from ..dispatch import keep_until_exit

    result = merge_paths(args.paths, skip_invalid=args.skip_invalid)
    keep_until_exit(result)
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
    if result.errors and not args.skip_invalid:
        found = [d for diags in result.errors.values() for d in diags]
        for d in found[:SHOWN]:
            print(d, file=sys.stderr)
        if len(found) > SHOWN:
            print(f"... and {len(found) - SHOWN} more", file=sys.stderr)
        print(f"foon merge: {len(found)} error(s) in {len(result.errors)} input file(s); "
              "nothing written. Fix them, or pass --skip-invalid to leave out the units "
              "that have them.", file=sys.stderr)
        return 1
    for path, line, why in result.skipped:
        print(f"{path}:{line}: left out this unit (--skip-invalid): {why.code} {why.message}",
              file=sys.stderr)
    dialect = "indexed" if args.format == "indexed" else "unindexed"
    sub = merged_subgraph(result.index, dialect)
    keep_until_exit(sub)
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
            reason = exc.message if isinstance(exc, FoonError) else os_reason(exc)
            print(f"{args.output}: cannot write: {reason}",
                  file=sys.stderr)
            return 2
    else:
        sys.stdout.write(text)
    if not args.quiet:
        for line in result.stats.lines():
            print(line, file=sys.stderr)
    return 0
