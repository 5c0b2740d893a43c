"""The help screen: what the focused pane does, then every key binding by group."""

from __future__ import annotations

from typing import ClassVar

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Markdown, Static

from ..keymap import GROUPS, effective_keys

# Where the cursor goes after each action (the editor keeps to these).
FOCUS_RULES = [
    "A field reached by a jump, Tab or Up/Down has its text selected: typing replaces it",
    ("After alt+i / alt+o / alt+d: the new object's label; alt+s: the new state; "
     "alt+x: the row above"),
    ("After ctrl+n or Enter on a unit: the first input's label; alt+p: the first empty "
     "field (relations are optional); alt+h: the first output's label"),
    "Undo, redo and a save leave the cursor where it is",
]


def key_table(keymap: dict[str, str]) -> Table:
    table = Table(box=None, expand=True, pad_edge=False, show_header=True,
                  header_style="bold")
    table.add_column("key", no_wrap=True, style="bold cyan")
    table.add_column("id", no_wrap=True, style="dim")
    table.add_column("does")
    for group, specs in GROUPS.items():
        if not specs:
            continue
        table.add_row(Text(group, style="bold underline"), "", "")
        for s in specs:
            # the keys come from foon.toml: text, never markup
            table.add_row(Text(effective_keys(s, keymap)), s.id, s.help)
    table.add_row(Text("Always", style="bold underline"), "", "")
    table.add_row("ctrl+p", "command-palette", "Every action by name, with its key")
    table.add_row("tab / shift+tab", "", "Next / previous field, always (Enter or → takes a suggestion)")
    table.add_row("suggestions", "", "Best match first (exact, prefix, word, substring, fuzzy), "
                  "then the count shown; the top row is highlighted. In an empty field the "
                  "unit's or file's own words lead, marked 'here'")
    for rule in FOCUS_RULES:
        table.add_row("", "", rule)
    return table


class HelpScreen(ModalScreen[None]):
    BINDINGS: ClassVar = [Binding("escape,f1,q", "dismiss", "Close", id="help-close")]

    def __init__(self, context: str, keymap: dict[str, str]) -> None:
        super().__init__()
        self.context = context
        self.keymap = keymap

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Static(Text("foon tui — help", style="bold"), classes="dialog-title")
            if self.context:
                yield Markdown(self.context, id="help-context")
            yield Static(key_table(self.keymap), id="help-keys")
            yield Static(Text("Remap any key in foon.toml, e.g. [keys] save = \"f2\". "
                              "Esc closes.", style="dim"))

    def action_dismiss(self) -> None:
        self.dismiss(None)
