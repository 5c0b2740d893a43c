"""The autosave journal: every unsaved edit, on disk, until the file is saved.

One append-only JSON-lines file per open subgraph file, in the workspace's
journal folder (``.foon/journal`` by default). Each record is self-contained:
the whole text of the file as edited, the unit being drafted in the editor, and
the fingerprint of the file on disk the edits started from. After a crash or
``kill -9`` the last complete record is what the next start offers back; a torn
last line (killed mid-write) is skipped. A save or a discard deletes the journal.

Edits to the file are written with ``fsync``; keystrokes in the editor (many, and
cheap to redo) are flushed to the OS only, which a killed process cannot lose.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..atomic import write_atomic
from ..errors import os_reason
from .document import Fingerprint
from .editing import ObjectDraft, StateDraft, UnitDraft

VERSION = 1
COMPACT_BYTES = 1 << 20  # rewrite a journal as its last record past this size


@dataclass
class JournalEntry:
    display: str  # the file's name in the workspace
    path: Path
    text: str | None  # the file's edited text; None when only a draft is pending
    draft: dict[str, Any] | None
    base: Fingerprint | None  # the file on disk when editing began
    time: float
    journal: Path

    @property
    def when(self) -> str:
        return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(self.time))


def draft_to_json(d: UnitDraft, index: int | None, insert_at: int | None) -> dict[str, Any]:
    def obj(o: ObjectDraft) -> dict[str, Any]:
        return {"label": o.label, "moved": o.moved,
                "states": [[s.label, s.relation] for s in o.states]}

    return {"index": index, "insert_at": insert_at, "motion": d.motion, "start": d.start,
            "end": d.end, "inputs": [obj(o) for o in d.inputs],
            "outputs": [obj(o) for o in d.outputs]}


def draft_from_json(data: dict[str, Any], like=None) -> UnitDraft:
    """Rebuild a draft; ``like`` (the unit being edited) gives back unchanged lines."""
    def objs(items, originals) -> list[ObjectDraft]:
        out = []
        for j, o in enumerate(items):
            orig = originals[j] if j < len(originals) else None
            states = []
            for k, (label, rel) in enumerate(o.get("states", [])):
                so = orig.states[k] if orig is not None and k < len(orig.states) else None
                states.append(StateDraft(label, rel, so))
            out.append(ObjectDraft(o.get("label", ""), bool(o.get("moved")), states, orig))
        return out

    return UnitDraft(
        inputs=objs(data.get("inputs", []), like.inputs if like else ()),
        motion=data.get("motion", ""), start=data.get("start", ""), end=data.get("end", ""),
        outputs=objs(data.get("outputs", []), like.outputs if like else ()),
        like=like,
    )


def _slug(display: str) -> str:
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", Path(display).name)[:40]
    return f"{stem}-{hashlib.sha1(display.encode()).hexdigest()[:10]}.jsonl"


class Journal:
    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.error: str | None = None  # why the journal cannot be written, if it cannot

    def path_for(self, display: str) -> Path:
        return self.folder / _slug(display)

    def record(self, display: str, path: Path, base: Fingerprint | None, text: str | None,
               draft: dict[str, Any] | None, *, durable: bool = True) -> None:
        rec = {"v": VERSION, "time": time.time(), "display": display, "path": str(path),
               "base": None if base is None else [base.mtime_ns, base.size, base.sha256],
               "text": text, "draft": draft}
        line = (json.dumps(rec, ensure_ascii=False) + "\n").encode("utf-8")
        target = self.path_for(display)
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            if target.exists() and target.stat().st_size > COMPACT_BYTES:
                write_atomic(target, line)
                return
            fd = os.open(target, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o600)
            try:
                os.write(fd, line)
                if durable:
                    os.fsync(fd)
            finally:
                os.close(fd)
            self.error = None
        except OSError as exc:
            self.error = f"{target}: cannot write the journal: {os_reason(exc)}"

    def clear(self, display: str) -> None:
        try:
            self.path_for(display).unlink()
        except FileNotFoundError:
            pass
        except OSError as exc:
            self.error = f"{self.path_for(display)}: {os_reason(exc)}"

    def last(self, journal: Path) -> JournalEntry | None:
        """The last complete record of one journal file."""
        try:
            data = journal.read_bytes()
        except OSError:
            return None
        for raw in reversed(data.splitlines()):
            try:
                rec = json.loads(raw)
            except ValueError:
                continue  # torn by a kill mid-write
            if not isinstance(rec, dict) or rec.get("v") != VERSION:
                continue
            base = rec.get("base")
            return JournalEntry(
                display=rec["display"], path=Path(rec["path"]), text=rec.get("text"),
                draft=rec.get("draft"),
                base=Fingerprint(*base) if base else None,
                time=float(rec.get("time", 0)), journal=journal)
        return None

    def pending(self) -> list[JournalEntry]:
        """Journals holding edits that were never saved, oldest first."""
        if not self.folder.is_dir():
            return []
        out = []
        for f in sorted(self.folder.glob("*.jsonl")):
            entry = self.last(f)
            if entry is None:
                continue
            if entry.draft is None and entry.text is not None and _same_as_disk(entry):
                continue  # the edits did reach the file (saved by hand elsewhere)
            out.append(entry)
        out.sort(key=lambda e: e.time)
        return out

    def discard(self, entry: JournalEntry) -> None:
        try:
            entry.journal.unlink()
        except OSError:
            pass


def _same_as_disk(entry: JournalEntry) -> bool:
    try:
        return entry.path.read_bytes() == entry.text.encode("utf-8")
    except OSError:
        return False
