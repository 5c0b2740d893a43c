"""The arguments several commands share, and loading what they name.

The FOON paths and ``-o``; the tables (``--foon``, ``--kitchen``, ``--utensils``,
``--motions``) and their loading, with one-line errors (:class:`InputError`, exit 2);
the goal flags; the optimal search's flags; the argument types. Nothing heavy is
imported until a command runs.
"""

from __future__ import annotations

import argparse
import sys


def positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


def whole_number(text: str) -> int:
    """A count from 1."""
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number from 1, got {text!r}")
    return int(text)


def add_paths(p: argparse.ArgumentParser, output: str | None = None) -> None:
    """The FOON files or folders a command reads; with ``output`` (its help), ``-o``."""
    p.add_argument("paths", nargs="+", metavar="PATH", help="FOON files or folders")
    if output is not None:
        p.add_argument("-o", "--output", metavar="OUT", help=output)


def add_table_options(p: argparse.ArgumentParser, *, foon: bool = True,
                      kitchen: str = "kitchen object list") -> None:
    """--kitchen, --utensils, --motions; with ``foon``, the FOONs to search (--foon,
    required) and --no-cache."""
    if foon:
        p.add_argument("--foon", action="append", required=True, metavar="PATH",
                       help="universal FOON file or folder (repeat for several)")
    p.add_argument("--kitchen", metavar="K.json", help=kitchen)
    p.add_argument("--utensils", metavar="U.txt", help="utensil labels, one per line")
    p.add_argument("--motions", metavar="M.txt", help="motion success rates, label<TAB>rate")
    if foon:
        p.add_argument("--no-cache", action="store_true",
                       help="parse the FOONs afresh, without the parse cache in "
                       "$XDG_CACHE_HOME/foon-tui ('foon cache clear' empties it)")


def add_algorithm(p: argparse.ArgumentParser, *, several: bool = False) -> None:
    """--algorithm: one (default bfs), or ``several`` to run side by side (default all)."""
    from ..search.names import ALGORITHMS

    if several:
        p.add_argument("--algorithm", nargs="+", action="extend", choices=ALGORITHMS,
                       metavar="ALG",
                       help=f"algorithms to run (default: all: {', '.join(ALGORITHMS)})")
    else:
        p.add_argument("--algorithm", choices=ALGORITHMS, default="bfs",
                       help="retrieval algorithm (default: bfs)")


def add_optimal_options(p, *, what: str, objective: str | None, time_limit: str) -> None:
    """--objective (what ``what`` is best at) and --time-limit (help ``time_limit``)."""
    from ..search.names import OBJECTIVES

    p.add_argument("--objective", choices=OBJECTIVES, default=objective,
                   help=f"what {what} is best at (default: units)")
    p.add_argument("--time-limit", type=positive_seconds, default=None, metavar="SECONDS",
                   help=time_limit)


def add_inputs_count(p: argparse.ArgumentParser, default: str | None, help: str) -> None:
    p.add_argument("--inputs-count", choices=("ingredients", "nodes"), default=default,
                   help=help)


def add_goal_options(p: argparse.ArgumentParser, title: str) -> None:
    goal = p.add_argument_group(title)
    goal.add_argument("--goal", metavar="LABEL", help="the goal object's label")
    goal.add_argument("--state", action="append", default=[], metavar="S",
                      help="a plain state of the goal (repeat for several)")
    goal.add_argument("--ingredient", action="append", default=[], metavar="I",
                      help="an ingredient of the goal (repeat for several)")
    goal.add_argument("--container", metavar="C", help="the goal's container")
    goal.add_argument("--goal-json", metavar="JSON",
                      help="a goal as a JSON object, or FILE, FILE#INDEX (from 0) or FILE#LABEL "
                      "for a file holding one goal or a goal list such as goal_nodes.json")


def goal_usage_error(args: argparse.Namespace, command: str, required: bool) -> str | None:
    """Why the goal flags do not fit together, or None."""
    if (required or args.goal_json) and bool(args.goal) == bool(args.goal_json):
        return (f"foon {command}: give the goal with --goal LABEL [--state S ...] or with "
                "--goal-json JSON (one of them)")
    if args.goal_json and (args.state or args.ingredient or args.container):
        return (f"foon {command}: --state, --ingredient and --container go with --goal, "
                "not with --goal-json")
    if not args.goal and not args.goal_json and (args.state or args.ingredient
                                                 or args.container):
        return f"foon {command}: --state, --ingredient and --container need --goal"
    return None


def goal_from_args(args: argparse.Namespace, prepared):
    """The goal identity the flags name; raises GoalError or TableError."""
    from ..search.goals import read_goal_json, resolve, resolve_item

    if args.goal_json:
        return resolve_item(prepared, read_goal_json(args.goal_json))
    return resolve(prepared, args.goal, args.state, args.ingredient, args.container)


class InputError(Exception):
    """Bad input: the message is printed as it is and the exit code is 2."""


def load_foons(paths, doing: str, flag: str = ""):
    """(index, parse results) of the FOON files under ``paths``; raises InputError when a
    path is missing or holds no FOON file, and warns of files with errors (``doing`` says
    what goes on with what could be read)."""
    from ..files import load
    from .dispatch import keep_until_exit

    index, results, missing = load(paths)
    keep_until_exit(index, results)
    check_loaded(paths, results, missing, doing, flag)
    return index, results


def check_loaded(paths, files, missing: list[str], doing: str, flag: str = "") -> None:
    """Raise InputError for missing paths, no FOON files or an unreadable file; warn of
    files with errors. ``files``: parse results or :class:`~foon_tui.cache.FileSummary`."""
    if missing:
        raise InputError("\n".join(f"{m}:1:1: no such file or folder{flag}" for m in missing))
    if not files:
        raise InputError(f"{', '.join(map(str, paths))}: no FOON files found "
                         "(expected .txt or .foon)")
    for r in files:
        unreadable = [d for d in r.diagnostics if d.code == "FOON100"]
        if unreadable:  # a FIFO, a device, a file over the limit: never half a FOON
            raise InputError(f"{unreadable[0]} (--foon)")
        errors = [d for d in r.diagnostics if d.is_error]
        if errors:
            print(f"warning: {errors[0]} (and {len(errors) - 1} more errors in this file); "
                  f"{doing} what could be read; run 'foon validate' for all", file=sys.stderr)


def load_inputs(args: argparse.Namespace):
    """(PreparedFoon, Tables, :class:`~foon_tui.cache.FileSummary` of each file) for
    --foon/--kitchen/--utensils/--motions, from the parse cache unless --no-cache."""
    from ..cache import load_search
    from ..search.inputs import MissingTable, load_tables, resolve_tables
    from ..tables import TableError
    from .dispatch import keep_until_exit

    prepared, files, missing = load_search(args.foon, use_cache=not args.no_cache)
    keep_until_exit(prepared)
    check_loaded(args.foon, files, missing, "searching", " (--foon)")
    try:
        tables = load_tables(resolve_tables(args.foon, args.kitchen, args.utensils,
                                            args.motions))
    except (MissingTable, TableError) as exc:
        raise InputError(str(exc)) from None
    return prepared, tables, files
