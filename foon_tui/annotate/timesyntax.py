"""The time syntax of the open file: how its times read, and how new ones are written.

A mark from the video, or a time typed into a new unit, is written the way the
file says (its '# Times:' header, which new files get) or else already writes its
times (m:ss, m:ss:xx or h:mm:ss), and read the way the parser reads the file's
times (hundredths, hours).
"""

from __future__ import annotations

from ..parse import declared_of, reading_of
from ..times import Reading, TimeFormat, infer_format
from .document import Document


def time_format(doc: Document | None) -> TimeFormat:
    """The syntax new times are written in for ``doc`` (m:ss when no file is open)."""
    if doc is None:
        return TimeFormat.MSS
    declared = declared_of(doc.subgraph)
    if declared is not None:
        return declared
    texts = [p.text for u in doc.units if u.motion for s in u.motion.spans
             for p in (s.start, s.end)]
    return infer_format(texts, reading_of(doc.result))


def time_reading(doc: Document | None) -> Reading:
    """How ``doc``'s times are read (hundredths when no file is open)."""
    return reading_of(doc.result) if doc is not None else Reading.HUNDREDTHS
