"""``foon search``: retrieve a task tree for one goal from a universal FOON."""

from __future__ import annotations

import argparse
import sys

EPILOG = """\
examples:
  foon search --foon universal/FOON.txt --goal "whipped cream" --state whipped \\
      --state creamy --container "mixing bowl" --algorithm ids
  foon search --foon universal/ --goal-json universal/goal_nodes.json#0 --format json
  foon search --foon universal/ --goal-json goal_nodes.json#macaroni --algorithm gbfs-inputs
  foon search --foon universal/ --goal-json '{"label": "ice", "states": ["crushed", "frozen"],
      "ingredients": [], "container": "drinking glass"}' --format foon > tree.txt

algorithms:
  bfs            the first producer of each object, breadth first
  ids            iterative deepening: the shallowest tree (fewest units on its longest chain)
  gbfs-success   the producer whose motion has the highest success rate
  gbfs-inputs    the producer with the fewest inputs (a bowl of salt and pepper counts 2)

Objects match by label, plain states, ingredients and container (see 'identity' in the
README). With --goal alone the label must name one object; otherwise the error lists the
candidates with the flags that pick each. --kitchen, --utensils and --motions default to
kitchen.json, utensils.txt and motion.txt beside the FOON, then to the bundled data/default-* tables.

exit codes: 0 found, 1 not found (the missing items are listed), 2 bad input.
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ...search import ALGORITHMS
    from ..dispatch import add_command

    p = add_command(
        sub,
        "search",
        help="retrieve a task tree for a goal",
        description="Search a universal FOON backwards from a goal object for a task tree "
        "the kitchen can make.",
        epilog=EPILOG,
    )
    add_table_options(p)
    goal = p.add_argument_group("goal (give --goal or --goal-json)")
    goal.add_argument("--goal", metavar="LABEL", help="the goal object's label")
    goal.add_argument("--state", action="append", default=[], metavar="S",
                      help="a plain state of the goal (repeat for several)")
    goal.add_argument("--ingredient", action="append", default=[], metavar="I",
                      help="an ingredient of the goal (repeat for several)")
    goal.add_argument("--container", metavar="C", help="the goal's container")
    goal.add_argument("--goal-json", metavar="JSON",
                      help="a goal as a JSON object, or FILE, FILE#INDEX (from 0) or FILE#LABEL "
                      "for a file holding one goal or a goal list such as goal_nodes.json")
    p.add_argument("--algorithm", choices=ALGORITHMS, default="bfs",
                   help="retrieval algorithm (default: bfs)")
    p.add_argument("--format", choices=("text", "json", "foon"), default="text",
                   help="text: numbered steps and figures; json: the result as JSON; "
                   "foon: the tree as a FOON file (default: text)")
    p.set_defaults(func=run)


def add_table_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--foon", action="append", required=True, metavar="PATH",
                   help="universal FOON file or folder (repeat for several)")
    p.add_argument("--kitchen", metavar="K.json", help="kitchen object list")
    p.add_argument("--utensils", metavar="U.txt", help="utensil labels, one per line")
    p.add_argument("--motions", metavar="M.txt", help="motion success rates, label<TAB>rate")


class InputError(Exception):
    """Bad input: the message is printed as it is and the exit code is 2."""


def load_inputs(args: argparse.Namespace):
    """(PreparedFoon, Tables, parse results) for --foon/--kitchen/--utensils/--motions."""
    from ...files import load
    from ...search.inputs import MissingTable, load_tables, resolve_tables
    from ...search.prepared import PreparedFoon
    from ...tables import TableError

    index, results, missing = load(args.foon)
    if missing:
        raise InputError("\n".join(f"{m}:1:1: no such file or folder (--foon)" for m in missing))
    if not results:
        raise InputError(f"{', '.join(args.foon)}: no FOON files found (expected .txt or .foon)")
    for r in results:
        errors = [d for d in r.diagnostics if d.is_error]
        if errors:
            print(f"warning: {errors[0]} (and {len(errors) - 1} more errors in this file); "
                  "searching what could be read; run 'foon validate' for all",
                  file=sys.stderr)
    try:
        tables = load_tables(resolve_tables(args.foon, args.kitchen, args.utensils,
                                            args.motions))
    except (MissingTable, TableError) as exc:
        raise InputError(str(exc)) from None
    return PreparedFoon(index), tables, results


def dialect_of(results) -> str:
    dialects = {r.subgraph.dialect for r in results if r.subgraph.units}
    return dialects.pop() if len(dialects) == 1 else "unindexed"


def run(args: argparse.Namespace) -> int:
    if bool(args.goal) == bool(args.goal_json):
        print("foon search: give the goal with --goal LABEL [--state S ...] or with "
              "--goal-json JSON (one of them)", file=sys.stderr)
        return 2
    if args.goal_json and (args.state or args.ingredient or args.container):
        print("foon search: --state, --ingredient and --container go with --goal, "
              "not with --goal-json", file=sys.stderr)
        return 2
    from ...search import Kitchen, search
    from ...search.goals import GoalError, read_goal_json, resolve, resolve_item
    from ...tables import TableError

    try:
        prepared, tables, results = load_inputs(args)
        if args.goal_json:
            goal = resolve_item(prepared, read_goal_json(args.goal_json))
        else:
            goal = resolve(prepared, args.goal, args.state, args.ingredient, args.container)
    except (InputError, GoalError, TableError) as exc:
        print(f"foon search: {exc}" if isinstance(exc, GoalError) else str(exc),
              file=sys.stderr)
        return 2
    result = search(prepared, goal, Kitchen(tables.kitchen), tables.utensils, tables.rates,
                    args.algorithm)
    files = [f"foon: {', '.join(args.foon)}", *tables.paths.describe()]
    if args.format == "json":
        import json

        for line in files:
            print(line, file=sys.stderr)
        sys.stdout.write(json.dumps(result.to_json(), indent=2) + "\n")
    elif args.format == "foon":
        from ...search.render import to_subgraph
        from ...write import write_text

        sys.stdout.write(write_text(to_subgraph(result, dialect_of(results), files)))
    else:
        from ...search.render import print_rich, to_text

        if sys.stdout.isatty():
            print_rich(result, files)
        else:
            sys.stdout.write(to_text(result, files))
    return 0 if result.found else 1
