"""The search pane's goal text turned into one object of the universal FOON.

The text is either a suggestion as the goal field offers it (``egg (scrambled; in
plate)``, exactly one object) or a bare label, which
:func:`foon_tui.search.goals.resolve` looks up as ``foon search --goal`` does.
When it names no object, or several, :class:`~foon_tui.search.goals.GoalError`
says so in words for the pane (the command line lists flags instead).
"""

from __future__ import annotations

from ..search.goals import GoalError, resolve
from ..search.identity import Identity
from .completions import rank
from .session import Session

SHOWN = 3  # objects named in an error


def goal_from_text(session: Session, text: str) -> Identity:
    """The identity ``text`` names; raises GoalError with a one-line message."""
    from ..search import prepare

    choices = session.goal_choices()
    hit = choices.get(text)
    if hit is not None:
        return hit[0]  # type: ignore[return-value]
    with session.lock:
        p = prepare(session.index)
        with p.lock:
            p.sync()
            try:
                return resolve(p, text)
            except GoalError:
                known = text in p.by_label
    if known:
        named = [t for t, (ident, _) in choices.items() if ident.label == text]
        raise GoalError(f"{len(named)} objects are named '{text}': pick one from the "
                        "suggestions (Down), e.g. " + "; ".join(named[:SHOWN]))
    near = rank(text, {t: n for t, (_, n) in choices.items()}, limit=SHOWN)
    hint = f"; did you mean {' or '.join(near)}?" if near else ""
    raise GoalError(f"No object '{text}' in the universal FOON{hint}")
