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
