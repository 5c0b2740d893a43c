"""The FOON data model: objects, states, motions, functional units, subgraphs.

Models are immutable values: edits make new ones with ``model_copy(update=...)``,
so a parsed object can be shared between units and between the universal FOON and
the file it came from. They are plain ``__slots__`` classes (a third of the memory
of pydantic models and no validation cost per node); the pydantic mirrors that
generate the JSON Schemas and validate the JSON form live in :mod:`foon_tui.boundary`.

Identity keys (``.key``) follow the FOON definition: an object is its label and
its states (with their related objects or ingredients), order-insensitive, with
ingredients as a multiset; a unit is its motion label and the multisets of its
inputs and outputs. IDs, motion flags, times and provenance are not identity.
Object keys are interned: equal objects share one key tuple.
"""

from __future__ import annotations

from operator import attrgetter
from typing import ClassVar, Literal

SCHEMA_VERSION = "1"

Dialect = Literal["indexed", "unindexed"]

StateKey = tuple[str, str, tuple[str, ...]]
ObjectKey = tuple[str, tuple[StateKey, ...]]
UnitKey = tuple[str, tuple[ObjectKey, ...], tuple[ObjectKey, ...]]

_set = object.__setattr__
_new = object.__new__

# Equal object keys share one tuple (memory at a million units); cleared when it grows
# past what any real FOON needs, which only costs sharing, never correctness.
_KEYS: dict[tuple, tuple] = {}
_KEYS_LIMIT = 1_000_000


def forget_interned_keys() -> None:
    """Empty the table of interned keys (benchmarks: to time keying as a new process does)."""
    _KEYS.clear()


def intern_key(key: tuple) -> tuple:
    """The one tuple equal to ``key`` (hashed once: a nested tuple keeps no hash)."""
    if len(_KEYS) >= _KEYS_LIMIT:
        _KEYS.clear()
    return _KEYS.setdefault(key, key)


class Value:
    """Base of the immutable values: equality, hash, copy and dump by their fields.

    ``FIELDS`` lists a class's fields in schema order; ``_CACHES`` its cached slots
    (identity key, renderings), which a copy does not carry over.
    """

    __slots__ = ()
    FIELDS: tuple[str, ...] = ()
    DEFAULTS: ClassVar[dict] = {}  # filled in by _value_class from __init__
    _CACHES: tuple[str, ...] = ()
    _REPR_SKIP: frozenset[str] = frozenset({"raw"})
    _values = staticmethod(lambda self: ())

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable; use model_copy(update=...)")

    def __delattr__(self, name):
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return self is other or self._values(self) == other._values(other)

    def __hash__(self):
        return hash((type(self).__name__, self._values(self)))

    def __repr__(self) -> str:
        shown = ", ".join(f"{f}={getattr(self, f)!r}" for f in self.FIELDS
                          if f not in self._REPR_SKIP)
        return f"{type(self).__name__}({shown})"

    def __getstate__(self):
        return self._values(self)

    def __setstate__(self, state):
        for f, v in zip(self.FIELDS, state):
            _set(self, f, v)
        for c in self._CACHES:
            _set(self, c, None)

    @classmethod
    def model_construct(cls, **values):
        """A value from trusted fields, without checks (missing ones take their default)."""
        new = _new(cls)
        defaults = cls.DEFAULTS
        for f in cls.FIELDS:
            _set(new, f, values[f] if f in values else _default(defaults[f]))
        for c in cls._CACHES:
            _set(new, c, None)
        return new

    def model_copy(self, *, update: dict | None = None, deep: bool = False):
        """A copy with ``update`` applied; cached keys and renderings are not carried over."""
        cls = type(self)
        new = _new(cls)
        update = update or {}
        for name in update:
            if name not in cls.DEFAULTS:
                raise ValueError(f"{cls.__name__} has no field {name!r}")
        for f in cls.FIELDS:
            _set(new, f, update[f] if f in update else getattr(self, f))
        for c in cls._CACHES:
            _set(new, c, None)
        return new

    def model_dump(self, *, mode: str = "python", exclude=None) -> dict:
        """The fields as a dict, nested values as dicts (``mode="json"``: tuples as lists)."""
        skip = exclude or ()
        return {f: _dump(getattr(self, f), mode) for f in self.FIELDS if f not in skip}


