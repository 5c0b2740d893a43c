"""Where the shared third-party FOON data lives, and skipping (or failing under CI) without it."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def data_root() -> Path:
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
