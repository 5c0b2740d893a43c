"""The unit editor: a form for one functional unit, checked on every keystroke.

The form is a view of a :class:`~foon_tui.annotate.editing.UnitDraft`. Every change goes
to the draft, which :meth:`Session.check` turns into FOON lines and validates in
place in the file, so the diagnostics under the form are exactly those of
``foon validate``. Structure edits (adding an object or a state) rebuild the
rows; typing only updates the draft.

For the video pane (issue 5): :meth:`UnitEditor.set_time` sets the motion's
start or end field as if typed, and :meth:`UnitEditor.times` reads them.
"""

from __future__ import annotations

import asyncio
from typing import Literal

from rich.text import Text
from textual.app import ComposeResult
from textual.await_complete import AwaitComplete
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.content import Content
from textual.widget import Widget
from textual.widgets import Checkbox, Static

from ....annotate.completions import Candidates, CompletionSource
from ....annotate.editing import (
    DraftCheck,
    ObjectDraft,
    StateDraft,
    UnitDraft,
    chain_draft,
    draft_from_unit,
    draft_lines,
    object_draft,
    relation_text,
)
from ....annotate.predict import EXACT, LABELS, Proposal, object_key
from ....diagnostics import Diagnostic
from ...keymap import EDITOR, bindings
from ...messages import DirtyChanged, DraftChanged
from .completion import CompletingInput

Path = tuple  # ("in"|"out", j, k|None, field) or ("motion", field)
# A focus target: the first empty field (not a relation, which is optional), once built.
FIRST_EMPTY: Path = ("first-empty",)
# Where the jump keys (keymap.MOVE) go.
JUMPS: dict[str, Path] = {"inputs": ("in", 0, None, "label"), "motion": ("motion", "label"),
                          "start": ("motion", "start"), "end": ("motion", "end"),
                          "outputs": ("out", 0, None, "label"), "empty": FIRST_EMPTY}


def editor_of(widget: Widget) -> UnitEditor | None:
    return next((n for n in widget.ancestors if isinstance(n, UnitEditor)), None)


class FieldInput(CompletingInput):
    """A field of the form; ``path`` says which part of the draft it edits."""

    def __init__(self, path: Path, value: str, *, kind: str, placeholder: str, source,
                 classes: str = "", disabled: bool = False) -> None:
        super().__init__(value=value, kind=kind, source=source, placeholder=placeholder,
                         classes=classes, compact=True, disabled=disabled)
        self.path = path
        self.base_placeholder = placeholder

    @property
    def predicted(self) -> str | None:
        """What Enter takes while the field is empty and no list is open: the top
        prediction for it (a motion these inputs use, a state usual here), which the
        placeholder shows; None when there is none."""
        if self.value or not isinstance(self.source, UnitEditor):
            return None
        if self.kind == "relation":
            return self.source.predicted_relation(self.path)
        if self.kind not in ("motions", "states"):
            return None
        return next(iter(self.predictions()), None)

    def show_predicted(self) -> None:
        """The placeholder names what Enter would take (``motion, Enter: crack``)."""
        value = self.predicted
        text = self.base_placeholder + (f", Enter: {value}" if value else "")
        if self.placeholder != text:
            self.placeholder = text

    @property
    def editor(self) -> UnitEditor | None:
        return editor_of(self)

    def _watch_value(self, value: str) -> None:
        super()._watch_value(value)
        # Straight to the editor, not through Input.Changed: the diagnostics then land
        # in the same screen update as the keystroke (a message hop costs a frame).
        if (editor := self.editor) is not None:
            editor.field_changed(self.path, value)

    def action_complete_move(self, delta: int) -> None:
        # Up/Down move in an open list, else to the row above/below.
        editor = self.editor
        if self._open_list() is None and editor is not None:
            editor.move_row(self, delta)
        else:
            super().action_complete_move(delta)

    # The editor knows the unit around the field: it predicts, and notes usual states.
    def candidates(self):
        if isinstance(self.source, UnitEditor):
            return self.source.field_candidates(self.path, self.kind)
        return super().candidates()

    def predictions(self) -> dict[str, str]:
        if isinstance(self.source, UnitEditor):
            return self.source.field_predictions(self.path, self.kind)
        return {}

    def notes(self, items: list[str]) -> dict[str, str]:
        if isinstance(self.source, UnitEditor):
            return self.source.field_notes(self.path, self.kind, items)
        return {}

    def accept(self, choice: str) -> None:
        super().accept(choice)
        if isinstance(self.source, UnitEditor):
            self._taken = self.source.suggestion_taken(self.path, choice)

    async def _after_accept(self) -> None:
        # Taking a label may fill its usual states (new rows): the keys typed next wait
        # for them, so they land where they were meant to.
        taken, self._taken = getattr(self, "_taken", None), None
        if taken is not None:
            await taken

    async def action_submit(self) -> None:
        # Enter with no list open: in an empty field, its prediction; else the next field
        # now, in this key's turn (a Submitted message would move the focus after the
        # keys typed next).
        if self._accept_open():
            await self._after_accept()
        elif (value := self.predicted) is not None:
            self.set_quietly(value)  # as if typed
            self.cursor_position = len(value)
        else:
            self.screen.focus_next()

    async def action_cursor_right(self, select: bool = False) -> None:
        super().action_cursor_right(select)
        await self._after_accept()


