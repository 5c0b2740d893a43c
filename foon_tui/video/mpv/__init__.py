"""Drive an mpv video player over its JSON IPC socket (for the TUI's video pane)."""

from .ipc import (
    SPEED_STEPS,
    EventStream,
    MpvClient,
    MpvCommandError,
    MpvConnectionError,
    MpvError,
    Throttle,
    decode_message,
    faster_speed,
    slower_speed,
)
from .process import (
    INSTALL_HINT,
    MpvNotInstalled,
    MpvProcess,
    MpvStartError,
    attach,
    find_mpv,
    make_private_dir,
    mpv_args,
    wait_for_socket,
)

__all__ = [
    "INSTALL_HINT",
    "SPEED_STEPS",
    "EventStream",
    "MpvClient",
    "MpvCommandError",
    "MpvConnectionError",
    "MpvError",
    "MpvNotInstalled",
    "MpvProcess",
    "MpvStartError",
    "Throttle",
    "attach",
    "decode_message",
    "faster_speed",
    "find_mpv",
    "make_private_dir",
    "mpv_args",
    "slower_speed",
    "wait_for_socket",
]
