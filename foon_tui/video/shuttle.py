"""J/K/L shuttle, as video editors and ELAN users know it.

``l`` plays forward; pressed again while playing forward it plays faster (1x, 2x, 4x,
8x). ``j`` does the same backward, and a press in the other direction starts again at
1x that way. ``k`` pauses (and the next ``j``/``l`` starts at 1x). Pure logic: the
controller turns a :class:`ShuttleState` into mpv's ``pause``, ``speed`` and
``play-dir`` (:meth:`foon_tui.video.controller.VideoController.shuttle`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

SHUTTLE_SPEEDS = (1.0, 2.0, 4.0, 8.0)

Key = Literal["j", "k", "l"]


@dataclass(frozen=True)
class ShuttleState:
    direction: int = 0  # -1 backward, 0 paused, +1 forward
    speed: float = 1.0

    @property
    def paused(self) -> bool:
        return self.direction == 0

    def describe(self) -> str:
        if self.paused:
            return "paused"
        arrow = "▶" if self.direction > 0 else "◀"
        return f"{arrow} {self.speed:g}×"


def press(state: ShuttleState, key: Key) -> ShuttleState:
    """The shuttle after ``key``."""
    if key == "k":
        return ShuttleState()
    if key not in ("j", "l"):
        raise ValueError(f"shuttle keys are j, k and l, not {key!r}")
    direction = 1 if key == "l" else -1
    if state.direction != direction:
        return ShuttleState(direction, SHUTTLE_SPEEDS[0])
    faster = [s for s in SHUTTLE_SPEEDS if s > state.speed + 1e-9]
    return ShuttleState(direction, faster[0] if faster else SHUTTLE_SPEEDS[-1])
