"""``foon compare``: unit counts and success rates of retrieval algorithms over many goals."""

from __future__ import annotations

import argparse
import sys
from typing import NamedTuple

from ..options import (
    InputError,
    add_algorithm,
    add_inputs_count,
    add_optimal_options,
    add_table_options,
    load_inputs,
)

EPILOG = """\
examples:
  foon compare --foon universal/ --goals universal/goal_nodes.json
  foon compare --foon universal/FOON.txt --goals goals.json --algorithm bfs ids --format csv
  foon compare --foon universal/ --goals universal/goal_nodes.json --format json > table.json

Prints two tables, goal x algorithm: the number of units in each task tree and the
average success rate of its motions. A goal an algorithm cannot make shows 'not found';
a tree that is found but cannot run (it has a cycle) is marked ✗ (csv and json: the
'executable' rows and fields). The 'optimal' column is proved best (else its gap is
shown). The last row totals each column's unit counts over the goals that have an
executable tree; a total that counts trees marked ✗, or lacks goals its algorithm did not
find, says how many. --kitchen, --utensils and --motions default as for 'foon search'.

exit codes: 0 every goal found by every algorithm, 1 some not found, 2 bad input.
"""

NOT_FOUND = "not found"
NOT_EXECUTABLE = "✗"


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "compare", help="compare retrieval algorithms over a list of goals",
                    description="Run retrieval algorithms on every goal of a goal list and "
                    "tabulate the task trees' unit counts and average success rates.",
                    epilog=EPILOG)
    p.add_argument("--goals", required=True, metavar="GOALS.json",
                   help="goal list in the format of goal_nodes.json")
    add_table_options(p)
    add_algorithm(p, several=True)
    p.add_argument("--format", choices=("markdown", "csv", "json"), default="markdown",
                   help="output format (default: markdown)")
    add_optimal_options(p, what="the optimal column", objective="units",
                        time_limit="per goal, for the optimal column (default: 10)")
    add_inputs_count(p, "ingredients", "gbfs-inputs: count ingredients one by one (default, "
                     "the paper's Table 2) or input objects")
    p.set_defaults(func=run)


def _names(goals) -> list[str]:
    """Row names: labels, numbered when a label repeats."""
    from collections import Counter

    counts = Counter(g.label for g in goals)
    seen: Counter[str] = Counter()
    out = []
    for g in goals:
        seen[g.label] += 1
        out.append(g.label if counts[g.label] == 1 else f"{g.label} #{seen[g.label]}")
    return out


class _Progress:
    """A rich progress bar on stderr, shown only on a terminal once a run takes a while."""

    AFTER = 0.5  # seconds before the bar appears

    def __init__(self, total: int) -> None:
        import time

        self.total, self.done, self.clock = total, 0, time.perf_counter
        self.started = self.clock()
        self.bar = None
        self.task = None
        self.enabled = sys.stderr.isatty()

    def advance(self, n: int = 1) -> None:
        self.done += n
        if self.bar is None and self.enabled and self.done < self.total and (
                self.clock() - self.started > self.AFTER):
            from rich.console import Console
            from rich.progress import Progress

            self.bar = Progress(console=Console(stderr=True), transient=True)
            self.bar.start()
            self.task = self.bar.add_task("searching", total=self.total, completed=self.done)
        elif self.bar is not None:
            self.bar.update(self.task, completed=self.done)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


