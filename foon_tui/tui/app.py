"""The annotator TUI: write functional units, merge them live, search in a side pane.

One screen: the unit list of the open file (left), the unit editor (centre, with
the video pane under it), and the universal FOON and search panes (right). Below 120 columns the right column is hidden until asked
for, and then takes the place of the unit list.

Loading, saving (with its merge) and searching run in worker threads; the
session's lock keeps them off the index at the same time. Every change to a
file is journalled (:mod:`foon_tui.annotate.journal`) until it is saved.

Build the app with :func:`make_app`; ``foon tui`` and the tests both do.

The video pane (:class:`~foon_tui.tui.widgets.video.pane.VideoPane`, in ``#video-pane``
under the editor) drives mpv and follows the timestamp log. Its keys (the
``Video`` group of :mod:`foon_tui.tui.keymap`) are app bindings with priority, run by
:class:`~foon_tui.tui.widgets.video.actions.VideoActions`, so marks work inside an
editor field; a mark goes into the edited unit through
:class:`~foon_tui.tui.widgets.video.target.EditorTarget` (``UnitEditor.set_time``).
Opening a file looks up its video from its ``# Source:`` header (``[video]`` of
foon.toml otherwise).
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from functools import partial
from pathlib import Path

from rich.text import Text
from textual import on, work
from textual.app import App, ComposeResult, SystemCommand
from textual.command import DiscoveryHit, Hit, Hits, Provider
from textual.containers import Horizontal, Vertical
from textual.screen import Screen
from textual.widget import Widget
from textual.widgets import Static

from ..annotate.document import ConflictError, Document, ReadOnlyError, conflict_copy_path
from ..annotate.editing import FULL_CHECK_LIMIT
from ..annotate.journal import Journal, draft_from_json, draft_to_json
from .keymap import APP, GROUPS, VIDEO, bindings, check_keymap, effective_keys
from .messages import DraftChanged, EditUnit, SearchRequested, ShowProvenance, UnitHighlighted
from .screens.dialogs import conflict_dialog, quit_dialog, restore_dialog
from .screens.files import NEW, FilePickerScreen, NewFileScreen
from .screens.help import HelpScreen
from .screens.trust import ask_trust
from ..annotate.session import SaveReport, Session
from ..annotate.trust import resolve as resolve_trust
from ..times import infer_format
from .widgets.editor.completion import SuggestionList
from .widgets.editor.unit_editor import UnitEditor, update_if_changed
from .widgets.footer import QuietFooter
from .widgets.search.pane import SearchPane
from .widgets.subgraph.unit_list import SubgraphPane, UnitList
from .widgets.universal.pane import UniversalPane
from .widgets.video.actions import VideoActions
from .widgets.video.pane import VideoPane
from .widgets.video.target import EditorTarget
from ..annotate.workspace import Workspace

NARROW = 120  # below this many columns the side column is hidden by default
DOC_ACTIONS = {"save", "undo", "redo", "new_unit", "from_previous", "apply_unit", "delete_unit", "move_unit",
               "open_file", "new_file", "run_search", "focus_pane", "toggle_pane",
               "resize_pane", "video"}


def conflict_stamp() -> str:
    """The time stamp in the name of a "keep both" copy."""
    return time.strftime("%Y%m%d-%H%M%S")


class FileCommands(Provider):
    """Palette entries to open each subgraph file of the workspace."""

    def _files(self) -> list[tuple[str, Path]]:
        app = self.app
        if not isinstance(app, FoonApp):
            return []
        return [(app.session.display(p), p) for p in app.session.subgraph_paths()]

    async def search(self, query: str) -> Hits:
        matcher = self.matcher(query)
        app = self.app
        for name, path in self._files():
            title = f"Open {name}"
            if (score := matcher.match(title)) > 0:
                yield Hit(score, matcher.highlight(title), partial(app.open_path, path),
                          help="Switch the editor to this subgraph file")

    async def discover(self) -> Hits:
        app = self.app
        for name, path in self._files():
            yield DiscoveryHit(f"Open {name}", partial(app.open_path, path),
                               help="Switch the editor to this subgraph file")


class FoonApp(VideoActions, App):
    CSS_PATH = "app.tcss"
    TITLE = "foon"
    BINDINGS = bindings(APP) + bindings(VIDEO)
    COMMANDS = App.COMMANDS | {FileCommands}

    def __init__(self, workspace: Workspace, *, journal: bool = True,
                 cursor_blink: bool = True, watch_interval: float | None = 2.0,
                 restore: bool = True, video: bool = True,
                 video_headless: bool = False) -> None:
        super().__init__()
        self.workspace = workspace
        self.video_enabled = video
        self.video_headless = video_headless  # mpv without a window or sound (tests)
        self.session = Session(workspace)
        self.trust = resolve_trust(workspace)  # what mpv may run: never foon.toml's program
        self.journal = Journal(workspace.journal_dir, workspace.root) if journal else None
        self.doc: Document | None = None
        self.cursor_blink_enabled = cursor_blink
        self.watch_interval = watch_interval
        self.offer_restore = restore
        self.saving = False
        self.selected: int | None = None
        self.timings: dict[str, float] = {"created": time.perf_counter()}
        self.last_save: SaveReport | None = None
        self.file_diagnostics: list = []  # of the open file, as `foon validate` gives them
        self._drafts: dict[str, tuple] = {}  # per file: (draft, index, insert_at) when away
        self._journal_timer = None
        self._warned_disk: set[str] = set()
        self._vocab_cache: dict[str, tuple] = {}
        self._side_width: dict[str, int] = {}
        self.units_visible = True
        self.side_visible = True
        self._narrow = False

    # --- layout ------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        yield Static("", id="title-bar")
        with Horizontal(id="main"):
            yield SubgraphPane(id="units-pane")
            with Vertical(id="center"):
                yield UnitEditor(id="editor")
                with Vertical(id="video-pane"):
                    if self.video_enabled:
                        ws = self.workspace
                        yield VideoPane(ws.config.video, root=ws.root,
                                        video_dirs=ws.video_dirs(), log_dirs=ws.log_dirs(),
                                        target=EditorTarget(self),
                                        headless=self.video_headless,
                                        launch=self.trust.launch)
            with Vertical(id="side"):
                yield UniversalPane(id="universal")
                yield SearchPane(id="search")
        yield SuggestionList(id="suggestions")
        yield QuietFooter()

    @property
    def editor(self) -> UnitEditor:
        return self.query_one("#editor", UnitEditor)

    @property
    def units_pane(self) -> SubgraphPane:
        return self.query_one("#units-pane", SubgraphPane)

    @property
    def universal(self) -> UniversalPane:
        return self.query_one("#universal", UniversalPane)

    @property
    def search_pane(self) -> SearchPane:
        return self.query_one("#search", SearchPane)

    def on_mount(self) -> None:
        keymap, warnings = check_keymap(self.workspace.config.keys)
        if keymap:
            self.set_keymap(keymap)
        self.keymap_in_use = keymap
        for w in warnings:
            self.notify(w, severity="warning", timeout=10)
        self._apply_layout(self.size.width, initial=True)
        self.query_one("#video-pane").display = self.video_enabled
        self._fit_video(self.size.height)
        self.units_pane.show(None, [], [], loading=True)
        self.update_title()
        if self.watch_interval:
            self.set_interval(self.watch_interval, self._check_disk)
        self.timings["mounted"] = time.perf_counter()
        self.call_after_refresh(self._painted)
        ask_trust(self)
        self.load_workspace()

    def _painted(self) -> None:
        self.timings.setdefault("first_paint", time.perf_counter())

    def on_resize(self, event) -> None:
        self._apply_layout(event.size.width)
        self._fit_video(event.size.height)

    def _fit_video(self, height: int) -> None:
        pane = self.video_pane()
        if pane is not None:
            pane.fit(height)

    def _apply_layout(self, width: int, initial: bool = False) -> None:
        narrow = width < NARROW
        if initial or narrow != self._narrow:
            self._narrow = narrow
            self.units_visible = True
            self.side_visible = not narrow
        self.screen.set_class(narrow, "-narrow")
        self.query_one("#units-pane").display = self.units_visible
        self.query_one("#side").display = self.side_visible

    def update_title(self) -> None:
        t = Text(no_wrap=True, overflow="ellipsis")
        t.append(" foon ", style="bold reverse")
        t.append(f" {self.workspace.name}", style="bold")
        if self.doc is not None:
            t.append(f"  ·  {self.doc.display}")
            if self.doc.read_only:
                t.append("  read-only", style="bold red")
            elif self.doc.dirty or self.editor.dirty:
                t.append("  ● unsaved", style="bold yellow")
        if self.workspace.demo:  # last: on a narrow terminal the file name matters more
            t.append("   DEMO workspace: 'foon init DIR' starts your own", style="yellow")
        update_if_changed(self.query_one("#title-bar", Static), t, fixed=True)

    # --- loading ---------------------------------------------------------------
    def _initial_file(self) -> Path | None:
        ws = self.workspace
        if ws.initial_file is not None:
            return ws.initial_file
        from ..annotate.state import last_file

        if (last := last_file(ws)) is not None:
            return last
        files = self.session.subgraph_paths()
        return files[0] if files else None

    @work(thread=True, exclusive=True, group="load")
    def load_workspace(self) -> None:
        try:
            first = self._initial_file()
            if first is not None:
                doc = self.session.open(first)
                self.call_from_thread(self.show_document, doc)
            report = self.session.load()
        except OSError as exc:  # e.g. a folder that cannot be listed
            where = exc.filename or self.workspace.root
            reason = (exc.strerror or str(exc)).lower()
            self.call_from_thread(self.notify, f"{where}: cannot load the workspace: {reason}",
                                  severity="error", timeout=15)
            return
        self.call_from_thread(self._loaded, report)

    def _loaded(self, report) -> None:
        self.timings["loaded"] = time.perf_counter()
        for p in report.problems:
            self.notify(p, severity="error", timeout=10)
        self._vocab_cache.clear()
        self._refresh_universal()
        self.search_pane.set_kitchens(self.session.kitchen_names)
        if self.doc is None:
            self.units_pane.show(None, [], [])
        else:
            self.editor.revalidate()
            self.refresh_units()
        for note in self.workspace.notes:
            self.log(note)
        if self.journal is not None:
            self._journal_notices()
        if self.journal is not None and self.offer_restore:
            pending = self.journal.pending()
            for problem in self.journal.problems:
                self.notify(problem, severity="warning", timeout=15)
            if pending:
                self.push_screen(restore_dialog(pending), partial(self._restore, pending))

    def _refresh_universal(self) -> None:
        with self.session.lock:
            stats = self.session.index.stats()
        self.universal.show_counts(stats, self.session.base_files, len(self.session.results))

    # --- documents ---------------------------------------------------------------
    @property
    def current_document(self) -> Document | None:
        return self.doc

    @property
    def selected_unit(self):
        if self.doc is None or self.selected is None or self.selected >= len(self.doc.units):
            return None
        return self.doc.units[self.selected]

    def time_format(self):
        """The syntax new times are written in for the open file (m:ss, m:ss:xx, h:mm:ss)."""
        from ..parse import reading_of

        if self.doc is None:
            from ..times import TimeFormat

            return TimeFormat.MSS
        texts = [p.text for u in self.doc.units if u.motion for s in u.motion.spans
                 for p in (s.start, s.end)]
        return infer_format(texts, reading_of(self.doc.result))

    def show_document(self, doc: Document) -> None:
        if self.doc is not None and self.doc is not doc:
            ed = self.editor
            self._drafts[self.doc.display] = (ed.draft, ed.index, ed.insert_at, ed.dirty)
        self.doc = doc
        self.selected = 0 if doc.units else None
        self.timings.setdefault("first_doc", time.perf_counter())
        saved = self._drafts.pop(doc.display, None)
        self.editor.bind(self.session, doc)
        if saved is not None and saved[3]:
            self.editor.load_draft(saved[0], saved[1], saved[2])
        elif saved is not None and saved[1] is not None and saved[1] < len(doc.units):
            self.editor.load_unit(saved[1])
        self.refresh_units()
        self._remember_file(doc)
        pane = self.video_pane()
        if pane is not None:  # the file's video, from its '# Source:' header
            pane.show_for(doc.path, doc.subgraph.header("Source"))
        if doc.read_only:
            self.notify(f"{doc.display} opened read-only: {doc.read_only_reason}",
                        severity="warning", timeout=8)

    def _remember_file(self, doc: Document) -> None:
        if doc.exists:
            from ..annotate.state import remember_file

            remember_file(self.workspace, doc.display)

    def refresh_units(self, keep: int | None = None) -> None:
        """Re-check the open file and redraw its unit list with the markers."""
        doc = self.doc
        if doc is None:
            return
        if len(doc.units) > FULL_CHECK_LIMIT:  # a huge file: check it off the UI thread
            self.units_pane.show(doc, getattr(self, "file_diagnostics", []),
                                 doc.result.unit_spans, keep=keep)
            self._check_file_worker(doc, keep)
        else:
            result, diags = self.session.file_diagnostics(doc)
            self._show_units(doc, result, diags, keep)
        self.update_title()

    def _show_units(self, doc: Document, result, diags, keep: int | None) -> None:
        if doc is not self.doc:
            return
        self.file_diagnostics = diags
        self.units_pane.show(doc, diags, result.unit_spans, keep=keep)

    @work(thread=True, exclusive=True, group="check-file")
    def _check_file_worker(self, doc: Document, keep: int | None) -> None:
        result, diags = self.session.file_diagnostics(doc)
        self.call_from_thread(self._show_units, doc, result, diags, keep)

    def open_path(self, path: Path) -> None:
        """Open (or switch to) a subgraph file; the file is read in a worker."""
        self._open_worker(Path(path))

    @work(thread=True, exclusive=True, group="open")
    def _open_worker(self, path: Path) -> None:
        doc = self.session.open(path)  # never raises: an unreadable file opens read-only
        self.call_from_thread(self.show_document, doc)

    # --- completion sources --------------------------------------------------
    def completion_source(self, kind: str):
        """(counts, first) for an editor or goal field of ``kind``."""
        if kind == "time":
            return {}, []
        gen = self.session.generation
        doc_key = id(self.doc.subgraph) if self.doc is not None else 0
        if kind == "goal":
            choices = self.session.goal_choices() if self.session.loaded else {}
            first: list[str] = []
            if self.doc is not None:
                for u in reversed(self.doc.units):
                    for o in u.outputs:
                        first.append(self.session.describe_goal(o))
            counts = {t: n for t, (_, n) in choices.items()}
            return counts, [f for f in dict.fromkeys(first) if f in counts]
        vocab_kind = {"labels": "labels", "relation": "labels", "states": "states",
                      "motions": "motions"}[kind]
        hit = self._vocab_cache.get(vocab_kind)
        if hit is None or hit[0] != (gen, doc_key):
            counts = dict(self.session.vocabulary(vocab_kind)) if self.session.loaded else {}
            if self.doc is not None:  # the file's own words, even before a save
                for u in self.doc.units:
                    if vocab_kind == "motions" and u.motion:
                        counts.setdefault(u.motion.label, 0)
                    for o in (*u.inputs, *u.outputs):
                        if vocab_kind == "labels":
                            counts.setdefault(o.label, 0)
                        elif vocab_kind == "states":
                            for s in o.states:
                                counts.setdefault(s.label, 0)
            hit = self._vocab_cache[vocab_kind] = ((gen, doc_key), counts)
        first = []
        if kind == "relation":  # the unit's own objects are the likely [x] and {a,b}
            d = self.editor.draft
            first = [o.label for o in (*d.inputs, *d.outputs) if o.label.strip()]
        return hit[1], first

    # --- actions: guard ----------------------------------------------------
    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in DOC_ACTIONS and self.screen is not self.screen_stack[0]:
            return False  # a dialog is open
        busy = {"save", "undo", "redo", "apply_unit", "delete_unit", "move_unit"}
        return not (self.saving and action in busy)

    # --- editing -------------------------------------------------------------
    def _writable(self) -> bool:
        if self.doc is None:
            self.notify("No file open: ctrl+o opens one, ctrl+t creates one", severity="warning")
            return False
        if self.doc.read_only:
            self.notify(f"{self.doc.display} is read-only: {self.doc.read_only_reason}",
                        severity="error")
            return False
        return True

    def apply_draft(self, *, quiet: bool = False) -> bool:
        """Put the editor's unit into the file (undoable). False when it has errors."""
        if not self._writable():
            return False
        ed = self.editor
        check = ed.revalidate()
        if check is None or check.unit is None:
            if not quiet:
                self.notify("The unit is empty", severity="warning")
            return False
        if check.errors:
            first = check.errors[0]
            self.notify(f"The unit has {len(check.errors)} error(s), e.g. line {first.line}: "
                        f"{first.message}. Fix them, or alt+r to revert.", severity="error",
                        timeout=8)
            return False
        if not ed.dirty and ed.index is not None:
            return True  # nothing changed
        doc = self.doc
        if ed.index is not None:
            doc.replace_unit(ed.index, check.unit)
            at = ed.index
        else:
            at = doc.add_unit(check.unit, ed.insert_at)
        ed.load_unit(at)
        self.selected = at
        self.refresh_units(keep=at)
        self._journal(durable=True)
        if not quiet:
            self.notify(f"Unit {at + 1} applied (ctrl+s saves, ctrl+z undoes)", timeout=3)
        return True

    def action_apply_unit(self) -> None:
        self.apply_draft()

    def _leave_draft(self) -> bool:
        """Before the editor moves on: apply a changed draft; False if it cannot be."""
        ed = self.editor
        if not ed.dirty:
            return True
        check = ed.check
        if check is not None and check.unit is None:
            return True  # an emptied draft: nothing to keep
        return self.apply_draft(quiet=True)

    async def action_new_unit(self) -> None:
        if not self._writable() or not self._leave_draft():
            return
        at = (self.selected + 1) if self.selected is not None else len(self.doc.units)
        await self.editor.new_unit(at, focus=("in", 0, None, "label"))
        self.update_title()

    async def action_from_previous(self) -> None:
        if not self._writable():
            return
        ed = self.editor
        in_list = self.focused is self.units_pane.units_list
        prev = self.selected if in_list else ed.previous_index()
        if prev is None:
            self.notify("There is no previous unit to start from", severity="warning")
            return
        if not self._leave_draft():
            return
        await ed.chain_from(prev)
        self.update_title()

    @on(EditUnit)
    async def _edit_unit(self, message: EditUnit) -> None:
        if self.doc is None or message.index >= len(self.doc.units):
            return
        if self.editor.index != message.index and not self._leave_draft():
            return
        self.selected = message.index
        await self.editor.load_unit(message.index, focus=("in", 0, None, "label"))

    @on(UnitHighlighted)
    def _unit_highlighted(self, message: UnitHighlighted) -> None:
        self.selected = message.index
        unit = self.selected_unit
        if unit is not None:
            self.universal.show_provenance(unit, self.session.provenance(unit),
                                           f"unit {message.index + 1}")

    @on(ShowProvenance)
    def _show_provenance(self, message: ShowProvenance) -> None:
        unit = message.unit
        self.universal.show_provenance(unit, self.session.provenance(unit) if unit else (),
                                       message.title)

    def action_delete_unit(self, index: int) -> None:
        if not self._writable() or index >= len(self.doc.units):
            return
        self.doc.remove_unit(index)
        ed = self.editor
        if ed.index == index:
            ed.new_unit(index)
        elif ed.index is not None and ed.index > index:
            ed.index -= 1
        self.refresh_units(keep=min(index, max(0, len(self.doc.units) - 1)))
        self._journal(durable=True)
        self.notify(f"Unit {index + 1} deleted (ctrl+z undoes)", timeout=3)

    def action_move_unit(self, index: int, delta: int) -> None:
        if not self._writable():
            return
        to = self.doc.move_unit(index, delta)
        if to != index:
            if self.editor.index == index:
                self.editor.index = to
            self.refresh_units(keep=to)
            self._journal(durable=True)

    def _after_history(self, label: str | None, verb: str) -> None:
        if label is None:
            self.notify(f"Nothing to {verb.lower()}", timeout=2)
            return
        ed = self.editor
        n = len(self.doc.units)
        if not ed.dirty:
            if ed.index is not None and ed.index < n:
                ed.load_unit(ed.index)
            else:
                ed.new_unit(min(ed.insert_at or n, n))
        self.refresh_units()
        self._journal(durable=True)
        self.notify(f"{verb}: {label}", timeout=2)

    def action_undo(self) -> None:
        if self._writable():
            self._after_history(self.doc.undo(), "Undid")

    def action_redo(self) -> None:
        if self._writable():
            self._after_history(self.doc.redo(), "Redid")

    # --- saving ------------------------------------------------------------------
    def action_save(self) -> None:
        if not self._writable():
            return
        ed = self.editor
        emptied = ed.check is not None and ed.check.unit is None
        if ed.dirty and not emptied and not self.apply_draft(quiet=True):
            return
        doc = self.doc
        if not doc.dirty:
            self.notify(f"{doc.display}: no changes to save", timeout=2)
            return
        if doc.changed_on_disk(content=True):
            self._ask_conflict(doc)
            return
        self._start_save(doc, force=False)

    def _start_save(self, doc: Document, *, force: bool) -> None:
        self.saving = True
        self._save_worker(doc, force)

    @work(thread=True, exclusive=True, group="save")
    def _save_worker(self, doc: Document, force: bool) -> None:
        try:
            report = self.session.save(doc, force=force)
            self.session.warm()  # here, off the UI thread
        except ConflictError:
            self.call_from_thread(self._save_failed, doc, None)
            return
        except (OSError, ReadOnlyError) as exc:
            self.call_from_thread(self._save_failed, doc, exc)
            return
        self.call_from_thread(self._saved, doc, report)

    def _save_failed(self, doc: Document, exc: Exception | None) -> None:
        self.saving = False
        if exc is None:
            self._ask_conflict(doc)
        else:
            reason = getattr(exc, "strerror", None) or str(exc)
            self.notify(f"{doc.display}: not saved: {reason}", severity="error", timeout=10)

    def _saved(self, doc: Document, report: SaveReport) -> None:
        self.saving = False
        self.last_save = report
        self._warned_disk.discard(doc.display)
        if self.journal is not None:
            self.journal.clear(doc.display)
        if doc is self.doc:
            ed = self.editor
            if not ed.dirty:
                if ed.index is not None and ed.index < len(doc.units):
                    ed.load_unit(ed.index)
            else:
                self._journal(durable=True)
            self.refresh_units()
        self._vocab_cache.clear()
        self._refresh_universal()
        t = Text()
        t.append(f"Saved {report.display}", style="bold green")
        t.append(f": {report.units} units, {report.added} new to the universal FOON"
                 f" ({report.seconds * 1000:.1f} ms)")
        for dup in report.duplicates:
            t.append(f"\nunit {dup.unit_index + 1}: ", style="bold yellow")
            t.append(dup.message(), style="yellow")
        self.universal.show_merge(t)
        self.notify(f"Saved {report.display}" + (
            f"; {len(report.duplicates)} unit(s) already in the universal FOON"
            if report.duplicates else ""), timeout=3)
        self.update_title()

    def _ask_conflict(self, doc: Document) -> None:
        copy = conflict_copy_path(doc.path, conflict_stamp())
        self.push_screen(conflict_dialog(doc.display, self.session.display(copy)),
                         partial(self._resolve_conflict, doc, copy))

    def _resolve_conflict(self, doc: Document, copy: Path, answer: str | None) -> None:
        if answer == "overwrite":
            self._start_save(doc, force=True)
        elif answer == "keep-both":
            try:
                doc.save_copy(copy)
            except OSError as exc:
                self.notify(f"{copy}: not written: {exc.strerror or exc}", severity="error")
                return
            self._reload(doc)
            from ..parse import read_file

            shown = self.session.display(copy)
            self.session.merge(shown, read_file(copy, shown))
            self._refresh_universal()
            self.notify(f"Your version is in {shown}; {doc.display} now holds theirs",
                        timeout=8)
        elif answer == "reload":
            self._reload(doc)
            self.notify(f"{doc.display} reloaded from disk", timeout=4)

    def _reload(self, doc: Document) -> None:
        doc.reload()
        self.session.merge(doc.display, doc.result)
        if self.journal is not None:
            self.journal.clear(doc.display)
        self._warned_disk.discard(doc.display)
        if doc is self.doc:
            self.editor.bind(self.session, doc)
            self.refresh_units()
        self._refresh_universal()

    def _check_disk(self) -> None:
        doc = self.doc
        if doc is None or self.saving or not doc.exists or not doc.changed_on_disk():
            return
        if not doc.dirty and not self.editor.dirty:
            self._reload(doc)
            self.notify(f"{doc.display} changed on disk and was reloaded", timeout=5)
        elif doc.display not in self._warned_disk:
            self._warned_disk.add(doc.display)
            self.notify(f"{doc.display} changed on disk; saving will ask what to do",
                        severity="warning", timeout=8)

    # --- journal -------------------------------------------------------------
    def _journal(self, *, durable: bool) -> None:
        doc = self.doc
        editors = self.query("#editor")  # none while the app shuts down
        if self.journal is None or doc is None or doc.read_only or not editors:
            return
        ed = editors.first()
        draft = draft_to_json(ed.draft, ed.index, ed.insert_at) if ed.dirty else None
        text = doc.text() if doc.dirty else None
        if text is None and draft is None:
            self.journal.clear(doc.display)
        else:
            self.journal.record(doc.display, doc.path, doc.fingerprint, text, draft,
                                durable=durable)
        if self.journal.error:
            self.notify(self.journal.error, severity="error", timeout=10)

    @on(DraftChanged)
    def _draft_changed(self) -> None:
        if not self.query("#title-bar"):
            return
        self.update_title()
        if self._journal_timer is not None:
            self._journal_timer.stop()
        self._journal_timer = self.set_timer(0.3, partial(self._journal, durable=False))

    def _journal_notices(self) -> None:
        j = self.journal
        if j.error:
            self.notify(j.error, severity="error", timeout=15)
        pids = j.others()
        if pids:
            self.notify(f"Another foon tui (pid {', '.join(map(str, pids))}) has this workspace "
                        "open. Each keeps its own journal; a save over the other's asks first.",
                        severity="warning", timeout=15)

    def on_unmount(self) -> None:
        if self.journal is not None:
            self.journal.close()

    def _restore(self, entries, answer: str | None) -> None:
        if answer != "restore":
            for e in entries:
                self.journal.discard(e)
            return
        shown = None
        newest = {e.display: e for e in entries}  # oldest first: the last one wins
        for e in entries:
            if newest[e.display] is not e:  # another instance's older edits: kept beside
                self._restore_beside(e)
                continue
            doc = self.session.documents.get(e.display)
            if doc is None:
                if e.path.exists():
                    doc = self.session.open(e.path)
                else:
                    from ..parse import parse_text

                    dialect = parse_text(e.text or "", e.display).subgraph.dialect
                    doc = Document.new(e.path, e.display, dialect=dialect)
                    self.session.documents[e.display] = doc
            if doc.read_only:
                continue
            if e.text is not None:
                doc.restore(e.text)
            if e.base is not None:
                doc.fingerprint = e.base  # a change on disk since then is still a conflict
            if e.draft is not None:
                index = e.draft.get("index")
                like = doc.units[index] if index is not None and index < len(doc.units) else None
                draft = draft_from_json(e.draft, like)
                self._drafts[doc.display] = (draft, index if like else None,
                                             e.draft.get("insert_at"), True)
            shown = doc
            self.journal.adopt(e)
        if shown is not None:
            if shown is self.doc:
                self.doc = None  # show it afresh, with its restored draft
            self.show_document(shown)
            self._journal(durable=True)
            self.notify(f"Restored unsaved edits of {shown.display}; ctrl+s saves them",
                        timeout=6)

    def _restore_beside(self, entry) -> None:
        """Older unsaved edits of a file another instance also had: a copy beside it."""
        if entry.text is None:
            self.journal.discard(entry)  # only a draft, superseded by the newer edits
            return
        copy = conflict_copy_path(entry.path, time.strftime(
            "%Y%m%d-%H%M%S", time.localtime(entry.time)))
        try:
            from ..annotate.private import PrivateError, inside

            if not inside(copy.parent, self.workspace.root):
                raise PrivateError(f"{copy.parent} resolves outside the workspace")
            copy.parent.mkdir(parents=True, exist_ok=True)
            with open(copy, "x", encoding="utf-8") as f:  # never over an existing file
                f.write(entry.text)
        except OSError as exc:
            self.notify(f"{copy}: not written: {exc.strerror or exc}", severity="error")
            return
        self.journal.discard(entry)
        self.notify(f"Older unsaved edits of {entry.display} ({entry.when}) are in "
                    f"{self.session.display(copy)}", timeout=10)

    # --- files -----------------------------------------------------------------
    def action_open_file(self) -> None:
        files = []
        for p in self.session.subgraph_paths():
            shown = self.session.display(p)
            doc = self.session.documents.get(shown)
            r = self.session.results.get(shown)
            note = f"{len(r.subgraph.units)} units" if r is not None else ""
            if doc is not None and doc.dirty:
                note += " · modified"
            files.append((shown, p, note))
        for shown, doc in self.session.documents.items():
            if not doc.exists and all(f[0] != shown for f in files):
                files.append((shown, doc.path, "new, not saved"))
        self.push_screen(FilePickerScreen(files), self._picked)

    def _picked(self, choice: str | None) -> None:
        if choice == NEW:
            self.action_new_file()
        elif choice:
            self.open_path(Path(choice))

    def action_new_file(self) -> None:
        folder = self.session.display(self.workspace.new_file_dir)
        self.push_screen(NewFileScreen(folder, self.workspace.config.editor.dialect),
                         self._create_file)

    def _create_file(self, spec: dict | None) -> None:
        if not spec:
            return
        try:
            doc = self.session.new_document(spec["name"], source=spec["source"],
                                            dialect=spec["dialect"])
        except (FileExistsError, ValueError) as exc:
            self.notify(str(exc), severity="error")
            return
        self.show_document(doc)
        self.editor.focus_first()
        self.notify(f"{doc.display} created; it is written on the first save", timeout=4)

    # --- search ------------------------------------------------------------------
    @on(SearchRequested)
    def action_run_search(self) -> None:
        pane = self.search_pane
        if not self.session.loaded:
            pane.show_error("The universal FOON is still loading")
            return
        text = pane.goal_text
        if not text:
            pane.show_error("Type a goal first (F4 goes to the goal field)")
            self.action_focus_pane("search")
            return
        choices = self.session.goal_choices()
        goal = choices.get(text, (None, 0))[0]
        if goal is None:
            named = [(t, ident) for t, (ident, _) in choices.items() if ident.label == text]
            if len(named) == 1:
                goal = named[0][1]
            elif named:
                pane.show_error(f"{len(named)} objects are named '{text}': pick one from the "
                                "suggestions (Down), e.g. " + "; ".join(t for t, _ in named[:3]))
                return
            else:
                from .widgets.editor.completion import rank

                near = rank(text, {t: n for t, (_, n) in choices.items()}, limit=3)
                hint = f"; did you mean {' or '.join(near)}?" if near else ""
                pane.show_error(f"No object '{text}' in the universal FOON{hint}")
                return
        pane.show_running(text)
        self._search_worker(goal, pane.algorithm, pane.kitchen)

    @work(thread=True, exclusive=True, group="search")
    def _search_worker(self, goal, algorithm: str, kitchen: str | None) -> None:
        try:
            result = self.session.search(goal, algorithm, kitchen)
        except Exception as exc:  # noqa: BLE001 - a search bug must not take the editor down
            self.call_from_thread(self.search_pane.show_error, f"search failed: {exc}")
            return
        self.call_from_thread(self.search_pane.show_result, result)

    # --- panes ---------------------------------------------------------------------
    def action_focus_pane(self, name: str) -> None:
        if name in ("search", "steps") and not self.side_visible:
            self.action_toggle_pane("side")
        if name == "units" and not self.units_visible:
            self.action_toggle_pane("units")
        # set_focus now, not focus() later: keys typed ahead go to the new pane
        if name == "units":
            self.screen.set_focus(self.units_pane.units_list)
        elif name == "editor":
            self.editor.focus_first()
        elif name == "search":
            self.screen.set_focus(self.query_one("#goal"))
        elif name == "steps":
            self.screen.set_focus(self.search_pane.query_one("#steps"))

    def action_toggle_pane(self, name: str) -> None:
        if name == "units":
            self.units_visible = not self.units_visible
            if self._narrow and self.units_visible:
                self.side_visible = False
        elif name == "side":
            self.side_visible = not self.side_visible
            if self._narrow and self.side_visible:
                self.units_visible = False
            if self._narrow and not self.side_visible:
                self.units_visible = True
        elif name == "raw":
            raw = self.editor.query_one("#raw")
            raw.display = not raw.display
            return
        elif name == "video":
            pane = self.query_one("#video-pane")
            pane.display = not pane.display
            return
        self._apply_layout(self.size.width)

    def action_resize_pane(self, delta: int) -> None:
        focused = self.focused
        target = None
        for pane_id in ("#units-pane", "#side"):
            pane = self.query_one(pane_id)
            if focused is not None and pane in focused.ancestors_with_self:
                target = pane
        if target is None:
            target = self.query_one("#side" if self.side_visible else "#units-pane")
        width = target.outer_size.width + delta
        target.styles.width = max(20, min(width, self.size.width - 30))

    def mount_video_pane(self, widget: Widget) -> None:
        """Put another widget into the video pane's place under the editor and show it."""
        pane = self.query_one("#video-pane")
        pane.mount(widget)
        pane.display = True

    # --- help, palette, quit --------------------------------------------------------
    def action_help(self) -> None:
        focused = self.focused
        context = ""
        for node in (focused.ancestors_with_self if focused is not None else ()):
            help_text = getattr(type(node), "HELP", None)
            if help_text:
                context = help_text
                break
        self.push_screen(HelpScreen(context, getattr(self, "keymap_in_use", {})))

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        keymap = getattr(self, "keymap_in_use", {})
        targets = {"App": self, "Editor": self.editor, "Video": self}
        lists = self.query(UnitList)
        if lists:
            targets["Units"] = lists.first()
        for group, specs in GROUPS.items():
            target = targets.get(group) or self._binding_owner({s.id for s in specs})
            if target is None:
                continue
            for s in specs:
                if not s.palette:
                    continue
                title = s.description if group == "App" else f"{group}: {s.description}"
                yield SystemCommand(title, f"{s.help}  [{effective_keys(s, keymap)}]",
                                    partial(self._palette_run, target, s.action))

    def _binding_owner(self, ids: set[str]) -> Widget | None:
        """The widget whose bindings carry these ids (a pane added with keymap.register)."""
        for node in self.screen.query("*"):
            if any(getattr(b, "id", None) in ids for b in getattr(type(node), "BINDINGS", ())):
                return node
        return None

    def _palette_run(self, target, action: str) -> None:
        self.call_later(target.run_action, action)

    def _unsaved(self) -> list[str]:
        names = [d.display for d in self.session.documents.values() if d.dirty and not d.read_only]
        if self.doc is not None and self.editor.dirty and self.doc.display not in names:
            names.append(self.doc.display)
        return names

    async def action_quit(self) -> None:
        unsaved = self._unsaved()
        if not unsaved:
            self.exit()
            return
        self.push_screen(quit_dialog(unsaved), self._quit_answer)

    def _quit_answer(self, answer: str | None) -> None:
        if answer == "discard":
            if self.journal is not None:
                for d in self.session.documents.values():
                    self.journal.clear(d.display)
            self.exit()
        elif answer == "save":
            if self.editor.dirty and not self.apply_draft(quiet=True):
                return
            for d in list(self.session.documents.values()):
                if not d.dirty or d.read_only:
                    continue
                try:
                    self.session.save(d)
                except ConflictError:
                    self.show_document(d)
                    self._ask_conflict(d)
                    return
                except OSError as exc:
                    self.notify(f"{d.display}: not saved: {exc.strerror or exc}",
                                severity="error")
                    return
                if self.journal is not None:
                    self.journal.clear(d.display)
            self.exit()


def make_app(workspace: Workspace | str | Path | None = None, *, journal: bool = True,
             cursor_blink: bool = True, watch_interval: float | None = 2.0,
             restore: bool = True, video: bool = True,
             video_headless: bool = False) -> FoonApp:
    """The app on ``workspace`` (a Workspace, a folder, or None for discovery).

    ``video=False`` leaves out the video pane; ``video_headless`` runs mpv without a
    window or sound (tests).
    """
    from ..annotate.workspace import discover

    ws = workspace if isinstance(workspace, Workspace) else discover(workspace)
    return FoonApp(ws, journal=journal, cursor_blink=cursor_blink,
                   watch_interval=watch_interval, restore=restore, video=video,
                   video_headless=video_headless)
