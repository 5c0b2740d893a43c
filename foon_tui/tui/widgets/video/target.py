"""Marks into the annotator's unit editor: the :class:`~.pane.MarkTarget` of the screen.

The unit being edited is the one marked; its start and end are set through
:meth:`UnitEditor.set_time`, exactly as if typed, so the editor validates them
and the next apply or save writes them into the file in its own syntax.
Segmentation and VIA's "add a unit" touch other units of the file too; the screen
(a :class:`SegmentHost`) does those.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Literal, Protocol

from ....annotate.document import Document
from ....annotate.timesyntax import time_format, time_reading
from ....times import Reading, TimeFormat
from ....video.marking import MarkRefused
from ....video.segment import Span, SpanChange
from ..editor.unit_editor import UnitEditor


class SegmentHost(Protocol):
    """The screen: the open file's units, and the new units segmentation made."""

    def unit_spans(self) -> list[Span]: ...

    def segment_from(self) -> int: ...

    def add_unit_at(self, at: int, start: str) -> None: ...

    def apply_segment(self, changes: Sequence[SpanChange]) -> None: ...


class EditorTarget:
    """Reads and sets the motion times of the unit in the editor.

    ``editor`` and ``doc`` give the unit editor and the open document as they are
    when a mark is made (the screen switches files under the video pane).
    """

    def __init__(self, editor: Callable[[], UnitEditor],
                 doc: Callable[[], Document | None], host: SegmentHost | None = None) -> None:
        self._editor = editor
        self._doc_now = doc
        self._host = host

    def _doc(self) -> Document:
        doc = self._doc_now()
        if doc is None:
            raise MarkRefused("no file open: ctrl+o opens one, ctrl+t creates one")
        return doc

    def _writable(self) -> Document:
        doc = self._doc()
        if doc.read_only:
            raise MarkRefused(f"{doc.display} is read-only: {doc.read_only_reason}")
        if doc.dialect != "indexed":
            raise MarkRefused(
                f"{doc.display} is in the unindexed dialect, which has no motion times"
            )
        return doc

    def _segments(self) -> SegmentHost:
        self._writable()
        if self._host is None:
            raise MarkRefused("segmentation needs the annotator screen")
        return self._host

    def times(self) -> tuple[str, str]:
        return self._editor().times()

    def set_time(self, which: Literal["start", "end"], text: str) -> None:
        self._writable()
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

    def spans(self) -> list[Span]:
        return self._segments().unit_spans()

    def current(self) -> int:
        return self._segments().segment_from()

    def add_unit(self, at: int, start: str) -> None:
        self._segments().add_unit_at(at, start)

    def apply_segment(self, changes: Sequence[SpanChange]) -> None:
        self._segments().apply_segment(changes)