class QuickEntry(CompletingInput):
    """The quick-entry line (:mod:`foon_tui.annotate.quick`): a whole unit on one line,
    completing inside it like the form's fields; Enter makes the unit."""

    PLACEHOLDER = "bread[whole] + knife^ > slice @ 0:12-0:20 > bread[sliced]   (Enter: the unit)"

    def __init__(self, editor: UnitEditor) -> None:
        super().__init__(kind="quick", source=editor, placeholder=self.PLACEHOLDER,
                         compact=True, id="quick")
        self.editor = editor

    def _quick_context(self):
        from ....annotate.quick import context_at

        return context_at(self.value, self.cursor_position)

    def _token(self) -> tuple[int, int]:
        c = self._quick_context()
        return (c.start, c.end) if c is not None else (self.cursor_position,) * 2

    def _proposal_texts(self) -> dict[str, int]:
        from ....annotate.editing import object_draft
        from ....annotate.quick import draft_text, typed_so_far

        inputs, motion = typed_so_far(self.value, self.cursor_position)
        return {" + ".join(draft_text(object_draft(o, keep=False)) for o in p.outputs): p.files
                for p in self.editor.proposals(inputs, motion)} if motion else {}

    def candidates(self) -> Candidates:
        c = self._quick_context()
        if c is None or c.kind == "time":
            return {}, []
        if c.outputs_empty:  # nothing typed after the motion: whole proposals
            texts = self._proposal_texts()
            return texts, list(texts)
        return self.editor.candidates(c.kind)

    def predictions(self) -> dict[str, str]:
        from ....annotate.quick import typed_so_far

        c = self._quick_context()
        if c is None or c.kind != "motions":
            return {}
        return self.editor.motion_notes(typed_so_far(self.value, self.cursor_position)[0])

    def notes(self, items: list[str]) -> dict[str, str]:
        c = self._quick_context()
        if c is None or c.kind != "labels" or c.outputs_empty:
            return {}
        return self.editor.label_notes(items, c.side)

    def accept(self, choice: str) -> None:
        c = self._quick_context()
        if c is None:
            return
        text = self.value
        end = c.end
        while end < len(text) and text[end] not in "+>[]{},^@":  # the rest of the word
            end += 1
        if c.kind == "labels" and not c.outputs_empty and not text[end:].lstrip().startswith(
                ("[", "^")):
            usual = self.editor.usual_states(choice, c.side)
            if self.editor.usually_moves(choice, c.side, _pairs(usual)):
                choice += "^"  # and its usual flag
            if usual is not None:  # its usual states come with it
                choice += "[" + ", ".join(s.label + (f" {relation_text(s)}" if
                                                     relation_text(s) else "")
                                          for s in usual.states) + "]"
        tail = text[end:]
        self.set_quietly(text[:c.start] + choice + tail)
        self.cursor_position = c.start + len(choice)
        self.close_suggestions()

    async def action_submit(self) -> None:
        from ....annotate.quick import QuickError, parse_quick

        if self._accept_open():
            return
        text = self.value
        try:
            draft = parse_quick(text)
        except QuickError as exc:
            self.cursor_position = min(exc.col - 1, len(text))
            self.notify(f"Quick entry: {exc}", severity="error", markup=False, timeout=8)
            return
        if await self.editor.quick_unit(draft) and self.value == text:
            self.set_quietly("")  # done: the line is free for the next unit

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "complete_close":
            return True  # Escape with no list open leaves the line
        return super().check_action(action, parameters)

    def action_complete_close(self) -> None:
        if self._open_list() is not None:
            self.close_suggestions()
            return
        self.display = False  # what is typed stays for next time
        self.editor.focus_first()


class MovedBox(Checkbox):
    """The indexed dialect's motion flag, shown as the file writes it: 1 or 0."""

    def __init__(self, path: Path, value: bool, disabled: bool = False) -> None:
        super().__init__("moved", value, compact=True, disabled=disabled,
                         tooltip="motion flag: 1 when the object moves in this unit")
        self.path = path

    def watch_value(self) -> None:
        super().watch_value()
        # Straight to the editor, as a field does: a save right after sees the flag.
        if (editor := editor_of(self)) is not None:
            editor.field_changed(self.path, self.value)

    @property
    def BUTTON_INNER(self) -> str:  # Textual's name for the button's face
        return "1" if self.value else "0"


class Marker(Static):
    """The one-cell gutter of a row: blank, or the worst diagnostic on its line."""

    def __init__(self, role: tuple) -> None:
        super().__init__(" ", classes="marker")
        self.role = role
        self.severity: str | None = None

    def show(self, severity: str | None) -> None:
        if severity == self.severity:
            return  # an update re-lays out the screen: only when it changes
        self.severity = severity
        self.set_class(severity == "error", "-error")
        self.set_class(severity == "warning", "-warning")
        self.update("✗" if severity == "error" else "!" if severity == "warning" else " ",
                    layout=False)  # one cell, always


def update_if_changed(widget: Static, content, *, fixed: bool = False) -> None:
    """``Static.update`` re-lays out the whole screen: skip it when nothing changed,
    and skip the layout when the size cannot change (``fixed``, or unwrapped text with
    as many lines as before)."""
    key = content.markup if isinstance(content, Text) else str(content)
    old = getattr(widget, "_shown_key", None)
    if old == key:
        return
    widget._shown_key = key
    lines = _height(widget, content)
    same_size = fixed or (old is not None and lines is not None
                          and getattr(widget, "_shown_lines", None) == lines)
    widget._shown_lines = lines
    widget.update(content, layout=not same_size)


def _height(widget: Static, content) -> int | None:
    """Lines ``content`` takes in ``widget`` as it is now (None: unknown)."""
    if not isinstance(content, Text):
        return None
    if content.no_wrap:
        return content.plain.count("\n") + 1
    width = widget.content_region.width
    if width <= 0 or not widget.is_mounted:
        return None
    # Measured the way Textual lays the Static out, from the widget's own styles.
    return Content.from_rich_text(content).get_height(widget.styles, width)


def _expand(line: str, stop: int = 4) -> str:
    """Tabs to spaces at every ``stop`` columns, for the raw-text view."""
    out = ""
    for i, part in enumerate(line.split("\t")):
        if i:
            out += " " * (stop - len(out) % stop)
        out += part
    return out


def _pairs(usual) -> list[tuple[str, str]]:
    """(state, relation text) pairs of a label's :class:`UsualStates` (None: none)."""
    return [(st.label, relation_text(st)) for st in usual.states] if usual is not None else []


