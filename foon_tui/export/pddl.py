"""A FOON as a PDDL planning domain and problem.

Two styles:

``availability`` (default). Every FOON object (a search identity: label, plain states,
ingredients, container) is a constant; ``(available ?o)`` is the only predicate.
Each functional unit is an action without parameters: its precondition is that its
inputs are available (the inputs search looks for: a utensil holding the one
ingredient X beside an input X in it comes with X, as in ``foon search``), its effect
is that the outputs it makes are available (outputs with a state, an ingredient or a
container: a knife that comes out of "chop" unchanged is not made by it). Nothing is
deleted, so a shortest plan has as many actions as the smallest task tree.

``objects`` (the object-centred style of the FOON-to-PDDL work). Constants are object
labels; predicates are ``(in ?a ?b)``, ``(on ?a ?b)``, ``(under ?a ?b)`` and one
``(is-<state> ?a)`` per plain state. An object gives ``(in L C)`` for its container,
``(in I L)`` for each ingredient, ``(on L X)``/``(under L X)``/``(in L X)`` for plain
states ``on [X]``, ``under [X]``, ``in [X]``, and ``(is-S L)`` for any other state S.
An action needs its inputs' facts, adds its outputs' facts and deletes the inputs'
facts about objects it outputs that no output states again. Labels merge here (two
bowls are one constant), so this style is a view for planners, not an exact copy.

The init is the kitchen (its items that the domain mentions); the goal is the goal
object(s). Action names are ``u<N>-<motion>``, N the unit's 1-based number in the
order given; a comment before each action gives its provenance.

Names: PDDL names match ``[A-Za-z][-_A-Za-z0-9]*`` and ignore case, so text is
written with ``a-z`` and ``0-9`` kept, a space as ``-``, and any other character as
``_<hex code point>_`` (``A`` is ``_41_``, ``_`` is ``_5f_``, ``-`` is ``_2d_``). An
object's name is its label, then ``__is-<state>`` per plain state (sorted),
``__has-<ingredient>`` per ingredient (sorted, repeated as often as it occurs) and
``__in-<container>``: ``whipped-cream__is-creamy__is-whipped__in-mixing-bowl``. A name
whose label does not start with a-z starts with ``x__<hex>_`` for that first
character. :func:`decode_name` turns a name back into the identity.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from ..model import FunctionalUnit, KitchenItem
from ..search.identity import Identity, item_identity
from ..search.prepared import PreparedFoon

STYLES = ("availability", "objects")
_KEEP = frozenset("abcdefghijklmnopqrstuvwxyz0123456789")
_ROLES = {"is": "states", "has": "ingredients", "in": "container"}
_PLACE = re.compile(r"^(in|on|under) \[(.+)\]$")


# --- names ------------------------------------------------------------------------
def encode_text(text: str) -> str:
    out = []
    for ch in text:
        if ch in _KEEP:
            out.append(ch)
        elif ch == " ":
            out.append("-")
        else:
            out.append(f"_{ord(ch):x}_")
    return "".join(out)


def _lead(text: str) -> str:
    """``encode_text`` that starts with a letter, as a PDDL name must."""
    if text[:1] in _KEEP and text[:1].isalpha():
        return encode_text(text)
    return f"x__{ord(text[0]):x}_" + encode_text(text[1:]) if text else "x__"


def encode_name(ident: Identity) -> str:
    parts = [_lead(ident.label)]
    parts += [f"__is-{encode_text(s)}" for s in sorted(ident.states)]
    parts += [f"__has-{encode_text(i)}" for i in sorted(ident.ingredients)]
    if ident.container is not None:
        parts.append(f"__in-{encode_text(ident.container)}")
    return "".join(parts)


class NameError_(ValueError):
    """A string that :func:`encode_name` cannot have written."""


def _decode_text(name: str, pos: int, stop_at_separator: bool = True) -> tuple[str, int]:
    out = []
    while pos < len(name):
        ch = name[pos]
        if ch == "_":
            if name.startswith("__", pos):
                if stop_at_separator:
                    break
                raise NameError_(f"unexpected '__' at {pos} in {name!r}")
            end = name.find("_", pos + 1)
            digits = name[pos + 1:end] if end > 0 else ""
            if not digits or any(c not in "0123456789abcdef" for c in digits):
                raise NameError_(f"bad escape at {pos} in {name!r}")
            out.append(chr(int(digits, 16)))
            pos = end + 1
        elif ch == "-":
            out.append(" ")
            pos += 1
        elif ch in _KEEP:
            out.append(ch)
            pos += 1
        else:
            raise NameError_(f"character {ch!r} at {pos} in {name!r}")
    return "".join(out), pos


def decode_name(name: str) -> Identity:
    """The identity :func:`encode_name` wrote as ``name`` (case-insensitive, as PDDL is)."""
    name = name.lower()
    pos = 0
    label = ""
    if name.startswith("x__"):
        end = name.find("_", 3)
        digits = name[3:end] if end > 0 else ""
        if not digits or any(c not in "0123456789abcdef" for c in digits):
            raise NameError_(f"bad leading escape in {name!r}")
        label = chr(int(digits, 16))
        pos = end + 1
    rest, pos = _decode_text(name, pos)
    label += rest
    fields: dict[str, list[str]] = {"states": [], "ingredients": [], "container": []}
    while pos < len(name):
        dash = name.find("-", pos + 2)
        role = name[pos + 2:dash] if dash > 0 else ""
        if role not in _ROLES:
            raise NameError_(f"unknown part '__{role}' in {name!r}")
        text, pos = _decode_text(name, dash + 1)
        fields[_ROLES[role]].append(text)
    if len(fields["container"]) > 1:
        raise NameError_(f"two containers in {name!r}")
    return Identity(label, frozenset(fields["states"]), tuple(sorted(fields["ingredients"])),
                    fields["container"][0] if fields["container"] else None)


def action_name(number: int, motion: str) -> str:
    return f"u{number}-{encode_text(motion)}" if motion else f"u{number}"


def unit_number(action: str) -> int:
    """The unit number in an action name (``u12-chop`` -> 12), as a plan prints it."""
    m = re.match(r"\(?\s*u(\d+)", action.strip().lower())
    if m is None:
        raise NameError_(f"{action!r} is not an action of a FOON domain")
    return int(m.group(1))


# --- building -----------------------------------------------------------------------
@dataclass
class PddlTask:
    domain: str
    problem: str
    units: list[FunctionalUnit]  # unit N of the action names is units[N - 1]
    actions: list[int]  # numbers of the units written as actions
    style: str


def relevant_units(p: PreparedFoon, goals: Iterable[int], kitchen: frozenset[int],
                   queued: Sequence[tuple[int, ...]]) -> list[int]:
    """Units that can take part in making the goals: producers of the goals, of their
    inputs and so on, never looking past what the kitchen holds (universal order)."""
    seen: set[int] = set()
    keep: set[int] = set()
    stack = list(goals)
    while stack:
        o = stack.pop()
        if o in seen or o in kitchen:
            continue
        seen.add(o)
        for u in p.producers[o]:
            if u not in keep:
                keep.add(u)
                stack.extend(queued[u])
    return sorted(keep)


def _fmt(atoms: Sequence[str], indent: str) -> str:
    if len(atoms) == 1:
        return atoms[0]
    return "(and " + f"\n{indent}     ".join(atoms) + ")"


def _comment(text: str) -> str:
    return "; " + text.replace("\r", " ").replace("\n", " ")


def _describe(ident: Identity) -> str:
    from ..search.result import Obj

    return Obj.of_identity(ident).describe()


def to_pddl(units: Sequence[FunctionalUnit], kitchen: Iterable[KitchenItem | Identity],
            goals: Sequence[Identity], utensils: Iterable[str] = (), *,
            style: str = "availability", prune: bool = False,
            name: str = "foon") -> PddlTask:
    """Domain and problem text for ``units`` (each with its provenance)."""
    if style not in STYLES:
        raise ValueError(f"unknown PDDL style {style!r}; choose from {', '.join(STYLES)}")
    if not goals:
        raise ValueError("a PDDL problem needs a goal")
    units = list(units)
    p = PreparedFoon(units)
    queued = p.queued(frozenset(utensils))
    k_ids = frozenset(i if isinstance(i, Identity) else item_identity(i) for i in kitchen)
    k_objs = frozenset(n for n in map(p.ids.get, k_ids) if n is not None)
    goal_objs = [p.lookup(g) for g in goals]
    if prune:
        chosen = relevant_units(p, [g for g in goal_objs if g is not None], k_objs, queued)
    else:
        chosen = list(range(len(units)))
    chosen = [u for u in chosen if p.unit_makes[u]]  # a unit that makes nothing cannot help
    write = _availability if style == "availability" else _objects
    domain, problem = write(p, chosen, queued, k_ids, goals, name)
    return PddlTask(domain, problem, units, [u + 1 for u in chosen], style)


def _header(kind: str) -> list[str]:
    note = "names: see foon_tui.export.pddl (encode_name / decode_name)"
    return [f"; {kind} written by foon-tui (foon export --to pddl); {note}"]


def _action(p: PreparedFoon, u: int, pre: list[str], eff: list[str]) -> list[str]:
    unit = p.units[u]
    prov = ", ".join(str(x) for x in unit.provenance) or "no provenance"
    out = [f"  {_comment(f'unit {u + 1}: {p.motion[u]} ({prov})')}",
           f"  (:action {action_name(u + 1, p.motion[u])}",
           "    :parameters ()"]
    if pre:
        out.append(f"    :precondition {_fmt(pre, '    ')}")
    out.append(f"    :effect {_fmt(eff, '    ')})")
    return out


def _availability(p: PreparedFoon, chosen: list[int], queued, kitchen: frozenset[Identity],
                  goals: Sequence[Identity], name: str) -> tuple[str, str]:
    used: dict[Identity, None] = {}
    actions: list[str] = []
    for u in chosen:
        ins = [p.identities[o] for o in dict.fromkeys(queued[u])]
        outs = [p.identities[o] for o in p.unit_makes[u]]
        for i in (*ins, *outs):
            used.setdefault(i, None)
        actions += _action(p, u, [f"(available {encode_name(i)})" for i in ins],
                           [f"(available {encode_name(i)})" for i in outs])
    for g in goals:
        used.setdefault(g, None)
    init = [i for i in used if i in kitchen]
    consts = [f"    {encode_name(i):<40} {_comment(_describe(i))}" for i in used]
    domain = [*_header("domain"), f"(define (domain {name})",
              "  (:requirements :strips)", "  (:constants", *consts, "  )",
              "  (:predicates (available ?o))", *actions, ")"]
    problem = [*_header("problem"), f"(define (problem {name}-task)",
               f"  (:domain {name})",
               "  (:init " + "\n         ".join(f"(available {encode_name(i)})" for i in init)
               + ")",
               f"  (:goal {_fmt([f'(available {encode_name(g)})' for g in goals], '  ')}))"]
    return "\n".join(domain) + "\n", "\n".join(problem) + "\n"


def facts(ident: Identity) -> list[tuple[str, str]]:
    """(subject label, atom) pairs of an object in the object-centred style."""
    me = _lead(ident.label)
    out = []
    if ident.container:
        out.append((ident.label, f"(in {me} {_lead(ident.container)})"))
    for i in ident.ingredients:
        out.append((ident.label, f"(in {_lead(i)} {me})"))
    for s in sorted(ident.states):
        m = _PLACE.match(s)
        if m:
            out.append((ident.label, f"({m.group(1)} {me} {_lead(m.group(2))})"))
        else:
            out.append((ident.label, f"(is-{encode_text(s)} {me})"))
    return list(dict.fromkeys(out))


def _objects(p: PreparedFoon, chosen: list[int], queued, kitchen: frozenset[Identity],
             goals: Sequence[Identity], name: str) -> tuple[str, str]:
    labels: dict[str, None] = {}
    states: dict[str, None] = {}

    def note(ident: Identity) -> list[tuple[str, str]]:
        fs = facts(ident)
        for names in ([ident.label, *ident.ingredients]
                      + ([ident.container] if ident.container else [])):
            labels.setdefault(names, None)
        for s in ident.states:
            m = _PLACE.match(s)
            if m:
                labels.setdefault(m.group(2), None)
            else:
                states.setdefault(encode_text(s), None)
        return fs

    actions: list[str] = []
    for u in chosen:
        ins = [f for o in dict.fromkeys(queued[u]) for f in note(p.identities[o])]
        outs = [f for o in p.unit_out[u] for f in note(p.identities[o])]
        add = list(dict.fromkeys(a for _, a in outs))
        changed = {s for s, _ in outs}
        dels = [f"(not {a})" for s, a in dict.fromkeys(ins) if s in changed and a not in add]
        if not add and not dels:
            continue
        actions += _action(p, u, list(dict.fromkeys(a for _, a in ins)), add + dels)
    goal_atoms = list(dict.fromkeys(a for g in goals for _, a in note(g)))
    init: dict[str, None] = {}
    for k in sorted(kitchen, key=lambda i: (i.label, sorted(i.states), i.ingredients,
                                            i.container or "")):
        if k.label in labels:  # an object the domain is about: declare what it names
            for _, a in note(k):
                init.setdefault(a, None)
    consts = [f"    {_lead(label):<32} {_comment(label)}" for label in labels]
    preds = ["    (in ?a ?b)", "    (on ?a ?b)", "    (under ?a ?b)",
             *[f"    (is-{s} ?a)" for s in states]]
    domain = [*_header("domain"), f"(define (domain {name})",
              "  (:requirements :strips)", "  (:constants", *consts, "  )",
              "  (:predicates", *preds, "  )", *actions, ")"]
    problem = [*_header("problem"), f"(define (problem {name}-task)",
               f"  (:domain {name})",
               "  (:init " + "\n         ".join(init) + ")",
               f"  (:goal {_fmt(goal_atoms, '  ') if goal_atoms else '(and)'}))"]
    return "\n".join(domain) + "\n", "\n".join(problem) + "\n"
