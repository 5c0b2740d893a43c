"""App-level video actions, so the video keys work from any pane, even inside a field.

Mix :class:`VideoActions` into the App and add :data:`.keys.VIDEO` to its
``BINDINGS``: each key runs ``video('<command>'[, argument])``, which goes to the
mounted :class:`~.pane.VideoPane`. Bindings on the app (with priority) are the only
ones Textual checks whatever is focused, which the marking keys need.
"""

from __future__ import annotations

from .keys import COMMANDS
from .pane import VideoPane


class VideoActions:
    """Mixin for a Textual ``App`` that hosts a :class:`VideoPane`."""

    def video_pane(self) -> VideoPane | None:
        """The mounted video pane, whichever screen is on top."""
        for screen in reversed(self.screen_stack):  # type: ignore[attr-defined]
            panes = screen.query(VideoPane)
            if panes:
                return panes.first()
        return None

    def action_video(self, command: str, *args: object) -> None:
        if command not in COMMANDS:
            raise ValueError(f"unknown video command {command!r}")
        pane = self.video_pane()
        if pane is None:
            self.notify("There is no video pane", severity="warning")  # type: ignore[attr-defined]
            return
        pane.command(command, *args)
