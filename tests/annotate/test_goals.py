"""The search pane's goal text to an object: a suggestion, a bare label, or an error
that says what to do."""

from __future__ import annotations

import pytest

from foon_tui.annotate.goals import goal_from_text
from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import open_workspace
from foon_tui.search.goals import GoalError
from tests.helpers.app import demo_copy


@pytest.fixture(scope="module")
def session(tmp_path_factory) -> Session:
    s = Session(open_workspace(demo_copy(tmp_path_factory.mktemp("goals"))))
    s.load()
    return s


def test_a_suggestion_names_exactly_its_object(session):
    for text, (ident, _) in list(session.goal_choices().items())[:20]:
        assert goal_from_text(session, text) == ident


def test_a_label_of_one_object_is_that_object(session):
    choices = session.goal_choices()
    by_label: dict[str, list] = {}
    for ident, _ in choices.values():
        by_label.setdefault(ident.label, []).append(ident)
    single = [(label, idents[0]) for label, idents in by_label.items() if len(idents) == 1]
    assert single
    for label, ident in single:
        assert goal_from_text(session, label) == ident


def test_a_label_of_several_objects_asks_to_pick_one(session):
    named = {}
    for text, (ident, _) in session.goal_choices().items():
        named.setdefault(ident.label, []).append(text)
    label, texts = next((k, v) for k, v in named.items() if len(v) > 1)
    with pytest.raises(GoalError) as exc:
        goal_from_text(session, label)
    message = str(exc.value)
    assert message.startswith(f"{len(texts)} objects are named '{label}'")
    assert "\n" not in message and texts[0] in message


def test_an_unknown_goal_suggests_the_nearest(session):
    with pytest.raises(GoalError) as exc:
        goal_from_text(session, "kettel")
    assert str(exc.value).startswith("No object 'kettel' in the universal FOON; did you mean")
    assert "kettle" in str(exc.value)
    with pytest.raises(GoalError, match=r"^No object 'zzqx' in the universal FOON$"):
        goal_from_text(session, "zzqx")
