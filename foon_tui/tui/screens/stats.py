"""The statistics view: the workspace's counts, top motions and objects, and the open
file's video coverage drawn as a bar of the timeline (``foon stats`` for everything)."""

from __future__ import annotations

from typing import ClassVar

from rich.bar import Bar
from rich.console import Group
from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

TOP = 8
GAP = 10.0  # seconds: longer gaps are listed
BAR = 56  # cells of the timeline bar


def _clock(seconds: float | None) -> str:
    if seconds is None:
        return "-"
    m, s = divmod(round(seconds), 60)
    return f"{m}:{s:02}"


def _top(title: str, counter) -> Table:
    t = Table(title=Text(title, style="bold"), title_justify="left", box=None,
              pad_edge=False, expand=False)
    t.add_column("", max_width=34, overflow="ellipsis", no_wrap=True)
    t.add_column("", justify="right")
    t.add_column("")
    entries = counter.most_common(TOP)
    most = entries[0][1] if entries else 1
    for label, n in entries:
        t.add_row(Text(label), Text(str(n)), Bar(most, 0, n, width=24))  # labels: text
    return t


def render_stats(session, doc) -> Group:
    """Everything the view shows, as rich renderables (tested without a screen)."""
    from ...stats import known_spans, timeline, unit_coverage

    index = session.index
    s = index.stats()
    counts = Table(title=Text("Workspace", style="bold"), title_justify="left", box=None,
                   pad_edge=False)
    counts.add_column("")
    counts.add_column("", justify="right")
    files = len(session.subgraph_paths())
    for name, value in (("subgraph files", files), ("units", s.units),
                        ("objects", s.objects), ("object labels", s.labels),
                        ("motions", s.motions), ("state labels", s.states)):
        counts.add_row(Text(name), Text(str(value)))
    parts: list = [counts, Text(""), _top("Top motions (units)", index.motions), Text(""),
                   _top("Top objects (occurrences)", index.labels), Text("")]
    if doc is None:
        parts.append(Text("No file open: open one to see its video coverage.", style="dim"))
        return Group(*parts)
    cov = unit_coverage(doc.units, GAP)
    parts.append(Text(f"Video coverage of {doc.display}", style="bold"))
    if not cov["spans"]:
        parts.append(Text("no unit has known times yet", style="dim"))
        return Group(*parts)
    spans = [(a, b) for u in doc.units for a, b in known_spans(u)]
    length = cov["last"] or 0.0
    parts.append(Text(f"0:00 {timeline(spans, length, BAR)} {_clock(length)}"))
    parts.append(Text(f"{cov['annotated_seconds']:g} s annotated of {_clock(length)}; "
                      f"{cov['untimed_units']} units without times; "
                      f"{len(cov['overlaps'])} overlapping spans"))
    gaps = cov["gaps"]
    parts.append(Text(f"gaps over {GAP:g} s: " + (", ".join(
        f"{_clock(g['from'])}-{_clock(g['to'])}" for g in gaps) if gaps else "none")))
    return Group(*parts)


class StatsScreen(ModalScreen[None]):
    BINDINGS: ClassVar = [Binding("escape,q", "dismiss", "Close", id="stats-close")]

    def __init__(self, session, doc) -> None:
        super().__init__()
        self.session = session
        self.doc = doc

    def compose(self) -> ComposeResult:
        with VerticalScroll(classes="dialog", id="stats-view"):
            yield Static(render_stats(self.session, self.doc), id="stats-body")
            yield Static(Text("Esc closes · 'foon stats' prints everything, with centrality",
                              style="dim"))
