"""Choose a video or a timestamp log: the workspace's files, or any path typed in."""

from __future__ import annotations

import os
from pathlib import Path
from typing import ClassVar

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widgets import Input, OptionList, Static
from textual.widgets.option_list import Option


class MediaPicker(ModalScreen[Path | None]):
    """Returns the chosen file, or None when cancelled."""

    DEFAULT_CSS = """
    MediaPicker { align: center middle; }
    MediaPicker > #media-box {
        width: 80%; max-width: 100; height: auto; max-height: 80%;
        border: round $accent; background: $surface; padding: 0 1;
    }
    MediaPicker #media-list { height: auto; max-height: 16; }
    MediaPicker #media-error { color: $error; height: auto; }
    """

    BINDINGS: ClassVar = [
        Binding("escape", "cancel", "Cancel", id="media-cancel"),
        Binding("down", "move(1)", show=False, priority=True),
        Binding("up", "move(-1)", show=False, priority=True),
    ]

    def __init__(self, title: str, files: list[Path], *, root: Path,
                 current: Path | None = None) -> None:
        super().__init__()
        self.title_text = title
        self.files = files
        self.root = root
        self.current = current

    def compose(self) -> ComposeResult:
        with Vertical(id="media-box"):
            yield Static(Text(self.title_text, style="bold"))
            yield Input(placeholder="type to filter, or a path (relative to the workspace)",
                        id="media-filter")
            yield OptionList(id="media-list")
            yield Static("", id="media-error")
            yield Static(Text("Enter chooses · Esc cancels", style="dim"))

    def on_mount(self) -> None:
        self._fill("")
        self.query_one("#media-filter", Input).focus()

    def _shown(self, path: Path) -> str:
        try:
            return path.relative_to(self.root.resolve()).as_posix()
        except ValueError:
            return str(path)

    def _fill(self, query: str) -> None:
        needle = query.strip().lower()
        options = []
        for path in self.files:
            shown = self._shown(path)
            if needle and needle not in shown.lower():
                continue
            note = "  (current)" if self.current is not None and path == self.current else ""
            options.append(Option(Text.assemble(shown, (note, "dim")), id=str(path)))
        ol = self.query_one("#media-list", OptionList)
        ol.set_options(options)
        if options:
            ol.highlighted = 0

    @on(Input.Changed, "#media-filter")
    def _filter(self, event: Input.Changed) -> None:
        self.query_one("#media-error", Static).update("")
        self._fill(event.value)

    @on(Input.Submitted, "#media-filter")
    def _submit(self, event: Input.Submitted) -> None:
        typed = event.value.strip()
        if typed:
            path = Path(os.path.expanduser(typed))
            path = path if path.is_absolute() else self.root / path
            if path.is_file():
                self.dismiss(path.resolve())
                return
        ol = self.query_one("#media-list", OptionList)
        if ol.highlighted is not None and ol.option_count:
            self.dismiss(Path(str(ol.get_option_at_index(ol.highlighted).id)))
        elif typed:
            self.query_one("#media-error", Static).update(f"{typed}: no such file")

    @on(OptionList.OptionSelected, "#media-list")
    def _chosen(self, event: OptionList.OptionSelected) -> None:
        self.dismiss(Path(str(event.option.id)))

    def action_move(self, delta: int) -> None:
        ol = self.query_one("#media-list", OptionList)
        if ol.option_count:
            ol.highlighted = ((ol.highlighted or 0) + delta) % ol.option_count

    def action_cancel(self) -> None:
        self.dismiss(None)
