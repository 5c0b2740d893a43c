"""A task tree as a tree: the goal, the unit that makes it, that unit's inputs, and so on.

:func:`task_tree` turns a :class:`~foon_tui.search.SearchResult` into nested
:class:`TreeNode` values for a folding view (goal <- unit <- inputs <- units ...). Each
object hangs under the step that makes it in the tree (the first such step); an object
no step makes is a leaf: from the kitchen, or missing. A step shown once is not
repeated: a second object it makes points back to it, and an object on its own chain
(a unit that needs what it makes) is marked as a cycle, so the tree stays finite.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class TreeNode:
    kind: str  # "object" or "unit"
    text: str
    step: int | None = None  # 1-based step number of a unit (or of an object's maker)
    note: str = ""  # "kitchen", "missing", "see step N", "cycle"
    children: list[TreeNode] = field(default_factory=list)

    def lines(self, depth: int = 0) -> list[str]:
        """The tree as indented text (for tests and plain output)."""
        note = f"  [{self.note}]" if self.note else ""
        out = ["  " * depth + self.text + note]
        for c in self.children:
            out += c.lines(depth + 1)
        return out


def _key(o) -> tuple:
    return (o.label, tuple(sorted(o.states)), tuple(sorted(o.ingredients)), o.container)


def task_tree(result) -> TreeNode:
    steps = result.units
    maker: dict[tuple, int] = {}
    for n, s in enumerate(steps, 1):
        for o in s.outputs:
            if o.states or o.ingredients or o.container:
                maker.setdefault(_key(o), n)
    missing = {_key(m) for m in result.missing}
    shown: set[int] = set()

    def obj(o, path: tuple[int, ...]) -> TreeNode:
        n = maker.get(_key(o))
        node = TreeNode("object", o.describe(), n)
        if n is None:
            node.note = "missing" if _key(o) in missing else "kitchen"
        elif n in path:
            node.note = "cycle"
        elif n in shown:
            node.note = f"see step {n}"
        else:
            node.children.append(unit(n, path))
        return node

    def unit(n: int, path: tuple[int, ...]) -> TreeNode:
        shown.add(n)
        s = steps[n - 1]
        rate = "" if s.success_rate is None else f"  p={s.success_rate:.2f}"
        node = TreeNode("unit", f"{n}. {s.motion}{rate}", n)
        node.children = [obj(i, (*path, n)) for i in s.inputs]
        return node

    return obj(result.goal, ())
