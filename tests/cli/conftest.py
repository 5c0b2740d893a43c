"""Fixtures shared by the CLI tests."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.helpers.fixtures import fixture_json, foon_text

FOON = foon_text("soup-universal.txt")
KITCHEN = fixture_json("foon/soup-kitchen.json")


@pytest.fixture()
def foon_dir(tmp_path: Path) -> Path:
    (tmp_path / "universal.txt").write_text(FOON)
    (tmp_path / "kitchen.json").write_text(json.dumps(KITCHEN))
    (tmp_path / "utensils.txt").write_text("pot\nbowl\n")
    (tmp_path / "motion.txt").write_text("boil\t0.9\nheat\t0.8\nturn on\t0.95\npour\t0.7\n")
    return tmp_path
