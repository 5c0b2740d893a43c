"""A file changed on disk while it was being edited: show the difference, merge if possible.

The three versions are the one that was opened (or last saved: the document's base),
the annotator's (the document now) and the one on disk. :func:`diff_text` is a unified
diff of disk and annotator's versions; :func:`three_way` merges both sets of changes
against the base with ``merge3`` (the three-way merge of bzr/breezy): changes to
different lines merge, changes that touch the same lines are conflicts, reported by
line. :func:`adopt_merge` makes the merged text the document's contents, on top of the
disk version, so the next save neither loses the other writer's change nor asks again.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from pathlib import Path

from merge3 import Merge3

from ..errors import os_reason
from .document import ConflictError, Document


@dataclass(frozen=True)
class Overlap:
    """Lines both sides changed: 1-based, end exclusive, in each version."""

    base: tuple[int, int]
    mine: tuple[int, int]
    disk: tuple[int, int]

    def describe(self) -> str:
        a, b = self.mine
        c, d = self.disk
        lines = (lambda s, e: f"line {s}" if e - s <= 1 else f"lines {s}-{e - 1}")
        return f"your {lines(a, b)} and the disk's {lines(c, d)} both changed"


@dataclass(frozen=True)
class MergeResult:
    text: str | None  # the merged file; None when changes overlap
    overlaps: tuple[Overlap, ...]
    disk: str  # the disk version the merge was made against

    @property
    def clean(self) -> bool:
        return self.text is not None


def diff_text(disk: str, mine: str, display: str) -> str:
    """The unified diff from the disk's version to the annotator's, for the dialog."""
    return "".join(difflib.unified_diff(
        disk.splitlines(keepends=True), mine.splitlines(keepends=True),
        fromfile=f"{display} (on disk)", tofile=f"{display} (yours)"))


def merge_texts(base: str, mine: str, disk: str) -> MergeResult:
    """Three-way merge of two edits of ``base``, line by line."""
    b, m, d = (t.splitlines(keepends=True) for t in (base, mine, disk))
    merger = Merge3(b, m, d)
    out: list[str] = []
    overlaps: list[Overlap] = []
    for region in merger.merge_regions():
        kind = region[0]
        if kind == "unchanged":
            out.extend(b[region[1]:region[2]])
        elif kind in ("a", "same"):
            out.extend(m[region[1]:region[2]])
        elif kind == "b":
            out.extend(d[region[1]:region[2]])
        else:  # conflict: zstart, zend, astart, aend, bstart, bend (0-based)
            z0, z1, a0, a1, b0, b1 = region[1:]
            overlaps.append(Overlap((z0 + 1, z1 + 1), (a0 + 1, a1 + 1), (b0 + 1, b1 + 1)))
    return MergeResult(None if overlaps else "".join(out), tuple(overlaps), disk)


def read_disk(doc: Document) -> str:
    """The file as it is on disk now; ConflictError when it cannot be read as text."""
    try:
        return doc.path.read_bytes().decode("utf-8")
    except OSError as exc:
        raise ConflictError(f"{doc.display}: cannot read the disk version: {os_reason(exc)}") \
            from None
    except UnicodeDecodeError:
        raise ConflictError(f"{doc.display}: the disk version is not UTF-8 text; "
                            "keep both and merge by hand") from None


def base_text(doc: Document) -> str:
    """The version that was opened (or last saved). A document whose file did not write
    back to the same bytes opens read-only, so this is exactly what was read."""
    from ..write import write_text

    return write_text(doc.saved) if doc.exists else ""


def three_way(doc: Document) -> MergeResult:
    """Merge the annotator's edits and the disk's changes against the opened version."""
    return merge_texts(base_text(doc), doc.text(), read_disk(doc))


def adopt_merge(doc: Document, merged: MergeResult) -> None:
    """Take the disk version as the new base and the merged text as one undoable edit.

    ConflictError when the disk changed again since the merge was made (merge again).
    """
    if merged.text is None:
        raise ConflictError(f"{doc.display}: the changes overlap; "
                            + "; ".join(o.describe() for o in merged.overlaps))
    fresh = Document.open(doc.path, doc.display)  # the disk version, fingerprinted
    if base_text(fresh) != merged.disk or fresh.fingerprint is None:
        raise ConflictError(f"{doc.display} changed on disk again; merge again")
    if fresh.read_only:
        raise ConflictError(f"{doc.display}: the disk version opens read-only "
                            f"({fresh.read_only_reason}); keep both and merge by hand")
    mine, undo = doc.subgraph, list(doc.undo_stack)
    doc.__dict__.update(fresh.__dict__)
    # Undo history survives: undoing the merge gives back the annotator's own version.
    doc.undo_stack, doc.subgraph = undo, mine
    doc.restore(merged.text)


def keep_both(doc: Document, copy: Path, root: Path) -> Path:
    """Write the annotator's version to ``copy`` ("keep both"; :func:`conflict_copy_path`
    gives it, in the workspace's ``.foon/conflicts/``).

    The folders are made 0700 folders of ours that do not lead out of the workspace (a
    clone may have planted a symlink there), and the copy is a fresh file renamed into
    place, so nothing is written through a link.
    """
    from . import private

    for folder in reversed([copy.parent, *copy.parent.parents]):
        if folder.is_relative_to(root) and folder != root:
            private.private_dir(folder, root)
    if not private.inside(copy.parent, root):
        raise private.PrivateError(f"{copy}: outside the workspace {root}")
    private.replace(copy, doc.text().encode("utf-8"))
    return copy
