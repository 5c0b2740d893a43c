"""Messages that panes post up to the app, which owns the session and the documents."""

from __future__ import annotations

from textual.message import Message

from ..model import FunctionalUnit


class UnitHighlighted(Message):
    """The cursor of the unit list moved to unit ``index`` of the open file."""

    def __init__(self, index: int | None) -> None:
        super().__init__()
        self.index = index


class EditUnit(Message):
    """Load unit ``index`` of the open file into the editor."""

    def __init__(self, index: int) -> None:
        super().__init__()
        self.index = index


class DraftChanged(Message):
    """The editor's draft changed (a keystroke); the app journals it."""


class ShowProvenance(Message):
    """Show where ``unit`` came from in the universal pane (a search step, a unit)."""

    def __init__(self, unit: FunctionalUnit | None, title: str = "") -> None:
        super().__init__()
        self.unit = unit
        self.title = title


class SearchRequested(Message):
    """The search pane asks the app to run its search in a worker."""