def run(args: argparse.Namespace) -> int:
    from ...search import ALGORITHMS, Kitchen, makeable, search
    from ...search.goals import GoalError, resolve_item
    from ...tables import TableError, load_object_list

    algorithms = list(dict.fromkeys(args.algorithm or ALGORITHMS))
    try:
        prepared, tables, _ = load_inputs(args)
        goals = load_object_list(args.goals)
    except (InputError, TableError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    if not goals:
        print(f"{args.goals}:1:1: the goal list is empty", file=sys.stderr)
        return 2
    names = _names(goals)
    kitchen = Kitchen(tables.kitchen)
    utensils = frozenset(tables.utensils)
    rows: list[Row] = []
    bad = 0
    progress = _Progress(len(goals) * len(algorithms))
    try:
        for name, item in zip(names, goals):
            try:
                ident = resolve_item(prepared, item)
            except GoalError as exc:
                print(f"{args.goals}: goal {name!r}: {exc}", file=sys.stderr)
                bad += 1
                rows.append(Row(name, item, {}, False))
                progress.advance(len(algorithms))
                continue
            results = {}
            for alg in algorithms:
                results[alg] = search(prepared, ident, kitchen, utensils, tables.rates, alg,
                                      objective=args.objective, time_limit=args.time_limit,
                                      inputs_count=args.inputs_count)
                progress.advance()
            rows.append(Row(name, item, results, makeable(prepared, ident, kitchen, utensils)))
    finally:
        progress.stop()
    if args.format == "json":
        text = _json(rows, algorithms)
    elif args.format == "csv":
        text = _csv(rows, algorithms)
    else:
        text = _markdown(rows, algorithms)
    for line in tables.paths.describe():
        print(line, file=sys.stderr)
    sys.stdout.write(text)
    if bad:
        return 2
    return 0 if all(r.found for row in rows for r in row.results.values()) else 1


class Row(NamedTuple):
    name: str
    item: object
    results: dict  # algorithm -> SearchResult
    makeable: bool  # the goal has an executable tree


class Total(NamedTuple):
    units: int
    goals: int  # goals with an executable tree
    not_executable: int  # counted trees that cannot run
    not_found: int  # of those goals, how many the algorithm did not find

    def cell(self) -> str:
        notes = []
        if self.not_executable:
            notes.append(f"{self.not_executable} {NOT_EXECUTABLE}")
        if self.not_found:
            notes.append(f"{self.not_found} {NOT_FOUND}")
        return f"{self.units} ({', '.join(notes)})" if notes else str(self.units)


def totals(rows: list[Row], algorithms) -> dict[str, Total]:
    """Per algorithm, its unit counts summed over the goals that have an executable tree."""
    out = {}
    makeable = [row for row in rows if row.makeable]
    for alg in algorithms:
        found = [row.results[alg] for row in makeable if row.results[alg].found]
        out[alg] = Total(sum(r.unit_count for r in found), len(makeable),
                         sum(not r.executable for r in found), len(makeable) - len(found))
    return out


def _count_cell(r, marks: bool) -> str:
    text = str(r.unit_count)
    if not marks:
        return text
    if not r.executable:
        return f"{text} {NOT_EXECUTABLE}"
    if r.optimal is False:
        gap = "?" if r.gap is None else f"{r.gap:.0%}"
        return f"{text} (gap {gap})"
    return text


def _cells(rows, algorithms, figure: str, marks: bool = True) -> list[list[str]]:
    out = []
    for name, _, results, _ in rows:
        cells = [name]
        for alg in algorithms:
            r = results.get(alg)
            if r is None:
                cells.append("unknown goal")
            elif not r.found:
                cells.append(NOT_FOUND)
            elif figure == "unit_count":
                cells.append(_count_cell(r, marks))
            elif figure == "executable":
                cells.append("yes" if r.executable else "no")
            else:
                v = r.average_success_rate
                cells.append("n/a" if v is None else f"{v:.4f}")
        out.append(cells)
    return out


def _total_name(rows) -> str:
    n = sum(row.makeable for row in rows)
    return f"total ({n} goal{'s' * (n != 1)} with an executable tree)"


def _markdown(rows, algorithms) -> str:
    def table(cells: list[list[str]]) -> list[str]:
        head = ["goal", *algorithms]
        widths = [max(len(r[i]) for r in [head, *cells]) for i in range(len(head))]

        def line(r: list[str]) -> str:
            return "| " + " | ".join(
                c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))
            ) + " |"

        sep = "|" + "|".join(("-" * (w + 1) + ":") if i else ("-" * (w + 2))
                             for i, w in enumerate(widths)) + "|"
        return [line(head), sep, *(line(r) for r in cells)]

    tot = totals(rows, algorithms)
    counts = _cells(rows, algorithms, "unit_count")
    counts.append([_total_name(rows), *(tot[a].cell() for a in algorithms)])
    out = ["## Unit counts", "", *table(counts), ""]
    if any(not r.executable for row in rows for r in row.results.values() if r.found):
        out += [(f"{NOT_EXECUTABLE}: found, but not executable (the tree has a cycle: some "
                 "unit needs what it or a later unit makes)"), ""]
    out += ["## Average success rate", "", *table(_cells(rows, algorithms, "rate")), ""]
    unknown = sorted({m for row in rows for r in row.results.values() for m in r.unknown_motions})
    if unknown:
        out += [f"Motions without a rate (left out of the averages): {', '.join(unknown)}", ""]
    return "\n".join(out)


def _csv(rows, algorithms) -> str:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["table", "goal", *algorithms])
    for cells in _cells(rows, algorithms, "unit_count", marks=False):
        w.writerow(["unit_count", *cells])
    tot = totals(rows, algorithms)
    w.writerow(["unit_count", "total", *(tot[a].units for a in algorithms)])
    for table, figure in (("executable", "executable"), ("average_success_rate", "rate")):
        for cells in _cells(rows, algorithms, figure):
            w.writerow([table, *cells])
    return buf.getvalue()


def _json(rows, algorithms) -> str:
    import json

    out: dict = {"algorithms": algorithms, "goals": []}
    for name, item, results, can in rows:
        out["goals"].append({
            "name": name,
            "goal": item.model_dump(mode="json"),
            "makeable": can,
            "results": {alg: None if (r := results.get(alg)) is None else {
                "found": r.found, "executable": r.executable, "unit_count": r.unit_count,
                "depth": r.depth, "average_success_rate": r.average_success_rate,
                "expanded": r.expanded, "optimal": r.optimal, "gap": r.gap,
                "seconds": r.seconds,
            } for alg in algorithms},
        })
    out["totals"] = {alg: t._asdict() for alg, t in totals(rows, algorithms).items()}
    return json.dumps(out, indent=2) + "\n"