def _default(value):
    return value() if callable(value) else value


def _dump(value, mode: str):
    if isinstance(value, Value):
        return value.model_dump(mode=mode)
    if isinstance(value, (tuple, list)):
        items = [_dump(v, mode) for v in value]
        return items if mode == "json" or isinstance(value, list) else tuple(items)
    if isinstance(value, dict):
        return {k: _dump(v, mode) for k, v in value.items()}
    return value


def _value_class(cls):
    """Fill in ``_values`` (the fields as one tuple) from ``FIELDS``, and ``DEFAULTS``
    from ``__init__``, whose arguments are the fields in order (None: no default)."""
    fields = cls.FIELDS
    getter = attrgetter(*fields) if len(fields) > 1 else (lambda self: (getattr(self, fields[0]),))
    cls._values = staticmethod(getter)
    code, given = cls.__init__.__code__, cls.__init__.__defaults__ or ()
    names = code.co_varnames[1:code.co_argcount]
    if names != fields:  # DEFAULTS and model_construct would pair values with wrong fields
        raise TypeError(f"{cls.__name__}.__init__ takes {names}, not FIELDS {fields}")
    cls.DEFAULTS = dict.fromkeys(fields) | dict(zip(fields[len(fields) - len(given):], given))
    return cls


def _store(self, *values) -> None:
    """Set a new value's fields, in ``FIELDS`` order, and clear its caches (for the classes
    built now and then; those the parser builds by the thousand fill in their slots class)."""
    cls = type(self)
    for f, v in zip(cls.FIELDS, values):
        _set(self, f, v)
    for c in cls._CACHES:
        _set(self, c, None)


class _cached_key:
    """A value's identity key: worked out on first use by ``compute``, which keeps it in
    the value's ``_key`` slot (the unit's key calls its objects' directly: one call each
    instead of three)."""

    __slots__ = ("compute",)

    def __init__(self, compute) -> None:
        self.compute = compute

    def __get__(self, value, cls=None):
        if value is None:
            return self
        return value._key or self.compute(value)


# Identity keys, each kept in its value's _key slot once worked out (see _cached_key).
def _state_key(s: State) -> StateKey:
    if s.ingredients is not None:
        k = (s.label, "{", tuple(sorted(s.ingredients)))
    elif s.related is not None:
        k = (s.label, "[", tuple(sorted(s.related)))
    else:
        k = (s.label, "", ())
    _set(s, "_key", k)
    return k


def _object_key(o: ObjectNode) -> ObjectKey:
    states = o.states  # most objects have one or two states: no list, no sort
    if len(states) == 1:
        s = states[0]
        keys: tuple = (s._key or _state_key(s),)
    elif states:
        keys = tuple(sorted([s._key or _state_key(s) for s in states]))
    else:
        keys = ()
    k = intern_key((o.label, keys))
    _set(o, "_key", k)
    return k


def unit_key(u: FunctionalUnit) -> UnitKey:
    """``u.key`` (what the descriptor calls when the key is not worked out yet)."""
    # An object's cached key is read straight from its slot when it is there.
    inputs = [o._key or _object_key(o) for o in u.inputs]
    inputs.sort()
    outputs = u.outputs
    if len(outputs) == 1:
        o = outputs[0]
        outs: tuple = (o._key or _object_key(o),)
    else:
        keys = [o._key or _object_key(o) for o in outputs]
        keys.sort()
        outs = tuple(keys)
    m = u.motion
    k = (m.label if m is not None else "", tuple(inputs), outs)
    _set(u, "_key", k)
    return k


def _label(cls: str, label) -> str:
    if not isinstance(label, str) or not label:
        raise ValueError(f"{cls} label must be a non-empty string")
    return label


# The classes the parser builds by the thousand hold their slots (and FIELDS, the fields
# in schema order) in a plain base class. Their __init__ fills a new value in as that
# class, with plain assignments (a third of the cost of object.__setattr__ each: 0.38
# instead of 0.94 µs for an object node), then gives it its own class back, whose
# __setattr__ refuses every change.
class _StateSlots:
    FIELDS = ("label", "id", "related", "ingredients", "raw")
    __slots__ = (*FIELDS, "_key")


