"""Turn the video playhead into a motion's start or end time, as the file writes times.

A mark is the playhead in seconds (mpv's ``time-pos``) minus the annotator's reaction
offset, written in the file's own syntax (``m:ss``, ``m:ss:xx`` or ``h:mm:ss``) and
rounded to the precision that syntax has. A mark that would put the end before the
start is refused with a :class:`MarkRefused` that says what to do instead; a start
marked after the current end moves the end to the new start (``Mark.end``), since the
annotator is re-marking a later span and the old end no longer means anything.
Pure logic: no Textual, no mpv, so it is tested on its own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from ..times import Reading, TimeFormat, format_time, parse_time

Which = Literal["start", "end"]

# Longer than any plausible reaction time: a bigger value is a typo (seconds for ms).
MAX_OFFSET_MS = 10_000


class MarkRefused(ValueError):
    """The mark cannot be taken; ``str()`` is the message to show the annotator."""


@dataclass(frozen=True)
class Mark:
    which: Which
    playhead: float  # seconds, as mpv reported them
    seconds: float  # the time the text stands for, after offset and rounding
    text: str  # what goes into the field, in the file's syntax
    # For a start after the current end: the end field's new text (the start itself).
    end: str | None = None
    old_end: str | None = None

    def describe(self, offset_ms: int = 0) -> str:
        shown = f"{self.which} {self.text}"
        if offset_ms:
            shown += f" (playhead {self.playhead:.2f} s, reaction offset {offset_ms} ms)"
        if self.end is not None:
            shown += f"; end {self.old_end} moved to {self.end}: mark the end again"
        return shown


def check_offset(offset_ms: int) -> int:
    """The reaction offset; TypeError/ValueError naming what is allowed."""
    if isinstance(offset_ms, bool) or not isinstance(offset_ms, int):
        raise TypeError(f"reaction offset must be whole milliseconds, got {offset_ms!r}")
    if not -MAX_OFFSET_MS <= offset_ms <= MAX_OFFSET_MS:
        raise ValueError(
            f"reaction offset {offset_ms} ms is outside -{MAX_OFFSET_MS}..{MAX_OFFSET_MS} ms "
            "(it is in milliseconds: 250 means a quarter of a second)"
        )
    return offset_ms


def mark_seconds(playhead: float, offset_ms: int) -> float:
    """The playhead moved back by the reaction time (never before the video starts)."""
    if not (isinstance(playhead, int | float) and math.isfinite(playhead)):
        raise MarkRefused("the player has no playhead position yet: load a video first")
    return max(0.0, float(playhead) - check_offset(offset_ms) / 1000)


def time_seconds(text: str, reading: Reading) -> float | None:
    """Seconds of a field's text; None when empty, ``Assumed`` or not a valid time."""
    if not text.strip():
        return None
    return parse_time(text, reading).seconds


def mark_time(
    playhead: float | None,
    *,
    offset_ms: int = 0,
    fmt: TimeFormat = TimeFormat.MSS,
    reading: Reading = Reading.HUNDREDTHS,
) -> tuple[float, str]:
    """The playhead after the reaction offset, as seconds and as the file will write it."""
    if playhead is None:
        raise MarkRefused("the player has no playhead position yet: load a video first")
    text = format_time(mark_seconds(playhead, offset_ms), fmt)
    # The file may read a:b:c as hours; read our text back the same way it will be.
    written = parse_time(text, _reading_for(fmt, reading)).seconds
    assert written is not None, text
    return written, text


def make_mark(
    which: Which,
    playhead: float | None,
    *,
    offset_ms: int = 0,
    fmt: TimeFormat = TimeFormat.MSS,
    reading: Reading = Reading.HUNDREDTHS,
    start: str = "",
    end: str = "",
) -> Mark:
    """The mark for ``which`` at ``playhead``; ``start``/``end`` are the fields' texts now.

    The other field is compared after rounding, so what is refused is exactly what
    ``foon validate`` would report as an end before its start (FOON402).
    """
    if which not in ("start", "end"):
        raise ValueError(f"which must be 'start' or 'end', not {which!r}")
    written, text = mark_time(playhead, offset_ms=offset_ms, fmt=fmt, reading=reading)
    assert playhead is not None
    mark = Mark(which, float(playhead), written, text)
    if which == "end":
        other = time_seconds(start, reading)
        if other is not None and written < other:
            raise MarkRefused(
                f"end {text} would come before the start {start.strip()}: "
                f"play on past {start.strip()} and mark the end again, or mark the start first"
            )
    else:
        other = time_seconds(end, reading)
        if other is not None and written > other:
            # A later span: the end follows the start, so the unit stays valid (FOON402).
            mark = Mark(which, float(playhead), written, text, end=text, old_end=end.strip())
    return mark


def _reading_for(fmt: TimeFormat, reading: Reading) -> Reading:
    if fmt is TimeFormat.HMMSS:
        return Reading.HOURS
    if fmt is TimeFormat.MSSXX:
        return Reading.HUNDREDTHS
    return reading


def check_start(start: str, reading: Reading) -> float:
    """A unit's start in seconds, or MarkRefused saying why there is none."""
    return _required(start, "start", "the unit has no start time: mark it (or type it) first",
                     reading)


def check_end(end: str, reading: Reading) -> float:
    """A unit's end in seconds, or MarkRefused saying why there is none."""
    return _required(end, "end", "the unit has no end time: mark it (or type it) first",
                     reading)


def check_span(start: str, end: str, reading: Reading) -> tuple[float, float]:
    """The span to play for a unit, or MarkRefused saying which field is missing."""
    a = check_start(start, reading)
    b = check_end(end, reading)
    if b <= a:
        raise MarkRefused(
            f"the unit's end {end.strip()} is not after its start {start.strip()}: "
            "nothing to play"
        )
    return a, b


def _required(text: str, what: str, missing: str, reading: Reading) -> float:
    seconds = time_seconds(text, reading)
    if seconds is not None:
        return seconds
    if not text.strip() or text.strip().lower() in ("assumed", "assume"):
        raise MarkRefused(missing)
    raise MarkRefused(f"the unit's {what} {text.strip()!r} is not a time")
