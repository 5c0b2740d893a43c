"""The model's value classes: fields, defaults, cached keys and header lines."""

from __future__ import annotations

import pytest

from foon_tui.model import (
    FunctionalUnit,
    Header,
    Motion,
    ObjectNode,
    State,
    Subgraph,
    TimePoint,
    Value,
    _store,
    _value_class,
)
from foon_tui.parse import parse_text
from foon_tui.write import write_text


def test_defaults_come_from_init_and_a_class_whose_init_is_not_its_fields_is_refused():
    assert TimePoint.DEFAULTS == {"text": None, "seconds": None, "assumed": False}
    assert TimePoint.model_construct(text="0:05") == TimePoint("0:05")

    class Swapped(Value):
        FIELDS = ("a", "b")
        __slots__ = FIELDS

        def __init__(self, b, a=None) -> None:
            _store(self, a, b)

    with pytest.raises(TypeError, match="Swapped.__init__ takes"):
        _value_class(Swapped)


@pytest.mark.parametrize("value", [
    State("in", 1, ("bowl",)), ObjectNode("egg", 1, True, states=(State("raw"),)),
    Motion("crack", 2), FunctionalUnit((ObjectNode("egg"),), Motion("crack")),
])
def test_values_built_through_their_slots_class_are_their_own_class_and_frozen(value):
    """The parser's classes fill in a new value as their slots class, then freeze it."""
    assert type(value).__mro__[1].__name__ == f"_{type(value).__name__}Slots"
    assert type(value).__slots__ == ()
    with pytest.raises(AttributeError, match="immutable"):
        value.id = 7
    with pytest.raises(AttributeError, match="immutable"):
        delattr(value, value.FIELDS[0])
    assert value.model_copy() == value and type(value.model_copy()) is type(value)


def test_a_value_refused_while_built_raises_and_the_class_is_unchanged():
    with pytest.raises(ValueError, match="label"):
        ObjectNode("")
    with pytest.raises(ValueError, match="either"):
        State("in", related=("a",), ingredients=("b",))
    assert type(ObjectNode("egg")) is ObjectNode


def test_identity_keys_are_worked_out_once_and_a_copy_works_its_own_out():
    knife = ObjectNode("knife", 1, states=(State("clean"),))
    bread = ObjectNode("bread", 2, states=(State("in", related=("plate",)),))
    unit = FunctionalUnit((knife, bread), Motion("slice"), (bread,))
    assert unit.key == ("slice", tuple(sorted([knife.key, bread.key])), (bread.key,))
    assert unit.key is unit.key and knife._key is knife.key  # kept in the slot
    moved = bread.model_copy(update={"label": "toast"})
    assert moved._key is None and moved.key == ("toast", (("in", "[", ("plate",)),))
    assert unit.model_copy(update={"outputs": (moved,)}).key[2] == (moved.key,)


def test_a_header_made_from_key_and_value_reads_back_the_same():
    sub = Subgraph(headers=(Header.of("Source", "videos/a b.mp4"), Header.of("Times", "m:ss:xx")))
    back = parse_text(write_text(sub), "x.txt").subgraph
    assert back.headers == sub.headers
    assert back.header("times") == ["m:ss:xx"]
