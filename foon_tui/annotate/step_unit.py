"""From a search step to the unit it came from: which workspace file, which unit.

A step's source is where its unit was written (``file:line``, the unit's first line),
as the universal FOON keeps it. The file is a workspace-relative name for the
workspace's own subgraphs; a merged universal FOON such as ``FOON.txt`` names the
files it was made from by their bare names, so a name no file has is looked up by
file name among the subgraph files (when exactly one has it). The unit is the one
that starts at that line, else the one whose lines hold it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import PurePosixPath

from ..parse import ParseResult


@dataclass(frozen=True)
class StepUnit:
    display: str  # the subgraph file, as the session names it
    unit: int  # 0-based index of the unit in that file
    start: float | None  # the unit's motion start in seconds, to seek the video to


class StepNotFound(LookupError):
    """The step's unit is not in a workspace file; ``str()`` says why, for the UI."""


def _file_for(name: str, results: Mapping[str, ParseResult]) -> str:
    if name in results:
        return name
    base = PurePosixPath(name.replace("\\", "/")).name
    same = [d for d in results if PurePosixPath(d).name == base]
    if len(same) == 1:
        return same[0]
    if same:
        raise StepNotFound(f"{name}: {len(same)} subgraph files have that name "
                           f"({', '.join(sorted(same)[:3])}); open the right one with ctrl+o")
    raise StepNotFound(f"{name} is not a subgraph file of this workspace "
                       "(it comes from a base universal FOON)")


def step_unit(file: str | None, line: int | None,
              results: Mapping[str, ParseResult]) -> StepUnit:
    """Where the step written at ``file:line`` is, among ``results`` (display -> parse)."""
    if not file:
        raise StepNotFound("the step does not say which file it came from")
    display = _file_for(file, results)
    result = results[display]
    if line is None:
        raise StepNotFound(f"{file}: the step does not say on which line its unit is")
    spans = result.unit_spans
    index = next((i for i, (first, _) in enumerate(spans) if first == line), None)
    if index is None:
        index = next((i for i, (first, last) in enumerate(spans) if first <= line <= last),
                     None)
    if index is None:
        raise StepNotFound(f"{display}:{line}: no unit there any more (the file changed); "
                           "run the search again")
    motion = result.subgraph.units[index].motion
    start = motion.spans[0].start.seconds if motion is not None and motion.spans else None
    return StepUnit(display, index, start)
