"""The package's layers, read from its source: which module imports what (ast, no import).

Layers: ``tui/`` (the only one that may import textual), ``cli/``, ``annotate/`` and
``video/`` (the annotator's model and the player, no textual), and the core (every other
module: the top-level ones, ``search/``, ``export/``), which imports none of them.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

UPPER = ("annotate", "video", "cli", "tui")
# Entry points that only hand over to the CLI (``python -m foon_tui``, the old hook path).
ENTRY_SHIMS = frozenset({"__main__", "hook"})


@dataclass(frozen=True)
class Violation:
    module: str
    line: int
    imported: str
    rule: str

    def __str__(self) -> str:
        return f"{self.module}:{self.line}: imports {self.imported} ({self.rule})"


def imports(path: Path, module: list[str]) -> list[tuple[int, str]]:
    """Every module ``path`` imports, anywhere in it (lazy imports in functions too)."""
    package = module[:-1]  # a module's package; for __init__, the package itself
    out: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if not node.level:
                out.append((node.lineno, node.module or ""))
                continue
            base = ".".join(package[: len(package) - node.level + 1])
            if node.module:
                out.append((node.lineno, f"{base}.{node.module}"))
            else:  # from . import x: x may be a module
                out += [(node.lineno, f"{base}.{a.name}") for a in node.names]
    return out


def layer(module: list[str]) -> str:
    return module[1] if len(module) > 2 and module[1] in UPPER else "core"


def violations(package_dir: Path) -> list[Violation]:
    """Imports that break the layering, for the package in ``package_dir``."""
    name = package_dir.name
    found: list[Violation] = []
    for path in sorted(package_dir.rglob("*.py")):
        module = list(path.relative_to(package_dir.parent).with_suffix("").parts)
        mine = layer(module)
        dotted = ".".join(module)
        for line, target in imports(path, module):
            parts = target.split(".")
            if parts[0] == "textual" and mine != "tui":
                found.append(Violation(dotted, line, target, "only tui/ imports textual"))
            if parts[0] != name or len(parts) < 2:
                continue
            theirs = parts[1] if parts[1] in UPPER else "core"
            if mine == "core" and theirs != "core" and module[-1] not in ENTRY_SHIMS:
                found.append(Violation(dotted, line, target,
                                       "the core imports nothing from annotate/, video/, "
                                       "cli/ or tui/"))
            elif mine in ("annotate", "video") and theirs in ("cli", "tui"):
                found.append(Violation(dotted, line, target,
                                       f"{mine}/ imports nothing from cli/ or tui/"))
    return found
