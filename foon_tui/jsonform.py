"""The JSON form of a subgraph: the boundary's pydantic model dumped as JSON.

It carries everything the text form does (layout and raw lines included), so
text -> JSON -> text is lossless. The contract is ``schemas/subgraph.v1.schema.json``.
"""

from __future__ import annotations

from pydantic import ValidationError

from . import boundary
from .diagnostics import Diagnostic
from .model import Subgraph
from .names import name_problem, shorten, subgraph_problems


def to_json(sub: Subgraph, *, indent: int | None = 2) -> str:
    dumped = boundary.to_boundary(sub).model_dump_json(indent=indent, exclude_defaults=True)
    return dumped + "\n"


def from_json(text: str, path: str = "<string>") -> tuple[Subgraph | None, list[Diagnostic]]:
    """Parse the JSON form; problems become diagnostics, never exceptions.

    Text that the FOON text form could not hold (a name with a tab or line break, a raw
    line or header of several lines, a provenance name with a line break) is refused
    here, so nothing read from JSON can write units of its own.
    """
    try:
        sub = boundary.to_lean(boundary.Subgraph.model_validate_json(text))
    except ValidationError as exc:
        diags = []
        for err in exc.errors()[:20]:
            where = ".".join(str(p) for p in err["loc"]) or "top level"
            diags.append(Diagnostic(path=path, line=1, col=1, code="FOON110",
                                    message=f"JSON subgraph: {where}: {err['msg'].lower()}"))
        return None, diags
    except (ValueError, RecursionError) as exc:  # e.g. nested too deeply for the parser
        return None, [Diagnostic(path=path, line=1, col=1, code="FOON110",
                                 message=f"JSON subgraph: {shorten(str(exc), 80).lower()}")]
    problems = [m for _, m in subgraph_problems(sub, strict=False)]
    for u in sub.units:
        for p in u.provenance:
            for field in (p.file, p.source):
                if field is not None and name_problem(field, strict=False):
                    problems.append(f"provenance {shorten(field)!r} holds a tab or line break")
    if problems:
        return None, [Diagnostic(path=path, line=1, col=1, code="FOON114",
                                 message=f"JSON subgraph: {m}") for m in problems[:20]]
    return sub, []
