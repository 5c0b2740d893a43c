"""External programs the tests drive (mpv, ffmpeg, tmux), and test clips made with ffmpeg."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest


def require_binary(name: str) -> str:
    """Skip (or fail under CI=true) when an executable such as mpv is missing."""
    found = shutil.which(name)
    if not found:
        reason = f"{name} is not installed (apt-get install {name})"
        if os.environ.get("CI") == "true":
            pytest.fail(reason)
        pytest.skip(reason)
    return found


def make_clip(path: Path, *, audio: bool = False, seconds: int = 10) -> Path:
    """A 25 fps test clip made with ffmpeg (no video is committed); skips without ffmpeg."""
    ffmpeg = require_binary("ffmpeg")
    args = [ffmpeg, "-loglevel", "error", "-y",
            "-f", "lavfi", "-i", f"testsrc=duration={seconds}:size=160x120:rate=25"]
    if audio:
        args += ["-f", "lavfi", "-i", f"sine=duration={seconds}", "-shortest"]
    args += ["-pix_fmt", "yuv420p", os.fspath(path)]
    subprocess.run(args, check=True, timeout=60)
    return path
