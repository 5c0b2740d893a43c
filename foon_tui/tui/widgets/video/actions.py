"""Video actions on the screen (or app) that hosts the pane, so the video keys work
from any pane, even inside a field.

Mix :class:`VideoActions` into the host and add :data:`.keys.VIDEO` to its
``BINDINGS`` with priority: each key runs ``video('<command>'[, argument])``, which
goes to the mounted :class:`~.pane.VideoPane`. Priority bindings of the screen and
the app are checked whatever is focused, which the marking keys need.
"""

from __future__ import annotations

from .keys import COMMANDS
from .pane import VideoPane


class VideoActions:
    """Mixin for a Textual ``Screen`` or ``App`` that hosts a :class:`VideoPane`.

    A plain class, not a DOMNode: Textual's CSS type names follow the first DOMNode
    base, and a host must still match ``Screen`` (or ``App``) selectors."""

    def video_pane(self) -> VideoPane | None:
        """The mounted video pane of this screen (of the base screen, for an app)."""
        stack = getattr(self, "screen_stack", None)  # an App: look under its dialogs
        for node in (reversed(stack) if stack else [self]):
            panes = node.query(VideoPane)  # type: ignore[attr-defined]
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
