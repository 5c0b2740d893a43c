"""Helpers of the video pane's Pilot tests: a stand-in mark target, keys that wait for
the commands they sent, and waiting for a clip to load."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

from textual.widgets import Input

from foon_tui.times import Reading, TimeFormat
from foon_tui.tui.widgets.video.pane import VideoPane
from foon_tui.video.marking import MarkRefused
from tests.helpers.app import demo_copy, until
from tests.helpers.binaries import require_binary


class FieldsTarget:
    """Marks go to two Inputs, standing in for the unit editor."""

    def __init__(self, app: Any, fmt: TimeFormat) -> None:
        self.app = app
        self.fmt = fmt
        self.read_only = False

    def times(self) -> tuple[str, str]:
        return (self.app.query_one("#start", Input).value,
                self.app.query_one("#end", Input).value)

    def set_time(self, which: str, text: str) -> None:
        if self.read_only:
            raise MarkRefused("the file is read-only")
        self.app.query_one(f"#{which}", Input).value = text

    def time_format(self) -> TimeFormat:
        return self.fmt

    def time_reading(self) -> Reading:
        return Reading.HOURS if self.fmt is TimeFormat.HMMSS else Reading.HUNDREDTHS

    def describe(self) -> str:
        return "unit 1 (pour)"

    def unit_number(self) -> int | None:
        return None


async def press(pilot, pane: VideoPane, *keys: str) -> None:
    """Press ``keys`` one by one, each time waiting for the commands they sent."""
    for key in keys:
        await pilot.press(key)
        await pilot.pause()
        await pane.wait_idle()


async def loaded(pilot, pane: VideoPane) -> None:
    """Wait until the clip is open and shown: mpv has sent the playback-restart that ends
    loading, so a test's first seek waits for its own (not for that one)."""
    await until(pilot, lambda: pane.state.connected and pane.state.loaded
                and pane.state.duration and pane.state.time_pos is not None, "the clip to load")
    client = pane.controller.client
    # mpv's "seeking" is true until playback has (re)started; its reply comes after the
    # playback-restart event on the same socket, so that event is handled by then.
    deadline = time.monotonic() + 10
    while await client.get_property("seeking"):
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for the clip to be shown")
        await pilot.pause(0.02)


def demo_with_clip(tmp_path: Path, clip: Path) -> Path:
    """A demo workspace whose green-tea file plays ``clip`` (linked, not copied) in mpv."""
    require_binary("mpv")
    root = demo_copy(tmp_path)
    os.link(clip, root / "videos" / "green_tea.mp4")
    return root
