"""Shared fixtures: the third-party FOON data, found through ``helpers.data``."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers.data import data_root, require


@pytest.fixture(scope="session")
def foon_data() -> Path:
    return require(data_root(), "shared FOON data")


@pytest.fixture(scope="session")
def universal_dir(foon_data: Path) -> Path:
    return require(foon_data / "universal", "universal FOON folder")


@pytest.fixture(scope="session")
def universal_file(universal_dir: Path) -> Path:
    return require(universal_dir / "FOON.txt", "universal FOON.txt")


@pytest.fixture(scope="session")
def foon111(foon_data: Path) -> Path:
    return require(foon_data / "subgraphs" / "FOON-111", "FOON-111 subgraphs")


@pytest.fixture(autouse=True, scope="session")
def _private_cache(tmp_path_factory):
    """Every test, and every process it starts, keeps its parse cache in a temporary folder."""
    import os

    old = os.environ.get("XDG_CACHE_HOME")
    os.environ["XDG_CACHE_HOME"] = str(tmp_path_factory.mktemp("xdg-cache"))
    yield
    if old is None:
        os.environ.pop("XDG_CACHE_HOME", None)
    else:
        os.environ["XDG_CACHE_HOME"] = old