@_value_class
class State(_StateSlots, Value):
    """One state of an object, e.g. ``chopped``, ``in [bowl]``, ``contains {salt,pepper}``."""

    __slots__ = ()
    _CACHES = ("_key",)

    def __init__(self, label: str, id: int | None = None,
                 related: tuple[str, ...] | None = None,
                 ingredients: tuple[str, ...] | None = None, raw: str | None = None) -> None:
        if related is not None and ingredients is not None:
            raise ValueError("a state has either [related objects] or {ingredients}, not both")
        cls = self.__class__
        _set(self, "__class__", _StateSlots)
        self.label = _label("state", label)
        self.id = id
        self.related = None if related is None else tuple(related)
        self.ingredients = None if ingredients is None else tuple(ingredients)
        self.raw = raw
        self._key = None
        self.__class__ = cls

    key = _cached_key(_state_key)


def state_text(s: State) -> str:
    """A state as a person reads it: ``chopped``, ``in [bowl]``, ``contains {a,b}``."""
    if s.related is not None:
        return f"{s.label} [{','.join(s.related)}]"
    if s.ingredients is not None:
        return f"{s.label} {{{','.join(s.ingredients)}}}"
    return s.label


class _ObjectNodeSlots:
    FIELDS = ("label", "id", "motion_flag", "category", "marked", "states", "raw")
    __slots__ = (*FIELDS, "_key", "_memo")


@_value_class
class ObjectNode(_ObjectNodeSlots, Value):
    """An object node: label, ordered states and, in the indexed dialect, its slot's flags."""

    __slots__ = ()
    _CACHES = ("_key", "_memo")

    def __init__(self, label: str, id: int | None = None, motion_flag: bool | None = None,
                 category: str | None = None, marked: bool = False,
                 states: tuple[State, ...] = (), raw: str | None = None) -> None:
        cls = self.__class__
        _set(self, "__class__", _ObjectNodeSlots)
        self.label = _label("object", label)
        self.id = id
        self.motion_flag = motion_flag
        self.category = category
        self.marked = marked
        self.states = tuple(states)
        self.raw = raw
        self._key = None
        self._memo = None
        self.__class__ = cls

    key = _cached_key(_object_key)

    def memo(self) -> dict:
        """Per-node store for values derived from it (renderings); a copy starts empty."""
        m = self._memo
        if m is None:
            m = {}
            _set(self, "_memo", m)
        return m

    @property
    def container(self) -> str | None:
        """The object named by an ``in [x]`` state, if any."""
        for s in self.states:
            if s.label == "in" and s.related and len(s.related) == 1:
                return s.related[0]
        return None


@_value_class
class TimePoint(Value):
    """One end of a time span: known seconds, or unknown (``Assumed``), with its text."""

    FIELDS = ("text", "seconds", "assumed")
    __slots__ = FIELDS

    def __init__(self, text: str, seconds: float | None = None, assumed: bool = False) -> None:
        _store(self, text, seconds, assumed)

    @property
    def known(self) -> bool:
        return self.seconds is not None


class _TimeSpanSlots:
    FIELDS = ("start", "end", "separator")
    __slots__ = FIELDS


@_value_class
class TimeSpan(_TimeSpanSlots, Value):
    __slots__ = ()

    def __init__(self, start: TimePoint, end: TimePoint,
                 separator: Literal[",", "-"] = ",") -> None:
        cls = self.__class__
        _set(self, "__class__", _TimeSpanSlots)
        self.start = start
        self.end = end
        self.separator = separator
        self.__class__ = cls


class _MotionSlots:
    FIELDS = ("label", "id", "composite", "spans", "time_form", "raw")
    __slots__ = FIELDS


@_value_class
class Motion(_MotionSlots, Value):
    """The motion node of a unit."""

    __slots__ = ()

    def __init__(self, label: str, id: int | None = None, composite: bool = False,
                 spans: tuple[TimeSpan, ...] = (),
                 time_form: Literal["none", "columns", "angle", "assumed"] = "none",
                 raw: str | None = None) -> None:
        cls = self.__class__
        _set(self, "__class__", _MotionSlots)
        self.label = _label("motion", label)
        self.id = id
        self.composite = composite
        self.spans = tuple(spans)
        self.time_form = time_form
        self.raw = raw
        self.__class__ = cls