def default_draft() -> UnitDraft:
    return UnitDraft(inputs=[ObjectDraft(states=[StateDraft()])], outputs=[
        ObjectDraft(states=[StateDraft()])])


class ObjectBlock(Vertical):
    """One object: its label and flag, then one row per state."""

    def __init__(self, side: str, j: int, obj: ObjectDraft, *, indexed: bool, source,
                 read_only: bool) -> None:
        super().__init__(classes="object-block")
        self.side, self.j, self.obj = side, j, obj
        self.indexed, self.source, self.read_only = indexed, source, read_only

    def compose(self) -> ComposeResult:
        side, j, o = self.side, self.j, self.obj
        with Horizontal(classes="object-row row"):
            yield Marker((side, j, None))
            yield FieldInput((side, j, None, "label"), o.label, kind="labels",
                             placeholder="object", source=self.source, classes="label",
                             disabled=self.read_only)
            if self.indexed:
                yield MovedBox((side, j, None, "moved"), o.moved, disabled=self.read_only)
        for k, s in enumerate(o.states):
            yield self.state_row(k, s)

    def state_row(self, k: int, s: StateDraft) -> Horizontal:
        side, j = self.side, self.j
        return Horizontal(
            Marker((side, j, k)),
            FieldInput((side, j, k, "state"), s.label, kind="states", placeholder="state",
                       source=self.source, classes="state", disabled=self.read_only),
            FieldInput((side, j, k, "relation"), s.relation, kind="relation",
                       placeholder="[object] or {a,b}", source=self.source,
                       classes="relation", disabled=self.read_only),
            classes="state-row row")


