"""What the annotator app remembers about a workspace between runs, in ``.foon/state.json``.

The open file and unit, the panes' widths and the video chosen for each subgraph file.
It is a convenience and the file is untrusted like the rest of the workspace: a missing
one is the empty state, and a corrupt one (not JSON, wrong shapes, paths that leave the
workspace) is ignored — entry by entry where that is possible — with a one-line message,
never an error. Saves are atomic (a fresh private file, fsync, rename: :mod:`.private`),
so a crash mid-save leaves the old state.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from ..errors import os_reason
from . import private
from .workspace import Workspace

STATE_VERSION = 1
MAX_STATE_BYTES = 1_000_000  # a state file is a few hundred bytes; more is not ours
MAX_PANE_WIDTH = 1000


class WorkspaceState(BaseModel):
    """The state as written; paths are relative to the workspace, in POSIX form."""

    model_config = ConfigDict(extra="ignore")

    version: int = STATE_VERSION
    last_file: str | None = None
    last_unit: int | None = Field(None, ge=0, description="0-based unit of last_file.")
    panes: dict[str, int] = Field(default_factory=dict,
                                  description="Pane id -> width in terminal cells.")
    videos: dict[str, str] = Field(default_factory=dict,
                                   description="Subgraph file -> the video chosen for it.")


def _inside(ws: Workspace, text: str) -> Path | None:
    """``text`` as a path in the workspace, or None when it leads out of it."""
    if not isinstance(text, str) or not text or "\x00" in text:
        return None
    path = ws.path(text)
    try:
        path.resolve().relative_to(ws.root.resolve())
    except (ValueError, OSError, RuntimeError):
        return None
    return path


def _clean(ws: Workspace, raw: Any, problems: list[str]) -> WorkspaceState:
    """Keep each entry that is well formed, drop (and report) the rest."""
    if not isinstance(raw, dict):
        problems.append("not a JSON object")
        return WorkspaceState()
    out = WorkspaceState()
    last = raw.get("last_file")
    if last is not None:
        if _inside(ws, last) is not None:
            out.last_file = last
            unit = raw.get("last_unit")
            if isinstance(unit, int) and not isinstance(unit, bool) and unit >= 0:
                out.last_unit = unit
        else:
            problems.append(f"last_file {str(last)[:80]!r} is not a file in the workspace")
    panes = raw.get("panes", {})
    if isinstance(panes, dict):
        for pane, width in panes.items():
            if isinstance(width, int) and not isinstance(width, bool) \
                    and 1 <= width <= MAX_PANE_WIDTH and len(pane) <= 64:
                out.panes[pane] = width
            else:
                problems.append(f"pane width {pane[:40]!r}: {str(width)[:20]!r} "
                                f"is not 1..{MAX_PANE_WIDTH} cells")
    else:
        problems.append("panes is not an object")
    videos = raw.get("videos", {})
    if isinstance(videos, dict):
        for sub, video in videos.items():
            if _inside(ws, sub) is not None and isinstance(video, str) \
                    and _inside(ws, video) is not None:
                out.videos[sub] = video
            else:
                problems.append(f"video {str(video)[:80]!r} for {sub[:80]!r} is not a file "
                                "in the workspace")
    else:
        problems.append("videos is not an object")
    return out


class StateStore:
    """The workspace's state: read once, changed by the app, saved atomically."""

    def __init__(self, ws: Workspace) -> None:
        self.ws = ws
        self.state = WorkspaceState()
        self.message: str | None = None  # what was wrong with the file read, for the app

    @property
    def path(self) -> Path:
        return self.ws.state_file

    def _shown(self) -> str:
        """The state file as messages name it (relative to the workspace, links unresolved)."""
        try:
            return self.path.relative_to(self.ws.root).as_posix()
        except ValueError:
            return str(self.path)

    def load(self) -> WorkspaceState:
        """Read the state file; a bad one leaves (part of) the empty state and a message."""
        self.state, self.message = WorkspaceState(), None
        shown = self._shown()
        try:
            # Never through a symlink, never a FIFO or device, never a huge file.
            raw = json.loads(private.read(self.path, MAX_STATE_BYTES).decode("utf-8"))
        except FileNotFoundError:
            return self.state
        except OSError as exc:
            reason = str(exc) if isinstance(exc, private.PrivateError) else os_reason(exc)
            self.message = f"{shown}: ignored the saved state: {reason}"
            return self.state
        except (ValueError, UnicodeDecodeError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            self.message = f"{shown}: ignored the saved state ({reason[:120]}); it is " \
                           "rewritten on the next change"
            return self.state
        problems: list[str] = []
        self.state = _clean(self.ws, raw, problems)
        if problems:
            more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
            self.message = f"{shown}: ignored part of the saved state: {problems[0]}{more}"
        return self.state

    def save(self) -> str | None:
        """Write the state atomically; returns a message when it could not be written."""
        path = self.path
        root = self.ws.root if path.parent.is_relative_to(self.ws.root) else None
        try:
            private.private_dir(path.parent, root)  # a 0700 folder of ours, in the workspace
            data = json.dumps(self.state.model_dump(), indent=1, sort_keys=True) + "\n"
            # A fresh private file renamed over the name: a symlink there is replaced,
            # never written through.
            private.replace(path, data.encode("utf-8"))
        except OSError as exc:
            reason = str(exc) if isinstance(exc, private.PrivateError) else os_reason(exc)
            return f"{self._shown()}: could not save the state: {reason}"
        return None

    # --- what the app remembers ------------------------------------------------
    def remember_file(self, display: str, unit: int | None = None) -> str | None:
        self.state.last_file = display
        self.state.last_unit = unit if unit is None or unit >= 0 else None
        return self.save()

    def last_file(self) -> tuple[Path, int | None] | None:
        """The file open when the app last stopped (and its unit), if it is still there."""
        last = self.state.last_file
        path = _inside(self.ws, last) if last else None
        if path is None or not path.is_file():
            return None
        return path, self.state.last_unit

    def set_pane_width(self, pane: str, width: int) -> str | None:
        if not 1 <= width <= MAX_PANE_WIDTH:
            raise ValueError(f"pane width {width} is not 1..{MAX_PANE_WIDTH} cells")
        self.state.panes[pane] = width
        return self.save()

    def pane_width(self, pane: str) -> int | None:
        return self.state.panes.get(pane)

    def choose_video(self, display: str, video: Path | None) -> str | None:
        """Remember ``video`` for subgraph file ``display`` (None forgets it).

        Only a video inside the workspace is remembered: the state is shared with the
        workspace and must not point elsewhere.
        """
        if video is None:
            self.state.videos.pop(display, None)
            return self.save()
        rel = self.ws.rel(video)
        if _inside(self.ws, rel) is None or Path(rel).is_absolute():
            return f"{video}: only a video inside the workspace is remembered for {display}"
        self.state.videos[display] = rel
        return self.save()

    def chosen_video(self, display: str) -> Path | None:
        rel = self.state.videos.get(display)
        return _inside(self.ws, rel) if rel else None


def _store(ws: Workspace) -> StateStore:
    store = StateStore(ws)
    store.load()
    return store


def last_file(ws: Workspace) -> Path | None:
    """The file open when the app last stopped, if it is still there."""
    last = _store(ws).last_file()
    return last[0] if last is not None else None


def remember_file(ws: Workspace, display: str, unit: int | None = None) -> None:
    """Note ``display`` as the file open last (best effort; the rest of the state stays)."""
    _store(ws).remember_file(display, unit)


def initial_file(ws: Workspace, store: StateStore | None = None) -> Path | None:
    """The file to open first: the one asked for, the last one, or the first subgraph."""
    if ws.initial_file is not None:
        return ws.initial_file
    last = (store or _store(ws)).last_file()
    if last is not None:
        return last[0]
    files = ws.subgraph_files()
    return files[0] if files else None
