"""Marks into the annotator's unit editor: the :class:`~.pane.MarkTarget` of the screen.

The unit being edited is the one marked; its start and end are set through
:meth:`UnitEditor.set_time`, exactly as if typed, so the editor validates them
and the next apply or save writes them into the file in its own syntax.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal

from ....annotate.document import Document
from ....annotate.timesyntax import time_format, time_reading
from ....times import Reading, TimeFormat
from ....video.marking import MarkRefused
from ..editor.unit_editor import UnitEditor


class EditorTarget:
    """Reads and sets the motion times of the unit in the editor.

    ``editor`` and ``doc`` give the unit editor and the open document as they are
    when a mark is made (the screen switches files under the video pane).
    """

    def __init__(self, editor: Callable[[], UnitEditor],
                 doc: Callable[[], Document | None]) -> None:
        self._editor = editor
        self._doc_now = doc

    def _doc(self) -> Document:
        doc = self._doc_now()
        if doc is None:
            raise MarkRefused("no file open: ctrl+o opens one, ctrl+t creates one")
        return doc

    def times(self) -> tuple[str, str]:
        return self._editor().times()

    def set_time(self, which: Literal["start", "end"], text: str) -> None:
        doc = self._doc()
        if doc.read_only:
            raise MarkRefused(f"{doc.display} is read-only: {doc.read_only_reason}")
        if doc.dialect != "indexed":
            raise MarkRefused(
                f"{doc.display} is in the unindexed dialect, which has no motion times"
            )
        self._editor().set_time(which, text)

    def time_format(self) -> TimeFormat:
        return time_format(self._doc_now())

    def time_reading(self) -> Reading:
        return time_reading(self._doc_now())

    def unit_number(self) -> int | None:
        """The 1-based unit the marks go to (None: a new unit), for the marks log."""
        index = self._editor().index
        return index + 1 if index is not None else None

    def describe(self) -> str:
        editor = self._editor()
        doc = self._doc_now()
        name = doc.path.name if doc is not None else "?"
        motion = editor.draft.motion.strip()
        unit = f"unit {editor.index + 1}" if editor.index is not None else "new unit"
        return f"{name} {unit}" + (f" ({motion})" if motion else "")
