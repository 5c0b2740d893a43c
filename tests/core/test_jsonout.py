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


def test_search_json_is_what_json_dumps_writes_non_ascii_included(tmp_path, capsys):
    from foon_tui.cli.dispatch import main

    foon = tmp_path / "FOON.txt"
    foon.write_text("//\nO\tcrème\nS\tfraîche\nM\tfouetter\nO\tcrème\nS\tfouettée 🍦\n//\n",
                    encoding="utf-8")
    (tmp_path / "kitchen.json").write_text(
        '[{"label": "crème", "states": ["fraîche"], "ingredients": [], "container": null}]',
        encoding="utf-8")
    (tmp_path / "utensils.txt").write_text("")
    goal = '{"label": "crème", "states": ["fouettée 🍦"], "ingredients": [], "container": null}'
    assert main(["search", "--foon", str(foon), "--goal-json", goal, "--format", "json",
                 "--no-cache"]) == 0
    out = capsys.readouterr().out
    data = json.loads(out)
    assert data["units"][0]["outputs"][0]["states"] == ["fouettée 🍦"]
    assert out == json.dumps(data, indent=2) + "\n"
    assert out.isascii() and "\\u00e8" in out and "\\ud83c\\udf66" in out
