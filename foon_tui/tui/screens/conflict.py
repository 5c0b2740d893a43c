"""The dialog for a file changed on disk while it was edited: the diff, and the choices.

It shows the unified diff from the disk's version to the annotator's
(:func:`foon_tui.annotate.conflicts.diff_text`) and, when the two sides changed
different lines, a **Merge** button: the three-way merge against the version that was
opened (:func:`~foon_tui.annotate.conflicts.three_way`). When the changes overlap, the
dialog says which lines and offers only the other answers, so nothing is lost.
The diff and the merge are computed in a worker before the dialog opens.
"""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import Static

from ...annotate.conflicts import MergeResult
from .dialogs import Choice

MAX_DIFF_LINES = 400  # a whole-file rewrite is summarised, not drawn line by line


def diff_view(diff: str) -> Text:
    """The diff, coloured by line kind; file text is never read as markup."""
    out = Text(no_wrap=True, overflow="ellipsis")
    lines = diff.splitlines()
    for line in lines[:MAX_DIFF_LINES]:
        style = ("bold" if line.startswith(("+++", "---")) else
                 "green" if line.startswith("+") else
                 "red" if line.startswith("-") else
                 "cyan" if line.startswith("@@") else "dim")
        out.append(line + "\n", style=style)
    if len(lines) > MAX_DIFF_LINES:
        out.append(f"… {len(lines) - MAX_DIFF_LINES} more diff lines\n", style="yellow")
    if not lines:
        out.append("(the two versions have the same text)", style="dim")
    return out


class ConflictDialog(Choice):
    """The choices of :func:`conflict_dialog` with the diff between the body and buttons."""

    def __init__(self, title: str, body: Text, choices: list[tuple[str, str, str]],
                 diff: str) -> None:
        super().__init__(title, body, choices, dialog_id="conflict-dialog")
        self.diff = diff

    dialog_classes = "dialog conflict"

    def compose_detail(self) -> ComposeResult:
        with VerticalScroll(id="conflict-diff"):
            yield Static(diff_view(self.diff))


def conflict_dialog(display: str, copy_name: str, diff: str = "",
                    merge: MergeResult | None = None, problem: str = "") -> ConflictDialog:
    """``merge``: the three-way merge (offered when clean); ``problem``: why there is none."""
    body = Text()
    body.append(f"{display} changed on disk after it was opened ")
    body.append("(another annotator, a git pull…). ")
    body.append("Nothing has been written.\n\n")
    choices: list[tuple[str, str, str]] = []
    if merge is not None and merge.clean:
        body.append("Merge", style="bold")
        body.append(": you and they changed different lines; keep both sets of changes "
                    "(then ctrl+s saves, ctrl+z undoes the merge).\n")
        choices.append(("merge", "Merge", "success"))
    elif merge is not None:
        body.append("No merge: ", style="bold yellow")
        body.append("; ".join(o.describe() for o in merge.overlaps) + ".\n", style="yellow")
    elif problem:
        body.append("No merge: ", style="bold yellow")
        body.append(problem + "\n", style="yellow")
    body.append("Keep both", style="bold")
    body.append(f": save your version as {copy_name} and reload theirs.\n")
    body.append("Reload", style="bold")
    body.append(": throw away your edits and read the file again.\n")
    body.append("Overwrite", style="bold")
    body.append(": replace their version with yours.\n")
    body.append("The diff, from theirs (-) to yours (+):", style="dim")
    choices += [
        ("keep-both", "Keep both", "primary"),
        ("reload", "Reload", "warning"),
        ("overwrite", "Overwrite", "error"),
        ("cancel", "Cancel", "default"),
    ]
    return ConflictDialog("File changed on disk", body, choices, diff)
