"""Shared fixtures: where the third-party FOON data lives, and how to skip without it."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def _data_root() -> Path:
    env = os.environ.get("FOON_DATA")
    return Path(env) if env else REPO.parent / "shared" / "foon-data"


def require(path: Path, what: str) -> Path:
    """Skip (or fail under CI=true) when a piece of shared data is missing."""
    if not path.exists():
        reason = f"{what} not found at {path}; set FOON_DATA to the shared foon-data folder"
        if os.environ.get("CI") == "true":
            pytest.fail(reason)
        pytest.skip(reason)
    return path


@pytest.fixture(scope="session")
def foon_data() -> Path:
    return require(_data_root(), "shared FOON data")


@pytest.fixture(scope="session")
def universal_dir(foon_data: Path) -> Path:
    return require(foon_data / "universal", "universal FOON folder")


@pytest.fixture(scope="session")
def universal_file(universal_dir: Path) -> Path:
    return require(universal_dir / "FOON.txt", "universal FOON.txt")


@pytest.fixture(scope="session")
def foon111(foon_data: Path) -> Path:
    return require(foon_data / "subgraphs" / "FOON-111", "FOON-111 subgraphs")


def require_binary(name: str) -> str:
    """Skip (or fail under CI=true) when an executable such as mpv is missing."""
    import shutil

    found = shutil.which(name)
    if not found:
        reason = f"{name} is not installed (apt-get install {name})"
        if os.environ.get("CI") == "true":
            pytest.fail(reason)
        pytest.skip(reason)
    return found


def make_clip(path: Path, *, audio: bool = False, seconds: int = 10) -> Path:
    """A 25 fps test clip made with ffmpeg (no video is committed); skips without ffmpeg."""
    import subprocess

    ffmpeg = require_binary("ffmpeg")
    args = [ffmpeg, "-loglevel", "error", "-y",
            "-f", "lavfi", "-i", f"testsrc=duration={seconds}:size=160x120:rate=25"]
    if audio:
        args += ["-f", "lavfi", "-i", f"sine=duration={seconds}", "-shortest"]
    args += ["-pix_fmt", "yuv420p", os.fspath(path)]
    subprocess.run(args, check=True, timeout=60)
    return path
