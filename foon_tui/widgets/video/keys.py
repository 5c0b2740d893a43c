"""The video pane's key bindings, as data (see :mod:`foon_tui.keymap`).

All are ``alt`` + letter chords with priority, bound on the app: they must work
while the cursor is in an editor field, where plain letters are typed. Terminals
send alt+letter as ESC + letter, which survives tmux and ssh. Not used: alt with
digits or punctuation (Textual reads ESC 0 as ``º``, ESC - as ``–``), alt+b and
alt+f (read as ctrl+left/right, iTerm's word motions), and ctrl+i/m/h/j (tab,
enter, backspace, newline). Marks sit side by side: alt+w start, alt+e end. The arrows are
extra keys for the long seeks. Each action is ``video('<command>'[, argument])``, run by
:class:`~foon_tui.widgets.video.actions.VideoActions`.
"""

from __future__ import annotations

from ...keymap import KeySpec

GROUP = "Video"


def _spec(ident: str, keys: str, command: str, description: str, help: str, *,
          show: bool = False) -> KeySpec:
    name, _, argument = command.partition(" ")
    action = f"video('{name}', {argument})" if argument else f"video('{name}')"
    return KeySpec(ident, keys, action, description, help, show=show, priority=True)


VIDEO: list[KeySpec] = [
    _spec("video-mark-start", "alt+w", "mark_start", "Mark start",
          "Set the unit's motion start to the playhead (minus the reaction offset)", show=True),
    _spec("video-mark-end", "alt+e", "mark_end", "Mark end",
          "Set the unit's motion end to the playhead (minus the reaction offset)", show=True),
    _spec("video-play-pause", "alt+k", "toggle_pause", "Play/pause", "Play or pause the video",
          show=True),
    _spec("video-back", "alt+j", "seek -1", "-1 s", "Seek back 1 second"),
    _spec("video-forward", "alt+l", "seek 1", "+1 s", "Seek forward 1 second"),
    _spec("video-back-long", "alt+shift+j,alt+left", "seek -5", "-5 s", "Seek back 5 seconds"),
    _spec("video-forward-long", "alt+shift+l,alt+right", "seek 5", "+5 s",
          "Seek forward 5 seconds"),
    _spec("video-frame-back", "alt+y", "frame_back", "Frame back",
          "Step one frame back (pauses)"),
    _spec("video-frame-forward", "alt+u", "frame_forward", "Frame fwd",
          "Step one frame forward (pauses)"),
    _spec("video-slower", "alt+z", "slower", "Slower", "Play slower (0.1x to 4x in steps)"),
    _spec("video-faster", "alt+c", "faster", "Faster", "Play faster (0.1x to 4x in steps)"),
    _spec("video-normal-speed", "alt+shift+c", "normal_speed", "1x", "Play at normal speed"),
    _spec("video-goto-start", "alt+g", "goto_start", "Go to start",
          "Jump to the selected unit's start time"),
    _spec("video-play-unit", "alt+a", "play_unit", "Play unit",
          "Play only the selected unit's span, looping; again to stop"),
    _spec("video-note", "alt+n", "note", "Note",
          "Add the playhead to the marks log beside the video"),
    _spec("video-focus-log", "alt+t", "focus_log", "Log",
          "Go to the timestamp log (Enter seeks to a cue)"),
    _spec("video-toggle-pane", "alt+v", "toggle_pane", "Video pane",
          "Show or hide the video and timestamp-log pane"),
    _spec("video-open", "alt+shift+v", "choose_video", "Choose video",
          "Choose the video for this file (overrides its # Source: header)"),
    _spec("video-open-log", "alt+shift+t", "choose_log", "Choose log",
          "Choose the timestamp log (SRT, WebVTT or time<TAB>text) to follow"),
]

# The commands the actions name, e.g. "seek" for video('seek', -1).
COMMANDS = frozenset(spec.action.split("'")[1] for spec in VIDEO)
