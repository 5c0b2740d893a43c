"""``foon validate``: check FOON files and report problems with file, line and column."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ...errors import os_reason
from ..options import add_paths

EPILOG = """\
examples:
  foon validate recipe.txt                      check one file
  foon validate subgraphs/                      check every FOON file in a folder
  foon validate subgraphs/ --strict             warnings fail too (exit 1)
  foon validate subgraphs/ --universal universal/FOON.txt
                                                also check labels against a universal FOON
  foon validate new.txt --motions motion.txt    check motions against a success-rate table
  foon validate subgraphs/ --select time,FOON205 --format json
  foon validate subgraphs/ --ignore FOON404 --format github   annotations in GitHub Actions

Each problem is printed as 'path:line:col: CODE message', then a summary line.
Codes: FOON1xx syntax, 2xx structure, 3xx vocabulary, 4xx time, 5xx consistency.
Warnings: {warnings};
every other code is an error.
Vocabulary checks run against --universal (with utensils.txt and kitchen.json
beside it) and --motions; without --motions a motion.txt beside a file, or
beside the universal FOON, is used.

exit status: 0 no errors, 1 errors found (or warnings with --strict),
2 usage error or a file that cannot be read.
"""

class _UsageError(Exception):
    """A problem with the options, reported as a message and exit status 2."""


def register(sub: argparse._SubParsersAction) -> None:
    from ...diagnostics import CODES, Severity
    from ..dispatch import add_command

    warnings = ", ".join(c for c, info in CODES.items() if info.severity is Severity.WARNING)
    p = add_command(sub, "validate",
                    help="check FOON files for syntax, structure, time and vocabulary problems",
                    description="Check FOON subgraph or universal files, and folders of them, for\n"
                    "syntax, structure, time, vocabulary and id problems.",
                    epilog=EPILOG.format(warnings=warnings))
    add_paths(p)
    p.add_argument("--format", choices=("text", "json", "github"), default="text",
                   help="output format (default: text)")
    p.add_argument("--strict", action="store_true", help="exit 1 on warnings too")
    p.add_argument("--universal", metavar="PATH",
                   help="universal FOON (file or folder) whose labels are the known vocabulary")
    p.add_argument("--motions", metavar="FILE",
                   help="motion success-rate table (label<TAB>rate) for FOON301")
    p.add_argument("--select", action="append", metavar="CODES",
                   help="only these codes, prefixes or groups, comma-separated (e.g. FOON4,syntax)")
    p.add_argument("--ignore", action="append", metavar="CODES",
                   help="leave out these codes, prefixes or groups, comma-separated")
    p.add_argument("-q", "--quiet", action="store_true",
                   help="print the problems only, without the summary line")
    p.set_defaults(func=run)


def _shown(path: Path | str) -> str:
    """A path that can always be printed (file names need not be valid UTF-8)."""
    return str(path).encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")


def _write(stream, text: str) -> None:
    try:
        stream.write(text)
    except UnicodeEncodeError:  # a terminal that is not UTF-8
        enc = getattr(stream, "encoding", None) or "ascii"
        stream.write(text.encode(enc, "backslashreplace").decode(enc))
    stream.flush()


def _fail(message: str) -> int:
    _write(sys.stderr, f"foon validate: {message}\n")
    return 2


class _Contexts:
    """The validation context of each file: the universal vocabulary plus the rate table
    that applies in its folder. Built once per folder."""

    def __init__(self, vocabulary, rates, universal_dir: Path | None) -> None:
        self.vocabulary = vocabulary  # ValidationContext or None
        self.rates = rates  # from --motions, for every file
        self.universal_dir = universal_dir
        self._by_dir: dict[Path, object] = {}

    def _beside(self, folder: Path | None):
        from ...paths import table_beside
        from ...tables import load_motion_rates

        table = table_beside([folder], "motions") if folder is not None else None
        return load_motion_rates(table) if table is not None else None

    def for_file(self, path: Path):
        from ...validate import ValidationContext

        folder = path.parent
        if folder in self._by_dir:
            return self._by_dir[folder]
        rates = self.rates or self._beside(folder) or self._beside(self.universal_dir)
        if self.vocabulary is not None:
            ctx = self.vocabulary.with_rates(rates)
        else:
            ctx = ValidationContext(rates=rates) if rates is not None else None
        self._by_dir[folder] = ctx
        return ctx


def _universal(path_text: str):
    """(ValidationContext, folder) for ``--universal``."""
    from ...files import load
    from ...paths import table_beside
    from ...tables import known_objects, load_object_list, load_utensils
    from ...validate import ValidationContext

    path = Path(path_text)
    index, results, missing = load([path])
    if missing:
        raise _UsageError(f"--universal {_shown(path_text)}: no such file or folder")
    for r in results:
        for d in r.diagnostics:
            if d.code == "FOON100":
                raise _UsageError(str(d))
    if not len(index):
        raise _UsageError(f"--universal {_shown(path_text)}: no functional units found "
                         "(expected a FOON file such as universal/FOON.txt)")
    folder = path if path.is_dir() else path.parent
    utensils, kitchen = table_beside([folder], "utensils"), table_beside([folder], "kitchen")
    objects = known_objects(load_utensils(utensils) if utensils else (),
                            load_object_list(kitchen) if kitchen else ())
    return ValidationContext.from_index(index, objects=objects), folder


def run(args: argparse.Namespace) -> int:
    from ...files import expand_paths
    from ...parse import read_file
    from ...tables import TableError, load_motion_rates
    from ...validate import WorkspaceIds, id_table, validate
    from ..report import SelectionError, exit_code, parse_selection, render, select

    try:
        selected = parse_selection(args.select)
        ignored = parse_selection(args.ignore)
    except SelectionError as exc:
        return _fail(str(exc))
    try:
        files, missing = expand_paths(args.paths)
        for m in missing:
            _write(sys.stderr, f"{_shown(m)}: no such file or folder\n")
        if missing:
            return 2
        files = [f for f in dict.fromkeys(files)]
        if not files:
            return _fail("no FOON files found in "
                         + ", ".join(_shown(p) for p in args.paths)
                         + " (expected .txt, .foon or .foon.json files)")
        rates = load_motion_rates(args.motions) if args.motions else None
        vocabulary, universal_dir = _universal(args.universal) if args.universal \
            else (None, None)
        contexts = _Contexts(vocabulary, rates, universal_dir)
        diags = []
        unreadable = False
        # A folder is a workspace: ids that differ across its files (FOON503/504). Files
        # named one by one (the hook's staged files, any subset) are each their own.
        ids = WorkspaceIds() if len(files) > 1 and any(Path(p).is_dir() for p in args.paths) \
            else None
        for f in files:
            result = read_file(f, _shown(f))
            if any(d.code == "FOON100" for d in result.diagnostics):
                unreadable = True
            diags.extend(validate(result, contexts.for_file(f)))
            if ids is not None:
                diags.extend(ids.check(result))
                ids.add(result.path, id_table(result.subgraph))
    except TableError as exc:
        return _fail(str(exc))
    except _UsageError as exc:
        return _fail(str(exc))
    except OSError as exc:  # e.g. a folder that vanishes or cannot be listed mid-walk
        where = _shown(exc.filename) if exc.filename else "a path"
        return _fail(f"{where}: {os_reason(exc)}")
    diags = select(diags, selected, ignored)
    _write(sys.stdout, render(diags, len(files), args.format, quiet=args.quiet))
    if unreadable:
        return 2
    return exit_code(diags, strict=args.strict)
