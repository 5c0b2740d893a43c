"""Open, create and switch subgraph files."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, OptionList, Select, Static
from textual.widgets.option_list import Option

from ..widgets.editor.completion import QuietInput as Input
from ..widgets.editor.completion import rank

NEW = "__new__"


class FilePickerScreen(ModalScreen[str | None]):
    """Pick a subgraph file of the workspace (fuzzy filter); returns its path or NEW."""

    BINDINGS: ClassVar = [
        Binding("escape", "cancel", "Cancel", id="picker-cancel"),
        Binding("ctrl+t", "new", "New file", id="picker-new", priority=True),
        Binding("down", "move(1)", show=False, priority=True),
        Binding("up", "move(-1)", show=False, priority=True),
    ]

    def __init__(self, files: list[tuple[str, Path, str]]) -> None:
        """``files``: (display name, path, note such as 'modified' or '12 units')."""
        super().__init__()
        self.files = files

    def compose(self) -> ComposeResult:
        with Vertical(id="picker-box", classes="dialog"):
            yield Static(Text("Open a subgraph file", style="bold"), classes="dialog-title")
            yield Input(placeholder="type to filter", id="picker-filter")
            yield OptionList(id="picker-list")
            yield Static(Text("Enter opens · ctrl+t new file · Esc cancels", style="dim"))

    def on_mount(self) -> None:
        self._fill("")
        self.query_one("#picker-filter", Input).focus()

    def _fill(self, query: str) -> None:
        names = {d: i for i, (d, _, _) in enumerate(self.files)}
        order = rank(query, {d: 0 for d in names}, limit=500) if query else list(names)
        ol = self.query_one("#picker-list", OptionList)
        options = []
        for d in order:
            _, path, note = self.files[names[d]]
            options.append(Option(Text.assemble(d, (f"  {note}", "dim")), id=str(path)))
        options.append(Option(Text("+ new subgraph file…", style="italic"), id=NEW))
        ol.set_options(options)
        ol.highlighted = 0

    @on(Input.Changed, "#picker-filter")
    def _filter(self, event: Input.Changed) -> None:
        self._fill(event.value)

    @on(Input.Submitted, "#picker-filter")
    def _submit(self, event: Input.Submitted) -> None:
        ol = self.query_one("#picker-list", OptionList)
        if ol.highlighted is not None:
            self.dismiss(ol.get_option_at_index(ol.highlighted).id)

    @on(OptionList.OptionSelected, "#picker-list")
    def _chosen(self, event: OptionList.OptionSelected) -> None:
        self.dismiss(event.option.id)

    def action_move(self, delta: int) -> None:
        ol = self.query_one("#picker-list", OptionList)
        if ol.option_count:
            ol.highlighted = ((ol.highlighted or 0) + delta) % ol.option_count

    def action_new(self) -> None:
        self.dismiss(NEW)

    def action_cancel(self) -> None:
        self.dismiss(None)


class NewFileScreen(ModalScreen[dict | None]):
    """Name, video source and dialect of a new subgraph file."""

    BINDINGS: ClassVar = [Binding("escape", "cancel", "Cancel", id="new-cancel")]

    def __init__(self, folder: str, dialect: str) -> None:
        super().__init__()
        self.folder = folder
        self.dialect = dialect

    def compose(self) -> ComposeResult:
        with Vertical(id="new-box", classes="dialog"):
            yield Static(Text("New subgraph file", style="bold"), classes="dialog-title")
            yield Static(f"in {self.folder}/", classes="dim")
            yield Input(placeholder="file name, e.g. 0112-fried_rice.txt", id="new-name")
            yield Input(placeholder="video source (URL or path), optional", id="new-source")
            yield Select([("indexed (O12, S3, M7 with times)", "indexed"),
                          ("un-indexed (O, S, M)", "unindexed")], value=self.dialect,
                         allow_blank=False, id="new-dialect")
            yield Static("", id="new-error")
            with Horizontal(classes="buttons"):
                yield Button("Create", variant="primary", id="new-create")
                yield Button("Cancel", id="new-cancel-button")

    def on_mount(self) -> None:
        self.query_one("#new-name", Input).focus()

    @on(Input.Submitted)
    def _next(self, event: Input.Submitted) -> None:
        if event.input.id == "new-name":
            self.query_one("#new-source", Input).focus()
        else:
            self._create()

    @on(Button.Pressed, "#new-create")
    def _create(self) -> None:
        name = self.query_one("#new-name", Input).value.strip()
        if not name or "/" in name.strip("/") and ".." in name:
            self.query_one("#new-error", Static).update(
                Text("Give the file a name, e.g. 0112-fried_rice.txt", style="red"))
            return
        self.dismiss({"name": name,
                      "source": self.query_one("#new-source", Input).value.strip() or None,
                      "dialect": self.query_one("#new-dialect", Select).value})

    @on(Button.Pressed, "#new-cancel-button")
    def action_cancel(self) -> None:
        self.dismiss(None)
