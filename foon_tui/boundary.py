"""The FOON's pydantic models, for the boundary only: JSON Schemas and the JSON form.

The core works on the lean classes of :mod:`foon_tui.model`; these mirror them field
for field (names, defaults, descriptions, docstrings), so ``foon schema`` generates the
committed schemas, and a JSON subgraph or object list is validated here and handed to
the core as lean values. Only ``foon schema``, the JSON form and error messages of the
object lists import this module (and pydantic).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, RootModel, model_validator

from . import model

_RAW = (
    "The line as read, written back unchanged while it still says the same thing; "
    "null for nodes made in memory."
)


class _Value(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class State(_Value):
    """One state of an object, e.g. ``chopped``, ``in [bowl]``, ``contains {salt,pepper}``."""

    label: str = Field(min_length=1, description="The state's name, e.g. 'in' or 'chopped'.")
    id: int | None = Field(None, description="The S<id> of the indexed dialect.")
    related: tuple[str, ...] | None = Field(
        None, description="Objects in square brackets: one '[bowl]' or a list '[a,b]'."
    )
    ingredients: tuple[str, ...] | None = Field(
        None, description="Ingredients in braces '{a,b}', a multiset."
    )
    raw: str | None = Field(None, repr=False, description=_RAW)

    @model_validator(mode="after")
    def _one_relation(self) -> State:
        if self.related is not None and self.ingredients is not None:
            raise ValueError("a state has either [related objects] or {ingredients}, not both")
        return self


class ObjectNode(_Value):
    """An object node: label, ordered states and, in the indexed dialect, its slot's flags."""

    label: str = Field(min_length=1)
    id: int | None = Field(None, description="The O<id> of the indexed dialect.")
    motion_flag: bool | None = Field(
        None, description="Whether the object moves in this unit (indexed dialect's 0/1)."
    )
    category: str | None = Field(None, description="Optional fourth field of an indexed O line.")
    marked: bool = Field(False, description="A trailing '!' field on an indexed O line.")
    states: tuple[State, ...] = ()
    raw: str | None = Field(None, repr=False, description=_RAW)


class TimePoint(_Value):
    """One end of a time span: known seconds, or unknown (``Assumed``), with its text."""

    text: str = Field(description="The time exactly as written in the file.")
    seconds: float | None = Field(None, description="Seconds into the video; null if unknown.")
    assumed: bool = Field(False, description="True for Assumed/assumed/Assume placeholders.")


class TimeSpan(_Value):
    start: TimePoint
    end: TimePoint
    separator: Literal[",", "-"] = Field(",", description="How '<start,end>' forms join the two.")


class Motion(_Value):
    """The motion node of a unit."""

    label: str = Field(min_length=1)
    id: int | None = None
    composite: bool = Field(False, description="A trailing '*' on the label in the file.")
    spans: tuple[TimeSpan, ...] = ()
    time_form: Literal["none", "columns", "angle", "assumed"] = Field(
        "none",
        description="How times are written: none, '\\tstart\\tend' columns, '<start,end>' groups, "
        "or a single 'Assumed'.",
    )
    raw: str | None = Field(None, repr=False, description=_RAW)


class Provenance(_Value):
    """Where a unit was written: file, 1-based line of its first line, and video source."""

    file: str | None = None
    line: int | None = None
    source: str | None = None


class FunctionalUnit(_Value):
    """Input objects -> one motion -> output objects."""

    inputs: tuple[ObjectNode, ...] = ()
    motion: Motion | None = None
    outputs: tuple[ObjectNode, ...] = ()
    provenance: tuple[Provenance, ...] = ()


class Header(_Value):
    """A ``#`` line, e.g. ``# Source:\\thttp://...``; ``key`` is set for ``# Key: value`` forms."""

    text: str = Field(description="The whole line as written, without its line ending.")
    key: str | None = None
    value: str | None = None


class Subgraph(_Value):
    """A FOON file: its ``#`` lines, its units and enough layout to write it back byte for byte."""

    dialect: model.Dialect = "indexed"
    headers: tuple[Header, ...] = ()
    units: tuple[FunctionalUnit, ...] = ()
    layout: tuple[str, ...] | None = Field(
        None,
        description="Order of the file's lines: '#' for the next header, 'U' for the next unit, "
        "anything else is a literal line such as '//'. Null means canonical layout.",
    )
    newline: Literal["\n", "\r\n"] = "\n"
    final_newline: bool = True
    provenance_comments: bool = Field(
        False, description="Write a '# Provenance:' line before each unit (merged files)."
    )


class KitchenItem(_Value):
    """One entry of an object list such as ``kitchen.json`` or ``goal_nodes.json``."""

    label: str = Field(min_length=1)
    states: list[str] = Field(default_factory=list, description="Plain states only.")
    ingredients: list[str] = Field(default_factory=list)
    container: str | None = None


class ObjectList(RootModel[list[KitchenItem]]):
    """``kitchen.json`` / ``goal_nodes.json``: a JSON array of objects."""


# --- lean <-> pydantic -------------------------------------------------------------
_BOUNDARY = {cls.__name__: cls for cls in (State, ObjectNode, TimePoint, TimeSpan, Motion,
                                           Provenance, FunctionalUnit, Header, Subgraph,
                                           KitchenItem)}


def to_boundary(value):
    """A lean value (and everything in it) as the pydantic model of the same name."""
    if isinstance(value, model.Value):
        cls = _BOUNDARY[type(value).__name__]
        return cls.model_construct(**{f: to_boundary(getattr(value, f)) for f in value.FIELDS})
    if isinstance(value, tuple):
        return tuple(to_boundary(v) for v in value)
    return value


def to_lean(value):
    """A validated pydantic model (and everything in it) as the lean value of the same name."""
    if isinstance(value, BaseModel):
        cls = getattr(model, type(value).__name__)
        return cls.model_construct(**{f: to_lean(getattr(value, f)) for f in cls.FIELDS})
    if isinstance(value, tuple):
        return tuple(to_lean(v) for v in value)
    return value
