"""The FOON data model: objects, states, motions, functional units, subgraphs.

Models are immutable values (``frozen``): edits make new ones with
``model_copy(update=...)``, so a parsed object can be shared between units and
between the universal FOON and the file it came from.

Identity keys (``.key``) follow the FOON definition: an object is its label and
its states (with their related objects or ingredients), order-insensitive, with
ingredients as a multiset; a unit is its motion label and the multisets of its
inputs and outputs. IDs, motion flags, times and provenance are not identity.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, RootModel, model_validator

SCHEMA_VERSION = "1"

Dialect = Literal["indexed", "unindexed"]

StateKey = tuple[str, str, tuple[str, ...]]
ObjectKey = tuple[str, tuple[StateKey, ...]]
UnitKey = tuple[str, tuple[ObjectKey, ...], tuple[ObjectKey, ...]]


_RAW = (
    "The line as read, written back unchanged while it still says the same thing; "
    "null for nodes made in memory."
)


class cached_key:
    """Like functools.cached_property, without its lock (identity keys are hot in merges)."""

    def __init__(self, fn) -> None:
        self.fn = fn
        self.name = fn.__name__
        self.__doc__ = fn.__doc__

    def __get__(self, obj, cls=None):
        if obj is None:
            return self
        value = self.fn(obj)
        obj.__dict__[self.name] = value
        return value


class _Value(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", ignored_types=(cached_key,))

    def model_copy(self, *, update=None, deep: bool = False):
        # pydantic copies __dict__ whole, which would carry cached keys and renderings
        # over to a value whose fields the update changed.
        copied = super().model_copy(update=update, deep=deep)
        fields = type(self).model_fields
        for name in [n for n in copied.__dict__ if n not in fields]:
            del copied.__dict__[name]
        return copied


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

    @cached_key
    def key(self) -> StateKey:
        if self.ingredients is not None:
            return (self.label, "{", tuple(sorted(self.ingredients)))
        if self.related is not None:
            return (self.label, "[", tuple(sorted(self.related)))
        return (self.label, "", ())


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

    @cached_key
    def key(self) -> ObjectKey:
        return (self.label, tuple(sorted(s.key for s in self.states)))

    @property
    def container(self) -> str | None:
        """The object named by an ``in [x]`` state, if any."""
        for s in self.states:
            if s.label == "in" and s.related and len(s.related) == 1:
                return s.related[0]
        return None


class TimePoint(_Value):
    """One end of a time span: known seconds, or unknown (``Assumed``), with its text."""

    text: str = Field(description="The time exactly as written in the file.")
    seconds: float | None = Field(None, description="Seconds into the video; null if unknown.")
    assumed: bool = Field(False, description="True for Assumed/assumed/Assume placeholders.")

    @property
    def known(self) -> bool:
        return self.seconds is not None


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

    def __str__(self) -> str:
        return f"{self.file or '<unknown>'}:{self.line or 0}"


class FunctionalUnit(_Value):
    """Input objects -> one motion -> output objects."""

    inputs: tuple[ObjectNode, ...] = ()
    motion: Motion | None = None
    outputs: tuple[ObjectNode, ...] = ()
    provenance: tuple[Provenance, ...] = ()

    @cached_key
    def key(self) -> UnitKey:
        return (
            self.motion.label if self.motion else "",
            tuple(sorted(o.key for o in self.inputs)),
            tuple(sorted(o.key for o in self.outputs)),
        )


class Header(_Value):
    """A ``#`` line, e.g. ``# Source:\\thttp://...``; ``key`` is set for ``# Key: value`` forms."""

    text: str = Field(description="The whole line as written, without its line ending.")
    key: str | None = None
    value: str | None = None


class Subgraph(_Value):
    """A FOON file: its ``#`` lines, its units and enough layout to write it back byte for byte."""

    dialect: Dialect = "indexed"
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

    def header(self, key: str) -> list[str]:
        """Values of every ``# key:`` header, e.g. ``header('Source')``."""
        k = key.lower()
        return [h.value or "" for h in self.headers if h.key and h.key.lower() == k]

    # Edits keep the layout so that untouched lines are written back unchanged.
    def with_unit(self, index: int, unit: FunctionalUnit) -> Subgraph:
        units = list(self.units)
        units[index] = unit
        return self.model_copy(update={"units": tuple(units)})

    def with_unit_added(self, unit: FunctionalUnit, index: int | None = None) -> Subgraph:
        units = list(self.units)
        index = len(units) if index is None else index
        units.insert(index, unit)
        layout = None
        if self.layout is not None:
            layout = list(self.layout)
            pos = _unit_token(layout, index)
            if pos is None:  # appended after the last unit
                if not layout or layout[-1].strip() != "//":
                    layout.append("//")
                layout += ["U", "//"]
            else:
                layout[pos:pos] = ["U", "//"]
            layout = tuple(layout)
        return self.model_copy(update={"units": tuple(units), "layout": layout})

    def with_unit_removed(self, index: int) -> Subgraph:
        units = list(self.units)
        del units[index]
        layout = None
        if self.layout is not None:
            layout = list(self.layout)
            pos = _unit_token(layout, index)
            if pos is not None:
                end = pos + 1
                if end < len(layout) and layout[end].strip() == "//":
                    end += 1
                del layout[pos:end]
            layout = tuple(layout)
        return self.model_copy(update={"units": tuple(units), "layout": layout})


def _unit_token(layout: list[str], index: int) -> int | None:
    seen = -1
    for pos, tok in enumerate(layout):
        if tok == "U":
            seen += 1
            if seen == index:
                return pos
    return None


class KitchenItem(_Value):
    """One entry of an object list such as ``kitchen.json`` or ``goal_nodes.json``."""

    label: str = Field(min_length=1)
    states: list[str] = Field(default_factory=list, description="Plain states only.")
    ingredients: list[str] = Field(default_factory=list)
    container: str | None = None


class ObjectList(RootModel[list[KitchenItem]]):
    """``kitchen.json`` / ``goal_nodes.json``: a JSON array of objects."""


class MotionRates(_Value):
    """Motion success rates, ``label<TAB>rate`` per line as in ``motion.txt``."""

    rates: dict[str, float] = Field(default_factory=dict)

    def get(self, motion: str) -> float | None:
        return self.rates.get(motion)
