"""The universal pane: counts of the universal FOON, the last merge, provenance."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.widgets import Static

from ....model import FunctionalUnit, Provenance


def short_path(path: str | None) -> str:
    """A workspace-relative name as it is; an absolute one as …/folder/file."""
    if not path:
        return "<unknown>"
    if not path.startswith("/"):
        return path
    parts = path.rstrip("/").split("/")
    return "…/" + "/".join(parts[-2:]) if len(parts) > 3 else path


class UniversalPane(Vertical):
    HELP = """\
**Universal FOON.** The base universal FOON merged with every saved subgraph of
the workspace: units, objects and motions, updated on every save. A saved unit
that the universal FOON already had is reported with the file and line it came
from. Below: where the selected unit (or search step) was written.
"""

    def compose(self) -> ComposeResult:
        yield Static("Universal FOON", classes="pane-title")
        yield Static(Text("Loading…", style="dim"), id="counts")
        yield Static("", id="merge-status")
        yield Static("", id="provenance")

    def show_counts(self, stats, base_files: list[str], subgraph_files: int,
                    hint: str | None = None) -> None:
        """The counts; ``hint`` says what to do about an empty universal FOON."""
        t = Text()
        t.append(f"{stats.units:,}", style="bold")
        t.append(" units  ")
        t.append(f"{stats.objects:,}", style="bold")
        t.append(" objects  ")
        t.append(f"{stats.motions:,}", style="bold")
        t.append(" motions\n")
        base = ", ".join(short_path(f) for f in base_files) if base_files else "none"
        t.append(f"base: {base} + {subgraph_files} subgraph files", style="dim")
        if hint:
            t.append(f"\n{hint}", style="yellow")
        self.query_one("#counts", Static).update(t)

    def show_merge(self, text: Text | str) -> None:
        self.query_one("#merge-status", Static).update(text)

    def show_provenance(self, unit: FunctionalUnit | None, provenance: tuple[Provenance, ...],
                        title: str = "") -> None:
        box = self.query_one("#provenance", Static)
        if unit is None:
            box.update("")
            return
        t = Text()
        t.append("Provenance", style="bold")
        if title:
            t.append(f" of {title}", style="bold")
        if not provenance:
            t.append("\n  not in the universal FOON (not saved yet)", style="dim")
        for p in provenance:
            t.append(f"\n  {short_path(p.file)}:{p.line or 0}")
            if p.source:
                t.append(f"  {p.source}", style="dim")
        box.update(t)
