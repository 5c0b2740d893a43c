"""Fixtures shared by the CLI tests."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.cli.test_search_cli import FOON, KITCHEN


@pytest.fixture()
def foon_dir(tmp_path: Path) -> Path:
    (tmp_path / "universal.txt").write_text(FOON)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    (tmp_path / "utensils.txt").write_text("pot\nbowl\n")
    (tmp_path / "motion.txt").write_text("boil\t0.9\nheat\t0.8\nturn on\t0.95\npour\t0.7\n")
    return tmp_path
