"""The video pane (issue 5): mpv's clock and transport, marks, and the timestamp log."""
