"""Marks into the annotator's unit editor: the :class:`~.pane.MarkTarget` of the app.

The unit being edited is the one marked; its start and end are set through
:meth:`UnitEditor.set_time`, exactly as if typed, so the editor validates them
and the next apply or save writes them into the file in its own syntax.
"""

from __future__ import annotations

from typing import Any, Literal

from ....video.marking import MarkRefused
from ....parse import reading_of
from ....times import Reading, TimeFormat


class EditorTarget:
    """Reads and sets the motion times of the unit in ``app.editor``.

    ``app`` is the annotator app: it has ``doc`` (the open Document), ``editor``
    (the UnitEditor) and ``time_format()``.
    """

    def __init__(self, app: Any) -> None:
        self.app = app

    def _doc(self) -> Any:
        doc = self.app.doc
        if doc is None:
            raise MarkRefused("no file open: ctrl+o opens one, ctrl+t creates one")
        return doc

    def times(self) -> tuple[str, str]:
        return self.app.editor.times()

    def set_time(self, which: Literal["start", "end"], text: str) -> None:
        doc = self._doc()
        if doc.read_only:
            raise MarkRefused(f"{doc.display} is read-only: {doc.read_only_reason}")
        if doc.dialect != "indexed":
            raise MarkRefused(
                f"{doc.display} is in the unindexed dialect, which has no motion times"
            )
        self.app.editor.set_time(which, text)

    def time_format(self) -> TimeFormat:
        return self.app.time_format()

    def time_reading(self) -> Reading:
        doc = self.app.doc
        return reading_of(doc.result) if doc is not None else Reading.HUNDREDTHS

    def describe(self) -> str:
        editor = self.app.editor
        doc = self.app.doc
        name = doc.path.name if doc is not None else "?"
        motion = editor.draft.motion.strip()
        unit = f"unit {editor.index + 1}" if editor.index is not None else "new unit"
        return f"{name} {unit}" + (f" ({motion})" if motion else "")
