"""foon.toml: the models are the one source of its template, its schema and the README block."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import jsonschema
import pytest

from foon_tui import schema
from foon_tui.annotate.config import Config, config_template, parse_config, readme_block
from foon_tui.cli.commands.schema import catalogue

REPO = Path(__file__).resolve().parents[2]


def _sections():
    return [(name, f.annotation) for name, f in Config.model_fields.items() if name != "keys"]


def test_every_setting_has_a_title_and_a_description():
    for section, model in _sections():
        for key, field in model.model_fields.items():
            assert field.title and field.description, f"[{section}] {key}"


def test_template_has_every_setting_with_its_description_above_it():
    text = config_template()
    for section, model in _sections():
        for key, field in model.model_fields.items():
            at = text.index(f"\n{key} = ", text.index(f"[{section}]"))
            above = text[:at].rsplit("\n\n", 1)[-1]
            assert field.description.split()[0] in above, f"[{section}] {key}"


def test_readme_block_is_the_generated_one():
    readme = (REPO / "README.md").read_text()
    m = re.search(r"`foon init` writes them all.*?```toml\n(.*?)```", readme, re.S)
    assert m, "the README has no foon.toml block"
    assert m.group(1) == readme_block(), (
        "the README's foon.toml block drifted from foon_tui/annotate/config.py; replace it "
        "with the output of: python -c 'from foon_tui.annotate.config import readme_block; "
        "print(readme_block(), end=\"\")'")


def test_readme_block_reads_back_as_the_defaults():
    assert parse_config(readme_block()) == Config()


@pytest.fixture(scope="module")
def validator():
    return jsonschema.Draft202012Validator(schema.generate("foon-toml", catalogue()))


def test_schema_accepts_the_template_and_the_demo(validator):
    validator.validate(tomllib.loads(config_template()))
    validator.validate(tomllib.loads((REPO / "data/demo/foon.toml").read_text()))
    validator.validate({"workspace": {"subgraphs": "mine"}, "video": {"mpv_args": "--mute=yes"},
                        "keys": {"save": "ctrl+s,f2"}})


@pytest.mark.parametrize("doc", [
    {"workspace": {"subgrafs": ["x"]}},
    {"editor": {"dialect": "json"}},
    {"video": {"marks_log": "maybe"}},
    {"video": {"reaction_offset_ms": 20_000}},
    {"keys": {"save": 1}},
    {"vidoe": {}},
])
def test_schema_rejects_what_the_models_reject(validator, doc):
    assert not validator.is_valid(doc)
    with pytest.raises(Exception):
        Config.model_validate(doc)


def test_schema_carries_the_descriptions(validator):
    video = validator.schema["$defs"]["VideoSection"]["properties"]["reaction_offset_ms"]
    assert "reaction time" in video["description"] and video["default"] == 0
