"""What the annotator's fields complete from: the universal FOON's words, ranked.

:func:`rank` orders candidates by what the list shows: in tiers of match quality
(exact, prefix, word prefix, substring, fuzzy) and, within a tier, by the count shown
beside each (how often the universal FOON uses it). Before anything is typed the
likely ones (``first``: the unit's own objects in a relation, the file's outputs for
a goal) lead, marked as such in the list.
:class:`Completions` is the completion source of the editor and the goal field: for
a kind of field it gives the candidates with their counts, and the ones to offer
first. It caches the vocabulary per index generation and open file.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Protocol

from .document import Document
from .session import Session

LIMIT = 8

Candidates = tuple[Mapping[str, int], list[str]]  # (counts, offered first)

# The vocabulary each kind of field completes from ('relation' names objects).
VOCABULARY = {"labels": "labels", "relation": "labels", "states": "states",
              "motions": "motions"}


class CompletionSource(Protocol):
    """Where a completing field gets its candidates (like the video pane's MarkTarget)."""

    def candidates(self, kind: str) -> Candidates:
        """(counts, first) for a field of ``kind``: 'labels', 'states', 'motions',
        'relation', 'goal' or 'time'."""
        ...


def _tiers(q: str, counts: Mapping[str, int]) -> list[list[str]]:
    tiers: list[list[str]] = [[], [], [], []]
    for c in counts:
        lc = c.lower()
        if lc == q:
            tiers[0].append(c)
        elif lc.startswith(q):
            tiers[1].append(c)
        elif any(w.startswith(q) for w in lc.split()):
            tiers[2].append(c)
        elif q in lc:
            tiers[3].append(c)
    return tiers


def rank(query: str, counts: Mapping[str, int], limit: int = LIMIT,
         first: Iterable[str] = ()) -> list[str]:
    """Candidates for ``query``: match quality, then count, then ``first``'s order.

    ``first`` leads only while the query is empty; once something is typed the list
    is ordered by what it shows (how well each matches, then its count), so the top
    row is never a rarer word that merely sits in the unit.
    """
    from rapidfuzz import fuzz, process

    boosted = {c: n for n, c in enumerate(dict.fromkeys(first))}  # first sighting wins
    q = query.strip().lower()

    def by_count(c: str) -> tuple:
        return (-counts.get(c, 0), boosted.get(c, len(boosted)), c)

    if not q:
        return sorted(counts, key=lambda c: (boosted.get(c, len(boosted)), *by_count(c)))[:limit]
    out: list[str] = []
    for tier in _tiers(q, counts):
        out.extend(sorted(tier, key=by_count))
        if len(out) >= limit:
            return out[:limit]
    taken = set(out)
    rest = [c for c in counts if c not in taken]
    if rest and len(q) >= 2:
        hits = process.extract(q, [c.lower() for c in rest], scorer=fuzz.WRatio,
                               score_cutoff=72, limit=limit * 3)
        fuzzy = [(rest[i], score) for _, score, i in hits]
        fuzzy.sort(key=lambda cs: (-round(cs[1] / 10), *by_count(cs[0])))
        out.extend(c for c, _ in fuzzy)
    return out[:limit]


def lead_with(query: str, predicted: Iterable[str], items: list[str],
              limit: int = LIMIT) -> list[str]:
    """``items`` (as :func:`rank` gave them) led by the ``predicted`` ones that match
    ``query`` (a prediction for this very unit, e.g. the motions units with these inputs
    use): by match quality, then in the prediction's order. Only a word typed exactly
    comes before them; fuzzy matches do not lead."""
    order = list(dict.fromkeys(predicted))
    q = query.strip().lower()
    lead = order if not q else [c for tier in _tiers(q, dict.fromkeys(order)) for c in tier]
    exact = [c for c in items if q and c.lower() == q and c not in lead]
    taken = {*lead, *exact}
    return [*exact, *lead, *(c for c in items if c not in taken)][:limit]


def file_words(doc: Document | None, vocabulary: str) -> list[str]:
    """The open file's own labels, states or motions (known before it is saved)."""
    words: list[str] = []
    for u in doc.units if doc is not None else ():
        if vocabulary == "motions" and u.motion:
            words.append(u.motion.label)
        for o in (*u.inputs, *u.outputs):
            if vocabulary == "labels":
                words.append(o.label)
            elif vocabulary == "states":
                words.extend(s.label for s in o.states)
    return words


class Completions:
    """The :class:`CompletionSource` of a session and its open file (``doc``)."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.doc: Document | None = None
        self._cache: dict[str, tuple[tuple, dict[str, int]]] = {}

    def clear(self) -> None:
        """Forget the cached vocabulary (after a load or a save)."""
        self._cache.clear()

    def candidates(self, kind: str) -> Candidates:
        if kind == "time":
            return {}, []
        if kind == "goal":
            return self._goals()
        return self.vocabulary(VOCABULARY[kind]), []

    def vocabulary(self, vocabulary: str) -> dict[str, int]:
        """The universal FOON's words with their counts, plus the open file's own."""
        key = (self.session.generation, id(self.doc.subgraph) if self.doc is not None else 0)
        hit = self._cache.get(vocabulary)
        if hit is None or hit[0] != key:
            loaded = self.session.loaded
            counts = dict(self.session.vocabulary(vocabulary)) if loaded else {}
            for word in file_words(self.doc, vocabulary):
                counts.setdefault(word, 0)
            hit = self._cache[vocabulary] = (key, counts)
        return hit[1]

    def _goals(self) -> Candidates:
        choices = self.session.goal_choices() if self.session.loaded else {}
        counts = {t: n for t, (_, n) in choices.items()}
        outputs: list[str] = []
        for u in reversed(self.doc.units if self.doc is not None else ()):
            outputs.extend(self.session.describe_goal(o) for o in u.outputs)
        return counts, [f for f in dict.fromkeys(outputs) if f in counts]
