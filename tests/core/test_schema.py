"""Schemas are generated from the models; committed files must not drift."""

from __future__ import annotations

import json

import jsonschema
import pytest

from foon_tui import schema
from foon_tui.cli.commands.schema import catalogue
from foon_tui.cli.dispatch import main
from foon_tui.jsonform import to_json
from foon_tui.parse import parse_text


def test_committed_schemas_match_the_models():
    stale = schema.drifted(schema.SCHEMA_DIR, catalogue())
    assert not stale, f"schemas drifted from the models: {stale}; run 'foon schema --write'"


def test_check_reports_drift_and_the_fix(tmp_path, capsys):
    schema.write_all(tmp_path, catalogue())
    assert main(["schema", "--check", "--dir", str(tmp_path)]) == 0
    path = tmp_path / schema.filename("subgraph")
    path.write_text(path.read_text().replace('"title"', '"titel"', 1))
    assert main(["schema", "--check", "--dir", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "subgraph.v1.schema.json" in err and "foon schema --write" in err
    path.write_text(path.read_text().replace('"titel"', '"title"', 1))
    (tmp_path / schema.filename("foon-toml")).unlink()
    assert main(["schema", "--check", "--dir", str(tmp_path)]) == 1
    assert "foon-toml.v1.schema.json: out of date" in capsys.readouterr().err


def test_schemas_carry_dialect_version_and_id():
    assert {"subgraph", "object-list", "foon-toml"} <= set(catalogue())
    for name in catalogue():
        s = schema.generate(name, catalogue())
        assert s["$schema"].startswith("https://json-schema.org/")
        assert s["$id"].endswith(f"{name}.v1.schema.json")


@pytest.mark.parametrize("name", ["kitchen.json", "goal_nodes.json"])
def test_shared_object_lists_validate_against_the_schema(universal_dir, name):
    s = schema.generate("object-list")
    jsonschema.Draft202012Validator(s).validate(json.loads((universal_dir / name).read_text()))


def test_object_list_schema_rejects_bad_entries():
    s = schema.generate("object-list")
    v = jsonschema.Draft202012Validator(s)
    assert not v.is_valid([{"label": "egg", "states": "raw"}])
    assert not v.is_valid([{"states": []}])
    assert v.is_valid([{"label": "egg", "states": ["raw"], "ingredients": [], "container": None}])


def test_subgraph_json_form_validates_against_the_schema():
    text = "//\nO1\tegg\t1\nS2\twhole\nM3\tcrack\t0:01\t0:04\nO1\tegg\t1\nS4\tcracked\t[bowl]\n//\n"
    sub = parse_text(text, "egg.txt").subgraph
    s = schema.generate("subgraph")
    jsonschema.Draft202012Validator(s).validate(json.loads(to_json(sub)))
