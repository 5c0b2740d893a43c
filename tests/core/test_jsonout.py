"""jsonout.dumps writes the bytes json.dumps(indent=2) writes, with orjson."""

from __future__ import annotations

import json

from hypothesis import given, settings
from hypothesis import strategies as st

from foon_tui.jsonout import dumps

SCALARS = (st.none() | st.booleans() | st.integers(-(2**63), 2**63 - 1)
           | st.floats(allow_nan=True, allow_infinity=True) | st.text())
VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=4)
                      | st.dictionaries(st.text(max_size=6), inner, max_size=4), max_leaves=25)


@settings(max_examples=300, deadline=None)
@given(VALUES)
def test_same_text_as_json_dumps(value):
    assert dumps(value) == json.dumps(value, indent=2)


def test_non_ascii_tiny_floats_and_astral_characters():
    value = {"label": "crème brûlée 🍮", "states": ["\u2028", "\x1f\n\t\"\\/"],
             "seconds": 1.2e-05, "rate": 0.85, "big": 1e16, "none": None, "empty": [],
             "nested": {"e": {}}}
    assert dumps(value) == json.dumps(value, indent=2)
    assert "\\u00e8" in dumps(value) and "\\ud83c\\udf6e" in dumps(value)


def test_lone_surrogates_fall_back_to_the_standard_encoder():
    value = {"label": "bad \ud800 half", "seconds": 2e-06}
    assert dumps(value) == json.dumps(value, indent=2)