class UnitEditor(VerticalScroll):
    """Add or edit one unit of the open file."""

    BINDINGS = bindings(EDITOR)
    HELP = """\
**Unit editor.** Type the input objects, the motion and the output objects.
Labels, states and motions complete from the universal FOON (typing or ctrl+space opens
the list, Enter or → takes the highlighted top suggestion: best match, then the count
shown). Tab and shift+Tab always move between fields; Up/Down go to the row above/below
when no list is open. **alt+shift+i / m / w / e / u / f** jump to the inputs, motion,
start, end, outputs, first empty field. Relations are `[object]` or `{a,b}`.
Diagnostics below the form are those `foon validate` gives this unit in the file;
a state the workspace's vocabulary does not have is a FOON304 warning ("did you mean").
New ids are the workspace's: the id its files give the label, else the next free one
(FOON503/504 warn where this file differs from another); a unit applied while the
workspace is still loading waits for its ids.
**ctrl+r** puts the unit into the file, **ctrl+s** also saves it.
With a video, **alt+w** / **alt+e** set the start / end to its playhead (Video keys below).

**Prediction from the universal FOON.** After the inputs, the motion list leads with the
motions that universal units with these inputs use (`3 files with these inputs`; then
these labels, then similar inputs). After the motion, the Outputs heading shows the
proposal: **alt+h** fills every output row with it, states included (again: the next
proposal), and the cursor goes to the first output's label (selected: type to replace
it, Tab to keep it); it never replaces outputs you typed. A label taken from the list
brings the states it has in at least half of its uses on that side (shown as
`+ states`), into rows with nothing typed; the cursor stays in the label. An input label
noted `moves` usually moves: taking it turns its flag on (**alt+m** turns it off again).
An empty motion, state or relation field names its prediction in its placeholder
(`motion, Enter: crack`): **Enter** takes it, the cursor stays. A state: an output's
`in [x]` as its input has it, else one usual here; a relation: as the input has it,
else one the universal FOON gives this state naming an object of this unit.

**Quick-entry line** (**alt+shift+q**; Esc leaves it): a whole unit on one line,
`bread[whole] + knife^[clean] > slice @ 0:12-0:20 > bread[sliced] + knife[clean]`:
inputs `>` motion `>` outputs; objects joined by `+`, states in `[ ]` separated by `,`,
a state's related objects `[x]` or ingredients `{a,b}` as in a file (`in [bowl]`,
`contains {salt,egg}`), `^` after a label: it moves (flag 1), `*` after the motion:
composite, `@ start-end` its times. It completes as the fields do (labels with their
usual states, predicted motions; right after the last `>`, the whole proposed outputs).
Enter makes it a new unit after the selected one (the unit being edited is applied
first, as ctrl+n does) and empties the line, where the cursor stays; a line that is not
a unit gets one message naming the column, and the cursor goes there.
"""

    def __init__(self, *, source: CompletionSource | None = None,
                 id: str | None = None) -> None:
        super().__init__(id=id)
        self.source = source  # the universal FOON's words, for the fields
        self.session = None
        self.doc = None
        self.draft: UnitDraft = default_draft()
        self.index: int | None = None  # the unit being edited; None for a new one
        self.insert_at: int | None = None  # where a new unit goes
        self.check: DraftCheck | None = None
        self._baseline: list[str] | None = None  # the lines as loaded, to tell edits
        self._focus_path: Path | None = None
        self._building = False
        self._build_lock: asyncio.Lock | None = None
        self._blocks_version = 0
        self._last_build: asyncio.Future | None = None
        self.proposal_key = "alt+h"  # the take-proposal key as remapped (set by the screen)
        # Makes a quick-entry line's draft the unit being edited (the screen sets it: it
        # applies the unit being edited first, as ctrl+n does); True when it did.
        self.on_quick_unit = None
        self._taken_proposal: tuple | None = None  # (signature, index, outputs as taken)
        self._parts: dict[str, Static] = {}  # the title, diagnostics and raw view, by id
        self._held: tuple[Path | None, int] = (None, 0)  # see _hold

    # --- layout ----------------------------------------------------------
    def compose(self) -> ComposeResult:
        yield Static("No file open", id="editor-title")
        quick = QuickEntry(self)
        quick.display = False  # until asked for (quick-entry key)
        yield quick
        yield Static("Inputs", classes="section")
        yield Vertical(id="inputs")
        yield Static("Motion", classes="section")
        with Horizontal(id="motion-row", classes="row"):
            yield Marker(("motion",))
            yield FieldInput(("motion", "label"), "", kind="motions", placeholder="motion",
                             source=self, classes="motion")
            yield FieldInput(("motion", "start"), "", kind="time", placeholder="start",
                             source=None, classes="time")
            yield FieldInput(("motion", "end"), "", kind="time", placeholder="end",
                             source=None, classes="time")
        yield Static("Outputs", id="outputs-title", classes="section")
        yield Vertical(id="outputs")
        yield Static("", id="diagnostics")
        yield Static("", id="raw")

    def candidates(self, kind: str) -> Candidates:
        """The fields' completion source: the given one, with the unit's own objects
        first in a relation (the likely ``[x]`` and ``{a,b}``)."""
        counts, first = self.source.candidates(kind) if self.source is not None else ({}, [])
        if kind == "relation":
            d = self.draft
            first = [o.label for o in (*d.inputs, *d.outputs) if o.label.strip()]
        return counts, first

    # --- prediction from the universal FOON ------------------------------------------
    @property
    def predictor(self):
        return self.session.predictor if self.session is not None else None

    def input_keys(self, inputs: list[ObjectDraft] | None = None) -> list:
        """The identities of the inputs typed so far (objects without a label left out);
        the form's, or those of ``inputs`` (the quick-entry line's)."""
        keys = [object_key(o.label, [(s.label, s.relation) for s in o.states])
                for o in (self.draft.inputs if inputs is None else inputs)]
        return [k for k in keys if k is not None]

    def predicted_motions(self, inputs: list[ObjectDraft] | None = None, limit: int = 5):
        p = self.predictor
        return p.motions(self.input_keys(inputs), limit=limit) if p is not None else []

    def proposals(self, inputs: list[ObjectDraft] | None = None,
                  motion: str | None = None) -> list[Proposal]:
        """Whole outputs for the motion typed after these inputs, most files first."""
        p = self.predictor
        if p is None:
            return []
        return p.outputs(self.input_keys(inputs), self.draft.motion if motion is None else motion)

    def motion_notes(self, inputs: list[ObjectDraft] | None = None) -> dict[str, str]:
        """The predicted motions, each with why: ``2 files with these inputs``."""
        word = {EXACT: "with these inputs", LABELS: "with these labels"}
        return {m.motion: f"{m.files} file{'s' * (m.files != 1)} "
                          f"{word.get(m.tier, 'with similar inputs')}"
                for m in self.predicted_motions(inputs)}

    def usual_states(self, label: str, side: str):
        """The states ``label`` usually has on ``side``, when usual enough to fill in."""
        p = self.predictor
        found = p.states(label, side, limit=1) if p is not None else []
        return found[0] if found and found[0].usual and found[0].states else None

    def _usual(self, path: Path, label: str | None = None):
        p = self.predictor
        if p is None or len(path) != 4:
            return []
        side, j = path[0], path[1]
        objs = self._objs(side)
        if label is None:
            if j >= len(objs):
                return []
            label = objs[j].label
        return p.states(label, side)

    def field_candidates(self, path: Path, kind: str) -> Candidates:
        return self.candidates(kind)

    def field_predictions(self, path: Path, kind: str) -> dict[str, str]:
        """What leads the field's list: the motions units with these inputs use; in a
        state field, the states the object's label usually has on its side."""
        if kind == "motions":
            return self.motion_notes()
        if kind == "states":
            obj = self._objs(path[0])[path[1]]
            typed = {s.label for s in obj.states}
            out: dict[str, str] = {}
            for st in self._as_input(path[0], obj):
                if st.label.strip() and st.label not in typed:
                    out.setdefault(st.label, "as an input")
            for usual in self._usual(path):
                for st in usual.states:
                    if st.label not in typed:
                        out.setdefault(st.label, "usual here")
            return out
        return {}

    def _as_input(self, side: str, obj: ObjectDraft) -> list[StateDraft]:
        """The states with a relation that the input of the same label has, for an output:
        where an object is usually stays (``in [bowl]``), while the other states are
        what the unit changes."""
        if side != "out":
            return []
        label = " ".join(obj.label.split())
        same = next((o for o in self.draft.inputs if " ".join(o.label.split()) == label
                     and label), None)
        return [st for st in same.states if st.relation.strip()] if same is not None else []

    def predicted_relation(self, path: Path) -> str | None:
        """The relation Enter takes in an empty relation field: the one the same state of
        the same object has as an input; else one the universal FOON gives this label's
        state on this side naming only objects of this unit; else the object of this
        unit that this state names most often in the universal FOON."""
        p = self.predictor
        side, j, k = path[0], path[1], path[2]
        objs = self._objs(side)
        if p is None or j >= len(objs) or k is None or k >= len(objs[j].states):
            return None
        obj = objs[j]
        name = " ".join(obj.states[k].label.split())
        if not name:
            return None
        for st in self._as_input(side, obj):
            if " ".join(st.label.split()) == name and st.relation.strip():
                return st.relation.strip()
        label = " ".join(obj.label.split())
        here = {" ".join(o.label.split()) for o in (*self.draft.inputs, *self.draft.outputs)}
        here -= {label, ""}
        for st, _ in p.relations(label, side, name, limit=8):
            if set(st.related or st.ingredients or ()) <= here:
                return relation_text(st)
        opener, counts = p.related_items(name)
        found = [x for x in sorted(here) if counts.get(x)]
        if not found:
            return None
        best = max(found, key=lambda x: counts[x])
        return f"{opener}{best}{']' if opener == '[' else '}'}"

    def field_notes(self, path: Path, kind: str, items: list[str]) -> dict[str, str]:
        """Beside each label offered: the states it usually has on this side."""
        if kind != "labels" or len(path) != 4:
            return {}
        return self.label_notes(items, path[0])

    def label_notes(self, items: list[str], side: str) -> dict[str, str]:
        """Beside each label offered: the states taking it fills in (``+ whole``)."""
        notes = {}
        for item in items:
            usual = self.usual_states(item, side)
            note = [usual.describe()] if usual is not None else []
            if self.usually_moves(item, side, _pairs(usual)):
                note.append("moves")
            if note:
                notes[item] = "+ " + " · ".join(note)
        return notes

    def usually_moves(self, label: str, side: str, states: list[tuple[str, str]]) -> bool:
        """Whether ``label`` with ``states`` ((state, relation text) pairs) usually moves
        as an input (:meth:`Predictor.moves`). Outputs are not guessed: annotators set
        their flags both ways (2,570 zeros and 1,944 ones in FOON.txt + FOON-111), and
        the dialect without flags has none."""
        p = self.predictor
        if p is None or side != "in" or not self.indexed:
            return False
        key = object_key(label, states)
        return key is not None and p.moves(key, side)

    def suggestion_taken(self, path: Path, choice: str) -> asyncio.Future | None:
        """A label suggestion was taken: fill the object's state rows, when none is typed
        yet, with the states this label usually has on this side (at least half of its
        uses there: see UsualStates.usual), and turn its motion flag on when such an
        object usually moves there. The cursor stays in the label."""
        if len(path) != 4 or path[3] != "label" or self.read_only:
            return None
        side, j = path[0], path[1]
        objs = self._objs(side)
        if j >= len(objs):
            return None
        obj = objs[j]
        typed = any(s.label.strip() or s.relation.strip() for s in obj.states)
        usual = None if typed else self.usual_states(choice, side)
        if not obj.moved and self.usually_moves(choice, side, _pairs(usual) if usual else [
                (s.label, s.relation) for s in obj.states]):
            self._set_moved(side, j)
        if usual is None:
            return None
        rows = len(obj.states)
        filled = [StateDraft(st.label, relation_text(st)) for st in usual.states]
        obj.states = filled + obj.states[len(filled):]
        for k, st in enumerate(filled[:rows]):  # the rows there are: set as if typed
            for f, value in (("state", st.label), ("relation", st.relation)):
                w = self._field((side, j, k, f))
                if isinstance(w, FieldInput) and w.value != value:
                    w.set_quietly(value)
        self.post_message(DraftChanged())
        self.revalidate()
        blocks = [b for b in self.query(ObjectBlock) if (b.side, b.j) == (side, j)]
        if len(filled) <= rows or not blocks:
            return None
        # More states than rows: add rows to this object only. Nothing is rebuilt, so
        # the cursor stays in the label (Tab goes to its first state).
        new_rows = [blocks[0].state_row(k, st) for k, st in enumerate(filled) if k >= rows]
        return asyncio.ensure_future(self._mount_rows(blocks[0], new_rows))

    def _set_moved(self, side: str, j: int) -> None:
        """Turn an object's motion flag on (a predicted flag is only ever turned on)."""
        box = self._field((side, j, None, "moved"))
        if isinstance(box, MovedBox):
            box.value = True  # its watcher updates the draft
        else:
            self._objs(side)[j].moved = True

    async def _mount_rows(self, block: ObjectBlock, rows: list[Horizontal]) -> None:
        await block.mount_all(rows)
        self.revalidate()  # the new rows' markers

    def _proposal_signature(self) -> tuple:
        return (tuple(sorted(self.input_keys())), " ".join(self.draft.motion.split()))

    def _show_predicted(self) -> None:
        """Each empty motion, state and relation field names the prediction Enter takes
        there."""
        for w in self.query(FieldInput):
            if w.kind in ("motions", "states", "relation"):
                w.show_predicted()

    def _show_proposal(self) -> None:
        """The Outputs heading names the proposal that the take-proposal key would take."""
        title = self.query("#outputs-title")
        if not title:
            return
        text = Text("Outputs", no_wrap=True, overflow="ellipsis")
        choice = self._next_proposal()
        if choice is not None:
            i, proposals = choice
            p = proposals[i]
            text.append(f"  {self.proposal_key}: ", style="bold")
            text.append(p.describe(), style="not bold")
            n = len(proposals)
            more = f" · {i + 1} of {n}" if n > 1 else ""
            text.append(f"  ({p.files} file{'s' * (p.files != 1)}{more})", style="dim not bold")
        update_if_changed(title.first(Static), text, fixed=True)

    def _next_proposal(self) -> tuple[int, list[Proposal]] | None:
        """(index, proposals) of what the take-proposal key takes now; None when it
        would take nothing (no proposal, or outputs typed by hand)."""
        if self.read_only:
            return None
        proposals = self.proposals()
        if not proposals:
            return None
        outs = self.draft.outputs
        taken = self._taken_proposal
        if taken is not None and outs == taken[2]:  # untouched since taken: the next one
            if taken[0] == self._proposal_signature():
                return (taken[1] + 1) % len(proposals), proposals
            return 0, proposals
        if all(o.blank for o in outs):
            return 0, proposals
        return None

    async def action_take_proposal(self) -> None:
        """Fill the outputs with the whole proposal (again: the next one). Never over
        outputs typed by hand."""
        choice = self._next_proposal()
        if choice is None:
            if self.proposals():
                self.notify("The outputs are already typed: remove them (alt+x) or revert "
                            "(alt+r) to take a proposal", severity="warning")
            elif not self.draft.motion.strip():
                self.notify("Type the inputs and the motion first: the proposal is what "
                            "universal units with them produce", severity="warning")
            else:
                self.notify("No universal unit with this motion has inputs like these",
                            severity="warning")
            return
        i, proposals = choice
        self.draft.outputs = [object_draft(o, keep=False) for o in proposals[i].outputs]
        self._taken_proposal = (self._proposal_signature(), i,
                                [o.copy() for o in self.draft.outputs])
        await self._structure_changed(("out", 0, None, "label"))

    async def quick_unit(self, draft: UnitDraft) -> bool:
        if self.on_quick_unit is None or self.read_only:
            return False
        return bool(await self.on_quick_unit(draft))

    def action_quick_entry(self) -> None:
        """Show the quick-entry line and put the cursor in it (Escape leaves it)."""
        line = self.query_one(QuickEntry)
        if not line.display:
            line.display = True
        self.screen.set_focus(line)

    def predictor_ready(self) -> None:
        """A new predictor: show what it proposes for the unit being typed."""
        if self.is_mounted:
            self._show_proposal()
            self._show_predicted()

    @property
    def indexed(self) -> bool:
        return self.doc is None or self.doc.dialect == "indexed"

    @property
    def read_only(self) -> bool:
        return self.doc is not None and self.doc.read_only

    # --- binding to a document ----------------------------------------------
    # Each of these rebuilds the rows and returns an optionally-awaitable: key actions
    # await it, so keys typed right after land in the new rows.
    def bind(self, session, doc) -> AwaitComplete:
        if doc is not self.doc:
            self.index = None  # another file: its first unit, not the old file's index
        self.session, self.doc = session, doc
        if doc is None:
            self.index = self.insert_at = None
            self.draft = default_draft()
            return self._rebuild()
        if doc.units:
            return self.load_unit(0 if self.index is None else min(self.index,
                                                                    len(doc.units) - 1))
        return self.new_unit(0)

    def load_unit(self, index: int, focus: Path | None = None) -> AwaitComplete:
        assert self.doc is not None
        self.index, self.insert_at = index, None
        self.draft = draft_from_unit(self.doc.units[index])
        self._set_baseline()
        return self._rebuild(focus)

    def new_unit(self, insert_at: int | None = None, draft: UnitDraft | None = None,
                 focus: Path | None = None) -> AwaitComplete:
        n = len(self.doc.units) if self.doc is not None else 0
        self.index = None
        self.insert_at = n if insert_at is None else max(0, min(insert_at, n))
        self.draft = draft or default_draft()
        self._baseline = [] if draft is not None else None
        if draft is None:
            self._set_baseline()
        return self._rebuild(focus)

    def load_draft(self, draft: UnitDraft, index: int | None,
                   insert_at: int | None) -> AwaitComplete:
        """Put back a journalled draft (its ``like`` is the unit it edits)."""
        self.index, self.insert_at = index, insert_at
        self.draft = draft
        self._baseline = []
        if index is not None and self.doc is not None and index < len(self.doc.units):
            original = draft_from_unit(self.doc.units[index])
            self._baseline = self._lines_of(original)
        return self._rebuild()

    def _lines_of(self, draft: UnitDraft) -> list[str]:
        if self.session is None or self.doc is None:
            return []
        return draft_lines(draft, self.doc.dialect, self.session.allocator(self.doc))[0]

    def _set_baseline(self) -> None:
        self._baseline = self._lines_of(self.draft)

    # --- state ---------------------------------------------------------------
    @property
    def dirty(self) -> bool:
        if self.check is None or self._baseline is None:
            return False
        return self.check.lines != self._baseline

    def times(self) -> tuple[str, str]:
        return self.draft.start, self.draft.end

    def set_time(self, which: Literal["start", "end"], text: str) -> None:
        """Set the motion's start or end field as if typed (the video pane's marks)."""
        if which not in ("start", "end"):
            raise ValueError(f"which must be 'start' or 'end', not {which!r}")
        field = self._field(("motion", which))
        if field is not None and field.value != text:
            field.set_quietly(text)  # the field tells field_changed, as typing does
        else:
            self.field_changed(("motion", which), text)

    # --- rebuilding the rows -----------------------------------------------
    def _rebuild(self, focus: Path | None = None) -> AwaitComplete:
        # The check follows the new draft now, not when the rows are built: a key
        # pressed in between (ctrl+s) must see whether this draft is edited.
        self.check = self._check_now()
        self._blocks_version += 1
        if focus is not None:
            self._focus_path = focus
        self._building = True
        self._last_build = asyncio.ensure_future(self._build(self._blocks_version))
        return AwaitComplete(self._last_build)

    async def settled(self) -> None:
        """Wait until the rows of the latest rebuild are mounted."""
        while self._last_build is not None and not self._last_build.done():
            await asyncio.shield(self._last_build)

    async def _build(self, version: int) -> None:
        if self._build_lock is None:
            self._build_lock = asyncio.Lock()
        async with self._build_lock:
            if version != self._blocks_version or not self.is_mounted:
                return  # a later rebuild does the work
            for side, box_id, objs in (("in", "#inputs", self.draft.inputs),
                                       ("out", "#outputs", self.draft.outputs)):
                box = self.query_one(box_id, Vertical)
                await box.remove_children()
                await box.mount_all(
                    ObjectBlock(side, j, o, indexed=self.indexed, source=self,
                                read_only=self.read_only)
                    for j, o in enumerate(objs))
            for f, value in (("label", self.draft.motion), ("start", self.draft.start),
                             ("end", self.draft.end)):
                w = self._field(("motion", f))
                if w is not None:
                    if w.value != value:
                        w.set_quietly(value)
                    disabled = self.read_only or (f != "label" and not self.indexed)
                    if w.disabled != disabled:
                        w.disabled = disabled
                    shown = f == "label" or self.indexed
                    if w.display != shown:
                        w.display = shown
            self.revalidate()
            self._update_title()
            self._building = False
            self.post_message(DirtyChanged())  # the screen's title says if edits are unsaved
            if self._focus_path is not None:
                path, self._focus_path = self._focus_path, None
                self._focus_now(path)  # now, not after the keys already queued

    def _usable(self, w: Widget) -> bool:
        return not w.disabled and w.display

    def jump_target(self, target: str) -> Path:
        """The field a jump key (:data:`JUMPS`) goes to in the form as it is now."""
        path = JUMPS[target]
        if path == FIRST_EMPTY:
            return self._first_empty()
        return path

    def _first_empty(self) -> Path:
        # relations are optional: the first empty label, state, motion or time
        empty = [w for w in self.query(FieldInput)
                 if self._usable(w) and not w.value and w.path[-1] != "relation"]
        return empty[0].path if empty else self.first_path()

    def _focus_now(self, path: Path) -> bool:
        if path == FIRST_EMPTY:
            path = self._first_empty()
        w = self._field(path)
        if w is None or not self._usable(w):
            return False
        self.screen.set_focus(w)
        return True

    def focus_path(self, path: Path) -> None:
        """Put the cursor on a field now, or when the rows being built are mounted."""
        if self._building:
            self._focus_path = path
        else:
            self._focus_now(path)

    def go(self, target: str) -> None:
        """A jump key: ``target`` is one of :data:`JUMPS`."""
        self.focus_path(JUMPS[target])

    def move_row(self, field: Widget, delta: int) -> None:
        """Up/Down with no list open: go to :meth:`row_neighbour`."""
        target = self.row_neighbour(field, delta)
        if target is not None:
            self.screen.set_focus(target)

    def row_neighbour(self, field: Widget, delta: int) -> Widget | None:
        """The field in the row above (-1) or below (1) ``field``'s row, in the same
        column where that row has one (else its last field); None at the first or
        last row."""
        rows = [r for r in self.query(".row") if self._row_fields(r)]
        here = field.parent
        if here not in rows or field not in self._row_fields(here):
            return None
        i = rows.index(here) + delta
        if not 0 <= i < len(rows):
            return None
        column = self._row_fields(here).index(field)
        target = self._row_fields(rows[i])
        return target[min(column, len(target) - 1)]

    def _row_fields(self, row: Widget) -> list[Widget]:
        return [w for w in row.children if isinstance(w, FieldInput) and self._usable(w)]

    def _field(self, path: Path) -> Widget | None:
        for w in self.query(FieldInput):
            if w.path == path:
                return w
        if len(path) == 4 and path[3] == "moved":
            for w in self.query(MovedBox):
                if w.path == path:
                    return w
        return None

    def _part(self, widget_id: str) -> Static:
        """A part composed once (the title, diagnostics, raw view), found once: a query
        walks the whole form, and these are shown on every keystroke."""
        part = self._parts.get(widget_id)
        if part is None or part.parent is None:
            part = self._parts[widget_id] = self.query_one(f"#{widget_id}", Static)
        return part

    def _update_title(self) -> None:
        title = self._part("editor-title")
        if self.doc is None:
            update_if_changed(title, Text("No file open: ctrl+o opens one, ctrl+t creates one"),
                              fixed=True)
            return
        n = len(self.doc.units)
        if self.index is None:
            where = f"after unit {self.insert_at}" if self.insert_at else "at the top"
            text = f"New unit ({where})"
        else:
            # the motion being edited, as the raw view shows it (not the file's, which
            # an undo under an edited unit changes)
            motion = self.draft.motion.strip()
            text = f"Unit {self.index + 1} of {n}" + (f": {motion}" if motion else "")
        if self.read_only:
            text += "  [read-only]"
        elif self.dirty:
            text += "  (edited)"
        update_if_changed(title, Text(text), fixed=True)  # a label is text, never markup

    # --- the draft follows the fields ----------------------------------------
    def _set(self, path: Path, value) -> bool:
        d = self.draft
        if path[0] == "motion":
            attr = "motion" if path[1] == "label" else path[1]
            if getattr(d, attr) == value:
                return False
            setattr(d, attr, value)
            return True
        side, j, k, field = path
        objs = d.inputs if side == "in" else d.outputs
        if j >= len(objs):
            return False
        o = objs[j]
        if field == "label":
            changed, o.label = o.label != value, value
        elif field == "moved":
            changed, o.moved = o.moved != value, bool(value)
        else:
            s = o.states[k]
            attr = "label" if field == "state" else "relation"
            changed = getattr(s, attr) != value
            setattr(s, attr, value)
        return changed

    def field_changed(self, path: Path, value) -> None:
        """A field's value changed (typed, pasted, or set by code such as a mark)."""
        if self._set(path, value):
            self.revalidate()
            self.post_message(DraftChanged())


    # --- checking ------------------------------------------------------------
    def _check_now(self) -> DraftCheck | None:
        if self.session is None or self.doc is None:
            return None
        return self.session.check(self.doc, self.draft, self.index, self.insert_at)

    def revalidate(self) -> DraftCheck | None:
        self.check = self._check_now()
        if self.check is None:
            self._show([], [])
        else:
            self._show(self.check.diagnostics, self.check.lines)
        return self.check

    def _show(self, diags: list[Diagnostic], lines: list[str]) -> None:
        worst: dict[tuple, str] = {}
        for d in diags:
            role = self.check.role_of(d) if self.check else None
            if role is None and self.check and self.check.roles:
                role = self.check.roles[0]
            if role is None:
                continue
            sev = "error" if d.is_error else "warning"
            if worst.get(role) != "error":
                worst[role] = sev
        for m in self.query(Marker):
            m.show(worst.get(m.role))
        box = self._part("diagnostics")
        if not lines:
            t = Text("Empty unit: type its inputs, motion and outputs.", style="dim")
        elif not diags:
            t = Text("✓ no problems", style="green")
        else:
            t = Text()
            for i, d in enumerate(diags):
                if i:
                    t.append("\n")
                style = "bold red" if d.is_error else "yellow"
                t.append("✗ " if d.is_error else "! ", style=style)
                t.append(f"{d.line}:{d.col} ", style="dim")
                t.append(d.code, style=style)
                t.append(f" {d.message}")
        update_if_changed(box, self._hold(box, t))
        raw = self._part("raw")
        update_if_changed(raw, Text("\n".join(_expand(line) for line in lines), style="dim",
                                    no_wrap=True, overflow="ellipsis") if lines else "")
        if self.is_mounted:
            self._update_title()
            self._show_proposal()
            self._show_predicted()

    def _hold(self, box: Static, text: Text) -> Text:
        """While one field is typed in, the diagnostics only grow (blank rows keep their
        height): a box that shrinks lays out the whole form, and the keys that do it are
        the slowest (the first letter typed into a field, the last Backspace)."""
        field = self._focused_path()
        rows = _height(box, text)
        if rows is None:
            return text
        held_field, held_rows = self._held
        if field is not None and field == held_field and rows < held_rows:
            text.append("\n" * (held_rows - rows))
        else:
            self._held = (field, rows)
        return text

    # --- where the cursor is ----------------------------------------------------
    def _focused_path(self) -> Path | None:
        w = self.screen.focused if self.is_mounted else None
        return getattr(w, "path", None) if w is not None and self in w.ancestors else None

    def cursor_path(self) -> Path | None:
        """The field the cursor is in, if it is in the form."""
        return self._focused_path()

    def _focused_object(self) -> tuple[str, int, int | None] | None:
        p = self._focused_path()
        if p is None or p[0] == "motion":
            return None
        return p[0], p[1], p[2]

    def _object_or_warn(self) -> tuple[str, int, int | None] | None:
        """The object under the cursor for an action that needs one; None with a warning."""
        where = self._focused_object()
        if where is None:
            self.notify("Put the cursor on an object first", severity="warning")
        return where

    def _objs(self, side: str) -> list[ObjectDraft]:
        return self.draft.inputs if side == "in" else self.draft.outputs

    async def _structure_changed(self, focus: Path | None) -> None:
        self.post_message(DraftChanged())
        await self._rebuild(focus)

    # --- actions -------------------------------------------------------------
    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        edits = {"add_object", "add_state", "duplicate_object", "remove_row", "toggle_moved",
                 "take_proposal", "quick_entry"}
        return not (self.read_only and action in edits)

    async def action_add_object(self, side: str) -> None:
        objs = self._objs(side)
        at = len(objs)
        where = self._focused_object()
        if where is not None and where[0] == side:
            at = where[1] + 1
        objs.insert(at, ObjectDraft(states=[StateDraft()]))
        await self._structure_changed((side, at, None, "label"))

    async def action_add_state(self) -> None:
        if (where := self._object_or_warn()) is None:
            return
        side, j, k = where
        states = self._objs(side)[j].states
        at = len(states) if k is None else k + 1
        states.insert(at, StateDraft())
        await self._structure_changed((side, j, at, "state"))

    async def action_duplicate_object(self) -> None:
        if (where := self._object_or_warn()) is None:
            return
        side, j, _ = where
        copy = self._objs(side)[j].copy()
        copy.like = None
        for s in copy.states:
            s.like = None
        if side == "in":  # an input usually reappears as an output, in a new state
            self.draft.outputs.append(copy)
            await self._structure_changed(("out", len(self.draft.outputs) - 1, None, "label"))
        else:
            self.draft.outputs.insert(j + 1, copy)
            await self._structure_changed(("out", j + 1, None, "label"))

    async def action_remove_row(self) -> None:
        where = self._focused_object()
        if where is None:
            return
        side, j, k = where
        objs = self._objs(side)
        if k is not None:
            del objs[j].states[k]
            focus = (side, j, k - 1, "state") if k > 0 else (side, j, None, "label")
        else:
            del objs[j]
            if not objs:
                objs.append(ObjectDraft(states=[StateDraft()]))
            focus = (side, max(0, j - 1), None, "label")
        await self._structure_changed(focus)

    def action_toggle_moved(self) -> None:
        where = self._focused_object()
        if where is None or not self.indexed:
            return
        side, j, _ = where
        o = self._objs(side)[j]
        box = self._field((side, j, None, "moved"))
        if isinstance(box, MovedBox):
            box.value = not o.moved  # its watcher updates the draft

    def chain_from(self, prev_i: int) -> AwaitComplete:
        """A new unit after unit ``prev_i`` whose inputs are its outputs."""
        assert self.doc is not None
        draft = chain_draft(self.doc.units[prev_i])
        draft.outputs = [ObjectDraft(states=[StateDraft()])]
        self.post_message(DraftChanged())
        return self.new_unit(prev_i + 1, draft, focus=FIRST_EMPTY)

    def previous_index(self) -> int | None:
        """The unit a chained unit follows: the one edited, or the one before a new unit."""
        if self.doc is None or not self.doc.units:
            return None
        if self.index is not None:
            return self.index
        at = self.insert_at if self.insert_at is not None else len(self.doc.units)
        return at - 1 if at > 0 else None

    async def action_revert(self) -> None:
        self.post_message(DraftChanged())
        if self.index is not None and self.doc is not None and self.index < len(self.doc.units):
            await self.load_unit(self.index)
        else:
            await self.new_unit(self.insert_at)

    # --- the file's units changed under the editor ----------------------------------
    def unit_removed(self, index: int) -> None:
        """Unit ``index`` left the file: a new unit in its place if it was the one edited."""
        if self.index == index:
            self.new_unit(index)
        elif self.index is not None and self.index > index:
            self.index -= 1

    def unit_moved(self, index: int, to: int) -> None:
        if self.index == index:
            self.index = to

    def units_changed(self, *, new_if_gone: bool = True) -> None:
        """Undo, redo or a save changed the units: show the unit again unless it has
        edits (a new unit when it is gone, if ``new_if_gone``)."""
        if self.dirty or self.doc is None:
            return
        n = len(self.doc.units)
        here = self.cursor_path()  # the cursor stays in its field
        if self.index is not None and self.index < n:
            self.load_unit(self.index, focus=here)
        elif new_if_gone:
            self.new_unit(min(self.insert_at or n, n), focus=here)

    def first_path(self) -> Path:
        return ("in", 0, None, "label") if self.draft.inputs else ("motion", "label")

    def focus_first(self) -> None:
        if self._building:  # rows are being mounted: focus when they are
            self._focus_path = self._focus_path or self.first_path()
            return
        fields = [w for w in self.query(FieldInput) if self._usable(w)]
        if fields:
            self.screen.set_focus(fields[0])
        else:
            self.focus()
