"""JSON Schemas generated from the boundary's pydantic models, the single source.

The exported schemas describe shapes only; rules across fields (an end before
its start, one id with two labels) need the models, so validation always runs
through them (``foon validate``).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path

from pydantic import BaseModel

from .boundary import ObjectList, Subgraph
from .model import SCHEMA_VERSION

DRAFT = "https://json-schema.org/draft/2020-12/schema"
ID_BASE = "urn:foon-tui:schema:"
SCHEMA_DIR = Path(__file__).resolve().parent.parent / "schemas"


# name -> (model factory, title). The CLI adds the schemas of the upper layers
# (foon_tui.cli.commands.schema.catalogue), since the core imports none of them.
Catalogue = Mapping[str, tuple[Callable[[], type[BaseModel]], str]]
SCHEMAS: Catalogue = {
    "subgraph": (lambda: Subgraph, "FOON subgraph (JSON form)"),
    "object-list": (lambda: ObjectList, "FOON object list (kitchen.json, goal_nodes.json)"),
}


def filename(name: str) -> str:
    return f"{name}.v{SCHEMA_VERSION}.schema.json"


def generate(name: str, schemas: Catalogue = SCHEMAS) -> dict:
    factory, title = schemas[name]
    body = factory().model_json_schema(mode="validation")
    schema = {"$schema": DRAFT, "$id": f"{ID_BASE}{filename(name)}", "title": title}
    schema.update({k: v for k, v in body.items() if k != "title"})
    return schema


def render(name: str, schemas: Catalogue = SCHEMAS) -> str:
    return json.dumps(generate(name, schemas), indent=2, sort_keys=False, ensure_ascii=False) + "\n"


def write_all(directory: Path = SCHEMA_DIR, schemas: Catalogue = SCHEMAS) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for name in schemas:
        path = directory / filename(name)
        path.write_text(render(name, schemas), encoding="utf-8")
        written.append(path)
    return written


def drifted(directory: Path = SCHEMA_DIR, schemas: Catalogue = SCHEMAS) -> list[str]:
    """Schema files that differ from what the models generate (missing ones included)."""
    out = []
    for name in schemas:
        path = directory / filename(name)
        try:
            current = path.read_text(encoding="utf-8")
        except OSError:
            current = None
        if current != render(name, schemas):
            out.append(str(path))
    return out
