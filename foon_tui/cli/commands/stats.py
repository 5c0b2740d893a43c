"""``foon stats``: counts, frequencies with bar charts, time coverage, centrality."""

from __future__ import annotations

import argparse
import sys

from ..options import add_paths, whole_number

EPILOG = """\
examples:
  foon stats subgraphs/                         text with bar charts
  foon stats universal/FOON.txt --top 20 --no-centrality
  foon stats subgraphs/ --gap 5 --format json > stats.json
  foon stats subgraphs/ --format csv            one row per figure: section,item,metric,value

Time coverage is per file and per video (the '# Source:' header): the seconds the known
spans cover, gaps longer than --gap seconds and spans that overlap an earlier one.
Centrality is on the object projection (an object -> every output of every unit it is
an input of), computed with networkx. Dead ends are inputs no unit makes and no kitchen
holds (--kitchen may be repeated; default: kitchen.json beside the files, then the
bundled one). --motions defaults as for 'foon search'.

exit codes: 0 done, 2 bad input.
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "stats", help="statistics, frequencies, time coverage and centrality",
                    description="Count, chart and measure a set of FOON files: units, objects, "
                    "motions and states; time coverage of each video; object centrality; "
                    "motions without a success rate; dead ends.", epilog=EPILOG)
    add_paths(p)
    p.add_argument("--format", choices=("text", "json", "csv"), default="text",
                   help="text (bar charts), json or csv (default: text)")
    p.add_argument("--top", type=whole_number, default=10, metavar="N",
                   help="entries per frequency and centrality list (default: 10)")
    p.add_argument("--gap", type=_seconds, default=10.0, metavar="SECONDS",
                   help="report gaps in a video's coverage longer than this (default: 10)")
    p.add_argument("--kitchen", action="append", metavar="K.json",
                   help="kitchen object list for dead ends (repeat for several)")
    p.add_argument("--motions", metavar="M.txt", help="motion success rates, label<TAB>rate")
    p.add_argument("--no-centrality", action="store_true",
                   help="skip centrality (the slowest part on a large FOON)")
    p.set_defaults(func=run)


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0 <= value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected seconds (0 or more), got {text!r}")
    return value


def run(args: argparse.Namespace) -> int:
    from ...search.inputs import MissingTable, resolve_tables
    from ...stats import compute
    from ...tables import TableError, load_motion_rates, load_object_list
    from ..options import InputError, load_foons

    try:
        index, results = load_foons(args.paths, "counting")
        paths = resolve_tables(args.paths, args.kitchen[0] if args.kitchen else None, None,
                               args.motions)
        kitchens = [item for k in (args.kitchen or [paths.kitchen])
                    for item in load_object_list(k)]
        rates = load_motion_rates(paths.motions).rates
    except (InputError, MissingTable, TableError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    data = compute(index, results, rates=rates, kitchens=kitchens, gap=args.gap, top=args.top,
                   with_centrality=not args.no_centrality)
    data["tables"] = {"kitchens": [str(k) for k in (args.kitchen or [paths.kitchen])],
                      "motions": str(paths.motions)}
    if args.format == "json":
        import json

        sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False) + "\n")
    elif args.format == "csv":
        sys.stdout.write(to_csv(data))
    else:
        print_text(data)
    return 0


def rows(data: dict):
    """(section, item, metric, value) for every figure: the CSV form."""
    for k, v in data["counts"].items():
        yield "counts", "", k, v
    for f in data["files"]:
        for k, v in f.items():
            if k != "file":
                yield "file", f["file"], k, v
    for kind, entries in data["frequencies"].items():
        for e in entries:
            yield f"frequency:{kind}", e["label"], "count", e["count"]
    for scope, key in (("files", "file"), ("videos", "video")):
        for c in data["coverage"][scope]:
            for k in ("spans", "untimed_units", "annotated_seconds", "first", "last"):
                yield f"coverage:{scope}", c[key], k, c[k]
            for g in c["gaps"]:
                yield f"coverage:{scope}", c[key], "gap", f"{g['from']}-{g['to']}"
            for o in c["overlaps"]:
                yield f"coverage:{scope}", c[key], "overlap", f"{o['span']} {o['overlaps']}"
    for m in data["missing_motions"]:
        yield "missing_motion", m["motion"], "units", m["units"]
    yield "dead_ends", "", "count", data["dead_ends"]["count"]
    for d in data["dead_ends"]["objects"]:
        yield "dead_end", d["object"], "units", d["units"]
    cent = data.get("centrality")
    if cent:
        for measure in ("degree", "eigenvector", "katz"):
            for e in cent[measure] or []:
                yield f"centrality:{measure}", e["object"], "value", e["value"]
        yield "centrality", "", "katz_alpha", cent["katz_alpha"]


def to_csv(data: dict) -> str:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["section", "item", "metric", "value"])
    for row in rows(data):
        w.writerow(["" if x is None else x for x in row])
    return buf.getvalue()


def _clock(seconds: float | None) -> str:
    if seconds is None:
        return "-"
    m, s = divmod(round(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02}:{s:02}" if h else f"{m}:{s:02}"


def _shortener(files: list[str]):
    """File names relative to the folder they share, for narrow tables."""
    import os

    try:
        common = os.path.commonpath([os.path.dirname(f) or "." for f in files]) if files else ""
    except ValueError:  # absolute and relative paths mixed
        common = ""

    def short(path: str) -> str:
        return os.path.relpath(path, common) if common else path

    return short


def _table(title: str, *columns: str):
    from rich.table import Table
    from rich.text import Text

    t = Table(title=Text(title, style="bold"), title_justify="left", box=None, pad_edge=False)
    for n, c in enumerate(columns):
        if n == 0:
            t.add_column(c, max_width=56, overflow="fold")
        else:
            t.add_column(c, justify="right", no_wrap=True)
    return t


def _cell(x):  # labels are user text: never markup
    from rich.text import Text

    return Text("" if x is None else str(x))


def _bar_table(title: str, columns: tuple[str, str], rows: list[tuple[str, str, float]],
               top: float, width: int):
    """A table of label, value and a bar of the value against ``top``."""
    from rich.bar import Bar

    t = _table(title, *columns, "")
    t.columns[2].justify = "left"
    for label, shown, value in rows:
        t.add_row(_cell(label), _cell(shown), Bar(top, 0, value, width=width))
    return t


def _print_counts(console, data: dict, short) -> None:
    t = _table("Counts", "what", "number")
    for k, v in data["counts"].items():
        t.add_row(_cell(k.replace("_", " ")), _cell(v))
    console.print(t)
    console.print()
    t = _table("Per file", "file", "units", "only here", "shared", "errors")
    for f in data["files"]:
        t.add_row(_cell(short(f["file"])), _cell(f["units"]), _cell(f["only_here"]),
                  _cell(f["shared"]), _cell(f["errors"]))
    console.print(t)
    for kind, entries in data["frequencies"].items():
        console.print()
        top = max((e["count"] for e in entries), default=1)
        what = "units" if kind == "motions" else "occurrences"
        rows = [(e["label"], e["count"], e["count"]) for e in entries]
        console.print(_bar_table(f"Top {kind} ({what})", (kind[:-1], "count"), rows, top, 40))


def _print_coverage(console, cov: dict, short) -> None:
    for scope, key in (("files", "file"), ("videos", "video")):
        console.print()
        t = _table(f"Time coverage per {key} (gaps over {cov['gap_seconds']:g} s)", key,
                   "annotated", "span", "untimed", "gaps", "longest gap", "overlaps")
        for v in cov[scope]:
            longest = max(v["gaps"], key=lambda g: g["seconds"], default=None)
            t.add_row(_cell(short(v[key]) if key == "file" else v[key]),
                      _cell(f"{v['annotated_seconds']:g} s"),
                      _cell(f"{_clock(v['first'])}-{_clock(v['last'])}"),
                      _cell(v["untimed_units"]), _cell(len(v["gaps"])),
                      _cell(f"{_clock(longest['from'])}-{_clock(longest['to'])}"
                            if longest else "-"),
                      _cell(len(v["overlaps"])))
        console.print(t)


def _print_centrality(console, cent: dict) -> None:
    from rich.text import Text

    console.print()
    console.print(Text(f"Centrality on the object projection ({cent['objects']} objects, "
                       f"{cent['edges']} edges; Katz alpha {cent['katz_alpha']})",
                       style="bold"))
    for measure in ("degree", "eigenvector", "katz"):
        entries = cent[measure]
        if entries is None:
            console.print(Text(f"  {measure}: did not converge"))
            continue
        top = max((e["value"] for e in entries), default=1.0) or 1.0
        rows = [(e["object"], f"{e['value']:.4f}", e["value"]) for e in entries]
        console.print(_bar_table(f"  {measure}", ("object", "value"), rows, top, 30))


def _print_gaps(console, data: dict) -> None:
    from rich.text import Text

    console.print()
    missing = data["missing_motions"]
    console.print(Text("Motions missing from the success-rate table: "
                       + (", ".join(f"{m['motion']} ({m['units']})" for m in missing)
                          if missing else "none"), style="bold"))
    dead = data["dead_ends"]
    console.print(Text(f"Dead ends (inputs no unit makes and no kitchen holds): "
                       f"{dead['count']}", style="bold"))
    for d in dead["objects"]:
        console.print(Text(f"  {d['object']}  (needed by {d['units']} units)"))
    console.print(Text(f"kitchens: {', '.join(data['tables']['kitchens'])}; motions: "
                       f"{data['tables']['motions']}", style="dim"))


def print_text(data: dict) -> None:
    from rich.console import Console

    console = Console(highlight=False, width=None if sys.stdout.isatty() else 110)
    short = _shortener([f["file"] for f in data["files"]])
    _print_counts(console, data, short)
    _print_coverage(console, data["coverage"], short)
    if data.get("centrality"):
        _print_centrality(console, data["centrality"])
    _print_gaps(console, data)