class _ProvenanceSlots:
    FIELDS = ("file", "line", "source")
    __slots__ = FIELDS


@_value_class
class Provenance(_ProvenanceSlots, Value):
    """Where a unit was written: file, 1-based line of its first line, and video source."""

    __slots__ = ()

    def __init__(self, file: str | None = None, line: int | None = None,
                 source: str | None = None) -> None:
        cls = self.__class__
        _set(self, "__class__", _ProvenanceSlots)
        self.file = file
        self.line = line
        self.source = source
        self.__class__ = cls

    def __str__(self) -> str:
        return f"{self.file or '<unknown>'}:{self.line or 0}"


class _FunctionalUnitSlots:
    FIELDS = ("inputs", "motion", "outputs", "provenance")
    __slots__ = (*FIELDS, "_key")


@_value_class
class FunctionalUnit(_FunctionalUnitSlots, Value):
    """Input objects -> one motion -> output objects."""

    __slots__ = ()
    _CACHES = ("_key",)

    def __init__(self, inputs: tuple[ObjectNode, ...] = (), motion: Motion | None = None,
                 outputs: tuple[ObjectNode, ...] = (),
                 provenance: tuple[Provenance, ...] = ()) -> None:
        cls = self.__class__
        _set(self, "__class__", _FunctionalUnitSlots)
        self.inputs = tuple(inputs)
        self.motion = motion
        self.outputs = tuple(outputs)
        self.provenance = tuple(provenance)
        self._key = None
        self.__class__ = cls

    key = _cached_key(unit_key)


@_value_class
class Header(Value):
    """A ``#`` line, e.g. ``# Source:\\thttp://...``; ``key`` is set for ``# Key: value`` forms."""

    FIELDS = ("text", "key", "value")
    __slots__ = FIELDS

    def __init__(self, text: str, key: str | None = None, value: str | None = None) -> None:
        _store(self, text, key, value)

    @classmethod
    def of(cls, key: str, value: str) -> Header:
        """The ``# key:<TAB>value`` line, as the parser reads it back."""
        return cls(f"# {key}:\t{value}", key, value)


@_value_class
class Subgraph(Value):
    """A FOON file: its ``#`` lines, its units and enough layout to write it back byte for byte."""

    FIELDS = ("dialect", "headers", "units", "layout", "newline", "final_newline",
              "provenance_comments")
    __slots__ = FIELDS

    def __init__(self, dialect: Dialect = "indexed", headers: tuple[Header, ...] = (),
                 units: tuple[FunctionalUnit, ...] = (), layout: tuple[str, ...] | None = None,
                 newline: Literal["\n", "\r\n"] = "\n", final_newline: bool = True,
                 provenance_comments: bool = False) -> None:
        if dialect not in ("indexed", "unindexed"):
            raise ValueError(f"dialect must be 'indexed' or 'unindexed', not {dialect!r}")
        _store(self, dialect, tuple(headers), tuple(units),
               None if layout is None else tuple(layout), newline, final_newline,
               provenance_comments)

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


@_value_class
class KitchenItem(Value):
    """One entry of an object list such as ``kitchen.json`` or ``goal_nodes.json``."""

    FIELDS = ("label", "states", "ingredients", "container")
    __slots__ = FIELDS

    def __init__(self, label: str, states: list[str] | None = None,
                 ingredients: list[str] | None = None, container: str | None = None) -> None:
        _store(self, _label("object list entry", label), list(states or ()),
               list(ingredients or ()), container)

    __hash__ = None  # its lists make it a mutable-looking value, as before


class MotionRates:
    """Motion success rates, ``label<TAB>rate`` per line as in ``motion.txt``."""

    __slots__ = ("rates",)

    def __init__(self, rates: dict[str, float] | None = None) -> None:
        self.rates = dict(rates or {})

    def __eq__(self, other):
        return isinstance(other, MotionRates) and self.rates == other.rates

    __hash__ = None

    def __repr__(self) -> str:
        return f"MotionRates(rates={self.rates!r})"

    def get(self, motion: str) -> float | None:
        return self.rates.get(motion)
