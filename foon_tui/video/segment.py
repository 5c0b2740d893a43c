"""Segmentation as in ELAN, and VIA's "add a segment at the playhead", on a file's spans.

While the video plays, each boundary the annotator marks ends the current unit's
motion at the playhead and starts the next unit's motion at the same instant, so
segments follow each other with no gap and no overlap. The boundary is rounded once,
in the file's own time syntax, and that one text is written as both the end and the
next start: the saved spans are contiguous exactly, not merely within rounding.

Pure logic over ``(start, end)`` texts, one pair per unit of the open file (``""``
when a field is empty): :class:`Segmentation` says which fields change; the caller
writes them into the units (and creates the units that do not exist yet, to be
filled in afterwards). No Textual, no mpv.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..times import Reading, TimeFormat
from .marking import MarkRefused, Which, mark_time, time_seconds

Span = tuple[str, str]  # (start, end) as the fields hold them


@dataclass(frozen=True)
class SpanChange:
    """Set field ``which`` of unit ``unit`` to ``text``; ``new``: that unit must be added."""

    unit: int
    which: Which
    text: str
    new: bool = False


@dataclass(frozen=True)
class Boundary:
    """What one boundary did: the changes to apply and the unit that is now current."""

    changes: tuple[SpanChange, ...]
    current: int
    seconds: float
    text: str

    def describe(self) -> str:
        parts = [f"unit {c.unit + 1} {c.which} {c.text}" + (" (new unit)" if c.new else "")
                 for c in self.changes]
        return "; ".join(parts)


class Segmentation:
    """ELAN's segmentation mode over the spans of one file, from unit ``current`` on.

    The first boundary starts the current unit when it has no start yet; every boundary
    after that ends the current unit and starts the next one (a new unit past the last).
    """

    def __init__(self, spans: Sequence[Span], current: int = 0, *,
                 fmt: TimeFormat = TimeFormat.MSS, reading: Reading = Reading.HUNDREDTHS,
                 offset_ms: int = 0) -> None:
        if not 0 <= current <= len(spans):
            raise ValueError(f"unit {current + 1} is not in a file of {len(spans)} units")
        self.spans: list[Span] = [(a, b) for a, b in spans]
        self.current = current
        self.fmt, self.reading, self.offset_ms = fmt, reading, offset_ms

    def _seconds(self, text: str) -> float | None:
        return time_seconds(text, self.reading)

    def boundary(self, playhead: float | None) -> Boundary:
        """The boundary at ``playhead``; MarkRefused when it is before the current start."""
        seconds, text = mark_time(playhead, offset_ms=self.offset_ms, fmt=self.fmt,
                                  reading=self.reading)
        cur = self.current
        if cur == len(self.spans):  # past the last unit: this boundary starts a new one
            return self._commit([SpanChange(cur, "start", text, new=True)], cur, seconds, text)
        start = self._seconds(self.spans[cur][0])
        if start is None:
            return self._commit([SpanChange(cur, "start", text)], cur, seconds, text)
        if seconds < start:
            raise MarkRefused(
                f"boundary {text} is before unit {cur + 1}'s start {self.spans[cur][0].strip()}: "
                "play on past it, or leave segmentation mode to re-mark that unit")
        nxt = cur + 1
        changes = [SpanChange(cur, "end", text),
                   SpanChange(nxt, "start", text, new=nxt == len(self.spans))]
        if nxt < len(self.spans):
            end = self._seconds(self.spans[nxt][1])
            if end is not None and end < seconds:  # the old end would come before the start
                changes.append(SpanChange(nxt, "end", ""))
        return self._commit(changes, nxt, seconds, text)

    def _commit(self, changes: list[SpanChange], current: int, seconds: float,
                text: str) -> Boundary:
        for c in changes:
            if c.new:
                self.spans.append(("", ""))
            a, b = self.spans[c.unit]
            self.spans[c.unit] = (c.text, b) if c.which == "start" else (a, c.text)
        self.current = current
        return Boundary(tuple(changes), current, seconds, text)


def contiguous_spans(playheads: Sequence[float], *, fmt: TimeFormat = TimeFormat.MSS,
                     reading: Reading = Reading.HUNDREDTHS, offset_ms: int = 0) -> list[Span]:
    """The spans that boundaries at ``playheads`` make: n boundaries, n - 1 spans.

    Each span's end is the same text as the next span's start.
    """
    seg = Segmentation([], fmt=fmt, reading=reading, offset_ms=offset_ms)
    for p in playheads:
        seg.boundary(p)
    return [(a, b) for a, b in seg.spans if b]


def insertion_point(spans: Sequence[Span], seconds: float, current: int | None = None,
                    reading: Reading = Reading.HUNDREDTHS) -> int:
    """Where VIA's ``a`` puts a new unit starting at ``seconds``: after the last unit that
    starts no later, before the first that starts after; with no known starts at all, after
    the current unit (else at the end)."""
    starts = [time_seconds(a, reading) for a, _ in spans]
    before = [i for i, s in enumerate(starts) if s is not None and s <= seconds]
    if before:
        return before[-1] + 1
    after = [i for i, s in enumerate(starts) if s is not None and s > seconds]
    if after:
        return after[0]
    return len(spans) if current is None else min(current + 1, len(spans))


def add_at_playhead(spans: Sequence[Span], playhead: float | None, current: int | None = None,
                    *, fmt: TimeFormat = TimeFormat.MSS, reading: Reading = Reading.HUNDREDTHS,
                    offset_ms: int = 0) -> tuple[int, str]:
    """VIA's ``a``: the index of a new unit starting at the playhead, and its start text."""
    seconds, text = mark_time(playhead, offset_ms=offset_ms, fmt=fmt, reading=reading)
    return insertion_point(spans, seconds, current, reading), text
