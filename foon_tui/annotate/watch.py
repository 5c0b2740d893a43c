"""Watch a workspace for subgraph and kitchen files that appear, change or go away.

:class:`WorkspaceWatcher` wraps ``watchfiles`` (inotify, FSEvents or
ReadDirectoryChangesW through the Rust ``notify`` crate; it polls where those are not
available) and yields :class:`ChangeSet` batches of the files that matter: FOON files
and JSON object lists, outside the app's own ``.foon/`` folder and version-control
folders. It says *that* something changed; :meth:`foon_tui.annotate.session.Session.refresh`
then works out what, from the files themselves, so a missed or merged event costs
nothing but a stat of each file. The app runs :meth:`WorkspaceWatcher.changes` in a
worker thread (or :meth:`WorkspaceWatcher.achanges` as a task) and stops it with the
event it passed in.
"""

from __future__ import annotations

import threading
from collections.abc import AsyncIterator, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ..paths import has_foon_suffix
from .workspace import STATE_DIR, Workspace

if TYPE_CHECKING:
    import asyncio

IGNORED_DIRS = frozenset({STATE_DIR, ".git", ".hg", ".svn", "__pycache__", "node_modules"})
DEBOUNCE_MS = 200  # editors write a file in several steps; report them as one change


@dataclass(frozen=True)
class ChangeSet:
    """Files that were added, modified or deleted, as watchfiles batched them."""

    added: frozenset[Path] = field(default_factory=frozenset)
    modified: frozenset[Path] = field(default_factory=frozenset)
    deleted: frozenset[Path] = field(default_factory=frozenset)

    @property
    def paths(self) -> frozenset[Path]:
        return self.added | self.modified | self.deleted

    def __bool__(self) -> bool:
        return bool(self.paths)


def relevant(path: Path) -> bool:
    """A file the universal FOON or the search pane reads: a FOON file or a kitchen."""
    if any(part in IGNORED_DIRS for part in path.parts):
        return False
    return has_foon_suffix(path.name) or path.name.lower().endswith(".json")


class WorkspaceWatcher:
    def __init__(self, ws: Workspace, *, debounce_ms: int = DEBOUNCE_MS) -> None:
        self.ws = ws
        self.debounce_ms = debounce_ms

    def roots(self) -> list[Path]:
        """The workspace and any configured folder outside it that exists."""
        root = self.ws.root.resolve()
        out = [root]
        section = self.ws.config.workspace
        for text in (*section.subgraphs, *section.kitchens):
            p = self.ws.path(text)
            folder = p if p.is_dir() else p.parent
            try:
                folder = folder.resolve()
            except OSError:
                continue
            if folder.is_dir() and not folder.is_relative_to(root) \
                    and not any(folder.is_relative_to(r) for r in out):
                out.append(folder)
        return out

    def _filter(self, _change: object, path: str) -> bool:
        return relevant(Path(path))

    def _batch(self, raw: set) -> ChangeSet:
        from watchfiles import Change

        sets: dict[Change, set[Path]] = {Change.added: set(), Change.modified: set(),
                                         Change.deleted: set()}
        for change, path in raw:
            sets[change].add(Path(path))
        return ChangeSet(frozenset(sets[Change.added]), frozenset(sets[Change.modified]),
                         frozenset(sets[Change.deleted]))

    def changes(self, stop: threading.Event | None = None) -> Iterator[ChangeSet]:
        """Change sets until ``stop`` is set (blocking: run it in a worker thread)."""
        from watchfiles import watch

        for raw in watch(*self.roots(), watch_filter=self._filter, debounce=self.debounce_ms,
                         stop_event=stop, rust_timeout=1000, raise_interrupt=False,
                         ignore_permission_denied=True):
            batch = self._batch(raw)
            if batch:
                yield batch

    async def achanges(self, stop: asyncio.Event | None = None) -> AsyncIterator[ChangeSet]:
        """The same, for an asyncio task."""
        from watchfiles import awatch

        async for raw in awatch(*self.roots(), watch_filter=self._filter,
                                debounce=self.debounce_ms, stop_event=stop,
                                ignore_permission_denied=True):
            batch = self._batch(raw)
            if batch:
                yield batch
