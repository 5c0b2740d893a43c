"""What every fuzz case must hold, for the hypothesis test and benchmarks/fuzz.py."""

from __future__ import annotations

from pathlib import Path

from foon_tui.merge import merge_paths, merged_subgraph
from foon_tui.parse import parse_bytes, parse_text, read_file
from foon_tui.validate import validate, validate_unit_text
from foon_tui.write import write_text


class Violation(AssertionError):
    """A case broke a property (as opposed to crashing)."""


def _content(units) -> list:
    return [u.key for u in units if u.inputs or u.motion or u.outputs]


def check_case(data: bytes, folder: Path) -> None:
    """Raise (an exception = a crash, :class:`Violation` = a broken property)."""
    result = parse_bytes(data, "case.txt")
    validate(result)
    if result.text_lines:
        validate_unit_text("\n".join(result.text_lines[:40]) + "\n")  # the editor's path
    text = write_text(result.subgraph)
    again = parse_text(text, "again.txt")
    if _content(again.subgraph.units) != _content(result.subgraph.units):
        raise Violation("writing and reading back changed the units")
    source = folder / "case.txt"
    source.write_bytes(data)
    merged = merge_paths([source], skip_invalid=True)
    out = folder / "merged.txt"
    out.write_text(write_text(merged_subgraph(merged.index)), encoding="utf-8")
    errors = [d for d in validate(read_file(out)) if d.is_error]
    if errors:
        raise Violation(f"merged output has errors: {errors[0]}")
    if source.read_bytes() != data:
        raise Violation("the input file was changed")
