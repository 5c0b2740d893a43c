"""Turn what a user names as the goal into one object of the FOON, or explain why not.

A goal is a label with, optionally, states, ingredients and a container. With only
a label, the label must name exactly one object of the FOON; with any of the others,
the goal is exactly that identity. ``--goal-json`` takes a JSON object, or a file
holding one goal or a goal list; a list with several goals needs a selector after
``#``: ``goal_nodes.json#3`` (the fourth entry, counting from 0) or
``goal_nodes.json#whipped cream`` (the entry with that label).
"""

from __future__ import annotations

import shlex
from pathlib import Path

from ..limits import MAX_FUZZY_CHARS, MAX_ID_DIGITS, is_ascii_digits
from ..model import KitchenItem
from ..names import shorten
from .identity import Identity, item_identity
from .prepared import PreparedFoon
from .result import Obj

SHOWN = 12  # candidates listed in an error


class GoalError(Exception):
    """A goal that cannot be resolved; the message says what to do (exit code 2)."""


def flags_for(ident: Identity) -> str:
    """The command-line flags that name exactly this object."""
    parts = ["--goal", shlex.quote(ident.label)]
    for s in sorted(ident.states):
        parts += ["--state", shlex.quote(s)]
    for i in ident.ingredients:
        parts += ["--ingredient", shlex.quote(i)]
    if ident.container:
        parts += ["--container", shlex.quote(ident.container)]
    return " ".join(parts)


def _candidates(p: PreparedFoon, numbers: list[int]) -> list[str]:
    ranked = sorted(numbers, key=lambda o: (not p.producers[o], o))  # made ones first
    lines = []
    for o in ranked[:SHOWN]:
        ident = p.identities[o]
        made = len(p.producers[o])
        note = f"made by {made} unit{'s' * (made != 1)}" if made else "never made, only used"
        lines.append(f"  {Obj.of_view(p.views[o]).describe()}  [{note}]\n"
                     f"      {flags_for(ident)}")
    if len(ranked) > SHOWN:
        lines.append(f"  ... and {len(ranked) - SHOWN} more")
    return lines


def _nearest_labels(p: PreparedFoon, label: str) -> list[str]:
    from rapidfuzz import fuzz, process

    query = label[:MAX_FUZZY_CHARS]  # WRatio is quadratic in the length; typos are short
    return [m[0] for m in process.extract(query, list(p.by_label), scorer=fuzz.WRatio, limit=5)]


def resolve(p: PreparedFoon, label: str, states: list[str] | None = None,
            ingredients: list[str] | None = None, container: str | None = None,
            exact: bool | None = None) -> Identity:
    """The goal's identity; raises :class:`GoalError` when it is unknown or ambiguous.

    ``exact`` (default: whether states, ingredients or a container are given) says to
    take the four fields as the identity rather than look the label up.
    """
    if exact is None:
        exact = bool(states or ingredients or container)
    numbers = p.by_label.get(label, [])
    if not numbers:
        near = _nearest_labels(p, label)
        hint = f"; nearest labels: {', '.join(repr(n) for n in near)}" if near else ""
        raise GoalError(f"goal '{shorten(label, 80)}' is in no unit of the FOON{hint}")
    if not exact:
        if len(numbers) == 1:
            return p.identities[numbers[0]]
        head = (f"goal '{label}' is ambiguous: {len(numbers)} objects have this label. "
                "Pick one by adding its --state/--ingredient/--container flags:")
        raise GoalError("\n".join([head, *_candidates(p, numbers)]))
    ident = item_identity(KitchenItem(label=label, states=states or [],
                                      ingredients=ingredients or [], container=container))
    if p.lookup(ident) is None:
        head = (f"no object {Obj.of_identity(ident).describe()} in the FOON; "
                f"objects labelled '{label}':")
        raise GoalError("\n".join([head, *_candidates(p, numbers)]))
    return ident


def resolve_item(p: PreparedFoon, item: KitchenItem) -> Identity:
    """An exact goal entry (as in goal_nodes.json)."""
    ident = item_identity(item)
    if p.lookup(ident) is None:
        return resolve(p, item.label, item.states, item.ingredients, item.container, exact=True)
    return ident


def read_goal_json(arg: str) -> KitchenItem:
    """The goal named by ``--goal-json``: JSON text, or PATH[#INDEX|#LABEL]."""
    from ..tables import parse_object_list, read_table_text

    text = arg.lstrip()
    if text.startswith(("{", "[")):
        items = parse_object_list(text, "<--goal-json>")
        return _select(items, None, "<--goal-json>")
    path, selector = arg, None
    if not Path(arg).is_file() and "#" in arg:
        path, _, selector = arg.rpartition("#")
    return _select(parse_object_list(read_table_text(path, "goal file"), path), selector, path)


def _select(items: list[KitchenItem], selector: str | None, where: str) -> KitchenItem:
    if not items:
        raise GoalError(f"{where}: the goal list is empty")
    if selector is None:
        if len(items) == 1:
            return items[0]
        listing = [f"  {where}#{n}  {Obj(**i.model_dump()).describe()}"
                   for n, i in enumerate(items[:SHOWN])]
        more = [f"  ... and {len(items) - SHOWN} more"] if len(items) > SHOWN else []
        raise GoalError("\n".join([
            f"{where} holds {len(items)} goals; pick one with '#INDEX' (from 0) or '#LABEL':",
            *listing, *more]))
    if is_ascii_digits(selector.strip()) and len(selector.strip()) <= MAX_ID_DIGITS:
        n = int(selector)
        if n >= len(items):
            raise GoalError(f"{where}#{n}: the list has {len(items)} goals (#0 to "
                            f"#{len(items) - 1})")
        return items[n]
    hits = [i for i in items if i.label == selector]
    if len(hits) != 1:
        what = "no goal" if not hits else f"{len(hits)} goals"
        shown = shorten(selector, 80)
        raise GoalError(f"{where}#{shown}: {what} labelled '{shown}'; use '#INDEX' "
                        "(from 0) instead")
    return hits[0]
