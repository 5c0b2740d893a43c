"""The video pane's key bindings: the ``Video`` and ``Video mode`` groups of
:mod:`foon_tui.tui.keymap`.

They live with every other key of the app (so ``foon tui --keys``, the help screen
and ``[keys]`` in foon.toml know them); this module names the commands they run.
"""

from __future__ import annotations

from ...keymap import VIDEO, VIDEO_MODE

# The commands the actions name, e.g. "seek" for video('seek', -1).
COMMANDS = frozenset(spec.action.split("'")[1] for spec in (*VIDEO, *VIDEO_MODE)
                     if spec.action.startswith("video("))

__all__ = ["COMMANDS", "VIDEO", "VIDEO_MODE"]
