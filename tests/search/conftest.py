"""Fixtures shared by the search tests."""

from __future__ import annotations

import json

import pytest

from foon_tui.files import load
from foon_tui.search import Kitchen, PreparedFoon
from foon_tui.tables import load_motion_rates, load_object_list, load_utensils
from tests.helpers.checker import foon_units, obj_key


@pytest.fixture(scope="module")
def world(universal_dir):
    index, results, missing = load([universal_dir / "FOON.txt"])
    assert not missing and all(r.ok for r in results)
    kitchen_json = json.loads((universal_dir / "kitchen.json").read_text())
    return {
        "prepared": PreparedFoon(index),
        "universal": foon_units(index),
        "kitchen_keys": {obj_key(k) for k in kitchen_json},
        "kitchen": Kitchen(load_object_list(universal_dir / "kitchen.json")),
        "utensils": set(load_utensils(universal_dir / "utensils.txt")),
        "rates": load_motion_rates(universal_dir / "motion.txt").rates,
        "goals": load_object_list(universal_dir / "goal_nodes.json"),
    }
