"""``foon schema``: write or check the JSON Schemas generated from the models."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

EPILOG = """\
examples:
  foon schema subgraph                 print the subgraph schema
  foon schema --write                  regenerate schemas/*.schema.json from the models
  foon schema --check                  fail if schemas/ has drifted from the models (CI)
"""


def register(sub: argparse._SubParsersAction) -> None:
    from ..dispatch import add_command

    p = add_command(sub, "schema", help="write or check the JSON Schemas",
                    description="The JSON Schemas in schemas/ (FOON files, object lists, "
                    "foon.toml) are\ngenerated from the pydantic models.",
                    epilog=EPILOG)
    p.add_argument("name", nargs="?", help="print one schema (subgraph, object-list, ...)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--write", action="store_true", help="regenerate the schema files")
    mode.add_argument("--check", action="store_true", help="exit 1 if the files have drifted")
    p.add_argument("--dir", type=Path, help="schema folder (default: the project's schemas/)")
    p.set_defaults(func=run)


def catalogue():
    """Every schema ``foon schema`` writes: the core's and the workspace's ``foon.toml``."""
    from ... import schema

    def config():
        from ...annotate.config import Config

        return Config

    return {**schema.SCHEMAS, "foon-toml": (config, "foon.toml: the settings of a FOON workspace")}


def run(args: argparse.Namespace) -> int:
    from ... import schema

    schemas = catalogue()
    directory = args.dir or schema.SCHEMA_DIR
    if args.write:
        for path in schema.write_all(directory, schemas):
            print(f"wrote {path}")
        return 0
    if args.check:
        stale = schema.drifted(directory, schemas)
        for path in stale:
            print(f"{path}: out of date with the models", file=sys.stderr)
        if stale:
            print("run 'foon schema --write' to regenerate", file=sys.stderr)
            return 1
        print(f"all {len(schemas)} schemas are up to date")
        return 0
    if args.name:
        if args.name not in schemas:
            names = ", ".join(schemas)
            print(f"unknown schema '{args.name}' (choose one of: {names})", file=sys.stderr)
            return 2
        sys.stdout.write(schema.render(args.name, schemas))
        return 0
    for name in schemas:
        print(f"{name}\t{schema.filename(name)}")
    return 0
