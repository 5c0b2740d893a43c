"""The search pane: pick a goal, an algorithm and a kitchen; show the task tree.

The goal completes fuzzily over the universal FOON's objects, the outputs of the
open file first. The screen runs the search in a worker thread and hands the
:class:`~foon_tui.search.SearchResult` to :meth:`SearchPane.show_result`.
"""

from __future__ import annotations

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.widgets import (
    Button,
    ContentSwitcher,
    Input,
    OptionList,
    Select,
    Static,
    Tree,
)
from textual.widgets.option_list import Option

from ....annotate.completions import CompletionSource
from ....search import ALGORITHMS
from ....search.render import proof
from ...messages import OpenStep, SearchRequested, ShowProvenance, SuggestItemsRequested
from ..editor.completion import CompletingInput
from ..universal.pane import short_path


class GoalInput(CompletingInput):
    """Enter takes the highlighted suggestion; Enter again runs the search."""


def _rate(r: float | None) -> str:
    return "  ?" if r is None else f"{r:.2f}"


class SearchPane(Vertical):
    HELP = """\
**Search.** Type a goal (it completes over the universal FOON's objects, the
outputs of the open file first), pick the algorithm and the kitchen, then
**Enter** or **F5**. The search runs in the background; the task tree lists each
step with its motion's success rate. Selecting a step shows where its unit came
from. A unit saved a moment ago is searched too. The palette's "Search: task tree
as a tree" shows it as goal <- unit <- inputs instead (Enter or a click folds).

**optimal** proves the fewest-unit tree within 0.2 s ("optimal ✓"), or shows the best
found and its gap. A tree the other algorithms find but that cannot run (it has a
cycle) is marked "✗ cannot run". When nothing can be made, **Suggest items** lists the
fewest objects to add to the kitchen, and the tree they allow.

The **scope** choice beside the kitchen searches the whole universal FOON, or the open
file's units alone (with the kitchen): does my recipe make its goal by itself?
"""

    SCOPES = (("all FOON", "universal"), ("this file", "file"))

    def __init__(self, *, source: CompletionSource | None = None,
                 id: str | None = None) -> None:
        super().__init__(id=id)
        self.source = source  # the goal field's candidates
        self.result = None

    def compose(self) -> ComposeResult:
        yield Static("Search", classes="pane-title")
        yield GoalInput(placeholder="goal object", kind="goal", source=self.source,
                        id="goal", compact=True)
        with Horizontal(id="search-options"):
            yield Select([(a, a) for a in ALGORITHMS], value="bfs", allow_blank=False,
                         id="algorithm", compact=True)
            yield Select([], id="kitchen", compact=True, prompt="kitchen")
            yield Select(self.SCOPES, value="universal", allow_blank=False, id="scope",
                         compact=True)
        yield Static(Text("Enter or F5 runs the search", style="dim"), id="search-summary")
        suggest = Button("Suggest items to add", id="suggest", compact=True)
        suggest.display = False
        yield suggest
        with ContentSwitcher(initial="steps", id="search-views"):
            yield OptionList(id="steps")
            tree: Tree = Tree(Text("no task tree yet", style="dim"), id="tree")
            tree.show_root = True
            yield tree

    # --- inputs ------------------------------------------------------------------
    @property
    def goal_text(self) -> str:
        return self.query_one("#goal", GoalInput).value.strip()

    def set_goal(self, text: str) -> None:
        self.query_one("#goal", GoalInput).set_quietly(text)

    @property
    def algorithm(self) -> str:
        v = self.query_one("#algorithm", Select).value
        return v if isinstance(v, str) else "bfs"

    @algorithm.setter
    def algorithm(self, value: str) -> None:
        self.query_one("#algorithm", Select).value = value

    @property
    def scope(self) -> str:
        """"universal" (the whole universal FOON) or "file" (the open file alone)."""
        v = self.query_one("#scope", Select).value
        return v if v in ("universal", "file") else "universal"

    @scope.setter
    def scope(self, value: str) -> None:
        self.query_one("#scope", Select).value = value

    @property
    def kitchen(self) -> str | None:
        v = self.query_one("#kitchen", Select).value
        return v if isinstance(v, str) else None

    @kitchen.setter
    def kitchen(self, value: str) -> None:
        self.query_one("#kitchen", Select).value = value

    def set_kitchens(self, names: list[str]) -> None:
        sel = self.query_one("#kitchen", Select)
        current = self.kitchen
        sel.set_options([(Text(short_path(n)), n) for n in names])  # file names: not markup
        if names:
            sel.value = current if current in names else names[0]

    # --- views -------------------------------------------------------------------
    @property
    def showing_tree(self) -> bool:
        return self.query_one("#search-views", ContentSwitcher).current == "tree"

    def show_tree(self, on: bool = True) -> None:
        """Show the task tree as a folding tree (``on``) or as the step list."""
        self.query_one("#search-views", ContentSwitcher).current = "tree" if on else "steps"

    def _fill_tree(self, result) -> None:
        from ....export.tree import task_tree

        tree = self.query_one("#tree", Tree)
        tree.clear()
        root = task_tree(result)
        tree.root.set_label(self._label(root))  # labels are user text: Text, never markup
        tree.root.data = root.step

        def add(parent, node, depth: int) -> None:
            for child in node.children:
                if child.children:
                    branch = parent.add(self._label(child), data=child.step,
                                        expand=depth < 3)
                    add(branch, child, depth + 1)
                else:
                    parent.add_leaf(self._label(child), data=child.step)

        add(tree.root, root, 1)
        tree.root.expand()

    @staticmethod
    def _label(node) -> Text:
        t = Text(no_wrap=True, overflow="ellipsis")
        t.append(node.text, style="bold" if node.kind == "unit" else "")
        if node.note:
            style = "red" if node.note in ("missing", "cycle") else "dim"
            t.append(f"  [{node.note}]", style=style)
        return t

    # --- results -----------------------------------------------------------------
    def show_running(self, goal: str) -> None:
        self.query_one("#suggest", Button).display = False
        self.query_one("#search-summary", Static).update(
            Text(f"Searching for {goal}…", style="italic"))

    def show_error(self, message: str) -> None:
        self.result = None
        self.query_one("#suggest", Button).display = False
        self.query_one("#steps", OptionList).clear_options()
        self.query_one("#tree", Tree).clear()
        self.query_one("#search-summary", Static).update(Text(message, style="bold red"))

    def show_result(self, result, within: str | None = None) -> None:
        """``within``: the file searched alone (None: the universal FOON)."""
        self.result = result
        steps = self.query_one("#steps", OptionList)
        summary = Text()
        if within is not None:
            summary.append(f"in {within} alone: ", style="bold")
        if result.found:
            summary.append("✓ found ", style="bold green")
            avg = result.average_success_rate
            summary.append(f"{result.unit_count} units · depth {result.depth} · "
                           f"avg success {'?' if avg is None else f'{avg:.3f}'} · "
                           f"{result.expanded} expanded · {result.seconds * 1000:.1f} ms")
            if result.objective is not None:
                summary.append(f" · {proof(result)}",
                               style="bold green" if result.optimal else "yellow")
            elif not result.executable:
                summary.append(" · ✗ cannot run (a cycle)", style="bold yellow")
            if result.extra_items:
                summary.append("\nadd to the kitchen: ", style="bold yellow")
                summary.append("; ".join(o.describe() for o in result.extra_items))
            if result.unknown_motions:
                summary.append(f"\nno rate for: {', '.join(result.unknown_motions)}",
                               style="yellow")
        else:
            summary.append("✗ not found", style="bold red")
            if result.objective is not None:
                summary.append(f" · {proof(result)}", style="bold")
            summary.append(f" · {result.expanded} expanded · {result.seconds * 1000:.1f} ms")
            if result.missing:
                summary.append("\nmissing: ", style="bold")
                summary.append("; ".join(m.describe() for m in result.missing))
            if result.blocked_by is not None:  # which unit led the search there
                summary.append("\n" + result.blocked_by.describe(), style="yellow")
        self.query_one("#search-summary", Static).update(summary)
        # The shopping list is offered when nothing can be made (and not asked yet).
        self.query_one("#suggest", Button).display = (
            not result.found and result.extra_items is None)
        options = []
        for n, step in enumerate(result.units, 1):
            t = Text()  # wraps: a step's objects are read in full, never cut
            t.append(f"{n:>2} ", style="dim")
            t.append(step.motion, style="bold")
            t.append(f" {_rate(step.success_rate)}", style="cyan")
            if step.source.unmet:
                t.append(" ⚠", style="yellow")
            t.append("\n   " + ", ".join(o.describe() for o in step.inputs), style="")
            t.append(" → ", style="dim")
            t.append(", ".join(o.describe() for o in step.outputs))
            options.append(Option(t, id=f"step{n}"))
        steps.set_options(options)
        self._fill_tree(result)

    @on(OptionList.OptionHighlighted, "#steps")
    def _step(self, event: OptionList.OptionHighlighted) -> None:
        event.stop()
        units = self.result.functional_units if self.result is not None else ()
        i = event.option_index
        if i < len(units):
            self.post_message(ShowProvenance(units[i], f"step {i + 1}"))

    @on(Tree.NodeHighlighted, "#tree")
    def _tree_node(self, event: Tree.NodeHighlighted) -> None:
        event.stop()
        units = self.result.functional_units if self.result is not None else ()
        n = event.node.data
        if isinstance(n, int) and 1 <= n <= len(units):
            self.post_message(ShowProvenance(units[n - 1], f"step {n}"))

    @on(Button.Pressed, "#suggest")
    def _suggest(self, event: Button.Pressed) -> None:
        event.stop()
        self.post_message(SuggestItemsRequested())

    @on(OptionList.OptionSelected, "#steps")
    def _step_chosen(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        if self.result is not None and event.option_index < len(self.result.units):
            self.post_message(OpenStep(self.result.units[event.option_index]))

    @on(Input.Submitted, "#goal")
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.post_message(SearchRequested())
