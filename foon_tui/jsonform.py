"""The JSON form of a subgraph: the pydantic model dumped as JSON.

It carries everything the text form does (layout and raw lines included), so
text -> JSON -> text is lossless. The contract is ``schemas/subgraph.v1.schema.json``.
"""

from __future__ import annotations

from pydantic import ValidationError

from .diagnostics import Diagnostic
from .model import Subgraph


def to_json(sub: Subgraph, *, indent: int | None = 2) -> str:
    return sub.model_dump_json(indent=indent, exclude_defaults=True) + "\n"


def from_json(text: str, path: str = "<string>") -> tuple[Subgraph | None, list[Diagnostic]]:
    """Parse the JSON form; problems become diagnostics, never exceptions."""
    try:
        return Subgraph.model_validate_json(text), []
    except ValidationError as exc:
        diags = []
        for err in exc.errors()[:20]:
            where = ".".join(str(p) for p in err["loc"]) or "top level"
            diags.append(Diagnostic(path=path, line=1, col=1, code="FOON110",
                                    message=f"JSON subgraph: {where}: {err['msg'].lower()}"))
        return None, diags
