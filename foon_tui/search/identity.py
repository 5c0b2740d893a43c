"""An object's identity in search: label, plain states, ingredients, container.

Search sees every object the way the un-indexed dialect (the universal ``FOON.txt``)
writes it: a label, a *set* of plain states, a *multiset* of ingredients and at most
one container. A kitchen item satisfies an object only when all four match.

In the un-indexed dialect only two states carry a list: ``contains {a,b}`` (the
ingredients) and ``in [x]`` (the container). The indexed dialect (FOON-111) has more
relations; they map the way ``FOON.txt`` was derived from such files, where a pan
``on [stove]`` became ``in [stove]``, a stove ``with [skillet]`` became
``in [skillet]``, a blender jar ``attached to [blender]`` became ``in [blender]``,
a pot ``covered [pot lid]`` became the plain state ``covered`` and a porkchop
``seasoned {salt,black pepper}`` became ``seasoned`` plus
``contains {salt,black pepper}``:

=============================================  =========================================
indexed state                                   search identity
=============================================  =========================================
``contains {a,b}`` (also ``contains [a]``)      ingredients ``a``, ``b``
``in [x]`` (also ``in {x}``)                    container ``x`` (the first one)
any other one-object relation: ``on [x]``,      container ``x`` when the object has no
``with [x]``, ``attached to [x]``,              ``in [x]``: the first such relation in
``below [x]``, ``from [x]``, ``covering [x]``   the order written
relations not chosen as the container           plain state ``"on [x]"`` (label, space,
                                                the object in brackets)
``covered [x]``, ``wrapped [x]``                plain state ``covered`` / ``wrapped``
any other label with ``{a,b}``: ``seasoned``,   plain state ``seasoned`` (the label) and
``coated``, ``greased``, ``cooked`` ...         ingredients ``a``, ``b``
a list of several objects ``coated [a,b]``      the same as ``coated {a,b}``
(and ``coated [x]``)
an empty list ``on []`` (a defect)              plain state ``on``
=============================================  =========================================

A state without a list is a plain state. Un-indexed files use the same rules, so
``FOON.txt`` maps one to one, and a plain state written with brackets in its label
(``under [cooking pan]``) stays a plain state.
"""

from __future__ import annotations

from typing import NamedTuple

from ..model import KitchenItem, ObjectNode, State

# Relations whose object is a cover, not a place: the un-indexed view keeps only the label.
COVER_LABELS = frozenset({"covered", "wrapped"})
# Relations whose objects are food on the surface: they are ingredients, like braces.
COATING_LABELS = frozenset({"coated"})


class Identity(NamedTuple):
    """Hashable search identity. ``ingredients`` is sorted (a multiset)."""

    label: str
    states: frozenset[str]
    ingredients: tuple[str, ...]
    container: str | None


class View(NamedTuple):
    """The identity plus the states and ingredients in the order written, for display."""

    identity: Identity
    states: tuple[str, ...]
    ingredients: tuple[str, ...]


_new = tuple.__new__  # the named tuples below without their Python-level __new__
_NO_STATES: frozenset[str] = frozenset()


def view_of(obj: ObjectNode, memo: dict | None = None) -> View:
    """Map an object node of either dialect to its search view (see the module docstring).

    ``memo`` keeps what each set of states gives, for many objects in a row (see
    :func:`states_part`).
    """
    states = obj.states
    as_set, ingredients, container, shown = (
        _of_states(states) if memo is None else states_part(states, memo))
    return _new(View, (_new(Identity, (obj.label, as_set, ingredients, container)), *shown))


def states_part(states: tuple[State, ...], memo: dict) -> tuple:
    """What ``states`` give an identity (the states as a set, the ingredients sorted, the
    container) and a view (``shown``: the states and the ingredients in the order
    written), kept in ``memo``.

    States are shared values (one per line read), so most objects share theirs with
    others; the memo is keyed by their ids, and each entry holds the states, so no id is
    reused while it lasts.
    """
    key = tuple(map(id, states))
    hit = memo.get(key)
    if hit is None:
        hit = memo[key] = (states, _of_states(states))
    return hit[1]


def _of_states(states: tuple[State, ...]) -> tuple:
    """:func:`states_part` without the memo."""
    plain: list[str] = []
    ingredients: list[str] = []
    places = []  # one-object relations that may give the container, in order written
    for s in states:
        items = s.ingredients
        braces = items is not None
        if not braces:
            items = s.related
        label = s.label
        if not items:
            plain.append(label)
        elif label == "contains":
            ingredients.extend(items)
        elif len(items) == 1 and (label == "in" or not (
                braces or label in COATING_LABELS or label in COVER_LABELS)):
            places.append((label, items[0]))
        elif label in COVER_LABELS and not braces and len(items) == 1:
            plain.append(label)
        else:  # {a,b} with another label, [a,b], coated [x]: a state plus ingredients
            plain.append(label)
            ingredients.extend(items)
    container = None
    if places:
        chosen = next((k for k, (label, _) in enumerate(places) if label == "in"), 0)
        container = places[chosen][1]
        for k, (label, x) in enumerate(places):
            if k != chosen:
                plain.append(f"{label} [{x}]")
    kept = tuple(dict.fromkeys(plain)) if len(plain) > 1 else tuple(plain)
    written = tuple(ingredients)
    return (frozenset(kept) if kept else _NO_STATES,
            written if len(written) < 2 else tuple(sorted(written)), container,
            (kept, written))


def identity_of(obj: ObjectNode) -> Identity:
    return view_of(obj).identity


def item_identity(item: KitchenItem) -> Identity:
    """Identity of a kitchen or goal entry ``{label, states, ingredients, container}``."""
    return Identity(item.label, frozenset(item.states), tuple(sorted(item.ingredients)),
                    item.container or None)


def has_identity_beyond_label(ident: Identity) -> bool:
    """Whether a unit counts as the producer of this output (states, ingredients or container)."""
    return bool(ident.states or ident.ingredients or ident.container)
