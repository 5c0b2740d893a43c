"""Pick a file (a subgraph, a video, a timestamp log) and create subgraph files."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import ClassVar

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Input, OptionList, Select, Static
from textual.widgets.option_list import Option

from ...annotate.completions import rank

NEW = "__new__"  # the answer of the picker's "new file" entry


def fuzzy_filter(query: str, names: list[str]) -> list[str]:
    """Best matches first, as the editor's completions rank them."""
    return rank(query, {n: 0 for n in names}, limit=500) if query.strip() else names


def substring_filter(query: str, names: list[str]) -> list[str]:
    """The names that contain the query, in their own order."""
    needle = query.strip().lower()
    return [n for n in names if needle in n.lower()]


class Picker(ModalScreen[str | None]):
    """Pick one entry (type to filter); returns its value, NEW, or None when cancelled.

    ``entries`` are (shown name, value, note). The file picker ranks fuzzily and
    offers a new file; the video and log pickers keep names that contain the text and
    take any existing path typed in (relative to ``root``).
    """

    BINDINGS: ClassVar = [
        Binding("escape", "cancel", "Cancel", id="picker-cancel"),
        Binding("ctrl+t", "new", "New file", id="picker-new", priority=True),
        Binding("down", "move(1)", show=False, priority=True),
        Binding("up", "move(-1)", show=False, priority=True),
        # Enter chooses in the key's own turn, not when the field's Submitted comes
        # round: the keys typed after it are for the file it opens (see hold_keys).
        Binding("enter", "choose", show=False, priority=True),
    ]

    def __init__(self, title: str, entries: list[tuple[str, str, str]], *,
                 filter: Callable[[str, list[str]], list[str]] = substring_filter,
                 new: str | None = None, root: Path | None = None,
                 placeholder: str = "type to filter", hint: str = "Enter chooses · Esc cancels",
                 hold_keys: bool = False) -> None:
        super().__init__()
        self.title_text = title
        self.entries = entries
        self.filter = filter
        self.new = new  # the label of a "new file" entry, if there is one
        self.root = root  # typed paths are taken, relative to it
        self.placeholder = placeholder
        self.hint = hint
        self.hold_keys = hold_keys  # the keys after a choice wait until its file is open
        self._filled_for: str | None = None

    def compose(self) -> ComposeResult:
        with Vertical(id="picker-box", classes="dialog"):
            yield Static(Text(self.title_text, style="bold"), classes="dialog-title")
            yield Input(placeholder=self.placeholder, id="picker-filter")
            yield OptionList(id="picker-list")
            yield Static("", id="picker-error")
            yield Static(Text(self.hint, style="dim"))

    def on_mount(self) -> None:
        self._fill("")
        self.set_focus(self.query_one("#picker-filter", Input))

    def _fill(self, query: str) -> None:
        self._filled_for = query
        by_name = {shown: (value, note) for shown, value, note in self.entries}
        options = []
        for shown in self.filter(query, list(by_name)):
            value, note = by_name[shown]
            options.append(Option(Text.assemble(shown, (note, "dim")), id=value))
        if self.new is not None:
            options.append(Option(Text(self.new, style="italic"), id=NEW))
        ol = self.query_one("#picker-list", OptionList)
        ol.set_options(options)
        if options:
            ol.highlighted = 0

    @on(Input.Changed, "#picker-filter")
    def _filter(self, event: Input.Changed) -> None:
        self._error("")
        if event.value != self._filled_for:
            self._fill(event.value)

    def _list(self) -> OptionList:
        """The list, filtered by the text typed so far (its Changed may still be queued)."""
        typed = self.query_one("#picker-filter", Input).value
        if typed != self._filled_for:
            self._error("")
            self._fill(typed)
        return self.query_one("#picker-list", OptionList)

    def _typed_path(self, typed: str) -> Path | None:
        if self.root is None or not typed:
            return None
        path = Path(os.path.expanduser(typed))
        path = path if path.is_absolute() else self.root / path
        return path.resolve() if path.is_file() else None

    def action_choose(self) -> None:
        ol = self._list()
        typed = self.query_one("#picker-filter", Input).value.strip()
        path = self._typed_path(typed)
        if path is not None:
            self._choose(str(path))
        elif ol.highlighted is not None and ol.option_count:
            self._choose(ol.get_option_at_index(ol.highlighted).id)
        elif typed:
            self._error(f"{typed}: no such file")

    def _choose(self, value: str | None) -> None:
        hold = getattr(self.app, "hold_keys", None)
        if self.hold_keys and hold is not None and value not in (None, NEW):
            hold()
        self.dismiss(value)

    def _error(self, text: str) -> None:
        box = self.query_one("#picker-error", Static)
        box.update(Text(text))
        box.display = bool(text)

    @on(OptionList.OptionSelected, "#picker-list")
    def _chosen(self, event: OptionList.OptionSelected) -> None:
        self._choose(event.option.id)

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        return self.new is not None if action == "new" else True

    def action_move(self, delta: int) -> None:
        ol = self._list()
        if ol.option_count:
            ol.highlighted = ((ol.highlighted or 0) + delta) % ol.option_count

    def action_new(self) -> None:
        self.dismiss(NEW)

    def action_cancel(self) -> None:
        self.dismiss(None)


def file_picker(files: list[tuple[str, Path, str]]) -> Picker:
    """Pick a subgraph file of the workspace; ``files``: (shown name, path, note)."""
    entries = [(shown, str(path), f"  {note}" if note else "") for shown, path, note in files]
    return Picker("Open a subgraph file", entries, filter=fuzzy_filter,
                  new="+ new subgraph file…",
                  hint="Enter opens · ctrl+t new file · Esc cancels", hold_keys=True)


def media_picker(title: str, files: list[Path], *, root: Path,
                 current: Path | None = None) -> Picker:
    """Pick a video or a timestamp log: the workspace's files, or any path typed in."""
    root = root.resolve()
    entries = []
    for path in files:
        try:
            shown = path.relative_to(root).as_posix()
        except ValueError:
            shown = str(path)
        entries.append((shown, str(path), "  (current)" if path == current else ""))
    return Picker(title, entries, root=root,
                  placeholder="type to filter, or a path (relative to the workspace)")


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
            yield Static(Text(f"in {self.folder}/"), classes="dim")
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
        self.set_focus(self.query_one("#new-name", Input))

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
