"""``foon export``: a FOON as a Graphviz picture, GraphML, node-link JSON or PDDL."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..options import (
    InputError,
    add_goal_options,
    add_paths,
    add_table_options,
    goal_from_args,
    goal_usage_error,
    load_foons,
)

FORMATS = ("dot", "svg", "png", "pdf", "graphml", "json-graph", "pddl")  # = export.FORMATS

EPILOG = """\
examples:
  foon export subgraphs/0001-whipped_cream.txt --to svg -o whipped.svg
  foon export subgraphs/ --to dot --clusters > all.dot     one box per source file
  foon export universal/FOON.txt --to graphml -o foon.graphml   for Gephi, Cytoscape, networkx
  foon export universal/FOON.txt --to json-graph -o foon.json   networkx node-link JSON
  foon export universal/FOON.txt --to pddl --goal-json universal/goal_nodes.json#2 \\
      --prune -o pddl/                  writes pddl/domain.pddl and pddl/problem.pddl

formats:
  dot          Graphviz source: objects as ellipses, motions as boxes, the goal in gold,
               moved objects with a double border and bold edges
  svg png pdf  the same drawn by Graphviz's dot program (install graphviz)
  graphml      every attribute (ids, states, ingredients, container, times, success rates,
               provenance); lists are JSON text
  json-graph   the same as networkx node-link JSON (lists kept as lists)
  pddl         a STRIPS domain (one action per unit) and problem (init: the kitchen; goal:
               --goal, or the objects marked '!'); --pddl-style objects for the
               in/on/under and is-<state> predicates

The goal (--goal or --goal-json) is highlighted in pictures and is the PDDL goal; without
it, objects marked '!' in the files are. --kitchen, --utensils and --motions default as
for 'foon search'.

exit codes: 0 written, 1 dot failed, 2 bad input.
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "export", help="export a FOON as dot/svg/png/pdf, GraphML, JSON or PDDL",
                    description="Write subgraph files, folders or universal FOONs as a Graphviz "
                    "drawing, GraphML, node-link JSON or a PDDL domain and problem.",
                    epilog=EPILOG)
    add_paths(p, output="file to write (pddl: a folder for domain.pddl and problem.pddl); "
              "default: stdout")
    p.add_argument("--to", required=True, choices=FORMATS, dest="to", help="output format")
    p.add_argument("--clusters", action="store_true",
                   help="dot/svg/png/pdf: one box per source file")
    p.add_argument("--pddl-style", choices=("availability", "objects"), default="availability",
                   help="pddl: one (available ?o) predicate per object identity (default), or "
                   "in/on/under and is-<state> predicates on object labels")
    p.add_argument("--prune", action="store_true",
                   help="pddl: keep only the units that can take part in making the goal")
    add_table_options(p, foon=False, kitchen="kitchen object list (pddl init)")
    add_goal_options(p, "goal (optional: highlighted, and the PDDL goal)")
    p.set_defaults(func=run)


def _fail(message: str) -> int:
    print(message, file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    problem = goal_usage_error(args, "export", required=False)
    if problem:
        return _fail(problem)
    from ...errors import FoonError
    from ...search.goals import GoalError
    from ...search.inputs import MissingTable, load_tables, resolve_tables
    from ...search.prepared import PreparedFoon
    from ...tables import TableError

    try:
        index, results = load_foons(args.paths, "exporting")
    except InputError as exc:
        return _fail(str(exc))
    units = index.units()
    try:
        tables = load_tables(resolve_tables(args.paths, args.kitchen, args.utensils,
                                            args.motions))
        goals = []
        if args.goal or args.goal_json:
            goals = [goal_from_args(args, PreparedFoon(units))]
        elif args.to == "pddl":
            from ...export.formats import marked_goals

            goals = marked_goals(units)
            if not goals:
                return _fail("foon export: --to pddl needs a goal: give --goal/--goal-json, "
                             "or mark the goal objects with '!' in the file")
    except (MissingTable, TableError) as exc:
        return _fail(str(exc))
    except GoalError as exc:
        return _fail(f"foon export: {exc}")
    title = ", ".join(Path(p).name for p in args.paths)
    try:
        return write(args.to, units, args.output, inputs=[r.path for r in results],
                     goals=goals, rates=tables.rates.rates, title=title,
                     clusters=args.clusters, kitchen=tables.kitchen,
                     utensils=tables.utensils, pddl_style=args.pddl_style, prune=args.prune)
    except FoonError as exc:
        print(f"foon export: {exc}", file=sys.stderr)
        return exc.exit_code


def write(fmt: str, units, output: str | None, *, inputs=(), **options) -> int:
    """Export and write to stdout or ``output``; raises FoonError (e.g. dot missing)."""
    from ...atomic import write_atomic
    from ...errors import os_reason
    from ...export.formats import export

    out = None if output in (None, "-") else Path(output)
    if out is not None:
        targets = [out / n for n in ("domain.pddl", "problem.pddl")] if fmt == "pddl" else [out]
        protected = {Path(i).resolve() for i in inputs}
        for t in targets:
            if t.resolve() in protected:
                return _fail(f"{t}: is one of the input files; choose another -o")
        if fmt == "pddl" and out.exists() and not out.is_dir():
            return _fail(f"{out}: not a folder (with --to pddl, -o names a folder for "
                         "domain.pddl and problem.pddl)")
        if fmt != "pddl" and out.is_dir():
            return _fail(f"{out}: is a folder; give a file name")
    result = export(units, fmt, **options)
    for note in result.notes:
        print(note, file=sys.stderr)
    if out is None:
        data = result.joined()
        if fmt in ("png", "pdf") and sys.stdout.isatty():
            return _fail(f"foon export: --to {fmt} is binary; give -o FILE or redirect stdout")
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return 0
    try:
        if fmt == "pddl":
            out.mkdir(parents=True, exist_ok=True)
            for name, data in result.files.items():
                write_atomic(out / name, data)
        else:
            write_atomic(out, result.data)
    except OSError as exc:
        return _fail(f"{out}: cannot write: {os_reason(exc)}")
    return 0


def export_tree(result, prepared, goal, tables, args) -> int:
    """``foon search --format dot|graphml|pddl``: the task tree's units."""
    from ...errors import FoonError

    index = prepared.index
    units = [u.model_copy(update={"provenance": index.provenance(u)}) if index is not None
             else u for u in result.functional_units]
    title = f"task tree: {result.goal.describe()} ({result.algorithm})"
    try:
        return write(args.format, units, args.output, inputs=args.foon, goals=[goal],
                     rates=tables.rates.rates, title=title, kitchen=tables.kitchen,
                     utensils=tables.utensils)
    except FoonError as exc:
        print(f"foon search: {exc}", file=sys.stderr)
        return exc.exit_code
